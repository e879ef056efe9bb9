// SPDX-License-Identifier: BSD-3-Clause
// Internal to TableShade::Rendering: the pass's CPU stage, diffuse and table-driven specular
// for every light of the renderer.
#ifndef TABLESHADE_SHADING_STAGE_H
#define TABLESHADE_SHADING_STAGE_H

#include "FrameBuffer.h"
#include "Light.h"
#include "PixelRect.h"
#include "SMPTaskRunner.h"
#include "ShadedPixels.h"
#include "ShadingKernel.h"
#include "ShadingSettings.h"

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

class vtkCamera;
class vtkOpenGLRenderWindow;
class vtkRenderer;

namespace tableshade::rendering
{

class MultisampledGBuffer;
class ReadBackStage;

/// A frame's read-back and shading: the pixels shaded, and when the kernel was prepared, the
/// last band read and the last shaded.
struct ShadedFrame
{
  tableshade::ShadedPixels pixels;
  std::chrono::steady_clock::time_point prepared;
  std::chrono::steady_clock::time_point read;
  std::chrono::steady_clock::time_point shaded;
};

/// The shading stage: the CPU frame buffer the G-buffer is read back into and shaded in, the
/// kernel, the renderer's lights as the kernel takes them, and the threads that shade.
class ShadingStage
{
public:
  /// Sizes the frame buffer to the viewport; returns why it could not be had, or "".
  std::string Resize(int width, int height);
  void SetTableResolution(int resolution) { this->Frame_.SetTableResolution(resolution); }
  /// What the uncovered pixels of the shaded rectangle take (the copy composite's choice).
  void SetBackground(std::optional<std::uint32_t> rgba8) { this->Kernel_.SetBackground(rgba8); }

  /// Whether this frame's shading reads the depth words, known before the draw: the renderer's
  /// lights are taken as positional when any is, switched on or not (code run during the draw
  /// may switch one on).
  static bool ReadsDepth(vtkRenderer* renderer, const tableshade::ShadingSettings& settings,
    const tableshade::ViewProjection& view);

  /// Prepares the lights and the kernel, then shades `covered` band by band as `readBack`
  /// (begun for this frame) reads the G-buffer into the frame buffer on this thread.
  ShadedFrame ShadeWhileReading(vtkRenderer* renderer, vtkCamera* camera,
    const tableshade::ShadingSettings& settings, const tableshade::ViewProjection& view,
    const tableshade::PixelRect& covered, ReadBackStage& readBack);
  /// Multisampled: gathers, reads back and shades the edge pixels' other surfaces. Returns the
  /// pixels whose first sample shows no surface they covered, and lit.
  tableshade::ShadedPixels ShadeEdgeSurfaces(
    vtkOpenGLRenderWindow* window, MultisampledGBuffer& multisampled);

  tableshade::FrameBuffer& Frame() { return this->Frame_; }
  const tableshade::FrameBuffer& Frame() const { return this->Frame_; }
  const tableshade::ShadingKernel& Kernel() const { return this->Kernel_; }

private:
  // The renderer's lights in view coordinates, as vtkOpenGLRenderer hands them to its shaders.
  void CollectLights(vtkRenderer* renderer, vtkCamera* camera);

  tableshade::FrameBuffer Frame_;
  tableshade::ShadingKernel Kernel_;
  std::vector<tableshade::Light> Lights;
  SMPTaskRunner Runner;
};

/// Whether VTK 9's mappers take their headlight path for `renderer`'s lights (its lighting
/// complexity 1, as vtkOpenGLRenderer::UpdateLights counts it): a light switched on, a
/// headlight, and no other light switched on, no light of another type met before it, and no
/// positional light at all.
bool VtkShadesWithTheHeadlightAlone(vtkRenderer* renderer);

} // namespace tableshade::rendering

#endif
