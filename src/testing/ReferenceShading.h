// SPDX-License-Identifier: BSD-3-Clause
#ifndef TABLESHADE_REFERENCE_SHADING_H
#define TABLESHADE_REFERENCE_SHADING_H

#include "FrameBuffer.h"
#include "Light.h"
#include "ShadingSettings.h"

#include <glm/vec3.hpp>

#include <vector>

namespace tableshade::test
{

/// What ReferenceShade() found for one pixel.
struct ReferencePixel
{
  /// The shaded color, clamped to [0, 1].
  glm::dvec3 color{ 0.0 };
  /// Per channel, the sum over lights of the factor that multiplies s^n (att * light color *
  /// specular color): a table error e moves the color by at most e times this.
  glm::dvec3 specularWeight{ 0.0 };
  /// The same for look-ups of the spot falloff (att * light color * (d Cd + s^n Cs)).
  glm::dvec3 spotWeight{ 0.0 };
  /// True when a light sits within 1e-5 of a switch in the method (N.L = 0, where specular
  /// turns on, or a spot cone's edge): float and double may then fairly land on either side.
  bool nearDiscontinuity = false;
};

/**
 * The method written out plainly in double precision with std::pow, pixel by pixel: the yardstick
 * ShadingKernel and the render pass are tested against. It shares no code with the kernel.
 */
ReferencePixel ReferenceShade(const FrameBuffer& frame, const std::vector<Light>& lights,
  const ShadingSettings& settings, const ViewProjection& view, int x, int y);

} // namespace tableshade::test

#endif
