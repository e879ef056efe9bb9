// SPDX-License-Identifier: BSD-3-Clause
// The testing library, for measurement only: powf as the compiler vectorises it.
#ifndef TABLESHADE_COMPILER_POWF_H
#define TABLESHADE_COMPILER_POWF_H

#include <cstddef>

namespace tableshade::test
{

/// out[i] = powf(base[i], exponent[i]) for i < lanes, in a translation unit built with
/// -ffast-math: with GCC and glibc on x86-64 each width is one call of libmvec's vectorised
/// powf (16 lanes AVX-512, 8 AVX2, 4 SSE), the code g++ makes of a powf loop with
/// -O3 -ffast-math. 16 and 8 lanes may only be asked for where the CPU has AVX-512 or AVX2
/// (the kernel's Highway target says so). Other widths and compilers: a plain loop.
void CompilerPowf(const float* base, const float* exponent, float* out, std::size_t lanes);

} // namespace tableshade::test

#endif
