// SPDX-License-Identifier: BSD-3-Clause
// Installed headers sit in include/tableshade, which TableShade::Core puts on the path.
#include <SpecularTable.h>

#include <cmath>

int main()
{
  tableshade::SpecularTable table;
  const auto row = table.RowFor(40.0f);
  const double error = std::abs(table.Lookup(0.9f, row) - std::pow(0.9, 40.0));
  return error <= 0.5 / 255.0 ? 0 : 1;
}
