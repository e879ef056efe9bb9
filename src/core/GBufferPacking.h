// SPDX-License-Identifier: BSD-3-Clause
#ifndef TABLESHADE_GBUFFER_PACKING_H
#define TABLESHADE_GBUFFER_PACKING_H

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cmath>
#include <cstdint>

namespace tableshade
{

/**
 * How a G-buffer pixel travels from the GPU in two RGBA32F texels (32 bytes instead of 64):
 *
 *   texel 0: normal, octahedral x | y | ambient r,g | ambient b, diffuse r (+ 1)
 *   texel 1: diffuse g,b | specular r,g | specular b, 0 | specular power
 *
 * Colours in [0, 1] travel as 12-bit unsigned normalised values, two to a float: the pair is the
 * integer hi * 4096 + lo < 2^24, which a float holds exactly (error 0.5/4095 = 0.03/255).
 * Normals are octahedral in full float precision. A power of -1 marks a fragment drawn without
 * lighting, which has no normal: the CPU adds nothing to its colour. Texel 0's alpha carries 1
 * more than its pair, because VTK's fragment shaders discard fragments whose alpha is <= 0.
 *
 * The GLSL writing this is in vtkTableShadingPass.cxx; the two must agree.
 */
namespace packing
{
constexpr float UnormScale = 4095.0f;
constexpr float PairBase = 4096.0f;
constexpr float UnlitPower = -1.0f;
constexpr float AlphaOffset = 1.0f;

inline float PackUnormPair(float high, float low)
{
  const auto quantize = [](float v)
  {
    v = v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f;
    return std::floor(v * UnormScale + 0.5f);
  };
  return quantize(high) * PairBase + quantize(low);
}

inline void UnpackUnormPair(float packed, float& high, float& low)
{
  const auto bits = static_cast<std::uint32_t>(packed > 0.0f ? packed : 0.0f);
  high = static_cast<float>((bits >> 12) & 4095u) * (1.0f / UnormScale);
  low = static_cast<float>(bits & 4095u) * (1.0f / UnormScale);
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
} // namespace packing

} // namespace tableshade

#endif
