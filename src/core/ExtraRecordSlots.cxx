// SPDX-License-Identifier: BSD-3-Clause
#include "ExtraRecordSlots.h"

#include "GBufferPacking.h"

#include <algorithm>
#include <new>

namespace tableshade
{

void ExtraRecordSlots::Clear(int samples, std::size_t capacity)
{
  this->Samples_ = samples;
  this->Capacity_ = capacity;
  this->Complete_ = true;
  this->Count_ = 0;
  this->MixedCount_ = 0;
  this->Uncovered_.clear();
}

void ExtraRecordSlots::Add(const FrameBuffer& frame, const PixelRect& rect) noexcept
{
  if (!this->Complete_)
  {
    return;
  }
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
      if (this->Count_ + slots > this->Capacity_)
      {
        this->Complete_ = false;
        return;
      }
      try
      {
        if ((flags[x] >> packing::FrameTagShift) != tag)
        {
          this->Uncovered_.push_back(static_cast<std::uint32_t>(this->Count_));
        }
        if (this->Pixels_.size() < this->Count_ + slots)
        {
          this->Pixels_.resize(2 * (this->Count_ + slots));
          this->Records_.resize(this->Pixels_.size());
        }
      }
      catch (const std::bad_alloc&)
      {
        this->Complete_ = false;
        return;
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

bool ExtraRecordSlots::Pad(int width, std::size_t extra) noexcept
{
  const std::size_t padded = static_cast<std::size_t>(this->Rows(width)) * width + extra;
  try
  {
    if (this->Pixels_.size() < padded)
    {
      this->Pixels_.resize(padded);
      this->Records_.resize(padded);
    }
  }
  catch (const std::bad_alloc&)
  {
    this->Drop();
    return false;
  }
  std::fill(this->Pixels_.begin() + this->Count_, this->Pixels_.begin() + padded, NoPixel);
  std::fill(this->Records_.begin() + this->Count_, this->Records_.begin() + padded, 0u);
  return true;
}

} // namespace tableshade
