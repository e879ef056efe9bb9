// SPDX-License-Identifier: BSD-3-Clause
// Built with -ffast-math (src/testing/CMakeLists.txt), unlike everything else: that is what
// lets the compiler vectorise powf, through glibc's libmvec.
#include "CompilerPowf.h"

#include <cmath>

namespace tableshade::test
{
namespace
{
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define TABLESHADE_TARGET(isa) __attribute__((target(isa)))
#else
#define TABLESHADE_TARGET(isa)
#endif

TABLESHADE_TARGET("avx512f")
void Powf16(const float* __restrict base, const float* __restrict exponent, float* __restrict out)
{
  for (int i = 0; i < 16; ++i)
  {
    out[i] = std::pow(base[i], exponent[i]);
  }
}

TABLESHADE_TARGET("avx2,fma")
void Powf8(const float* __restrict base, const float* __restrict exponent, float* __restrict out)
{
  for (int i = 0; i < 8; ++i)
  {
    out[i] = std::pow(base[i], exponent[i]);
  }
}

void Powf4(const float* __restrict base, const float* __restrict exponent, float* __restrict out)
{
  for (int i = 0; i < 4; ++i)
  {
    out[i] = std::pow(base[i], exponent[i]);
  }
}
} // namespace

void CompilerPowf(const float* base, const float* exponent, float* out, std::size_t lanes)
{
  switch (lanes)
  {
    case 16:
      Powf16(base, exponent, out);
      return;
    case 8:
      Powf8(base, exponent, out);
      return;
    case 4:
      Powf4(base, exponent, out);
      return;
    default:
      for (std::size_t i = 0; i < lanes; ++i)
      {
        out[i] = std::pow(base[i], exponent[i]);
      }
  }
}

} // namespace tableshade::test
