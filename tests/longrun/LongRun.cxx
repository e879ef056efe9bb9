// SPDX-License-Identifier: BSD-3-Clause
// 2,000 frames through the pass with a moving camera and random resizes, in a build with
// AddressSanitizer and LeakSanitizer and OpenGL errors checked after each stage. Fails on any
// error reported, on resident memory growing after warm-up, and (LeakSanitizer) on leaks.
#include "vtkTableShadingPass.h"

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkLightKit.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <string>
#include <unistd.h>

namespace
{
long ResidentKiB()
{
  std::ifstream statm("/proc/self/statm");
  long pages = 0;
  long resident = 0;
  statm >> pages >> resident;
  return resident * (sysconf(_SC_PAGESIZE) / 1024);
}
} // namespace

int main(int argc, char* argv[])
{
  const int frames = argc > 1 ? std::atoi(argv[1]) : 2000;
  vtkNew<vtkSphereSource> source;
  source->SetThetaResolution(64);
  source->SetPhiResolution(32);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(source->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetSpecular(0.6);
  actor->GetProperty()->SetSpecularPower(50.0);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  vtkNew<vtkLightKit> kit;
  kit->AddLightsToRenderer(renderer);
  vtkNew<vtkTableShadingPass> pass;
  renderer->SetPass(pass);
  int errors = 0;
  vtkNew<vtkCallbackCommand> onError;
  onError->SetClientData(&errors);
  onError->SetCallback(
    [](vtkObject*, unsigned long, void* count, void* message)
    {
      ++*static_cast<int*>(count);
      std::fprintf(stderr, "error: %s\n", static_cast<const char*>(message));
    });
  pass->AddObserver(vtkCommand::ErrorEvent, onError);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(160, 120);
  window->AddRenderer(renderer);
  window->AddObserver(vtkCommand::ErrorEvent, onError);
  renderer->ResetCamera();

  std::mt19937 random(2026);
  std::uniform_int_distribution<int> size(16, 320);
  // Memory in use follows the window's size (buffers shrink with it), so the measure is the
  // peak: random sizes reach their largest combinations within the first half, and from there
  // on the peak must not climb.
  const int half = frames / 2;
  long firstHalfPeak = 0;
  long secondHalfPeak = 0;
  for (int frame = 0; frame < frames; ++frame)
  {
    renderer->GetActiveCamera()->Azimuth(1.5);
    renderer->GetActiveCamera()->Elevation(frame % 200 < 100 ? 0.3 : -0.3);
    renderer->GetActiveCamera()->OrthogonalizeViewUp();
    if (frame % 7 == 0)
    {
      window->SetSize(size(random), size(random));
    }
    renderer->ResetCameraClippingRange();
    window->Render();
    long& peak = frame < half ? firstHalfPeak : secondHalfPeak;
    peak = std::max(peak, ResidentKiB());
  }
  const long growth = secondHalfPeak - firstHalfPeak;
  std::printf("%d frames: %d errors; peak resident %ld KiB in the first half, %ld KiB in the "
              "second (%+ld KiB)\n",
    frames, errors, firstHalfPeak, secondHalfPeak, growth);
  // Mesa and VTK move the peak by a megabyte or two from run to run; a leak of the pass's
  // buffers on resize would be megabytes at each of the ~140 resizes.
  const long allowedKiB = 6 * 1024;
  return errors == 0 && growth <= allowedKiB ? 0 : 1;
}
