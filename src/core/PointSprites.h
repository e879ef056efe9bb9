// SPDX-License-Identifier: BSD-3-Clause
#ifndef TABLESHADE_POINT_SPRITES_H
#define TABLESHADE_POINT_SPRITES_H

#include "GBufferPacking.h"

#include <array>

namespace tableshade
{

/**
 * VTK's point sprites (points rendered as spheres) in one frame, by class (GBufferPacking.h).
 * VTK lights every pixel of a sprite at the sprite's centre: that lies the class's radius, in
 * pixels, times the pixel's normal's x and y away from the pixel (VTK's sprite normal is the
 * offset from the centre over the radius). Class 0 is no sprite.
 */
struct PointSprites
{
  std::array<float, packing::SpriteClasses> radius{};

  /// Whether the frame's row fields carry sprite classes.
  bool Any() const
  {
    for (int c = 1; c < packing::SpriteClasses; ++c)
    {
      if (this->radius[c] > 0.0f)
      {
        return true;
      }
    }
    return false;
  }
};

} // namespace tableshade

#endif
