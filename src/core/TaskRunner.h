// SPDX-License-Identifier: BSD-3-Clause
#ifndef TABLESHADE_TASK_RUNNER_H
#define TABLESHADE_TASK_RUNNER_H

#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

namespace tableshade
{

/// A task: `function(context, index)` for index in [0, count). A plain function pointer keeps
/// dispatch free of allocation.
using TaskFunction = void (*)(void* context, int index);

/**
 * Runs independent tasks; the core never starts threads of its own, so whoever owns the
 * threads (a VTK application through vtkSMPTools, a program through ThreadPool) says how.
 */
class TaskRunner
{
public:
  virtual ~TaskRunner() = default;
  /// Runs every task once and returns when all have finished.
  virtual void Run(int count, TaskFunction function, void* context) = 0;
  /// Runs `lead(leadContext, 0)` on the calling thread while threads of the runner's own (if it
  /// has any) start on the tasks, then runs the tasks left and returns when all have finished.
  /// Tasks may wait for what the lead does; a runner without threads runs them after it. The
  /// lead must not throw, nor run tasks on this runner.
  virtual void RunWhile(
    TaskFunction lead, void* leadContext, int count, TaskFunction function, void* context);
  virtual int ThreadCount() const = 0;
};

/// Runs the tasks one after the other on the calling thread.
class SerialRunner final : public TaskRunner
{
public:
  void Run(int count, TaskFunction function, void* context) override;
  int ThreadCount() const override { return 1; }
};

/// A fixed set of worker threads, started by the constructor and joined by the destructor;
/// the calling thread works too. Run() must not be called from two threads at once.
class ThreadPool final : public TaskRunner
{
public:
  /// `threads` counts the calling thread; values below 1 mean std::thread::hardware_concurrency.
  explicit ThreadPool(int threads);
  ~ThreadPool() override;
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  void Run(int count, TaskFunction function, void* context) override;
  void RunWhile(
    TaskFunction lead, void* leadContext, int count, TaskFunction function, void* context) override;
  int ThreadCount() const override { return static_cast<int>(this->Workers_.size()) + 1; }

private:
  void Publish(int count, TaskFunction function, void* context);
  void Join();
  void WorkerLoop();
  void Drain();

  std::vector<std::thread> Workers_;
  std::mutex Mutex_;
  std::condition_variable Wake_;
  std::condition_variable Done_;
  TaskFunction Function_ = nullptr;
  void* Context_ = nullptr;
  int Count_ = 0;
  int Next_ = 0;
  int Finished_ = 0;
  std::uint64_t Generation_ = 0;
  bool Stopping_ = false;
};

} // namespace tableshade

#endif
