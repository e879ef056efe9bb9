// SPDX-License-Identifier: BSD-3-Clause
#ifndef TABLESHADE_TESTS_COMPACT_FORM_SAMPLES_H
#define TABLESHADE_TESTS_COMPACT_FORM_SAMPLES_H

#include "SpecularTable.h"

#include <cmath>
#include <vector>

namespace tableshade::test
{

/// Where a row's compact form cuts s^n off: s0 and the `each` floats on either side of it (s0
/// itself twice), where its error is largest and a look-up's clamps matter.
inline std::vector<float> FloatsAroundCutoff(const SpecularTable& table, SpecularRow row, int each)
{
  std::vector<float> s;
  float below = table.CompactRows()[row].start;
  float above = below;
  for (int i = 0; i < each; ++i)
  {
    s.push_back(below);
    s.push_back(above);
    below = std::nextafter(below, 0.0f);
    above = std::nextafter(above, 1.0f);
  }
  return s;
}

} // namespace tableshade::test

#endif
