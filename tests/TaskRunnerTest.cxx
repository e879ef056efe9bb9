// SPDX-License-Identifier: BSD-3-Clause
#include "TaskRunner.h"
#include "RowGate.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

namespace
{
using namespace tableshade;
using namespace std::chrono_literals;

struct Batch
{
  std::vector<std::atomic<int>> runs;
  std::atomic<int> started{ 0 };
  std::atomic<int> ranBeforeLeadEnded{ -1 };
  std::thread::id leadThread;
  std::mutex mutex;
  std::condition_variable taskRan;

  explicit Batch(int count)
    : runs(static_cast<std::size_t>(count))
  {
  }

  static void Task(void* context, int index)
  {
    auto* b = static_cast<Batch*>(context);
    ++b->runs[static_cast<std::size_t>(index)];
    {
      std::lock_guard<std::mutex> lock(b->mutex);
      ++b->started;
    }
    b->taskRan.notify_all();
  }
  static void Lead(void* context, int)
  {
    auto* b = static_cast<Batch*>(context);
    b->leadThread = std::this_thread::get_id();
    b->ranBeforeLeadEnded = b->started.load();
  }
  // Waits (a while at most) for a task to run on another thread.
  static void WaitingLead(void* context, int)
  {
    auto* b = static_cast<Batch*>(context);
    b->leadThread = std::this_thread::get_id();
    std::unique_lock<std::mutex> lock(b->mutex);
    b->taskRan.wait_for(lock, 10s, [b] { return b->started > 0; });
    b->ranBeforeLeadEnded = b->started.load();
  }
};

void ExpectEachRanOnce(const Batch& batch)
{
  for (std::size_t i = 0; i < batch.runs.size(); ++i)
  {
    EXPECT_EQ(batch.runs[i].load(), 1) << "task " << i;
  }
}

TEST(TaskRunner, ThreadPoolStartsTheTasksWhileTheLeadRuns)
{
  ThreadPool pool(3);
  Batch batch(50);
  pool.RunWhile(&Batch::WaitingLead, &batch, 50, &Batch::Task, &batch);
  EXPECT_EQ(batch.leadThread, std::this_thread::get_id());
  EXPECT_GT(batch.ranBeforeLeadEnded.load(), 0);
  ExpectEachRanOnce(batch);
}

TEST(TaskRunner, WithoutThreadsTheLeadRunsFirst)
{
  SerialRunner serial;
  ThreadPool alone(1);
  TaskRunner* runners[] = { &serial, &alone };
  for (TaskRunner* runner : runners)
  {
    Batch batch(7);
    runner->RunWhile(&Batch::Lead, &batch, 7, &Batch::Task, &batch);
    EXPECT_EQ(batch.leadThread, std::this_thread::get_id());
    EXPECT_EQ(batch.ranBeforeLeadEnded.load(), 0);
    ExpectEachRanOnce(batch);
  }
}

TEST(TaskRunner, ThreadPoolRunsTheLeadWhenThereAreNoTasks)
{
  ThreadPool pool(2);
  Batch batch(0);
  bool led = false;
  pool.RunWhile(
    [](void* context, int) { *static_cast<bool*>(context) = true; }, &led, 0, &Batch::Task, &batch);
  EXPECT_TRUE(led);
  EXPECT_EQ(batch.started.load(), 0);
}

// Whether a thread waiting for the rows below `end` gets through within `limit`; the gate is
// opened whole afterwards, to let it go either way.
bool PassesWithin(RowGate& gate, int end, std::chrono::milliseconds limit)
{
  std::atomic<bool> through{ false };
  std::thread waiter(
    [&]
    {
      gate.Wait(end);
      through = true;
    });
  const auto deadline = std::chrono::steady_clock::now() + limit;
  while (!through && std::chrono::steady_clock::now() < deadline)
  {
    std::this_thread::sleep_for(1ms);
  }
  const bool passed = through;
  gate.OpenAll();
  waiter.join();
  return passed;
}

TEST(RowGate, WaitReturnsOnlyOnceItsRowsAreOpen)
{
  RowGate gate;
  gate.Close();
  EXPECT_FALSE(PassesWithin(gate, 1, 20ms));
  gate.Close();
  gate.Open(9);
  EXPECT_FALSE(PassesWithin(gate, 10, 20ms));
  gate.Close();
  gate.Open(10);
  EXPECT_TRUE(PassesWithin(gate, 10, 5s));
  gate.Close();
  gate.Open(10);
  gate.Open(4); // opening never closes rows
  EXPECT_TRUE(PassesWithin(gate, 10, 5s));
  gate.Close();
  gate.OpenAll();
  EXPECT_TRUE(PassesWithin(gate, 1 << 30, 5s));
  // A waiter already there is woken.
  gate.Close();
  std::thread opener(
    [&]
    {
      std::this_thread::sleep_for(20ms);
      gate.Open(10);
    });
  EXPECT_TRUE(PassesWithin(gate, 10, 5s));
  opener.join();
}
} // namespace
