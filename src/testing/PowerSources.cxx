// SPDX-License-Identifier: BSD-3-Clause
// The kernel with pow-based s^n, for measurement only: the core's kernel body (ShadeSpan-inl.h,
// private to the core) instantiated with other power sources, dispatched as the core dispatches
// its own.

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "PowerSources.cxx"
#include <hwy/foreach_target.h> // must come before highway.h

#include <hwy/contrib/math/math-inl.h>
#include <hwy/highway.h>

#include "CompilerPowf.h"
#include "PowerSources.h"
#include "ShadeSpan-inl.h"

#include <algorithm>
#include <cmath>

HWY_BEFORE_NAMESPACE();
namespace tableshade
{
namespace test
{
namespace HWY_NAMESPACE
{
using namespace tableshade::detail::HWY_NAMESPACE;
using detail::SpanInputs;

// Each lane's exponent n: a broadcast where the vector holds one row.
HWY_INLINE VF Exponents(DF d, const SpanInputs& in, const Rows& rows)
{
  if (rows.uniform >= 0)
  {
    return hn::Set(d, in.exponents[rows.uniform]);
  }
  return hn::GatherIndex(d, in.exponents, rows.lanes);
}

// std::pow lane by lane, for measurement only.
struct StdPower
{
  const SpanInputs& in;

  HWY_INLINE VF operator()(DF d, VF s, const Rows& rows) const
  {
    const VF n = Exponents(d, this->in, rows);
    HWY_ALIGN float base[hn::MaxLanes(DF())];
    HWY_ALIGN float exponent[hn::MaxLanes(DF())];
    hn::Store(hn::Max(hn::Min(s, hn::Set(d, 1.0f)), hn::Zero(d)), d, base);
    hn::Store(n, d, exponent);
    for (size_t i = 0; i < hn::Lanes(d); ++i)
    {
      base[i] = std::pow(base[i], exponent[i]);
    }
    return WithEdges(d, s, hn::Load(d, base));
  }
};

// s^n of a pow-based source, for measurement only: `PositivePower` gives b^n for b in (0, 1];
// s <= 0 goes in as 1 and its result is set afterwards (0^n: 0, except 0^0 = 1). Vectorised
// pows take a slow path, or need a guard, for a zero base.
template <typename PositivePower>
struct PowBasedPower
{
  const SpanInputs& in;

  HWY_INLINE VF operator()(DF d, VF s, const Rows& rows) const
  {
    const VF n = Exponents(d, this->in, rows);
    const MF positive = hn::Gt(s, hn::Zero(d));
    const VF safe = hn::IfThenElse(positive, hn::Min(s, hn::Set(d, 1.0f)), hn::Set(d, 1.0f));
    const VF atZero = hn::IfThenElse(hn::Eq(n, hn::Zero(d)), hn::Set(d, 1.0f), hn::Zero(d));
    return WithEdges(d, s, hn::IfThenElse(positive, PositivePower{}(d, safe, n), atZero));
  }
};

// exp(n log b) with Highway's vectorised Exp and Log.
struct ExpLog
{
  HWY_INLINE VF operator()(DF d, VF base, VF n) const
  {
    return hn::Exp(d, hn::Max(hn::Mul(n, hn::Log(d, base)), hn::Set(d, -100.0f)));
  }
};

// 2^(n log2 b) with the lowest-degree polynomials that stay within the table's error bound: a
// pow that computes no more than the table's accuracy needs. log2 of the mantissa, taken in
// [sqrt(1/2), sqrt(2)) so that b near 1 keeps its relative accuracy, is f P(f) for f = m - 1,
// P of degree 3 (relative error 3.9e-4); 2^r for r in [-1/2, 1/2] is of degree 3 (9.97e-5).
// Near-minimax fits at Chebyshev nodes. A relative error eps of the logarithm moves b^n by
// b^n |n ln b| eps <= eps / e at most, so the error is within 3.9e-4 / e + 9.97e-5 = 2.44e-4
// (0.062/255), half the table's 0.126/255 at its default resolution.
struct PolynomialExpLog
{
  HWY_INLINE VF operator()(DF d, VF base, VF n) const
  {
    const DI di;
    // Subnormal bases are lifted by 2^64 (and 64 taken off the exponent) to keep their bits'
    // exponent meaningful.
    const MF tiny = hn::Lt(base, hn::Set(d, 0x1p-62f));
    const VF lifted = hn::IfThenElse(tiny, hn::Mul(base, hn::Set(d, 0x1p64f)), base);
    const VI offset = hn::Sub(hn::BitCast(di, lifted), hn::Set(di, 0x3F3504F3)); // sqrt(1/2)
    const VI exponent = hn::ShiftRight<23>(offset);
    const VF f =
      hn::Sub(hn::BitCast(d, hn::Sub(hn::BitCast(di, lifted), hn::ShiftLeft<23>(exponent))),
        hn::Set(d, 1.0f));
    const VF p = hn::MulAdd(
      hn::MulAdd(hn::MulAdd(hn::Set(d, -3.226235908e-1f), f, hn::Set(d, 5.101832372e-1f)), f,
        hn::Set(d, -7.246998474e-1f)),
      f, hn::Set(d, 1.442307054e+0f));
    const VF wholeExponent = hn::ConvertTo(
      d, hn::IfThenElse(hn::RebindMask(di, tiny), hn::Sub(exponent, hn::Set(di, 64)), exponent));
    const VF log2Base = hn::MulAdd(f, p, wholeExponent);
    // Below 2^-125 the result is zero to the table's accuracy; the clamp keeps 2^k normal.
    const VF x = hn::Max(hn::Mul(n, log2Base), hn::Set(d, -125.0f));
    const VF k = hn::Round(x);
    const VF r = hn::Sub(x, k);
    const VF q =
      hn::MulAdd(hn::MulAdd(hn::MulAdd(hn::Set(d, 5.583828295e-2f), r, hn::Set(d, 2.426394785e-1f)),
                   r, hn::Set(d, 6.931367339e-1f)),
        r, hn::Set(d, 9.999245570e-1f));
    return hn::BitCast(d, hn::Add(hn::BitCast(di, q), hn::ShiftLeft<23>(hn::ConvertTo(di, k))));
  }
};

// powf as the compiler vectorises it (CompilerPowf.h). libmvec's powf takes a slow scalar path
// for every vector with a zero base in it.
struct Libmvec
{
  HWY_INLINE VF operator()(DF d, VF base, VF n) const
  {
    HWY_ALIGN float bases[hn::MaxLanes(DF())];
    HWY_ALIGN float exponents[hn::MaxLanes(DF())];
    HWY_ALIGN float result[hn::MaxLanes(DF())];
    hn::Store(base, d, bases);
    hn::Store(n, d, exponents);
    CompilerPowf(bases, exponents, result, hn::Lanes(d));
    return hn::Load(d, result);
  }
};

ShadedPixels ShadeSpanOctaveTable(const SpanInputs& in, int row, int xBegin, int xEnd)
{
  return ShadeSpanWith(in, row, xBegin, xEnd, TablePower<false>{ in });
}
ShadedPixels ShadeSpanStdPow(const SpanInputs& in, int row, int xBegin, int xEnd)
{
  return ShadeSpanWith(in, row, xBegin, xEnd, StdPower{ in });
}
ShadedPixels ShadeSpanExpLog(const SpanInputs& in, int row, int xBegin, int xEnd)
{
  return ShadeSpanWith(in, row, xBegin, xEnd, PowBasedPower<ExpLog>{ in });
}
ShadedPixels ShadeSpanPolynomialExpLog(const SpanInputs& in, int row, int xBegin, int xEnd)
{
  return ShadeSpanWith(in, row, xBegin, xEnd, PowBasedPower<PolynomialExpLog>{ in });
}
ShadedPixels ShadeSpanCompilerPowf(const SpanInputs& in, int row, int xBegin, int xEnd)
{
  return ShadeSpanWith(in, row, xBegin, xEnd, PowBasedPower<Libmvec>{ in });
}

// For tests: the table source's s^n over arrays, vector by vector as the kernel takes it, every
// lane of `count` needed (the last vector is padded with lanes that are not).
void LookUpTablePowersOn(const SpanInputs& in, const float* s, const std::int32_t* rows,
  std::size_t count, bool compact, float* out)
{
  const DF d;
  const DI di;
  const std::size_t lanes = hn::Lanes(d);
  for (std::size_t i = 0; i < count; i += lanes)
  {
    const std::size_t used = std::min(lanes, count - i);
    HWY_ALIGN float base[hn::MaxLanes(DF())] = {};
    HWY_ALIGN std::int32_t row[hn::MaxLanes(DF())];
    std::fill_n(row, lanes, rows[i]);
    std::copy_n(s + i, used, base);
    std::copy_n(rows + i, used, row);
    const Rows vectorRows = RowsOf(di, hn::Load(di, row), hn::FirstN(di, used));
    const VF value = compact ? TablePower<true>{ in }(d, hn::Load(d, base), vectorRows)
                             : TablePower<false>{ in }(d, hn::Load(d, base), vectorRows);
    hn::Store(value, d, base);
    std::copy_n(base, used, out + i);
  }
}

// 0 for the octave form, else 1 + the shape (an optional does not cross Highway's dispatch).
int TablePowersCompactShapeOn()
{
  return PiecesInRegisters ? 1 + static_cast<int>(Shape) : 0;
}

} // namespace HWY_NAMESPACE
} // namespace test
} // namespace tableshade
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace tableshade
{
namespace detail
{
// The testing library's way into ShadingKernel's private span-shader hook.
struct KernelAccess
{
  static ShadedPixels ShadeRect(const ShadingKernel& kernel, FrameBuffer& frame,
    const PixelRect& rect, SpanShader shader, LinearImage* linear)
  {
    return kernel.ShadeRectPlaced(frame, rect, shader, linear, {});
  }
  static ShadedPixels Shade(const ShadingKernel& kernel, FrameBuffer& frame, TaskRunner& runner,
    SpanShader shader, LinearImage* linear)
  {
    return kernel.ShadeWith(frame, runner, { 0, 0, frame.Width(), frame.Height() }, shader, linear);
  }
};
} // namespace detail

namespace test
{
HWY_EXPORT(ShadeSpanOctaveTable);
HWY_EXPORT(ShadeSpanStdPow);
HWY_EXPORT(ShadeSpanExpLog);
HWY_EXPORT(ShadeSpanPolynomialExpLog);
HWY_EXPORT(ShadeSpanCompilerPowf);
HWY_EXPORT(LookUpTablePowersOn);
HWY_EXPORT(TablePowersCompactShapeOn);

namespace
{
ShadedPixels OctaveTableSpan(const detail::SpanInputs& in, int row, int xBegin, int xEnd)
{
  return HWY_DYNAMIC_DISPATCH(ShadeSpanOctaveTable)(in, row, xBegin, xEnd);
}
ShadedPixels StdPowSpan(const detail::SpanInputs& in, int row, int xBegin, int xEnd)
{
  return HWY_DYNAMIC_DISPATCH(ShadeSpanStdPow)(in, row, xBegin, xEnd);
}
ShadedPixels VectorExpLogSpan(const detail::SpanInputs& in, int row, int xBegin, int xEnd)
{
  return HWY_DYNAMIC_DISPATCH(ShadeSpanExpLog)(in, row, xBegin, xEnd);
}
ShadedPixels PolynomialExpLogSpan(const detail::SpanInputs& in, int row, int xBegin, int xEnd)
{
  return HWY_DYNAMIC_DISPATCH(ShadeSpanPolynomialExpLog)(in, row, xBegin, xEnd);
}
ShadedPixels CompilerPowfSpan(const detail::SpanInputs& in, int row, int xBegin, int xEnd)
{
  return HWY_DYNAMIC_DISPATCH(ShadeSpanCompilerPowf)(in, row, xBegin, xEnd);
}

// The span shader of `power`; null for the table, the kernel's own.
detail::SpanShader ShaderFor(PowerSource power)
{
  switch (power)
  {
    case PowerSource::OctaveTable:
      return &OctaveTableSpan;
    case PowerSource::StdPow:
      return &StdPowSpan;
    case PowerSource::VectorExpLog:
      return &VectorExpLogSpan;
    case PowerSource::PolynomialExpLog:
      return &PolynomialExpLogSpan;
    case PowerSource::CompilerPowf:
      return &CompilerPowfSpan;
    case PowerSource::Table:
      break;
  }
  return nullptr;
}
} // namespace

ShadedPixels ShadeRect(const ShadingKernel& kernel, FrameBuffer& frame, const PixelRect& rect,
  PowerSource power, LinearImage* linear)
{
  return detail::KernelAccess::ShadeRect(kernel, frame, rect, ShaderFor(power), linear);
}

ShadedPixels Shade(const ShadingKernel& kernel, FrameBuffer& frame, TaskRunner& runner,
  PowerSource power, LinearImage* linear)
{
  return detail::KernelAccess::Shade(kernel, frame, runner, ShaderFor(power), linear);
}

void LookUpTablePowers(const SpecularTable& table, const float* s, const std::int32_t* rows,
  std::size_t count, PowerSource power, float* out)
{
  detail::SpanInputs inputs{};
  detail::SetTableInputs(table, inputs);
  HWY_DYNAMIC_DISPATCH(LookUpTablePowersOn)
  (inputs, s, rows, count, power == PowerSource::Table, out);
}

std::optional<SpecularTable::CompactShape> TablePowersCompactShape()
{
  const int shape = HWY_DYNAMIC_DISPATCH(TablePowersCompactShapeOn)();
  if (shape == 0)
  {
    return std::nullopt;
  }
  return static_cast<SpecularTable::CompactShape>(shape - 1);
}
} // namespace test
} // namespace tableshade
#endif
