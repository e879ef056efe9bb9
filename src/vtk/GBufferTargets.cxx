// SPDX-License-Identifier: BSD-3-Clause
#include "GBufferTargets.h"

#include "GLObjects.h"

#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtk_glew.h"

namespace tableshade::rendering
{

std::string GBufferTargets::Prepare(
  vtkOpenGLRenderWindow* window, int width, int height, int windowDepth, bool& resized)
{
  const int depthFormat = windowDepth >= 0 ? windowDepth : this->DepthFormat;
  resized = width != this->Width_ || height != this->Height_;
  const bool allocated = !this->GBuffer || resized || depthFormat != this->DepthFormat;
  if (!this->GBuffer)
  {
    for (unsigned int i = 0; i < TargetCount; ++i)
    {
      this->Targets[i] = MakeTexture(window, 0);
      AllocateUnsigned(this->Targets[i], width, height, i == SurfaceTarget);
    }
    this->Depth = MakeTexture(window, 0);
    this->Depth->AllocateDepth(width, height, depthFormat);
    this->DepthFormat = depthFormat;
    this->Shaded_ = MakeTexture(window, 0);
    this->Shaded_->Allocate2D(width, height, 4, VTK_UNSIGNED_CHAR);
    this->TargetsWindow = window;
    window->GetState()->PushFramebufferBindings();
    vtkTextureObject* const targets[TargetCount] = { this->Targets[0], this->Targets[1],
      this->Targets[2] };
    this->GBuffer = MakeFramebuffer(window, targets, TargetCount, this->Depth);
    vtkTextureObject* const shaded = this->Shaded_;
    this->CompositeSource_ = MakeFramebuffer(window, &shaded, 1, this->Depth);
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
      this->Shaded_->Resize(width, height);
    }
  }
  this->Width_ = width;
  this->Height_ = height;
  if (const char* incomplete = allocated ? this->IncompleteTarget(window) : nullptr)
  {
    return std::string("its GPU targets are incomplete, ") + incomplete;
  }
  return "";
}

const char* GBufferTargets::IncompleteTarget(vtkOpenGLRenderWindow* window)
{
  const char* problem = nullptr;
  window->GetState()->PushFramebufferBindings();
  for (vtkOpenGLFramebufferObject* framebuffer :
    { this->GBuffer.Get(), this->CompositeSource_.Get() })
  {
    problem = Incomplete(framebuffer);
    if (problem != nullptr)
    {
      break;
    }
  }
  window->GetState()->PopFramebufferBindings();
  return problem;
}

void GBufferTargets::AttachDepth(vtkTextureObject* depth)
{
  if (depth != this->GBuffer->GetDepthAttachmentAsTextureObject())
  {
    this->GBuffer->AddDepthAttachment(depth);
  }
}

void GBufferTargets::Release(vtkWindow* w)
{
  static_assert(TargetCount == 3, "every G-buffer target is released below");
  for (auto* texture :
    { &this->Targets[0], &this->Targets[1], &this->Targets[2], &this->Depth, &this->Shaded_ })
  {
    ReleaseTexture(*texture, w);
  }
  for (auto* framebuffer : { &this->GBuffer, &this->CompositeSource_ })
  {
    ReleaseFramebuffer(*framebuffer, w);
  }
  this->Width_ = 0;
  this->Height_ = 0;
  this->TargetsWindow = nullptr;
}

} // namespace tableshade::rendering
