// SPDX-License-Identifier: BSD-3-Clause
// The shading kernel, vectorised with Google Highway and dispatched at run time to the best
// instruction set the CPU has (SSE4, AVX2, AVX-512, ...): the default build targets any x86-64.
// The kernel's body is ShadeSpan-inl.h.

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "ShadeSpan.cxx"
#include <hwy/foreach_target.h> // must come before highway.h

#include <hwy/highway.h>

#include "ShadeSpan-inl.h"

#include <cmath>

HWY_BEFORE_NAMESPACE();
namespace tableshade
{
namespace detail
{
namespace HWY_NAMESPACE
{
ShadedPixels ShadeSpanTable(const SpanInputs& in, int row, int xBegin, int xEnd)
{
  return ShadeSpanWith(in, row, xBegin, xEnd, TablePower<true>{ in });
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
HWY_EXPORT(ShadeSpanTable);

void SetTableInputs(const SpecularTable& table, SpanInputs& inputs)
{
  inputs.rowCount = static_cast<std::uint32_t>(table.RowCount());
  if (inputs.rowCount > 0)
  {
    inputs.mantissaPairs = table.MantissaPairs(0);
    inputs.octave = table.Octave(0);
    inputs.exponents = table.Exponents();
    inputs.compactRows = table.CompactRows();
    inputs.wideCoefficients = table.CompactCoefficients(SpecularTable::CompactShape::Wide);
    inputs.narrowCoefficients = table.CompactCoefficients(SpecularTable::CompactShape::Narrow);
  }
  inputs.intervals = static_cast<std::uint32_t>(table.Resolution());
  inputs.mantissaShift = table.MantissaShift();
  inputs.weightScale = std::ldexp(1.0f, -inputs.mantissaShift);
}

ShadedPixels ShadeSpan(const SpanInputs& inputs, int row, int xBegin, int xEnd)
{
  return HWY_DYNAMIC_DISPATCH(ShadeSpanTable)(inputs, row, xBegin, xEnd);
}
} // namespace detail
} // namespace tableshade
#endif
