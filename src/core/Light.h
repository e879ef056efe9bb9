// SPDX-License-Identifier: BSD-3-Clause
#ifndef TABLESHADE_LIGHT_H
#define TABLESHADE_LIGHT_H

#include <glm/vec3.hpp>

#include <algorithm>

namespace tableshade
{

/**
 * One light, in view coordinates (camera at the origin looking down -z, as VTK's "VC"), with
 * the meaning vtkLight gives its fields.
 */
struct Light
{
  /// Color components above this count as it: a light VTK would saturate the image with still
  /// does, and the sums of up to 3e8 such lights (times AttenuationLimit) stay finite.
  static constexpr float ColorLimit = 1.0e24f;
  /// Directional lights shine along one direction everywhere; positional ones from a point.
  bool positional = false;
  /// Light color times intensity (VTK: DiffuseColor * Intensity).
  glm::vec3 color{ 1.0f, 1.0f, 1.0f };
  /// Directional: the direction towards the light. Positional: the spot axis, from the light
  /// towards its focal point. Need not be normalised; zero length switches the light off.
  glm::vec3 direction{ 0.0f, 0.0f, 1.0f };
  /// Positional lights only.
  glm::vec3 position{ 0.0f, 0.0f, 0.0f };
  /// Constant, linear and quadratic coefficients: attenuation = 1 / (a0 + a1 d + a2 d^2).
  glm::vec3 attenuation{ 1.0f, 0.0f, 0.0f };
  /// Spot half-angle in degrees; VTK treats 90 and more as "no spot", and a negative angle as
  /// its opposite (its shader takes the cosine).
  float coneAngle = 180.0f;
  /// Spot exponent, looked up in the specular table like s^n (clamped to [0, 128]).
  float spotExponent = 1.0f;
};

/// The color the shading uses: each component in [0, Light::ColorLimit], NaN as 0.
inline glm::vec3 UsableColor(const Light& light)
{
  glm::vec3 color(0.0f);
  for (int i = 0; i < 3; ++i)
  {
    color[i] = light.color[i] > 0.0f ? std::min(light.color[i], Light::ColorLimit) : 0.0f;
  }
  return color;
}

} // namespace tableshade

#endif
