// SPDX-License-Identifier: BSD-3-Clause
// The pass's halfway model against an oracle that shares nothing with it (HalfwayOracle.h):
// VTK's own mapper with the halfway formula and pow in its shader, on the project's bunny and
// a sphere, under several colored lights: directional, positional and a spot.
#include "HalfwayOracle.h"
#include "WindowImage.h"
#include "vtkTableShadingPass.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkLight.h>
#include <vtkNew.h>
#include <vtkPLYReader.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSMPTools.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace
{
using tableshade::test::Agreement;

vtkSmartPointer<vtkPolyData> Bunny()
{
  vtkNew<vtkPLYReader> reader;
  reader->SetFileName(TABLESHADE_TEST_DATA_DIR "/bunny.ply");
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputConnection(reader->GetOutputPort());
  normals->SplittingOff();
  vtkSMPTools::LocalScope(
    vtkSMPTools::Config{ 1, "Sequential", false }, [&normals] { normals->Update(); });
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->ShallowCopy(normals->GetOutput());
  return mesh;
}

vtkSmartPointer<vtkPolyData> Ball(const double center[3], double radius)
{
  vtkNew<vtkSphereSource> source;
  source->SetCenter(center[0], center[1], center[2]);
  source->SetRadius(radius);
  source->SetThetaResolution(60);
  source->SetPhiResolution(30);
  source->Update();
  return source->GetOutput();
}

struct Material
{
  double color[3];
  double specular;
  double power;
};

// The same surfaces twice: actors the pass shades, and actors VTK's mapper shades with the
// oracle's code; only one set is visible at a time.
struct OracleScene
{
  static constexpr unsigned char Background[3] = { 26, 51, 77 };
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkTableShadingPass> pass;
  std::vector<vtkSmartPointer<vtkActor>> shaded;
  std::vector<vtkSmartPointer<vtkActor>> oracle[2]; // infinite, local viewer

  OracleScene()
  {
    vtkSmartPointer<vtkPolyData> bunny = Bunny();
    double bounds[6];
    bunny->GetBounds(bounds);
    const double size = bounds[1] - bounds[0];
    const double center[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
      0.5 * (bounds[4] + bounds[5]) };
    const double ballCenter[3] = { bounds[1] + 0.3 * size, center[1], center[2] };
    const vtkSmartPointer<vtkPolyData> meshes[2] = { bunny, Ball(ballCenter, 0.3 * size) };
    const Material materials[2] = { { { 0.85, 0.78, 0.62 }, 0.6, 30.0 },
      { { 0.3, 0.5, 0.95 }, 0.8, 90.0 } };
    for (int i = 0; i < 2; ++i)
    {
      this->shaded.push_back(MakeActor(meshes[i], materials[i]));
      for (auto& set : this->oracle)
      {
        set.push_back(MakeActor(meshes[i], materials[i]));
      }
    }
    this->AddLights(center, size);
    for (int local = 0; local < 2; ++local)
    {
      for (vtkActor* actor : this->oracle[local])
      {
        tableshade::test::UseHalfwayOracle(actor, 4, true, local == 1);
      }
    }
    for (const auto& set : { this->shaded, this->oracle[0], this->oracle[1] })
    {
      for (vtkActor* actor : set)
      {
        this->renderer->AddActor(actor);
      }
    }
    this->renderer->SetBackground(26 / 255.0, 51 / 255.0, 77 / 255.0);
    this->window->SetOffScreenRendering(1);
    this->window->SetMultiSamples(0);
    this->window->SetSize(320, 240);
    this->window->AddRenderer(this->renderer);
    this->renderer->ResetCamera();
    this->renderer->GetActiveCamera()->Azimuth(25.0);
    this->renderer->GetActiveCamera()->Elevation(15.0);
    this->renderer->ResetCameraClippingRange();
  }

  static vtkSmartPointer<vtkActor> MakeActor(vtkPolyData* mesh, const Material& material)
  {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(mesh);
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    vtkProperty* property = actor->GetProperty();
    property->SetColor(material.color[0], material.color[1], material.color[2]);
    property->SetAmbient(0.1);
    property->SetDiffuse(0.8);
    property->SetSpecular(material.specular);
    property->SetSpecularPower(material.power);
    return actor;
  }

  // A colored key camera light, a colored directional scene light, a positional light with
  // attenuation and a colored spot light.
  void AddLights(const double center[3], double size)
  {
    this->renderer->AutomaticLightCreationOff();
    vtkNew<vtkLight> key;
    key->SetLightTypeToCameraLight();
    key->SetPosition(0.6, 0.5, 1.0);
    key->SetFocalPoint(0.0, 0.0, 0.0);
    key->SetColor(1.0, 0.85, 0.7);
    key->SetIntensity(0.7);
    vtkNew<vtkLight> fill;
    fill->SetLightTypeToSceneLight();
    fill->SetPosition(center[0] - size, center[1] + 0.3 * size, center[2] + size);
    fill->SetFocalPoint(center);
    fill->SetColor(0.4, 0.6, 1.0);
    fill->SetIntensity(0.5);
    vtkNew<vtkLight> lamp;
    lamp->SetLightTypeToSceneLight();
    lamp->SetPositional(true);
    lamp->SetConeAngle(90.0);
    lamp->SetPosition(center[0] + 0.5 * size, center[1] + size, center[2] + 1.5 * size);
    lamp->SetFocalPoint(center);
    lamp->SetAttenuationValues(0.6, 1.0 / size, 0.0);
    lamp->SetColor(0.9, 1.0, 0.6);
    lamp->SetIntensity(0.6);
    vtkNew<vtkLight> spot;
    spot->SetLightTypeToSceneLight();
    spot->SetPositional(true);
    spot->SetPosition(center[0] + size, center[1] + 0.2 * size, center[2] + 2.0 * size);
    spot->SetFocalPoint(center);
    spot->SetConeAngle(18.0);
    spot->SetExponent(3.0);
    spot->SetColor(1.0, 0.5, 0.5);
    for (vtkLight* light : { key.Get(), fill.Get(), lamp.Get(), spot.Get() })
    {
      this->renderer->AddLight(light);
    }
  }

  // The pass's image, and the oracle's of the same viewer.
  Agreement PassAgainstOracle(bool localViewer)
  {
    this->pass->SetLocalViewer(localViewer);
    this->ShowSet(this->shaded);
    this->renderer->SetPass(this->pass);
    this->window->Render();
    const std::vector<unsigned char> shadedImage = tableshade::test::GrabRGB(this->window);
    this->ShowSet(this->oracle[localViewer ? 1 : 0]);
    this->renderer->SetPass(nullptr);
    this->window->Render();
    const std::vector<unsigned char> oracleImage = tableshade::test::GrabRGB(this->window);
    EXPECT_TRUE(tableshade::test::ShadedWhatVtkCovered(
      this->pass, tableshade::test::CoveredPixels(this->renderer)));
    return tableshade::test::CompareImages(shadedImage, oracleImage, Background);
  }

  void ShowSet(const std::vector<vtkSmartPointer<vtkActor>>& set)
  {
    for (const auto* other : { &this->shaded, &this->oracle[0], &this->oracle[1] })
    {
      for (vtkActor* actor : *other)
      {
        actor->SetVisibility(other == &set);
      }
    }
  }
};

// The pass's halfway model against the oracle of the same viewer, within SPEC's tolerance.
void ExpectHalfwayLikeTheOracle(bool localViewer)
{
  OracleScene scene;
  scene.pass->SetSpecularModelToHalfway();
  const Agreement agreement = scene.PassAgainstOracle(localViewer);
  std::printf("halfway, %s viewer, against the oracle: max %d/255, %.3f%% of %ld within 1/255\n",
    localViewer ? "local" : "infinite", agreement.maxDifference, agreement.shareWithin1,
    agreement.compared);
  EXPECT_TRUE(tableshade::test::WithinSpec(agreement, 5000));
}

TEST(HalfwayOracle, PassMatchesTheOracleWithALocalViewer)
{
  ExpectHalfwayLikeTheOracle(true);
}

TEST(HalfwayOracle, PassMatchesTheOracleWithAnInfiniteViewer)
{
  ExpectHalfwayLikeTheOracle(false);
}

TEST(HalfwayOracle, TellsTheReflectionModelApart)
{
  // The oracle is only worth its name if it fails a pass that takes the reflection vector.
  OracleScene scene;
  scene.pass->SetSpecularModelToReflection();
  const Agreement agreement = scene.PassAgainstOracle(true);
  std::printf("reflection against the halfway oracle: max %d/255, %.3f%% within 1/255\n",
    agreement.maxDifference, agreement.shareWithin1);
  EXPECT_GT(agreement.maxDifference, 20);
  EXPECT_LT(agreement.shareWithin1, 99.5);
}
} // namespace
