// SPDX-License-Identifier: BSD-3-Clause
#ifndef TABLESHADE_TESTS_COMPACT_FORM_SAMPLES_H
#define TABLESHADE_TESTS_COMPACT_FORM_SAMPLES_H

#include "SpecularTable.h"

#include <cmath>
#include <vector>

namespace tableshade::test
{

/// `value` (twice) and the `each` - 1 floats on either side of it.
inline std::vector<float> FloatsAround(float value, int each)
{
  std::vector<float> s;
  float below = value;
  float above = value;
  for (int i = 0; i < each; ++i)
  {
    s.push_back(below);
    s.push_back(above);
    below = std::nextafter(below, 0.0f);
    above = std::nextafter(above, 1.0f);
  }
  return s;
}

/// Where a row's compact form cuts s^n off: the floats around s0, where its error is largest and
/// a look-up's clamps matter.
inline std::vector<float> FloatsAroundCutoff(const SpecularTable& table, SpecularRow row, int each)
{
  return FloatsAround(table.CompactRows()[row].start, each);
}

} // namespace tableshade::test

#endif
