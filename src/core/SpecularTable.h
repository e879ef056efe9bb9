// SPDX-License-Identifier: BSD-3-Clause
#ifndef TABLESHADE_SPECULAR_TABLE_H
#define TABLESHADE_SPECULAR_TABLE_H

#include <cstddef>
#include <cstdint>
#include <vector>

namespace tableshade
{

/// Identifies one row (one exponent n) of a SpecularTable.
using SpecularRow = std::uint16_t;

/**
 * The table of s^n of US 5,659,671: s^n looked up by the normalised dot product s and the
 * exponent n, never computed with pow() at shading time. One row per distinct exponent in
 * VTK's SpecularPower range [0, 128], built on first request and kept.
 *
 * s < 0 counts as 0 (giving 0, or 1 where n = 0), NaN gives 0 and s > 1 gives 1; n outside
 * [0, 128] is clamped, NaN n is taken as 0. Implementation notes: SpecularTable.cxx.
 */
class SpecularTable
{
public:
  static constexpr float MaximumExponent = 128.0f;
  static constexpr int DefaultResolution = 1024;
  static constexpr int MinimumResolution = 16;
  static constexpr int MaximumResolution = 65536;
  /// Octaves of s * 2^64 for s in [0, 1): float exponent fields 0 .. 190.
  static constexpr int OctaveCount = 191;
  /// Rows a table holds at most (what the G-buffer's 12-bit row field can name).
  static constexpr int MaximumRows = 4094;
  static constexpr double CompactCutoff = 0.045 / 255.0;
  static constexpr double CompactErrorBound = 0.05 / 255.0;
  /// The compact form's shapes: 16 cubic pieces, which fill a 16-lane register, and 8 quintic
  /// pieces, which fill an 8-lane one.
  enum class CompactShape
  {
    Wide,
    Narrow
  };
  static constexpr int CompactPieces(CompactShape shape)
  {
    return shape == CompactShape::Wide ? 16 : 8;
  }
  static constexpr int CompactDegree(CompactShape shape)
  {
    return shape == CompactShape::Wide ? 3 : 5;
  }
  /// A row's coefficients of one shape: the pieces' constant terms, then their linear terms,
  /// and so on, CompactPieces() floats each.
  static constexpr int CompactFloatsPerRow(CompactShape shape)
  {
    return (CompactDegree(shape) + 1) * CompactPieces(shape);
  }
  /// The largest x = (1 - s) * scale a compact look-up reads: the float below CompactPieces(),
  /// so that s = s0 (x = pieces) stays in the last piece.
  static constexpr float CompactLastX(CompactShape shape)
  {
    return shape == CompactShape::Wide ? 0x1.fffffep3f : 0x1.fffffep2f;
  }

  /// `resolution` (intervals of the mantissa factor) is clamped to
  /// [MinimumResolution, MaximumResolution] and rounded up to a power of two.
  explicit SpecularTable(int resolution = DefaultResolution);

  int Resolution() const { return this->Resolution_; }
  std::size_t RowCount() const { return this->Exponents_.size(); }
  std::size_t BytesPerRow() const;

  /// The exponent n as the table stores it: clamped to [0, 128], NaN taken as 0.
  static float CanonicalExponent(float n);

  /// The row of exponent n, built if it does not exist yet; once MaximumRows rows exist, the
  /// row of the nearest stored exponent. Rows are never removed, so a
  /// returned row stays valid for the lifetime of the table (or until Clear()).
  SpecularRow RowFor(float n);
  /// The row of exponent n if it exists; `found` says whether it did.
  SpecularRow FindRow(float n, bool& found) const;
  float RowExponent(SpecularRow row) const { return this->Exponents_[row]; }

  /// Forgets every row (e.g. when the resolution changes).
  void Clear();

  /// s^n looked up in `row`, with the defined results above: from the compact form of `shape`
  /// where the row has one.
  float Lookup(float s, SpecularRow row, CompactShape shape = CompactShape::Wide) const;
  /// s^n from the octave form, which every row has, with the same defined results.
  float OctaveLookup(float s, SpecularRow row) const;

  /// Mantissa samples are unsigned 16-bit fractions of 1 (absolute error 0.5/65535 = 0.002/255,
  /// and the octave factor that multiplies them is at most 1); interval i of a row is one
  /// 32-bit word, sample i in the low half and sample i + 1 in the high half, so that one
  /// 32-bit gather fetches both ends.
  static constexpr float SampleScale = 65535.0f;

  // Raw rows, for vectorised look-ups; rows are contiguous, so row r's pairs start at
  // MantissaPairs(0) + r * Resolution() and its octave factors, stored divided by SampleScale so
  // that the samples need no scaling, at Octave(0) + r * OctaveCount.
  const std::uint32_t* MantissaPairs(SpecularRow row) const;
  const float* Octave(SpecularRow row) const;
  const float* Exponents() const { return this->Exponents_.data(); }
  /// Right shift that turns a float's 23 fraction bits into a mantissa sample index.
  int MantissaShift() const { return this->MantissaShift_; }

  /// Where a row's compact form starts and how it scales s. For x = (1 - s) * ScaleFor(shape),
  /// piece i = floor(x) gives sum_k coefficient[k][i] (x - i)^k. `start` is s0; `scale`, the
  /// wide shape's, is 0 where the row has no compact form (a flag that survives
  /// -ffinite-math-only, unlike a NaN). The narrow shape's is half of it, exactly.
  struct CompactRow
  {
    float start;
    float scale;

    float ScaleFor(CompactShape shape) const
    {
      return shape == CompactShape::Wide ? this->scale : 0.5f * this->scale;
    }
  };
  bool HasCompactForm(SpecularRow row) const;
  const CompactRow* CompactRows() const { return this->CompactRows_.data(); }
  /// Row r's coefficients of `shape` start at CompactCoefficients(shape) + r *
  /// CompactFloatsPerRow(shape).
  const float* CompactCoefficients(CompactShape shape) const
  {
    return (shape == CompactShape::Wide ? this->WideCoefficients_ : this->NarrowCoefficients_)
      .data();
  }

  /// The worst bound of |table(s, n) - s^n| this resolution guarantees for n in [0, 128], over
  /// both forms.
  double ErrorBound() const;
  /// The bound of the octave form alone (OctaveLookup()), which the resolution sets.
  double OctaveErrorBound() const;

private:
  void BuildRow(float n, std::uint32_t* pairs, float* octave) const;
  static CompactRow BuildCompactRow(float n, float* wide, float* narrow);
  static void BuildCompactPieces(double n, float scale, CompactShape shape, float* coefficients);

  int Resolution_;
  int MantissaShift_; // 23 - log2(Resolution_)
  std::vector<float> Exponents_;
  std::vector<float> Octaves_;       // RowCount() x OctaveCount
  std::vector<std::uint32_t> Pairs_; // RowCount() x Resolution_: sample i | sample i + 1 << 16
  std::vector<CompactRow> CompactRows_;
  std::vector<float> WideCoefficients_;   // RowCount() x CompactFloatsPerRow(Wide)
  std::vector<float> NarrowCoefficients_; // RowCount() x CompactFloatsPerRow(Narrow)
};

} // namespace tableshade

#endif
