// SPDX-License-Identifier: BSD-3-Clause
// Internal to TableShade::Rendering.
#ifndef TABLESHADE_WINDOW_COLOR_BANDS_H
#define TABLESHADE_WINDOW_COLOR_BANDS_H

#include "DrawTarget.h"
#include "PixelRect.h"

#include <cstdint>

namespace tableshade::rendering
{

/// The window's color under the covered rectangle, read band by band beside the G-buffer's for
/// the copy composite, which writes the uncovered pixels back unchanged (or one pixel of it,
/// where that color is known to be the same everywhere). The window's
/// framebuffer is bound for each band by glBindFramebuffer itself and the one bound before it
/// again after, and its read buffer is given back at the end, so that VTK's record of both
/// stays true without a state call per band.
class WindowColorBands
{
public:
  /// Reads nothing unless `enabled`. The pack row layout is the caller's.
  WindowColorBands(bool enabled, const WindowTarget& window, int originX, int originY);
  ~WindowColorBands();
  WindowColorBands(const WindowColorBands&) = delete;
  WindowColorBands& operator=(const WindowColorBands&) = delete;

  /// The band's RGBA8 pixels to `output`'s pixel at (band.x, band.y), red in the least
  /// significant byte, as the output holds them.
  void Read(const tableshade::PixelRect& band, std::uint32_t* output, int rowLength) const;
  /// One pixel's RGBA8 word, as Read() stores it; 0 unless enabled.
  std::uint32_t ReadPixel(int x, int y) const;

private:
  bool Enabled;
  unsigned int Window;
  int OriginX;
  int OriginY;
  int Bound = 0;
  int WindowReadBuffer = 0; // GL_NONE
};

} // namespace tableshade::rendering

#endif
