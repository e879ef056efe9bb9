// SPDX-License-Identifier: BSD-3-Clause
#include "RowGate.h"

#include <limits>

namespace tableshade
{

void RowGate::Close()
{
  std::lock_guard<std::mutex> lock(this->Mutex_);
  this->End_ = 0;
}

void RowGate::Open(int end)
{
  {
    std::lock_guard<std::mutex> lock(this->Mutex_);
    if (end <= this->End_)
    {
      return;
    }
    this->End_ = end;
  }
  this->Opened_.notify_all();
}

void RowGate::OpenAll()
{
  this->Open(std::numeric_limits<int>::max());
}

void RowGate::Wait(int end)
{
  std::unique_lock<std::mutex> lock(this->Mutex_);
  this->Opened_.wait(lock, [&] { return this->End_ >= end; });
}

} // namespace tableshade
