// SPDX-License-Identifier: BSD-3-Clause
#ifndef TABLESHADE_TESTS_VTK_STATE_CHECK_H
#define TABLESHADE_TESTS_VTK_STATE_CHECK_H

namespace tableshade::test
{

/// For its lifetime, the OpenGL errors VTK reports are VTK's own, from `origin` (seen without the
/// pass too), and fail no test; mismatches of VTK's cached state still do.
class ScopedVtkOwnGlErrors
{
public:
  explicit ScopedVtkOwnGlErrors(const char* origin);
  ~ScopedVtkOwnGlErrors();
  ScopedVtkOwnGlErrors(const ScopedVtkOwnGlErrors&) = delete;
  ScopedVtkOwnGlErrors& operator=(const ScopedVtkOwnGlErrors&) = delete;

private:
  const char* Previous;
};

} // namespace tableshade::test

#endif
