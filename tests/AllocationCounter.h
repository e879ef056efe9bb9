// SPDX-License-Identifier: BSD-3-Clause
// Counts heap allocations in the test binary that defines TABLESHADE_COUNT_ALLOCATIONS_HERE.
#ifndef TABLESHADE_TESTS_ALLOCATION_COUNTER_H
#define TABLESHADE_TESTS_ALLOCATION_COUNTER_H

#include <atomic>
#include <cstddef>

namespace tableshade::test
{
/// operator new calls so far, on every thread.
std::size_t AllocationCount();
}

#endif
