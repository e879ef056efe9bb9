// SPDX-License-Identifier: BSD-3-Clause
#include "FrameBuffer.h"

#include <gtest/gtest.h>

namespace
{
using tableshade::FrameBuffer;
using tableshade::Plane;

TEST(FrameBuffer, ResizingToTheSameSizeAllocatesNothing)
{
  FrameBuffer frame;
  frame.Resize(640, 480);
  EXPECT_EQ(frame.AllocationCount(), 1u);
  const float* depth = frame.Data(Plane::Depth);
  for (int i = 0; i < 10; ++i)
  {
    frame.Resize(640, 480);
  }
  EXPECT_EQ(frame.AllocationCount(), 1u);
  EXPECT_EQ(frame.Data(Plane::Depth), depth);
}

TEST(FrameBuffer, ResizingReallocatesOnce)
{
  FrameBuffer frame;
  frame.Resize(640, 480);
  frame.Resize(800, 600);
  EXPECT_EQ(frame.AllocationCount(), 2u);
  EXPECT_EQ(frame.PixelCount(), 800u * 600u);
  // Same pixel count, other shape: the planes' stride changes, so this is a new size too.
  frame.Resize(600, 800);
  EXPECT_EQ(frame.AllocationCount(), 3u);
}

TEST(FrameBuffer, PlanesDoNotOverlap)
{
  FrameBuffer frame;
  frame.Resize(33, 7);
  for (int p = 0; p + 1 < static_cast<int>(Plane::Count); ++p)
  {
    EXPECT_GE(frame.Data(static_cast<Plane>(p + 1)) - frame.Data(static_cast<Plane>(p)),
      static_cast<std::ptrdiff_t>(frame.PixelCount()));
  }
}

TEST(FrameBuffer, ZeroAndNegativeSizesHoldNoPixel)
{
  FrameBuffer frame;
  frame.Resize(0, 100);
  EXPECT_EQ(frame.PixelCount(), 0u);
  frame.Resize(-5, -5);
  EXPECT_EQ(frame.Width(), 0);
  EXPECT_EQ(frame.PixelCount(), 0u);
  frame.ClearInputs(0.0f, 0.0f, 0.0f);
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

TEST(FrameBuffer, ClearInputsMarksEveryPixelAsBackground)
{
  FrameBuffer frame;
  frame.Resize(4, 3);
  frame.ClearInputs(0.2f, 0.3f, 0.4f);
  for (std::size_t i = 0; i < frame.PixelCount(); ++i)
  {
    EXPECT_EQ(frame.Data(Plane::Depth)[i], 1.0f);
    EXPECT_EQ(frame.Data(Plane::AmbientG)[i], 0.3f);
    EXPECT_EQ(frame.Data(Plane::NormalZ)[i], 0.0f);
  }
}

} // namespace
