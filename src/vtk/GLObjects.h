// SPDX-License-Identifier: BSD-3-Clause
// Internal to TableShade::Rendering: the textures, framebuffers and quad programs of the
// G-buffers, made and released alike wherever a stage needs one.
#ifndef TABLESHADE_GL_OBJECTS_H
#define TABLESHADE_GL_OBJECTS_H

#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderUtilities.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkShaderProgram.h"
#include "vtkSmartPointer.h"

class vtkOpenGLFramebufferObject;
class vtkTextureObject;
class vtkWindow;

namespace tableshade::rendering
{

/// A texture of `window` of `samples` samples; single-sampled, with nearest filtering and
/// clamped edges, as the targets are read texel for texel.
vtkSmartPointer<vtkTextureObject> MakeTexture(vtkOpenGLRenderWindow* window, int samples);

/// Allocates `texture` as an unsigned-integer target: RGBA32UI when `four`, else R32UI.
void AllocateUnsigned(vtkTextureObject* texture, int width, int height, bool four);

void ReleaseTexture(vtkSmartPointer<vtkTextureObject>& texture, vtkWindow* window);
void ReleaseFramebuffer(
  vtkSmartPointer<vtkOpenGLFramebufferObject>& framebuffer, vtkWindow* window);

/// A framebuffer of `window` with `count` color targets and, if given, a depth target; it is
/// left bound (the caller pushes and pops the bindings).
vtkSmartPointer<vtkOpenGLFramebufferObject> MakeFramebuffer(vtkOpenGLRenderWindow* window,
  vtkTextureObject* const* colors, unsigned int count, vtkTextureObject* depth);

/// What GL says of `framebuffer`, bound for drawing here, when it is incomplete; else null.
const char* Incomplete(vtkOpenGLFramebufferObject* framebuffer);

/// The bound framebuffer's first `count` (at most 4) color attachments as the draw buffers,
/// told to GL alone.
void DrawBuffers(unsigned int count);

/// The program of `quad`, made on first use from the code `fragment()` gives (only then: the
/// steady frames build no string), ready to draw; null where it did not compile.
template <typename Code>
vtkShaderProgram* ReadyQuad(
  vtkOpenGLRenderWindow* window, vtkOpenGLQuadHelper*& quad, Code fragment)
{
  if (quad == nullptr)
  {
    quad = new vtkOpenGLQuadHelper(window,
      vtkOpenGLRenderUtilities::GetFullScreenQuadVertexShader().c_str(), fragment().c_str(), "");
  }
  else
  {
    window->GetShaderCache()->ReadyShaderProgram(quad->Program);
  }
  if (quad->Program == nullptr || !quad->Program->GetCompiled())
  {
    return nullptr;
  }
  return quad->Program;
}

} // namespace tableshade::rendering

#endif
