// SPDX-License-Identifier: BSD-3-Clause
#include "SMPTaskRunner.h"

#include "vtkSMPTools.h"

#include <cstring>

namespace tableshade::rendering
{

void SMPTaskRunner::Run(int count, tableshade::TaskFunction function, void* context)
{
  if (this->UsePool())
  {
    this->Pool->Run(count, function, context);
    return;
  }
  vtkSMPTools::For(0, count, 1,
    [function, context](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType i = begin; i < end; ++i)
      {
        function(context, static_cast<int>(i));
      }
    });
}

void SMPTaskRunner::RunWhile(tableshade::TaskFunction lead, void* leadContext, int count,
  tableshade::TaskFunction function, void* context)
{
  if (this->UsePool())
  {
    this->Pool->RunWhile(lead, leadContext, count, function, context);
    return;
  }
  lead(leadContext, 0);
  this->Run(count, function, context);
}

int SMPTaskRunner::ThreadCount() const
{
  return vtkSMPTools::GetEstimatedNumberOfThreads();
}

bool SMPTaskRunner::UsePool()
{
  const int threads = vtkSMPTools::GetEstimatedNumberOfThreads();
  if (threads > 1 && std::strcmp(vtkSMPTools::GetBackend(), "STDThread") == 0)
  {
    if (!this->Pool || this->Pool->ThreadCount() != threads)
    {
      this->Pool.reset(new tableshade::ThreadPool(threads));
    }
    return true;
  }
  this->Pool.reset();
  return false;
}

} // namespace tableshade::rendering
