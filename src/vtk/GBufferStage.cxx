// SPDX-License-Identifier: BSD-3-Clause
#include "GBufferStage.h"

#include "FrameBuffer.h"
#include "GBufferShaders.h"
#include "ProjectedBounds.h"

#include "vtkActor.h"
#include "vtkAssembly.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLPolyDataMapper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLVertexBufferObjectGroup.h"
#include "vtkProp3DCollection.h"
#include "vtkPropAssembly.h"
#include "vtkPropCollection.h"
#include "vtkProperty.h"
#include "vtkRenderState.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkShaderProperty.h"
#include "vtkSkybox.h"
#include "vtkVersionMacros.h"
#include "vtk_glew.h"

namespace tableshade::rendering
{
namespace
{
// The parts of an assembly (vtkAssembly, vtkPropAssembly; they nest), or nullptr.
vtkCollection* AssemblyParts(vtkProp* prop)
{
  if (vtkAssembly* assembly = vtkAssembly::SafeDownCast(prop))
  {
    return assembly->GetParts();
  }
  if (vtkPropAssembly* propAssembly = vtkPropAssembly::SafeDownCast(prop))
  {
    return propAssembly->GetParts();
  }
  return nullptr;
}

// Whether `test` holds for any part of the assembly `parts` (nullptr: none). Walks the parts'
// collections as they are: no path objects, nothing allocated.
template <typename Test>
bool AnyPart(vtkCollection* parts, const Test& test)
{
  if (parts == nullptr)
  {
    return false;
  }
  vtkCollectionSimpleIterator it;
  parts->InitTraversal(it);
  while (vtkObject* part = parts->GetNextItemAsObject(it))
  {
    if (test(vtkProp::SafeDownCast(part)))
    {
      return true;
    }
  }
  return false;
}

// Whether `prop` is an actor forced opaque, or holds one among its parts.
bool HoldsForcedOpaqueActor(vtkProp* prop)
{
  if (vtkActor* actor = vtkActor::SafeDownCast(prop))
  {
    return actor->GetForceOpaque();
  }
  return AnyPart(AssemblyParts(prop), HoldsForcedOpaqueActor);
}

// The G-buffer's first `count` targets as the draw buffers, GL_NONE for the others. Draw buffers
// are the bound framebuffer's own state, which VTK's cache does not follow across bindings
// (vtkOpenGLFramebufferObject::ActivateDrawBuffers(1) after 3 targets leaves all 3 on), so GL
// is told every time; the cache is given the same list, for VTK's own later calls.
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

// Whether the G-buffer can draw `prop`: its mappers must draw with the pass's shader hooks,
// which reach a mapper through the prop's keys. vtkActor with a mapper, vtkImageSlice and
// vtkVolume draw with their own; vtkAssembly and vtkPropAssembly hand theirs to their parts,
// and are drawn when all their parts can be. The others are VTK's to draw: props that draw parts of
// their own without handing them the keys (vtkAxesActor, vtkAnnotatedCubeActor: drawn into the
// G-buffer, their parts wrote VTK's colors into its integer targets), and VTK's axes (cube, polar,
// grid axes, an axis) and 3D text, which draw unlit lines and alpha-blended text that the G-buffer
// cannot hold.
bool GBufferDraws(vtkProp* prop)
{
  static const char* const drawnByVtk[] = { "vtkCubeAxesActor", "vtkPolarAxesActor",
    "vtkGridAxes3DActor", "vtkGridAxes2DActor", "vtkAxisActor", "vtkAxisFollower",
    "vtkProp3DAxisFollower", "vtkTextActor3D", "vtkBillboardTextActor3D" };
  for (const char* name : drawnByVtk)
  {
    if (prop->IsA(name))
    {
      return false;
    }
  }
  if (vtkActor* actor = vtkActor::SafeDownCast(prop))
  {
    return actor->GetMapper() != nullptr;
  }
  if (vtkCollection* parts = AssemblyParts(prop))
  {
    return !AnyPart(parts, [](vtkProp* part) { return part != nullptr && !GBufferDraws(part); });
  }
  return prop->IsA("vtkImageSlice") || prop->IsA("vtkVolume");
}

// The shader rewrites read VTK's own generated code; code an application adds through the
// prop's shader property (ParaView's Shader Replacements too) can change colors or alpha in
// ways they cannot see, so they stand aside for it.
bool HasUserShaderCode(vtkProp* prop)
{
  vtkShaderProperty* shaders = prop != nullptr ? prop->GetShaderProperty() : nullptr;
  return shaders != nullptr &&
    (shaders->HasVertexShaderCode() || shaders->HasFragmentShaderCode() ||
      shaders->HasGeometryShaderCode() || shaders->GetNumberOfShaderReplacements() > 0);
}
} // namespace

std::string GBufferStage::PrepareTargets(
  vtkOpenGLRenderWindow* window, int width, int height, int windowDepth)
{
  bool resized = false;
  std::string problem = this->Targets_.Prepare(window, width, height, windowDepth, resized);
  if (resized)
  {
    this->FlagsCleared = false;
  }
  return problem;
}

std::string GBufferStage::PrepareDepthAndSamples(vtkOpenGLRenderWindow* window,
  const WindowTarget& target, int width, int height, vtkTextureObject* sharedDepth)
{
  this->Targets_.AttachDepth(sharedDepth != nullptr ? sharedDepth : this->Targets_.OwnDepth());
  std::string problem;
  this->PrepareSamples(window, target, width, height, problem);
  return problem;
}

// A multisampled target gets a multisampled G-buffer of as many samples, where the GL has them;
// otherwise the single-sampled one, whose composite writes all samples of a pixel alike.
void GBufferStage::PrepareSamples(vtkOpenGLRenderWindow* window, const WindowTarget& target,
  int width, int height, std::string& problem)
{
  const int targetSamples = target.samples;
  const int lastSamples = this->Samples_;
  this->Samples_ = MultisampledGBuffer::SupportedSamples(targetSamples);
  if (this->Samples_ != lastSamples)
  {
    // The G-buffer drawn now is another than last frame's: its flags hold tags of frames the
    // other was drawn in, which come round again.
    this->FlagsCleared = false;
  }
  if (targetSamples > 1 && this->Samples_ == 0)
  {
    if (this->UnsupportedSamples != targetSamples)
    {
      vtkGenericWarningMacro("vtkTableShadingPass: a target of "
        << targetSamples
        << " samples is shaded single-sampled (the GL holds fewer samples in integer or depth "
           "textures, or more than 8 are asked): its edges are not antialiased.");
      this->UnsupportedSamples = targetSamples;
    }
    return;
  }
  if (this->Samples_ == 0)
  {
    return;
  }
  vtkTextureObject* const targets[TargetCount] = { this->Targets_.Target(0),
    this->Targets_.Target(1), this->Targets_.Target(2) };
  std::string shortage;
  if (this->Multisampled_.Prepare(
        window, width, height, this->Samples_, target.depthFormat, targets, shortage))
  {
    // A new multisampled flags target holds no tags yet.
    this->FlagsCleared = false;
  }
  if (!shortage.empty())
  {
    problem = shortage;
  }
}

// A skybox draws through an actor and mapper of its own, which a render pass's shader hooks do
// not reach: in the G-buffer it would write VTK's color into the integer surface target and no
// flags. It is left out of the G-buffer and drawn into the target as VTK draws it.
void GBufferStage::SortProps(const vtkRenderState* s)
{
  this->Props.clear();
  this->Skyboxes_.clear();
  this->DrawnByVtk_.clear();
  for (int i = 0; i < s->GetPropArrayCount(); ++i)
  {
    vtkProp* prop = s->GetPropArray()[i];
    if (vtkSkybox::SafeDownCast(prop) != nullptr)
    {
      this->Skyboxes_.push_back(prop);
    }
    else if (!GBufferDraws(prop))
    {
      this->DrawnByVtk_.push_back(prop);
    }
    else
    {
      this->Props.push_back(prop);
    }
  }
}

// Takes this frame's tag (GBufferPacking.h). Returns whether the flags target must be cleared:
// only when the targets are new or the tags have run out (NextFrameTag() then clears the CPU
// words itself).
bool GBufferStage::NextFrameClearsFlags(tableshade::FrameBuffer& frame)
{
  if (!this->FlagsCleared)
  {
    frame.ClearInputs();
    this->FlagsCleared = true;
    return true;
  }
  return !frame.NextFrameTag();
}

// VTK does not rebuild a shader when ForceOpaque changes: the stage time makes it.
void GBufferStage::ChooseAlphaTest(const vtkRenderState* s, bool ownSteps)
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

// A multisampled target's depth and the G-buffer's pass sample for sample between identical
// rectangles: where the viewport starts at the target's origin and the formats agree (the
// G-buffer took the target's, PrepareSamples). There the G-buffer starts from the target's
// depth where that was not cleared, and the composite copies it back; elsewhere the composite
// writes each sample's depth, depth-tested against the target's.
void GBufferStage::ChooseSampleDepth(vtkRenderer* renderer, vtkRenderWindow* window,
  const WindowTarget& target, const Viewport& viewport)
{
  const bool copyable =
    this->Samples_ > 0 && target.depthFormat >= 0 && viewport.x == 0 && viewport.y == 0;
  const bool cleared =
    window->GetErase() && renderer->GetErase() && !renderer->GetPreserveDepthBuffer();
  this->CopySampleDepth = copyable;
  this->LoadSampleDepth = copyable && !cleared;
}

void GBufferStage::LoadTargetDepth(vtkOpenGLState* state, const WindowTarget& target)
{
  if (this->LoadSampleDepth)
  {
    this->Multisampled_.LoadDepth(state, target.drawFramebuffer);
  }
}

void GBufferStage::BeginDraw(const vtkRenderState* s, vtkRenderState& gbufferState, int width,
  int height, bool clearDepth, bool clearFlags)
{
  vtkOpenGLFramebufferObject* gbuffer = this->DrawFramebuffer();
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
  // renderer's viewport alone. Only the covered rectangle is used, but whole-target clears are
  // the fast ones.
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
  // Flags of earlier frames' tags mark the background, zero words (tag 0) too; the surface and
  // depth-word targets need no clearing.
  if (clearFlags)
  {
    DrawIntoTargets(state, TargetCount);
    const GLuint background[4] = { 0, 0, 0, 0 };
    glClearBufferuiv(GL_COLOR, FlagsTarget, background);
  }
  // Until a polygonal mapper draws (SetShaderParameters), only the surface target is a draw
  // buffer: a delegate's glClear, undefined on integer targets, cannot touch the other targets.
  DrawIntoTargets(state, 1);
  this->Sprites = tableshade::PointSprites();
  this->SpritesFit = true;
  // A state naming the G-buffer, so that a delegate's camera pass draws into its origin.
  gbufferState.SetPropArrayAndCount(this->Props.data(), static_cast<int>(this->Props.size()));
  gbufferState.SetRequiredKeys(s->GetRequiredKeys());
  gbufferState.SetFrameBuffer(gbuffer);
}

void GBufferStage::EndDraw(tableshade::FrameBuffer& frame)
{
  glFinish();
  frame.SetSprites(this->Sprites);
}

int GBufferStage::SpriteClass(float pointSize, const tableshade::SpecularTable& table)
{
  // Every prop makes at most two rows, front and back: with room for all of them, every row
  // field of the frame fits below the class bits.
  this->SpritesFit = this->SpritesFit &&
    table.RowCount() + 2 * this->Props.size() <
      static_cast<std::size_t>(tableshade::packing::MaximumRowsWithSprites);
  const float radius = 0.5f * pointSize;
  if (!(radius > 0.0f))
  {
    return 0; // a sprite of no size is lit where it is
  }
  for (int c = 1; c < tableshade::packing::SpriteClasses && this->SpritesFit; ++c)
  {
    if (this->Sprites.radius[c] == radius || this->Sprites.radius[c] == 0.0f)
    {
      this->Sprites.radius[c] = radius;
      return c;
    }
  }
  return -1;
}

const tableshade::PixelRect& GBufferStage::FindCovered(
  const glm::mat4& worldToDisplay, int width, int height)
{
  this->Covered_ = ProjectedBounds(this->Props.data(), static_cast<int>(this->Props.size()),
    this->BoundsOfProps, worldToDisplay, width, height);
  return this->Covered_;
}

void GBufferStage::Classify(vtkOpenGLRenderWindow* window, std::uint32_t frameTag)
{
  this->Multisampled_.Classify(window, this->Covered_, frameTag, this->DrawsDepthWords_);
}

void GBufferStage::MarkShaders(std::string& fragmentShader, vtkAbstractMapper* mapper) const
{
  if (vtkOpenGLPolyDataMapper::SafeDownCast(mapper) != nullptr)
  {
    MarkGBufferSites(fragmentShader);
  }
}

void GBufferStage::WriteShaders(std::string& vertexShader, std::string& geometryShader,
  std::string& fragmentShader, vtkAbstractMapper* mapper, vtkProp* prop) const
{
  vtkOpenGLPolyDataMapper* polyDataMapper = vtkOpenGLPolyDataMapper::SafeDownCast(mapper);
  if (polyDataMapper == nullptr)
  {
    return;
  }
  GBufferShaderOptions options;
  options.userCode = HasUserShaderCode(prop);
  // The vertex stage runs once a vertex and, in llvmpipe, on one thread; the fragment stage
  // once a fragment, on all: the material goes where there are fewer, vertices below an eighth
  // of the viewport's pixels. The mapper's vertex buffer is built by now; a composite mapper's
  // holds all its blocks.
  vtkOpenGLVertexBufferObjectGroup* vertices = polyDataMapper->GetVBOs();
  const int vertexCount = vertices != nullptr ? vertices->GetNumberOfTuples("vertexMC") : 0;
  options.fewVertices = vertexCount > 0 &&
    static_cast<vtkIdType>(vertexCount) * 8 <
      static_cast<vtkIdType>(this->Targets_.Width()) * this->Targets_.Height();
  // DropAlphaTest is off while any actor of the frame, assembly parts included, is forced
  // opaque; the opacity argument holds for actors only.
  options.dropAlphaTest = this->DropAlphaTest && vtkActor::SafeDownCast(prop) != nullptr;
  WriteGBuffer(vertexShader, geometryShader, fragmentShader, options);
}

void GBufferStage::SetShaderParameters(vtkShaderProgram* program, vtkAbstractMapper* mapper,
  vtkProp* prop, tableshade::FrameBuffer& frame)
{
  if (!this->Targets_.Exist())
  {
    return;
  }
  const bool polyData = vtkOpenGLPolyDataMapper::SafeDownCast(mapper) != nullptr;
  vtkOpenGLState* state = this->Targets_.Framebuffer()->GetContext()->GetState();
  if (IsDrawFramebuffer(state, this->DrawFramebuffer()))
  {
    const unsigned int targets = this->DrawsDepthWords_ ? TargetCount : DepthWordTarget;
    // Other mappers (volumes, images) only know one color output.
    DrawIntoTargets(state, polyData ? targets : 1u);
  }
  if (polyData && program != nullptr && program->IsUniformUsed("tableRowFront"))
  {
    // The table row of the material's specular power (and of the back faces' own property).
    tableshade::SpecularTable& table = frame.Table();
    vtkActor* actor = vtkActor::SafeDownCast(prop);
    const int front = actor != nullptr ? this->RowField(actor->GetProperty(), table) : 0;
    const int back = actor != nullptr && actor->GetBackfaceProperty() != nullptr
      ? this->RowField(actor->GetBackfaceProperty(), table)
      : front;
    program->SetUniformi("tableRowFront", front);
    program->SetUniformi("tableRowBack", back);
    if (program->IsUniformUsed("tableSpriteClass"))
    {
      // VTK has set this draw's point size already (the sprites' diameter in pixels).
      GLfloat pointSize = 0.0f;
      glGetFloatv(GL_POINT_SIZE, &pointSize);
      program->SetUniformi("tableSpriteClass", this->SpriteClass(pointSize, table));
    }
  }
  if (polyData && program != nullptr && program->IsUniformUsed("tableFrameTag"))
  {
    program->SetUniformi("tableFrameTag", static_cast<int>(frame.FrameTag()));
  }
}

int GBufferStage::RowField(vtkProperty* property, tableshade::SpecularTable& table) const
{
  if (property == nullptr)
  {
    return 0;
  }
  const double power = property->GetSpecularPower();
  // VTK 9.1's shaders take pow(max(0.0, s), SpecularPower): at SpecularPower 0 (vtkProperty
  // clamps lower powers to 0) that is pow(0, 0) where s <= 0, which GLSL leaves undefined.
  const bool undefinedInVtk = VTK_VERSION_NUMBER < VTK_VERSION_CHECK(9, 2, 0) && !(power > 0.0);
  return this->MatchesVtk && undefinedInVtk ? -1 : table.RowFor(static_cast<float>(power)) + 1;
}

vtkOpenGLFramebufferObject* GBufferStage::DrawFramebuffer() const
{
  return this->Samples_ > 0 ? this->Multisampled_.DrawFramebuffer() : this->Targets_.Framebuffer();
}

vtkOpenGLFramebufferObject* GBufferStage::ReadFramebuffer() const
{
  return this->Samples_ > 0 ? this->Multisampled_.ReadFramebuffer() : this->Targets_.Framebuffer();
}

void GBufferStage::Release(vtkWindow* w)
{
  this->Multisampled_.Release(w);
  this->Samples_ = 0;
  this->Targets_.Release(w);
  this->FlagsCleared = false;
}

} // namespace tableshade::rendering
