// SPDX-License-Identifier: BSD-3-Clause
// Where a steady-state frame's heap allocations come from: two spheres rendered through the pass,
// through VTK's own vtkRenderStepsPass and with no pass, each allocation's call stack recorded by
// a replaced operator new. Prints the count a frame, how many of them vtkOpenGLState::CheckState()
// makes (it runs only in VTK builds that report OpenGL errors), and, for the pass, the calls out
// of the pass's own code that allocate outside CheckState. Like the tests' counter, it replaces the
// plain and array forms (which the nothrow ones call); aligned allocations are not counted.
//
//   xvfb-run -a bench/tableshade_allocation_sources [frames [multisamples]]
#include "vtkTableShadingPass.h"

#include <vtkActor.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderStepsPass.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>

#include <cxxabi.h>
#include <execinfo.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <new>
#include <string>
#include <utility>
#include <vector>

namespace
{
constexpr int StackDepth = 24;
constexpr std::size_t MaxRecords = 100000;

struct Record
{
  void* frames[StackDepth];
  int depth;
};

// Filled by operator new while `Recording`, from any thread; the storage is taken before, with
// malloc. A record's slot is claimed before its stack is taken, so slots past MaxRecords are
// counted but not kept.
Record* Records = nullptr;
std::atomic<std::size_t> Claimed{ 0 };
std::atomic<bool> Recording{ false };
thread_local bool InsideNew = false; // backtrace() may allocate the first time a thread runs it

std::size_t RecordCount()
{
  return std::min(Claimed.load(), MaxRecords);
}

vtkSmartPointer<vtkActor> SphereActor(double x, double power)
{
  vtkNew<vtkSphereSource> source;
  source->SetCenter(x, 0.0, 0.0);
  source->SetThetaResolution(40);
  source->SetPhiResolution(20);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(source->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetSpecular(0.6);
  actor->GetProperty()->SetSpecularPower(power);
  return actor;
}

// "path/lib.so(symbol+0x12) [0x...]": the demangled symbol, or "lib.so:?" where it is hidden.
std::string FrameName(const char* text)
{
  const char* open = std::strchr(text, '(');
  const char* plus = open != nullptr ? std::strchr(open, '+') : nullptr;
  if (open == nullptr || plus == nullptr || plus == open + 1)
  {
    const char* end = open != nullptr ? open : text + std::strlen(text);
    const char* slash = std::strrchr(text, '/');
    return std::string(slash != nullptr && slash < end ? slash + 1 : text, end) + ":?";
  }
  const std::string mangled(open + 1, plus);
  int status = 0;
  char* demangled = abi::__cxa_demangle(mangled.c_str(), nullptr, nullptr, &status);
  std::string name = status == 0 ? demangled : mangled;
  std::free(demangled);
  return name;
}

bool InPass(const char* text)
{
  return std::strstr(text, "libtableshade-rendering") != nullptr;
}

// The frames' records: the total, those under CheckState, and for each call out of the pass's
// code (its innermost frame and the frame it called) the allocations outside CheckState.
void Report(const char* label, int frames, bool byPassCall)
{
  std::size_t checked = 0;
  std::map<std::string, std::size_t> calls;
  const std::size_t records = RecordCount();
  for (std::size_t r = 0; r < records; ++r)
  {
    char** text = backtrace_symbols(Records[r].frames, Records[r].depth);
    bool underCheckState = false;
    int innermostPassFrame = -1;
    for (int f = 1; f < Records[r].depth; ++f)
    {
      underCheckState = underCheckState || std::strstr(text[f], "CheckState") != nullptr;
      if (innermostPassFrame < 0 && InPass(text[f]))
      {
        innermostPassFrame = f;
      }
    }
    checked += underCheckState ? 1 : 0;
    if (byPassCall && !underCheckState && innermostPassFrame > 0)
    {
      ++calls[FrameName(text[innermostPassFrame]) + " -> " +
        FrameName(text[innermostPassFrame - 1])];
    }
    std::free(text);
  }
  std::printf("%-18s %6.1f allocations a frame, %6.1f of them in vtkOpenGLState::CheckState, "
              "%6.1f others\n",
    label, static_cast<double>(records) / frames, static_cast<double>(checked) / frames,
    static_cast<double>(records - checked) / frames);
  for (const auto& call : calls)
  {
    std::printf("    %5.1f  %s\n", static_cast<double>(call.second) / frames, call.first.c_str());
  }
}
} // namespace

void* operator new(std::size_t size)
{
  if (Recording.load(std::memory_order_relaxed) && !InsideNew)
  {
    const std::size_t slot = Claimed.fetch_add(1, std::memory_order_relaxed);
    if (slot < MaxRecords)
    {
      InsideNew = true;
      Records[slot].depth = backtrace(Records[slot].frames, StackDepth);
      InsideNew = false;
    }
  }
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

int main(int argc, char* argv[])
{
  const int frames = argc > 1 ? std::max(1, std::atoi(argv[1])) : 10;
  Records = static_cast<Record*>(std::malloc(sizeof(Record) * MaxRecords));
  void* warm[1];
  backtrace(warm, 1);

  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(SphereActor(-0.6, 20.0));
  renderer->AddActor(SphereActor(0.6, 90.0));
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  // A second argument: the window's multisamples (0 by default).
  window->SetMultiSamples(argc > 2 ? std::atoi(argv[2]) : 0);
  window->SetSize(160, 100);
  window->AddRenderer(renderer);
  renderer->ResetCamera();
  vtkNew<vtkTableShadingPass> pass;
  vtkNew<vtkRenderStepsPass> steps;
  const std::pair<const char*, vtkRenderPass*> variants[] = { { "vtkTableShadingPass", pass },
    { "vtkRenderStepsPass", steps }, { "no pass", nullptr } };
  for (const auto& variant : variants)
  {
    renderer->SetPass(variant.second);
    for (int i = 0; i < 3; ++i)
    {
      window->Render(); // shaders, buffers, table rows
    }
    Claimed = 0;
    Recording = true;
    for (int i = 0; i < frames; ++i)
    {
      window->Render();
    }
    Recording = false;
    if (Claimed.load() > MaxRecords)
    {
      std::fprintf(stderr, "%zu allocations, more than the %zu records kept: use fewer frames\n",
        Claimed.load(), MaxRecords);
      return EXIT_FAILURE;
    }
    Report(variant.first, frames, variant.second == pass.Get());
  }
  return EXIT_SUCCESS;
}
