// SPDX-License-Identifier: BSD-3-Clause
// The kernel's vector look-ups of s^n against SpecularTable's scalar ones, on inputs the shading
// itself rarely produces (NaN, infinities, s far above 1, s at a row's cut-off), in vectors of one
// row and of several. The CTest tests kernel_on_<target> run these on each narrower target too.
#include "PowerSources.h"
#include "SpecularTable.h"

#include "CompactFormSamples.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

namespace
{
using tableshade::SpecularRow;
using tableshade::SpecularTable;
using tableshade::test::PowerSource;

// FMA against separate rounding in the evaluation of the same coefficients.
constexpr double Rounding = 1e-6;

std::vector<float> Exponents()
{
  return { 0.0f, 1.0f, 1.1448f, 1.5f, 2.0f, 3.0f, 7.3f, 40.0f, 127.5f, 128.0f, 0.5f, 0.02f };
}

// The floats around each end of the row's compact pieces, in both shapes: there a different
// rounding of x = (1 - s) scale would pick the neighbouring piece.
std::vector<float> FloatsAroundPieceEnds(const SpecularTable& table, SpecularRow row, int each)
{
  std::vector<float> s;
  if (!table.HasCompactForm(row))
  {
    return s;
  }
  for (auto shape : { SpecularTable::CompactShape::Wide, SpecularTable::CompactShape::Narrow })
  {
    const double scale = table.CompactRows()[row].ScaleFor(shape);
    for (int end = 1; end < SpecularTable::CompactPieces(shape); ++end)
    {
      const std::vector<float> around =
        tableshade::test::FloatsAround(static_cast<float>(1.0 - end / scale), each);
      s.insert(s.end(), around.begin(), around.end());
    }
  }
  return s;
}

// Every defined-result edge, a grid, and the floats around each row's cut-off and piece ends.
std::vector<float> Inputs(const SpecularTable& table)
{
  const float inf = std::numeric_limits<float>::infinity();
  std::vector<float> s = { std::numeric_limits<float>::quiet_NaN(),
    -std::numeric_limits<float>::quiet_NaN(), inf, -inf, 0.0f, -0.0f,
    std::numeric_limits<float>::denorm_min(), -std::numeric_limits<float>::denorm_min(), 1e-30f,
    1.0f, std::nextafter(1.0f, 2.0f), std::nextafter(1.0f, 0.0f), 1.5f, 1e30f,
    std::numeric_limits<float>::max(), std::numeric_limits<float>::lowest() };
  for (int i = 0; i <= 2000; ++i)
  {
    s.push_back(static_cast<float>(i) / 2000.0f);
  }
  for (std::size_t row = 0; row < table.RowCount(); ++row)
  {
    const std::vector<float> cutoff =
      tableshade::test::FloatsAroundCutoff(table, static_cast<SpecularRow>(row), 4);
    s.insert(s.end(), cutoff.begin(), cutoff.end());
    const std::vector<float> ends = FloatsAroundPieceEnds(table, static_cast<SpecularRow>(row), 8);
    s.insert(s.end(), ends.begin(), ends.end());
  }
  return s;
}

struct Case
{
  std::vector<float> s;
  std::vector<std::int32_t> rows;
};

// Each row over all inputs (vectors of one row), then all inputs with the rows taken in turn
// lane by lane (vectors of several rows, with and without a compact form among them).
Case MakeCase(SpecularTable& table)
{
  std::vector<SpecularRow> rows;
  for (float n : Exponents())
  {
    rows.push_back(table.RowFor(n));
  }
  const std::vector<float> inputs = Inputs(table);
  Case c;
  for (SpecularRow row : rows)
  {
    c.s.insert(c.s.end(), inputs.begin(), inputs.end());
    c.rows.insert(c.rows.end(), inputs.size(), row);
  }
  for (std::size_t i = 0; i < inputs.size(); ++i)
  {
    c.s.push_back(inputs[i]);
    c.rows.push_back(rows[i % rows.size()]);
  }
  return c;
}

void ExpectLikeTheTable(const SpecularTable& table, const Case& c, PowerSource source)
{
  std::vector<float> out(c.s.size());
  tableshade::test::LookUpTablePowers(
    table, c.s.data(), c.rows.data(), c.s.size(), source, out.data());
  const std::optional<SpecularTable::CompactShape> shape =
    source == PowerSource::Table ? tableshade::test::TablePowersCompactShape() : std::nullopt;
  int failures = 0;
  for (std::size_t i = 0; i < c.s.size() && failures < 10; ++i)
  {
    const float s = c.s[i];
    const auto row = static_cast<SpecularRow>(c.rows[i]);
    const float expected = shape ? table.Lookup(s, row, *shape) : table.OctaveLookup(s, row);
    const bool edge = !(s > 0.0f && s < 1.0f); // a defined result: exact
    const double allowed = edge ? 0.0 : Rounding;
    if (!(std::abs(static_cast<double>(out[i]) - expected) <= allowed))
    {
      ++failures;
      ADD_FAILURE() << "n = " << table.RowExponent(row) << ", s = " << s << " (index " << i
                    << "): " << out[i] << " against " << expected;
    }
  }
}

TEST(KernelTablePower, TableSourceEqualsTheTablesLookupOnEveryInput)
{
  SpecularTable table;
  const Case c = MakeCase(table);
  ExpectLikeTheTable(table, c, PowerSource::Table);
}

TEST(KernelTablePower, OctaveSourceEqualsTheOctaveLookupOnEveryInput)
{
  SpecularTable table;
  const Case c = MakeCase(table);
  ExpectLikeTheTable(table, c, PowerSource::OctaveTable);
}

} // namespace
