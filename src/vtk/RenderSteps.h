// SPDX-License-Identifier: BSD-3-Clause
// Internal to TableShade::Rendering: VTK's standard render steps, which the pass runs itself when
// it has no delegate, with the opaque step handed to the table shading.
#ifndef TABLESHADE_RENDER_STEPS_H
#define TABLESHADE_RENDER_STEPS_H

#include "vtkNew.h"

#include <functional>
#include <vector>

class vtkCameraPass;
class vtkProp;
class vtkRenderPass;
class vtkRenderState;
class vtkSequencePass;
class vtkTableShadingOpaqueStep;
class vtkWindow;

namespace tableshade::rendering
{

/// What the opaque step hands the opaque geometry to: table-shades what `geometry` draws of `s`
/// and returns how many props were drawn.
using TableShadedDraw = std::function<int(const vtkRenderState* s, vtkRenderPass* geometry)>;

/// The steps vtkRenderStepsPass chains (camera, lights, opaque, translucent, volumes, overlays),
/// with FXAA where vtkOpenGLRenderer applies it. Only the opaque step is table-shaded: what the
/// others draw lands over the composited image, as VTK draws it.
class RenderSteps
{
public:
  explicit RenderSteps(TableShadedDraw tableShaded);
  ~RenderSteps();
  RenderSteps(const RenderSteps&) = delete;
  RenderSteps& operator=(const RenderSteps&) = delete;

  /// Runs the steps for `s`: the opaque one table-shaded, or as VTK draws it without
  /// `tableShaded` (and always while a hardware selector renders). Returns how many props were
  /// drawn.
  int Render(const vtkRenderState* s, bool tableShaded);
  void ReleaseGraphicsResources(vtkWindow* w);

private:
  vtkNew<vtkCameraPass> Camera;
  vtkNew<vtkSequencePass> Steps;
  vtkNew<vtkTableShadingOpaqueStep> Opaque;
};

/// Draws `props` into the bound framebuffer as vtkOpaquePass would; returns how many drew. For
/// the props the G-buffer leaves to VTK (GBufferStage::SortProps).
int DrawAsVtkDoes(const std::vector<vtkProp*>& props, const vtkRenderState* s);

} // namespace tableshade::rendering

#endif
