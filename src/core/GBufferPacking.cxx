// SPDX-License-Identifier: BSD-3-Clause
#include "GBufferPacking.h"

#include <algorithm>
#include <cstring>

// Implementation notes.
//
// The depth is a texel of its own because only positional lights (and a local viewer under a
// sheared projection) need it: frames lit otherwise (VTK's headlight and light kit) need not
// read it back (ShadingKernel::ReadsDepth()).
//
// 12-bit colors are within 0.5/4095 = 0.03/255 of their value; the octahedral normal is within
// about 6e-5 radians. Frame tags 1 to MaximumFrameTag are used in turn and the flags target is
// cleared to zero (tag 0, never a frame's) only when they run out, so that 14 frames in 15 need
// no clear; the surface and depth texels of an uncovered pixel are never read.

namespace tableshade::packing
{
namespace
{
std::uint32_t PackTriple(const glm::vec3& color, std::uint32_t& blueLow)
{
  const std::uint32_t b = QuantizeColor(color.b);
  blueLow = b & 0xFu;
  return QuantizeColor(color.r) | QuantizeColor(color.g) << 12 | (b >> 4) << 24;
}

glm::vec3 UnpackTriple(std::uint32_t word, std::uint32_t blueLow)
{
  constexpr float scale = 1.0f / static_cast<float>(ColorMax);
  return glm::vec3(static_cast<float>(word & ColorMax) * scale,
    static_cast<float>((word >> 12) & ColorMax) * scale,
    static_cast<float>((word >> 24) << 4 | blueLow) * scale);
}
} // namespace

void PackPixel(const GBufferPixel& pixel, std::uint32_t frameTag, std::uint32_t surface[4],
  std::uint32_t& flags, std::uint32_t& depth)
{
  const glm::vec2 octahedral = OctahedralEncode(pixel.normal);
  surface[0] = QuantizeSnorm(octahedral.x) | QuantizeSnorm(octahedral.y) << 16;
  flags = 0;
  const glm::vec3* colors[3] = { &pixel.ambient, &pixel.diffuse, &pixel.specular };
  for (int c = 0; c < 3; ++c)
  {
    std::uint32_t blueLow = 0;
    surface[1 + c] = PackTriple(*colors[c], blueLow);
    flags |= blueLow << BlueLowShift[c];
  }
  std::memcpy(&depth, &pixel.viewZ, sizeof depth);
  const bool hasRow = pixel.row >= 0 && pixel.row < MaximumRows;
  flags |= hasRow ? static_cast<std::uint32_t>(pixel.row + 1) : 0u;
  const bool sprite = pixel.spriteClass > 0 && pixel.spriteClass < SpriteClasses &&
    pixel.row < MaximumRowsWithSprites;
  flags |= sprite ? static_cast<std::uint32_t>(pixel.spriteClass) << SpriteClassShift : 0u;
  flags |= pixel.covered ? (frameTag & MaximumFrameTag) << FrameTagShift : 0u;
  // Without a direction to shade with, a surface is taken as unlit (the G-buffer shader agrees).
  const float l1 = std::abs(pixel.normal.x) + std::abs(pixel.normal.y) + std::abs(pixel.normal.z);
  flags |= pixel.lit && l1 > 0.0f && std::isfinite(l1) ? LitBit : 0u;
}

GBufferPixel UnpackPixel(const std::uint32_t surface[4], std::uint32_t flags, std::uint32_t depth,
  std::uint32_t frameTag, bool spriteFields)
{
  GBufferPixel pixel;
  pixel.covered = frameTag != 0 && (flags >> FrameTagShift) == frameTag;
  pixel.lit = (flags & LitBit) != 0;
  std::memcpy(&pixel.viewZ, &depth, sizeof depth);
  pixel.normal =
    OctahedralDecode(glm::vec2(SnormValue(surface[0] & 0xFFFFu), SnormValue(surface[0] >> 16)));
  glm::vec3* colors[3] = { &pixel.ambient, &pixel.diffuse, &pixel.specular };
  for (int c = 0; c < 3; ++c)
  {
    *colors[c] = UnpackTriple(surface[1 + c], (flags >> BlueLowShift[c]) & 0xFu);
  }
  pixel.row = static_cast<int>(flags & (spriteFields ? SpriteRowFieldMask : RowFieldMask)) - 1;
  pixel.spriteClass =
    spriteFields ? static_cast<int>((flags >> SpriteClassShift) & SpriteClassMask) : 0;
  return pixel;
}

} // namespace tableshade::packing
