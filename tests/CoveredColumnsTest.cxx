// SPDX-License-Identifier: BSD-3-Clause
#include "CoveredColumns.h"
#include "GBufferPacking.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <random>

namespace
{
using namespace tableshade;

// The columns by brute force: every pixel of the rectangle.
PixelRect Expected(const FrameBuffer& frame, const PixelRect& rect)
{
  const PixelRect r = rect.ClippedTo(frame.Width(), frame.Height());
  int first = r.x + r.width;
  int last = r.x - 1;
  for (int y = r.y; y < r.y + r.height; ++y)
  {
    for (int x = r.x; x < r.x + r.width; ++x)
    {
      if (frame.Pixel(x, y).covered)
      {
        first = std::min(first, x);
        last = std::max(last, x);
      }
    }
  }
  return last >= first ? PixelRect{ first, r.y, last - first + 1, r.height }
                       : PixelRect{ r.x, r.y, 0, r.height };
}

void ExpectSame(const PixelRect& got, const PixelRect& expected, const PixelRect& rect)
{
  EXPECT_EQ(got.width, expected.width) << rect.x << "," << rect.y << " " << rect.width;
  EXPECT_EQ(got.height, expected.height);
  EXPECT_EQ(got.y, expected.y);
  if (expected.width > 0)
  {
    EXPECT_EQ(got.x, expected.x) << rect.x << "," << rect.y << " " << rect.width;
  }
}

TEST(CoveredColumns, AgreeWithEveryPixelOnRandomFramesAndRectangles)
{
  std::mt19937 random(21);
  for (int trial = 0; trial < 300; ++trial)
  {
    FrameBuffer frame;
    const int width = std::uniform_int_distribution<int>(1, 130)(random);
    const int height = std::uniform_int_distribution<int>(1, 20)(random);
    frame.Resize(width, height);
    for (int i = 0; i < 1 + trial % 5; ++i)
    {
      frame.NextFrameTag();
    }
    // Sparse coverage (none in one trial in five); the other pixels carry other frames' tags
    // (stale words), which do not count.
    const double share =
      trial % 5 == 0 ? 0.0 : std::uniform_real_distribution<double>(0.0, 0.05)(random);
    std::bernoulli_distribution covered(share);
    std::uniform_int_distribution<std::uint32_t> tag(0, packing::MaximumFrameTag - 1);
    for (std::size_t i = 0; i < frame.PixelCount(); ++i)
    {
      std::uint32_t t = frame.FrameTag();
      if (!covered(random))
      {
        t = tag(random);
        t = t >= frame.FrameTag() ? t + 1 : t; // any tag but this frame's
      }
      frame.Flags()[i] = t << packing::FrameTagShift | (random() & 0x0FFFFFFFu);
    }
    const int x = std::uniform_int_distribution<int>(-3, width)(random);
    const int y = std::uniform_int_distribution<int>(-3, height)(random);
    const PixelRect rect{ x, y, std::uniform_int_distribution<int>(-1, width + 4)(random),
      std::uniform_int_distribution<int>(0, height + 4)(random) };
    ExpectSame(CoveredColumns(frame, rect), Expected(frame, rect), rect);
  }
}

// One or two covered pixels at every column of rows of every width up to a few vectors, so
// that each lands in a vector and in the scalar remainder on every SIMD target.
TEST(CoveredColumns, FindEveryColumnWhateverTheVectorBoundaries)
{
  for (int width = 1; width <= 2 * 16 + 3; ++width)
  {
    FrameBuffer frame;
    frame.Resize(width, 3);
    const std::uint32_t covered = frame.FrameTag() << packing::FrameTagShift;
    for (int x = 0; x < width; ++x)
    {
      std::fill_n(frame.Flags(), frame.PixelCount(), 0u);
      frame.Flags()[2 * static_cast<std::size_t>(width) + x] = covered; // the last row
      const PixelRect one = CoveredColumns(frame, { 0, 0, width, 3 });
      EXPECT_EQ(one.x, x) << width;
      EXPECT_EQ(one.width, 1) << width;
      for (int other = 0; other < width; ++other)
      {
        frame.Flags()[static_cast<std::size_t>(other)] = covered; // the first row
        const PixelRect two = CoveredColumns(frame, { 0, 0, width, 3 });
        EXPECT_EQ(two.x, std::min(x, other)) << width << " " << x << " " << other;
        EXPECT_EQ(two.width, std::abs(x - other) + 1) << width << " " << x << " " << other;
        frame.Flags()[static_cast<std::size_t>(other)] = 0u;
      }
    }
  }
  FrameBuffer none;
  EXPECT_TRUE(CoveredColumns(none, { 0, 0, 10, 10 }).Empty());
}

TEST(CoveredColumns, FindTheOuterColumnsOfEveryRow)
{
  FrameBuffer frame;
  frame.Resize(100, 3);
  const auto cover = [&frame](int x, int y)
  {
    frame.Flags()[static_cast<std::size_t>(y) * 100 + x] = frame.FrameTag()
      << packing::FrameTagShift;
  };
  EXPECT_EQ(CoveredColumns(frame, { 0, 0, 100, 3 }).width, 0);
  cover(40, 0); // the first row sets the span; later rows widen it on either side only
  cover(3, 1);
  cover(97, 2);
  cover(50, 2);
  const PixelRect all = CoveredColumns(frame, { 0, 0, 100, 3 });
  EXPECT_EQ(all.x, 3);
  EXPECT_EQ(all.width, 95);
  const PixelRect top = CoveredColumns(frame, { 0, 2, 100, 1 });
  EXPECT_EQ(top.x, 50);
  EXPECT_EQ(top.width, 48);
  const PixelRect inside = CoveredColumns(frame, { 41, 0, 50, 3 });
  EXPECT_EQ(inside.x, 50);
  EXPECT_EQ(inside.width, 1);
}

} // namespace
