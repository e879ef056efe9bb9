// SPDX-License-Identifier: BSD-3-Clause
#ifndef TABLESHADE_GBUFFER_PACKING_H
#define TABLESHADE_GBUFFER_PACKING_H

#include "SpecularTable.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cmath>
#include <cstdint>

namespace tableshade
{

/// One G-buffer pixel, unpacked: what the GPU knows of the surface before lighting.
struct GBufferPixel
{
  /// False for the background: no surface covers the pixel.
  bool covered = false;
  /// False for surfaces drawn without lighting (their color is `ambient`, nothing is added).
  bool lit = false;
  /// The surface's view-space z (negative in front of the eye), as VTK's fragment shader has
  /// it; the kernel reads it only for positional lights.
  float viewZ = 0.0f;
  /// View-space normal; any length (it travels as a direction).
  glm::vec3 normal{ 0.0f, 0.0f, 1.0f };
  glm::vec3 ambient{ 0.0f };
  /// Diffuse coefficient times diffuse (or scalar-mapped) color.
  glm::vec3 diffuse{ 0.0f };
  /// Specular coefficient times specular color.
  glm::vec3 specular{ 0.0f };
  /// The SpecularTable row of the specular power, or -1 for no specular term.
  int row = -1;
  /// Of VTK's point sprites (points as spheres): the sprite's class, 1 to 7, whose radius the
  /// frame holds (PointSprites); 0 for every other surface.
  int spriteClass = 0;
};

/**
 * How a G-buffer pixel travels from the GPU and sits in the CPU frame buffer: 24 bytes in three
 * integer texels, an RGBA32UI "surface" texel and two R32UI texels, "flags" and "depth".
 *
 *   surface.x  octahedral normal: x, y as 16-bit signed normalised values
 *   surface.y  ambient   r | g << 12 | (b >> 4) << 24        (12-bit colors)
 *   surface.z  diffuse   r | g << 12 | (b >> 4) << 24
 *   surface.w  specular  r | g << 12 | (b >> 4) << 24
 *   flags      row field (12 bits: table row + 1, 0 = no specular; in a frame with point
 *                sprites, 9 bits and the sprite class above them) | LitBit
 *              | of a multisampled pixel: MixedBit, and its other surfaces (2 bits at
 *                ExtraRecordsShift)
 *              | the low 4 bits of the three blues at BlueLowShift[0..2]
 *              | the frame tag (4 bits at FrameTagShift)
 *   depth      the surface's view-space z, a float's bits (VTK's vertexVC.z)
 *
 * A pixel is covered when its frame tag is the frame's; a normal of zero or non-finite length
 * marks the surface unlit. The GLSL that writes these words (src/vtk) must agree with this
 * layout (the PassGBuffer tests compare them). Implementation notes: GBufferPacking.cxx.
 */
namespace packing
{
constexpr std::uint32_t ColorMax = 4095u;
constexpr std::uint32_t RowFieldMask = 0xFFFu;
/// Rows 0 .. MaximumRows - 1 fit the 12-bit row field next to "no specular".
constexpr int MaximumRows = SpecularTable::MaximumRows;
static_assert(MaximumRows + 1 <= static_cast<int>(RowFieldMask), "row field too narrow");
constexpr std::uint32_t LitBit = 1u << 13;
/// VTK lights a point sprite's every pixel at the sprite's centre. In a frame with sprites
/// (PointSprites) a sprite pixel's row field holds its class at SpriteClassShift, the row + 1
/// in the bits below: rows then stay below MaximumRowsWithSprites.
constexpr int SpriteClassShift = 9;
constexpr std::uint32_t SpriteClassMask = 7u;
constexpr int SpriteClasses = 8; // class 0: no sprite
constexpr std::uint32_t SpriteRowFieldMask = (1u << SpriteClassShift) - 1u;
constexpr int MaximumRowsWithSprites = static_cast<int>(SpriteRowFieldMask) - 1;
/// In a multisampled frame, a pixel whose samples do not all show its first sample's surface
/// (the GPU's classification writes it).
constexpr std::uint32_t MixedBit = 1u << 12;
/// In a multisampled frame, how many surfaces other than its first sample's a pixel's samples
/// hold: 0 to 2, or ManyExtraRecords for 3 or more (the GPU's classification writes it).
constexpr int ExtraRecordsShift = 14;
constexpr std::uint32_t ExtraRecordsMask = 3u;
constexpr std::uint32_t ManyExtraRecords = 3u;
constexpr int FrameTagShift = 28;
constexpr std::uint32_t MaximumFrameTag = 15u;
constexpr int BlueLowShift[3] = { 16, 20, 24 };
constexpr float SnormScale = 32767.0f;

inline std::uint32_t QuantizeColor(float v)
{
  v = v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; // NaN gives 0
  return static_cast<std::uint32_t>(v * static_cast<float>(ColorMax) + 0.5f);
}

inline std::uint32_t QuantizeSnorm(float v)
{
  v = v > -1.0f ? (v < 1.0f ? v : 1.0f) : -1.0f;
  const auto q = static_cast<std::int32_t>(std::floor(v * SnormScale + 0.5f));
  return static_cast<std::uint32_t>(q) & 0xFFFFu;
}

inline float SnormValue(std::uint32_t bits16)
{
  const auto q = static_cast<std::int16_t>(static_cast<std::uint16_t>(bits16));
  return static_cast<float>(q) * (1.0f / SnormScale);
}

inline glm::vec2 OctahedralEncode(const glm::vec3& n)
{
  const float l1 = std::abs(n.x) + std::abs(n.y) + std::abs(n.z);
  if (!(l1 > 0.0f) || !std::isfinite(l1))
  {
    return glm::vec2(0.0f);
  }
  glm::vec2 p(n.x / l1, n.y / l1);
  if (n.z < 0.0f)
  {
    p = glm::vec2((1.0f - std::abs(p.y)) * (p.x >= 0.0f ? 1.0f : -1.0f),
      (1.0f - std::abs(p.x)) * (p.y >= 0.0f ? 1.0f : -1.0f));
  }
  return p;
}

/// Not unit length; the kernel divides by |N| anyway.
inline glm::vec3 OctahedralDecode(const glm::vec2& p)
{
  glm::vec3 n(p.x, p.y, 1.0f - std::abs(p.x) - std::abs(p.y));
  if (n.z < 0.0f)
  {
    n.x = (1.0f - std::abs(p.y)) * (p.x >= 0.0f ? 1.0f : -1.0f);
    n.y = (1.0f - std::abs(p.x)) * (p.y >= 0.0f ? 1.0f : -1.0f);
  }
  return n;
}

/// Writes `pixel` as the GPU would in the frame tagged `frameTag` (1 .. MaximumFrameTag):
/// 4 surface words, the flags word and the depth word.
void PackPixel(const GBufferPixel& pixel, std::uint32_t frameTag, std::uint32_t surface[4],
  std::uint32_t& flags, std::uint32_t& depth);
/// The pixel the words describe (quantised as they travelled), as the frame tagged `frameTag`
/// sees it: covered only when written in that frame. `spriteFields`: the frame has point
/// sprites, whose row fields carry their class.
GBufferPixel UnpackPixel(const std::uint32_t surface[4], std::uint32_t flags, std::uint32_t depth,
  std::uint32_t frameTag, bool spriteFields = false);
} // namespace packing

} // namespace tableshade

#endif
