// SPDX-License-Identifier: BSD-3-Clause
#include "FrameBuffer.h"

#include <gtest/gtest.h>

namespace
{
using tableshade::FrameBuffer;
using tableshade::GBufferPixel;

TEST(FrameBuffer, ResizingToTheSameSizeAllocatesNothing)
{
  FrameBuffer frame;
  frame.Resize(640, 480);
  EXPECT_EQ(frame.AllocationCount(), 1u);
  const std::uint32_t* flags = frame.Flags();
  for (int i = 0; i < 10; ++i)
  {
    frame.Resize(640, 480);
  }
  EXPECT_EQ(frame.AllocationCount(), 1u);
  EXPECT_EQ(frame.Flags(), flags);
}

TEST(FrameBuffer, ResizingReallocatesOnce)
{
  FrameBuffer frame;
  frame.Resize(640, 480);
  frame.Resize(800, 600);
  EXPECT_EQ(frame.AllocationCount(), 2u);
  EXPECT_EQ(frame.PixelCount(), 800u * 600u);
  // Same pixel count, other shape: a new size too (rows change length).
  frame.Resize(600, 800);
  EXPECT_EQ(frame.AllocationCount(), 3u);
}

TEST(FrameBuffer, TwentyEightBytesAPixel)
{
  // The two G-buffer texels as the GPU packs them, and the RGBA8 output.
  EXPECT_EQ(FrameBuffer::BytesPerPixel, 28u);
}

TEST(FrameBuffer, PixelsRoundTripThroughThePacking)
{
  FrameBuffer frame;
  frame.Resize(5, 4);
  frame.ClearInputs();
  GBufferPixel pixel;
  pixel.covered = true;
  pixel.lit = true;
  pixel.viewZ = -0.25f;
  pixel.normal = { 0.0f, 0.0f, -3.0f };
  pixel.ambient = { 0.1f, 0.2f, 0.3f };
  pixel.diffuse = { 0.4f, 0.5f, 0.6f };
  pixel.specular = { 0.7f, 0.8f, 0.9f };
  pixel.row = 17;
  frame.SetPixel(4, 3, pixel);
  const GBufferPixel back = frame.Pixel(4, 3);
  EXPECT_TRUE(back.covered);
  EXPECT_TRUE(back.lit);
  EXPECT_EQ(back.row, 17);
  EXPECT_EQ(back.viewZ, -0.25f);
  EXPECT_NEAR(back.normal.z, -1.0f, 1e-6f);
  EXPECT_NEAR(back.specular.b, 0.9f, 0.5f / 4095.0f + 1e-7f);
  EXPECT_FALSE(frame.Pixel(3, 3).covered);
  EXPECT_FALSE(frame.Pixel(0, 0).covered);
}

TEST(FrameBuffer, ZeroAndNegativeSizesHoldNoPixel)
{
  FrameBuffer frame;
  frame.Resize(0, 100);
  EXPECT_EQ(frame.PixelCount(), 0u);
  frame.Resize(-5, -5);
  EXPECT_EQ(frame.Width(), 0);
  EXPECT_EQ(frame.PixelCount(), 0u);
  frame.ClearInputs();
}

TEST(FrameBuffer, TableIsKeptUnlessTheResolutionChanges)
{
  FrameBuffer frame;
  frame.Table().RowFor(40.0f);
  frame.SetTableResolution(1000); // rounds to the current 1024
  EXPECT_EQ(frame.Table().RowCount(), 1u);
  frame.SetTableResolution(2048);
  EXPECT_EQ(frame.Table().Resolution(), 2048);
  EXPECT_EQ(frame.Table().RowCount(), 0u);
}

TEST(FrameBuffer, PixelsOfEarlierFramesAreBackgroundUntilTheTagsRunOut)
{
  FrameBuffer frame;
  frame.Resize(3, 1);
  frame.ClearInputs();
  GBufferPixel pixel;
  pixel.covered = true;
  frame.SetPixel(0, 0, pixel);
  EXPECT_TRUE(frame.Pixel(0, 0).covered);
  // Each later frame sees the pixel as background; none of them clears anything...
  for (std::uint32_t tag = 2; tag <= tableshade::packing::MaximumFrameTag; ++tag)
  {
    EXPECT_TRUE(frame.NextFrameTag());
    EXPECT_EQ(frame.FrameTag(), tag);
    EXPECT_FALSE(frame.Pixel(0, 0).covered) << tag;
    frame.SetPixel(1, 0, pixel);
  }
  // ... until the tags run out: then the words are cleared and tag 1 comes back, with no
  // pixel of tag 1 left over.
  EXPECT_FALSE(frame.NextFrameTag());
  EXPECT_EQ(frame.FrameTag(), 1u);
  EXPECT_FALSE(frame.Pixel(0, 0).covered);
  EXPECT_FALSE(frame.Pixel(1, 0).covered);
}

TEST(FrameBuffer, ClearInputsMarksEveryPixelAsBackground)
{
  FrameBuffer frame;
  frame.Resize(4, 3);
  GBufferPixel pixel;
  pixel.covered = true;
  for (int y = 0; y < 3; ++y)
  {
    for (int x = 0; x < 4; ++x)
    {
      frame.SetPixel(x, y, pixel);
    }
  }
  frame.ClearInputs();
  for (int y = 0; y < 3; ++y)
  {
    for (int x = 0; x < 4; ++x)
    {
      EXPECT_FALSE(frame.Pixel(x, y).covered);
    }
  }
}

} // namespace
