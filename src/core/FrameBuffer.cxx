// SPDX-License-Identifier: BSD-3-Clause
#include "FrameBuffer.h"

#include <algorithm>

namespace tableshade
{
namespace
{
// Vector loads of the last pixels of a row may read up to this many pixels past it.
constexpr std::size_t PaddingPixels = 64;
} // namespace

FrameBuffer::FrameBuffer(int tableResolution)
  : Table_(tableResolution)
{
}

void FrameBuffer::Resize(int width, int height)
{
  width = std::max(width, 0);
  height = std::max(height, 0);
  if (width == this->Width_ && height == this->Height_)
  {
    return;
  }
  this->Width_ = width;
  this->Height_ = height;
  const std::size_t pixels = this->PixelCount() + PaddingPixels;
  // Assigning fresh vectors (rather than resize) returns memory when shrinking.
  this->Surface_ = std::vector<std::uint32_t>(pixels * SurfaceWords);
  this->Flags_ = std::vector<std::uint32_t>(pixels);
  this->Depth_ = std::vector<std::uint32_t>(pixels);
  this->Output_ = std::vector<std::uint32_t>(pixels);
  ++this->AllocationCount_;
}

GBufferPixel FrameBuffer::Pixel(int x, int y) const
{
  const std::size_t i = this->Index(x, y);
  return packing::UnpackPixel(this->Surface_.data() + SurfaceWords * i, this->Flags_[i],
    this->Depth_[i], this->FrameTag_, this->Sprites_.Any());
}

void FrameBuffer::SetPixel(int x, int y, const GBufferPixel& pixel)
{
  const std::size_t i = this->Index(x, y);
  packing::PackPixel(pixel, this->FrameTag_, this->Surface_.data() + SurfaceWords * i,
    this->Flags_[i], this->Depth_[i]);
}

void FrameBuffer::ClearInputs()
{
  std::fill(this->Flags_.begin(), this->Flags_.end(), 0u);
  this->FrameTag_ = 1;
}

bool FrameBuffer::NextFrameTag()
{
  if (this->FrameTag_ >= packing::MaximumFrameTag)
  {
    this->ClearInputs();
    return false;
  }
  ++this->FrameTag_;
  return true;
}

void FrameBuffer::SetTableResolution(int resolution)
{
  const SpecularTable candidate(resolution);
  if (candidate.Resolution() != this->Table_.Resolution())
  {
    this->Table_ = candidate;
  }
}

} // namespace tableshade
