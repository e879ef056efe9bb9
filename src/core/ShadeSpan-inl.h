// SPDX-License-Identifier: BSD-3-Clause
// Private to the core (never installed): the shading kernel's body, vectorised with Google
// Highway, for the translation units that instantiate it once per target. ShadeSpan.cxx builds
// the table's kernel from it; the testing library (src/testing) builds its measured pow-based
// variants from the very same code.

// Highway's per-target include guard: this header is included once for each target.
#if defined(TABLESHADE_SHADE_SPAN_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef TABLESHADE_SHADE_SPAN_INL_H_
#undef TABLESHADE_SHADE_SPAN_INL_H_
#else
#define TABLESHADE_SHADE_SPAN_INL_H_
#endif

#include <hwy/highway.h>

#include "GBufferPacking.h"
#include "KernelConstants.h"
#include "ShadingKernel.h"
#include "SpanInputs.h"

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

using DF = hn::ScalableTag<float>;
using DI = hn::RebindToSigned<DF>;
using DU = hn::RebindToUnsigned<DF>;
using VF = hn::Vec<DF>;
using VI = hn::Vec<DI>;
using MF = hn::Mask<DF>;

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
#if HWY_TARGET == HWY_SCALAR || HWY_TARGET == HWY_EMU128
  // These targets' approximation is a bit trick within 2e-3, which one Newton step leaves at
  // 5e-6 (the kernel's edge-case tests fail on it); without vector units a division is cheap.
  return hn::Div(hn::Set(d, 1.0f), hn::Sqrt(x));
#else
  const VF y = hn::ApproximateReciprocalSqrt(x);
  const VF halfXYY = hn::Mul(hn::Mul(hn::Set(d, 0.5f), x), hn::Mul(y, y));
  return hn::Mul(y, hn::Sub(hn::Set(d, 1.5f), halfXYY));
#endif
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

// The edges every source shares: NaN gives 0, s >= 1 gives 1. s < 0 is the source's, which
// takes it as 0 (VTK's max(0, s)^n): 0, or 1 where n = 0.
HWY_INLINE VF WithEdges(DF d, VF s, VF inside)
{
  return hn::IfThenElse(
    hn::Ge(s, hn::Set(d, 1.0f)), hn::Set(d, 1.0f), hn::IfThenElseZero(hn::Eq(s, s), inside));
}

// The table rows of one vector's lanes. Nearly every vector holds one material: then `uniform`
// names its row, and the sources look it up once a vector instead of once a look-up.
struct Rows
{
  VI lanes;
  hn::Mask<DI> needed;  // the lanes whose look-up is kept
  std::int32_t uniform; // -1 when the lanes' rows differ
};

HWY_INLINE Rows SameRow(DI di, std::int32_t row)
{
  return { hn::Set(di, row), hn::FirstN(di, hn::Lanes(di)), row };
}

// The rows of the lanes that need one; the others take theirs, so that a vector with one
// material and some background or unlit lanes still counts as one row. With no lane needing
// one, any row will do: every lane's look-up is discarded.
HWY_INLINE Rows RowsOf(DI di, VI row, hn::Mask<DI> needed)
{
  const std::int32_t largest =
    hn::GetLane(hn::MaxOfLanes(di, hn::IfThenElse(needed, row, hn::Set(di, -1))));
  if (largest < 0)
  {
    return SameRow(di, 0);
  }
  if (hn::AllTrue(di, hn::Or(hn::Not(needed), hn::Eq(row, hn::Set(di, largest)))))
  {
    return SameRow(di, largest);
  }
  return { row, needed, -1 };
}

// x86 vectors of 8 lanes or more hold a compact row's pieces in registers (SpecularTable.h).
// Scalable vectors (SVE, RVV) are left out: their MaxLanes() is only an upper bound, and the
// permutes below assume it is the vector's size.
// The shape is the one whose pieces fill a register: 16 cubics with 16 lanes, 8 quintics with 8.
constexpr bool PiecesInRegisters = HWY_ARCH_X86 && !HWY_HAVE_SCALABLE && hn::MaxLanes(DF()) >= 8;
constexpr SpecularTable::CompactShape Shape = hn::MaxLanes(DF()) >= 16
  ? SpecularTable::CompactShape::Wide
  : SpecularTable::CompactShape::Narrow;
static_assert(!PiecesInRegisters || SpecularTable::CompactPieces(Shape) == hn::MaxLanes(DF()),
  "a coefficient's pieces fill one register");

// One coefficient of the pieces at `pieces`, for each lane's piece: one permute.
HWY_INLINE VF PieceCoefficient(DF d, const float* pieces, VI piece)
{
  return hn::TableLookupLanes(hn::LoadU(d, pieces), hn::IndicesFromVec(d, piece));
}

// s^n from the SpecularTable. A row with a compact form evaluates the pieces of the shape that
// fills a register (Shape), looked up by permutes. Otherwise (and on narrower targets): split s
// into octave and mantissa by its float bits, interpolate the mantissa factor, multiply by the
// octave factor (see SpecularTable.h). `UseCompact` false measures the octave form alone.
template <bool UseCompact>
struct TablePower
{
  const SpanInputs& in;

  HWY_INLINE VF operator()(DF d, VF s, const Rows& rows) const
  {
    if constexpr (UseCompact && PiecesInRegisters)
    {
      if (rows.uniform >= 0)
      {
        const SpecularTable::CompactRow& compact = this->in.compactRows[rows.uniform];
        if (compact.scale > 0.0f)
        {
          return this->Compact(d, s, compact, rows.uniform);
        }
        return this->Octave(d, s, rows);
      }
      return this->EachRowCompact(d, s, rows);
    }
    return this->Octave(d, s, rows);
  }

  // A vector of several rows, as at the border of two materials, takes each row's form in turn,
  // so that a pixel's s^n does not depend on its neighbours' materials: the compact form where
  // the row has one, else the octave form (one look-up for all such lanes).
  HWY_INLINE VF EachRowCompact(DF d, VF s, const Rows& rows) const
  {
    const DI di;
    VF result = hn::Zero(d);
    auto remaining = rows.needed;
    auto withoutCompact = hn::FirstN(di, 0);
    while (!hn::AllFalse(di, remaining))
    {
      const std::int32_t row =
        hn::GetLane(hn::MaxOfLanes(di, hn::IfThenElse(remaining, rows.lanes, hn::Set(di, -1))));
      const auto lanes = hn::And(remaining, hn::Eq(rows.lanes, hn::Set(di, row)));
      remaining = hn::AndNot(lanes, remaining);
      const SpecularTable::CompactRow& compact = this->in.compactRows[row];
      if (compact.scale > 0.0f)
      {
        result =
          hn::IfThenElse(hn::RebindMask(d, lanes), this->Compact(d, s, compact, row), result);
      }
      else
      {
        withoutCompact = hn::Or(withoutCompact, lanes);
      }
    }
    if (!hn::AllFalse(di, withoutCompact))
    {
      result = hn::IfThenElse(hn::RebindMask(d, withoutCompact), this->Octave(d, s, rows), result);
    }
    return result;
  }

  HWY_INLINE VF Compact(DF d, VF s, const SpecularTable::CompactRow& compact, int row) const
  {
    const DI di;
    constexpr int Pieces = SpecularTable::CompactPieces(Shape);
    constexpr int Degree = SpecularTable::CompactDegree(Shape);
    const float* coefficients =
      (Shape == SpecularTable::CompactShape::Wide ? this->in.wideCoefficients
                                                  : this->in.narrowCoefficients) +
      static_cast<std::size_t>(row) * SpecularTable::CompactFloatsPerRow(Shape);
    // x = (1 - s) scale, in [0, Pieces) for s in [s0, 1]. s >= 1 gives x = 0, where piece 0 is
    // exactly 1. The lanes below s0 are replaced; for them (NaN too becomes 0 with x86's max)
    // the clamp only keeps the piece in range.
    const VF scale = hn::Set(d, compact.ScaleFor(Shape));
    const VF x = hn::Min(hn::Max(hn::NegMulAdd(s, scale, scale), hn::Zero(d)),
      hn::Set(d, SpecularTable::CompactLastX(Shape)));
    const VI piece = hn::ConvertTo(di, x);
    const VF t = hn::Sub(x, hn::ConvertTo(d, piece));
    VF value = PieceCoefficient(d, coefficients + Degree * Pieces, piece);
    for (int k = Degree - 1; k >= 0; --k)
    {
      value = hn::MulAdd(value, t, PieceCoefficient(d, coefficients + k * Pieces, piece));
    }
    return hn::IfThenElseZero(hn::Ge(s, hn::Set(d, compact.start)), value);
  }

  HWY_INLINE VF Octave(DF d, VF s, const Rows& rows) const
  {
    const DI di;
    const DU du;
    // s < 0 is looked up as 0; NaN lanes are discarded by WithEdges.
    const MF valid = hn::Eq(s, s);
    const VF clamped =
      hn::Min(hn::IfThenElseZero(hn::Gt(s, hn::Zero(d)), s), hn::Set(d, LargestBelowOne));
    // Without the sign bit: -0.0 passes s >= 0 and would index octave 256.
    const auto bits = hn::And(
      hn::BitCast(du, hn::Mul(clamped, hn::Set(d, SubnormalLift))), hn::Set(du, 0x7FFFFFFFu));
    const auto octave = hn::ShiftRight<23>(bits);
    const auto fraction = hn::And(bits, hn::Set(du, 0x7FFFFFu));
    const VI index = hn::BitCast(di, hn::ShiftRightSame(fraction, this->in.mantissaShift));
    const std::uint32_t remainderMask = (1u << this->in.mantissaShift) - 1u;
    const VF weight =
      hn::Mul(hn::ConvertTo(d, hn::BitCast(di, hn::And(fraction, hn::Set(du, remainderMask)))),
        hn::Set(d, this->in.weightScale));
    // Both ends of the interval share one 32-bit word: one gather fetches them.
    const auto* words = reinterpret_cast<const std::int32_t*>(this->in.mantissaPairs);
    const auto samples = hn::BitCast(du,
      rows.uniform >= 0
        ? hn::GatherIndex(
            di, words + static_cast<std::size_t>(rows.uniform) * this->in.intervals, index)
        : hn::GatherIndex(di, words,
            hn::Add(hn::Mul(rows.lanes, hn::Set(di, static_cast<std::int32_t>(this->in.intervals))),
              index)));
    const VF low = hn::ConvertTo(d, hn::BitCast(di, hn::And(samples, hn::Set(du, 0xFFFFu))));
    const VF high = hn::ConvertTo(d, hn::BitCast(di, hn::ShiftRight<16>(samples)));
    // Octave factors are stored divided by SampleScale: the samples stay integers here.
    const VF factor = this->OctaveFactor(d, valid, rows, hn::BitCast(di, octave));
    return WithEdges(d, s, hn::Mul(hn::MulAdd(weight, hn::Sub(high, low), low), factor));
  }

  // The octave factor. Within one row and the top Lanes() octaves, which is nearly every
  // vector, it comes from a register permute instead of a gather.
  HWY_INLINE VF OctaveFactor(DF d, MF valid, const Rows& rows, VI octave) const
  {
    const DI di;
    constexpr int Top = SpecularTable::OctaveCount - 1;
    const int lanes = static_cast<int>(hn::Lanes(d));
    // NaN lanes are discarded by WithEdges: any octave will do for them.
    const VI wanted = hn::IfThenElse(hn::RebindMask(di, valid), octave, hn::Set(di, Top));
    if (lanes > 1 && rows.uniform >= 0 && hn::AllTrue(di, hn::Gt(wanted, hn::Set(di, Top - lanes))))
    {
      const float* top = this->in.octave +
        static_cast<std::size_t>(rows.uniform) * SpecularTable::OctaveCount + (Top - lanes + 1);
      return hn::TableLookupLanes(
        hn::LoadU(d, top), hn::IndicesFromVec(d, hn::Sub(wanted, hn::Set(di, Top - lanes + 1))));
    }
    const VI index = hn::Add(hn::Mul(rows.lanes, hn::Set(di, SpecularTable::OctaveCount)), wanted);
    return hn::GatherIndex(d, this->in.octave, index);
  }
};

// 12-bit color channels as GBufferPacking.h lays them out.
HWY_INLINE VF ColorChannel(DF d, hn::Vec<DU> bits)
{
  const DI di;
  return hn::Mul(hn::ConvertTo(d, hn::BitCast(di, bits)),
    hn::Set(d, 1.0f / static_cast<float>(packing::ColorMax)));
}

HWY_INLINE Vec3 ColorTriple(DF d, hn::Vec<DU> word, hn::Vec<DU> flags, int blueLowShift)
{
  const DU du;
  const auto mask = hn::Set(du, packing::ColorMax);
  const auto blue = hn::Or(hn::ShiftLeft<4>(hn::ShiftRight<24>(word)),
    hn::And(hn::ShiftRightSame(flags, blueLowShift), hn::Set(du, 0xFu)));
  return { ColorChannel(d, hn::And(word, mask)),
    ColorChannel(d, hn::And(hn::ShiftRight<12>(word), mask)), ColorChannel(d, blue) };
}

// The octahedral normal: two 16-bit signed normalised values, x in the low half.
HWY_INLINE Vec3 OctahedralNormal(DF d, hn::Vec<DU> word)
{
  const DI di;
  const VF scale = hn::Set(d, 1.0f / packing::SnormScale);
  const VF x =
    hn::Mul(hn::ConvertTo(d, hn::ShiftRight<16>(hn::ShiftLeft<16>(hn::BitCast(di, word)))), scale);
  const VF y = hn::Mul(hn::ConvertTo(d, hn::ShiftRight<16>(hn::BitCast(di, word))), scale);
  const VF one = hn::Set(d, 1.0f);
  const VF z = hn::Sub(hn::Sub(one, hn::Abs(x)), hn::Abs(y));
  const MF lower = hn::Lt(z, hn::Zero(d));
  return { hn::IfThenElse(lower, hn::CopySignToAbs(hn::Sub(one, hn::Abs(y)), x), x),
    hn::IfThenElse(lower, hn::CopySignToAbs(hn::Sub(one, hn::Abs(x)), y), y), z };
}

// Colors in [0, 1] to opaque RGBA8 words, rounded to nearest as OpenGL converts them.
HWY_INLINE hn::Vec<DU> ToRgba8(DF d, const VF color[3])
{
  const DU du;
  const DI di;
  const auto byte = [&](VF c)
  {
    return hn::BitCast(
      du, hn::ConvertTo(di, hn::MulAdd(Saturate(d, c), hn::Set(d, 255.0f), hn::Set(d, 0.5f))));
  };
  const auto rgb = hn::Or(
    byte(color[0]), hn::Or(hn::ShiftLeft<8>(byte(color[1])), hn::ShiftLeft<16>(byte(color[2]))));
  return hn::Or(rgb, hn::Set(du, 0xFF000000u));
}

// Stores `count` lanes without touching the pixels after them, which another task may own.
template <typename D>
HWY_INLINE void StoreFirst(D d, hn::Vec<D> v, std::size_t count, hn::TFromD<D>* to)
{
  if (count == hn::Lanes(d))
  {
    hn::StoreU(v, d, to);
    return;
  }
  HWY_ALIGN hn::TFromD<D> lanes[hn::MaxLanes(D())];
  hn::Store(v, d, lanes);
  std::copy_n(lanes, count, to);
}

// The covered lanes of `count` into the output; the others keep what it holds (the background
// the caller put there). Only whole vectors use a masked store: Highway does not promise that
// one leaves the masked-off lanes' memory untouched on every target, and the lanes after
// `count` may belong to another task.
HWY_INLINE void StoreCovered(hn::Vec<DU> rgba, MF covered, std::size_t count, std::uint32_t* to)
{
  const DU du;
  const auto keep = hn::RebindMask(du, covered);
  if (count == hn::Lanes(du))
  {
    hn::BlendedStore(rgba, keep, du, to);
    return;
  }
  HWY_ALIGN std::uint32_t lanes[hn::MaxLanes(DU())] = {};
  std::copy_n(to, count, lanes);
  hn::Store(hn::IfThenElse(keep, rgba, hn::Load(du, lanes)), du, lanes);
  std::copy_n(lanes, count, to);
}

// The linear colors (tests, benchmarks) are written whole: 0 where nothing is covered.
HWY_INLINE void StoreLinear(
  const SpanInputs& in, std::size_t i, std::size_t count, const VF color[3], MF covered)
{
  const DF d;
  if (in.linear[0] != nullptr)
  {
    for (int c = 0; c < 3; ++c)
    {
      StoreFirst(d, hn::IfThenElseZero(covered, Saturate(d, color[c])), count, in.linear[c] + i);
    }
  }
}

HWY_INLINE void StoreResult(
  const SpanInputs& in, std::size_t i, std::size_t count, const VF color[3], MF covered)
{
  const DF d;
  const DU du;
  const hn::Vec<DU> rgba = ToRgba8(d, color);
  if (in.fillBackground)
  {
    // Every lane is written: no masked store, no read of what the output held.
    const auto background = hn::Set(du, in.background);
    StoreFirst(
      du, hn::IfThenElse(hn::RebindMask(du, covered), rgba, background), count, in.out + i);
  }
  else
  {
    StoreCovered(rgba, covered, count, in.out + i);
  }
  StoreLinear(in, i, count, color, covered);
}

// What every vector of a span shares, read from the inputs once: the output's stores may alias
// them (unsigned words), so the compiler would read them again for each vector.
struct SpanConstants
{
  VF xScale; // pixel x to ndc x
  VF yScale; // pixel y to ndc y
  VF ndcY;   // the row's
  VI rowLimit;
  bool anySpecular;
};

// The view-space point of each lane's pixel: where the depth words are read, the point of its
// ray at the word's view-space z (VTK's own vertexVC.z, as precise at any clipping range), else
// the point of its ray at ndc z = 0. Without positional lights, and with the eye at the
// projection's centre, only the direction to the viewer is needed, the same for every point of
// the pixel's ray: that point serves, and the depth words are not read (ReadsDepth()).
// With Shifted, `shiftX` and `shiftY` move the pixel (in pixels) to where VTK lights it: a point
// sprite's centre. Without, they are not read, and the frame pays nothing for sprites.
template <bool Shifted>
HWY_INLINE Vec3 ViewPosition(
  const SpanInputs& in, const SpanConstants& span, std::size_t i, int x0, VF shiftX, VF shiftY)
{
  const DF d;
  const DU du;
  const VF one = hn::Set(d, 1.0f);
  const VF zero = hn::Zero(d);
  const VF half = hn::Set(d, 0.5f);
  const float* m = in.inverseProjection;
  VF x = hn::Add(hn::Set(d, static_cast<float>(x0)), hn::Iota(d, 0.0f));
  VF ndcY = span.ndcY;
  if (in.pixels != nullptr)
  {
    const hn::Vec<DU> at = hn::LoadU(du, in.pixels + i);
    x = hn::ConvertTo(d, hn::BitCast(DI(), hn::And(at, hn::Set(du, 0xFFFFu))));
    const VF y = hn::ConvertTo(d, hn::BitCast(DI(), hn::ShiftRight<16>(at)));
    ndcY = hn::MulAdd(hn::Add(y, half), span.yScale, hn::Neg(one));
  }
  if (Shifted)
  {
    x = hn::Add(x, shiftX);
    ndcY = hn::MulAdd(shiftY, span.yScale, ndcY);
  }
  const VF ndcX = hn::MulAdd(hn::Add(x, half), span.xScale, hn::Neg(one));
  // The pixel's ray in homogeneous view coordinates: base + ndcZ * m's third column.
  const auto atZero = [&](int r)
  {
    return hn::MulAdd(
      hn::Set(d, m[r]), ndcX, hn::MulAdd(hn::Set(d, m[4 + r]), ndcY, hn::Set(d, m[12 + r])));
  };
  const VF bx = atZero(0);
  const VF by = atZero(1);
  const VF bz = atZero(2);
  const VF bw = atZero(3);
  if (!in.needDepth)
  {
    // The ray's point at ndc z = 0.
    const MF usable = hn::Ne(bw, zero);
    const VF inverseW = hn::IfThenElseZero(usable, hn::Div(one, hn::IfThenElse(usable, bw, one)));
    return { hn::Mul(bx, inverseW), hn::Mul(by, inverseW), hn::Mul(bz, inverseW) };
  }
  // The ray's point at view-space z = Z (the depth word): solving (bz + t cz) / (bw + t cw) = Z
  // for t leaves x = (bx (cz - Z cw) + cx (Z bw - bz)) / (bw cz - bz cw), and y alike.
  const VF cx = hn::Set(d, m[8]);
  const VF cy = hn::Set(d, m[9]);
  const VF cz = hn::Set(d, m[10]);
  const VF cw = hn::Set(d, m[11]);
  const VF z = hn::BitCast(d, hn::LoadU(du, in.depth + i));
  const VF denominator = hn::MulSub(bw, cz, hn::Mul(bz, cw));
  const VF alongZ = hn::NegMulAdd(z, cw, cz); // cz - Z cw
  const VF acrossZ = hn::MulSub(z, bw, bz);   // Z bw - bz
  const MF divisible = hn::Ne(denominator, zero);
  const VF inverse =
    hn::IfThenElseZero(divisible, hn::Div(one, hn::IfThenElse(divisible, denominator, one)));
  const VF px = hn::Mul(hn::MulAdd(bx, alongZ, hn::Mul(cx, acrossZ)), inverse);
  const VF py = hn::Mul(hn::MulAdd(by, alongZ, hn::Mul(cy, acrossZ)), inverse);
  // A word that is no finite z (a fuzzed frame) gives no finite point: such lanes are then lit
  // by no positional light, and their viewer falls back to the view direction.
  return { px, py, z };
}

// The view-space point VTK lights each lane's pixel at in a frame with point sprites: a sprite's
// centre, where VTK's sprite normal (the pixel's offset from the centre over the radius) points
// back from.
HWY_INLINE Vec3 SpritePosition(const SpanInputs& in, const SpanConstants& span, std::size_t i,
  int x0, hn::Vec<DU> flags, const Vec3& unit)
{
  const DF d;
  const DU du;
  const auto spriteClass = hn::And(
    hn::ShiftRight<packing::SpriteClassShift>(flags), hn::Set(du, packing::SpriteClassMask));
  VF radius = hn::Zero(d);
  for (std::uint32_t c = 1; c < static_cast<std::uint32_t>(packing::SpriteClasses); ++c)
  {
    radius = hn::IfThenElse(hn::RebindMask(d, hn::Eq(spriteClass, hn::Set(du, c))),
      hn::Set(d, in.spriteRadii[c]), radius);
  }
  return ViewPosition<true>(
    in, span, i, x0, hn::Neg(hn::Mul(radius, unit.x)), hn::Neg(hn::Mul(radius, unit.y)));
}

// One vector of covered pixels as the lights see them: decoded from the G-buffer words.
struct SurfaceLanes
{
  MF hasSpecular; // with a usable table row
  Vec3 unit;      // the unit normal
  Vec3 position;  // view space, where needed
  Vec3 toViewer;  // unit
  Rows specularRows;
};

// The normal, the point and the direction to the viewer, and the rows of the specular powers.
// Sprites: the frame has point sprites (compiled apart, so that other frames pay nothing).
template <bool Sprites>
HWY_INLINE SurfaceLanes DecodeSurface(const SpanInputs& in, const SpanConstants& span,
  std::size_t i, int x0, hn::Vec<DU> flags, hn::Vec<DU> normalWord, MF shaded)
{
  const DF d;
  const DI di;
  const DU du;
  const VF zero = hn::Zero(d);
  SurfaceLanes lanes;
  const Vec3 normal = OctahedralNormal(d, normalWord);
  // The decoded normal has |N|_1 = 1, so |N| is in [1/sqrt(3), 1]: never zero.
  lanes.unit = Scale(normal, ReciprocalSqrt(d, Dot(normal, normal)));
  if constexpr (Sprites)
  {
    lanes.position = in.needPosition ? SpritePosition(in, span, i, x0, flags, lanes.unit)
                                     : Vec3{ zero, zero, zero };
  }
  else
  {
    lanes.position =
      in.needPosition ? ViewPosition<false>(in, span, i, x0, zero, zero) : Vec3{ zero, zero, zero };
  }
  const Vec3 viewDirection{ zero, zero, hn::Set(d, 1.0f) };
  lanes.toViewer = in.perPixelViewer
    ? NormalizedOr(d,
        { hn::Neg(lanes.position.x), hn::Neg(lanes.position.y), hn::Neg(lanes.position.z) },
        viewDirection)
    : viewDirection;
  // Row field: table row + 1, 0 for none.
  constexpr std::uint32_t rowFieldMask =
    Sprites ? packing::SpriteRowFieldMask : packing::RowFieldMask;
  const VI rowField =
    hn::Sub(hn::BitCast(di, hn::And(flags, hn::Set(du, rowFieldMask))), hn::Set(di, 1));
  const auto rowUsable =
    hn::And(hn::Gt(rowField, hn::Set(di, -1)), hn::Lt(rowField, span.rowLimit));
  lanes.hasSpecular = hn::RebindMask(d, rowUsable);
  lanes.specularRows = RowsOf(di, hn::IfThenElseZero(rowUsable, rowField),
    hn::RebindMask(di, hn::And(shaded, lanes.hasSpecular)));
  return lanes;
}

// A positional light's direction from each lane's point, and its attenuation: distance, and the
// spot's cone and falloff.
template <typename Power>
HWY_INLINE VF PositionalLight(
  const PreparedLight& light, const Vec3& position, const Power& power, Vec3& toLight)
{
  const DF d;
  const DI di;
  const VF zero = hn::Zero(d);
  const Vec3 offset{ hn::Sub(hn::Set(d, light.position[0]), position.x),
    hn::Sub(hn::Set(d, light.position[1]), position.y),
    hn::Sub(hn::Set(d, light.position[2]), position.z) };
  const VF distance = hn::Sqrt(Dot(offset, offset));
  toLight = NormalizedOr(d, offset, { zero, zero, zero });
  const VF denominator = hn::MulAdd(hn::Mul(distance, distance), hn::Set(d, light.attenuation[2]),
    hn::MulAdd(distance, hn::Set(d, light.attenuation[1]), hn::Set(d, light.attenuation[0])));
  VF attenuation = hn::IfThenElseZero(hn::Gt(denominator, zero),
    hn::Min(hn::Div(hn::Set(d, 1.0f), denominator), hn::Set(d, ShadingKernel::AttenuationLimit)));
  if (light.spot)
  {
    const VF coneDot = hn::Neg(Dot(toLight, Splat(d, light.spotAxis)));
    const VF falloff = power(d, coneDot, SameRow(di, light.spotRow));
    attenuation = hn::IfThenElseZero(
      hn::Ge(coneDot, hn::Set(d, light.coneCosine)), hn::Mul(attenuation, falloff));
  }
  return attenuation;
}

// The base s of the specular power: N.H / |H| (halfway model), or R.V (reflection model).
HWY_INLINE VF SpecularBase(const SpanInputs& in, const PreparedLight& light,
  const SurfaceLanes& surface, const Vec3& toLight, VF cosine)
{
  const DF d;
  const Vec3& unit = surface.unit;
  const Vec3& toViewer = surface.toViewer;
  if (light.fixedHalfway)
  {
    return Dot(unit, Splat(d, light.halfway));
  }
  if (in.model == SpecularModel::Halfway)
  {
    const Vec3 halfway{ hn::Add(toLight.x, toViewer.x), hn::Add(toLight.y, toViewer.y),
      hn::Add(toLight.z, toViewer.z) };
    const VF halfwayLengthSquared = Dot(halfway, halfway);
    const MF usable = hn::Gt(halfwayLengthSquared, hn::Zero(d));
    return hn::IfThenElseZero(usable,
      hn::Mul(Dot(unit, halfway),
        ReciprocalSqrt(d, hn::IfThenElse(usable, halfwayLengthSquared, hn::Set(d, 1.0f)))));
  }
  const VF twice = hn::Add(cosine, cosine);
  const Vec3 reflected{ hn::MulSub(twice, unit.x, toLight.x), hn::MulSub(twice, unit.y, toLight.y),
    hn::MulSub(twice, unit.z, toLight.z) };
  return Dot(reflected, toViewer);
}

HWY_INLINE void AddWeighted(VF weight, const float color[3], Vec3& sum)
{
  const DF d;
  sum.x = hn::MulAdd(weight, hn::Set(d, color[0]), sum.x);
  sum.y = hn::MulAdd(weight, hn::Set(d, color[1]), sum.y);
  sum.z = hn::MulAdd(weight, hn::Set(d, color[2]), sum.z);
}

// ambient + diffuse x diffuse sum + specular x specular sum where shaded, the ambient elsewhere.
HWY_INLINE void Combine(MF shaded, const Vec3& ambient, const Vec3& diffuse, const Vec3& specular,
  const Vec3& diffuseSum, const Vec3& specularSum, VF color[3])
{
  color[0] = hn::IfThenElse(shaded,
    hn::MulAdd(specular.x, specularSum.x, hn::MulAdd(diffuse.x, diffuseSum.x, ambient.x)),
    ambient.x);
  color[1] = hn::IfThenElse(shaded,
    hn::MulAdd(specular.y, specularSum.y, hn::MulAdd(diffuse.y, diffuseSum.y, ambient.y)),
    ambient.y);
  color[2] = hn::IfThenElse(shaded,
    hn::MulAdd(specular.z, specularSum.z, hn::MulAdd(diffuse.z, diffuseSum.z, ambient.z)),
    ambient.z);
}

template <bool Sprites, typename Power>
ShadedPixels ShadeSpanOf(const SpanInputs& in, int row, int xBegin, int xEnd, const Power& power)
{
  const DF d;
  const DU du;
  const std::size_t lanes = hn::Lanes(d);
  const VF zero = hn::Zero(d);
  const std::size_t rowStart = static_cast<std::size_t>(row) * static_cast<std::size_t>(in.width);
  const VF one = hn::Set(d, 1.0f);
  SpanConstants span;
  span.xScale = hn::Set(d, 2.0f / static_cast<float>(in.viewWidth));
  span.yScale = hn::Set(d, 2.0f / static_cast<float>(in.viewHeight));
  span.ndcY = hn::MulAdd(
    hn::Add(hn::Set(d, static_cast<float>(row)), hn::Set(d, 0.5f)), span.yScale, hn::Neg(one));
  span.rowLimit = hn::Set(DI(), static_cast<std::int32_t>(in.rowCount));
  span.anySpecular = in.rowCount > 0;
  ShadedPixels counts;

  for (int x0 = xBegin; x0 < xEnd; x0 += static_cast<int>(lanes))
  {
    const std::size_t i = rowStart + static_cast<std::size_t>(x0);
    const std::size_t count = std::min(lanes, static_cast<std::size_t>(xEnd - x0));
    const hn::Vec<DU> flags = hn::LoadU(du, in.flags + i);
    const MF covered = hn::RebindMask(
      d, hn::Eq(hn::ShiftRight<packing::FrameTagShift>(flags), hn::Set(du, in.frameTag)));
    if (hn::AllFalse(d, covered))
    {
      const VF nothing[3] = { zero, zero, zero };
      if (in.fillBackground)
      {
        StoreFirst(du, hn::Set(du, in.background), count, in.out + i);
      }
      StoreLinear(in, i, count, nothing, covered);
      continue;
    }
    const MF inSpan = hn::FirstN(d, count);
    counts.covered += hn::CountTrue(d, hn::And(covered, inSpan));
    hn::Vec<DU> normalWord, ambientWord, diffuseWord, specularWord;
    hn::LoadInterleaved4(
      du, in.surface + 4 * i, normalWord, ambientWord, diffuseWord, specularWord);
    const Vec3 ambient = ColorTriple(d, ambientWord, flags, packing::BlueLowShift[0]);
    const MF shaded = hn::And(covered,
      hn::RebindMask(d, hn::Ne(hn::And(flags, hn::Set(du, packing::LitBit)), hn::Zero(du))));
    if (hn::AllFalse(d, shaded))
    {
      // Unlit surfaces only: the ambient image as it is.
      const VF color[3] = { ambient.x, ambient.y, ambient.z };
      StoreResult(in, i, count, color, covered);
      continue;
    }
    counts.lit += hn::CountTrue(d, hn::And(shaded, inSpan));
    const SurfaceLanes surface = DecodeSurface<Sprites>(in, span, i, x0, flags, normalWord, shaded);
    Vec3 diffuseSum{ zero, zero, zero };
    Vec3 specularSum{ zero, zero, zero };
    // Each light's diffuse and specular weights, times its color, added to the sums.
    for (int l = 0; l < in.lightCount; ++l)
    {
      const PreparedLight& light = in.lights[l];
      Vec3 toLight = Splat(d, light.toLight);
      VF attenuation = one;
      if (light.positional)
      {
        attenuation = PositionalLight(light, surface.position, power, toLight);
      }
      const VF cosine = Dot(surface.unit, toLight);
      const MF lit = hn::And(hn::Gt(cosine, zero), hn::Gt(attenuation, zero));
      if (in.zeroPowerRow >= 0)
      {
        // VTK 9.2's headlight: pow(1e-6, 0) = 1 of specular where the surface faces away.
        const MF zeroPower =
          hn::RebindMask(d, hn::Eq(surface.specularRows.lanes, hn::Set(DI(), in.zeroPowerRow)));
        const MF facingAway =
          hn::AndNot(lit, hn::And(shaded, hn::And(surface.hasSpecular, zeroPower)));
        AddWeighted(hn::IfThenElseZero(facingAway, attenuation), light.color, specularSum);
      }
      if (hn::AllFalse(d, lit))
      {
        continue;
      }
      AddWeighted(hn::IfThenElseZero(lit, hn::Mul(attenuation, cosine)), light.color, diffuseSum);
      if (!span.anySpecular)
      {
        continue;
      }
      const VF s = SpecularBase(in, light, surface, toLight, cosine);
      const VF specularWeight = hn::IfThenElseZero(
        hn::And(lit, surface.hasSpecular), hn::Mul(attenuation, power(d, s, surface.specularRows)));
      AddWeighted(specularWeight, light.color, specularSum);
    }
    VF color[3];
    Combine(shaded, ambient, ColorTriple(d, diffuseWord, flags, packing::BlueLowShift[1]),
      ColorTriple(d, specularWord, flags, packing::BlueLowShift[2]), diffuseSum, specularSum,
      color);
    StoreResult(in, i, count, color, covered);
  }
  return counts;
}

template <typename Power>
ShadedPixels ShadeSpanWith(const SpanInputs& in, int row, int xBegin, int xEnd, const Power& power)
{
  return in.sprites ? ShadeSpanOf<true>(in, row, xBegin, xEnd, power)
                    : ShadeSpanOf<false>(in, row, xBegin, xEnd, power);
}

} // namespace HWY_NAMESPACE
} // namespace detail
} // namespace tableshade
HWY_AFTER_NAMESPACE();

#endif // TABLESHADE_SHADE_SPAN_INL_H_
