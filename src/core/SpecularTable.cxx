// SPDX-License-Identifier: BSD-3-Clause
#include "SpecularTable.h"

#include "KernelConstants.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

// Implementation notes.
//
// Layout of a row. s in (0, 1) is split exactly, from its float bits, into an octave e and a
// mantissa x in [1, 2): s = (x / 2) * 2^-k. Then s^n = (x / 2)^n * 2^(-k n). A row stores both
// factors: `MantissaPairs()` holds (x / 2)^n at Resolution() + 1 uniformly spaced x, as the two
// ends of each of the Resolution() intervals (interpolated linearly; both ends share one 32-bit
// word, which is what vector look-ups gather), `Octave()` holds 2^(-k n) for every octave
// a float in [0, 1] can have, subnormals included (s is scaled by 2^64, SubnormalLift, before
// splitting, which makes every subnormal a normal float).
// This keeps the relative spacing of samples constant, which is what both ends of VTK's range
// need: n = 128 is steep near s = 1, n = 0.5 is steep near s = 0, and a uniform grid in s would
// need about 16k samples per row to bound the error of both.
//
// Error bound. Linear interpolation of (x/2)^n over the top octave, s in [0.5, 1), with
// spacing ds = 1 / (2 R) gives |table(s, n) - s^n| <= n (n - 1) / (32 R^2) for n >= 2; lower
// octaves are scaled by 2^(-k n) and err less; for n < 2 the bound is smaller still. With the
// default R = 1024 that is 4.9e-4 = 0.124/255 at n = 128, and the 16-bit samples add 0.002/255
// (ErrorBound()): within the required 0.5/255 for every R >= 512 (tests/SpecularTableTest.cxx
// checks it densely over s and n).
//
// The compact form. The form above costs a vector look-up a gather. So rows with n = 0 or
// n >= 1 also hold s^n as a few polynomial pieces: few enough that each coefficient's pieces
// fill one vector register, where a permute looks them up. It comes in two shapes, one for each
// register width (CompactShape): 16 cubic pieces (AVX-512) and 8 quintic ones (AVX2). The
// pieces are uniform in x = (1 - s) / (1 - s0), s0 the exponent's cut-off: s0^n = CompactCutoff,
// and below s0 the form gives 0. Near s = 1, where high exponents are steep, this scales the
// pieces with 1 / n. Each piece interpolates s^n at the Chebyshev nodes of its interval
// (piece 0 gives exactly 1 at s = 1). For 0 < n < 1 the cut-off and the polynomials cannot
// follow s^n's infinite slope at s = 0, and those rows have no compact form. Lookup() uses the
// compact form of the shape it is given (the wide one by default) where a row has one, as the
// kernel does with the shape of its width on x86 targets of 8 lanes or more; `OctaveLookup()`
// gives the form above for every row, as the kernel uses it for rows without a compact form and
// on narrower targets. Both shapes err by up to CompactCutoff = 0.045/255 just below s0, and by
// up to about as much in their last piece for n in about (1.05, 1.3), where the polynomials
// follow s^n's curvature near s = 0 least well (measured 0.0454/255 at n = 1.1448 for the
// cubics, 0.036/255 for the quintics, just above s0): tests/SpecularTableTest.cxx measures both
// densely within CompactErrorBound = 0.05/255.
//
// Cost of a row: one word per interval and OctaveCount floats, 4 * (R + 191) bytes, plus the
// compact form's 64 + 48 coefficients and its cut-off and scale, 456 bytes; 5,316 bytes for
// R = 1024.

namespace tableshade
{
namespace
{
using detail::LargestBelowOne;
using detail::SubnormalLift;
// Octave field of s * 2^64 for s in [0.5, 1): exponent 63 + bias 127.
constexpr int TopOctave = 190;

int RoundUpToPowerOfTwo(int value)
{
  int power = 1;
  while (power < value)
  {
    power *= 2;
  }
  return power;
}

int Log2(int powerOfTwo)
{
  int log = 0;
  while ((1 << log) < powerOfTwo)
  {
    ++log;
  }
  return log;
}
} // namespace

SpecularTable::SpecularTable(int resolution)
{
  resolution = std::clamp(resolution, MinimumResolution, MaximumResolution);
  this->Resolution_ = RoundUpToPowerOfTwo(resolution);
  this->MantissaShift_ = 23 - Log2(this->Resolution_);
}

std::size_t SpecularTable::BytesPerRow() const
{
  return sizeof(std::uint32_t) * static_cast<std::size_t>(this->Resolution_) +
    sizeof(float) *
    (OctaveCount + CompactFloatsPerRow(CompactShape::Wide) +
      CompactFloatsPerRow(CompactShape::Narrow)) +
    sizeof(CompactRow);
}

float SpecularTable::CanonicalExponent(float n)
{
  if (!(n > 0.0f)) // also NaN
  {
    return 0.0f;
  }
  return n < MaximumExponent ? n : MaximumExponent;
}

SpecularRow SpecularTable::FindRow(float n, bool& found) const
{
  const float canonical = CanonicalExponent(n);
  const auto it = std::find(this->Exponents_.begin(), this->Exponents_.end(), canonical);
  found = it != this->Exponents_.end();
  return found ? static_cast<SpecularRow>(it - this->Exponents_.begin()) : SpecularRow{ 0 };
}

SpecularRow SpecularTable::RowFor(float n)
{
  bool found = false;
  const SpecularRow existing = this->FindRow(n, found);
  if (found)
  {
    return existing;
  }
  const float canonical = CanonicalExponent(n);
  if (this->Exponents_.size() >= static_cast<std::size_t>(MaximumRows))
  {
    const auto nearest = std::min_element(this->Exponents_.begin(), this->Exponents_.end(),
      [canonical](float a, float b) { return std::abs(a - canonical) < std::abs(b - canonical); });
    return static_cast<SpecularRow>(nearest - this->Exponents_.begin());
  }
  const std::size_t row = this->Exponents_.size();
  const std::size_t intervals = static_cast<std::size_t>(this->Resolution_);
  this->Exponents_.push_back(canonical);
  this->Pairs_.resize((row + 1) * intervals);
  this->Octaves_.resize((row + 1) * OctaveCount);
  this->BuildRow(
    canonical, this->Pairs_.data() + row * intervals, this->Octaves_.data() + row * OctaveCount);
  constexpr std::size_t WideFloats = CompactFloatsPerRow(CompactShape::Wide);
  constexpr std::size_t NarrowFloats = CompactFloatsPerRow(CompactShape::Narrow);
  this->WideCoefficients_.resize((row + 1) * WideFloats);
  this->NarrowCoefficients_.resize((row + 1) * NarrowFloats);
  this->CompactRows_.push_back(
    BuildCompactRow(canonical, this->WideCoefficients_.data() + row * WideFloats,
      this->NarrowCoefficients_.data() + row * NarrowFloats));
  return static_cast<SpecularRow>(row);
}

void SpecularTable::Clear()
{
  this->Exponents_.clear();
  this->Octaves_.clear();
  this->Pairs_.clear();
  this->CompactRows_.clear();
  this->WideCoefficients_.clear();
  this->NarrowCoefficients_.clear();
}

void SpecularTable::BuildRow(float n, std::uint32_t* pairs, float* octave) const
{
  const double exponent = n;
  const auto sample = [&](int i)
  {
    const double value =
      std::pow(0.5 * (1.0 + static_cast<double>(i) / this->Resolution_), exponent);
    return static_cast<std::uint32_t>(std::lround(value * SampleScale));
  };
  std::uint32_t low = sample(0);
  for (int i = 0; i < this->Resolution_; ++i)
  {
    const std::uint32_t high = sample(i + 1);
    pairs[i] = low | high << 16;
    low = high;
  }
  // Field 0 is s == 0 exactly (every subnormal was lifted to a normal float).
  octave[0] = n == 0.0f ? 1.0f / SampleScale : 0.0f;
  for (int e = 1; e < OctaveCount; ++e)
  {
    octave[e] = static_cast<float>(
      std::exp2(static_cast<double>(e - TopOctave) * exponent) / static_cast<double>(SampleScale));
  }
}

SpecularTable::CompactRow SpecularTable::BuildCompactRow(float n, float* wide, float* narrow)
{
  constexpr CompactShape Wide = CompactShape::Wide;
  constexpr CompactShape Narrow = CompactShape::Narrow;
  std::fill_n(wide, CompactFloatsPerRow(Wide), 0.0f);
  std::fill_n(narrow, CompactFloatsPerRow(Narrow), 0.0f);
  if (n == 0.0f)
  {
    // 1 for every s but NaN: s < 0 counts as 0, and 0^0 = 1.
    std::fill_n(wide, CompactPieces(Wide), 1.0f);
    std::fill_n(narrow, CompactPieces(Narrow), 1.0f);
    return { -std::numeric_limits<float>::infinity(), static_cast<float>(CompactPieces(Wide)) };
  }
  if (n < 1.0f)
  {
    return { 0.0f, 0.0f };
  }
  const double exponent = n;
  const auto start = static_cast<float>(std::pow(CompactCutoff, 1.0 / exponent));
  const CompactRow row{ start,
    static_cast<float>(CompactPieces(Wide) / (1.0 - static_cast<double>(start))) };
  BuildCompactPieces(exponent, row.ScaleFor(Wide), Wide, wide);
  BuildCompactPieces(exponent, row.ScaleFor(Narrow), Narrow, narrow);
  return row;
}

void SpecularTable::BuildCompactPieces(
  double n, float scale, CompactShape shape, float* coefficients)
{
  constexpr int MaximumNodes = 6;
  static_assert(CompactDegree(CompactShape::Narrow) < MaximumNodes &&
    CompactDegree(CompactShape::Wide) < MaximumNodes);
  const int pieces = CompactPieces(shape);
  const int nodes = CompactDegree(shape) + 1;
  const double pi = std::acos(-1.0);
  for (int piece = 0; piece < pieces; ++piece)
  {
    // Interpolation at the Chebyshev nodes t of [0, 1], in Newton's form...
    double t[MaximumNodes];
    double divided[MaximumNodes];
    for (int k = 0; k < nodes; ++k)
    {
      t[k] = 0.5 - 0.5 * std::cos((2 * k + 1) * pi / (2 * nodes));
      const double base = 1.0 - (piece + t[k]) / static_cast<double>(scale);
      divided[k] = std::pow(std::max(base, 0.0), n);
    }
    for (int order = 1; order < nodes; ++order)
    {
      for (int k = nodes - 1; k >= order; --k)
      {
        divided[k] = (divided[k] - divided[k - 1]) / (t[k] - t[k - order]);
      }
    }
    // ... then expanded into powers of t, which the look-up evaluates with Horner's rule.
    double power[MaximumNodes] = { divided[nodes - 1] };
    for (int k = nodes - 2; k >= 0; --k)
    {
      for (int j = nodes - 1; j > 0; --j)
      {
        power[j] = power[j - 1] - t[k] * power[j];
      }
      power[0] = divided[k] - t[k] * power[0];
    }
    for (int k = 0; k < nodes; ++k)
    {
      coefficients[k * pieces + piece] = static_cast<float>(power[k]);
    }
  }
  // s = 1 exactly at x = 0, where the interpolation is off by about 1e-7: the vector look-up
  // takes every s >= 1 to x = 0 and relies on this 1.
  coefficients[0] = 1.0f;
}

bool SpecularTable::HasCompactForm(SpecularRow row) const
{
  return this->CompactRows_[row].scale > 0.0f;
}

const std::uint32_t* SpecularTable::MantissaPairs(SpecularRow row) const
{
  return this->Pairs_.data() + row * static_cast<std::size_t>(this->Resolution_);
}

const float* SpecularTable::Octave(SpecularRow row) const
{
  return this->Octaves_.data() + row * static_cast<std::size_t>(OctaveCount);
}

float SpecularTable::Lookup(float s, SpecularRow row, CompactShape shape) const
{
  if (!this->HasCompactForm(row))
  {
    return this->OctaveLookup(s, row);
  }
  const CompactRow& compact = this->CompactRows_[row];
  if (!(s >= compact.start))
  {
    return 0.0f;
  }
  if (s >= 1.0f)
  {
    return 1.0f;
  }
  // One rounding, as the kernel's multiply-add: (1 - s) rounds for s < 0.5, and near a piece's
  // end that could pick the neighbouring piece, whose value differs by up to 3e-5.
  const float scale = compact.ScaleFor(shape);
  const float x = std::min(std::fma(-s, scale, scale), CompactLastX(shape));
  const int piece = static_cast<int>(x);
  const float t = x - static_cast<float>(piece);
  const int pieces = CompactPieces(shape);
  const float* c = this->CompactCoefficients(shape) +
    row * static_cast<std::size_t>(CompactFloatsPerRow(shape)) + piece;
  float value = c[CompactDegree(shape) * pieces];
  for (int k = CompactDegree(shape) - 1; k >= 0; --k)
  {
    value = value * t + c[k * pieces];
  }
  return value;
}

float SpecularTable::OctaveLookup(float s, SpecularRow row) const
{
  if (std::isnan(s))
  {
    return 0.0f;
  }
  s = std::max(s, 0.0f);
  if (s >= 1.0f)
  {
    return 1.0f;
  }
  const float lifted = std::min(s, LargestBelowOne) * SubnormalLift;
  std::uint32_t bits = 0;
  std::memcpy(&bits, &lifted, sizeof bits);
  bits &= 0x7FFFFFFFu; // -0.0 passes s >= 0; its sign bit must not reach the octave index
  const std::uint32_t octave = bits >> 23;
  const std::uint32_t fraction = bits & 0x7FFFFFu;
  const std::uint32_t index = fraction >> this->MantissaShift_;
  const std::uint32_t remainderMask = (1u << this->MantissaShift_) - 1u;
  const float weight =
    static_cast<float>(fraction & remainderMask) * (1.0f / static_cast<float>(remainderMask + 1u));
  const std::uint32_t pair = this->MantissaPairs(row)[index];
  const auto low = static_cast<float>(pair & 0xFFFFu);
  const auto high = static_cast<float>(pair >> 16);
  return (low + weight * (high - low)) * this->Octave(row)[octave];
}

double SpecularTable::ErrorBound() const
{
  return std::max(this->OctaveErrorBound(), CompactErrorBound);
}

double SpecularTable::OctaveErrorBound() const
{
  const double n = MaximumExponent;
  const double r = this->Resolution_;
  // Interpolation bound at the steepest exponent, the samples' 16-bit rounding, and float
  // rounding in the look-up.
  return n * (n - 1.0) / (32.0 * r * r) + 0.5 / SampleScale + 0x1p-22;
}

} // namespace tableshade
