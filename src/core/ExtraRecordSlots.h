// SPDX-License-Identifier: BSD-3-Clause
#ifndef TABLESHADE_EXTRA_RECORD_SLOTS_H
#define TABLESHADE_EXTRA_RECORD_SLOTS_H

#include "FrameBuffer.h"
#include "PixelRect.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace tableshade
{

/**
 * The surfaces of a multisampled frame that its pixels' first samples do not show: one slot
 * for each, as the flags words count them (packing::ExtraRecordsShift), holding its pixel
 * (`x | y << 16`) and its record number (1 and up). Slots follow the pixels in the frame's order
 * (rows from the bottom, left to right), so a pixel's slots are contiguous and sorted by pixel
 * word, which the GPU searches. Storage only grows: steady frames allocate nothing.
 */
class ExtraRecordSlots
{
public:
  /// The pixel word of the padding slots, after every real one; their record number is 0.
  static constexpr std::uint32_t NoPixel = 0xFFFFFFFFu;

  /// Starts a frame of `samples` samples a pixel, of at most `capacity` slots.
  void Clear(int samples, std::size_t capacity = static_cast<std::size_t>(-1));
  /// Appends the slots of the pixels of `rect` (rows in increasing order across calls). Past
  /// the capacity, or where memory runs out, it stops: Complete() is then false, and the
  /// pixels counted so far keep their slots. Never throws.
  void Add(const FrameBuffer& frame, const PixelRect& rect) noexcept;
  /// Whether every edge pixel's slots are there.
  bool Complete() const { return this->Complete_; }
  /// Drops every slot of the frame (it is then not Complete()).
  void Drop()
  {
    this->Count_ = 0;
    this->Uncovered_.clear();
    this->Complete_ = false;
  }
  std::size_t Count() const { return this->Count_; }
  /// The pixels whose samples differ (packing::MixedBit): the edge pixels.
  std::size_t MixedCount() const { return this->MixedCount_; }
  /// Rows of `width` slots that hold them all.
  int Rows(int width) const
  {
    return static_cast<int>(
      (this->Count_ + static_cast<std::size_t>(width) - 1) / static_cast<std::size_t>(width));
  }
  /// Pads the slots with NoPixel to whole rows of `width`, and `extra` words more; false where
  /// memory ran out (the slots are then dropped).
  bool Pad(int width, std::size_t extra) noexcept;
  const std::uint32_t* Pixels() const { return this->Pixels_.data(); }
  const std::uint32_t* Records() const { return this->Records_.data(); }
  /// The slots of pixels whose first sample shows no surface: their record 1 is all they are.
  const std::vector<std::uint32_t>& UncoveredFirstSamples() const { return this->Uncovered_; }

private:
  int Samples_ = 0;
  std::size_t Capacity_ = 0;
  bool Complete_ = true;
  std::size_t Count_ = 0;
  std::size_t MixedCount_ = 0;
  std::vector<std::uint32_t> Pixels_;
  std::vector<std::uint32_t> Records_;
  std::vector<std::uint32_t> Uncovered_;
};

} // namespace tableshade

#endif
