// SPDX-License-Identifier: BSD-3-Clause
// Internal to TableShade::Rendering: the single-sampled G-buffer's GPU targets, and the
// composite's source beside them.
#ifndef TABLESHADE_GBUFFER_TARGETS_H
#define TABLESHADE_GBUFFER_TARGETS_H

#include "GBufferShaders.h"

#include "vtkOpenGLFramebufferObject.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"
#include "vtkWeakPointer.h"

#include <string>

class vtkOpenGLRenderWindow;
class vtkWindow;

namespace tableshade::rendering
{

/// The G-buffer's integer targets (GBufferTarget) and depth, sized to the viewport, and the
/// shaded color texture, which the copy composite blits from beside the G-buffer's depth (one
/// depth texture for both, so they are made and resized together).
class GBufferTargets
{
public:
  /// Creates the targets on first use and resizes them when the viewport's size changes. The
  /// depth target takes the window's depth format where a copy can use it (windowDepth >= 0).
  /// Returns why they are incomplete (out of memory), or ""; `resized` says whether their size
  /// changed.
  std::string Prepare(
    vtkOpenGLRenderWindow* window, int width, int height, int windowDepth, bool& resized);
  void Release(vtkWindow* w);

  /// Whether the targets exist, and the window whose context holds them. Weak: a window
  /// destroyed while the pass was not on its renderers leaves targets of no context any more.
  bool Exist() const { return this->GBuffer != nullptr; }
  vtkOpenGLRenderWindow* Window() const { return this->TargetsWindow; }

  /// The G-buffer draws against `depth`: its own target, or the one of the framebuffer it is
  /// composited into (ShareableDepth), which then needs neither a clear nor a copy.
  void AttachDepth(vtkTextureObject* depth);
  /// False while the G-buffer draws against the target's depth.
  bool HasOwnDepth() const
  {
    return this->GBuffer->GetDepthAttachmentAsTextureObject() == this->Depth;
  }

  vtkOpenGLFramebufferObject* Framebuffer() const { return this->GBuffer; }
  vtkTextureObject* Target(unsigned int i) const { return this->Targets[i]; }
  vtkTextureObject* OwnDepth() const { return this->Depth; }
  vtkTextureObject* Shaded() const { return this->Shaded_; }
  vtkOpenGLFramebufferObject* CompositeSource() const { return this->CompositeSource_; }
  int Width() const { return this->Width_; }
  int Height() const { return this->Height_; }

private:
  // What GL says of the first incomplete framebuffer, or null. A texture GL could not allocate
  // storage for (GL_OUT_OF_MEMORY, which vtkTextureObject only logs) leaves it incomplete.
  const char* IncompleteTarget(vtkOpenGLRenderWindow* window);

  vtkSmartPointer<vtkOpenGLFramebufferObject> GBuffer;
  vtkSmartPointer<vtkTextureObject> Targets[TargetCount];
  vtkSmartPointer<vtkTextureObject> Depth;
  vtkSmartPointer<vtkTextureObject> Shaded_;
  vtkSmartPointer<vtkOpenGLFramebufferObject> CompositeSource_;
  int Width_ = 0;
  int Height_ = 0;
  // The depth target's vtkTextureObject format.
  int DepthFormat = vtkTextureObject::Float32;
  vtkWeakPointer<vtkOpenGLRenderWindow> TargetsWindow;
};

} // namespace tableshade::rendering

#endif
