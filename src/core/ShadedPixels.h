// SPDX-License-Identifier: BSD-3-Clause
#ifndef TABLESHADE_SHADED_PIXELS_H
#define TABLESHADE_SHADED_PIXELS_H

#include <cstddef>

namespace tableshade
{

/// What a shading call did: the pixels a surface covers, and how many of them are of surfaces
/// drawn with lighting, which the lights shaded (whether or not one reaches them); the others
/// kept their ambient color.
struct ShadedPixels
{
  std::size_t covered = 0;
  std::size_t lit = 0;

  ShadedPixels& operator+=(const ShadedPixels& other)
  {
    this->covered += other.covered;
    this->lit += other.lit;
    return *this;
  }
};

} // namespace tableshade

#endif
