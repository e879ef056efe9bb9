// SPDX-License-Identifier: BSD-3-Clause
// TABLESHADE_TEST_TARGET=AVX2 (SSE4, SSSE3, AVX3, ...: Highway's target names) runs the core
// tests on that one Highway target. On a CPU with AVX-512 the run-time dispatch never reaches the
// narrower kernels otherwise, yet any x86-64 may run them.
#include <gtest/gtest.h>
#include <hwy/targets.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace
{
class OneHighwayTarget : public ::testing::Environment
{
public:
  void SetUp() override
  {
    const char* wanted = std::getenv("TABLESHADE_TEST_TARGET");
    if (wanted == nullptr || *wanted == '\0')
    {
      return;
    }
    for (const std::int64_t target : hwy::SupportedAndGeneratedTargets())
    {
      if (std::string(hwy::TargetName(target)) == wanted)
      {
        hwy::SetSupportedTargetsForTest(target);
        // The dispatch tables choose again on their next call.
        hwy::GetChosenTarget().Update(hwy::SupportedTargets());
        std::printf("Highway target for these tests: %s\n", wanted);
        return;
      }
    }
    GTEST_SKIP() << "this CPU or build has no Highway target " << wanted;
  }
};

[[maybe_unused]] ::testing::Environment* const environment =
  ::testing::AddGlobalTestEnvironment(new OneHighwayTarget);
} // namespace
