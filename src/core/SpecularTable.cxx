// SPDX-License-Identifier: BSD-3-Clause
#include "SpecularTable.h"

#include "KernelConstants.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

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
         sizeof(float) * (OctaveCount + CompactFloatsPerRow(CompactShape::Wide) +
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
    const auto nearest = std::min_element(this->Exponents_.begin(),
      this->Exponents_.end(),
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
  this->CompactRows_.push_back(BuildCompactRow(canonical,
    this->WideCoefficients_.data() + row * WideFloats,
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

void SpecularTable::BuildCompactPieces(double n,
  float scale,
  CompactShape shape,
  float* coefficients)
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
