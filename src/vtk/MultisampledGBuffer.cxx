// SPDX-License-Identifier: BSD-3-Clause
// The multisampled G-buffer's targets, and the classification of its samples (the G-buffer
// stage's part); the gather is in MultisampledGather.cxx, the composite in
// MultisampledComposite.cxx.
#include "MultisampledGBuffer.h"

#include "GLObjects.h"
#include "MultisampledShaders.h"

#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <algorithm>

namespace tableshade::rendering
{
namespace
{
constexpr int MaximumSamples = 8;
} // namespace

MultisampledGBuffer::MultisampledGBuffer() = default;

MultisampledGBuffer::~MultisampledGBuffer()
{
  this->ReleaseQuads();
}

int MultisampledGBuffer::SupportedSamples(int samples)
{
  if (samples < 2 || samples > MaximumSamples)
  {
    return 0;
  }
  GLint integerSamples = 0;
  GLint depthSamples = 0;
  glGetIntegerv(GL_MAX_INTEGER_SAMPLES, &integerSamples);
  glGetIntegerv(GL_MAX_DEPTH_TEXTURE_SAMPLES, &depthSamples);
  return samples <= integerSamples && samples <= depthSamples ? samples : 0;
}

bool MultisampledGBuffer::Prepare(vtkOpenGLRenderWindow* window, int width, int height, int samples,
  int depthFormat, vtkTextureObject* const targets[TargetCount], std::string& problem)
{
  problem.clear();
  depthFormat = depthFormat >= 0 ? depthFormat : vtkTextureObject::Float32;
  if (this->MaxRows == 0)
  {
    GLint size = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &size);
    this->MaxRows = std::max(static_cast<int>(size), 1);
  }
  const bool sameTargets =
    this->Classified && this->Classified->GetColorAttachmentAsTextureObject(0) == targets[0];
  if (this->Multisampled && sameTargets && width == this->Width && height == this->Height &&
    samples == this->Samples_ && depthFormat == this->DepthFormat_)
  {
    return false;
  }
  if (samples != this->Samples_)
  {
    // Their code is made for a sample count.
    this->ReleaseQuads();
  }
  // Multisampled textures cannot be resized: all are made anew.
  for (auto& target : this->SampleTargets)
  {
    ReleaseTexture(target, window);
  }
  ReleaseTexture(this->SampleDepth, window);
  ReleaseTexture(this->SampleMap, window);
  ReleaseFramebuffer(this->Multisampled, window);
  ReleaseFramebuffer(this->Classified, window);
  for (unsigned int i = 0; i < TargetCount; ++i)
  {
    this->SampleTargets[i] = MakeTexture(window, samples);
    AllocateUnsigned(this->SampleTargets[i], width, height, i == SurfaceTarget);
  }
  this->SampleDepth = MakeTexture(window, samples);
  this->SampleDepth->AllocateDepth(width, height, depthFormat);
  this->DepthFormat_ = depthFormat;
  this->SampleMap = MakeTexture(window, 0);
  AllocateUnsigned(this->SampleMap, width, height, false);

  vtkOpenGLState* state = window->GetState();
  state->PushFramebufferBindings();
  vtkTextureObject* const sampleTargets[TargetCount] = { this->SampleTargets[0],
    this->SampleTargets[1], this->SampleTargets[2] };
  this->Multisampled = MakeFramebuffer(window, sampleTargets, TargetCount, this->SampleDepth);
  vtkTextureObject* const classified[TargetCount + 1] = { targets[0], targets[1], targets[2],
    this->SampleMap };
  this->Classified = MakeFramebuffer(window, classified, TargetCount + 1, nullptr);
  for (vtkOpenGLFramebufferObject* framebuffer :
    { this->Multisampled.Get(), this->Classified.Get() })
  {
    if (const char* status = Incomplete(framebuffer))
    {
      problem = std::string("its multisampled targets are incomplete, ") + status;
      break;
    }
  }
  state->PopFramebufferBindings();
  this->Width = width;
  this->Height = height;
  this->Samples_ = samples;
  return true;
}

void MultisampledGBuffer::Classify(vtkOpenGLRenderWindow* window, const PixelRect& covered,
  std::uint32_t frameTag, bool compareWords)
{
  vtkOpenGLState* state = window->GetState();
  this->Classified->Bind();
  if (covered.Empty())
  {
    return;
  }
  vtkShaderProgram* program = ReadyQuad(
    window, this->ClassifyQuad, [this] { return this->WithSamples(SampleClassifyShader); });
  if (program == nullptr)
  {
    // Nothing covered rather than the words of an earlier frame.
    vtkGenericWarningMacro("vtkTableShadingPass: the sample classification did not compile.");
    state->vtkglScissor(covered.x, covered.y, covered.width, covered.height);
    state->vtkglEnable(GL_SCISSOR_TEST);
    DrawBuffers(TargetCount + 1);
    const GLuint none[4] = { 0, 0, 0, 0 };
    glClearBufferuiv(GL_COLOR, FlagsTarget, none);
    this->Classified->ActivateDrawBuffers(TargetCount + 1);
    return;
  }
  vtkOpenGLState::ScopedglEnableDisable savedDepthTest(state, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable savedBlend(state, GL_BLEND);
  state->vtkglDisable(GL_DEPTH_TEST);
  state->vtkglDisable(GL_BLEND);
  state->vtkglViewport(0, 0, this->Width, this->Height);
  state->vtkglScissor(covered.x, covered.y, covered.width, covered.height);
  state->vtkglEnable(GL_SCISSOR_TEST);
  DrawBuffers(TargetCount + 1);
  for (unsigned int i = 0; i < TargetCount; ++i)
  {
    this->SampleTargets[i]->Activate();
  }
  program->SetUniformi("surfaceSamples", this->SampleTargets[SurfaceTarget]->GetTextureUnit());
  program->SetUniformi("flagsSamples", this->SampleTargets[FlagsTarget]->GetTextureUnit());
  program->SetUniformi("wordSamples", this->SampleTargets[DepthWordTarget]->GetTextureUnit());
  program->SetUniformi("frameTag", static_cast<int>(frameTag));
  program->SetUniformi("compareWords", compareWords ? 1 : 0);
  const int size[2] = { this->Width, this->Height };
  program->SetUniform2i("size", size);
  this->ClassifyQuad->Render();
  for (auto& target : this->SampleTargets)
  {
    target->Deactivate();
  }
  // The read-back reads the single-sampled targets one by one; the draw buffers are the
  // framebuffer's own state, told to VTK's record too.
  this->Classified->ActivateDrawBuffers(TargetCount + 1);
}

void MultisampledGBuffer::LoadDepth(vtkOpenGLState* state, unsigned int framebuffer)
{
  vtkOpenGLState::ScopedglEnableDisable savedScissorTest(state, GL_SCISSOR_TEST);
  vtkOpenGLState::ScopedglDepthMask savedDepthMask(state);
  state->vtkglDisable(GL_SCISSOR_TEST);
  state->vtkglDepthMask(GL_TRUE);
  state->PushFramebufferBindings();
  this->Multisampled->Bind(GL_DRAW_FRAMEBUFFER);
  state->vtkglBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer);
  state->vtkglBlitFramebuffer(0, 0, this->Width, this->Height, 0, 0, this->Width, this->Height,
    GL_DEPTH_BUFFER_BIT, GL_NEAREST);
  state->PopFramebufferBindings();
}

std::string MultisampledGBuffer::WithSamples(const char* code) const
{
  return std::string(IntegerOutputsPrelude()) + "#define SAMPLES " +
    std::to_string(this->Samples_) + "\n" + code;
}

void MultisampledGBuffer::ReleaseQuads()
{
  delete this->ClassifyQuad;
  delete this->GatherQuad;
  delete this->CompositeQuad;
  delete this->MaskedQuad;
  this->ClassifyQuad = nullptr;
  this->GatherQuad = nullptr;
  this->CompositeQuad = nullptr;
  this->MaskedQuad = nullptr;
  this->SlotPointsProgram = nullptr;
  this->MaskedFailed = false;
}

void MultisampledGBuffer::Release(vtkWindow* window)
{
  static_assert(TargetCount == 3, "every target is released below");
  this->ReleaseQuads();
  for (auto* texture : { &this->SampleTargets[0], &this->SampleTargets[1], &this->SampleTargets[2],
         &this->SampleDepth, &this->SampleMap, &this->SlotPixels, &this->SlotRecords,
         &this->SlotTargets[0], &this->SlotTargets[1], &this->SlotTargets[2], &this->SlotColors })
  {
    ReleaseTexture(*texture, window);
  }
  this->SlotPoints->ReleaseGraphicsResources();
  for (auto* framebuffer : { &this->Multisampled, &this->Classified, &this->Gathered })
  {
    ReleaseFramebuffer(*framebuffer, window);
  }
  this->Width = 0;
  this->Height = 0;
  this->Samples_ = 0;
  this->SlotRows = 0;
}

} // namespace tableshade::rendering
