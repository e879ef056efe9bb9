// SPDX-License-Identifier: BSD-3-Clause
#include "DrawTarget.h"

#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkRenderState.h"
#include "vtkRenderer.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

namespace tableshade::rendering
{
namespace
{
// The vtkTextureObject depth format equal to the attachment's, -1 for depth with stencil
// (which a depth-only target cannot match) or none.
int DepthFormatOf(GLenum attachment)
{
  GLint objectType = GL_NONE;
  glGetFramebufferAttachmentParameteriv(
    GL_DRAW_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &objectType);
  if (objectType == GL_NONE)
  {
    return -1;
  }
  GLint depthBits = 0;
  GLint stencilBits = 0;
  GLint componentType = GL_NONE;
  glGetFramebufferAttachmentParameteriv(
    GL_DRAW_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, &depthBits);
  glGetFramebufferAttachmentParameteriv(
    GL_DRAW_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE, &stencilBits);
  glGetFramebufferAttachmentParameteriv(
    GL_DRAW_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE, &componentType);
  if (stencilBits != 0)
  {
    return -1;
  }
  if (componentType == GL_FLOAT && depthBits == 32)
  {
    return vtkTextureObject::Float32;
  }
  if (componentType == GL_UNSIGNED_NORMALIZED)
  {
    switch (depthBits)
    {
      case 16:
        return vtkTextureObject::Fixed16;
      case 24:
        return vtkTextureObject::Fixed24;
      case 32:
        return vtkTextureObject::Fixed32;
      default:
        break;
    }
  }
  return -1;
}

bool IsRgba8(GLenum attachment)
{
  GLint objectType = GL_NONE;
  glGetFramebufferAttachmentParameteriv(
    GL_DRAW_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &objectType);
  if (objectType == GL_NONE)
  {
    return false;
  }
  GLint componentType = GL_NONE;
  glGetFramebufferAttachmentParameteriv(
    GL_DRAW_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE, &componentType);
  const GLenum sizes[4] = { GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE,
    GL_FRAMEBUFFER_ATTACHMENT_GREEN_SIZE, GL_FRAMEBUFFER_ATTACHMENT_BLUE_SIZE,
    GL_FRAMEBUFFER_ATTACHMENT_ALPHA_SIZE };
  for (const GLenum size : sizes)
  {
    GLint bits = 0;
    glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, attachment, size, &bits);
    if (bits != 8)
    {
      return false;
    }
  }
  return componentType == GL_UNSIGNED_NORMALIZED;
}

// A single-sampled 2D texture exactly the size of the G-buffer.
bool MatchesGBuffer(vtkTextureObject* texture, int width, int height)
{
  return texture != nullptr && texture->GetTarget() == GL_TEXTURE_2D &&
    texture->GetSamples() == 0 && texture->GetWidth() == static_cast<unsigned int>(width) &&
    texture->GetHeight() == static_cast<unsigned int>(height);
}
} // namespace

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

WindowTarget QueryDrawFramebuffer()
{
  WindowTarget target;
  GLint framebuffer = 0;
  GLint samples = 0;
  GLint second = GL_NONE;
  GLint first = GL_NONE;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &framebuffer);
  glGetIntegerv(GL_SAMPLES, &samples);
  glGetIntegerv(GL_DRAW_BUFFER0, &first);
  glGetIntegerv(GL_DRAW_BUFFER1, &second);
  // VTK draws into framebuffer objects of its own; the default framebuffer, and multisampled
  // ones (a single-sampled source cannot be blitted into them), get the drawn composite.
  target.samples = samples;
  target.drawFramebuffer = static_cast<unsigned int>(framebuffer);
  if (framebuffer == 0)
  {
    return target;
  }
  if (samples != 0)
  {
    // A multisampled G-buffer of this depth format can have its depth copied in.
    target.depthFormat = DepthFormatOf(GL_DEPTH_ATTACHMENT);
    return target;
  }
  target.framebuffer = static_cast<unsigned int>(framebuffer);
  target.depthFormat = DepthFormatOf(GL_DEPTH_ATTACHMENT);
  target.colorBuffer = static_cast<unsigned int>(first);
  target.rgba8 = first != GL_NONE && second == GL_NONE && IsRgba8(static_cast<GLenum>(first));
  return target;
}

vtkOpenGLFramebufferObject* VtkTarget(
  const vtkRenderState* s, vtkOpenGLRenderWindow* window, const WindowTarget& target, int x, int y)
{
  vtkOpenGLFramebufferObject* framebuffer = s->GetFrameBuffer() != nullptr
    ? vtkOpenGLFramebufferObject::SafeDownCast(s->GetFrameBuffer())
    : window->GetRenderFramebuffer();
  if (framebuffer == nullptr || target.framebuffer == 0 || !target.rgba8 || x != 0 || y != 0 ||
    framebuffer->GetFBOIndex() != target.framebuffer)
  {
    return nullptr;
  }
  return framebuffer;
}

vtkTextureObject* ShareableDepth(vtkOpenGLFramebufferObject* framebuffer, int width, int height)
{
  vtkTextureObject* depth =
    framebuffer != nullptr ? framebuffer->GetDepthAttachmentAsTextureObject() : nullptr;
  return MatchesGBuffer(depth, width, height) ? depth : nullptr;
}

vtkTextureObject* UploadableColor(
  vtkOpenGLFramebufferObject* framebuffer, const WindowTarget& target, int width, int height)
{
  if (framebuffer == nullptr || target.colorBuffer < GL_COLOR_ATTACHMENT0 ||
    target.colorBuffer >= GL_COLOR_ATTACHMENT0 + 16)
  {
    return nullptr;
  }
  GLint encoding = GL_NONE;
  glGetFramebufferAttachmentParameteriv(
    GL_DRAW_FRAMEBUFFER, target.colorBuffer, GL_FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING, &encoding);
  if (encoding != GL_LINEAR)
  {
    return nullptr;
  }
  vtkTextureObject* color =
    framebuffer->GetColorAttachmentAsTextureObject(target.colorBuffer - GL_COLOR_ATTACHMENT0);
  return MatchesGBuffer(color, width, height) ? color : nullptr;
}

} // namespace tableshade::rendering
