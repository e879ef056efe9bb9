// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPVRenderViewWithTableShading
 * @brief   ParaView's render view with its geometry shaded by vtkTableShadingPass.
 *
 * The view is a vtkPVRenderView whose geometry pass, the one vtkPVSynchronizedRenderer places
 * after ParaView's own camera pass, is a vtkTableShadingPass without a delegate. That slot is
 * chosen over the image-processing slot because with several ranks IceT runs the geometry pass
 * on every rank, inside its draw callback, and composites what that pass leaves in the frame
 * buffer (color and depth), while the image-processing pass only sees the composited color
 * image: the G-buffer (normals, materials) exists only where the geometry is drawn. So each
 * rank table-shades its own piece, writes depth with it, and IceT's depth compositing stays
 * correct; in client-server mode the server does the same before its image is sent.
 *
 * The pass runs VTK's standard steps itself (lights, opaque, translucent, volumes, overlays),
 * table-shading the opaque step; every light of the renderer (ParaView's light kit, the
 * headlight, additional lights) goes through the table. While a hardware selector renders
 * (ParaView's selection) the pass steps aside.
 *
 * TableShading off gives the view back ParaView's default geometry pass, so the view then
 * renders exactly as a "RenderView".
 */
#ifndef vtkPVRenderViewWithTableShading_h
#define vtkPVRenderViewWithTableShading_h

#include "vtkNew.h" // for vtkNew
#include "vtkPVRenderView.h"
#include "vtkTableShadingViewsModule.h" // for export macro

#include <string> // for std::string

class vtkTableShadingPass;

class VTKTABLESHADINGVIEWS_EXPORT vtkPVRenderViewWithTableShading : public vtkPVRenderView
{
public:
  static vtkPVRenderViewWithTableShading* New();
  vtkTypeMacro(vtkPVRenderViewWithTableShading, vtkPVRenderView);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * On (default): the geometry is table-shaded. Off: ParaView's default geometry pass.
   */
  void SetTableShading(bool enable);
  vtkGetMacro(TableShading, bool);
  ///@}

  ///@{
  /**
   * Forwarded to vtkTableShadingPass: the specular model (0 halfway, the patent's and the
   * default; 1 reflection, as VTK shades several lights), the viewer (local: from each point to
   * the eye) and the intervals per table row.
   */
  void SetSpecularModel(int model);
  int GetSpecularModel();
  void SetLocalViewer(bool local);
  bool GetLocalViewer();
  void SetTableResolution(int resolution);
  int GetTableResolution();
  ///@}

  /**
   * Pixels the last frame of this process table-shaded (0 before the first frame, while the
   * switch is off, and on a process that drew nothing).
   */
  int GetTableShadedPixels();

  ///@{
  /**
   * While table shading is on, ambient occlusion (SSAO) and hidden line removal are not
   * applied: ParaView applies them around its own geometry pass, which the table-shading pass
   * replaces (FXAA and tone mapping are applied: the pass runs FXAA where VTK does). A render
   * with either switched on warns once (again when the set changes); switch TableShading off
   * to use them.
   */
  void StillRender() override;
  void InteractiveRender() override;
  ///@}

  /**
   * Kept here too: vtkPVRenderView gives no getter for it.
   */
  void SetUseHiddenLineRemoval(bool use) override;

#ifndef __VTK_WRAP__
  /**
   * The pass, for C++ callers that want its timings or frame buffer.
   */
  vtkTableShadingPass* GetTableShadingPass();
#endif

protected:
  vtkPVRenderViewWithTableShading();
  ~vtkPVRenderViewWithTableShading() override;

  bool TableShading = true;

private:
  void WarnOfUnappliedSettings();
  // The names of the unapplied settings last warned of ("" for none).
  std::string Unapplied;
  bool HiddenLineRemoval = false;

private:
  vtkPVRenderViewWithTableShading(const vtkPVRenderViewWithTableShading&) = delete;
  void operator=(const vtkPVRenderViewWithTableShading&) = delete;

  vtkNew<vtkTableShadingPass> Pass;
};

#endif
