// SPDX-License-Identifier: BSD-3-Clause
#include "WindowColorBands.h"

#include "vtk_glew.h"

#include <cstddef>

namespace tableshade::rendering
{

WindowColorBands::WindowColorBands(
  bool enabled, const WindowTarget& window, int originX, int originY)
  : Enabled(enabled)
  , Window(window.framebuffer)
  , OriginX(originX)
  , OriginY(originY)
{
  if (this->Enabled)
  {
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &this->Bound);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, this->Window);
    glGetIntegerv(GL_READ_BUFFER, &this->WindowReadBuffer);
    glReadBuffer(window.colorBuffer);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(this->Bound));
  }
}

WindowColorBands::~WindowColorBands()
{
  if (this->Enabled)
  {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, this->Window);
    glReadBuffer(static_cast<GLenum>(this->WindowReadBuffer));
    glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(this->Bound));
  }
}

void WindowColorBands::Read(
  const tableshade::PixelRect& band, std::uint32_t* output, int rowLength) const
{
  if (this->Enabled)
  {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, this->Window);
    glReadPixels(this->OriginX + band.x, this->OriginY + band.y, band.width, band.height, GL_RGBA,
      GL_UNSIGNED_INT_8_8_8_8_REV, output + static_cast<std::size_t>(band.y) * rowLength + band.x);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(this->Bound));
  }
}

std::uint32_t WindowColorBands::ReadPixel(int x, int y) const
{
  std::uint32_t word = 0;
  if (this->Enabled)
  {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, this->Window);
    glReadPixels(
      this->OriginX + x, this->OriginY + y, 1, 1, GL_RGBA, GL_UNSIGNED_INT_8_8_8_8_REV, &word);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(this->Bound));
  }
  return word;
}

} // namespace tableshade::rendering
