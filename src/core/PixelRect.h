// SPDX-License-Identifier: BSD-3-Clause
#ifndef TABLESHADE_PIXEL_RECT_H
#define TABLESHADE_PIXEL_RECT_H

#include <algorithm>

namespace tableshade
{

/// A rectangle of pixels, origin at the bottom left as OpenGL counts them.
struct PixelRect
{
  int x = 0;
  int y = 0;
  int width = 0;
  int height = 0;

  bool Empty() const { return this->width <= 0 || this->height <= 0; }
  long long Area() const
  {
    return this->Empty() ? 0 : static_cast<long long>(this->width) * this->height;
  }
  /// The part of this rectangle inside [0, w) x [0, h).
  PixelRect ClippedTo(int w, int h) const
  {
    const int x0 = std::clamp(this->x, 0, std::max(w, 0));
    const int y0 = std::clamp(this->y, 0, std::max(h, 0));
    const int x1 = std::clamp(this->x + std::max(this->width, 0), x0, std::max(w, 0));
    const int y1 = std::clamp(this->y + std::max(this->height, 0), y0, std::max(h, 0));
    return { x0, y0, x1 - x0, y1 - y0 };
  }
};

} // namespace tableshade

#endif
