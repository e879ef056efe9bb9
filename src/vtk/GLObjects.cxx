// SPDX-License-Identifier: BSD-3-Clause
#include "GLObjects.h"

#include "vtkOpenGLFramebufferObject.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

namespace tableshade::rendering
{

vtkSmartPointer<vtkTextureObject> MakeTexture(vtkOpenGLRenderWindow* window, int samples)
{
  auto texture = vtkSmartPointer<vtkTextureObject>::New();
  texture->SetContext(window);
  texture->SetSamples(static_cast<unsigned int>(samples));
  if (samples == 0)
  {
    texture->SetMinificationFilter(vtkTextureObject::Nearest);
    texture->SetMagnificationFilter(vtkTextureObject::Nearest);
    texture->SetWrapS(vtkTextureObject::ClampToEdge);
    texture->SetWrapT(vtkTextureObject::ClampToEdge);
  }
  return texture;
}

void AllocateUnsigned(vtkTextureObject* texture, int width, int height, bool four)
{
  texture->SetInternalFormat(four ? GL_RGBA32UI : GL_R32UI);
  texture->SetFormat(four ? GL_RGBA_INTEGER : GL_RED_INTEGER);
  texture->SetDataType(GL_UNSIGNED_INT);
  texture->Allocate2D(width, height, four ? 4 : 1, VTK_UNSIGNED_INT);
}

void ReleaseTexture(vtkSmartPointer<vtkTextureObject>& texture, vtkWindow* window)
{
  if (texture)
  {
    texture->ReleaseGraphicsResources(window);
  }
  texture = nullptr;
}

void ReleaseFramebuffer(vtkSmartPointer<vtkOpenGLFramebufferObject>& framebuffer, vtkWindow* window)
{
  if (framebuffer)
  {
    framebuffer->ReleaseGraphicsResources(window);
  }
  framebuffer = nullptr;
}

vtkSmartPointer<vtkOpenGLFramebufferObject> MakeFramebuffer(vtkOpenGLRenderWindow* window,
  vtkTextureObject* const* colors, unsigned int count, vtkTextureObject* depth)
{
  auto framebuffer = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
  framebuffer->SetContext(window);
  framebuffer->Bind();
  for (unsigned int i = 0; i < count; ++i)
  {
    framebuffer->AddColorAttachment(i, colors[i]);
  }
  if (depth != nullptr)
  {
    framebuffer->AddDepthAttachment(depth);
  }
  return framebuffer;
}

const char* Incomplete(vtkOpenGLFramebufferObject* framebuffer)
{
  framebuffer->Bind(GL_DRAW_FRAMEBUFFER);
  const char* status = nullptr;
  return vtkOpenGLFramebufferObject::GetFrameBufferStatus(GL_DRAW_FRAMEBUFFER, status) ? nullptr
                                                                                       : status;
}

void DrawBuffers(unsigned int count)
{
  const GLenum buffers[4] = { GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2,
    GL_COLOR_ATTACHMENT3 };
  glDrawBuffers(static_cast<GLsizei>(count), buffers);
}

} // namespace tableshade::rendering
