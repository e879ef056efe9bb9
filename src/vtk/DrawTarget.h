// SPDX-License-Identifier: BSD-3-Clause
// Internal to TableShade::Rendering: what the composite draws into, and what of it the G-buffer
// and the composite can use in place of their own targets.
#ifndef TABLESHADE_DRAW_TARGET_H
#define TABLESHADE_DRAW_TARGET_H

class vtkOpenGLFramebufferObject;
class vtkOpenGLRenderWindow;
class vtkRenderState;
class vtkRenderer;
class vtkTextureObject;

namespace tableshade::rendering
{

/// The renderer's viewport in the framebuffer it is drawn into: its origin there, and its size.
struct Viewport
{
  int x = 0;
  int y = 0;
  int width = 0;
  int height = 0;
};

/// The viewport of `renderer` for `s`. An enclosing pass's framebuffer holds the viewport alone,
/// from its origin (as vtkFramebufferPass and vtkSSAOPass lay theirs out).
Viewport ViewportOf(const vtkRenderState* s, vtkRenderer* renderer);

/// What the composite draws into: the framebuffer bound for drawing when the pass starts (the
/// window's, or a delegating pass's). The copy composite needs its depth in a format a depth
/// target can take, and one RGBA8 color buffer that reads back as the output's words.
struct WindowTarget
{
  unsigned int framebuffer = 0;
  unsigned int colorBuffer = 0; // GL_NONE
  int depthFormat = -1;         // a vtkTextureObject depth format, -1 for none usable
  bool rgba8 = false;
  int samples = 0;                  // GL_SAMPLES: 0 for a single-sampled target
  unsigned int drawFramebuffer = 0; // the binding, copy target or not

  bool Copyable() const { return this->rgba8 && this->depthFormat >= 0; }
};

/// The framebuffer bound for drawing now: a handful of state queries, no synchronisation with
/// the driver. The default framebuffer and multisampled ones are no copy targets (a zero
/// `framebuffer`); a multisampled one's `depthFormat` is still given.
WindowTarget QueryDrawFramebuffer();

/// VTK's framebuffer object that the composite draws into (the window's render framebuffer or
/// an enclosing pass's), when it is bound for drawing, its color copyable, and it holds the
/// G-buffer at its origin (x, y). Null otherwise.
vtkOpenGLFramebufferObject* VtkTarget(
  const vtkRenderState* s, vtkOpenGLRenderWindow* window, const WindowTarget& target, int x, int y);

/// The depth texture of VtkTarget, when the G-buffer can be drawn against it in place of its
/// own.
vtkTextureObject* ShareableDepth(vtkOpenGLFramebufferObject* framebuffer, int width, int height);

/// The color texture that VtkTarget draws into, when the shaded color can be uploaded into it
/// in place of a blit: linear, since an upload stores the bytes as they are where drawing (and
/// the blit) would encode them for an sRGB texture.
vtkTextureObject* UploadableColor(
  vtkOpenGLFramebufferObject* framebuffer, const WindowTarget& target, int width, int height);

} // namespace tableshade::rendering

#endif
