// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkTableShadingPass
 * @brief   Shades opaque geometry the way US patent 5,659,671 does: ambient on the GPU, diffuse
 *          and table-driven specular on the CPU.
 *
 * The opaque geometry is drawn once into an offscreen framebuffer with several render targets:
 * the ambient color only (the "initially rendered surfaces"), the per-fragment view-space
 * normal (normalised and flipped for back faces, as VTK does), the diffuse color (scalar
 * colors, lookup tables and per-actor colors included), the specular color and power, and
 * depth. That G-buffer is read back into a CPU tableshade::FrameBuffer, where every light of
 * the renderer adds its diffuse term and its specular term s^n, looked up in a
 * tableshade::SpecularTable indexed by s and n. The result is composited back into the render
 * window, color and depth, so that what VTK draws afterwards is depth-tested against it: as a
 * copy of the covered rectangle where the window's framebuffer allows (single-sampled, one
 * RGBA8 color buffer, a depth cleared this frame; an upload straight into VTK's color texture
 * where the G-buffer was drawn against that framebuffer's own depth), else by a quad writing
 * gl_FragDepth.
 *
 * Surfaces VTK draws without lighting, and physically based ones (VTK's PBR interpolation is
 * not the Phong model the table computes), keep VTK's own color.
 *
 * The CPU shading runs on vtkSMPTools' threads; with the STDThread back end (which in VTK 9.2
 * starts threads for every vtkSMPTools::For) on a pool of as many threads owned by the pass,
 * which shade each band of the read-back while the next is read.
 *
 * Usage in a VTK application:
 * @code
 * vtkNew<vtkTableShadingPass> pass;
 * renderer->SetPass(pass);
 * @endcode
 * With no delegate the pass runs VTK's standard steps itself (camera, lights, opaque,
 * translucent, volumes, overlays), table-shading only the opaque step: translucent geometry,
 * volumes and 2D overlays are drawn by VTK afterwards, over the composited image. With a
 * delegate (as vtkImageProcessingPass hosts, e.g. ParaView's image-processing slot), everything
 * the delegate draws is captured and table-shaded.
 *
 * While a vtkHardwareSelector renders, the pass steps aside and VTK draws as usual, so picking
 * keeps working.
 *
 * @sa vtkSSAOPass vtkRenderStepsPass
 */
#ifndef vtkTableShadingPass_h
#define vtkTableShadingPass_h

#include "vtkImageProcessingPass.h"
#include "vtkTableShadeRenderingModule.h" // for export macro

#include <memory> // for std::unique_ptr
#include <string> // for std::string

class vtkCameraPass;
class vtkLightsPass;
class vtkOpenGLFramebufferObject;
class vtkOpenGLQuadHelper;
class vtkOpenGLRenderWindow;
class vtkOverlayPass;
class vtkRenderPassCollection;
class vtkSequencePass;
class vtkTextureObject;
class vtkTranslucentPass;
class vtkVolumetricPass;
namespace tableshade
{
class FrameBuffer;
struct ShadingSettings;
}

class VTKTABLESHADERENDERING_EXPORT vtkTableShadingPass : public vtkImageProcessingPass
{
public:
  static vtkTableShadingPass* New();
  vtkTypeMacro(vtkTableShadingPass, vtkImageProcessingPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum SpecularModels
  {
    /// The patent's halfway vector between the light and the viewer (default).
    HALFWAY = 0,
    /// The reflection vector, as VTK 9 shades light kits; still through the table.
    REFLECTION = 1,
    /// As VTK 9 shades each frame: with a lone headlight the halfway vector and an infinite
    /// viewer, otherwise the reflection vector and a local viewer (LocalViewer is not used).
    AS_VTK = 2
  };

  ///@{
  /**
   * How the specular look-up's s is formed. Default HALFWAY.
   */
  vtkSetClampMacro(SpecularModel, int, HALFWAY, AS_VTK);
  vtkGetMacro(SpecularModel, int);
  void SetSpecularModelToHalfway() { this->SetSpecularModel(HALFWAY); }
  void SetSpecularModelToReflection() { this->SetSpecularModel(REFLECTION); }
  void SetSpecularModelToAsVTK() { this->SetSpecularModel(AS_VTK); }
  ///@}

  ///@{
  /**
   * Local viewer (default on): the vector to the viewer is normalize(-position) from each
   * surface point in view coordinates, as VTK's light-kit shading takes it, in parallel
   * projection too. Off: the view direction everywhere, as VTK's headlight-only shading and
   * OpenGL's default.
   */
  vtkSetMacro(LocalViewer, bool);
  vtkGetMacro(LocalViewer, bool);
  vtkBooleanMacro(LocalViewer, bool);
  ///@}

  ///@{
  /**
   * Intervals per row of the table's octave form, rounded up to a power of two; default 1024.
   * More intervals make specular powers below 1, and CPUs without AVX2, more accurate (the
   * README's "The table" gives the error bounds).
   */
  vtkSetClampMacro(TableResolution, int, 16, 65536);
  vtkGetMacro(TableResolution, int);
  ///@}

  ///@{
  /**
   * Milliseconds the last frame spent in each stage: drawing the G-buffer, reading it back,
   * shading on the CPU, and compositing into the window. -1 before the first frame. Where
   * vtkSMPTools runs STDThread on several threads, the other threads shade each band of the
   * read-back as it arrives: the read-back time then includes that shading, and the shade time
   * is what is left after the last band.
   */
  double GetLastGBufferTime() const { return this->StageTimes[0]; }
  double GetLastReadBackTime() const { return this->StageTimes[1]; }
  double GetLastShadeTime() const { return this->StageTimes[2]; }
  double GetLastCompositeTime() const { return this->StageTimes[3]; }
  ///@}

  /**
   * Number of pixels the last frame table-shaded (covered by opaque geometry).
   */
  vtkGetMacro(LastCoveredPixels, vtkIdType);

  /**
   * Number of the last frame's covered pixels of surfaces drawn with lighting, which the
   * kernel shaded with the lights (whether or not one reaches them). The others keep the
   * color VTK gives unlit surfaces.
   */
  vtkGetMacro(LastLitPixels, vtkIdType);

  /**
   * The samples a pixel of the last frame's G-buffer held: those of a multisampled target
   * (VTK's default window), or 0 for a single-sampled one.
   */
  vtkGetMacro(LastMultisamples, int);

  /**
   * Bytes the last frame read back from the GPU: the G-buffer's words of the shaded region
   * and, multisampled, the other surfaces of its edge pixels, of which
   * GetLastEdgeReadBackBytes() is the part.
   */
  vtkGetMacro(LastReadBackBytes, vtkIdType);
  vtkGetMacro(LastEdgeReadBackBytes, vtkIdType);

  /**
   * Multisampled: the last frame's edge pixels, whose samples show more than one surface (or
   * whose first sample shows none), each shaded once a surface. 0 single-sampled.
   */
  vtkGetMacro(LastEdgePixels, vtkIdType);

  /**
   * The part of the viewport the last frame read back, shaded and composited: x, y,
   * width and height in viewport pixels, the props' bounding boxes projected (the whole viewport
   * when a prop has no bounds or reaches behind the eye).
   */
  vtkGetVector4Macro(LastShadedRegion, int);

  void Render(const vtkRenderState* s) override;
  void ReleaseGraphicsResources(vtkWindow* w) override;

  /**
   * The pass that draws what is table-shaded (see the class description). The pass itself, or
   * one that hands the drawing back to it, is refused with an error. A delegate that draws the
   * geometry through shader hooks of its own (vtkSSAOPass, vtkValuePass,
   * vtkHiddenLineRemovalPass, vtkLightingMapPass, another table pass), or an image of it (any
   * vtkImageProcessingPass: tone mapping, a framebuffer pass), cannot fill the G-buffer, nor can
   * the pass work inside such a hook pass: the frame is then drawn as without the table pass,
   * with one error for the arrangement.
   */
  void SetDelegatePass(vtkRenderPass* delegatePass) override;

  ///@{
  /**
   * Shader hooks through which the mappers write the G-buffer.
   */
  bool PreReplaceShaderValues(std::string& vertexShader, std::string& geometryShader,
    std::string& fragmentShader, vtkAbstractMapper* mapper, vtkProp* prop) override;
  bool PostReplaceShaderValues(std::string& vertexShader, std::string& geometryShader,
    std::string& fragmentShader, vtkAbstractMapper* mapper, vtkProp* prop) override;
  bool SetShaderParameters(vtkShaderProgram* program, vtkAbstractMapper* mapper, vtkProp* prop,
    vtkOpenGLVertexArrayObject* VAO = nullptr) override;
  ///@}

  /**
   * Changes when the shaders the mappers built for the G-buffer must be rebuilt: the pass drops
   * VTK's alpha test where it cannot fire, and keeps it while a prop is forced opaque.
   */
  vtkMTimeType GetShaderStageMTime() override;

  /**
   * The CPU frame buffer of the last frame (the G-buffer as read back, and the shaded output).
   * Only the flags of GetLastShadedRegion() belong to the last frame; the surface words only
   * between the covered columns of each band of it (tableshade::CoveredColumns), which hold
   * every covered pixel, and the depth words there only when the shading needed them
   * (positional lights; tableshade::ShadingKernel::ReadsDepth()).
   */
#ifndef __VTK_WRAP__ // a core type: C++ only
  const tableshade::FrameBuffer& GetFrameBuffer() const;
#endif

protected:
  vtkTableShadingPass();
  ~vtkTableShadingPass() override;

  int SpecularModel = HALFWAY;
  bool LocalViewer = true;
  int TableResolution = 1024;
  double StageTimes[4] = { -1.0, -1.0, -1.0, -1.0 };
  vtkIdType LastCoveredPixels = 0;
  vtkIdType LastLitPixels = 0;
  int LastMultisamples = 0;
  vtkIdType LastReadBackBytes = 0;
  vtkIdType LastEdgeReadBackBytes = 0;
  vtkIdType LastEdgePixels = 0;
  int LastShadedRegion[4] = { 0, 0, 0, 0 };

private:
  vtkTableShadingPass(const vtkTableShadingPass&) = delete;
  void operator=(const vtkTableShadingPass&) = delete;

  // Draws, reads back, shades and composites the opaque geometry of `s`, which `geometry`
  // draws: the pass's frame, called by Render() with a delegate, else by the internal opaque
  // step. Returns how many props were drawn.
  int RenderTableShaded(const vtkRenderState* s, vtkRenderPass* geometry);
  // Reports the GL errors raised since the last check, in builds that define
  // TABLESHADE_CHECK_GL_ERRORS.
  void CheckGLError(const char* stage);
  // A frame that table-shades nothing leaves no figures of the one before.
  void ForgetLastFrame();
  // The frame of `s` as VTK draws it without the table pass: through the delegate, or, with
  // `ownSteps`, the pass's standard steps unshaded.
  void RenderUnshaded(const vtkRenderState* s, bool ownSteps);
  tableshade::ShadingSettings Settings(vtkRenderer* renderer) const;
  int DrawGBuffer(const vtkRenderState* s, vtkRenderPass* geometry, int width, int height,
    bool clearDepth, bool clearFlags);

  struct Internals;
  std::unique_ptr<Internals> Impl;
};

#endif
