// SPDX-License-Identifier: BSD-3-Clause
#include "FrameBuffer.h"

#include <algorithm>

namespace tableshade
{
namespace
{
// Planes start on 64-byte boundaries relative to the first one, so vector loads of one plane
// never straddle into the next.
constexpr std::size_t PlaneAlignment = 64 / sizeof(float);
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
  const std::size_t pixels = this->PixelCount();
  this->PlaneStride_ = (pixels + PlaneAlignment - 1) / PlaneAlignment * PlaneAlignment;
  // Assigning fresh vectors (rather than resize) returns memory when shrinking.
  this->Planes_ = std::vector<float>(this->PlaneStride_ * static_cast<std::size_t>(Plane::Count));
  // Padded like the planes: vector loads of the last pixels stay inside the allocation.
  this->Rows_ = std::vector<SpecularRow>(this->PlaneStride_);
  ++this->AllocationCount_;
}

float* FrameBuffer::Data(Plane plane)
{
  return this->Planes_.data() + this->PlaneStride_ * static_cast<std::size_t>(plane);
}

const float* FrameBuffer::Data(Plane plane) const
{
  return this->Planes_.data() + this->PlaneStride_ * static_cast<std::size_t>(plane);
}

void FrameBuffer::SetTableResolution(int resolution)
{
  const SpecularTable candidate(resolution);
  if (candidate.Resolution() != this->Table_.Resolution())
  {
    this->Table_ = candidate;
  }
}

void FrameBuffer::ClearInputs(float backgroundR, float backgroundG, float backgroundB)
{
  const std::size_t pixels = this->PixelCount();
  const auto fill = [&](Plane plane, float value)
  { std::fill_n(this->Data(plane), pixels, value); };
  fill(Plane::AmbientR, backgroundR);
  fill(Plane::AmbientG, backgroundG);
  fill(Plane::AmbientB, backgroundB);
  fill(Plane::Depth, 1.0f);
  for (Plane plane : { Plane::NormalX,
         Plane::NormalY,
         Plane::NormalZ,
         Plane::DiffuseR,
         Plane::DiffuseG,
         Plane::DiffuseB,
         Plane::SpecularR,
         Plane::SpecularG,
         Plane::SpecularB })
  {
    fill(plane, 0.0f);
  }
  std::fill(this->Rows_.begin(), this->Rows_.end(), SpecularRow{ 0 });
}

} // namespace tableshade
