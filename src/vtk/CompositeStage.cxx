// SPDX-License-Identifier: BSD-3-Clause
#include "CompositeStage.h"

#include "FrameBuffer.h"
#include "GBufferStage.h"
#include "GLObjects.h"
#include "PixelRowLayout.h"
#include "WindowColorBands.h"

#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderUtilities.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <cstddef>
#include <cstring>
#include <string>

namespace tableshade::rendering
{
namespace
{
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

// Whether the renderer's clear, which the opaque step draws over, left one solid color in its
// viewport: vtkOpenGLRenderer's own Clear() (a subclass may draw a background of its own)
// erasing the color (both erase flags on, the renderer not transparent), with neither a
// gradient nor a textured background. The pass's own camera pass clears so before its opaque
// step (only then can the G-buffer share the target's depth and upload into its color).
bool ClearsToOneColor(vtkRenderer* renderer, vtkRenderWindow* window)
{
  return std::strcmp(renderer->GetClassName(), "vtkOpenGLRenderer") == 0 && window->GetErase() &&
    renderer->GetErase() && !renderer->Transparent() && !renderer->GetGradientBackground() &&
    !renderer->GetTexturedBackground();
}

// The clear color as the driver stored it in the target: its pixel at the viewport's origin.
// Nothing is drawn into the target's color between the clear and the composite (the G-buffer
// has targets of its own), so every pixel of the viewport holds it.
std::uint32_t StoredClearColor(const WindowTarget& target, int originX, int originY)
{
  const WindowColorBands window(true, target, originX, originY);
  return window.ReadPixel(0, 0);
}
} // namespace

CompositeStage::~CompositeStage()
{
  this->Release();
}

void CompositeStage::Release()
{
  delete this->Quad;
  this->Quad = nullptr;
}

// A shared depth already holds the surfaces' depth; otherwise the copy takes the G-buffer's,
// which holds 1.0 where nothing is covered, as the window does once vtkOpenGLRenderer::Clear()
// has cleared it (unless the depth is preserved). PrepareTargets gave the G-buffer's depth the
// target's format.
CompositeStage::Choice CompositeStage::Choose(vtkRenderer* renderer, vtkRenderWindow* window,
  const WindowTarget& target, const Viewport& viewport, const GBufferStage& gbuffer,
  bool sharedDepth) const
{
  Choice choice;
  choice.copy = !gbuffer.Covered().Empty() &&
    (sharedDepth ||
      (target.Copyable() && window->GetErase() && renderer->GetErase() &&
        !renderer->GetPreserveDepthBuffer()));
  // Only for the direct upload, whose target is linear RGBA8 (UploadableColor): the pixel read
  // back is then the very word the upload writes.
  choice.background = choice.copy && this->TargetColor != nullptr && gbuffer.Skyboxes().empty() &&
      ClearsToOneColor(renderer, window)
    ? std::optional<std::uint32_t>(StoredClearColor(target, viewport.x, viewport.y))
    : std::nullopt;
  choice.readWindowColor = choice.copy && !choice.background;
  return choice;
}

void CompositeStage::Composite(vtkOpenGLRenderWindow* window, bool copy, int originX, int originY,
  GBufferStage& gbuffer, const tableshade::FrameBuffer& frame)
{
  const tableshade::PixelRect& r = gbuffer.Covered();
  const GBufferTargets& targets = gbuffer.Targets();
  vtkOpenGLState* state = window->GetState();
  // Only with the target's own depth is there a TargetColor. The upload writes every channel of
  // the rectangle, whatever the scissor and the masks, as the copy's blit does with them set so.
  const bool direct = copy && this->TargetColor != nullptr;
  vtkTextureObject* destination = direct ? this->TargetColor : targets.Shaded();
  // On a texture unit of its own: the active one may hold a texture VTK still counts on.
  destination->Activate();
  {
    const ScopedRowLayout layout(state, ScopedRowLayout::Upload, targets.Width());
    glTexSubImage2D(GL_TEXTURE_2D, 0, r.x, r.y, r.width, r.height, GL_RGBA,
      GL_UNSIGNED_INT_8_8_8_8_REV,
      frame.Output() + static_cast<std::size_t>(r.y) * targets.Width() + r.x);
  }
  destination->Deactivate();
  if (gbuffer.Samples() > 0)
  {
    gbuffer.Multisampled().Composite(window, targets.Shaded(), r, gbuffer.CopiesSampleDepth());
  }
  else if (!copy)
  {
    this->DrawInto(window, gbuffer);
  }
  else if (!direct)
  {
    this->CopyInto(state, gbuffer, originX, originY);
  }
}

// A blit, which drivers do as a copy when the formats match, with the G-buffer's own depth
// unless the target's depth was drawn into directly.
void CompositeStage::CopyInto(
  vtkOpenGLState* state, const GBufferStage& gbuffer, int originX, int originY)
{
  const tableshade::PixelRect& r = gbuffer.Covered();
  const bool withDepth = gbuffer.Targets().HasOwnDepth();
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
  vtkOpenGLFramebufferObject* source = gbuffer.Targets().CompositeSource();
  source->Bind(GL_READ_FRAMEBUFFER);
  source->ActivateReadBuffer(0);
  state->vtkglBlitFramebuffer(r.x, r.y, r.x + r.width, r.y + r.height, originX + r.x, originY + r.y,
    originX + r.x + r.width, originY + r.y + r.height,
    withDepth ? GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT : GL_COLOR_BUFFER_BIT, GL_NEAREST);
  state->PopReadFramebufferBinding();
}

// A quad that writes the covered pixels' color and depth and discards the others.
void CompositeStage::DrawInto(vtkOpenGLRenderWindow* window, const GBufferStage& gbuffer)
{
  vtkOpenGLState* state = window->GetState();
  vtkShaderProgram* program =
    ReadyQuad(window, this->Quad, [] { return std::string(CompositeShader); });
  if (program == nullptr)
  {
    vtkGenericWarningMacro("vtkTableShadingPass: the composite shader did not compile.");
    return;
  }
  vtkTextureObject* shaded = gbuffer.Targets().Shaded();
  vtkTextureObject* depth = gbuffer.Targets().OwnDepth();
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
  shaded->Activate();
  depth->Activate();
  program->SetUniformi("shadedColor", shaded->GetTextureUnit());
  program->SetUniformi("shadedDepth", depth->GetTextureUnit());
  this->Quad->Render();
  depth->Deactivate();
  shaded->Deactivate();
}

} // namespace tableshade::rendering
