// SPDX-License-Identifier: BSD-3-Clause
// Private to the core (never installed): what one call of the vectorised kernel reads and
// writes. The testing library (src/testing) includes it for its measured variants.
#ifndef TABLESHADE_SPAN_INPUTS_H
#define TABLESHADE_SPAN_INPUTS_H

#include "GBufferPacking.h"
#include "ShadedPixels.h"
#include "ShadingSettings.h"
#include "SpecularTable.h"

#include <cstddef>
#include <cstdint>

namespace tableshade::detail
{

struct PreparedLight
{
  float color[3];
  float toLight[3];  // directional: unit vector towards the light
  float halfway[3];  // with fixedHalfway: the unit halfway vector, the same at every pixel
  float position[3]; // positional
  float spotAxis[3]; // positional spot: unit axis, from the light outwards
  float attenuation[3];
  float coneCosine;
  SpecularRow spotRow;
  bool positional;
  bool spot;
  bool fixedHalfway; // a directional light, a viewer at infinity and the halfway model
};

struct SpanInputs
{
  // The frame buffer as GBufferPacking.h lays it out.
  const std::uint32_t* surface; // SurfaceWords per pixel
  const std::uint32_t* flags;   // one word per pixel
  const std::uint32_t* depth;   // one word per pixel, read only when needDepth
  std::uint32_t* out;           // RGBA8 per pixel
  float* linear[3];             // when not null: the colors before rounding (measurement only)
  std::uint32_t frameTag;       // covered pixels carry it (never 0)
  bool fillBackground;          // uncovered pixels: `background` written, or left as they are
  std::uint32_t background;
  int width;
  int height;
  // The view the pixels' rays are taken in: the frame's own size, unless `pixels` is set.
  int viewWidth;
  int viewHeight;
  // When not null, one word per record, `x | y << 16`: the view pixel each record lies at, for
  // records packed in a frame of their own (a multisampled pixel's other surfaces).
  const std::uint32_t* pixels;
  // The table: every row's interpolation pairs and octave factors, contiguous.
  const std::uint32_t* mantissaPairs; // 16-bit sample pairs, one word per interval
  const float* octave;
  const float* exponents;
  std::uint32_t intervals; // per row: Resolution()
  int mantissaShift;
  float weightScale; // 2^-mantissaShift: the remainder bits as an interpolation weight
  std::uint32_t rowCount;
  const SpecularTable::CompactRow* compactRows; // every row's compact form
  const float* wideCoefficients;                // every row's compact form of each shape
  const float* narrowCoefficients;
  const PreparedLight* lights;
  int lightCount;
  bool needPosition; // a point on each pixel's ray (a local viewer) or the surface's own
  bool needDepth;    // the surface's own point (positional lights), from its depth
  bool perPixelViewer;
  SpecularModel model;
  std::int32_t zeroPowerRow; // the row of exponent 0 where it lights pixels facing away, else -1
  bool sprites;              // the row fields carry point sprite classes (PointSprites)
  float spriteRadii[packing::SpriteClasses];
  float inverseProjection[16]; // column-major
};

/// Shades pixels [xBegin, xEnd) of one row of the frame (rows counted from the bottom) with
/// the table; returns how many of them a surface covers, and how many of those the lights
/// shaded.
ShadedPixels ShadeSpan(const SpanInputs& inputs, int row, int xBegin, int xEnd);

/// The table's part of `inputs`.
void SetTableInputs(const SpecularTable& table, SpanInputs& inputs);

} // namespace tableshade::detail

#endif
