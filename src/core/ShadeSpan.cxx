// SPDX-License-Identifier: BSD-3-Clause
// The shading kernel, vectorised with Google Highway and dispatched at run time to the best
// instruction set the CPU has (SSE4, AVX2, AVX-512, ...): the default build targets any x86-64.

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "ShadeSpan.cxx"
#include <hwy/foreach_target.h> // must come before highway.h

#include <hwy/contrib/math/math-inl.h>
#include <hwy/highway.h>

#include "SpanInputs.h"

#include <algorithm>
#include <cmath>

HWY_BEFORE_NAMESPACE();
namespace tableshade
{
namespace detail
{
namespace HWY_NAMESPACE
{
namespace hn = hwy::HWY_NAMESPACE;

using DF = hn::ScalableTag<float>;
using DI = hn::RebindToSigned<DF>;
using DU = hn::RebindToUnsigned<DF>;
using D16 = hn::Rebind<std::uint16_t, DF>;
using VF = hn::Vec<DF>;
using VI = hn::Vec<DI>;
using MF = hn::Mask<DF>;

constexpr float LargestBelowOne = 0x1.fffffep-1f;
constexpr float SubnormalLift = 0x1p64f;
constexpr float AttenuationLimit = 1.0e6f;

struct Vec3
{
  VF x, y, z;
};

HWY_INLINE VF Dot(const Vec3& a, const Vec3& b)
{
  return hn::MulAdd(a.x, b.x, hn::MulAdd(a.y, b.y, hn::Mul(a.z, b.z)));
}

HWY_INLINE Vec3 Scale(const Vec3& a, VF s)
{
  return { hn::Mul(a.x, s), hn::Mul(a.y, s), hn::Mul(a.z, s) };
}

HWY_INLINE Vec3 Splat(DF d, const float v[3])
{
  return { hn::Set(d, v[0]), hn::Set(d, v[1]), hn::Set(d, v[2]) };
}

// x == x * 1 and x * 0 == 0 hold exactly for finite x only.
HWY_INLINE MF IsFiniteLane(DF d, VF x)
{
  return hn::Eq(hn::Mul(x, hn::Zero(d)), hn::Zero(d));
}

// Clamped to [0, 1]; NaN gives 0.
HWY_INLINE VF Saturate(DF d, VF x)
{
  return hn::IfThenElseZero(hn::Gt(x, hn::Zero(d)), hn::Min(x, hn::Set(d, 1.0f)));
}

// 1 / sqrt(x) to about 1e-7: the approximate instruction and one Newton step, cheaper than a
// square root and a division. Callers mask x <= 0 and non-finite x.
HWY_INLINE VF ReciprocalSqrt(DF d, VF x)
{
  const VF y = hn::ApproximateReciprocalSqrt(x);
  const VF halfXYY = hn::Mul(hn::Mul(hn::Set(d, 0.5f), x), hn::Mul(y, y));
  return hn::Mul(y, hn::Sub(hn::Set(d, 1.5f), halfXYY));
}

// v / |v| where |v| is positive and finite, else `fallback`.
HWY_INLINE Vec3 NormalizedOr(DF d, const Vec3& v, const Vec3& fallback)
{
  const VF lengthSquared = Dot(v, v);
  const MF usable = hn::And(hn::Gt(lengthSquared, hn::Zero(d)), IsFiniteLane(d, lengthSquared));
  const VF inverse = ReciprocalSqrt(d, hn::IfThenElse(usable, lengthSquared, hn::Set(d, 1.0f)));
  return { hn::IfThenElse(usable, hn::Mul(v.x, inverse), fallback.x),
    hn::IfThenElse(usable, hn::Mul(v.y, inverse), fallback.y),
    hn::IfThenElse(usable, hn::Mul(v.z, inverse), fallback.z) };
}

// The edges every source shares: s < 0 or NaN gives 0, s >= 1 gives 1.
HWY_INLINE VF WithEdges(DF d, VF s, VF inside)
{
  return hn::IfThenElse(hn::Ge(s, hn::Set(d, 1.0f)),
    hn::Set(d, 1.0f),
    hn::IfThenElseZero(hn::Ge(s, hn::Zero(d)), inside));
}

// s^n from the SpecularTable: split s into octave and mantissa by its float bits, interpolate
// the mantissa factor, multiply by the octave factor (see SpecularTable.h).
struct TablePower
{
  const SpanInputs& in;

  HWY_INLINE VF operator()(DF d, VF s, VI row) const
  {
    const DI di;
    const DU du;
    const MF valid = hn::Ge(s, hn::Zero(d));
    const VF clamped = hn::Min(hn::IfThenElseZero(valid, s), hn::Set(d, LargestBelowOne));
    // Without the sign bit: -0.0 passes s >= 0 and would index octave 256.
    const auto bits = hn::And(
      hn::BitCast(du, hn::Mul(clamped, hn::Set(d, SubnormalLift))), hn::Set(du, 0x7FFFFFFFu));
    const auto octave = hn::ShiftRight<23>(bits);
    const auto fraction = hn::And(bits, hn::Set(du, 0x7FFFFFu));
    const auto index = hn::ShiftRightSame(fraction, this->in.mantissaShift);
    const std::uint32_t remainderMask = (1u << this->in.mantissaShift) - 1u;
    const VF weight =
      hn::Mul(hn::ConvertTo(d, hn::BitCast(di, hn::And(fraction, hn::Set(du, remainderMask)))),
        hn::Set(d, 1.0f / static_cast<float>(remainderMask + 1u)));
    // Both ends of the interval sit side by side: one 64-bit element holds them.
    const VI pair =
      hn::Add(hn::Mul(row, hn::Set(di, static_cast<std::int32_t>(this->in.intervals))),
        hn::BitCast(di, index));
#if HWY_TARGET == HWY_SCALAR
    const VI first = hn::Add(pair, pair);
    const VF low = hn::GatherIndex(d, this->in.mantissaPairs, first);
    const VF high = hn::GatherIndex(d, this->in.mantissaPairs, hn::Add(first, hn::Set(di, 1)));
#else
    const hn::Half<DI> dh;
    const hn::RepartitionToWide<DI> dw;
    const hn::Rebind<std::uint64_t, decltype(dw)> du64;
    const auto* pairs = reinterpret_cast<const std::uint64_t*>(this->in.mantissaPairs);
    const VF lower =
      hn::BitCast(d, hn::GatherIndex(du64, pairs, hn::PromoteTo(dw, hn::LowerHalf(dh, pair))));
    const VF upper =
      hn::BitCast(d, hn::GatherIndex(du64, pairs, hn::PromoteTo(dw, hn::UpperHalf(dh, pair))));
    const VF low = hn::ConcatEven(d, upper, lower);
    const VF high = hn::ConcatOdd(d, upper, lower);
#endif
    const VF factor = this->OctaveFactor(d, s, row, hn::BitCast(di, octave));
    return WithEdges(d, s, hn::Mul(hn::MulAdd(weight, hn::Sub(high, low), low), factor));
  }

  // The octave factor. Within one material (one row) and the top Lanes() octaves, which is
  // nearly every vector, it comes from a register permute instead of a gather.
  HWY_INLINE VF OctaveFactor(DF d, VF s, VI row, VI octave) const
  {
    const DI di;
    constexpr int Top = SpecularTable::OctaveCount - 1;
    const int lanes = static_cast<int>(hn::Lanes(d));
    // Lanes with s < 0 or NaN are discarded by WithEdges: any octave will do for them.
    const VI wanted =
      hn::IfThenElse(hn::RebindMask(di, hn::Ge(s, hn::Zero(d))), octave, hn::Set(di, Top));
    const std::int32_t firstRow = hn::GetLane(row);
    if (lanes > 1 && hn::AllTrue(di, hn::Eq(row, hn::Set(di, firstRow))) &&
        hn::AllTrue(di, hn::Gt(wanted, hn::Set(di, Top - lanes))))
    {
      const float* top = this->in.octave +
                         static_cast<std::size_t>(firstRow) * SpecularTable::OctaveCount +
                         (Top - lanes + 1);
      return hn::TableLookupLanes(
        hn::LoadU(d, top), hn::IndicesFromVec(d, hn::Sub(wanted, hn::Set(di, Top - lanes + 1))));
    }
    const VI index = hn::Add(hn::Mul(row, hn::Set(di, SpecularTable::OctaveCount)), wanted);
    return hn::GatherIndex(d, this->in.octave, index);
  }
};

// std::pow lane by lane, for measurement only.
struct StdPower
{
  const SpanInputs& in;

  HWY_INLINE VF operator()(DF d, VF s, VI row) const
  {
    const VF n = hn::GatherIndex(d, this->in.exponents, row);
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

// exp(n log s) with Highway's vectorised Exp and Log, for measurement only.
struct ExpLogPower
{
  const SpanInputs& in;

  HWY_INLINE VF operator()(DF d, VF s, VI row) const
  {
    const VF n = hn::GatherIndex(d, this->in.exponents, row);
    const MF positive = hn::Gt(s, hn::Zero(d));
    const VF safe = hn::IfThenElse(positive, hn::Min(s, hn::Set(d, 1.0f)), hn::Set(d, 1.0f));
    const VF exponent = hn::Max(hn::Mul(n, hn::Log(d, safe)), hn::Set(d, -100.0f));
    const VF power = hn::Exp(d, exponent);
    // 0^n: 0, except 0^0 = 1.
    const VF atZero = hn::IfThenElse(hn::Eq(n, hn::Zero(d)), hn::Set(d, 1.0f), hn::Zero(d));
    return WithEdges(d, s, hn::IfThenElse(positive, power, atZero));
  }
};

template<typename Power>
void ShadeSpanWith(const SpanInputs& in, std::size_t begin, std::size_t end, const Power& power)
{
  const DF d;
  const DI di;
  const D16 d16;
  const std::size_t lanes = hn::Lanes(d);
  const VF zero = hn::Zero(d);
  const VF one = hn::Set(d, 1.0f);
  const float* m = in.inverseProjection;
  const VF xScale = hn::Set(d, 2.0f / static_cast<float>(in.width));
  const VF yScale = hn::Set(d, 2.0f / static_cast<float>(in.height));
  const VI width = hn::Set(di, in.width);
  const VI lastColumn = hn::Set(di, in.width - 1);
  const VI rowLimit = hn::Set(di, static_cast<std::int32_t>(in.rowCount));
  const bool anySpecular = in.rowCount > 0;
  const Vec3 viewDirection{ zero, zero, one };

  for (std::size_t i = begin; i < end; i += lanes)
  {
    const std::size_t count = std::min(lanes, end - i);
    const VF ambient[3] = { hn::LoadU(d, in.ambient[0] + i),
      hn::LoadU(d, in.ambient[1] + i),
      hn::LoadU(d, in.ambient[2] + i) };
    const VF depth = hn::LoadU(d, in.depth + i);
    const Vec3 normal{
      hn::LoadU(d, in.normal[0] + i), hn::LoadU(d, in.normal[1] + i), hn::LoadU(d, in.normal[2] + i)
    };
    const VF normalLengthSquared = Dot(normal, normal);
    const MF shaded = hn::And(hn::And(hn::Lt(depth, one), hn::Ge(depth, zero)),
      hn::And(hn::Gt(normalLengthSquared, zero), IsFiniteLane(d, normalLengthSquared)));
    if (hn::AllFalse(d, shaded))
    {
      // Background or unusable normals only: the ambient image as it is.
      for (int c = 0; c < 3; ++c)
      {
        const VF result = Saturate(d, ambient[c]);
        if (count == lanes)
        {
          hn::StoreU(result, d, in.out[c] + i);
        }
        else
        {
          hn::BlendedStore(result, hn::FirstN(d, count), d, in.out[c] + i);
        }
      }
      continue;
    }
    const VF inverseLength = hn::IfThenElseZero(
      shaded, ReciprocalSqrt(d, hn::IfThenElse(shaded, normalLengthSquared, one)));
    const Vec3 unit = Scale(normal, inverseLength);

    Vec3 position{ zero, zero, zero };
    if (in.needPosition)
    {
      // Pixel coordinates of each lane; a vector may run over the end of a row.
      VI x = hn::Add(hn::Set(di, static_cast<std::int32_t>(i % in.width)), hn::Iota(di, 0));
      VI y = hn::Set(di, static_cast<std::int32_t>(i / in.width));
      for (auto wrap = hn::Gt(x, lastColumn); !hn::AllFalse(di, wrap); wrap = hn::Gt(x, lastColumn))
      {
        x = hn::IfThenElse(wrap, hn::Sub(x, width), x);
        y = hn::IfThenElse(wrap, hn::Add(y, hn::Set(di, 1)), y);
      }
      const VF half = hn::Set(d, 0.5f);
      const VF ndcX = hn::MulAdd(hn::Add(hn::ConvertTo(d, x), half), xScale, hn::Neg(one));
      const VF ndcY = hn::MulAdd(hn::Add(hn::ConvertTo(d, y), half), yScale, hn::Neg(one));
      const VF ndcZ = hn::MulAdd(depth, hn::Set(d, 2.0f), hn::Neg(one));
      const auto row = [&](int r)
      {
        return hn::MulAdd(hn::Set(d, m[r]),
          ndcX,
          hn::MulAdd(hn::Set(d, m[4 + r]),
            ndcY,
            hn::MulAdd(hn::Set(d, m[8 + r]), ndcZ, hn::Set(d, m[12 + r]))));
      };
      const VF w = row(3);
      const MF usable = hn::Ne(w, zero);
      const VF inverseW = hn::IfThenElseZero(usable, hn::Div(one, hn::IfThenElse(usable, w, one)));
      position = {
        hn::Mul(row(0), inverseW), hn::Mul(row(1), inverseW), hn::Mul(row(2), inverseW)
      };
    }
    const Vec3 toViewer =
      in.perPixelViewer
        ? NormalizedOr(
            d, { hn::Neg(position.x), hn::Neg(position.y), hn::Neg(position.z) }, viewDirection)
        : viewDirection;

    VI specularRow = hn::PromoteTo(di, hn::LoadU(d16, in.rows + i));
    const MF hasSpecular = hn::RebindMask(d, hn::Lt(specularRow, rowLimit));
    specularRow = hn::IfThenElseZero(hn::Lt(specularRow, rowLimit), specularRow);

    Vec3 diffuseSum{ zero, zero, zero };
    Vec3 specularSum{ zero, zero, zero };
    for (int l = 0; l < in.lightCount; ++l)
    {
      const PreparedLight& light = in.lights[l];
      Vec3 toLight = Splat(d, light.toLight);
      VF attenuation = one;
      if (light.positional)
      {
        const Vec3 offset{ hn::Sub(hn::Set(d, light.position[0]), position.x),
          hn::Sub(hn::Set(d, light.position[1]), position.y),
          hn::Sub(hn::Set(d, light.position[2]), position.z) };
        const VF distance = hn::Sqrt(Dot(offset, offset));
        toLight = NormalizedOr(d, offset, { zero, zero, zero });
        const VF denominator = hn::MulAdd(hn::Mul(distance, distance),
          hn::Set(d, light.attenuation[2]),
          hn::MulAdd(distance, hn::Set(d, light.attenuation[1]), hn::Set(d, light.attenuation[0])));
        attenuation = hn::IfThenElseZero(hn::Gt(denominator, zero),
          hn::Min(hn::Div(one, denominator), hn::Set(d, AttenuationLimit)));
        if (light.spot)
        {
          const VF coneDot = hn::Neg(Dot(toLight, Splat(d, light.spotAxis)));
          const VF falloff = power(d, coneDot, hn::Set(di, light.spotRow));
          attenuation = hn::IfThenElseZero(
            hn::Ge(coneDot, hn::Set(d, light.coneCosine)), hn::Mul(attenuation, falloff));
        }
      }
      const VF cosine = Dot(unit, toLight);
      const MF lit = hn::And(hn::Gt(cosine, zero), hn::Gt(attenuation, zero));
      if (hn::AllFalse(d, lit))
      {
        continue;
      }
      const VF diffuseWeight = hn::IfThenElseZero(lit, hn::Mul(attenuation, cosine));
      diffuseSum.x = hn::MulAdd(diffuseWeight, hn::Set(d, light.color[0]), diffuseSum.x);
      diffuseSum.y = hn::MulAdd(diffuseWeight, hn::Set(d, light.color[1]), diffuseSum.y);
      diffuseSum.z = hn::MulAdd(diffuseWeight, hn::Set(d, light.color[2]), diffuseSum.z);
      if (!anySpecular)
      {
        continue;
      }
      VF s;
      if (in.model == SpecularModel::Halfway)
      {
        const Vec3 halfway{ hn::Add(toLight.x, toViewer.x),
          hn::Add(toLight.y, toViewer.y),
          hn::Add(toLight.z, toViewer.z) };
        const VF halfwayLengthSquared = Dot(halfway, halfway);
        const MF usable = hn::Gt(halfwayLengthSquared, zero);
        s = hn::IfThenElseZero(usable,
          hn::Mul(Dot(unit, halfway),
            ReciprocalSqrt(d, hn::IfThenElse(usable, halfwayLengthSquared, one))));
      }
      else
      {
        const VF twice = hn::Add(cosine, cosine);
        const Vec3 reflected{ hn::MulSub(twice, unit.x, toLight.x),
          hn::MulSub(twice, unit.y, toLight.y),
          hn::MulSub(twice, unit.z, toLight.z) };
        s = Dot(reflected, toViewer);
      }
      const VF specularWeight = hn::IfThenElseZero(
        hn::And(lit, hasSpecular), hn::Mul(attenuation, power(d, s, specularRow)));
      specularSum.x = hn::MulAdd(specularWeight, hn::Set(d, light.color[0]), specularSum.x);
      specularSum.y = hn::MulAdd(specularWeight, hn::Set(d, light.color[1]), specularSum.y);
      specularSum.z = hn::MulAdd(specularWeight, hn::Set(d, light.color[2]), specularSum.z);
    }

    const VF sums[2][3] = { { diffuseSum.x, diffuseSum.y, diffuseSum.z },
      { specularSum.x, specularSum.y, specularSum.z } };
    for (int c = 0; c < 3; ++c)
    {
      const VF lit = hn::MulAdd(hn::LoadU(d, in.specular[c] + i),
        sums[1][c],
        hn::MulAdd(hn::LoadU(d, in.diffuse[c] + i), sums[0][c], ambient[c]));
      const VF result = Saturate(d, hn::IfThenElse(shaded, lit, ambient[c]));
      if (count == lanes)
      {
        hn::StoreU(result, d, in.out[c] + i);
      }
      else
      {
        hn::BlendedStore(result, hn::FirstN(d, count), d, in.out[c] + i);
      }
    }
  }
}

void ShadeSpanTable(const SpanInputs& in, std::size_t begin, std::size_t end)
{
  ShadeSpanWith(in, begin, end, TablePower{ in });
}
void ShadeSpanStdPow(const SpanInputs& in, std::size_t begin, std::size_t end)
{
  ShadeSpanWith(in, begin, end, StdPower{ in });
}
void ShadeSpanExpLog(const SpanInputs& in, std::size_t begin, std::size_t end)
{
  ShadeSpanWith(in, begin, end, ExpLogPower{ in });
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
HWY_EXPORT(ShadeSpanStdPow);
HWY_EXPORT(ShadeSpanExpLog);

void ShadeSpan(const SpanInputs& inputs, std::size_t begin, std::size_t end, PowerSource power)
{
  switch (power)
  {
    case PowerSource::Table:
      HWY_DYNAMIC_DISPATCH(ShadeSpanTable)(inputs, begin, end);
      break;
    case PowerSource::StdPow:
      HWY_DYNAMIC_DISPATCH(ShadeSpanStdPow)(inputs, begin, end);
      break;
    case PowerSource::VectorExpLog:
      HWY_DYNAMIC_DISPATCH(ShadeSpanExpLog)(inputs, begin, end);
      break;
  }
}
} // namespace detail
} // namespace tableshade
#endif
