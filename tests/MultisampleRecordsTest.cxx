// SPDX-License-Identifier: BSD-3-Clause
// The CPU side of multisampled frames: the edge pixels' slots, and shading records that lie
// apart from their pixels exactly as the frame's own pixels shade.
#include "ExtraRecordSlots.h"
#include "FrameBuffer.h"
#include "GBufferPacking.h"
#include "RandomFrame.h"
#include "ShadingKernel.h"
#include "TaskRunner.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace tableshade
{
namespace
{
std::uint32_t Extra(std::uint32_t count)
{
  return count << packing::ExtraRecordsShift;
}

TEST(ExtraRecordSlots, OneSlotPerOtherSurfaceInPixelOrder)
{
  FrameBuffer frame;
  frame.Resize(8, 4);
  const std::uint32_t covered = frame.FrameTag() << packing::FrameTagShift;
  const std::uint32_t mixed = packing::MixedBit;
  frame.Flags()[1 * 8 + 5] = covered | mixed | Extra(2);
  frame.Flags()[0 * 8 + 6] = covered | mixed | Extra(1);
  // The first sample shows nothing, the others all of 4 surfaces or more.
  frame.Flags()[3 * 8 + 0] = mixed | Extra(packing::ManyExtraRecords);
  frame.Flags()[2 * 8 + 2] = covered;         // an interior pixel
  frame.Flags()[2 * 8 + 3] = covered | mixed; // a silhouette: other samples show nothing
  ExtraRecordSlots slots;
  slots.Clear(8);
  slots.Add(frame, { 0, 0, 8, 2 });
  slots.Add(frame, { 0, 2, 8, 2 });
  ASSERT_EQ(slots.Count(), 1u + 2u + 7u);
  EXPECT_EQ(slots.MixedCount(), 4u);
  const std::vector<std::uint32_t> pixels(slots.Pixels(), slots.Pixels() + slots.Count());
  const std::vector<std::uint32_t> records(slots.Records(), slots.Records() + slots.Count());
  const std::uint32_t first = 6u;
  const std::uint32_t second = 5u | (1u << 16);
  const std::uint32_t third = 0u | (3u << 16);
  EXPECT_EQ(pixels,
    (std::vector<std::uint32_t>{
      first, second, second, third, third, third, third, third, third, third }));
  EXPECT_EQ(records, (std::vector<std::uint32_t>{ 1, 1, 2, 1, 2, 3, 4, 5, 6, 7 }));
  EXPECT_EQ(slots.UncoveredFirstSamples(), std::vector<std::uint32_t>{ 3u });
  slots.Pad(4, 2);
  EXPECT_EQ(slots.Rows(4), 3);
  for (std::size_t i = slots.Count(); i < 14; ++i)
  {
    EXPECT_EQ(slots.Pixels()[i], ExtraRecordSlots::NoPixel);
    EXPECT_EQ(slots.Records()[i], 0u);
  }
  // The next frame starts empty, and four samples make a "many" three slots.
  slots.Clear(4);
  slots.Add(frame, { 0, 3, 8, 1 });
  EXPECT_EQ(slots.Count(), 3u);
  EXPECT_EQ(slots.MixedCount(), 1u);
}

TEST(ShadingKernel, RecordsApartFromTheirPixelsShadeAsThePixelsDo)
{
  std::mt19937 random(11);
  FrameBuffer frame;
  frame.Resize(97, 83);
  const test::RandomFrame scene = test::MakeRandomFrame(frame, random, 8);
  ShadingKernel kernel;
  kernel.Prepare(frame, scene.lights, scene.settings, scene.view);
  SerialRunner one;
  kernel.Shade(frame, one);

  // Every third pixel, last first, as records of a frame 16 wide.
  std::vector<std::size_t> chosen;
  for (std::size_t i = frame.PixelCount(); i >= 3; i -= 3)
  {
    chosen.push_back(i - 1);
  }
  FrameBuffer records;
  const int rows = static_cast<int>((chosen.size() + 15) / 16);
  records.Resize(16, rows);
  std::vector<std::uint32_t> pixels(16 * rows + ShadingKernel::RecordPadding, 0xFFFFFFFFu);
  for (std::size_t k = 0; k < chosen.size(); ++k)
  {
    const std::size_t p = chosen[k];
    std::copy_n(frame.Surface() + 4 * p, 4, records.Surface() + 4 * k);
    records.Flags()[k] = frame.Flags()[p];
    records.Depth()[k] = frame.Depth()[p];
    pixels[k] = static_cast<std::uint32_t>(p % 97) | static_cast<std::uint32_t>(p / 97) << 16;
  }
  ThreadPool pool(3);
  const ShadedPixels counts =
    kernel.ShadeRecords(records, rows, frame.Table(), pixels.data(), 97, 83, pool);
  long compared = 0;
  for (std::size_t k = 0; k < chosen.size(); ++k)
  {
    if (frame.Pixel(static_cast<int>(chosen[k] % 97), static_cast<int>(chosen[k] / 97)).covered)
    {
      ASSERT_EQ(records.Output()[k], frame.Output()[chosen[k]]) << "record " << k;
      ++compared;
    }
  }
  EXPECT_EQ(static_cast<long>(counts.covered), compared);
  EXPECT_GT(compared, 2000);
}

} // namespace
} // namespace tableshade
