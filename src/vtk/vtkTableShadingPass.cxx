// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTableShadingPass.h"

#include "CoveredColumns.h"
#include "DrawTarget.h"
#include "FrameBuffer.h"
#include "GBufferShaders.h"
#include "GlmConversions.h"
#include "MultisampledGBuffer.h"
#include "PassNesting.h"
#include "PixelRowLayout.h"
#include "ProjectedBounds.h"
#include "PropBoundsCache.h"
#include "RenderSteps.h"
#include "SMPTaskRunner.h"
#include "ShadingKernel.h"
#include "WindowColorBands.h"

#include "vtkActor.h"
#include "vtkAssembly.h"
#include "vtkCamera.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLCamera.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLPolyDataMapper.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderUtilities.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLRenderer.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLVertexBufferObjectGroup.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProp.h"
#include "vtkProp3DCollection.h"
#include "vtkPropAssembly.h"
#include "vtkPropCollection.h"
#include "vtkProperty.h"
#include "vtkRenderState.h"
#include "vtkShaderProgram.h"
#include "vtkShaderProperty.h"
#include "vtkSkybox.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"
#include "vtkTimeStamp.h"
#include "vtkWeakPointer.h"
#include "vtk_glew.h"

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <memory>
#include <new>
#include <optional>
#include <string>
#include <vector>

using tableshade::rendering::DelegatesTo;
using tableshade::rendering::DepthWordTarget;
using tableshade::rendering::DrawAsVtkDoes;
using tableshade::rendering::FindNestingProblem;
using tableshade::rendering::FlagsTarget;
using tableshade::rendering::GBufferShaderOptions;
using tableshade::rendering::MarkGBufferSites;
using tableshade::rendering::MultisampledGBuffer;
using tableshade::rendering::NestingProblem;
using tableshade::rendering::ProjectedBounds;
using tableshade::rendering::PropBoundsCache;
using tableshade::rendering::QueryDrawFramebuffer;
using tableshade::rendering::RenderSteps;
using tableshade::rendering::ScopedRowLayout;
using tableshade::rendering::ShareableDepth;
using tableshade::rendering::SMPTaskRunner;
using tableshade::rendering::SurfaceTarget;
using tableshade::rendering::TargetCount;
using tableshade::rendering::ToGlm;
using tableshade::rendering::ToVec3;
using tableshade::rendering::UploadableColor;
using tableshade::rendering::VtkTarget;
using tableshade::rendering::WindowColorBands;
using tableshade::rendering::WindowTarget;
using tableshade::rendering::WriteGBuffer;

namespace
{
// How many bands the G-buffer is read back in at most, each shaded while the next is read.
// llvmpipe's 1080p bunny, read-back plus shade: one band 2.5-3.8 ms, 8 bands 2.0-2.7 ms, 16
// about 0.1 ms less than 8 and more no better (bench/RESULTS.md); a band costs 4 to 9 GL calls
// (the window's colour and the depth are read only when needed).
constexpr int ReadBands = 16;

// Whether `prop` is an actor forced opaque, or holds one among its parts (assemblies nest).
// Walks the parts' collections as they are: no path objects, nothing allocated.
bool HoldsForcedOpaqueActor(vtkProp* prop)
{
  if (vtkActor* actor = vtkActor::SafeDownCast(prop))
  {
    return actor->GetForceOpaque();
  }
  vtkCollection* parts = nullptr;
  if (vtkAssembly* assembly = vtkAssembly::SafeDownCast(prop))
  {
    parts = assembly->GetParts();
  }
  else if (vtkPropAssembly* propAssembly = vtkPropAssembly::SafeDownCast(prop))
  {
    parts = propAssembly->GetParts();
  }
  if (parts == nullptr)
  {
    return false;
  }
  vtkCollectionSimpleIterator it;
  parts->InitTraversal(it);
  while (vtkObject* part = parts->GetNextItemAsObject(it))
  {
    if (HoldsForcedOpaqueActor(vtkProp::SafeDownCast(part)))
    {
      return true;
    }
  }
  return false;
}

// The G-buffer's first `count` targets as the draw buffers, GL_NONE for the others. Draw buffers
// are the bound framebuffer's own state, which VTK's cache does not follow across bindings
// (measured: vtkOpenGLFramebufferObject::ActivateDrawBuffers(1) after 3 targets left all 3 on),
// so GL is told every time; the cache is given the same list, for VTK's own later calls.
void DrawIntoTargets(vtkOpenGLState* state, unsigned int count)
{
  unsigned int buffers[TargetCount];
  for (unsigned int i = 0; i < TargetCount; ++i)
  {
    buffers[i] = i < count ? GL_COLOR_ATTACHMENT0 + i : GL_NONE;
  }
  state->vtkglDrawBuffers(TargetCount, buffers);
  glDrawBuffers(TargetCount, buffers);
}

// Whether `framebuffer` is the draw framebuffer now: a delegate may draw some props into a
// framebuffer of its own, whose draw buffers are not the pass's to set.
bool IsDrawFramebuffer(vtkOpenGLState* state, vtkOpenGLFramebufferObject* framebuffer)
{
  unsigned int binding = 0;
  unsigned int buffer = 0;
  state->GetCurrentDrawFramebufferState(binding, buffer);
  return binding == framebuffer->GetFBOIndex();
}

// Whether `prop` is an actor that draws lines or points: a wireframe or points representation,
// edges or vertices shown, or line or vertex cells in its polygonal mapper's input. llvmpipe
// rasterises multisampled lines and points into the G-buffer's integer targets wider than
// into VTK's colour target (measured: 172/255 against VTK's own image), so in multisampled
// frames VTK draws them itself, after the composite, depth-tested against its surfaces.
bool DrawsLinesOrPoints(vtkProp* prop)
{
  vtkActor* actor = vtkActor::SafeDownCast(prop);
  if (actor == nullptr)
  {
    return false;
  }
  vtkProperty* property = actor->GetProperty();
  if (property->GetRepresentation() != VTK_SURFACE || property->GetEdgeVisibility() ||
      property->GetVertexVisibility())
  {
    return true;
  }
  vtkPolyDataMapper* mapper = vtkPolyDataMapper::SafeDownCast(actor->GetMapper());
  vtkPolyData* input = mapper != nullptr ? mapper->GetInput() : nullptr;
  if (input == nullptr && mapper != nullptr && mapper->GetNumberOfInputConnections(0) > 0 &&
      mapper->GetInputDataObject(0, 0) == nullptr)
  {
    // Before its first draw the mapper has no input yet: the pipeline runs now rather than in
    // the draw (once; composite inputs are not polygonal data and are taken as surfaces).
    mapper->Update();
    input = mapper->GetInput();
  }
  return input != nullptr && (input->GetNumberOfLines() > 0 || input->GetNumberOfVerts() > 0);
}

// Whether the renderer holds a positional light, switched on or not: code run during the draw
// (an observer, a delegate's lights pass) may switch a light on, and CollectLights then takes it.
bool AnyPositionalLight(vtkRenderer* renderer)
{
  vtkLightCollection* lights = renderer->GetLights();
  vtkCollectionSimpleIterator it;
  lights->InitTraversal(it);
  while (vtkLight* light = lights->GetNextLight(it))
  {
    if (light->GetPositional())
    {
      return true;
    }
  }
  return false;
}

// Whether VTK 9's mappers take their headlight path for `renderer`'s lights (its lighting
// complexity 1, as vtkOpenGLRenderer::UpdateLights counts it): a light switched on, a
// headlight, and no other light switched on, no light of another type met before it, and no
// positional light at all.
bool VtkShadesWithTheHeadlightAlone(vtkRenderer* renderer)
{
  int complexity = 0;
  int count = 0;
  vtkLightCollection* lights = renderer->GetLights();
  vtkCollectionSimpleIterator it;
  lights->InitTraversal(it);
  while (vtkLight* light = lights->GetNextLight(it))
  {
    if (light->GetSwitch())
    {
      ++count;
      complexity = std::max(complexity, 1);
    }
    if (complexity == 1 && (count > 1 || !light->LightTypeIsHeadlight()))
    {
      complexity = 2;
    }
    if (light->GetPositional())
    {
      return false;
    }
  }
  return complexity == 1;
}

// What the error says of a refused arrangement of passes.
std::string NestingMessage(const tableshade::rendering::NestingProblem& problem)
{
  using tableshade::rendering::NestingProblem;
  switch (problem.kind)
  {
    case NestingProblem::OwnDelegate:
      return "vtkTableShadingPass is its own delegate through other passes: the frame is drawn "
             "as VTK draws without a delegate, not table-shaded.";
    case NestingProblem::UnsuitableDelegate:
      return std::string("vtkTableShadingPass hands the drawing to a ") +
             problem.other->GetClassName() +
             ", which draws an image of what it renders, or through shader hooks of its own, "
             "not the surfaces the G-buffer captures: the delegate draws the frame, not "
             "table-shaded.";
    case NestingProblem::InsideHookPass:
    default:
      return std::string("vtkTableShadingPass is drawn inside a ") + problem.other->GetClassName() +
             ", whose shader hooks the G-buffer's cannot share: the frame is drawn as VTK draws "
             "it, not table-shaded.";
  }
}

// The shader rewrites read VTK's own generated code; code an application adds through the
// prop's shader property (ParaView's Shader Replacements too) can change colours or alpha in
// ways they cannot see, so they stand aside for it.
bool HasUserShaderCode(vtkProp* prop)
{
  vtkShaderProperty* shaders = prop != nullptr ? prop->GetShaderProperty() : nullptr;
  return shaders != nullptr &&
         (shaders->HasVertexShaderCode() || shaders->HasFragmentShaderCode() ||
           shaders->HasGeometryShaderCode() || shaders->GetNumberOfShaderReplacements() > 0);
}

// Whether the renderer's clear, which the opaque step draws over, left one solid colour in its
// viewport: vtkOpenGLRenderer's own Clear() (a subclass may draw a background of its own)
// erasing the colour (both erase flags on, the renderer not transparent), with neither a
// gradient nor a textured background. The pass's own camera pass clears so before its opaque
// step (only then can the G-buffer share the target's depth and upload into its colour).
bool ClearsToOneColour(vtkRenderer* renderer, vtkRenderWindow* window)
{
  return std::strcmp(renderer->GetClassName(), "vtkOpenGLRenderer") == 0 && window->GetErase() &&
         renderer->GetErase() && !renderer->Transparent() && !renderer->GetGradientBackground() &&
         !renderer->GetTexturedBackground();
}

// The clear colour as the driver stored it in the target: its pixel at the viewport's origin.
// Nothing is drawn into the target's colour between the clear and the composite (the G-buffer
// has targets of its own), so every pixel of the viewport holds it.
std::uint32_t StoredClearColour(const WindowTarget& target, int originX, int originY)
{
  const WindowColorBands window(true, target, originX, originY);
  return window.ReadPixel(0, 0);
}

struct Viewport
{
  int x = 0;
  int y = 0;
  int width = 0;
  int height = 0;
};

// A frame's read-back and shading: the pixels shaded, and when the kernel was prepared, the last
// band read and the last shaded.
struct ShadedFrame
{
  tableshade::ShadedPixels pixels;
  std::chrono::steady_clock::time_point prepared;
  std::chrono::steady_clock::time_point read;
  std::chrono::steady_clock::time_point shaded;
};

// The renderer's viewport in the framebuffer it is drawn into: its origin there, and its size.
// An enclosing pass's framebuffer holds the viewport alone, from its origin (as
// vtkFramebufferPass and vtkSSAOPass lay theirs out).
Viewport ViewportOf(const vtkRenderState* s, vtkRenderer* renderer)
{
  Viewport viewport;
  if (s->GetFrameBuffer() == nullptr)
  {
    renderer->GetTiledSizeAndOrigin(&viewport.width, &viewport.height, &viewport.x, &viewport.y);
  }
  else
  {
    int size[2] = { 0, 0 };
    s->GetWindowSize(size);
    viewport.width = size[0];
    viewport.height = size[1];
  }
  return viewport;
}

double Milliseconds(std::chrono::steady_clock::time_point from,
  std::chrono::steady_clock::time_point to)
{
  return std::chrono::duration<double, std::milli>(to - from).count();
}

const char* const CompositeShader = R"(
//VTK::System::Dec
in vec2 texCoord;
uniform sampler2D shadedColor;
uniform sampler2D shadedDepth;
//VTK::Output::Dec
void main()
{
  float depth = texture(shadedDepth, texCoord).r;
  if (depth >= 1.0)
  {
    discard;
  }
  gl_FragData[0] = texture(shadedColor, texCoord);
  gl_FragDepth = depth;
}
)";

} // namespace

struct vtkTableShadingPass::Internals
{
  tableshade::FrameBuffer Frame;
  tableshade::ShadingKernel Kernel;
  std::vector<tableshade::Light> Lights;
  // This frame's props that the G-buffer draws (the render state's, skyboxes left out), and its
  // skyboxes.
  std::vector<vtkProp*> GBufferProps;
  std::vector<vtkProp*> Skyboxes;
  // This multisampled frame's props that draw lines or points: left to VTK, drawn after the
  // composite (DrawsLinesOrPoints).
  std::vector<vtkProp*> LinesAndPoints;
  SMPTaskRunner Runner;
  // The G-buffer's rows read back so far this frame, and when ReadTargets read the last.
  tableshade::RowGate Gate;
  std::chrono::steady_clock::time_point ReadDone;
  // The G-buffer words ReadTargets read this frame, in bytes.
  std::size_t BytesRead = 0;
  // This frame's: whether ReadTargets reads the window's colour too, from where.
  bool ReadWindowColor = false;
  WindowTarget Window;
  int WindowOrigin[2] = { 0, 0 };
  // This frame's: the colour texture of the target whose depth the G-buffer shares, or null.
  vtkTextureObject* TargetColor = nullptr;

  vtkSmartPointer<vtkOpenGLFramebufferObject> GBuffer;
  vtkSmartPointer<vtkTextureObject> Targets[TargetCount];
  vtkSmartPointer<vtkTextureObject> Depth;
  vtkSmartPointer<vtkTextureObject> Shaded;
  // The shaded colour and the G-buffer's depth, the copy composite's source.
  vtkSmartPointer<vtkOpenGLFramebufferObject> CompositeSource;
  vtkOpenGLQuadHelper* Quad = nullptr; // the drawn composite
  int Width = 0;
  int Height = 0;
  // The G-buffer of a multisampled target, drawn in this frame when Samples > 0.
  MultisampledGBuffer Multisampled;
  int Samples = 0;
  // This frame's: whether the multisampled G-buffer's depth starts as the target's (which was
  // not cleared) and whether the composite copies it back (ChooseSampleDepth).
  bool LoadSampleDepth = false;
  bool CopySampleDepth = false;
  // The sample count last found unsupported, reported once.
  int UnsupportedSamples = 0;

  // The framebuffer this frame's geometry draws into.
  vtkOpenGLFramebufferObject* DrawnGBuffer() const
  {
    return this->Samples > 0 ? this->Multisampled.DrawFramebuffer() : this->GBuffer.Get();
  }
  // The one its single-sampled words are read back from.
  vtkOpenGLFramebufferObject* ReadGBuffer() const
  {
    return this->Samples > 0 ? this->Multisampled.ReadFramebuffer() : this->GBuffer.Get();
  }

  // VTK's standard render steps, run when the pass has no delegate.
  RenderSteps Steps;

  explicit Internals(vtkTableShadingPass* pass)
    : Steps([pass](const vtkRenderState* s, vtkRenderPass* geometry)
        { return pass->RenderTableShaded(s, geometry); })
  {
  }

  void Release(vtkWindow* w)
  {
    delete this->Quad;
    this->Quad = nullptr;
    this->Multisampled.Release(w);
    this->Samples = 0;
    static_assert(TargetCount == 3, "every G-buffer target is released below");
    for (auto* texture :
      { &this->Targets[0], &this->Targets[1], &this->Targets[2], &this->Depth, &this->Shaded })
    {
      if (*texture)
      {
        (*texture)->ReleaseGraphicsResources(w);
      }
      *texture = nullptr;
    }
    for (auto* framebuffer : { &this->GBuffer, &this->CompositeSource })
    {
      if (*framebuffer)
      {
        (*framebuffer)->ReleaseGraphicsResources(w);
      }
      *framebuffer = nullptr;
    }
    this->Width = 0;
    this->Height = 0;
    this->FlagsCleared = false;
    this->TargetsWindow = nullptr;
  }

  // The G-buffer draws against `depth`: its own target, or the one of the framebuffer it is
  // composited into (ShareableDepth), which then needs neither a clear nor a copy.
  void AttachDepth(vtkTextureObject* depth)
  {
    if (depth != this->GBuffer->GetDepthAttachmentAsTextureObject())
    {
      this->GBuffer->AddDepthAttachment(depth);
    }
  }

  // False while the G-buffer draws against the target's depth.
  bool HasOwnDepth() { return this->GBuffer->GetDepthAttachmentAsTextureObject() == this->Depth; }

  vtkSmartPointer<vtkTextureObject> MakeTexture(vtkOpenGLRenderWindow* window)
  {
    auto texture = vtkSmartPointer<vtkTextureObject>::New();
    texture->SetContext(window);
    texture->SetMinificationFilter(vtkTextureObject::Nearest);
    texture->SetMagnificationFilter(vtkTextureObject::Nearest);
    texture->SetWrapS(vtkTextureObject::ClampToEdge);
    texture->SetWrapT(vtkTextureObject::ClampToEdge);
    return texture;
  }

  // Creates the GPU targets on first use and resizes them when the viewport's size changes. The
  // depth target takes the window's depth format where a copy can use it (windowDepth >= 0).
  // Returns why the targets or the CPU frame buffer could not be had (out of memory), or "".
  std::string PrepareTargets(vtkOpenGLRenderWindow* window, int width, int height, int windowDepth)
  {
    const int depthFormat = windowDepth >= 0 ? windowDepth : this->DepthFormat;
    const bool resized = width != this->Width || height != this->Height;
    const bool allocated = !this->GBuffer || resized || depthFormat != this->DepthFormat;
    if (!this->GBuffer)
    {
      const int components[TargetCount] = { 4, 1, 1 };
      const unsigned int formats[TargetCount][2] = {
        { GL_RGBA32UI, GL_RGBA_INTEGER }, { GL_R32UI, GL_RED_INTEGER }, { GL_R32UI, GL_RED_INTEGER }
      };
      for (unsigned int i = 0; i < TargetCount; ++i)
      {
        this->Targets[i] = this->MakeTexture(window);
        this->Targets[i]->SetInternalFormat(formats[i][0]);
        this->Targets[i]->SetFormat(formats[i][1]);
        this->Targets[i]->SetDataType(GL_UNSIGNED_INT);
        this->Targets[i]->Allocate2D(width, height, components[i], VTK_UNSIGNED_INT);
      }
      this->Depth = this->MakeTexture(window);
      this->Depth->AllocateDepth(width, height, depthFormat);
      this->DepthFormat = depthFormat;
      this->Shaded = this->MakeTexture(window);
      this->Shaded->Allocate2D(width, height, 4, VTK_UNSIGNED_CHAR);
      this->TargetsWindow = window;
      this->GBuffer = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
      this->GBuffer->SetContext(window);
      window->GetState()->PushFramebufferBindings();
      this->GBuffer->Bind();
      for (unsigned int i = 0; i < TargetCount; ++i)
      {
        this->GBuffer->AddColorAttachment(i, this->Targets[i]);
      }
      this->GBuffer->AddDepthAttachment(this->Depth);
      this->CompositeSource = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
      this->CompositeSource->SetContext(window);
      this->CompositeSource->Bind();
      this->CompositeSource->AddColorAttachment(0, this->Shaded);
      this->CompositeSource->AddDepthAttachment(this->Depth);
      window->GetState()->PopFramebufferBindings();
    }
    else
    {
      if (depthFormat != this->DepthFormat)
      {
        // AllocateDepth keeps a format once set: forget it first.
        this->Depth->ResetFormatAndType();
        this->Depth->AllocateDepth(width, height, depthFormat);
        this->DepthFormat = depthFormat;
      }
      else if (resized)
      {
        this->Depth->Resize(width, height);
      }
      if (resized)
      {
        for (auto& target : this->Targets)
        {
          target->Resize(width, height);
        }
        this->Shaded->Resize(width, height);
      }
    }
    if (resized)
    {
      this->FlagsCleared = false;
    }
    this->Width = width;
    this->Height = height;
    if (const char* incomplete = allocated ? this->IncompleteTarget(window) : nullptr)
    {
      return std::string("its GPU targets are incomplete, ") + incomplete;
    }
    try
    {
      this->Frame.Resize(width, height);
    }
    catch (const std::bad_alloc&)
    {
      return "the CPU frame buffer: out of memory";
    }
    return "";
  }

  // What GL says of the first incomplete framebuffer, or null. A texture GL could not allocate
  // storage for (GL_OUT_OF_MEMORY, which vtkTextureObject only logs) leaves its framebuffer
  // incomplete.
  const char* IncompleteTarget(vtkOpenGLRenderWindow* window)
  {
    const char* problem = nullptr;
    window->GetState()->PushFramebufferBindings();
    for (vtkOpenGLFramebufferObject* framebuffer :
      { this->GBuffer.Get(), this->CompositeSource.Get() })
    {
      framebuffer->Bind(GL_DRAW_FRAMEBUFFER);
      const char* status = nullptr;
      if (!vtkOpenGLFramebufferObject::GetFrameBufferStatus(GL_DRAW_FRAMEBUFFER, status))
      {
        problem = status;
        break;
      }
    }
    window->GetState()->PopFramebufferBindings();
    return problem;
  }

  bool PrepareFrame(const vtkRenderState* s,
    vtkOpenGLRenderWindow* window,
    const WindowTarget& target,
    const Viewport& viewport,
    bool ownSteps);
  void SortProps(const vtkRenderState* s);
  void ChooseSampleDepth(vtkRenderer* renderer,
    vtkRenderWindow* window,
    const WindowTarget& target,
    const Viewport& viewport);
  void PrepareSamples(vtkOpenGLRenderWindow* window,
    const WindowTarget& target,
    int width,
    int height);
  bool NextFrameClearsFlags();
  void ChooseAlphaTest(const vtkRenderState* s, bool ownSteps);
  const tableshade::PixelRect& FindCovered(const glm::mat4& worldToDisplay, int width, int height);
  bool ChooseComposite(vtkRenderer* renderer,
    vtkRenderWindow* window,
    const WindowTarget& target,
    const Viewport& viewport,
    bool sharedDepth);
  static void ReadTargets(void* context, int);
  ShadedFrame ReadBackAndShade(vtkRenderer* renderer,
    vtkCamera* camera,
    const tableshade::ShadingSettings& settings,
    const tableshade::ViewProjection& view);
  void CollectLights(vtkRenderer* renderer, vtkCamera* camera);
  void CompositeInto(vtkOpenGLRenderWindow* window, bool copy, int originX, int originY);
  void CopyInto(vtkOpenGLState* state, int originX, int originY);
  void DrawInto(vtkOpenGLRenderWindow* window);

  // The part of the viewport the opaque props can cover (their projected bounds): only it is
  // read back, shaded, uploaded and composited.
  tableshade::PixelRect Covered;
  PropBoundsCache BoundsOfProps;
  // The depth target's vtkTextureObject format.
  int DepthFormat = vtkTextureObject::Float32;
  // The window whose context holds the targets. Weak: a window destroyed while the pass was
  // not on its renderers leaves targets that belong to no context any more.
  vtkWeakPointer<vtkOpenGLRenderWindow> TargetsWindow;
  // Why this frame's targets could not be had (PrepareTargets), or "".
  std::string Shortage;
  // False until the flags target has been cleared since it was (re)allocated.
  bool FlagsCleared = false;
  // This frame's: whether the G-buffer draw writes the depth-word target. Whenever the kernel
  // reads the depth words (ShadingKernel::ReadsDepth), it does.
  bool DrawsDepthWords = true;
  // Whether the shaders built now may drop VTK's alpha test (DropAlphaTestOfOpaqueProps):
  // only for the pass's own opaque step, while no actor (assembly parts included) is forced
  // opaque. ShaderStage changes with it, so that the mappers rebuild their shaders.
  bool DropAlphaTest = false;
  vtkTimeStamp ShaderStage;
  // Re-entry guards: a cycle of delegates that the nesting checks cannot see must not recurse.
  bool Rendering = false;
  bool Releasing = false;
  // The arrangement of passes last refused, reported once.
  tableshade::rendering::NestingProblem Refused;
};

namespace
{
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

vtkStandardNewMacro(vtkTableShadingPass);

vtkTableShadingPass::vtkTableShadingPass()
  : Impl(new Internals(this))
{
}

vtkTableShadingPass::~vtkTableShadingPass()
{
  // Without a window at hand the GL objects are left to the context's destruction.
  delete this->Impl->Quad;
}

const tableshade::FrameBuffer& vtkTableShadingPass::GetFrameBuffer() const
{
  return this->Impl->Frame;
}

void vtkTableShadingPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const char* const models[] = { "Halfway", "Reflection", "AsVTK" };
  os << indent << "SpecularModel: " << models[this->SpecularModel] << "\n";
  os << indent << "LocalViewer: " << (this->LocalViewer ? "On" : "Off") << "\n";
  os << indent << "TableResolution: " << this->TableResolution << "\n";
  os << indent << "TableRows: " << this->Impl->Frame.Table().RowCount() << "\n";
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
  // Only in builds that ask for it: glGetError synchronises with the driver.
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
  if (this->Impl->GBuffer && this->Impl->TargetsWindow != window)
  {
    if (this->Impl->TargetsWindow != nullptr)
    {
      // Its textures and framebuffers belong to the other window's context.
      vtkErrorMacro("vtkTableShadingPass holds the GPU targets of another render window: give "
                    "each render window a pass of its own. Nothing is drawn.");
      return nothingDrawn();
    }
    // Their window is gone: made anew in this one.
    this->Impl->Release(window);
  }
  const Viewport viewport = ViewportOf(s, renderer);
  if (viewport.width <= 0 || viewport.height <= 0)
  {
    return nothingDrawn();
  }
  const bool ownSteps = geometry != this->DelegatePass;
  this->Impl->Frame.SetTableResolution(this->TableResolution);
  // Queried while the window's draw framebuffer (the composite's target) is bound.
  const WindowTarget target = QueryDrawFramebuffer();
  const bool sharedDepth = this->Impl->PrepareFrame(s, window, target, viewport, ownSteps);
  if (!this->Impl->Shortage.empty())
  {
    // Released, so that the next frame (at another size, or with memory freed) tries again.
    vtkErrorMacro(<< "cannot allocate the G-buffer and frame buffer of a " << viewport.width << "x"
                  << viewport.height << " viewport (" << this->Impl->Shortage
                  << "): the frame is not drawn.");
    this->Impl->Release(window);
    this->Impl->Frame.Resize(0, 0);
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
  this->Impl->SortProps(s);
  const bool clearFlags = this->Impl->NextFrameClearsFlags();
  this->Impl->ChooseAlphaTest(s, ownSteps);

  // The window's rectangle. A delegate clears the G-buffer, not the window: the background is
  // drawn here, before the G-buffer, whose draw touches no window colour, so that the window's
  // colour is there to be read before the shading starts.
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
  // A floor skybox writes the depth of its floor, which must hide the surfaces below it. Where the
  // G-buffer draws against the target's depth, the skyboxes go first and the surfaces are
  // depth-tested against them; otherwise they go after the composite, depth-tested against the
  // surfaces' depth it writes (a sphere or cube sky lies at the far plane and shows only where
  // nothing is covered).
  int rendered = 0;
  const bool skyboxesFirst = sharedDepth;
  if (skyboxesFirst)
  {
    rendered += DrawAsVtkDoes(this->Impl->Skyboxes, s);
  }
  const tableshade::ShadingSettings settings = this->Settings(renderer);
  tableshade::ViewProjection view;
  view.projection = glm::transpose(ToGlm(viewToDisplay));
  // The depth words are drawn only for a frame whose shading reads them: decided before the
  // draw, in which a delegate's lights pass may still move the lights (and an observer switch
  // one on), by which lights are positional.
  this->Impl->DrawsDepthWords =
    tableshade::ShadingKernel::ReadsDepth(AnyPositionalLight(renderer), settings, view);
  const Clock::time_point start = Clock::now();

  bool copy = false;
  state->PushFramebufferBindings();
  {
    vtkOpenGLState::ScopedglViewport savedWindowViewport(state);
    vtkOpenGLState::ScopedglScissor savedWindowScissor(state);
    vtkOpenGLState::ScopedglEnableDisable savedWindowScissorTest(state, GL_SCISSOR_TEST);
    // The G-buffer holds data, not colours to blend.
    vtkOpenGLState::ScopedglEnableDisable savedBlend(state, GL_BLEND);
    state->vtkglDisable(GL_BLEND);

    // 1. The ambient pass and the G-buffer, in one draw of the geometry.
    this->Impl->ChooseSampleDepth(renderer, window, target, viewport);
    if (this->Impl->LoadSampleDepth)
    {
      this->Impl->Multisampled.LoadDepth(state, target.drawFramebuffer);
    }
    rendered += this->DrawGBuffer(s,
      geometry,
      viewport.width,
      viewport.height,
      !sharedDepth && !this->Impl->LoadSampleDepth,
      clearFlags);
    // The props' rectangle, from bounds the draw has brought up to date. The key matrices (the
    // very ones the mappers use) are stored transposed for OpenGL.
    const tableshade::PixelRect& covered = this->Impl->FindCovered(
      glm::transpose(ToGlm(worldToDisplay)), viewport.width, viewport.height);
    if (this->Impl->Samples > 0)
    {
      this->Impl->Multisampled.Classify(
        window, covered, this->Impl->Frame.FrameTag(), this->Impl->DrawsDepthWords);
      this->CheckGLError("classifying the G-buffer's samples");
    }
    const Clock::time_point drawn = Clock::now();
    this->LastShadedRegion[0] = covered.x;
    this->LastShadedRegion[1] = covered.y;
    this->LastShadedRegion[2] = covered.width;
    this->LastShadedRegion[3] = covered.height;
    copy = this->Impl->ChooseComposite(renderer, window, target, viewport, sharedDepth);

    // 2. and 3. Read-back into the CPU frame buffer, band by band, and diffuse and
    // table-driven specular for every light on the CPU: the runner's other threads shade each
    // band while this one reads the next.
    ShadedFrame result = this->Impl->ReadBackAndShade(renderer, camera, settings, view);
    if (this->Impl->Samples > 0)
    {
      result.pixels += this->Impl->Multisampled.ShadeExtraRecords(window,
        this->Impl->Kernel,
        this->Impl->Frame.Table(),
        this->Impl->Runner,
        this->Impl->Kernel.ReadsDepth());
      result.shaded = Clock::now();
      this->CheckGLError("shading the G-buffer's other samples");
    }
    if (this->Impl->Kernel.ReadsDepth() && !this->Impl->DrawsDepthWords)
    {
      vtkWarningMacro("A light became positional while the G-buffer was drawn: this frame "
                      "shades it with the depth words of an earlier frame, the next with its own.");
    }
    this->CheckGLError("reading the G-buffer back");
    this->LastMultisamples = this->Impl->Samples;
    this->LastEdgeReadBackBytes =
      this->Impl->Samples > 0 ? static_cast<vtkIdType>(this->Impl->Multisampled.LastSlotBytesRead())
                              : 0;
    this->LastReadBackBytes =
      static_cast<vtkIdType>(this->Impl->BytesRead) + this->LastEdgeReadBackBytes;
    this->LastEdgePixels = this->Impl->Samples > 0
                             ? static_cast<vtkIdType>(this->Impl->Multisampled.LastEdgePixels())
                             : 0;
    this->LastCoveredPixels = static_cast<vtkIdType>(result.pixels.covered);
    this->LastLitPixels = static_cast<vtkIdType>(result.pixels.lit);
    this->StageTimes[0] = Milliseconds(start, drawn);
    this->StageTimes[1] = Milliseconds(result.prepared, result.read);
    this->StageTimes[2] =
      Milliseconds(drawn, result.prepared) + Milliseconds(result.read, result.shaded);
  }
  state->PopFramebufferBindings();
  const Clock::time_point compositeStart = Clock::now();

  // 4. Composite colour and depth into the window.
  const tableshade::PixelRect& covered = this->Impl->Covered;
  if (!covered.Empty())
  {
    state->vtkglScissor(
      viewport.x + covered.x, viewport.y + covered.y, covered.width, covered.height);
    this->Impl->CompositeInto(window, copy, viewport.x, viewport.y);
  }
  this->CheckGLError("compositing");
  this->StageTimes[3] = Milliseconds(compositeStart, Clock::now());
  if (!skyboxesFirst && !this->Impl->Skyboxes.empty())
  {
    state->vtkglScissor(viewport.x, viewport.y, viewport.width, viewport.height);
    rendered += DrawAsVtkDoes(this->Impl->Skyboxes, s);
  }
  if (!this->Impl->LinesAndPoints.empty())
  {
    state->vtkglScissor(viewport.x, viewport.y, viewport.width, viewport.height);
    rendered += DrawAsVtkDoes(this->Impl->LinesAndPoints, s);
  }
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
    return settings;
  }
  settings.model = this->SpecularModel == REFLECTION ? tableshade::SpecularModel::Reflection
                                                     : tableshade::SpecularModel::Halfway;
  settings.localViewer = this->LocalViewer;
  return settings;
}

// Draws the G-buffer, width x height from its origin: binds it, clears what
// needs clearing (its own depth, and the flags when the frame tags start over), and has
// `geometry` draw the G-buffer's props into it. Returns how many props were drawn.
int vtkTableShadingPass::DrawGBuffer(const vtkRenderState* s,
  vtkRenderPass* geometry,
  int width,
  int height,
  bool clearDepth,
  bool clearFlags)
{
  vtkOpenGLFramebufferObject* gbuffer = this->Impl->DrawnGBuffer();
  vtkOpenGLState* state = gbuffer->GetContext()->GetState();
  gbuffer->Bind();
  // StartNonOrtho records the targets' size, which a delegate's camera pass reads
  // (vtkRenderState::GetWindowSize); the viewport and enables it sets are set here anyway.
  const int* lastSize = gbuffer->GetLastSize();
  if (lastSize[0] != width || lastSize[1] != height)
  {
    gbuffer->StartNonOrtho(width, height);
  }
  // The window's viewport and scissor are in window coordinates; the G-buffer holds this
  // renderer's viewport alone. Only the covered rectangle is used, but whole-target clears
  // are the fast ones (llvmpipe measured 4K G-buffer stages of 33 ms scissored, 30 ms whole).
  state->vtkglViewport(0, 0, width, height);
  state->vtkglScissor(0, 0, width, height);
  state->vtkglEnable(GL_SCISSOR_TEST);
  state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  if (clearDepth)
  {
    state->vtkglClearDepth(1.0);
    state->vtkglDepthMask(GL_TRUE);
    state->vtkglClear(GL_DEPTH_BUFFER_BIT);
  }
  // Flags of earlier frames' tags mark the background, zero words (tag 0) too; the surface
  // and depth-word targets need no clearing.
  if (clearFlags)
  {
    DrawIntoTargets(state, TargetCount);
    const GLuint background[4] = { 0, 0, 0, 0 };
    glClearBufferuiv(GL_COLOR, FlagsTarget, background);
  }
  // Until a polygonal mapper draws (SetShaderParameters), only the surface target is a draw
  // buffer: a delegate's glClear, undefined on integer targets, cannot touch the other targets.
  DrawIntoTargets(state, 1);
  // A state naming the G-buffer, so that a delegate's camera pass draws into its origin.
  std::vector<vtkProp*>& props = this->Impl->GBufferProps;
  vtkRenderState gbufferState(s->GetRenderer());
  gbufferState.SetPropArrayAndCount(props.data(), static_cast<int>(props.size()));
  gbufferState.SetRequiredKeys(s->GetRequiredKeys());
  gbufferState.SetFrameBuffer(gbuffer);
  this->PreRender(&gbufferState);
  geometry->Render(&gbufferState);
  const int rendered = geometry->GetNumberOfRenderedProps();
  this->PostRender(&gbufferState);
  glFinish();
  this->CheckGLError("drawing the G-buffer");
  return rendered;
}

// Prepares the GPU targets and the CPU frame buffer for a frame of `viewport`'s size, and picks
// the G-buffer's depth. Returns whether that is the target's own (ShareableDepth).
bool vtkTableShadingPass::Internals::PrepareFrame(const vtkRenderState* s,
  vtkOpenGLRenderWindow* window,
  const WindowTarget& target,
  const Viewport& viewport,
  bool ownSteps)
{
  const int width = viewport.width;
  const int height = viewport.height;
  // With its own render steps the pass draws the opaque geometry where VTK would, after the
  // camera pass has cleared (or, as asked, kept) the target's depth: the G-buffer can use it.
  vtkOpenGLFramebufferObject* vtkTarget = VtkTarget(s, window, target, viewport.x, viewport.y);
  vtkTextureObject* sharedDepth = ownSteps ? ShareableDepth(vtkTarget, width, height) : nullptr;
  // The G-buffer drawn into the target's depth leaves the composite only colour to write:
  // straight into the target's colour texture where it has one.
  this->TargetColor =
    sharedDepth != nullptr ? UploadableColor(vtkTarget, target, width, height) : nullptr;
  this->Shortage = this->PrepareTargets(
    window, width, height, sharedDepth == nullptr && target.Copyable() ? target.depthFormat : -1);
  if (this->Shortage.empty())
  {
    this->AttachDepth(sharedDepth != nullptr ? sharedDepth : this->Depth.Get());
    this->PrepareSamples(window, target, width, height);
  }
  return sharedDepth != nullptr;
}

// A multisampled target gets a multisampled G-buffer of as many samples, where the GL has them;
// otherwise the single-sampled one, whose composite writes all samples of a pixel alike.
void vtkTableShadingPass::Internals::PrepareSamples(vtkOpenGLRenderWindow* window,
  const WindowTarget& target,
  int width,
  int height)
{
  const int targetSamples = target.samples;
  const int lastSamples = this->Samples;
  this->Samples = MultisampledGBuffer::SupportedSamples(targetSamples);
  if (this->Samples != lastSamples)
  {
    // The G-buffer drawn now is another than last frame's: its flags hold tags of frames the
    // other was drawn in, which come round again.
    this->FlagsCleared = false;
  }
  if (targetSamples > 1 && this->Samples == 0)
  {
    if (this->UnsupportedSamples != targetSamples)
    {
      vtkGenericWarningMacro(
        "vtkTableShadingPass: a target of "
        << targetSamples
        << " samples is shaded single-sampled (the GL holds fewer samples in integer or depth "
           "textures, or more than 8 are asked): its edges are not antialiased.");
      this->UnsupportedSamples = targetSamples;
    }
    return;
  }
  if (this->Samples == 0)
  {
    return;
  }
  vtkTextureObject* const targets[TargetCount] = {
    this->Targets[0], this->Targets[1], this->Targets[2]
  };
  std::string problem;
  if (this->Multisampled.Prepare(
        window, width, height, this->Samples, target.depthFormat, targets, problem))
  {
    // A new multisampled flags target holds no tags yet.
    this->FlagsCleared = false;
  }
  if (!problem.empty())
  {
    this->Shortage = problem;
  }
}

// A multisampled target's depth and the G-buffer's pass sample for sample between identical
// rectangles: where the viewport starts at the target's origin and the formats agree (the
// G-buffer took the target's, PrepareSamples). There the G-buffer starts from the target's
// depth where that was not cleared, and the composite copies it back; elsewhere the composite
// writes each sample's depth, depth-tested against the target's.
void vtkTableShadingPass::Internals::ChooseSampleDepth(vtkRenderer* renderer,
  vtkRenderWindow* window,
  const WindowTarget& target,
  const Viewport& viewport)
{
  const bool copyable =
    this->Samples > 0 && target.depthFormat >= 0 && viewport.x == 0 && viewport.y == 0;
  const bool cleared =
    window->GetErase() && renderer->GetErase() && !renderer->GetPreserveDepthBuffer();
  this->CopySampleDepth = copyable;
  this->LoadSampleDepth = copyable && !cleared;
}

// A skybox draws through an actor and mapper of its own, which a render pass's shader hooks do
// not reach: in the G-buffer it would write VTK's colour into the integer surface target and
// no flags. It is left out of the G-buffer and drawn into the target as VTK draws it.
void vtkTableShadingPass::Internals::SortProps(const vtkRenderState* s)
{
  this->GBufferProps.clear();
  this->Skyboxes.clear();
  this->LinesAndPoints.clear();
  for (int i = 0; i < s->GetPropArrayCount(); ++i)
  {
    vtkProp* prop = s->GetPropArray()[i];
    if (vtkSkybox::SafeDownCast(prop) != nullptr)
    {
      this->Skyboxes.push_back(prop);
    }
    else if (this->Samples > 0 && DrawsLinesOrPoints(prop))
    {
      this->LinesAndPoints.push_back(prop);
    }
    else
    {
      this->GBufferProps.push_back(prop);
    }
  }
}

// Takes this frame's tag (GBufferPacking.h). Returns whether the flags target must be cleared:
// only when the targets are new or the tags have run out (NextFrameTag() then clears the CPU
// words itself).
bool vtkTableShadingPass::Internals::NextFrameClearsFlags()
{
  if (!this->FlagsCleared)
  {
    this->Frame.ClearInputs();
    this->FlagsCleared = true;
    return true;
  }
  return !this->Frame.NextFrameTag();
}

// VTK does not rebuild a shader when ForceOpaque changes: the stage time makes it.
void vtkTableShadingPass::Internals::ChooseAlphaTest(const vtkRenderState* s, bool ownSteps)
{
  bool forcedOpaque = false;
  for (int i = 0; i < s->GetPropArrayCount() && !forcedOpaque; ++i)
  {
    forcedOpaque = HoldsForcedOpaqueActor(s->GetPropArray()[i]);
  }
  const bool dropAlphaTest = ownSteps && !forcedOpaque;
  if (dropAlphaTest != this->DropAlphaTest)
  {
    this->DropAlphaTest = dropAlphaTest;
    this->ShaderStage.Modified();
  }
}

const tableshade::PixelRect& vtkTableShadingPass::Internals::FindCovered(
  const glm::mat4& worldToDisplay,
  int width,
  int height)
{
  this->Covered = ProjectedBounds(this->GBufferProps.data(),
    static_cast<int>(this->GBufferProps.size()),
    this->BoundsOfProps,
    worldToDisplay,
    width,
    height);
  return this->Covered;
}

// Chooses this frame's composite and what the read-back takes for it. Returns whether it is the
// copy composite, which writes the whole rectangle's colour: the window's own pixels where
// nothing is covered (read back with the G-buffer). A shared depth already holds the surfaces'
// depth; otherwise the G-buffer's is copied too, which holds 1.0 where nothing is covered, as
// the window does once vtkOpenGLRenderer::Clear() has cleared it (unless the depth is
// preserved). PrepareTargets gave the G-buffer's depth the target's format.
bool vtkTableShadingPass::Internals::ChooseComposite(vtkRenderer* renderer,
  vtkRenderWindow* window,
  const WindowTarget& target,
  const Viewport& viewport,
  bool sharedDepth)
{
  const bool copy = !this->Covered.Empty() &&
                    (sharedDepth || (target.Copyable() && window->GetErase() &&
                                      renderer->GetErase() && !renderer->GetPreserveDepthBuffer()));
  // The copy composite writes the uncovered pixels of the rectangle too. They keep the
  // window's colour, read under every band, unless the kernel can fill them with the one
  // colour the clear left there. Only for the direct upload, whose target is linear RGBA8
  // (UploadableColor): the pixel read back is then the very word the upload writes.
  const std::optional<std::uint32_t> background =
    copy && this->TargetColor != nullptr && this->Skyboxes.empty() &&
        ClearsToOneColour(renderer, window)
      ? std::optional<std::uint32_t>(StoredClearColour(target, viewport.x, viewport.y))
      : std::nullopt;
  this->Kernel.SetBackground(background);
  this->ReadWindowColor = copy && !background;

  this->Window = target;
  this->WindowOrigin[0] = viewport.x;
  this->WindowOrigin[1] = viewport.y;
  return copy;
}

// The lights and the kernel prepared, the G-buffer read back band by band while the runner's
// threads shade each band read.
ShadedFrame vtkTableShadingPass::Internals::ReadBackAndShade(vtkRenderer* renderer,
  vtkCamera* camera,
  const tableshade::ShadingSettings& settings,
  const tableshade::ViewProjection& view)
{
  this->CollectLights(renderer, camera);
  this->Kernel.Prepare(this->Frame, this->Lights, settings, view);
  ShadedFrame result;
  result.prepared = std::chrono::steady_clock::now();
  result.pixels = this->Kernel.ShadeWhile(
    this->Frame, this->Runner, this->Covered, this->Gate, &Internals::ReadTargets, this);
  result.read = this->ReadDone;
  result.shaded = std::chrono::steady_clock::now();
  return result;
}

// The G-buffer's targets, covered rectangle only, straight into the frame buffer's packed
// storage, in bands of whole kernel tasks, each opened to the shading threads as it arrives: the
// flags of the whole band, then the surface words (and the depth words, when the shading reads
// them) between the band's covered columns; with each band the window's own colour under it,
// where the composite needs it, into the output.
void vtkTableShadingPass::Internals::ReadTargets(void* context, int)
{
  auto* self = static_cast<Internals*>(context);
  self->Multisampled.Slots().Clear(self->Samples, self->Multisampled.SlotCapacity());
  self->BytesRead = 0;
  const tableshade::PixelRect& r = self->Covered;
  if (!r.Empty())
  {
    const ScopedRowLayout layout(
      self->GBuffer->GetContext()->GetState(), ScopedRowLayout::Read, self->Width);
    // Within the bands the read buffer changes by glReadBuffer itself and ends as this call
    // set it, so VTK's record of it (the state's and the framebuffer's) stays true without a
    // state call per band: VTK builds that check the state after every call (Debian's do)
    // allocate in each.
    self->ReadGBuffer()->ActivateReadBuffer(SurfaceTarget);
    const WindowColorBands windowColor(
      self->ReadWindowColor, self->Window, self->WindowOrigin[0], self->WindowOrigin[1]);
    const bool readDepth = self->Kernel.ReadsDepth();
    constexpr int Task = tableshade::ShadingKernel::RowsPerTask;
    const int tasks = (r.height + Task - 1) / Task;
    const int bandRows = Task * ((tasks + ReadBands - 1) / ReadBands);
    // An integer target's pixels of `part` into `plane`, `words` a pixel; it stays the read
    // buffer.
    const auto readTarget = [self](unsigned int target,
                              const tableshade::PixelRect& part,
                              GLenum format,
                              std::size_t words,
                              std::uint32_t* plane)
    {
      glReadBuffer(GL_COLOR_ATTACHMENT0 + target);
      if (!part.Empty())
      {
        self->BytesRead += static_cast<std::size_t>(part.Area()) * words * sizeof(std::uint32_t);
        const std::size_t first = static_cast<std::size_t>(part.y) * self->Width + part.x;
        glReadPixels(
          part.x, part.y, part.width, part.height, format, GL_UNSIGNED_INT, plane + words * first);
      }
    };
    for (int y = r.y; y < r.y + r.height; y += bandRows)
    {
      const int rows = std::min(bandRows, r.y + r.height - y);
      const tableshade::PixelRect band{ r.x, y, r.width, rows };
      windowColor.Read(band, self->Frame.Output(), self->Width);
      readTarget(FlagsTarget, band, GL_RED_INTEGER, 1, self->Frame.Flags());
      if (self->Samples > 0)
      {
        self->Multisampled.Slots().Add(self->Frame, band);
      }
      // The other words are read only between the band's outermost covered columns, which its
      // flags show: the kernel uses no other pixel's.
      const tableshade::PixelRect columns = tableshade::CoveredColumns(self->Frame, band);
      if (readDepth)
      {
        readTarget(DepthWordTarget, columns, GL_RED_INTEGER, 1, self->Frame.Depth());
      }
      readTarget(SurfaceTarget,
        columns,
        GL_RGBA_INTEGER,
        tableshade::FrameBuffer::SurfaceWords,
        self->Frame.Surface());
      self->Gate.Open(y + rows);
    }
  }
  self->ReadDone = std::chrono::steady_clock::now();
}

// The renderer's lights in view coordinates, as vtkOpenGLRenderer hands them to its shaders.
void vtkTableShadingPass::Internals::CollectLights(vtkRenderer* renderer, vtkCamera* camera)
{
  this->Lights.clear();
  const glm::mat4 worldToView = ToGlm(camera->GetModelViewTransformMatrix());
  const glm::mat3 rotation(worldToView);
  vtkLightCollection* lights = renderer->GetLights();
  vtkCollectionSimpleIterator it;
  lights->InitTraversal(it);
  while (vtkLight* light = lights->GetNextLight(it))
  {
    if (!light->GetSwitch() || !(light->GetIntensity() > 0.0))
    {
      continue;
    }
    tableshade::Light shading;
    shading.color = ToVec3(light->GetDiffuseColor()) * static_cast<float>(light->GetIntensity());
    double position[3];
    double focalPoint[3];
    light->GetTransformedPosition(position);
    light->GetTransformedFocalPoint(focalPoint);
    // VTK's light direction runs from the light to its focal point.
    const glm::vec3 travel = rotation * (ToVec3(focalPoint) - ToVec3(position));
    shading.positional = light->GetPositional() != 0;
    if (shading.positional)
    {
      shading.position = glm::vec3(worldToView * glm::vec4(ToVec3(position), 1.0f));
      shading.direction = travel;
      shading.attenuation = ToVec3(light->GetAttenuationValues());
      shading.coneAngle = static_cast<float>(light->GetConeAngle());
      shading.spotExponent = static_cast<float>(light->GetExponent());
    }
    else
    {
      shading.direction = -travel;
    }
    this->Lights.push_back(shading);
  }
}

// The output's rectangle is uploaded; then either copied, with the G-buffer's own depth unless
// the target's depth was drawn into directly (a blit, which drivers do as a copy when the
// formats match), or drawn by a quad that writes the covered pixels' colour and depth and
// discards the others.
void vtkTableShadingPass::Internals::CompositeInto(vtkOpenGLRenderWindow* window,
  bool copy,
  int originX,
  int originY)
{
  const tableshade::PixelRect& r = this->Covered;
  vtkOpenGLState* state = window->GetState();
  // Only with the target's own depth is there a TargetColor. The upload writes every channel of
  // the rectangle, whatever the scissor and the masks, as the copy's blit does with them set so.
  const bool direct = copy && this->TargetColor != nullptr;
  vtkTextureObject* destination = direct ? this->TargetColor : this->Shaded.Get();
  // On a texture unit of its own: the active one may hold a texture VTK still counts on.
  destination->Activate();
  {
    const ScopedRowLayout layout(state, ScopedRowLayout::Upload, this->Width);
    glTexSubImage2D(GL_TEXTURE_2D,
      0,
      r.x,
      r.y,
      r.width,
      r.height,
      GL_RGBA,
      GL_UNSIGNED_INT_8_8_8_8_REV,
      this->Frame.Output() + static_cast<std::size_t>(r.y) * this->Width + r.x);
  }
  destination->Deactivate();
  if (this->Samples > 0)
  {
    this->Multisampled.Composite(window, this->Shaded, r, this->CopySampleDepth);
  }
  else if (!copy)
  {
    this->DrawInto(window);
  }
  else if (!direct)
  {
    this->CopyInto(state, originX, originY);
  }
}

void vtkTableShadingPass::Internals::CopyInto(vtkOpenGLState* state, int originX, int originY)
{
  const tableshade::PixelRect& r = this->Covered;
  const bool withDepth = this->HasOwnDepth();
  // The blit honours the scissor test and the write masks; a scissored blit is no plain copy.
  // The depth mask matters only when depth is copied.
  vtkOpenGLState::ScopedglEnableDisable savedScissorTest(state, GL_SCISSOR_TEST);
  vtkOpenGLState::ScopedglColorMask savedColorMask(state);
  std::optional<vtkOpenGLState::ScopedglDepthMask> savedDepthMask;
  if (withDepth)
  {
    savedDepthMask.emplace(state);
    state->vtkglDepthMask(GL_TRUE);
  }
  state->vtkglDisable(GL_SCISSOR_TEST);
  state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  state->PushReadFramebufferBinding();
  this->CompositeSource->Bind(GL_READ_FRAMEBUFFER);
  this->CompositeSource->ActivateReadBuffer(0);
  state->vtkglBlitFramebuffer(r.x,
    r.y,
    r.x + r.width,
    r.y + r.height,
    originX + r.x,
    originY + r.y,
    originX + r.x + r.width,
    originY + r.y + r.height,
    withDepth ? GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT : GL_COLOR_BUFFER_BIT,
    GL_NEAREST);
  state->PopReadFramebufferBinding();
}

void vtkTableShadingPass::Internals::DrawInto(vtkOpenGLRenderWindow* window)
{
  vtkOpenGLState* state = window->GetState();
  if (this->Quad == nullptr)
  {
    this->Quad = new vtkOpenGLQuadHelper(window,
      vtkOpenGLRenderUtilities::GetFullScreenQuadVertexShader().c_str(),
      CompositeShader,
      "");
  }
  else
  {
    window->GetShaderCache()->ReadyShaderProgram(this->Quad->Program);
  }
  if (this->Quad->Program == nullptr || !this->Quad->Program->GetCompiled())
  {
    vtkGenericWarningMacro("vtkTableShadingPass: the composite shader did not compile.");
    return;
  }
  vtkOpenGLState::ScopedglEnableDisable savedBlend(state, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable savedDepthTest(state, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglDepthFunc savedDepthFunc(state);
  vtkOpenGLState::ScopedglDepthMask savedDepthMask(state);
  vtkOpenGLState::ScopedglColorMask savedColorMask(state);
  state->vtkglDisable(GL_BLEND);
  state->vtkglEnable(GL_DEPTH_TEST);
  state->vtkglDepthFunc(GL_ALWAYS);
  state->vtkglDepthMask(GL_TRUE);
  state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  this->Shaded->Activate();
  this->Depth->Activate();
  this->Quad->Program->SetUniformi("shadedColor", this->Shaded->GetTextureUnit());
  this->Quad->Program->SetUniformi("shadedDepth", this->Depth->GetTextureUnit());
  this->Quad->Render();
  this->Depth->Deactivate();
  this->Shaded->Deactivate();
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
  // resources) holds none of the targets: they live in the context of TargetsWindow.
  if (w == nullptr || this->Impl->TargetsWindow == nullptr || w == this->Impl->TargetsWindow)
  {
    this->Impl->Release(w);
  }
}

bool vtkTableShadingPass::PreReplaceShaderValues(std::string&,
  std::string&,
  std::string& fragmentShader,
  vtkAbstractMapper* mapper,
  vtkProp*)
{
  if (vtkOpenGLPolyDataMapper::SafeDownCast(mapper) != nullptr)
  {
    MarkGBufferSites(fragmentShader);
  }
  return true;
}

bool vtkTableShadingPass::PostReplaceShaderValues(std::string& vertexShader,
  std::string& geometryShader,
  std::string& fragmentShader,
  vtkAbstractMapper* mapper,
  vtkProp* prop)
{
  vtkOpenGLPolyDataMapper* polyDataMapper = vtkOpenGLPolyDataMapper::SafeDownCast(mapper);
  if (polyDataMapper == nullptr)
  {
    return true;
  }
  GBufferShaderOptions options;
  options.userCode = HasUserShaderCode(prop);
  // The vertex stage runs once a vertex and, in llvmpipe, on one thread; the fragment stage
  // once a fragment, on all. The material goes where there are fewer: at 1080p a 25k-point
  // sphere drew faster packing per vertex, a 500k-point one slower (an eighth of the
  // viewport's pixels, the threshold, lies between them). The mapper's vertex buffer is built
  // by now; a composite mapper's holds all its blocks.
  vtkOpenGLVertexBufferObjectGroup* vertices = polyDataMapper->GetVBOs();
  const int vertexCount = vertices != nullptr ? vertices->GetNumberOfTuples("vertexMC") : 0;
  options.fewVertices =
    vertexCount > 0 && static_cast<vtkIdType>(vertexCount) * 8 <
                         static_cast<vtkIdType>(this->Impl->Width) * this->Impl->Height;
  // DropAlphaTest is off while any actor of the frame, assembly parts included, is forced
  // opaque; the opacity argument holds for actors only.
  options.dropAlphaTest = this->Impl->DropAlphaTest && vtkActor::SafeDownCast(prop) != nullptr;
  WriteGBuffer(vertexShader, geometryShader, fragmentShader, options);
  return true;
}

vtkMTimeType vtkTableShadingPass::GetShaderStageMTime()
{
  return this->Impl->ShaderStage.GetMTime();
}

bool vtkTableShadingPass::SetShaderParameters(vtkShaderProgram* program,
  vtkAbstractMapper* mapper,
  vtkProp* prop,
  vtkOpenGLVertexArrayObject*)
{
  if (!this->Impl->GBuffer)
  {
    return true;
  }
  const bool polyData = vtkOpenGLPolyDataMapper::SafeDownCast(mapper) != nullptr;
  vtkOpenGLState* state = this->Impl->GBuffer->GetContext()->GetState();
  if (IsDrawFramebuffer(state, this->Impl->DrawnGBuffer()))
  {
    const unsigned int targets = this->Impl->DrawsDepthWords ? TargetCount : DepthWordTarget;
    // Other mappers (volumes, images) only know one colour output.
    DrawIntoTargets(state, polyData ? targets : 1u);
  }
  if (polyData && program != nullptr && program->IsUniformUsed("tableRowFront"))
  {
    // The table row of the material's specular power (and of the back faces' own property).
    tableshade::SpecularTable& table = this->Impl->Frame.Table();
    const auto rowField = [&table](vtkProperty* property)
    {
      return property != nullptr
               ? table.RowFor(static_cast<float>(property->GetSpecularPower())) + 1
               : 0;
    };
    vtkActor* actor = vtkActor::SafeDownCast(prop);
    const int front = actor != nullptr ? rowField(actor->GetProperty()) : 0;
    const int back = actor != nullptr && actor->GetBackfaceProperty() != nullptr
                       ? rowField(actor->GetBackfaceProperty())
                       : front;
    program->SetUniformi("tableRowFront", front);
    program->SetUniformi("tableRowBack", back);
  }
  if (polyData && program != nullptr && program->IsUniformUsed("tableFrameTag"))
  {
    program->SetUniformi("tableFrameTag", static_cast<int>(this->Impl->Frame.FrameTag()));
  }
  return true;
}
