// SPDX-License-Identifier: BSD-3-Clause
#ifndef TABLESHADE_TEST_POWER_SOURCES_H
#define TABLESHADE_TEST_POWER_SOURCES_H

#include "ShadingKernel.h"
#include "SpecularTable.h"

#include <cstddef>
#include <cstdint>
#include <optional>

namespace tableshade::test
{

/// Where the kernel's s^n comes from. Only Table is the method (ShadingKernel's own); the others
/// run the very same vectorised kernel, so that tests and benchmarks can measure the table
/// against them.
enum class PowerSource
{
  Table,
  OctaveTable,      // the table's octave form only, as rows without a compact form read it
  StdPow,           // std::pow per lane
  VectorExpLog,     // exp(n log s), vectorised (Highway's contrib math)
  PolynomialExpLog, // 2^(n log2 s), polynomials as short as the table's accuracy allows
  CompilerPowf      // powf as g++ -ffast-math vectorises it (glibc's libmvec)
};

/// kernel.ShadeRect(frame, rect, linear) with s^n from `power`.
ShadedPixels ShadeRect(const ShadingKernel& kernel, FrameBuffer& frame, const PixelRect& rect,
  PowerSource power, LinearImage* linear = nullptr);
/// kernel.Shade(frame, runner, linear) with s^n from `power`.
ShadedPixels Shade(const ShadingKernel& kernel, FrameBuffer& frame, TaskRunner& runner,
  PowerSource power, LinearImage* linear = nullptr);

/// s^n of rows[i] at s[i], as the kernel's Table or OctaveTable source looks it up on the
/// dispatched target, vector by vector.
void LookUpTablePowers(const SpecularTable& table, const float* s, const std::int32_t* rows,
  std::size_t count, PowerSource power, float* out);
/// The form the dispatched target's Table source takes for rows with a compact form: the shape
/// that fills its registers, or none (the octave form).
std::optional<SpecularTable::CompactShape> TablePowersCompactShape();

} // namespace tableshade::test

#endif
