// SPDX-License-Identifier: BSD-3-Clause
// The multisampled G-buffer's composite: every sample its own surface's color and depth (the
// composite stage's part).
#include "MultisampledGBuffer.h"

#include "GLObjects.h"
#include "MultisampledShaders.h"

#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <string>

namespace tableshade::rendering
{

bool MultisampledGBuffer::SampleMasks()
{
  // VTK's shaders are GLSL 1.50, where gl_SampleMask is the extension's.
  return GLEW_ARB_sample_shading;
}

std::string MultisampledGBuffer::CompositeCode(bool masked, bool slots) const
{
  return std::string("//VTK::System::Dec\n") +
    (masked ? "#if __VERSION__ < 400\n#extension GL_ARB_sample_shading : require\n#endif\n"
              "#define MASKED\n"
            : "") +
    (slots ? "#define SLOTS\n" : "") + "#define SAMPLES " + std::to_string(this->Samples_) + "\n" +
    SampleCompositeShader;
}

void MultisampledGBuffer::SetCompositeInputs(
  vtkShaderProgram* program, vtkTextureObject* shadedColor, const PixelRect& covered)
{
  const bool slots = this->Slots_.Count() > 0 && this->SlotColors;
  // Without slots no sample shows another surface than its pixel's first: never read.
  program->SetUniformi(
    "slotPixels", slots ? this->SlotPixels->GetTextureUnit() : this->SampleMap->GetTextureUnit());
  program->SetUniformi(
    "slotColors", slots ? this->SlotColors->GetTextureUnit() : shadedColor->GetTextureUnit());
  program->SetUniformi("shadedColor", shadedColor->GetTextureUnit());
  program->SetUniformi("sampleMap", this->SampleMap->GetTextureUnit());
  program->SetUniformi("sampleDepth", this->SampleDepth->GetTextureUnit());
  program->SetUniformi("slotCount", static_cast<int>(this->Slots_.Count()));
  program->SetUniformi("slotWidth", SlotWidth);
  program->SetUniformi("slotsComplete", this->Slots_.Complete() ? 1 : 0);
  const int from[2] = { covered.x, covered.y };
  const int to[2] = { covered.x + covered.width, covered.y + covered.height };
  program->SetUniform2i("coveredFrom", from);
  program->SetUniform2i("coveredTo", to);
}

void MultisampledGBuffer::Composite(vtkOpenGLRenderWindow* window, vtkTextureObject* shadedColor,
  const PixelRect& covered, bool copyDepth)
{
  const bool slots = this->Slots_.Count() > 0 && this->SlotColors;
  bool masked = copyDepth && SampleMasks() && !this->MaskedFailed;
  vtkShaderProgram* program = nullptr;
  vtkShaderProgram* points = nullptr;
  if (masked)
  {
    program =
      ReadyQuad(window, this->MaskedQuad, [this] { return this->CompositeCode(true, false); });
    if (program != nullptr && slots)
    {
      if (this->SlotPointsProgram == nullptr)
      {
        const std::string code = this->CompositeCode(true, true);
        this->SlotPointsProgram =
          window->GetShaderCache()->ReadyShaderProgram(SlotPointShader, code.c_str(), "");
      }
      points = this->SlotPointsProgram != nullptr && this->SlotPointsProgram->GetCompiled()
        ? this->SlotPointsProgram
        : nullptr;
    }
    if (program == nullptr || (slots && points == nullptr))
    {
      // The draw a sample serves every GL.
      vtkGenericWarningMacro("vtkTableShadingPass: the sample-mask composite did not compile; "
                             "the composite draws a sample at a time instead.");
      this->MaskedFailed = true;
      masked = false;
    }
  }
  vtkOpenGLQuadHelper*& quad = masked ? this->MaskedQuad : this->CompositeQuad;
  if (!masked)
  {
    program =
      ReadyQuad(window, this->CompositeQuad, [this] { return this->CompositeCode(false, false); });
  }
  if (program == nullptr)
  {
    vtkGenericWarningMacro("vtkTableShadingPass: the multisampled composite did not compile.");
    return;
  }
  vtkOpenGLState* state = window->GetState();
  vtkOpenGLState::ScopedglEnableDisable savedBlend(state, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable savedDepthTest(state, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable savedMultisample(state, GL_MULTISAMPLE);
  vtkOpenGLState::ScopedglDepthFunc savedDepthFunc(state);
  vtkOpenGLState::ScopedglDepthMask savedDepthMask(state);
  vtkOpenGLState::ScopedglColorMask savedColorMask(state);
  state->vtkglDisable(GL_BLEND);
  state->vtkglEnable(GL_MULTISAMPLE);
  state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  state->vtkglDepthMask(GL_TRUE);
  if (copyDepth)
  {
    // Every sample's depth in one copy; the draws then write color alone.
    this->CopyDepth(state, covered);
    state->vtkglDisable(GL_DEPTH_TEST);
  }
  else
  {
    // Against the target's own depth, which may hold what the G-buffer's did not (a depth
    // preserved, or left from the previous frame).
    state->vtkglEnable(GL_DEPTH_TEST);
    state->vtkglDepthFunc(GL_LEQUAL);
  }
  shadedColor->Activate();
  this->SampleMap->Activate();
  this->SampleDepth->Activate();
  if (slots)
  {
    this->SlotPixels->Activate();
    this->SlotRecords->Activate();
    this->SlotColors->Activate();
  }
  // The points' program, made ready above, is bound: the quad's again.
  window->GetShaderCache()->ReadyShaderProgram(program);
  this->SetCompositeInputs(program, shadedColor, covered);
  if (masked)
  {
    quad->Render();
    if (slots)
    {
      window->GetShaderCache()->ReadyShaderProgram(points);
      this->SetCompositeInputs(points, shadedColor, covered);
      points->SetUniformi("slotRecords", this->SlotRecords->GetTextureUnit());
      const int viewSize[2] = { this->Width, this->Height };
      points->SetUniform2i("viewSize", viewSize);
      int viewport[4];
      state->vtkglGetIntegerv(GL_VIEWPORT, viewport);
      points->SetUniform2i("viewOrigin", viewport);
      // The points' size is the shader's (VTK leaves glPointSize as its last points had it);
      // VTK does not track this switch.
      const GLboolean programPointSize = glIsEnabled(GL_PROGRAM_POINT_SIZE);
      glEnable(GL_PROGRAM_POINT_SIZE);
      this->SlotPoints->Bind();
      glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(this->Slots_.Count()));
      this->SlotPoints->Release();
      if (!programPointSize)
      {
        glDisable(GL_PROGRAM_POINT_SIZE);
      }
    }
  }
  else
  {
    // GL 3.2's sample mask writes one sample at a time, with its own depth.
    glEnable(GL_SAMPLE_MASK);
    for (int sample = 0; sample < this->Samples_; ++sample)
    {
      glSampleMaski(0, 1u << sample);
      program->SetUniformi("sampleIndex", sample);
      quad->Render();
    }
    glSampleMaski(0, ~0u);
    glDisable(GL_SAMPLE_MASK);
  }
  if (slots)
  {
    this->SlotColors->Deactivate();
    this->SlotRecords->Deactivate();
    this->SlotPixels->Deactivate();
  }
  this->SampleDepth->Deactivate();
  this->SampleMap->Deactivate();
  shadedColor->Deactivate();
}

void MultisampledGBuffer::CopyDepth(vtkOpenGLState* state, const PixelRect& covered)
{
  // A multisampled blit copies sample for sample between identical rectangles; it honours the
  // scissor test, and copies nothing where the depth mask is off.
  vtkOpenGLState::ScopedglEnableDisable savedScissorTest(state, GL_SCISSOR_TEST);
  state->vtkglDisable(GL_SCISSOR_TEST);
  state->PushReadFramebufferBinding();
  this->Multisampled->Bind(GL_READ_FRAMEBUFFER);
  state->vtkglBlitFramebuffer(covered.x, covered.y, covered.x + covered.width,
    covered.y + covered.height, covered.x, covered.y, covered.x + covered.width,
    covered.y + covered.height, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
  state->PopReadFramebufferBinding();
}

} // namespace tableshade::rendering
