// SPDX-License-Identifier: BSD-3-Clause
#include "AllocationCounter.h"

#include <cstdlib>
#include <new>

namespace
{
std::atomic<std::size_t> Allocations{ 0 };
}

std::size_t tableshade::test::AllocationCount()
{
  return Allocations.load();
}

void* operator new(std::size_t size)
{
  Allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size))
  {
    return p;
  }
  throw std::bad_alloc();
}

void* operator new[](std::size_t size)
{
  return ::operator new(size);
}

void operator delete(void* p) noexcept
{
  std::free(p);
}

void operator delete[](void* p) noexcept
{
  std::free(p);
}

void operator delete(void* p, std::size_t) noexcept
{
  std::free(p);
}

void operator delete[](void* p, std::size_t) noexcept
{
  std::free(p);
}
