// SPDX-License-Identifier: BSD-3-Clause
// Vectorised with Google Highway, dispatched at run time like the kernel (ShadeSpan.cxx).

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "CoveredColumns.cxx"
#include <hwy/foreach_target.h> // must come before highway.h

#include <hwy/highway.h>

#include "CoveredColumns.h"
#include "GBufferPacking.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>

HWY_BEFORE_NAMESPACE();
namespace tableshade
{
namespace detail
{
namespace HWY_NAMESPACE
{
namespace hn = hwy::HWY_NAMESPACE;

namespace
{
using DU = hn::ScalableTag<std::uint32_t>;

bool Covered(std::uint32_t flags, std::uint32_t tag)
{
  return flags >> packing::FrameTagShift == tag;
}

// The first covered column of `row` in [from, to), or `to`.
int FirstCovered(const std::uint32_t* row, int from, int to, std::uint32_t tag)
{
  const DU d;
  const int lanes = static_cast<int>(hn::Lanes(d));
  const auto wanted = hn::Set(d, tag);
  int x = from;
  for (; x + lanes <= to; x += lanes)
  {
    const auto covered =
      hn::Eq(hn::ShiftRight<packing::FrameTagShift>(hn::LoadU(d, row + x)), wanted);
    const std::intptr_t at = hn::FindFirstTrue(d, covered);
    if (at >= 0)
    {
      return x + static_cast<int>(at);
    }
  }
  for (; x < to; ++x)
  {
    if (Covered(row[x], tag))
    {
      return x;
    }
  }
  return to;
}

// The last covered column of `row` in [from, to), or from - 1.
int LastCovered(const std::uint32_t* row, int from, int to, std::uint32_t tag)
{
  const DU d;
  const int lanes = static_cast<int>(hn::Lanes(d));
  const auto wanted = hn::Set(d, tag);
  int end = to;
  for (; end - lanes >= from; end -= lanes)
  {
    const auto reversed = hn::Reverse(d, hn::LoadU(d, row + end - lanes));
    const auto covered = hn::Eq(hn::ShiftRight<packing::FrameTagShift>(reversed), wanted);
    const std::intptr_t at = hn::FindFirstTrue(d, covered);
    if (at >= 0)
    {
      return end - 1 - static_cast<int>(at);
    }
  }
  for (int x = end - 1; x >= from; --x)
  {
    if (Covered(row[x], tag))
    {
      return x;
    }
  }
  return from - 1;
}

} // namespace

// Columns [first, last] of rect's rows; each row is scanned only outside the span so far.
void CoveredSpan(const std::uint32_t* flags, std::size_t width, std::uint32_t tag,
  const PixelRect& rect, int* first, int* last)
{
  const int x1 = rect.x + rect.width;
  *first = x1;
  *last = rect.x - 1;
  for (int y = rect.y; y < rect.y + rect.height; ++y)
  {
    const std::uint32_t* row = flags + static_cast<std::size_t>(y) * width;
    *first = FirstCovered(row, rect.x, *first, tag);
    const int from = std::max(*last + 1, *first);
    const int found = LastCovered(row, from, x1, tag);
    if (found >= from)
    {
      *last = found;
    }
  }
}

} // namespace HWY_NAMESPACE
} // namespace detail
} // namespace tableshade
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace tableshade
{
namespace detail
{
HWY_EXPORT(CoveredSpan);

void DispatchCoveredSpan(const FrameBuffer& frame, const PixelRect& rect, int* first, int* last)
{
  HWY_DYNAMIC_DISPATCH(CoveredSpan)
  (frame.Flags(), static_cast<std::size_t>(frame.Width()), frame.FrameTag(), rect, first, last);
}
} // namespace detail

PixelRect CoveredColumns(const FrameBuffer& frame, const PixelRect& rect)
{
  const PixelRect clipped = rect.ClippedTo(frame.Width(), frame.Height());
  if (clipped.Empty())
  {
    return { clipped.x, clipped.y, 0, clipped.height };
  }
  int first = 0;
  int last = 0;
  detail::DispatchCoveredSpan(frame, clipped, &first, &last);
  return { last >= first ? first : clipped.x, clipped.y, std::max(last - first + 1, 0),
    clipped.height };
}
} // namespace tableshade
#endif
