// SPDX-License-Identifier: BSD-3-Clause
// Internal to the core: what one call of the vectorised kernel reads and writes.
#ifndef TABLESHADE_SPAN_INPUTS_H
#define TABLESHADE_SPAN_INPUTS_H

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
  float position[3]; // positional
  float spotAxis[3]; // positional spot: unit axis, from the light outwards
  float attenuation[3];
  float coneCosine;
  SpecularRow spotRow;
  bool positional;
  bool spot;
};

/// How the kernel obtains s^n: the table (the product), or pow-based variants kept only to
/// be measured against it.
enum class PowerSource
{
  Table,
  StdPow,      // std::pow per lane
  VectorExpLog // exp(n log s), vectorised (Highway's contrib math)
};

struct SpanInputs
{
  const float* ambient[3];
  const float* depth;
  const float* normal[3];
  const float* diffuse[3];
  const float* specular[3];
  const SpecularRow* rows;
  float* out[3];
  int width;
  int height;
  // The table: every row's interpolation pairs and octave factors, contiguous.
  const float* mantissaPairs;
  const float* octave;
  const float* exponents;
  std::uint32_t intervals; // per row: Resolution()
  int mantissaShift;
  std::uint32_t rowCount;
  const PreparedLight* lights;
  int lightCount;
  bool needPosition;
  bool perPixelViewer;
  SpecularModel model;
  float inverseProjection[16]; // column-major
};

/// Shades pixels [begin, end) of the frame (row-major, bottom row first).
void ShadeSpan(const SpanInputs& inputs, std::size_t begin, std::size_t end, PowerSource power);

} // namespace tableshade::detail

#endif
