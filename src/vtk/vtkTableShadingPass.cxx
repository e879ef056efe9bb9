// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTableShadingPass.h"

#include "CompositeStage.h"
#include "DrawTarget.h"
#include "FrameBuffer.h"
#include "GBufferStage.h"
#include "GlmConversions.h"
#include "PassNesting.h"
#include "ReadBackStage.h"
#include "RenderSteps.h"
#include "ShadingStage.h"

#include "vtkCamera.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLCamera.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLRenderer.h"
#include "vtkOpenGLState.h"
#include "vtkRenderState.h"
#include "vtk_glew.h"

#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <chrono>
#include <string>

using tableshade::rendering::CompositeStage;
using tableshade::rendering::DelegatesTo;
using tableshade::rendering::DrawAsVtkDoes;
using tableshade::rendering::FindNestingProblem;
using tableshade::rendering::GBufferStage;
using tableshade::rendering::NestingMessage;
using tableshade::rendering::NestingProblem;
using tableshade::rendering::QueryDrawFramebuffer;
using tableshade::rendering::ReadBackStage;
using tableshade::rendering::RenderSteps;
using tableshade::rendering::ShadedFrame;
using tableshade::rendering::ShadingStage;
using tableshade::rendering::ShareableDepth;
using tableshade::rendering::ToGlm;
using tableshade::rendering::UploadableColor;
using tableshade::rendering::Viewport;
using tableshade::rendering::ViewportOf;
using tableshade::rendering::VtkShadesWithTheHeadlightAlone;
using tableshade::rendering::VtkTarget;
using tableshade::rendering::WindowTarget;

namespace
{
double Milliseconds(
  std::chrono::steady_clock::time_point from, std::chrono::steady_clock::time_point to)
{
  return std::chrono::duration<double, std::milli>(to - from).count();
}

// Sets a flag for the life of a scope.
struct ScopedFlag
{
  bool& flag;
  explicit ScopedFlag(bool& f)
    : flag(f)
  {
    this->flag = true;
  }
  ~ScopedFlag() { this->flag = false; }
  ScopedFlag(const ScopedFlag&) = delete;
  ScopedFlag& operator=(const ScopedFlag&) = delete;
};
} // namespace

// The stages of a frame, each owning its state, and VTK's render steps for a pass without a
// delegate, whose opaque step calls back into RenderTableShaded.
struct vtkTableShadingPass::Internals
{
  ShadingStage Shading;
  ReadBackStage ReadBack;
  GBufferStage GBuffer;
  CompositeStage Composite;
  RenderSteps Steps;

  // Why this frame's targets could not be had (PrepareFrame), or "".
  std::string Shortage;
  // Re-entry guards: a cycle of delegates that the nesting checks cannot see must not recurse.
  bool Rendering = false;
  bool Releasing = false;
  // The arrangement of passes last refused, reported once.
  NestingProblem Refused;

  explicit Internals(vtkTableShadingPass* pass)
    : Steps([pass](const vtkRenderState* s, vtkRenderPass* geometry)
        { return pass->RenderTableShaded(s, geometry); })
  {
  }

  void Release(vtkWindow* w)
  {
    this->Composite.Release();
    this->GBuffer.Release(w);
  }

  bool PrepareFrame(const vtkRenderState* s, vtkOpenGLRenderWindow* window,
    const WindowTarget& target, const Viewport& viewport, bool ownSteps);
  // What the pass reports of the frame just shaded (its Last* getters).
  void RecordFrame(vtkTableShadingPass& pass, const ShadedFrame& result,
    std::chrono::steady_clock::time_point start, std::chrono::steady_clock::time_point drawn);
  // The props the G-buffer leaves to VTK, drawn as VTK draws them, depth-tested against the
  // composite (the skyboxes here only where they did not go first). Returns how many drew.
  int DrawLeftToVtk(
    const vtkRenderState* s, vtkOpenGLState* state, const Viewport& viewport, bool skyboxesDrawn);
};

void vtkTableShadingPass::Internals::RecordFrame(vtkTableShadingPass& pass,
  const ShadedFrame& result, std::chrono::steady_clock::time_point start,
  std::chrono::steady_clock::time_point drawn)
{
  const tableshade::PixelRect& covered = this->GBuffer.Covered();
  pass.LastShadedRegion[0] = covered.x;
  pass.LastShadedRegion[1] = covered.y;
  pass.LastShadedRegion[2] = covered.width;
  pass.LastShadedRegion[3] = covered.height;
  const bool multisampled = this->GBuffer.Samples() > 0;
  pass.LastMultisamples = this->GBuffer.Samples();
  pass.LastEdgeReadBackBytes =
    multisampled ? static_cast<vtkIdType>(this->GBuffer.Multisampled().LastSlotBytesRead()) : 0;
  pass.LastReadBackBytes =
    static_cast<vtkIdType>(this->ReadBack.BytesRead()) + pass.LastEdgeReadBackBytes;
  pass.LastEdgePixels =
    multisampled ? static_cast<vtkIdType>(this->GBuffer.Multisampled().LastEdgePixels()) : 0;
  pass.LastCoveredPixels = static_cast<vtkIdType>(result.pixels.covered);
  pass.LastLitPixels = static_cast<vtkIdType>(result.pixels.lit);
  pass.StageTimes[0] = Milliseconds(start, drawn);
  pass.StageTimes[1] = Milliseconds(result.prepared, result.read);
  pass.StageTimes[2] =
    Milliseconds(drawn, result.prepared) + Milliseconds(result.read, result.shaded);
}

int vtkTableShadingPass::Internals::DrawLeftToVtk(
  const vtkRenderState* s, vtkOpenGLState* state, const Viewport& viewport, bool skyboxesDrawn)
{
  int rendered = 0;
  if (!skyboxesDrawn && !this->GBuffer.Skyboxes().empty())
  {
    state->vtkglScissor(viewport.x, viewport.y, viewport.width, viewport.height);
    rendered += DrawAsVtkDoes(this->GBuffer.Skyboxes(), s);
  }
  if (!this->GBuffer.DrawnByVtk().empty())
  {
    state->vtkglScissor(viewport.x, viewport.y, viewport.width, viewport.height);
    rendered += DrawAsVtkDoes(this->GBuffer.DrawnByVtk(), s);
  }
  return rendered;
}

// Prepares the GPU targets and the CPU frame buffer for a frame of `viewport`'s size, and picks
// the G-buffer's depth. Returns whether that is the target's own (ShareableDepth).
bool vtkTableShadingPass::Internals::PrepareFrame(const vtkRenderState* s,
  vtkOpenGLRenderWindow* window, const WindowTarget& target, const Viewport& viewport,
  bool ownSteps)
{
  const int width = viewport.width;
  const int height = viewport.height;
  // With its own render steps the pass draws the opaque geometry where VTK would, after the
  // camera pass has cleared (or, as asked, kept) the target's depth: the G-buffer can use it.
  vtkOpenGLFramebufferObject* vtkTarget = VtkTarget(s, window, target, viewport.x, viewport.y);
  vtkTextureObject* sharedDepth = ownSteps ? ShareableDepth(vtkTarget, width, height) : nullptr;
  // The G-buffer drawn into the target's depth leaves the composite only color to write:
  // straight into the target's color texture where it has one.
  this->Composite.SetTargetColor(
    sharedDepth != nullptr ? UploadableColor(vtkTarget, target, width, height) : nullptr);
  this->Shortage = this->GBuffer.PrepareTargets(
    window, width, height, sharedDepth == nullptr && target.Copyable() ? target.depthFormat : -1);
  if (this->Shortage.empty())
  {
    this->Shortage = this->Shading.Resize(width, height);
  }
  if (this->Shortage.empty())
  {
    this->Shortage =
      this->GBuffer.PrepareDepthAndSamples(window, target, width, height, sharedDepth);
  }
  return sharedDepth != nullptr;
}

vtkStandardNewMacro(vtkTableShadingPass);

vtkTableShadingPass::vtkTableShadingPass()
  : Impl(new Internals(this))
{
}

vtkTableShadingPass::~vtkTableShadingPass()
{
  // Without a window at hand the GL objects are left to the context's destruction.
  this->Impl->Composite.Release();
}

const tableshade::FrameBuffer& vtkTableShadingPass::GetFrameBuffer() const
{
  return this->Impl->Shading.Frame();
}

void vtkTableShadingPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const char* const models[] = { "Halfway", "Reflection", "AsVTK" };
  os << indent << "SpecularModel: " << models[this->SpecularModel] << "\n";
  os << indent << "LocalViewer: " << (this->LocalViewer ? "On" : "Off") << "\n";
  os << indent << "TableResolution: " << this->TableResolution << "\n";
  os << indent << "TableRows: " << this->Impl->Shading.Frame().Table().RowCount() << "\n";
  os << indent << "LastCoveredPixels: " << this->LastCoveredPixels << "\n";
  os << indent << "LastLitPixels: " << this->LastLitPixels << "\n";
  os << indent << "LastShadedRegion: " << this->LastShadedRegion[0] << ", "
     << this->LastShadedRegion[1] << ", " << this->LastShadedRegion[2] << " x "
     << this->LastShadedRegion[3] << "\n";
  os << indent << "LastStageTimes (ms): G-buffer " << this->StageTimes[0] << ", read-back "
     << this->StageTimes[1] << ", shade " << this->StageTimes[2] << ", composite "
     << this->StageTimes[3] << "\n";
}

void vtkTableShadingPass::CheckGLError(const char* stage)
{
#ifdef TABLESHADE_CHECK_GL_ERRORS
  // Only in builds that ask for it (the sanitized long run), whatever VTK's own checks: glGetError
  // synchronizes with the driver.
  for (GLenum error = glGetError(); error != GL_NO_ERROR; error = glGetError())
  {
    vtkErrorMacro("OpenGL error 0x" << std::hex << error << std::dec << " after " << stage);
  }
#else
  (void)stage;
#endif
}

void vtkTableShadingPass::SetDelegatePass(vtkRenderPass* delegatePass)
{
  if (delegatePass == this || DelegatesTo(delegatePass, this))
  {
    vtkErrorMacro("vtkTableShadingPass cannot be its own delegate, directly or through other "
                  "passes: the delegate is left as it was.");
    return;
  }
  this->Superclass::SetDelegatePass(delegatePass);
}

void vtkTableShadingPass::RenderUnshaded(const vtkRenderState* s, bool ownSteps)
{
  this->ForgetLastFrame();
  if (this->DelegatePass != nullptr && !ownSteps)
  {
    this->DelegatePass->Render(s);
    this->NumberOfRenderedProps = this->DelegatePass->GetNumberOfRenderedProps();
    return;
  }
  this->NumberOfRenderedProps = this->Impl->Steps.Render(s, false);
}

void vtkTableShadingPass::Render(const vtkRenderState* s)
{
  vtkOpenGLClearErrorMacro();
  this->NumberOfRenderedProps = 0;
  if (this->Impl->Rendering)
  {
    vtkErrorMacro("vtkTableShadingPass was asked to render inside its own frame (a cycle of "
                  "delegates): nothing more is drawn there.");
    return;
  }
  const ScopedFlag rendering(this->Impl->Rendering);
  vtkRenderer* renderer = s->GetRenderer();
  if (renderer->GetSelector() != nullptr)
  {
    // A hardware selector numbers the props itself; only the renderer's own geometry update
    // does that, so the pass steps aside and renders as a renderer without a pass would.
    this->ForgetLastFrame();
    this->UpdateCamera(renderer);
    this->UpdateLightGeometry(renderer);
    this->UpdateLights(renderer);
    this->UpdateGeometry(renderer);
    this->NumberOfRenderedProps = renderer->GetNumberOfPropsRendered();
    return;
  }
  const NestingProblem problem = FindNestingProblem(this, this->DelegatePass, s);
  if (problem.kind != NestingProblem::None)
  {
    if (problem != this->Impl->Refused)
    {
      vtkErrorMacro(<< NestingMessage(problem));
      this->Impl->Refused = problem;
    }
    this->RenderUnshaded(s, problem.kind == NestingProblem::OwnDelegate);
    return;
  }
  this->Impl->Refused = {};
  if (this->DelegatePass == nullptr)
  {
    // VTK's steps, whose opaque step comes back to RenderTableShaded.
    this->NumberOfRenderedProps = this->Impl->Steps.Render(s, true);
  }
  else
  {
    this->NumberOfRenderedProps = this->RenderTableShaded(s, this->DelegatePass);
  }
  vtkOpenGLCheckErrorMacro("failed after Render");
}

// The frame's stages in order: the G-buffer, the read-back and the shading (overlapped, band by
// band), the composite, and then what the G-buffer leaves to VTK.
int vtkTableShadingPass::RenderTableShaded(const vtkRenderState* s, vtkRenderPass* geometry)
{
  using Clock = std::chrono::steady_clock;
  vtkOpenGLRenderer* renderer = vtkOpenGLRenderer::SafeDownCast(s->GetRenderer());
  vtkOpenGLRenderWindow* window =
    renderer ? vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow()) : nullptr;
  if (window == nullptr)
  {
    vtkErrorMacro("vtkTableShadingPass needs a vtkOpenGLRenderer in a vtkOpenGLRenderWindow.");
    return 0;
  }
  const auto nothingDrawn = [this]
  {
    this->ForgetLastFrame();
    return 0;
  };
  Internals& impl = *this->Impl;
  GBufferStage& gbuffer = impl.GBuffer;
  ShadingStage& shading = impl.Shading;
  if (gbuffer.Targets().Exist() && gbuffer.Targets().Window() != window)
  {
    if (gbuffer.Targets().Window() != nullptr)
    {
      // Its textures and framebuffers belong to the other window's context.
      vtkErrorMacro("vtkTableShadingPass holds the GPU targets of another render window: give "
                    "each render window a pass of its own. Nothing is drawn.");
      return nothingDrawn();
    }
    // Their window is gone: made anew in this one.
    impl.Release(window);
  }
  const Viewport viewport = ViewportOf(s, renderer);
  if (viewport.width <= 0 || viewport.height <= 0)
  {
    return nothingDrawn();
  }
  const bool ownSteps = geometry != this->DelegatePass;
  shading.SetTableResolution(this->TableResolution);
  // Queried while the window's draw framebuffer (the composite's target) is bound.
  const WindowTarget target = QueryDrawFramebuffer();
  const bool sharedDepth = impl.PrepareFrame(s, window, target, viewport, ownSteps);
  if (!impl.Shortage.empty())
  {
    // Released, so that the next frame (at another size, or with memory freed) tries again.
    vtkErrorMacro(<< "cannot allocate the G-buffer and frame buffer of a " << viewport.width << "x"
                  << viewport.height << " viewport (" << impl.Shortage
                  << "): the frame is not drawn.");
    impl.Release(window);
    shading.Frame().Resize(0, 0);
    return nothingDrawn();
  }
  vtkOpenGLState* state = window->GetState();

  vtkCamera* camera = renderer->GetActiveCamera();
  vtkMatrix4x4* worldToView = nullptr;
  vtkMatrix3x3* normalMatrix = nullptr;
  vtkMatrix4x4* viewToDisplay = nullptr;
  vtkMatrix4x4* worldToDisplay = nullptr;
  vtkOpenGLCamera::SafeDownCast(camera)->GetKeyMatrices(
    renderer, worldToView, normalMatrix, viewToDisplay, worldToDisplay);
  gbuffer.SortProps(s);
  const bool clearFlags = gbuffer.NextFrameClearsFlags(shading.Frame());
  gbuffer.ChooseAlphaTest(s, ownSteps);

  // The window's rectangle. A delegate clears the G-buffer, not the window: the background is
  // drawn here, before the G-buffer, whose draw touches no window color, so that the window's
  // color is there to be read before the shading starts.
  vtkOpenGLState::ScopedglViewport savedViewport(state);
  vtkOpenGLState::ScopedglScissor savedScissor(state);
  vtkOpenGLState::ScopedglEnableDisable savedScissorTest(state, GL_SCISSOR_TEST);
  state->vtkglViewport(viewport.x, viewport.y, viewport.width, viewport.height);
  state->vtkglScissor(viewport.x, viewport.y, viewport.width, viewport.height);
  state->vtkglEnable(GL_SCISSOR_TEST);
  if (!ownSteps && window->GetErase() && renderer->GetErase())
  {
    renderer->Clear();
  }
  // A floor skybox writes the depth of its floor, which must hide the surfaces below it. Where
  // the G-buffer draws against the target's depth, the skyboxes go first and the surfaces are
  // depth-tested against them; otherwise they go after the composite, depth-tested against the
  // surfaces' depth it writes.
  int rendered = 0;
  const bool skyboxesFirst = sharedDepth;
  if (skyboxesFirst)
  {
    rendered += DrawAsVtkDoes(gbuffer.Skyboxes(), s);
  }
  const tableshade::ShadingSettings settings = this->Settings(renderer);
  tableshade::ViewProjection view;
  view.projection = glm::transpose(ToGlm(viewToDisplay));
  // Decided before the draw, in which a delegate's lights pass may still move the lights (and
  // an observer switch one on).
  gbuffer.SetDrawsDepthWords(ShadingStage::ReadsDepth(renderer, settings, view));
  gbuffer.SetMatchesVtk(this->SpecularModel == AS_VTK);
  const Clock::time_point start = Clock::now();

  bool copy = false;
  state->PushFramebufferBindings();
  {
    vtkOpenGLState::ScopedglViewport savedWindowViewport(state);
    vtkOpenGLState::ScopedglScissor savedWindowScissor(state);
    vtkOpenGLState::ScopedglEnableDisable savedWindowScissorTest(state, GL_SCISSOR_TEST);
    // The G-buffer holds data, not colors to blend.
    vtkOpenGLState::ScopedglEnableDisable savedBlend(state, GL_BLEND);
    state->vtkglDisable(GL_BLEND);

    // The G-buffer stage: the ambient pass and the G-buffer in one draw of the geometry.
    gbuffer.ChooseSampleDepth(renderer, window, target, viewport);
    gbuffer.LoadTargetDepth(state, target);
    rendered += this->DrawGBuffer(s, geometry, viewport.width, viewport.height,
      !sharedDepth && !gbuffer.LoadsSampleDepth(), clearFlags);
    this->CheckGLError("drawing the G-buffer");
    // The props' rectangle, from bounds the draw has brought up to date. The key matrices (the
    // very ones the mappers use) are stored transposed for OpenGL.
    const tableshade::PixelRect& covered =
      gbuffer.FindCovered(glm::transpose(ToGlm(worldToDisplay)), viewport.width, viewport.height);
    if (gbuffer.Samples() > 0)
    {
      gbuffer.Classify(window, shading.Frame().FrameTag());
      this->CheckGLError("classifying the G-buffer's samples");
    }
    const Clock::time_point drawn = Clock::now();
    const CompositeStage::Choice composite =
      impl.Composite.Choose(renderer, window, target, viewport, gbuffer, sharedDepth);
    copy = composite.copy;
    shading.SetBackground(composite.background);
    impl.ReadBack.SetWindowColor(composite.readWindowColor, target, viewport.x, viewport.y);

    // The read-back and shading stages: the runner's other threads shade each band while this
    // one reads the next.
    impl.ReadBack.Begin(gbuffer, shading.Frame(), shading.Kernel());
    ShadedFrame result =
      shading.ShadeWhileReading(renderer, camera, settings, view, covered, impl.ReadBack);
    if (gbuffer.Samples() > 0)
    {
      result.pixels += shading.ShadeEdgeSurfaces(window, gbuffer.Multisampled());
      result.shaded = Clock::now();
      this->CheckGLError("shading the G-buffer's other samples");
    }
    if (shading.Kernel().ReadsDepth() && !gbuffer.DrawsDepthWords())
    {
      vtkWarningMacro("A light became positional while the G-buffer was drawn: this frame "
                      "shades it with the depth words of an earlier frame, the next with its own.");
    }
    this->CheckGLError("reading the G-buffer back");
    impl.RecordFrame(*this, result, start, drawn);
  }
  state->PopFramebufferBindings();
  const Clock::time_point compositeStart = Clock::now();

  // The composite stage: color and depth into the window.
  const tableshade::PixelRect& covered = gbuffer.Covered();
  if (!covered.Empty())
  {
    state->vtkglScissor(
      viewport.x + covered.x, viewport.y + covered.y, covered.width, covered.height);
    impl.Composite.Composite(window, copy, viewport.x, viewport.y, gbuffer, shading.Frame());
  }
  this->CheckGLError("compositing");
  this->StageTimes[3] = Milliseconds(compositeStart, Clock::now());

  return rendered + impl.DrawLeftToVtk(s, state, viewport, skyboxesFirst);
}

// Draws the G-buffer inside the pass's own PreRender() and PostRender(), which give the props
// the pass's shader hooks. Returns how many props were drawn.
int vtkTableShadingPass::DrawGBuffer(const vtkRenderState* s, vtkRenderPass* geometry, int width,
  int height, bool clearDepth, bool clearFlags)
{
  vtkRenderState gbufferState(s->GetRenderer());
  this->Impl->GBuffer.BeginDraw(s, gbufferState, width, height, clearDepth, clearFlags);
  this->PreRender(&gbufferState);
  geometry->Render(&gbufferState);
  const int rendered = geometry->GetNumberOfRenderedProps();
  this->PostRender(&gbufferState);
  this->Impl->GBuffer.EndDraw(this->Impl->Shading.Frame());
  return rendered;
}

void vtkTableShadingPass::ForgetLastFrame()
{
  this->LastCoveredPixels = 0;
  this->LastLitPixels = 0;
  this->LastMultisamples = 0;
  this->LastReadBackBytes = 0;
  this->LastEdgeReadBackBytes = 0;
  this->LastEdgePixels = 0;
  std::fill_n(this->LastShadedRegion, 4, 0);
}

tableshade::ShadingSettings vtkTableShadingPass::Settings(vtkRenderer* renderer) const
{
  tableshade::ShadingSettings settings;
  if (this->SpecularModel == AS_VTK)
  {
    const bool headlightPath = VtkShadesWithTheHeadlightAlone(renderer);
    settings.model =
      headlightPath ? tableshade::SpecularModel::Halfway : tableshade::SpecularModel::Reflection;
    settings.localViewer = !headlightPath;
    settings.zeroPowerFacingAway = headlightPath;
    return settings;
  }
  settings.model = this->SpecularModel == REFLECTION ? tableshade::SpecularModel::Reflection
                                                     : tableshade::SpecularModel::Halfway;
  settings.localViewer = this->LocalViewer;
  return settings;
}

void vtkTableShadingPass::ReleaseGraphicsResources(vtkWindow* w)
{
  if (this->Impl->Releasing)
  {
    return; // reached again through a cycle of delegates
  }
  const ScopedFlag releasing(this->Impl->Releasing);
  this->Superclass::ReleaseGraphicsResources(w);
  this->Impl->Steps.ReleaseGraphicsResources(w);
  // Another window whose renderer shares the pass (its first render releases its renderers'
  // resources) holds none of the targets: they live in the context of the targets' window.
  vtkOpenGLRenderWindow* targetsWindow = this->Impl->GBuffer.Targets().Window();
  if (w == nullptr || targetsWindow == nullptr || w == targetsWindow)
  {
    this->Impl->Release(w);
  }
}

bool vtkTableShadingPass::PreReplaceShaderValues(
  std::string&, std::string&, std::string& fragmentShader, vtkAbstractMapper* mapper, vtkProp*)
{
  this->Impl->GBuffer.MarkShaders(fragmentShader, mapper);
  return true;
}

bool vtkTableShadingPass::PostReplaceShaderValues(std::string& vertexShader,
  std::string& geometryShader, std::string& fragmentShader, vtkAbstractMapper* mapper,
  vtkProp* prop)
{
  this->Impl->GBuffer.WriteShaders(vertexShader, geometryShader, fragmentShader, mapper, prop);
  return true;
}

vtkMTimeType vtkTableShadingPass::GetShaderStageMTime()
{
  return this->Impl->GBuffer.ShaderStageMTime();
}

bool vtkTableShadingPass::SetShaderParameters(
  vtkShaderProgram* program, vtkAbstractMapper* mapper, vtkProp* prop, vtkOpenGLVertexArrayObject*)
{
  this->Impl->GBuffer.SetShaderParameters(program, mapper, prop, this->Impl->Shading.Frame());
  return true;
}
