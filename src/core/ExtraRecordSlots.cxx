// SPDX-License-Identifier: BSD-3-Clause
#include "ExtraRecordSlots.h"

#include "GBufferPacking.h"

#include <algorithm>

namespace tableshade
{

void ExtraRecordSlots::Clear(int samples)
{
  this->Samples_ = samples;
  this->Count_ = 0;
  this->MixedCount_ = 0;
  this->Uncovered_.clear();
}

void ExtraRecordSlots::Add(const FrameBuffer& frame, const PixelRect& rect)
{
  const PixelRect r = rect.ClippedTo(frame.Width(), frame.Height());
  const std::uint32_t tag = frame.FrameTag();
  const std::uint32_t many =
    static_cast<std::uint32_t>(this->Samples_ > 1 ? this->Samples_ - 1 : 0);
  for (int y = r.y; y < r.y + r.height; ++y)
  {
    const std::uint32_t* flags =
      frame.Flags() + static_cast<std::size_t>(y) * static_cast<std::size_t>(frame.Width());
    for (int x = r.x; x < r.x + r.width; ++x)
    {
      if ((flags[x] & packing::MixedBit) == 0)
      {
        continue;
      }
      ++this->MixedCount_;
      const std::uint32_t pixel =
        static_cast<std::uint32_t>(x) | (static_cast<std::uint32_t>(y) << 16);
      const std::uint32_t extra =
        (flags[x] >> packing::ExtraRecordsShift) & packing::ExtraRecordsMask;
      if (extra == 0)
      {
        continue;
      }
      const std::uint32_t slots = extra == packing::ManyExtraRecords ? many : extra;
      if ((flags[x] >> packing::FrameTagShift) != tag)
      {
        this->Uncovered_.push_back(static_cast<std::uint32_t>(this->Count_));
      }
      if (this->Pixels_.size() < this->Count_ + slots)
      {
        this->Pixels_.resize(2 * (this->Count_ + slots));
        this->Records_.resize(this->Pixels_.size());
      }
      for (std::uint32_t j = 1; j <= slots; ++j)
      {
        this->Pixels_[this->Count_] = pixel;
        this->Records_[this->Count_] = j;
        ++this->Count_;
      }
    }
  }
}

void ExtraRecordSlots::Pad(int width, std::size_t extra)
{
  const std::size_t padded = static_cast<std::size_t>(this->Rows(width)) * width + extra;
  if (this->Pixels_.size() < padded)
  {
    this->Pixels_.resize(padded);
    this->Records_.resize(padded);
  }
  std::fill(this->Pixels_.begin() + this->Count_, this->Pixels_.begin() + padded, NoPixel);
  std::fill(this->Records_.begin() + this->Count_, this->Records_.begin() + padded, 0u);
}

} // namespace tableshade
