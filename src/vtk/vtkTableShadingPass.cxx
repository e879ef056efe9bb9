// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTableShadingPass.h"

#include "FrameBuffer.h"
#include "GBufferPacking.h"
#include "ShadingKernel.h"

#include "vtkCamera.h"
#include "vtkCameraPass.h"
#include "vtkDualDepthPeelingPass.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkLightsPass.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpaquePass.h"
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
#include "vtkOrderIndependentTranslucentPass.h"
#include "vtkOverlayPass.h"
#include "vtkProp.h"
#include "vtkRenderPassCollection.h"
#include "vtkRenderState.h"
#include "vtkSMPTools.h"
#include "vtkSequencePass.h"
#include "vtkShaderProgram.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"
#include "vtkTranslucentPass.h"
#include "vtkVolumetricPass.h"
#include "vtk_glew.h"

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

namespace
{
// G-buffer colour attachments, in the order the fragment shader writes them.
// Two RGBA32F texels per pixel, laid out as GBufferPacking.h says.
enum Attachment : unsigned int
{
  NormalAmbientTarget = 0,
  MaterialTarget,
  TargetCount
};

// Writes the G-buffer in the layout of GBufferPacking.h; the two must agree.
const char* const PackingDeclarations = R"(
float tablePack(float high, float low)
{
  return floor(clamp(high, 0.0, 1.0) * 4095.0 + 0.5) * 4096.0 +
    floor(clamp(low, 0.0, 1.0) * 4095.0 + 0.5);
}
vec2 tableOctahedral(vec3 n)
{
  vec2 p = n.xy / max(abs(n.x) + abs(n.y) + abs(n.z), 1e-30);
  if (n.z < 0.0)
  {
    p = (1.0 - abs(p.yx)) * vec2(p.x >= 0.0 ? 1.0 : -1.0, p.y >= 0.0 ? 1.0 : -1.0);
  }
  return p;
}
)";

const char* const PackLit = R"(
  gl_FragData[0] = vec4(tableOctahedral(normalVCVSOutput),
    tablePack(ambientColor.r, ambientColor.g), tablePack(ambientColor.b, diffuseColor.r) + 1.0);
  gl_FragData[1] = vec4(tablePack(diffuseColor.g, diffuseColor.b),
    tablePack(specularColor.r, specularColor.g), tablePack(specularColor.b, 0.0), specularPower);
)";

// Unlit fragments keep VTK's colour as their "ambient" and are marked by a power of -1.
const char* const PackUnlit = R"(
  gl_FragData[0] = vec4(0.0, 0.0, tablePack(gl_FragData[0].r, gl_FragData[0].g),
    tablePack(gl_FragData[0].b, 0.0) + 1.0);
  gl_FragData[1] = vec4(0.0, 0.0, 0.0, -1.0);
)";

// Runs the core kernel's tasks through vtkSMPTools, so the application's SMP back end and
// thread count decide the threading.
class SMPTaskRunner final : public tableshade::TaskRunner
{
public:
  void Run(int count, tableshade::TaskFunction function, void* context) override
  {
    vtkSMPTools::For(0,
      count,
      1,
      [function, context](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType i = begin; i < end; ++i)
        {
          function(context, static_cast<int>(i));
        }
      });
  }
  int ThreadCount() const override { return vtkSMPTools::GetEstimatedNumberOfThreads(); }
};

// A row index no table reaches: the kernel adds no specular term there.
constexpr tableshade::SpecularRow NoSpecularRow = 0xFFFF;

double Milliseconds(std::chrono::steady_clock::time_point from,
  std::chrono::steady_clock::time_point to)
{
  return std::chrono::duration<double, std::milli>(to - from).count();
}

// The matrix VTK stores row-major, in glm's column-major form (the same matrix).
glm::mat4 ToGlm(vtkMatrix4x4* m)
{
  glm::mat4 result(1.0f);
  for (int row = 0; row < 4; ++row)
  {
    for (int column = 0; column < 4; ++column)
    {
      result[column][row] = static_cast<float>(m->GetElement(row, column));
    }
  }
  return result;
}

glm::vec3 ToVec3(const double v[3])
{
  return { static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]) };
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

// The opaque step of the pass's own render-steps chain: hands the opaque geometry to the pass
// unless a hardware selector is rendering.
class vtkTableShadingOpaqueStep : public vtkRenderPass
{
public:
  static vtkTableShadingOpaqueStep* New();
  vtkTypeMacro(vtkTableShadingOpaqueStep, vtkRenderPass);

  vtkTableShadingPass* Owner = nullptr;
  vtkNew<vtkOpaquePass> Geometry;

  void Render(const vtkRenderState* s) override
  {
    if (s->GetRenderer()->GetSelector() != nullptr || this->Owner == nullptr)
    {
      this->Geometry->Render(s);
    }
    else
    {
      this->Owner->RenderTableShaded(s, this->Geometry);
    }
    this->NumberOfRenderedProps = this->Geometry->GetNumberOfRenderedProps();
  }
  void ReleaseGraphicsResources(vtkWindow* w) override
  {
    this->Geometry->ReleaseGraphicsResources(w);
  }

protected:
  vtkTableShadingOpaqueStep() = default;
  ~vtkTableShadingOpaqueStep() override = default;
};
vtkStandardNewMacro(vtkTableShadingOpaqueStep);

// The translucent step, chosen as vtkOpenGLRenderer chooses its own: dual depth peeling when
// the renderer asks for depth peeling, order-independent transparency otherwise.
class vtkTableShadingTranslucentStep : public vtkRenderPass
{
public:
  static vtkTableShadingTranslucentStep* New();
  vtkTypeMacro(vtkTableShadingTranslucentStep, vtkRenderPass);

  vtkNew<vtkTranslucentPass> Geometry;
  vtkNew<vtkOrderIndependentTranslucentPass> OrderIndependent;
  vtkNew<vtkDualDepthPeelingPass> DepthPeeling;

  void Render(const vtkRenderState* s) override
  {
    // As vtkRenderer does: the translucent passes do full-screen work even with nothing to
    // draw, so they run only when a prop has translucent geometry.
    bool translucent = false;
    for (int i = 0; i < s->GetPropArrayCount() && !translucent; ++i)
    {
      translucent = s->GetPropArray()[i]->HasTranslucentPolygonalGeometry() != 0;
    }
    this->NumberOfRenderedProps = 0;
    if (!translucent)
    {
      return;
    }
    vtkRenderer* renderer = s->GetRenderer();
    vtkRenderPass* chosen = this->OrderIndependent;
    if (renderer->GetUseDepthPeeling())
    {
      this->DepthPeeling->SetMaximumNumberOfPeels(renderer->GetMaximumNumberOfPeels());
      this->DepthPeeling->SetOcclusionRatio(renderer->GetOcclusionRatio());
      chosen = this->DepthPeeling;
    }
    chosen->Render(s);
    this->NumberOfRenderedProps = chosen->GetNumberOfRenderedProps();
  }
  void ReleaseGraphicsResources(vtkWindow* w) override
  {
    this->OrderIndependent->ReleaseGraphicsResources(w);
    this->DepthPeeling->ReleaseGraphicsResources(w);
    this->Geometry->ReleaseGraphicsResources(w);
  }

protected:
  vtkTableShadingTranslucentStep()
  {
    this->OrderIndependent->SetTranslucentPass(this->Geometry);
    this->DepthPeeling->SetTranslucentPass(this->Geometry);
  }
  ~vtkTableShadingTranslucentStep() override = default;
};
vtkStandardNewMacro(vtkTableShadingTranslucentStep);

struct vtkTableShadingPass::Internals
{
  tableshade::FrameBuffer Frame;
  tableshade::ShadingKernel Kernel;
  std::vector<tableshade::Light> Lights;
  SMPTaskRunner Runner;
  std::vector<float> ReadBack;          // one attachment, RGBA float
  std::vector<unsigned char> Composite; // shaded output, RGBA8

  vtkSmartPointer<vtkOpenGLFramebufferObject> GBuffer;
  vtkSmartPointer<vtkTextureObject> Targets[TargetCount];
  vtkSmartPointer<vtkTextureObject> Depth;
  vtkSmartPointer<vtkTextureObject> Shaded;
  vtkOpenGLQuadHelper* Quad = nullptr;
  int Width = 0;
  int Height = 0;

  // The standard render steps, run when the pass has no delegate.
  vtkNew<vtkCameraPass> Camera;
  vtkNew<vtkSequencePass> Steps;
  vtkNew<vtkTableShadingOpaqueStep> Opaque;

  Internals()
  {
    vtkNew<vtkRenderPassCollection> passes;
    vtkNew<vtkLightsPass> lights;
    vtkNew<vtkTableShadingTranslucentStep> translucent;
    vtkNew<vtkVolumetricPass> volumes;
    vtkNew<vtkOverlayPass> overlays;
    passes->AddItem(lights);
    passes->AddItem(this->Opaque);
    passes->AddItem(translucent);
    passes->AddItem(volumes);
    passes->AddItem(overlays);
    this->Steps->SetPasses(passes);
    this->Camera->SetDelegatePass(this->Steps);
  }

  void Release(vtkWindow* w)
  {
    if (this->Quad != nullptr)
    {
      delete this->Quad;
      this->Quad = nullptr;
    }
    static_assert(TargetCount == 2, "every G-buffer target is released below");
    for (auto* texture : { &this->Targets[0], &this->Targets[1], &this->Depth, &this->Shaded })
    {
      if (*texture)
      {
        (*texture)->ReleaseGraphicsResources(w);
      }
      *texture = nullptr;
    }
    if (this->GBuffer)
    {
      this->GBuffer->ReleaseGraphicsResources(w);
      this->GBuffer = nullptr;
    }
    this->Width = 0;
    this->Height = 0;
  }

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

  // Creates the GPU targets on first use and resizes them when the viewport's size changes.
  void PrepareTargets(vtkOpenGLRenderWindow* window, int width, int height)
  {
    if (!this->GBuffer)
    {
      for (auto& target : this->Targets)
      {
        target = this->MakeTexture(window);
        target->Allocate2D(width, height, 4, VTK_FLOAT);
      }
      this->Depth = this->MakeTexture(window);
      this->Depth->AllocateDepth(width, height, vtkTextureObject::Float32);
      this->Shaded = this->MakeTexture(window);
      this->Shaded->Allocate2D(width, height, 4, VTK_UNSIGNED_CHAR);
      this->GBuffer = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
      this->GBuffer->SetContext(window);
      window->GetState()->PushFramebufferBindings();
      this->GBuffer->Bind();
      for (unsigned int i = 0; i < TargetCount; ++i)
      {
        this->GBuffer->AddColorAttachment(i, this->Targets[i]);
      }
      this->GBuffer->AddDepthAttachment(this->Depth);
      window->GetState()->PopFramebufferBindings();
    }
    else if (width != this->Width || height != this->Height)
    {
      for (auto& target : this->Targets)
      {
        target->Resize(width, height);
      }
      this->Depth->Resize(width, height);
      this->Shaded->Resize(width, height);
    }
    if (width != this->Width || height != this->Height)
    {
      const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
      this->ReadBack.resize(4 * pixels);
      this->Composite.resize(4 * pixels);
      this->Width = width;
      this->Height = height;
    }
    this->Frame.Resize(width, height);
  }

  void ReadTargets(vtkTableShadingPass* pass);
  void CollectLights(vtkRenderer* renderer, vtkCamera* camera);
  void CompositeInto(vtkOpenGLRenderWindow* window);

  // Rows [CoveredBegin, CoveredEnd) of the viewport hold all its covered pixels: only they are
  // read back, shaded, uploaded and composited.
  int CoveredBegin = 0;
  int CoveredEnd = 0;
};

vtkStandardNewMacro(vtkTableShadingPass);

vtkTableShadingPass::vtkTableShadingPass()
  : Impl(new Internals)
{
  this->Impl->Opaque->Owner = this;
}

vtkTableShadingPass::~vtkTableShadingPass()
{
  this->Impl->Opaque->Owner = nullptr;
  if (this->Impl->Quad != nullptr)
  {
    // Without a window at hand the GL objects are left to the context's destruction.
    delete this->Impl->Quad;
  }
}

const tableshade::FrameBuffer& vtkTableShadingPass::GetFrameBuffer() const
{
  return this->Impl->Frame;
}

void vtkTableShadingPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SpecularModel: " << (this->SpecularModel == HALFWAY ? "Halfway" : "Reflection")
     << "\n";
  os << indent << "LocalViewer: " << (this->LocalViewer ? "On" : "Off") << "\n";
  os << indent << "TableResolution: " << this->TableResolution << "\n";
  os << indent << "TableRows: " << this->Impl->Frame.Table().RowCount() << "\n";
  os << indent << "LastCoveredPixels: " << this->LastCoveredPixels << "\n";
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

void vtkTableShadingPass::Render(const vtkRenderState* s)
{
  vtkOpenGLClearErrorMacro();
  this->NumberOfRenderedProps = 0;
  vtkRenderer* renderer = s->GetRenderer();
  if (renderer->GetSelector() != nullptr)
  {
    // A hardware selector numbers the props itself; only the renderer's own geometry update
    // does that, so the pass steps aside and renders as a renderer without a pass would.
    this->UpdateCamera(renderer);
    this->UpdateLightGeometry(renderer);
    this->UpdateLights(renderer);
    this->UpdateGeometry(renderer);
    this->NumberOfRenderedProps = renderer->GetNumberOfPropsRendered();
    return;
  }
  if (this->DelegatePass == nullptr)
  {
    this->Impl->Camera->Render(s);
    this->NumberOfRenderedProps = this->Impl->Camera->GetNumberOfRenderedProps();
  }
  else
  {
    this->RenderTableShaded(s, this->DelegatePass);
  }
  vtkOpenGLCheckErrorMacro("failed after Render");
}

void vtkTableShadingPass::RenderTableShaded(const vtkRenderState* s, vtkRenderPass* geometry)
{
  using Clock = std::chrono::steady_clock;
  vtkOpenGLRenderer* renderer = vtkOpenGLRenderer::SafeDownCast(s->GetRenderer());
  vtkOpenGLRenderWindow* window =
    renderer ? vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow()) : nullptr;
  if (window == nullptr)
  {
    vtkErrorMacro("vtkTableShadingPass needs a vtkOpenGLRenderer in a vtkOpenGLRenderWindow.");
    return;
  }
  int width = 0;
  int height = 0;
  int x = 0;
  int y = 0;
  renderer->GetTiledSizeAndOrigin(&width, &height, &x, &y);
  if (width <= 0 || height <= 0)
  {
    this->LastCoveredPixels = 0;
    return;
  }
  const bool ownSteps = geometry != this->DelegatePass;
  this->Impl->Frame.SetTableResolution(this->TableResolution);
  this->Impl->PrepareTargets(window, width, height);
  vtkOpenGLState* state = window->GetState();

  // 1. The ambient pass and the G-buffer, in one draw of the geometry.
  const Clock::time_point start = Clock::now();
  state->PushFramebufferBindings();
  {
    vtkOpenGLState::ScopedglViewport savedViewport(state);
    vtkOpenGLState::ScopedglScissor savedScissor(state);
    vtkOpenGLState::ScopedglClearColor savedClearColor(state);
    // The G-buffer holds data, not colours to blend (the specular target's alpha is a power).
    vtkOpenGLState::ScopedglEnableDisable savedBlend(state, GL_BLEND);
    state->vtkglDisable(GL_BLEND);
    this->Impl->GBuffer->Bind();
    this->Impl->GBuffer->ActivateDrawBuffers(TargetCount);
    this->Impl->GBuffer->StartNonOrtho(width, height);
    // The window's viewport and scissor are in window coordinates; the G-buffer holds this
    // renderer's viewport alone.
    state->vtkglViewport(0, 0, width, height);
    state->vtkglScissor(0, 0, width, height);
    state->vtkglClearColor(0.0, 0.0, 0.0, 0.0);
    state->vtkglClearDepth(1.0);
    state->vtkglDepthMask(GL_TRUE);
    state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    // Depth alone: pixels the geometry does not cover are never read from the colour targets.
    state->vtkglClear(GL_DEPTH_BUFFER_BIT);
    // A state naming the G-buffer, so that a delegate's camera pass draws into its origin.
    vtkRenderState gbufferState(renderer);
    gbufferState.SetPropArrayAndCount(s->GetPropArray(), s->GetPropArrayCount());
    gbufferState.SetRequiredKeys(s->GetRequiredKeys());
    gbufferState.SetFrameBuffer(this->Impl->GBuffer);
    this->PreRender(&gbufferState);
    geometry->Render(&gbufferState);
    this->NumberOfRenderedProps += geometry->GetNumberOfRenderedProps();
    this->PostRender(&gbufferState);
    glFinish();
    this->CheckGLError("drawing the G-buffer");
    const Clock::time_point drawn = Clock::now();

    // 2. Read-back into the CPU frame buffer.
    this->Impl->ReadTargets(this);
    this->CheckGLError("reading the G-buffer back");
    const Clock::time_point read = Clock::now();
    this->StageTimes[0] = Milliseconds(start, drawn);
    this->StageTimes[1] = Milliseconds(drawn, read);
  }
  state->PopFramebufferBindings();

  // 3. Diffuse and table-driven specular for every light, on the CPU.
  const Clock::time_point shadeStart = Clock::now();
  vtkCamera* camera = renderer->GetActiveCamera();
  this->Impl->CollectLights(renderer, camera);
  tableshade::ShadingSettings settings;
  settings.model = this->SpecularModel == REFLECTION ? tableshade::SpecularModel::Reflection
                                                     : tableshade::SpecularModel::Halfway;
  settings.localViewer = this->LocalViewer;
  tableshade::ViewProjection view;
  vtkMatrix4x4* worldToView = nullptr;
  vtkMatrix3x3* normalMatrix = nullptr;
  vtkMatrix4x4* viewToDisplay = nullptr;
  vtkMatrix4x4* worldToDisplay = nullptr;
  vtkOpenGLCamera::SafeDownCast(camera)->GetKeyMatrices(
    renderer, worldToView, normalMatrix, viewToDisplay, worldToDisplay);
  // The key matrices (the very ones the mappers used) are stored transposed for OpenGL.
  view.projection = glm::transpose(ToGlm(viewToDisplay));
  view.parallel = camera->GetParallelProjection() != 0;
  this->Impl->Kernel.Prepare(this->Impl->Frame, this->Impl->Lights, settings, view);
  this->Impl->Kernel.Shade(
    this->Impl->Frame, this->Impl->Runner, this->Impl->CoveredBegin, this->Impl->CoveredEnd);
  const Clock::time_point shaded = Clock::now();

  // 4. Composite colour and depth into the window.
  {
    vtkOpenGLState::ScopedglViewport savedViewport(state);
    vtkOpenGLState::ScopedglScissor savedScissor(state);
    vtkOpenGLState::ScopedglEnableDisable savedScissorTest(state, GL_SCISSOR_TEST);
    state->vtkglViewport(x, y, width, height);
    state->vtkglScissor(x, y, width, height);
    state->vtkglEnable(GL_SCISSOR_TEST);
    if (!ownSteps && window->GetErase() && renderer->GetErase())
    {
      // The delegate cleared the G-buffer, not the window: the background is drawn here.
      renderer->Clear();
    }
    if (this->Impl->CoveredEnd > this->Impl->CoveredBegin)
    {
      state->vtkglScissor(
        x, y + this->Impl->CoveredBegin, width, this->Impl->CoveredEnd - this->Impl->CoveredBegin);
      this->Impl->CompositeInto(window);
    }
  }
  this->CheckGLError("compositing");
  const Clock::time_point composited = Clock::now();
  this->StageTimes[2] = Milliseconds(shadeStart, shaded);
  this->StageTimes[3] = Milliseconds(shaded, composited);
}

void vtkTableShadingPass::Internals::ReadTargets(vtkTableShadingPass* pass)
{
  using namespace tableshade::packing;
  using tableshade::Plane;
  float* values = this->ReadBack.data();
  float* depth = this->Frame.Data(Plane::Depth);
  glReadPixels(0, 0, this->Width, this->Height, GL_DEPTH_COMPONENT, GL_FLOAT, depth);
  const auto rowCovered = [&](int row)
  {
    const float* first = depth + static_cast<std::size_t>(row) * this->Width;
    return std::any_of(first, first + this->Width, [](float z) { return z < 1.0f; });
  };
  int begin = 0;
  while (begin < this->Height && !rowCovered(begin))
  {
    ++begin;
  }
  int end = this->Height;
  while (end > begin && !rowCovered(end - 1))
  {
    --end;
  }
  this->CoveredBegin = begin;
  this->CoveredEnd = end;
  const std::size_t firstPixel = static_cast<std::size_t>(begin) * this->Width;
  const std::size_t endPixel = static_cast<std::size_t>(end) * this->Width;
  const auto read = [&](unsigned int target)
  {
    if (begin == end)
    {
      return;
    }
    this->GBuffer->ActivateReadBuffer(target);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, begin, this->Width, end - begin, GL_RGBA, GL_FLOAT, values + 4 * firstPixel);
  };
  float* plane[static_cast<int>(Plane::Count)];
  for (int p = 0; p < static_cast<int>(Plane::Count); ++p)
  {
    plane[p] = this->Frame.Data(static_cast<Plane>(p));
  }
  const auto at = [&](Plane p) { return plane[static_cast<int>(p)]; };

  read(NormalAmbientTarget);
  vtkIdType covered = 0;
  for (std::size_t i = firstPixel; i < endPixel; ++i)
  {
    if (!(depth[i] < 1.0f))
    {
      continue; // background: the composite leaves it to the renderer
    }
    ++covered;
    const float* texel = values + 4 * i;
    const glm::vec3 normal = OctahedralDecode({ texel[0], texel[1] });
    at(Plane::NormalX)[i] = normal.x;
    at(Plane::NormalY)[i] = normal.y;
    at(Plane::NormalZ)[i] = normal.z;
    UnpackUnormPair(texel[2], at(Plane::AmbientR)[i], at(Plane::AmbientG)[i]);
    UnpackUnormPair(texel[3] - AlphaOffset, at(Plane::AmbientB)[i], at(Plane::DiffuseR)[i]);
  }
  pass->LastCoveredPixels = covered;

  read(MaterialTarget);
  // Specular power to table row; neighbouring pixels nearly always share a material.
  tableshade::SpecularTable& table = this->Frame.Table();
  tableshade::SpecularRow* rows = this->Frame.SpecularRows();
  float lastPower = -1.0f;
  tableshade::SpecularRow lastRow = 0;
  float unused = 0.0f;
  for (std::size_t i = firstPixel; i < endPixel; ++i)
  {
    if (!(depth[i] < 1.0f))
    {
      continue;
    }
    const float* texel = values + 4 * i;
    const float power = texel[3];
    if (power == UnlitPower)
    {
      // Drawn without lighting: VTK's colour stands as it is.
      at(Plane::NormalX)[i] = at(Plane::NormalY)[i] = at(Plane::NormalZ)[i] = 0.0f;
      rows[i] = NoSpecularRow;
      continue;
    }
    UnpackUnormPair(texel[0], at(Plane::DiffuseG)[i], at(Plane::DiffuseB)[i]);
    UnpackUnormPair(texel[1], at(Plane::SpecularR)[i], at(Plane::SpecularG)[i]);
    UnpackUnormPair(texel[2], at(Plane::SpecularB)[i], unused);
    if (power != lastPower)
    {
      lastPower = power;
      lastRow = table.RowFor(power);
    }
    rows[i] = lastRow;
  }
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

void vtkTableShadingPass::Internals::CompositeInto(vtkOpenGLRenderWindow* window)
{
  using tableshade::Plane;
  const std::size_t firstPixel = static_cast<std::size_t>(this->CoveredBegin) * this->Width;
  const std::size_t endPixel = static_cast<std::size_t>(this->CoveredEnd) * this->Width;
  const float* out[3] = { this->Frame.Data(Plane::OutputR),
    this->Frame.Data(Plane::OutputG),
    this->Frame.Data(Plane::OutputB) };
  unsigned char* rgba = this->Composite.data();
  for (std::size_t i = firstPixel; i < endPixel; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      // Round to nearest, as OpenGL converts floats to 8-bit normalised colour.
      rgba[4 * i + c] = static_cast<unsigned char>(out[c][i] * 255.0f + 0.5f);
    }
    rgba[4 * i + 3] = 255;
  }
  this->Shaded->Bind();
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexSubImage2D(GL_TEXTURE_2D,
    0,
    0,
    this->CoveredBegin,
    this->Width,
    this->CoveredEnd - this->CoveredBegin,
    GL_RGBA,
    GL_UNSIGNED_BYTE,
    rgba + 4 * firstPixel);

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
  vtkOpenGLState* state = window->GetState();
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
  this->Superclass::ReleaseGraphicsResources(w);
  this->Impl->Camera->ReleaseGraphicsResources(w);
  this->Impl->Release(w);
}

bool vtkTableShadingPass::PreReplaceShaderValues(std::string&,
  std::string&,
  std::string& fragmentShader,
  vtkAbstractMapper* mapper,
  vtkProp*)
{
  if (vtkOpenGLPolyDataMapper::SafeDownCast(mapper) != nullptr)
  {
    // After the texture step, so that nothing modulates the packed values afterwards.
    vtkShaderProgram::Substitute(fragmentShader,
      "//VTK::TCoord::Impl",
      "//VTK::TCoord::Impl\n  //VTK::TableShade::Impl\n",
      false);
    vtkShaderProgram::Substitute(
      fragmentShader, "//VTK::Light::Dec", "//VTK::Light::Dec\n//VTK::TableShade::Dec\n", false);
  }
  return true;
}

bool vtkTableShadingPass::PostReplaceShaderValues(std::string&,
  std::string&,
  std::string& fragmentShader,
  vtkAbstractMapper* mapper,
  vtkProp*)
{
  if (vtkOpenGLPolyDataMapper::SafeDownCast(mapper) == nullptr)
  {
    return true;
  }
  // A lit shader has a per-fragment normal and the material's colours; then the mapper's own
  // lighting result is replaced by the ambient term and the G-buffer. An unlit one (lighting
  // off, lines without normals) keeps VTK's colour, with no normal: the CPU adds nothing.
  const bool lit = fragmentShader.find("normalVCVSOutput") != std::string::npos &&
                   fragmentShader.find("specularColor") != std::string::npos &&
                   fragmentShader.find("ambientColor") != std::string::npos;
  if (lit)
  {
    vtkShaderProgram::Substitute(fragmentShader, "//VTK::TableShade::Impl", PackLit, false);
  }
  else
  {
    vtkShaderProgram::Substitute(fragmentShader, "//VTK::TableShade::Impl", PackUnlit, false);
  }
  vtkShaderProgram::Substitute(
    fragmentShader, "//VTK::TableShade::Dec", PackingDeclarations, false);
  return true;
}

bool vtkTableShadingPass::SetShaderParameters(vtkShaderProgram*,
  vtkAbstractMapper* mapper,
  vtkProp*,
  vtkOpenGLVertexArrayObject*)
{
  // Other mappers (volumes, images) only know one colour output.
  if (this->Impl->GBuffer)
  {
    this->Impl->GBuffer->ActivateDrawBuffers(
      vtkOpenGLPolyDataMapper::SafeDownCast(mapper) != nullptr
        ? static_cast<unsigned int>(TargetCount)
        : 1u);
  }
  return true;
}
