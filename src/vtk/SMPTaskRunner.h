// SPDX-License-Identifier: BSD-3-Clause
// Internal to TableShade::Rendering.
#ifndef TABLESHADE_SMP_TASK_RUNNER_H
#define TABLESHADE_SMP_TASK_RUNNER_H

#include "TaskRunner.h"

#include <memory>

namespace tableshade::rendering
{

/// Runs the core kernel's tasks as the application's vtkSMPTools set-up says: its back end and
/// its thread count. VTK 9.2's STDThread back end starts and joins new threads in every For,
/// which cost as much as the shading itself; with that back end the tasks run on a pool of the
/// same number of threads that lives as long as the runner. Other back ends keep threads of their
/// own.
class SMPTaskRunner final : public tableshade::TaskRunner
{
public:
  void Run(int count, tableshade::TaskFunction function, void* context) override;
  /// Only threads of the runner's own can start while the calling thread leads:
  /// vtkSMPTools::For returns when its tasks are done.
  void RunWhile(tableshade::TaskFunction lead, void* leadContext, int count,
    tableshade::TaskFunction function, void* context) override;
  int ThreadCount() const override;

private:
  /// Whether the tasks run on the pool, which is (re)made here to the set-up's thread count.
  bool UsePool();

  std::unique_ptr<tableshade::ThreadPool> Pool;
};

} // namespace tableshade::rendering

#endif
