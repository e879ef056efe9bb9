// SPDX-License-Identifier: BSD-3-Clause
#include "SpecularTable.h"

#include "CompactFormSamples.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

namespace
{
using tableshade::SpecularTable;

constexpr double Required = 0.5 / 255.0;

// Dense set of s: a uniform grid, a geometric sweep down to the smallest subnormal and the
// floats just below 1, where high exponents are steepest.
std::vector<float> DenseS()
{
  std::vector<float> s;
  const int uniform = 1 << 17;
  for (int i = 0; i <= uniform; ++i)
  {
    s.push_back(static_cast<float>(i) / uniform);
  }
  for (double v = 1.0; v > 1e-45; v *= 0.93)
  {
    s.push_back(static_cast<float>(v));
  }
  s.push_back(std::numeric_limits<float>::denorm_min());
  float below = 1.0f;
  for (int i = 0; i < 4096; ++i)
  {
    below = std::nextafter(below, 0.0f);
    s.push_back(below);
  }
  return s;
}

enum class Form
{
  Lookup, // the compact form where the row has one (the wide shape)
  Narrow, // the same, the narrow shape
  Octave
};

using Shape = SpecularTable::CompactShape;

float ValueOf(const SpecularTable& table, float s, tableshade::SpecularRow row, Form form)
{
  switch (form)
  {
    case Form::Lookup:
      return table.Lookup(s, row);
    case Form::Narrow:
      return table.Lookup(s, row, Shape::Narrow);
    case Form::Octave:
      break;
  }
  return table.OctaveLookup(s, row);
}

const char* NameOf(Form form)
{
  return form == Form::Lookup ? "compact form, wide"
    : form == Form::Narrow    ? "compact form, narrow"
                              : "octave form";
}

double WorstError(
  SpecularTable& table, float n, const std::vector<float>& samples, Form form = Form::Lookup)
{
  const auto row = table.RowFor(n);
  double worst = 0.0;
  for (float s : samples)
  {
    const double exact = std::pow(static_cast<double>(s), static_cast<double>(n));
    const float value = ValueOf(table, s, row, form);
    worst = std::max(worst, std::abs(static_cast<double>(value) - exact));
  }
  return worst;
}

// The compact form's last piece, [s0, s0 + (1 - s0) / pieces], at 4,096 points (from 0 for
// n = 0, whose form starts at -infinity: s < 0 counts as 0).
std::vector<float> LastPiece(const SpecularTable& table, tableshade::SpecularRow row, Form form)
{
  const double start = std::max(0.0, static_cast<double>(table.CompactRows()[row].start));
  const double width = (1.0 - start) /
    SpecularTable::CompactPieces(form == Form::Narrow ? Shape::Narrow : Shape::Wide);
  std::vector<float> s;
  for (int i = 0; i <= 4096; ++i)
  {
    s.push_back(static_cast<float>(start + width * i / 4096.0));
  }
  return s;
}

TEST(SpecularTable, ErrorWithinHalfAnEightBitStepForEveryExponent)
{
  SpecularTable table;
  const std::vector<float> samples = DenseS();
  std::vector<float> exponents = { 0.001f, 0.01f, 0.1f, 0.5f, 1.0f, 1.5f, 2.0f, 7.3f, 40.0f, 64.0f,
    100.0f, 127.9f, 128.0f };
  for (float n = 0.0f; n <= 128.0f; n += 0.25f)
  {
    exponents.push_back(n);
  }
  double worstOverall = 0.0;
  for (float n : exponents)
  {
    for (Form form : { Form::Lookup, Form::Narrow, Form::Octave })
    {
      const double worst = WorstError(table, n, samples, form);
      worstOverall = std::max(worstOverall, worst);
      EXPECT_LE(worst, Required) << "n = " << n;
      EXPECT_LE(worst, table.ErrorBound()) << "n = " << n;
    }
  }
  for (float n : { 1.0f, 40.0f, 128.0f })
  {
    std::printf("resolution %d: worst |table - s^n| at n = %g: %.4f/255 compact, %.4f/255 octave\n",
      table.Resolution(), n, WorstError(table, n, samples, Form::Lookup) * 255.0,
      WorstError(table, n, samples, Form::Octave) * 255.0);
  }
  std::printf("resolution %d: worst over all n: %.4f/255, bound %.4f/255, %zu bytes per row\n",
    table.Resolution(), worstOverall * 255.0, table.ErrorBound() * 255.0, table.BytesPerRow());
}

// Every exponent from 1 to 128 and 0 has a compact form, each shape within its own bound; the
// finest grid is near n = 1, where the polynomials follow s^n's curvature near s = 0 least well.
TEST(SpecularTable, CompactFormWithinItsBoundForEveryExponentItServes)
{
  SpecularTable table;
  std::vector<float> samples = DenseS();
  std::vector<float> exponents = { 0.0f, 1.0f, 128.0f };
  for (float n = 1.0f; n < 2.0f; n += 1.0f / 64.0f)
  {
    exponents.push_back(n);
  }
  for (float n = 2.0f; n < 128.0f; n += 0.375f)
  {
    exponents.push_back(n);
  }
  for (Form form : { Form::Lookup, Form::Narrow })
  {
    SCOPED_TRACE(NameOf(form));
    double worstOverall = 0.0;
    for (float n : exponents)
    {
      const auto row = table.RowFor(n);
      ASSERT_TRUE(table.HasCompactForm(row)) << "n = " << n;
      std::vector<float> near = samples;
      const std::vector<float> cutoff = tableshade::test::FloatsAroundCutoff(table, row, 64);
      const std::vector<float> last = LastPiece(table, row, form);
      near.insert(near.end(), cutoff.begin(), cutoff.end());
      near.insert(near.end(), last.begin(), last.end());
      const double worst = WorstError(table, n, near, form);
      worstOverall = std::max(worstOverall, worst);
      EXPECT_LE(worst, SpecularTable::CompactErrorBound) << "n = " << n;
    }
    // Near n = 1 the last piece's own error is as large as the cut-off's: a finer grid of
    // exponents there, sampled where that error lies.
    for (float n = 1.0f; n < 1.5f; n += 1.0f / 2048.0f)
    {
      const auto row = table.RowFor(n);
      std::vector<float> near = tableshade::test::FloatsAroundCutoff(table, row, 64);
      const std::vector<float> last = LastPiece(table, row, form);
      near.insert(near.end(), last.begin(), last.end());
      const double worst = WorstError(table, n, near, form);
      worstOverall = std::max(worstOverall, worst);
      EXPECT_LE(worst, SpecularTable::CompactErrorBound) << "n = " << n;
    }
    std::printf("%s: worst over %zu + 1024 exponents %.4f/255, bound %.4f/255\n", NameOf(form),
      exponents.size(), worstOverall * 255.0, SpecularTable::CompactErrorBound * 255.0);
    // The error peaks at the cut-off and in the last piece near n = 1, both about the cut-off
    // value: a bound much above it would hide a poor fit.
    EXPECT_GE(worstOverall, 0.9 * SpecularTable::CompactCutoff);
  }
}

TEST(SpecularTable, ExponentsBelowOneKeepTheOctaveFormOnly)
{
  SpecularTable table;
  for (float n : { 0.001f, 0.5f, 0.999f })
  {
    const auto row = table.RowFor(n);
    EXPECT_FALSE(table.HasCompactForm(row)) << n;
    for (float s : { 0.0f, 1e-30f, 0.001f, 0.3f, 0.99f, 1.0f })
    {
      EXPECT_EQ(table.Lookup(s, row), table.OctaveLookup(s, row)) << n << " " << s;
      EXPECT_EQ(table.Lookup(s, row, Shape::Narrow), table.OctaveLookup(s, row)) << n << " " << s;
    }
  }
  EXPECT_TRUE(table.HasCompactForm(table.RowFor(0.0f)));
  EXPECT_TRUE(table.HasCompactForm(table.RowFor(1.0f)));
}

TEST(SpecularTable, StatedBoundHoldsAtEveryResolution)
{
  const std::vector<float> samples = DenseS();
  for (int resolution : { 16, 64, 256, 512, 2048 })
  {
    SpecularTable table(resolution);
    for (float n : { 0.5f, 3.0f, 40.0f, 128.0f })
    {
      EXPECT_LE(WorstError(table, n, samples, Form::Octave), table.OctaveErrorBound())
        << "resolution " << resolution << ", n = " << n;
      EXPECT_LE(WorstError(table, n, samples), table.ErrorBound())
        << "resolution " << resolution << ", n = " << n;
    }
  }
  EXPECT_LE(SpecularTable(512).ErrorBound(), Required);
  EXPECT_GT(SpecularTable(256).ErrorBound(), Required);
  EXPECT_EQ(SpecularTable(4096).ErrorBound(), SpecularTable::CompactErrorBound);
}

TEST(SpecularTable, DefinedResultsAtTheEdgesInBothForms)
{
  SpecularTable table;
  const auto row40 = table.RowFor(40.0f);
  const auto row0 = table.RowFor(0.0f);
  const auto rowHalf = table.RowFor(0.5f);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  for (Form form : { Form::Lookup, Form::Narrow, Form::Octave })
  {
    const auto value = [&](float s, tableshade::SpecularRow row)
    { return ValueOf(table, s, row, form); };
    SCOPED_TRACE(NameOf(form));
    for (auto row : { row40, row0, rowHalf })
    {
      // s < 0 counts as 0, as VTK's max(0, s)^n: 0, and 1 for n = 0.
      const float atZero = row == row0 ? 1.0f : 0.0f;
      EXPECT_EQ(value(-0.5f, row), atZero);
      EXPECT_EQ(value(-inf, row), atZero);
      EXPECT_EQ(value(nan, row), 0.0f);
    }
    for (auto row : { row40, rowHalf })
    {
      EXPECT_EQ(value(1.5f, row), 1.0f);
      EXPECT_EQ(value(inf, row), 1.0f);
      EXPECT_EQ(value(1.0f, row), 1.0f);
      EXPECT_EQ(value(0.0f, row), 0.0f);
      // Negative zero is zero (found by the kernel fuzzer: its sign bit once indexed octave 256).
      EXPECT_EQ(value(-0.0f, row), 0.0f);
    }
    EXPECT_EQ(value(-0.0f, row0), 1.0f);
    for (float s : { 0.0f, 1e-40f, 1e-20f, 0.3f, 0.999f, 1.0f, inf })
    {
      EXPECT_EQ(value(s, row0), 1.0f) << s;
    }
  }
}

TEST(SpecularTable, RowsAreSharedAndExponentsCanonical)
{
  SpecularTable table;
  const auto a = table.RowFor(40.0f);
  const auto b = table.RowFor(7.3f);
  EXPECT_NE(a, b);
  EXPECT_EQ(table.RowFor(40.0f), a);
  EXPECT_EQ(table.RowCount(), 2u);
  // Out-of-range exponents are clamped the way vtkProperty clamps SpecularPower.
  EXPECT_EQ(table.RowFor(500.0f), table.RowFor(128.0f));
  EXPECT_EQ(table.RowFor(-3.0f), table.RowFor(0.0f));
  EXPECT_EQ(table.RowFor(std::numeric_limits<float>::quiet_NaN()), table.RowFor(0.0f));
  EXPECT_EQ(table.RowCount(), 4u);
  bool found = false;
  table.FindRow(64.0f, found);
  EXPECT_FALSE(found);
  EXPECT_EQ(table.FindRow(7.3f, found), b);
  EXPECT_TRUE(found);
}

TEST(SpecularTable, ResolutionIsClampedToPowersOfTwo)
{
  EXPECT_EQ(SpecularTable().Resolution(), 1024);
  EXPECT_EQ(SpecularTable(1000).Resolution(), 1024);
  EXPECT_EQ(SpecularTable(1).Resolution(), SpecularTable::MinimumResolution);
  EXPECT_EQ(SpecularTable(-5).Resolution(), SpecularTable::MinimumResolution);
  EXPECT_EQ(SpecularTable(1 << 30).Resolution(), SpecularTable::MaximumResolution);
  // Intervals, octaves, the two compact shapes (64 + 48 floats), cut-off and scale.
  EXPECT_EQ(SpecularTable().BytesPerRow(), 4u * (1024 + 191 + 64 + 48 + 2));
}

} // namespace
