// SPDX-License-Identifier: BSD-3-Clause
// A scene no mesh file and command-line option describe: a cone and a cube under two colored
// lights, rendered with the pass into the PNG named on the command line.
#include <vtkActor.h>
#include <vtkConeSource.h>
#include <vtkCubeSource.h>
#include <vtkLight.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTableShadingPass.h>
#include <vtkWindowToImageFilter.h>

int main(int argc, char* argv[])
{
  if (argc != 2)
  {
    return 2;
  }
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkConeSource> cone;
  cone->SetResolution(48);
  vtkNew<vtkCubeSource> cube;
  cube->SetCenter(1.2, 0.0, 0.0);
  cube->SetXLength(0.7);
  cube->SetYLength(0.7);
  cube->SetZLength(0.7);
  for (vtkPolyDataAlgorithm* source : { static_cast<vtkPolyDataAlgorithm*>(cone.Get()),
         static_cast<vtkPolyDataAlgorithm*>(cube.Get()) })
  {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(source->GetOutputPort());
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(0.8, 0.6, 0.4);
    actor->GetProperty()->SetSpecular(0.6);
    actor->GetProperty()->SetSpecularPower(40.0);
    renderer->AddActor(actor);
  }
  renderer->AutomaticLightCreationOff();
  const double colors[2][3] = { { 1.0, 0.8, 0.7 }, { 0.5, 0.7, 1.0 } };
  for (int i = 0; i < 2; ++i)
  {
    vtkNew<vtkLight> light;
    light->SetLightTypeToCameraLight();
    light->SetPosition(i == 0 ? 0.7 : -0.8, 0.5, 1.0);
    light->SetColor(colors[i][0], colors[i][1], colors[i][2]);
    light->SetIntensity(0.7);
    renderer->AddLight(light);
  }
  vtkNew<vtkTableShadingPass> pass;
  renderer->SetPass(pass);
  renderer->SetBackground(0.1, 0.12, 0.18);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(320, 240);
  window->AddRenderer(renderer);
  renderer->ResetCamera();
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(grab->GetOutputPort());
  writer->SetFileName(argv[1]);
  writer->Write();
  return writer->GetErrorCode() == 0 && pass->GetLastCoveredPixels() > 0 ? 0 : 1;
}
