// SPDX-License-Identifier: BSD-3-Clause
#include "TaskRunner.h"

namespace tableshade
{

void TaskRunner::RunWhile(
  TaskFunction lead, void* leadContext, int count, TaskFunction function, void* context)
{
  lead(leadContext, 0);
  this->Run(count, function, context);
}

void SerialRunner::Run(int count, TaskFunction function, void* context)
{
  for (int index = 0; index < count; ++index)
  {
    function(context, index);
  }
}

ThreadPool::ThreadPool(int threads)
{
  if (threads < 1)
  {
    threads = static_cast<int>(std::thread::hardware_concurrency());
  }
  threads = threads < 1 ? 1 : threads;
  this->Workers_.reserve(static_cast<std::size_t>(threads - 1));
  for (int i = 1; i < threads; ++i)
  {
    this->Workers_.emplace_back([this] { this->WorkerLoop(); });
  }
}

ThreadPool::~ThreadPool()
{
  {
    std::lock_guard<std::mutex> lock(this->Mutex_);
    this->Stopping_ = true;
  }
  this->Wake_.notify_all();
  for (std::thread& worker : this->Workers_)
  {
    worker.join();
  }
}

void ThreadPool::Run(int count, TaskFunction function, void* context)
{
  if (count <= 0)
  {
    return;
  }
  this->Publish(count, function, context);
  this->Join();
}

void ThreadPool::RunWhile(
  TaskFunction lead, void* leadContext, int count, TaskFunction function, void* context)
{
  if (count <= 0 || this->Workers_.empty())
  {
    this->TaskRunner::RunWhile(lead, leadContext, count, function, context);
    return;
  }
  this->Publish(count, function, context);
  lead(leadContext, 0);
  this->Join();
}

// Hands the workers a new batch.
void ThreadPool::Publish(int count, TaskFunction function, void* context)
{
  {
    std::lock_guard<std::mutex> lock(this->Mutex_);
    this->Function_ = function;
    this->Context_ = context;
    this->Count_ = count;
    this->Next_ = 0;
    this->Finished_ = 0;
    ++this->Generation_;
  }
  this->Wake_.notify_all();
}

// The calling thread works on the batch too, then waits for the tasks that others run.
void ThreadPool::Join()
{
  this->Drain();
  std::unique_lock<std::mutex> lock(this->Mutex_);
  this->Done_.wait(lock, [this] { return this->Finished_ == this->Count_; });
  this->Function_ = nullptr;
}

// Claims and runs tasks of the current batch until none is left.
void ThreadPool::Drain()
{
  std::unique_lock<std::mutex> lock(this->Mutex_);
  while (this->Function_ != nullptr && this->Next_ < this->Count_)
  {
    const int index = this->Next_++;
    const TaskFunction function = this->Function_;
    void* const context = this->Context_;
    lock.unlock();
    function(context, index);
    lock.lock();
    if (++this->Finished_ == this->Count_)
    {
      this->Done_.notify_all();
    }
  }
}

void ThreadPool::WorkerLoop()
{
  std::uint64_t seen = 0;
  for (;;)
  {
    {
      std::unique_lock<std::mutex> lock(this->Mutex_);
      this->Wake_.wait(lock, [&] { return this->Stopping_ || this->Generation_ != seen; });
      if (this->Stopping_)
      {
        return;
      }
      seen = this->Generation_;
    }
    this->Drain();
  }
}

} // namespace tableshade
