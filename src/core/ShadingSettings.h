// SPDX-License-Identifier: BSD-3-Clause
#ifndef TABLESHADE_SHADING_SETTINGS_H
#define TABLESHADE_SHADING_SETTINGS_H

#include <glm/mat4x4.hpp>

namespace tableshade
{

/// How s is formed for the specular look-up.
enum class SpecularModel
{
  /// The patent's: s = (N.H) / (|N| |H|), H the halfway vector between L and V.
  Halfway,
  /// VTK 9's for light kits: s = R.V, R the reflection of -L about N.
  Reflection
};

/// The shading choices that are not part of the scene.
struct ShadingSettings
{
  SpecularModel model = SpecularModel::Halfway;
  /// Local viewer: V = normalize(-position) from each surface point to the view-space origin,
  /// in parallel projection too, as VTK 9's shaders take it. Infinite viewer: V is the view
  /// direction for every pixel (OpenGL's default, VTK's headlight path).
  bool localViewer = true;
  /// VTK 9.2's headlight shader takes pow(max(1e-6, N.z), SpecularPower) whether or not the
  /// surface faces the light, so SpecularPower 0 gives the whole specular term on pixels
  /// facing away too. On: the same, for a lone headlight (AsVTK sets it).
  bool zeroPowerFacingAway = false;
};

/// What the kernel needs of the camera to rebuild view-space positions from depth.
struct ViewProjection
{
  /// View to clip coordinates (VTK: the camera's projection transform, VC -> DC), perspective
  /// or parallel.
  glm::mat4 projection{ 1.0f };
};

} // namespace tableshade

#endif
