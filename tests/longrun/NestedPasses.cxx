// SPDX-License-Identifier: BSD-3-Clause
// The arrangements of passes the table pass refuses, in the AddressSanitizer build: each is
// drawn a few frames with no crash and exactly one error (tests/ROBUSTNESS.md, "Windows").
#include "vtkTableShadingPass.h"

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCameraPass.h>
#include <vtkCommand.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderStepsPass.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSSAOPass.h>
#include <vtkSphereSource.h>
#include <vtkToneMappingPass.h>

#include <cstdio>

int main()
{
  vtkNew<vtkSphereSource> source;
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(source->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(96, 72);
  window->AddRenderer(renderer);
  renderer->ResetCamera();
  vtkNew<vtkTableShadingPass> pass;
  int errors = 0;
  vtkNew<vtkCallbackCommand> onError;
  onError->SetClientData(&errors);
  onError->SetCallback(
    [](vtkObject*, unsigned long, void* count, void*) { ++*static_cast<int*>(count); });
  pass->AddObserver(vtkCommand::ErrorEvent, onError);
  const auto frames = [&](vtkRenderPass* top)
  {
    renderer->SetPass(top);
    for (int i = 0; i < 3; ++i)
    {
      window->Render();
    }
  };
  vtkNew<vtkRenderStepsPass> steps;
  vtkNew<vtkSSAOPass> ssao;
  ssao->SetDelegatePass(pass);
  frames(ssao); // SSAO around the table pass
  vtkNew<vtkSSAOPass> ssaoOverSteps;
  ssaoOverSteps->SetDelegatePass(steps);
  pass->SetDelegatePass(ssaoOverSteps);
  frames(pass); // SSAO as its delegate
  vtkNew<vtkTableShadingPass> inner;
  pass->SetDelegatePass(inner);
  frames(pass); // a table pass as its delegate
  vtkNew<vtkToneMappingPass> toneMapping;
  toneMapping->SetDelegatePass(steps);
  pass->SetDelegatePass(toneMapping);
  frames(pass);                // tone mapping as its delegate
  pass->SetDelegatePass(pass); // itself
  vtkNew<vtkCameraPass> camera;
  camera->SetDelegatePass(pass);
  pass->SetDelegatePass(camera); // itself, through a camera pass
  camera->SetDelegatePass(nullptr);
  pass->SetDelegatePass(camera);
  camera->SetDelegatePass(pass); // a cycle closed by the camera pass
  frames(pass);
  pass->ReleaseGraphicsResources(window);
  camera->SetDelegatePass(nullptr);
  pass->SetDelegatePass(nullptr);
  frames(pass);
  renderer->SetPass(nullptr);
  vtkRenderPass* const used[] = { ssao, ssaoOverSteps, toneMapping, inner, pass };
  for (vtkRenderPass* each : used)
  {
    each->ReleaseGraphicsResources(window);
  }
  std::printf("nested passes: %d errors, expected 7\n", errors);
  return errors == 7 ? 0 : 1;
}
