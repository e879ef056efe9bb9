// SPDX-License-Identifier: BSD-3-Clause
#ifndef TABLESHADE_LINEAR_IMAGE_H
#define TABLESHADE_LINEAR_IMAGE_H

#include <cstddef>
#include <vector>

namespace tableshade
{

/**
 * The kernel's colors before they are rounded to 8 bits, one float plane per channel. Only for
 * measuring the kernel (tests, benchmarks): the render pass never asks for it.
 */
class LinearImage
{
public:
  LinearImage() = default;
  LinearImage(int width, int height) { this->Resize(width, height); }

  void Resize(int width, int height)
  {
    this->Width_ = width > 0 ? width : 0;
    this->Height_ = height > 0 ? height : 0;
    const std::size_t pixels = static_cast<std::size_t>(this->Width_) * this->Height_;
    for (std::vector<float>& plane : this->Planes_)
    {
      plane.assign(pixels, 0.0f);
    }
  }
  int Width() const { return this->Width_; }
  int Height() const { return this->Height_; }
  float* Data(int channel) { return this->Planes_[channel].data(); }
  const float* Data(int channel) const { return this->Planes_[channel].data(); }
  float At(int channel, int x, int y) const
  {
    return this->Planes_[channel][static_cast<std::size_t>(y) * this->Width_ + x];
  }

private:
  int Width_ = 0;
  int Height_ = 0;
  std::vector<float> Planes_[3];
};

} // namespace tableshade

#endif
