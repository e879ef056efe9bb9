// SPDX-License-Identifier: BSD-3-Clause
// Bad meshes, odd parameters and odd windows through the pass: no crash, finite output in
// [0, 1] everywhere, and agreement with VTK's own image where the models agree.
#include "FrameBuffer.h"
#include "VtkStateCheck.h"
#include "WindowImage.h"
#include "vtkTableShadingPass.h"

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCameraPass.h>
#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkLight.h>
#include <vtkLightKit.h>
#include <vtkNew.h>
#include <vtkOpenGLRenderer.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderStepsPass.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSSAOPass.h>
#include <vtkSphereSource.h>
#include <vtkToneMappingPass.h>
#include <vtkUnsignedCharArray.h>
#include <vtkVersionMacros.h>
#include <vtkWindowToImageFilter.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace
{

constexpr double NaN = std::numeric_limits<double>::quiet_NaN();

vtkSmartPointer<vtkPolyData> Sphere()
{
  vtkNew<vtkSphereSource> source;
  source->SetThetaResolution(32);
  source->SetPhiResolution(16);
  source->Update();
  return source->GetOutput();
}

// The errors an object reports while this lives, counted instead of printed.
struct ErrorCount
{
  int count = 0;
  vtkNew<vtkCallbackCommand> command;

  explicit ErrorCount(vtkObject* object)
  {
    this->command->SetClientData(&this->count);
    this->command->SetCallback(
      [](vtkObject*, unsigned long, void* count, void*) { ++*static_cast<int*>(count); });
    object->AddObserver(vtkCommand::ErrorEvent, this->command);
  }
};

struct Rig
{
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkTableShadingPass> pass;
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkPolyDataMapper> mapper;
  vtkNew<vtkActor> actor;

  explicit Rig(vtkPolyData* mesh, int width = 96, int height = 72)
  {
    this->mapper->SetInputData(mesh);
    this->actor->SetMapper(this->mapper);
    this->actor->GetProperty()->SetSpecular(0.5);
    this->actor->GetProperty()->SetSpecularPower(40.0);
    this->renderer->AddActor(this->actor);
    this->renderer->SetBackground(0.1, 0.2, 0.3);
    this->pass->SetLocalViewer(false);
    this->renderer->SetPass(this->pass);
    this->window->SetOffScreenRendering(1);
    this->window->SetMultiSamples(tableshade::test::TestMultisamples());
    this->window->SetSize(width, height);
    this->window->AddRenderer(this->renderer);
    this->renderer->ResetCamera();
  }

  // The CPU's output over the shaded region: opaque where a surface is (the other pixels hold
  // what the pass put there for the composite: ExpectLikeNative checks the final image).
  void ExpectFiniteOutput() const
  {
    const tableshade::FrameBuffer& frame = this->pass->GetFrameBuffer();
    const int* r = this->pass->GetLastShadedRegion();
    for (int y = r[1]; y < r[1] + r[3]; ++y)
    {
      for (int x = r[0]; x < r[0] + r[2]; ++x)
      {
        const std::uint32_t rgba = frame.Output()[static_cast<std::size_t>(y) * frame.Width() + x];
        const bool covered = frame.Pixel(x, y).covered;
        ASSERT_TRUE(!covered || rgba >> 24 == 255u) << "pixel " << x << "," << y;
      }
    }
  }

  // The pass's image against VTK's own, within SPEC's tolerance; the pass shaded every pixel
  // VTK covers, lit as `expected` says.
  void ExpectLikeNative(tableshade::test::ExpectedShading expected = {})
  {
    this->window->Render();
    this->ExpectFiniteOutput();
    const std::vector<unsigned char> shaded = tableshade::test::GrabRGB(this->window);
    this->renderer->SetPass(nullptr);
    this->window->Render();
    const std::vector<unsigned char> native = tableshade::test::GrabRGB(this->window);
    EXPECT_TRUE(tableshade::test::ShadedWhatVtkCovered(
      this->pass, tableshade::test::CoveredPixels(this->renderer), expected));
    this->renderer->SetPass(this->pass);
    // Every pixel counts here, background included.
    const tableshade::test::Agreement agreement = tableshade::test::CompareImages(shaded, native);
    EXPECT_LE(agreement.maxDifference, 2);
    EXPECT_GE(agreement.shareWithin1, 99.5);
  }
};

TEST(PassRobustness, MeshWithoutNormalsShadesLikeVtk)
{
  vtkSmartPointer<vtkPolyData> mesh = Sphere();
  mesh->GetPointData()->SetNormals(nullptr);
  Rig rig(mesh);
  rig.ExpectLikeNative();
  // ... and table-shaded, with VTK's per-fragment (faceted) normals, not passed through.
  rig.window->Render();
  const tableshade::FrameBuffer& frame = rig.pass->GetFrameBuffer();
  const int* r = rig.pass->GetLastShadedRegion();
  long lit = 0;
  for (int y = r[1]; y < r[1] + r[3]; ++y)
  {
    for (int x = r[0]; x < r[0] + r[2]; ++x)
    {
      const tableshade::GBufferPixel pixel = frame.Pixel(x, y);
      lit += pixel.covered && pixel.lit ? 1 : 0;
    }
  }
  EXPECT_GT(lit, 0);
  // Multisampled, the frame's words are the pixels' first samples: the pass also counts the
  // edge pixels whose first sample shows nothing.
  EXPECT_LE(lit, rig.pass->GetLastCoveredPixels());
  EXPECT_GE(lit, rig.pass->GetLastCoveredPixels() - rig.pass->GetLastEdgePixels());
}

TEST(PassRobustness, ZeroLengthAndNaNNormals)
{
  vtkSmartPointer<vtkPolyData> mesh = Sphere();
  vtkDataArray* normals = mesh->GetPointData()->GetNormals();
  for (vtkIdType i = 0; i < normals->GetNumberOfTuples(); i += 3)
  {
    normals->SetTuple3(i, 0.0, 0.0, 0.0);
    if (i + 1 < normals->GetNumberOfTuples())
    {
      normals->SetTuple3(i + 1, NaN, NaN, NaN);
    }
  }
  Rig rig(mesh);
  rig.window->Render();
  rig.ExpectFiniteOutput();
}

// Covers what VTK's own render of the rig covers (its z-buffer), pixel count for pixel count.
long NativeCoveredPixels(Rig& rig)
{
  int size[2];
  rig.renderer->GetTiledSize(&size[0], &size[1]);
  std::vector<float> depth(static_cast<std::size_t>(size[0]) * size[1]);
  rig.renderer->SetPass(nullptr);
  rig.window->Render();
  rig.window->GetZbufferData(0, 0, size[0] - 1, size[1] - 1, depth.data());
  rig.renderer->SetPass(rig.pass);
  return std::count_if(depth.begin(), depth.end(), [](float z) { return z < 1.0f; });
}

TEST(PassRobustness, NaNAndInfinitePointCoordinates)
{
  // NaN points: VTK drops their triangles and draws the rest; so does the pass.
  vtkSmartPointer<vtkPolyData> withNaN = Sphere();
  withNaN->GetPoints()->SetPoint(5, NaN, 0.0, 0.0);
  Rig nan(withNaN);
  const long nanCovered = NativeCoveredPixels(nan);
  nan.window->Render();
  nan.ExpectFiniteOutput();
  EXPECT_GT(nanCovered, 100);
  // Multisampled, VTK's resolved depth counts one sample a pixel, the pass any.
  EXPECT_GE(nan.pass->GetLastCoveredPixels(), nanCovered);
  EXPECT_LE(nan.pass->GetLastCoveredPixels(), nanCovered + nan.pass->GetLastEdgePixels());
  // With an infinite point too, VTK draws nothing of the mesh (its coordinate shift and scale
  // fail): neither does the pass.
  vtkSmartPointer<vtkPolyData> mesh = Sphere();
  mesh->GetPoints()->SetPoint(5, NaN, 0.0, 0.0);
  mesh->GetPoints()->SetPoint(9, std::numeric_limits<double>::infinity(), 1.0, 0.0);
  Rig rig(mesh);
  rig.renderer->ResetCamera(-1, 1, -1, 1, -1, 1);
  const long covered = NativeCoveredPixels(rig);
  rig.window->Render();
  rig.ExpectFiniteOutput();
  EXPECT_EQ(rig.pass->GetLastCoveredPixels(), covered);
}

TEST(PassRobustness, EmptyPolyData)
{
  vtkNew<vtkPolyData> empty;
  Rig rig(empty);
  rig.window->Render();
  EXPECT_EQ(rig.pass->GetLastCoveredPixels(), 0);
  rig.ExpectLikeNative();
}

TEST(PassRobustness, DegenerateTriangles)
{
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(1, 0, 0);
  points->InsertNextPoint(2, 0, 0); // collinear: zero area
  points->InsertNextPoint(0, 0, 0); // repeated point
  vtkNew<vtkCellArray> triangles;
  const vtkIdType a[3] = { 0, 1, 2 };
  const vtkIdType b[3] = { 0, 3, 1 };
  triangles->InsertNextCell(3, a);
  triangles->InsertNextCell(3, b);
  vtkNew<vtkPolyData> mesh;
  mesh->SetPoints(points);
  mesh->SetPolys(triangles);
  Rig rig(mesh);
  rig.window->Render();
  rig.ExpectFiniteOutput();
}

TEST(PassRobustness, LinesAndVerticesRenderAsVtkRendersThem)
{
  vtkSmartPointer<vtkPolyData> sphere = Sphere();
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkCellArray> vertices;
  for (vtkIdType i = 0; i + 1 < sphere->GetNumberOfPoints(); i += 2)
  {
    const vtkIdType line[2] = { i, i + 1 };
    lines->InsertNextCell(2, line);
    vertices->InsertNextCell(1, &i);
  }
  for (const bool normals : { false, true })
  {
    vtkNew<vtkPolyData> wires;
    wires->SetPoints(sphere->GetPoints());
    wires->SetLines(lines);
    vtkNew<vtkPolyData> dots;
    dots->SetPoints(sphere->GetPoints());
    dots->SetVerts(vertices);
    if (normals)
    {
      wires->GetPointData()->SetNormals(sphere->GetPointData()->GetNormals());
      dots->GetPointData()->SetNormals(sphere->GetPointData()->GetNormals());
    }
    // Lines and points without normals are drawn without lighting: VTK's color, none lit.
    const tableshade::test::ExpectedShading expected{ 1.0, normals ? 1.0 : 0.0 };
    for (const float width : { 1.0f, 2.0f, 3.0f, 6.0f })
    {
      SCOPED_TRACE(
        std::string(normals ? "with" : "without") + " normals, width " + std::to_string(width));
      Rig lineRig(wires);
      lineRig.actor->GetProperty()->SetLineWidth(width);
      lineRig.ExpectLikeNative(expected);
      Rig dotRig(dots);
      dotRig.actor->GetProperty()->SetPointSize(width);
      dotRig.ExpectLikeNative(expected);
      if (normals)
      {
        Rig tubeRig(wires);
        tubeRig.actor->GetProperty()->SetLineWidth(width);
        tubeRig.actor->GetProperty()->RenderLinesAsTubesOn();
        tubeRig.ExpectLikeNative(expected);
        Rig sphereRig(dots);
        sphereRig.actor->GetProperty()->SetPointSize(width);
        sphereRig.actor->GetProperty()->RenderPointsAsSpheresOn();
        sphereRig.ExpectLikeNative(expected);
      }
    }
  }
}

// vtkProperty does not clamp its colors: VTK lights a color over 1 and clamps afterwards, which
// the G-buffer's [0, 1] colors cannot hold. Such a surface keeps VTK's own color, none lit, on
// both of the G-buffer's material paths (per vertex for few vertices, per fragment for many).
TEST(PassRobustness, ColorsOverOneKeepVtksOwnColor)
{
  for (const int resolution : { 8, 400 })
  {
    SCOPED_TRACE("resolution " + std::to_string(resolution));
    vtkNew<vtkSphereSource> source;
    source->SetThetaResolution(resolution);
    source->SetPhiResolution(resolution);
    source->Update();
    Rig rig(source->GetOutput());
    rig.pass->SetSpecularModelToAsVTK();
    rig.actor->GetProperty()->SetColor(1.6, 0.7, 0.2);
    rig.actor->GetProperty()->SetSpecularColor(1.5, 1.5, 1.0);
    rig.actor->GetProperty()->SetAmbient(0.3);
    rig.ExpectLikeNative({ 1.0, 0.0 });
    // Within [0, 1] again, the same actor is table-shaded.
    rig.actor->GetProperty()->SetColor(0.9, 0.7, 0.2);
    rig.actor->GetProperty()->SetSpecularColor(1.0, 1.0, 1.0);
    rig.ExpectLikeNative();
  }
}

TEST(PassRobustness, SpecularPowerAndCoefficientsAtTheirLimits)
{
  for (const double power : { 0.0, 128.0, 500.0, -3.0 })
  {
    for (const double specular : { 0.0, 1.0 })
    {
      tableshade::test::ExpectedShading expected;
#if VTK_VERSION_NUMBER < VTK_VERSION_CHECK(9, 2, 0)
      // VTK 9.1's headlight takes pow(max(0.0, N.z), 0): pow(0, 0), undefined in GLSL, where
      // the surface faces away (9.2 takes max(1e-6, N.z)); AsVTK leaves such a material's color
      // to VTK.
      expected.lit = power <= 0.0 ? 0.0 : 1.0;
#endif
      SCOPED_TRACE(
        "specular power " + std::to_string(power) + ", specular " + std::to_string(specular));
      Rig rig(Sphere());
      // VTK 9.2's headlight adds pow(1e-6, 0) = 1 of specular where the surface faces away too;
      // VTK's look (AsVTK) does the same, the patent's halfway model does not.
      rig.pass->SetSpecularModelToAsVTK();
      rig.actor->GetProperty()->SetSpecularPower(power); // VTK clamps to [0, 128]
      rig.actor->GetProperty()->SetSpecular(specular);
      rig.ExpectLikeNative(expected);
    }
  }
}

TEST(PassRobustness, NoLightsLightsOffAndZeroIntensity)
{
  {
    // Without a light switched on VTK draws without lighting (ambient + diffuse color): so
    // does the pass, none lit.
    Rig rig(Sphere());
    rig.renderer->AutomaticLightCreationOff();
    rig.renderer->RemoveAllLights();
    rig.ExpectLikeNative({ 1.0, 0.0 });
  }
  {
    Rig rig(Sphere());
    rig.renderer->AutomaticLightCreationOff();
    vtkNew<vtkLight> off;
    off->SwitchOff();
    rig.renderer->AddLight(off);
    rig.ExpectLikeNative({ 1.0, 0.0 });
  }
  {
    Rig rig(Sphere());
    rig.renderer->AutomaticLightCreationOff();
    vtkNew<vtkLight> dark;
    dark->SetLightTypeToHeadlight();
    dark->SetIntensity(0.0);
    rig.renderer->AddLight(dark);
    rig.ExpectLikeNative();
  }
}

TEST(PassRobustness, TinyAndZeroSizedWindows)
{
  Rig one(Sphere(), 1, 1);
  one.window->Render();
  one.ExpectFiniteOutput();
  Rig zero(Sphere(), 64, 64);
  zero.window->Render();
  zero.renderer->SetViewport(0.5, 0.5, 0.5, 0.5); // a viewport of no pixels
  zero.window->Render();
  EXPECT_EQ(zero.pass->GetLastCoveredPixels(), 0);
}

TEST(PassRobustness, ResizingEveryFrame)
{
  Rig rig(Sphere());
  for (int i = 0; i < 12; ++i)
  {
    rig.window->SetSize(40 + 17 * i, 30 + 11 * (i % 5));
    rig.window->Render();
    rig.ExpectFiniteOutput();
    ASSERT_EQ(rig.pass->GetFrameBuffer().Width(), 40 + 17 * i);
  }
  rig.ExpectLikeNative();
}

TEST(PassRobustness, PassRemovedAndAddedAgain)
{
  Rig rig(Sphere());
  rig.window->Render();
  for (int i = 0; i < 3; ++i)
  {
    rig.renderer->SetPass(nullptr);
    rig.window->Render();
    rig.pass->ReleaseGraphicsResources(rig.window);
    rig.renderer->SetPass(rig.pass);
    rig.window->Render();
  }
  rig.ExpectLikeNative();
}

// One pass in renderers of two windows: its GPU targets belong to the first window's context,
// so the second window's frame is refused with one error (a review had seen VTK's state-cache
// warnings, GL_INVALID_OPERATION and a wrong image in the first window), and the first window
// renders as before. Released, the pass serves the second window.
TEST(PassRobustness, OnePassInTwoWindowsIsRefusedInTheSecond)
{
  vtkSmartPointer<vtkPolyData> sphere = Sphere();
  Rig rig(sphere);
  rig.window->Render();
  const ErrorCount errors(rig.pass);
  vtkNew<vtkRenderer> other;
  other->AddActor(rig.actor);
  other->SetPass(rig.pass);
  vtkNew<vtkRenderWindow> second;
  second->SetOffScreenRendering(1);
  second->SetMultiSamples(0);
  second->SetSize(64, 48);
  second->AddRenderer(other);
  other->ResetCamera();
  second->Render();
  EXPECT_EQ(errors.count, 1);
  rig.ExpectLikeNative();
  EXPECT_EQ(errors.count, 1);
  rig.pass->ReleaseGraphicsResources(rig.window);
  second->Render();
  EXPECT_EQ(errors.count, 1);
  EXPECT_GT(rig.pass->GetLastCoveredPixels(), 100);
  second->Finalize();
}

// The pass's image against VTK's own, when the pass is not expected to shade: an arrangement of
// passes it refuses draws as VTK draws.
void ExpectImagesAlike(Rig& rig, vtkRenderPass* withTable, vtkRenderPass* withVtk)
{
  rig.renderer->SetPass(withTable);
  rig.window->Render();
  rig.window->Render();
  const std::vector<unsigned char> shaded = tableshade::test::GrabRGB(rig.window);
  rig.renderer->SetPass(withVtk);
  rig.window->Render();
  const std::vector<unsigned char> native = tableshade::test::GrabRGB(rig.window);
  EXPECT_TRUE(tableshade::test::WithinSpec(tableshade::test::CompareImages(shaded, native), 1000));
}

TEST(PassRobustness, APassThatWouldBeItsOwnDelegateIsRefused)
{
  Rig rig(Sphere());
  const ErrorCount errors(rig.pass);
  rig.pass->SetDelegatePass(rig.pass);
  EXPECT_EQ(errors.count, 1);
  vtkNew<vtkCameraPass> camera;
  camera->SetDelegatePass(rig.pass);
  rig.pass->SetDelegatePass(camera); // back through another pass
  EXPECT_EQ(errors.count, 2);
  EXPECT_EQ(rig.pass->GetDelegatePass(), nullptr);
  rig.ExpectLikeNative();
  // A cycle that another pass closes, which the pass cannot refuse when it is made: its frames
  // draw as VTK draws without a delegate, with one error, and releasing does not recurse.
  camera->SetDelegatePass(nullptr);
  rig.pass->SetDelegatePass(camera);
  camera->SetDelegatePass(rig.pass);
  ExpectImagesAlike(rig, rig.pass, nullptr);
  EXPECT_EQ(errors.count, 3);
  rig.pass->ReleaseGraphicsResources(rig.window);
  camera->SetDelegatePass(nullptr);
  rig.renderer->SetPass(rig.pass);
  rig.pass->SetDelegatePass(nullptr);
  rig.ExpectLikeNative();
  EXPECT_EQ(errors.count, 3);
}

TEST(PassRobustness, PassesWithShaderHooksOfTheirOwnAroundOrInsideDrawAsVtkDraws)
{
  // Their hooks and the G-buffer's cannot both rewrite a mapper's shaders (compile errors, then
  // a crash): the arrangement is refused with one error and drawn as without the table pass.
  Rig rig(Sphere(), 160, 120);
  const ErrorCount errors(rig.pass);
  vtkNew<vtkRenderStepsPass> steps;
  vtkNew<vtkSSAOPass> ssaoOverSteps;
  ssaoOverSteps->SetDelegatePass(steps);
  {
    SCOPED_TRACE("SSAO around the table pass");
    vtkNew<vtkSSAOPass> ssao;
    ssao->SetDelegatePass(rig.pass);
    ExpectImagesAlike(rig, ssao, ssaoOverSteps);
    EXPECT_EQ(errors.count, 1);
  }
  {
    SCOPED_TRACE("SSAO as the table pass's delegate");
    rig.pass->SetDelegatePass(ssaoOverSteps);
    ExpectImagesAlike(rig, rig.pass, ssaoOverSteps);
    EXPECT_EQ(errors.count, 2);
  }
  {
    SCOPED_TRACE("a table pass as another's delegate");
    vtkNew<vtkTableShadingPass> inner;
    inner->SetLocalViewer(false);
    rig.pass->SetDelegatePass(inner);
    ExpectImagesAlike(rig, rig.pass, nullptr);
    EXPECT_EQ(errors.count, 3);
    // The inner pass is the one that shades.
    EXPECT_GT(inner->GetLastCoveredPixels(), 1000);
  }
  {
    SCOPED_TRACE("tone mapping as the table pass's delegate: it draws an image, not surfaces");
    vtkNew<vtkToneMappingPass> toneMapping;
    toneMapping->SetDelegatePass(steps);
    rig.pass->SetDelegatePass(toneMapping);
    ExpectImagesAlike(rig, rig.pass, toneMapping);
    EXPECT_EQ(errors.count, 4);
    toneMapping->ReleaseGraphicsResources(rig.window);
  }
  {
    // Around the pass, tone mapping (no hooks) maps what the pass shaded. Here every lit color
    // stays within [0, 1]: the pass clamps its output there, where VTK's shading into tone
    // mapping's float target does not (tests/ROBUSTNESS.md: 20/255 with this sphere's specular).
    SCOPED_TRACE("tone mapping around the table pass");
    rig.pass->SetDelegatePass(nullptr);
    rig.actor->GetProperty()->SetSpecular(0.0);
    rig.actor->GetProperty()->SetDiffuse(0.9);
    vtkNew<vtkToneMappingPass> toneMapping;
    toneMapping->SetDelegatePass(rig.pass);
    vtkNew<vtkToneMappingPass> toneMappingOverSteps;
    toneMappingOverSteps->SetDelegatePass(steps);
    ExpectImagesAlike(rig, toneMapping, toneMappingOverSteps);
    EXPECT_EQ(errors.count, 4);
    EXPECT_GT(rig.pass->GetLastCoveredPixels(), 1000);
    toneMapping->ReleaseGraphicsResources(rig.window);
    toneMappingOverSteps->ReleaseGraphicsResources(rig.window);
  }
  rig.pass->SetDelegatePass(nullptr);
  rig.renderer->SetPass(rig.pass);
  rig.ExpectLikeNative();
}

// A pass taken off its renderer, whose window is then destroyed, serves a new window: its
// targets belonged to a context that is gone, and are made anew (a review found d81bd37
// refusing every frame of the new window then).
TEST(PassRobustness, APassOutlivingItsWindowServesANewOne)
{
  vtkSmartPointer<vtkPolyData> sphere = Sphere();
  Rig rig(sphere);
  {
    vtkNew<vtkRenderer> renderer;
    vtkNew<vtkActor> actor;
    actor->SetMapper(rig.mapper);
    renderer->AddActor(actor);
    renderer->SetPass(rig.pass);
    vtkNew<vtkRenderWindow> first;
    first->SetOffScreenRendering(1);
    first->SetMultiSamples(0);
    first->SetSize(64, 48);
    first->AddRenderer(renderer);
    renderer->ResetCamera();
    first->Render();
    renderer->SetPass(nullptr);
  }
  const ErrorCount errors(rig.pass);
  rig.ExpectLikeNative();
  EXPECT_EQ(errors.count, 0);
}

// The renderer's FXAA, which VTK applies only without a pass, is applied by the pass's own
// steps where VTK applies it: the edges change, and the image agrees with VTK's own FXAA image.
TEST(PassRobustness, FXAAIsAppliedAsVtkAppliesIt)
{
  if (tableshade::test::TestMultisamples() > 0)
  {
    GTEST_SKIP() << "VTK's FXAA in a multisampled window leaves the background alone: "
                    "PassMultisample.FxaaInAMultisampledWindowAsVtk";
  }
  Rig rig(Sphere(), 160, 120);
  rig.window->Render();
  const std::vector<unsigned char> plain = tableshade::test::GrabRGB(rig.window);
  rig.renderer->SetUseFXAA(true);
  rig.window->Render();
  const std::vector<unsigned char> smoothed = tableshade::test::GrabRGB(rig.window);
  const tableshade::test::Agreement change = tableshade::test::CompareImages(plain, smoothed);
  EXPECT_GE(change.maxDifference, 20);
  EXPECT_LT(change.shareWithin1, 99.0);
  rig.ExpectLikeNative();
}

TEST(PassRobustness, ParallelProjectionAndExtremeClippingRanges)
{
  Rig rig(Sphere());
  rig.renderer->GetActiveCamera()->ParallelProjectionOn();
  rig.renderer->ResetCamera();
  rig.ExpectLikeNative();
  rig.renderer->GetActiveCamera()->ParallelProjectionOff();
  rig.renderer->GetActiveCamera()->SetClippingRange(1e-4, 1e5);
  rig.ExpectLikeNative();
}

// VTK 9's light-kit shader takes V = normalize(-vertexVC) in parallel projection too: spheres
// of different powers under one scene light, and a light kit, in both projections, against
// VTK's own image (the pass used the view direction in parallel projection: 158/255 off).
TEST(PassRobustness, TheViewerVectorAsVtkTakesItInBothProjections)
{
  for (const bool parallel : { false, true })
  {
    for (const bool kit : { false, true })
    {
      SCOPED_TRACE(
        std::string(parallel ? "parallel" : "perspective") + (kit ? ", kit" : ", scene light"));
      Rig rig(Sphere(), 160, 96);
      rig.pass->SetSpecularModelToReflection();
      rig.pass->SetLocalViewer(true);
      rig.actor->SetPosition(-0.6, 0.0, 0.0);
      rig.actor->GetProperty()->SetSpecularPower(10.0);
      vtkNew<vtkPolyDataMapper> mapper;
      mapper->SetInputData(Sphere());
      vtkNew<vtkActor> glossy;
      glossy->SetMapper(mapper);
      glossy->SetPosition(0.6, 0.0, 0.0);
      glossy->GetProperty()->SetSpecular(0.8);
      glossy->GetProperty()->SetSpecularPower(100.0);
      rig.renderer->AddActor(glossy);
      rig.renderer->AutomaticLightCreationOff();
      if (kit)
      {
        vtkNew<vtkLightKit> lights;
        lights->AddLightsToRenderer(rig.renderer);
      }
      else
      {
        vtkNew<vtkLight> light;
        light->SetLightTypeToSceneLight();
        light->SetPosition(1.0, 1.5, 2.0);
        light->SetFocalPoint(0.0, 0.0, 0.0);
        rig.renderer->AddLight(light);
      }
      rig.renderer->GetActiveCamera()->SetParallelProjection(parallel);
      rig.renderer->ResetCamera();
      rig.ExpectLikeNative();
    }
  }
}

// SetSpecularModelToAsVTK follows VTK's choice of path frame by frame: the pass's image is
// VTK's for every light set-up, and its choice is VTK's lighting complexity (1: the headlight).
TEST(PassRobustness, AsVtkFollowsVtksChoiceOfPath)
{
  const auto headlight = []
  {
    auto light = vtkSmartPointer<vtkLight>::New();
    light->SetLightTypeToHeadlight();
    return light;
  };
  const auto sceneLight = [](bool positional)
  {
    auto light = vtkSmartPointer<vtkLight>::New();
    light->SetLightTypeToSceneLight();
    light->SetPosition(1.0, 1.0, 2.0);
    light->SetPositional(positional);
    light->SetConeAngle(90.0);
    return light;
  };
  struct Setup
  {
    const char* name;
    std::vector<vtkSmartPointer<vtkLight>> lights;
    bool switchSecondOff;
    int complexity; // VTK's: 1 the headlight path, 2 directional, 3 positional
  };
  const Setup setups[] = { { "a headlight", { headlight() }, false, 1 },
    { "two headlights", { headlight(), headlight() }, false, 2 },
    { "a headlight and a scene light switched off", { headlight(), sceneLight(false) }, true, 2 },
    { "a scene light", { sceneLight(false) }, false, 2 },
    { "a headlight and a positional light switched off", { headlight(), sceneLight(true) }, true,
      3 } };
  for (const Setup& setup : setups)
  {
    for (const bool parallel : { false, true })
    {
      SCOPED_TRACE(std::string(setup.name) + (parallel ? ", parallel" : ""));
      Rig rig(Sphere());
      rig.pass->SetSpecularModelToAsVTK();
      rig.renderer->AutomaticLightCreationOff();
      for (const auto& light : setup.lights)
      {
        rig.renderer->AddLight(light);
      }
      if (setup.switchSecondOff)
      {
        setup.lights[1]->SwitchOff();
      }
      rig.renderer->GetActiveCamera()->SetParallelProjection(parallel);
      rig.renderer->ResetCamera();
      rig.ExpectLikeNative();
      // The path VTK took for the same lights, which the pass's image above matched.
      EXPECT_EQ(
        vtkOpenGLRenderer::SafeDownCast(rig.renderer)->GetLightingComplexity(), setup.complexity);
    }
  }
}

TEST(PassRobustness, CameraInsideTheMesh)
{
  Rig rig(Sphere());
  rig.renderer->GetActiveCamera()->SetPosition(0.0, 0.0, 0.1);
  rig.renderer->GetActiveCamera()->SetFocalPoint(0.0, 0.0, -1.0);
  rig.renderer->ResetCameraClippingRange();
  rig.window->Render();
  rig.ExpectFiniteOutput();
  EXPECT_GT(rig.pass->GetLastCoveredPixels(), 0); // back faces all round
  // The bounding box reaches behind the eye: its projection is unbounded, so the whole
  // viewport is shaded, and every pixel is covered.
  const int* region = rig.pass->GetLastShadedRegion();
  int size[2];
  rig.renderer->GetTiledSize(&size[0], &size[1]);
  EXPECT_EQ(region[2], size[0]);
  EXPECT_EQ(region[3], size[1]);
  EXPECT_EQ(rig.pass->GetLastCoveredPixels(), static_cast<vtkIdType>(size[0]) * size[1]);
  rig.ExpectLikeNative();
}

TEST(PassRobustness, MultisamplingAndDepthPeeling)
{
  Rig msaa(Sphere());
  msaa.window->SetMultiSamples(4);
  msaa.window->Render();
  msaa.ExpectFiniteOutput();

  // VTK 9.2's dual depth peeling reports GL errors in a multisampled window, without the pass
  // too (PassMultisample.TranslucentAfterOpaqueLikeVtk).
  std::optional<tableshade::test::ScopedVtkOwnGlErrors> vtkOwn;
  if (tableshade::test::TestMultisamples() > 0)
  {
    vtkOwn.emplace("vtkDualDepthPeelingPass");
  }
  Rig peeling(Sphere());
  vtkNew<vtkSphereSource> glassSource;
  glassSource->SetCenter(0.2, 0.0, 0.6);
  glassSource->SetRadius(0.3);
  vtkNew<vtkPolyDataMapper> glassMapper;
  glassMapper->SetInputConnection(glassSource->GetOutputPort());
  vtkNew<vtkActor> glass;
  glass->SetMapper(glassMapper);
  glass->GetProperty()->SetOpacity(0.4);
  peeling.renderer->AddActor(glass);
  peeling.renderer->SetUseDepthPeeling(true);
  peeling.renderer->SetMaximumNumberOfPeels(8);
  peeling.renderer->SetOcclusionRatio(0.0);
  peeling.ExpectLikeNative();
}

TEST(PassRobustness, StencilCapableWindow)
{
  // The window's depth is then a depth-stencil texture, which the G-buffer draws against as it
  // is (only its depth is attached).
  Rig stencil(Sphere());
  stencil.window->SetStencilCapable(1);
  stencil.ExpectLikeNative();
}

} // namespace

#include <vtkRegularPolygonSource.h>
#include <vtkStripper.h>
#include <vtkTriangleFilter.h>

#include <fstream>
#include <unistd.h>

namespace
{
TEST(PassRobustness, PolygonsWithManyVerticesAndTriangleStrips)
{
  vtkNew<vtkRegularPolygonSource> polygon;
  polygon->SetNumberOfSides(500); // one cell, 500 vertices
  polygon->SetNormal(0.3, 0.2, 1.0);
  // The polygon alone, without its outline polyline: every pixel it covers is the polygon's.
  polygon->GeneratePolylineOff();
  polygon->Update();
  // Without point normals the normals come from the fragments' derivatives, which the fan's
  // slivers leave of zero length at 6% of the pixels: those shade as ambient only, not lit.
  Rig many(polygon->GetOutput());
  many.ExpectLikeNative({ 1.0, 0.9 });
  EXPECT_GT(many.pass->GetLastCoveredPixels(), 0);

  vtkNew<vtkSphereSource> sphere;
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkStripper> stripper;
  stripper->SetInputConnection(triangles->GetOutputPort());
  stripper->Update();
  ASSERT_GT(stripper->GetOutput()->GetNumberOfStrips(), 0);
  Rig strips(stripper->GetOutput());
  strips.ExpectLikeNative();
}

TEST(PassRobustness, HundredsOfActorsWithDistinctMaterials)
{
  Rig rig(Sphere(), 160, 120);
  rig.renderer->RemoveAllViewProps();
  std::vector<vtkSmartPointer<vtkActor>> actors;
  for (int i = 0; i < 300; ++i)
  {
    auto actor = vtkSmartPointer<vtkActor>::New();
    vtkNew<vtkPolyDataMapper> mapper;
    vtkNew<vtkSphereSource> source;
    source->SetCenter(i % 20, i / 20, 0.0);
    source->SetRadius(0.45);
    mapper->SetInputConnection(source->GetOutputPort());
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor((i % 7) / 7.0, (i % 11) / 11.0, (i % 13) / 13.0);
    actor->GetProperty()->SetSpecular(0.7);
    actor->GetProperty()->SetSpecularPower(0.4 * i + 0.25); // 300 distinct powers
    rig.renderer->AddActor(actor);
    actors.push_back(actor);
  }
  rig.renderer->ResetCamera();
  rig.ExpectLikeNative();
  // One table row per distinct power that reached a pixel, no more.
  EXPECT_LE(rig.pass->GetFrameBuffer().Table().RowCount(), 300u);
  EXPECT_GT(rig.pass->GetFrameBuffer().Table().RowCount(), 100u);
}

TEST(PassRobustness, MillionsOfCellsInOneActor)
{
  vtkNew<vtkSphereSource> source;
  source->SetThetaResolution(1420);
  source->SetPhiResolution(710); // about 2 million triangles
  source->Update();
  ASSERT_GT(source->GetOutput()->GetNumberOfCells(), 2000000);
  Rig rig(source->GetOutput(), 200, 150);
  rig.ExpectLikeNative();
}

long ResidentMiB()
{
  std::ifstream statm("/proc/self/statm");
  long pages = 0;
  long resident = 0;
  statm >> pages >> resident;
  return resident * sysconf(_SC_PAGESIZE) / (1024 * 1024);
}

// 7680x4320 is 33.2 Mpixel: the CPU frame buffer is 66 bytes a pixel, the read-back buffer 16,
// the composite buffer 4, so the pass needs about 2.9 GB; the whole process must stay under
// 6 GB (the GPU targets live in Mesa's memory here: 40 more bytes a pixel).
TEST(PassRobustness, EightKWindowWithinStatedMemory)
{
  Rig rig(Sphere(), 7680, 4320);
  rig.window->Render();
  rig.ExpectFiniteOutput();
  EXPECT_EQ(rig.pass->GetFrameBuffer().Width(), 7680);
  const long resident = ResidentMiB();
  std::printf("7680x4320: resident %ld MiB, covered %lld pixels\n", resident,
    static_cast<long long>(rig.pass->GetLastCoveredPixels()));
  // Multisampled, the G-buffer's samples take 4 x 28 bytes a pixel more (measured with 4
  // samples: 7,624 MiB).
  EXPECT_LT(resident, (tableshade::test::TestMultisamples() > 0 ? 9 : 6) * 1024);
  EXPECT_GT(rig.pass->GetLastCoveredPixels(), 7680L * 4320L / 10);
}
} // namespace
