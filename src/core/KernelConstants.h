// SPDX-License-Identifier: BSD-3-Clause
// Private to the core (never installed): how the table and the kernel split s into its octave
// and mantissa, defined once for both (SpecularTable.cxx, ShadeSpan-inl.h).
#ifndef TABLESHADE_KERNEL_CONSTANTS_H
#define TABLESHADE_KERNEL_CONSTANTS_H

namespace tableshade::detail
{

/// The largest float below 1: s is clamped to it before it is split, so that s = 1 stays in
/// the top octave.
constexpr float LargestBelowOne = 0x1.fffffep-1f;
/// 2^64: s is multiplied by it before it is split, which makes every subnormal s a normal float.
constexpr float SubnormalLift = 0x1p64f;

} // namespace tableshade::detail

#endif
