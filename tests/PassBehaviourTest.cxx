// SPDX-License-Identifier: BSD-3-Clause
// The pass inside real render windows: agreement with VTK's own shading after resizes, with
// several viewports and layers, in delegate mode; picking; steady-state allocation.
#include "FrameBuffer.h"
#include "WindowImage.h"
#include "vtkTableShadingPass.h"

#include <vtkActor.h>
#include <vtkAssembly.h>
#include <vtkCamera.h>
#include <vtkCellData.h>
#include <vtkCompositeDataDisplayAttributes.h>
#include <vtkCompositePolyDataMapper2.h>
#include <vtkFloatArray.h>
#include <vtkFramebufferPass.h>
#include <vtkHardwareSelector.h>
#include <vtkImageActor.h>
#include <vtkImageData.h>
#include <vtkImageMapper3D.h>
#include <vtkInformation.h>
#include <vtkLight.h>
#include <vtkLookupTable.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPropPicker.h>
#include <vtkProperty.h>
#include <vtkRenderStepsPass.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSMPTools.h>
#include <vtkSelection.h>
#include <vtkSelectionNode.h>
#include <vtkShaderProperty.h>
#include <vtkSkybox.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkTexture.h>
#include <vtkTextureObject.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

namespace
{
using tableshade::test::Agreement;

Agreement Compare(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b,
  const unsigned char background[3])
{
  return tableshade::test::CompareImages(a, b, background);
}

std::vector<unsigned char> Grab(vtkRenderWindow* window)
{
  return tableshade::test::GrabRGB(window);
}

vtkSmartPointer<vtkActor> MakeSphereActor(double x, double r, double g, double b, double power)
{
  vtkNew<vtkSphereSource> source;
  source->SetCenter(x, 0.0, 0.0);
  source->SetThetaResolution(40);
  source->SetPhiResolution(20);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(source->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(r, g, b);
  actor->GetProperty()->SetSpecular(0.6);
  actor->GetProperty()->SetSpecularPower(power);
  return actor;
}

// A sphere of its own, to which a test can add arrays.
vtkSmartPointer<vtkPolyData> SphereData()
{
  vtkNew<vtkSphereSource> source;
  source->SetThetaResolution(40);
  source->SetPhiResolution(20);
  source->Update();
  auto sphere = vtkSmartPointer<vtkPolyData>::New();
  sphere->DeepCopy(source->GetOutput());
  return sphere;
}

// A renderer with two spheres and a headlight, shaded in the model VTK's headlight path uses.
struct Scene
{
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkTableShadingPass> pass;
  vtkSmartPointer<vtkActor> left = MakeSphereActor(-0.6, 0.9, 0.4, 0.3, 20.0);
  vtkSmartPointer<vtkActor> right = MakeSphereActor(0.6, 0.3, 0.6, 0.9, 90.0);
  static constexpr unsigned char Background[3] = { 26, 51, 77 };
  // What the pass shades of what VTK's own frame covers (tableshade::test::ShadedWhatVtkCovered),
  // and whether the window's depth after VTK's frame shows this scene's surfaces (a layer
  // above that clears the depth hides them).
  tableshade::test::ExpectedShading expected;
  bool inWindowDepth = true;

  Scene()
  {
    this->renderer->AddActor(this->left);
    this->renderer->AddActor(this->right);
    this->renderer->SetBackground(26 / 255.0, 51 / 255.0, 77 / 255.0);
    this->pass->SetLocalViewer(false);
    this->pass->SetSpecularModelToHalfway();
    this->renderer->SetPass(this->pass);
  }
};

struct Window
{
  vtkNew<vtkRenderWindow> window;
  explicit Window(int width, int height)
  {
    this->window->SetOffScreenRendering(1);
    this->window->SetMultiSamples(tableshade::test::TestMultisamples());
    this->window->SetSize(width, height);
  }
};

// With TABLESHADE_TEST_IMAGES set, the images compared are written there for a look.
void Keep(vtkRenderWindow* window, const std::string& name)
{
  const char* directory = std::getenv("TABLESHADE_TEST_IMAGES");
  if (directory == nullptr)
  {
    return;
  }
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOff();
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(grab->GetOutputPort());
  const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  writer->SetFileName((std::string(directory) + "/" + test + "-" + name + ".png").c_str());
  writer->Write();
}

// After VTK's own frame of the scene: the pass's frame before it shaded what VTK covers.
void ExpectShadedWhatVtkCovered(Scene& scene)
{
  EXPECT_TRUE(tableshade::test::ShadedWhatVtkCovered(
    scene.pass, tableshade::test::CoveredPixels(scene.renderer), scene.expected));
}

// Where VTK's own frame of the same scene is not at hand to count: the pass shaded at least
// `least` pixels, all lit.
void ExpectShadedAtLeast(Scene& scene, vtkIdType least)
{
  EXPECT_GE(scene.pass->GetLastCoveredPixels(), least);
  EXPECT_EQ(scene.pass->GetLastLitPixels(), scene.pass->GetLastCoveredPixels());
}

// Renders with the passes set, then without, and compares.
Agreement AgainstNative(vtkRenderWindow* window, const std::vector<Scene*>& scenes)
{
  window->Render();
  const std::vector<unsigned char> shaded = Grab(window);
  Keep(window, "pass");
  for (Scene* scene : scenes)
  {
    scene->renderer->SetPass(nullptr);
  }
  window->Render();
  const std::vector<unsigned char> native = Grab(window);
  Keep(window, "native");
  for (Scene* scene : scenes)
  {
    if (scene->inWindowDepth)
    {
      ExpectShadedWhatVtkCovered(*scene);
    }
    scene->renderer->SetPass(scene->pass);
  }
  return Compare(shaded, native, Scene::Background);
}

// The scene alone in a new window of that size, against VTK's own shading of it.
Agreement AgainstNativeIn(Scene& scene, int width, int height)
{
  Window w(width, height);
  w.window->AddRenderer(scene.renderer);
  scene.renderer->ResetCamera();
  return AgainstNative(w.window, { &scene });
}

void ExpectWithinSpec(const Agreement& agreement)
{
  EXPECT_TRUE(tableshade::test::WithinSpec(agreement, 100));
}

TEST(PassBehaviour, ImageActorsInTheOpaqueStepStayAsVtkDrawsThem)
{
  // vtkImageActor draws a textured quad through a polydata mapper, without lighting: it
  // travels as an unlit surface and keeps VTK's color.
  Scene scene;
  vtkNew<vtkImageData> image;
  image->SetDimensions(32, 24, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* texels = static_cast<unsigned char*>(image->GetScalarPointer());
  for (int i = 0; i < 32 * 24; ++i)
  {
    texels[3 * i] = static_cast<unsigned char>(8 * (i % 32));
    texels[3 * i + 1] = static_cast<unsigned char>(10 * (i / 32));
    texels[3 * i + 2] = 200;
  }
  vtkNew<vtkImageActor> slice;
  slice->GetMapper()->SetInputData(image);
  slice->SetPosition(-1.2, -0.9, -1.5);
  slice->SetScale(0.06);
  slice->InterpolateOff();
  scene.renderer->AddActor(slice);
  ExpectWithinSpec(AgainstNativeIn(scene, 200, 120));
  EXPECT_GT(scene.pass->GetLastCoveredPixels(), 0);
}

TEST(PassBehaviour, CompositeBlocksKeepTheirColorsAndOpacities)
{
  // ParaView draws through composite mappers, which set each block's color and opacity
  // between draws of one shader; a block at opacity 0 stays out of the opaque step.
  Scene scene;
  scene.renderer->RemoveAllViewProps();
  vtkNew<vtkMultiBlockDataSet> blocks;
  for (int i = 0; i < 3; ++i)
  {
    vtkNew<vtkSphereSource> source;
    source->SetCenter(-0.8 + 0.8 * i, 0.1 * i, 0.0);
    source->SetRadius(0.45);
    source->SetThetaResolution(32);
    source->SetPhiResolution(16);
    source->Update();
    blocks->SetBlock(i, source->GetOutput());
  }
  vtkNew<vtkCompositePolyDataMapper2> mapper;
  mapper->SetInputDataObject(blocks);
  vtkNew<vtkCompositeDataDisplayAttributes> attributes;
  mapper->SetCompositeDataDisplayAttributes(attributes);
  const double red[3] = { 0.9, 0.2, 0.1 };
  const double green[3] = { 0.2, 0.8, 0.3 };
  mapper->SetBlockColor(1, red); // flat indices: 0 is the multiblock itself
  mapper->SetBlockColor(2, green);
  mapper->SetBlockOpacity(3, 0.0);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetSpecular(0.5);
  actor->GetProperty()->SetSpecularPower(40.0);
  scene.renderer->AddActor(actor);
  Window w(200, 120);
  w.window->AddRenderer(scene.renderer);
  scene.renderer->ResetCamera();
  ExpectWithinSpec(AgainstNative(w.window, { &scene }));
  const std::vector<unsigned char> image = Grab(w.window);
  long reddish = 0;
  long greenish = 0;
  for (std::size_t i = 0; i + 2 < image.size(); i += 3)
  {
    reddish += image[i] > 2 * image[i + 1] + 20 ? 1 : 0;
    greenish += image[i + 1] > 2 * image[i] + 20 ? 1 : 0;
  }
  EXPECT_GT(reddish, 200);
  EXPECT_GT(greenish, 200);
}

TEST(PassBehaviour, AnActorForcedOpaqueAtZeroOpacityStaysInvisible)
{
  // VTK's alpha test hides it. The pass drops that test for opaque props and keeps it while an
  // actor is forced opaque: the shader built for the opaque sphere of the first frame must not
  // be used once it is forced opaque at opacity 0.
  Scene scene;
  scene.left->SetPosition(0.6, 0.0, 0.5); // in front of the right sphere
  Window w(200, 120);
  w.window->AddRenderer(scene.renderer);
  scene.renderer->ResetCamera();
  w.window->Render();
  scene.left->GetProperty()->SetOpacity(0.0);
  scene.left->ForceOpaqueOn();
  ExpectWithinSpec(AgainstNative(w.window, { &scene }));
}

TEST(PassBehaviour, ScalarColorsWithTransparentValuesStayAsVtkDrawsThem)
{
  // Scalar colors carry an alpha of their own. Where VTK leaves such fragments out (or draws
  // them translucent) the pass must too: a lookup table whose NaN color is transparent, one
  // whose above-range color is, and one whose upper half is; mapped per vertex and through
  // VTK's color texture.
  enum Transparent
  {
    NanColor,
    AboveRange,
    UpperHalf
  };
  for (const Transparent transparent : { NanColor, AboveRange, UpperHalf })
  {
    for (const bool colorTexture : { false, true })
    {
      Scene scene;
      vtkSmartPointer<vtkPolyData> sphere = SphereData();
      vtkNew<vtkFloatArray> values;
      values->SetName("values");
      for (vtkIdType i = 0; i < sphere->GetNumberOfPoints(); ++i)
      {
        const float y = static_cast<float>(sphere->GetPoint(i)[1]);
        const bool high = y > 0.2F;
        values->InsertNextValue(
          transparent == NanColor && high ? std::nanf("") : (high ? 2.0F * y : y));
      }
      sphere->GetPointData()->SetScalars(values);
      vtkNew<vtkLookupTable> table;
      table->SetRange(-0.5, 0.5);
      table->SetNanColor(1.0, 0.0, 0.0, transparent == NanColor ? 0.0 : 1.0);
      table->SetAboveRangeColor(1.0, 0.0, 1.0, transparent == AboveRange ? 0.0 : 1.0);
      table->SetUseAboveRangeColor(transparent == AboveRange);
      table->SetAlphaRange(1.0, transparent == UpperHalf ? 0.0 : 1.0);
      table->Build();
      auto* mapper = vtkPolyDataMapper::SafeDownCast(scene.left->GetMapper());
      mapper->SetInputData(sphere);
      mapper->SetLookupTable(table);
      mapper->SetScalarRange(-0.5, 0.5);
      mapper->UseLookupTableScalarRangeOn();
      mapper->ScalarVisibilityOn();
      mapper->SetInterpolateScalarsBeforeMapping(colorTexture);
      SCOPED_TRACE(std::to_string(transparent) + (colorTexture ? ", color texture" : ""));
      ExpectWithinSpec(AgainstNativeIn(scene, 200, 120));
    }
  }
}

TEST(PassBehaviour, AnAssemblyPartForcedOpaqueLaterStaysAsVtkDrawsIt)
{
  // A part of an assembly is not among the renderer's props, and VTK does not rebuild its
  // shader when it is forced opaque or its colors turn transparent: half its cells must then
  // vanish as VTK's alpha test makes them.
  Scene scene;
  scene.renderer->RemoveActor(scene.left);
  vtkSmartPointer<vtkPolyData> sphere = SphereData();
  vtkNew<vtkUnsignedCharArray> rgba;
  rgba->SetNumberOfComponents(4);
  rgba->SetNumberOfTuples(sphere->GetNumberOfCells());
  for (vtkIdType c = 0; c < sphere->GetNumberOfCells(); ++c)
  {
    rgba->SetTuple4(c, 200, 120, 60, 255);
  }
  sphere->GetCellData()->SetScalars(rgba);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(sphere);
  mapper->SetColorModeToDirectScalars();
  vtkNew<vtkActor> part;
  part->SetMapper(mapper);
  part->SetPosition(0.0, 0.0, 0.6);
  vtkNew<vtkAssembly> assembly;
  assembly->AddPart(part);
  scene.renderer->AddActor(assembly);
  Window w(200, 120);
  w.window->AddRenderer(scene.renderer);
  scene.renderer->ResetCamera();
  w.window->Render();
  for (vtkIdType c = 0; c < sphere->GetNumberOfCells(); c += 2)
  {
    rgba->SetTuple4(c, 200, 120, 60, 0);
  }
  rgba->Modified();
  part->ForceOpaqueOn();
  ExpectWithinSpec(AgainstNative(w.window, { &scene }));
}

TEST(PassBehaviour, ShaderReplacementsOfTheApplicationKeepTheirEffect)
{
  // Code added through an actor's shader property may change colors and alpha in any form,
  // and declare VTK's uniforms in the vertex stage itself: the pass's rewrites stand aside.
  Scene scene;
  vtkShaderProperty* colors = scene.left->GetShaderProperty();
  colors->AddFragmentShaderReplacement("//VTK::Color::Impl", true,
    "//VTK::Color::Impl\n  diffuseColor += vec3(0.0, 0.4, 0.0);\n  ambientColor.b = 0.3;\n", false);
  colors->AddVertexShaderReplacement("//VTK::Color::Dec", true,
    "//VTK::Color::Dec\nuniform vec3 diffuseColorUniform;\nout vec3 appTint;\n", false);
  colors->AddVertexShaderReplacement(
    "//VTK::Color::Impl", true, "//VTK::Color::Impl\n  appTint = diffuseColorUniform;\n", false);
  colors->AddFragmentShaderReplacement(
    "//VTK::Color::Dec", true, "//VTK::Color::Dec\nin vec3 appTint;\n", false);
  scene.right->GetShaderProperty()->AddFragmentShaderReplacement("//VTK::Color::Impl", true,
    "//VTK::Color::Impl\n  if (vertexVC.y > 0.0) opacity=0.0;\n", false);
  ExpectWithinSpec(AgainstNativeIn(scene, 200, 120));
}

TEST(PassBehaviour, PhysicallyBasedActorsKeepVtksShading)
{
  // VTK's PBR interpolation is not Phong: such an actor keeps VTK's own color beside the
  // table-shaded one.
  Scene scene;
  scene.left->GetProperty()->SetInterpolationToPBR();
  scene.left->GetProperty()->SetMetallic(0.3);
  scene.left->GetProperty()->SetRoughness(0.4);
  // The spheres are the same size: half the covered pixels are lit, the PBR sphere's are not.
  scene.expected.lit = 0.45;
  ExpectWithinSpec(AgainstNativeIn(scene, 200, 120));
  EXPECT_LT(scene.pass->GetLastLitPixels(), 0.55 * scene.pass->GetLastCoveredPixels());
  EXPECT_GT(scene.pass->GetLastCoveredPixels(), 0);
}

TEST(PassBehaviour, AgreesWithNativeShadingAfterResizes)
{
  Scene scene;
  Window w(160, 100);
  w.window->AddRenderer(scene.renderer);
  scene.renderer->ResetCamera();
  ExpectWithinSpec(AgainstNative(w.window, { &scene }));
  w.window->SetSize(211, 137);
  ExpectWithinSpec(AgainstNative(w.window, { &scene }));
  EXPECT_EQ(scene.pass->GetFrameBuffer().Width(), 211);
  EXPECT_EQ(scene.pass->GetFrameBuffer().Height(), 137);
}

TEST(PassBehaviour, AgreesWithNativeShadingOnScreen)
{
  Scene scene;
  Window w(160, 100);
  w.window->SetOffScreenRendering(0);
  w.window->AddRenderer(scene.renderer);
  scene.renderer->ResetCamera();
  ExpectWithinSpec(AgainstNative(w.window, { &scene }));
}

TEST(PassBehaviour, SteadyStateFramesAllocateNothingAndBuildNoRow)
{
  Scene scene;
  Window w(120, 90);
  w.window->AddRenderer(scene.renderer);
  scene.renderer->ResetCamera();
  w.window->Render();
  const auto allocations = scene.pass->GetFrameBuffer().AllocationCount();
  const auto rows = scene.pass->GetFrameBuffer().Table().RowCount();
  EXPECT_EQ(rows, 2u); // two materials, two exponents
  for (int frame = 0; frame < 5; ++frame)
  {
    w.window->Render();
  }
  EXPECT_EQ(scene.pass->GetFrameBuffer().AllocationCount(), allocations);
  EXPECT_EQ(scene.pass->GetFrameBuffer().Table().RowCount(), rows);
  w.window->SetSize(100, 80);
  w.window->Render();
  w.window->Render();
  EXPECT_EQ(scene.pass->GetFrameBuffer().AllocationCount(), allocations + 1);
}

TEST(PassBehaviour, SeveralViewportsInOneWindow)
{
  Scene a;
  Scene b;
  a.renderer->SetViewport(0.0, 0.0, 0.5, 1.0);
  b.renderer->SetViewport(0.5, 0.0, 1.0, 1.0);
  b.pass->SetLocalViewer(false);
  Window w(240, 100);
  w.window->AddRenderer(a.renderer);
  w.window->AddRenderer(b.renderer);
  a.renderer->ResetCamera();
  b.renderer->ResetCamera();
  b.renderer->GetActiveCamera()->Azimuth(60.0);
  ExpectWithinSpec(AgainstNative(w.window, { &a, &b }));
}

// Two scenes in a window of two layers, `above` over `below`, each through its pass.
struct TwoLayers
{
  Scene below;
  Scene above;
  Window w{ 160, 100 };
  TwoLayers()
  {
    this->above.renderer->SetLayer(1);
    this->above.renderer->SetBackground(0, 0, 0);
    this->w.window->SetNumberOfLayers(2);
    this->w.window->AddRenderer(this->below.renderer);
    this->w.window->AddRenderer(this->above.renderer);
  }
  // Both against VTK's own frame; then what each pass shaded against VTK's frame of its layer
  // alone.
  Agreement BothAgainstNative()
  {
    this->below.inWindowDepth = false;
    this->above.inWindowDepth = false;
    const Agreement agreement = AgainstNative(this->w.window, { &this->below, &this->above });
    for (Scene* alone : { &this->below, &this->above })
    {
      Scene* other = alone == &this->below ? &this->above : &this->below;
      this->w.window->RemoveRenderer(other->renderer);
      alone->renderer->SetPass(nullptr);
      this->w.window->Render();
      ExpectShadedWhatVtkCovered(*alone);
      alone->renderer->SetPass(alone->pass);
      this->w.window->AddRenderer(other->renderer);
    }
    return agreement;
  }
};

TEST(PassBehaviour, LayeredRenderersKeepTheLayerBelow)
{
  TwoLayers layers;
  layers.above.renderer->RemoveActor(layers.above.left);
  layers.below.renderer->ResetCamera();
  layers.above.renderer->ResetCamera();
  layers.above.renderer->GetActiveCamera()->Zoom(0.5);
  ExpectWithinSpec(layers.BothAgainstNative());
}

TEST(PassBehaviour, APreservedDepthBufferHidesWhatTheLayerBelowCovers)
{
  // A layer that keeps the depth of the one below (PreserveDepthBufferOn) draws its surfaces
  // against that depth, as VTK does: the sphere of the layer above passes behind the sphere
  // below, half hidden, not drawn over it.
  TwoLayers layers;
  layers.below.renderer->RemoveActor(layers.below.left);
  layers.above.renderer->RemoveActor(layers.above.right);
  layers.above.left->SetPosition(0.9, 0.2, -0.6);
  layers.above.renderer->PreserveDepthBufferOn();
  layers.below.renderer->ResetCamera();
  layers.below.renderer->GetActiveCamera()->Zoom(0.8);
  layers.above.renderer->SetActiveCamera(layers.below.renderer->GetActiveCamera());
  // The upper layer alone keeps the depth the layer below left (it preserves it): of what that
  // depth holds, the upper sphere's visible part is 18%.
  layers.above.expected.covered = 0.15;
  ExpectWithinSpec(layers.BothAgainstNative());
  EXPECT_GT(layers.above.pass->GetLastCoveredPixels(), 200);
}

TEST(PassBehaviour, GradientBackgroundStaysExactlyAsVtkDrawsIt)
{
  // The composite writes the whole covered rectangle: around the surfaces, the window's own
  // pixels must come back unchanged, here a gradient no single clear color could stand for.
  Scene scene;
  scene.renderer->GradientBackgroundOn();
  scene.renderer->SetBackground2(0.9, 0.6, 0.1);
  Window w(160, 100);
  w.window->AddRenderer(scene.renderer);
  scene.renderer->ResetCamera();
  w.window->Render();
  const std::vector<unsigned char> shaded = Grab(w.window);
  const int* region = scene.pass->GetLastShadedRegion();
  ASSERT_GT(region[2] * region[3], 160 * 100 / 4);
  scene.renderer->SetPass(nullptr);
  w.window->Render();
  const std::vector<unsigned char> native = Grab(w.window);
  ExpectShadedWhatVtkCovered(scene);
  std::vector<float> depth(160 * 100);
  w.window->GetZbufferData(0, 0, 159, 99, depth.data());
  long background = 0;
  for (std::size_t i = 0; i < depth.size(); ++i)
  {
    if (depth[i] == 1.0f)
    {
      ++background;
      for (int c = 0; c < 3; ++c)
      {
        ASSERT_EQ(shaded[3 * i + c], native[3 * i + c]) << "pixel " << i;
      }
    }
  }
  EXPECT_GT(background, 4000);
  ExpectWithinSpec(Compare(shaded, native, nullptr));
}

// The scene in `window` with its pass, then with VTK's own shading, as RGB or RGBA bytes, and
// the pass's shaded region; the pass's frame is drawn again last, so that the window's depth
// afterwards is the pass's.
struct PassAndNative
{
  std::vector<unsigned char> shaded;
  std::vector<unsigned char> native;
  int region[4] = { 0, 0, 0, 0 };
};
PassAndNative RenderPassAndNative(Scene& scene, vtkRenderWindow* window, bool alpha)
{
  const auto grab = alpha ? &tableshade::test::GrabRGBA : &tableshade::test::GrabRGB;
  PassAndNative images;
  window->Render();
  images.shaded = grab(window);
  std::copy_n(scene.pass->GetLastShadedRegion(), 4, images.region);
  scene.renderer->SetPass(nullptr);
  window->Render();
  images.native = grab(window);
  ExpectShadedWhatVtkCovered(scene);
  scene.renderer->SetPass(scene.pass);
  window->Render();
  return images;
}

// Every pixel no surface covers (depth 1, read while the pass's frame is the last) is the same
// in both RGB(A) images, `channels` a pixel; returns how many there are inside `region`.
long ExpectSameWhereUncovered(vtkRenderWindow* window, const std::vector<unsigned char>& shaded,
  const std::vector<unsigned char>& native, int channels, const int region[4])
{
  const int* size = window->GetSize();
  std::vector<float> depth(static_cast<std::size_t>(size[0]) * size[1]);
  window->GetZbufferData(0, 0, size[0] - 1, size[1] - 1, depth.data());
  // Multisampled, a pixel whose resolved depth is 1 may still hold a surface in its other
  // samples, whose color may differ by 1/255 from VTK's: only pixels whose neighbours are
  // uncovered too count there.
  const int reach = tableshade::test::TestMultisamples() > 0 ? 1 : 0;
  const auto uncovered = [&](int x, int y)
  {
    for (int v = std::max(y - reach, 0); v <= std::min(y + reach, size[1] - 1); ++v)
    {
      for (int u = std::max(x - reach, 0); u <= std::min(x + reach, size[0] - 1); ++u)
      {
        if (depth[static_cast<std::size_t>(v) * size[0] + u] != 1.0f)
        {
          return false;
        }
      }
    }
    return true;
  };
  long inside = 0;
  for (std::size_t i = 0; i < depth.size(); ++i)
  {
    const int x = static_cast<int>(i % size[0]);
    const int y = static_cast<int>(i / size[0]);
    if (!uncovered(x, y))
    {
      continue;
    }
    inside +=
      x >= region[0] && x < region[0] + region[2] && y >= region[1] && y < region[1] + region[3]
      ? 1
      : 0;
    for (int c = 0; c < channels; ++c)
    {
      EXPECT_EQ(shaded[channels * i + c], native[channels * i + c])
        << "pixel " << x << "," << y << " channel " << c;
      if (shaded[channels * i + c] != native[channels * i + c])
      {
        return inside;
      }
    }
  }
  return inside;
}

// An 8 x 8 texture of varied colors, for backgrounds no single color stands for.
vtkSmartPointer<vtkTexture> CheckerTexture()
{
  vtkNew<vtkImageData> checker;
  checker->SetDimensions(8, 8, 1);
  checker->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  for (int y = 0; y < 8; ++y)
  {
    for (int x = 0; x < 8; ++x)
    {
      auto* texel = static_cast<unsigned char*>(checker->GetScalarPointer(x, y, 0));
      texel[0] = static_cast<unsigned char>(32 * x);
      texel[1] = static_cast<unsigned char>(32 * y);
      texel[2] = (x + y) % 2 == 0 ? 200 : 40;
    }
  }
  auto texture = vtkSmartPointer<vtkTexture>::New();
  texture->SetInputData(checker);
  return texture;
}

TEST(PassBehaviour, UncoveredPixelsAmongTheSurfacesKeepTheClearColorExactly)
{
  // Between and around the two spheres, inside the rectangle the composite writes, the window
  // must hold its clear color bit for bit, alpha too: colors that are no multiples of 1/255,
  // a translucent background alpha, and framings where the rectangle reaches the viewport's
  // corner, spans its width, and fills it.
  for (const double zoom : { 1.0, 1.3, 1.9, 4.0 })
  {
    Scene scene;
    scene.renderer->SetBackground(0.3, 0.55, 0.8);
    scene.renderer->SetBackgroundAlpha(0.5);
    Window w(160, 100);
    w.window->SetAlphaBitPlanes(1);
    w.window->AddRenderer(scene.renderer);
    scene.renderer->ResetCamera();
    vtkCamera* camera = scene.renderer->GetActiveCamera();
    if (zoom == 1.3)
    {
      // The left sphere cut by the viewport's left and bottom edges.
      double position[3];
      double focalPoint[3];
      camera->GetPosition(position);
      camera->GetFocalPoint(focalPoint);
      for (double* point : { position, focalPoint })
      {
        point[0] += 0.9;
        point[1] += 0.5;
      }
      camera->SetPosition(position);
      camera->SetFocalPoint(focalPoint);
    }
    camera->Zoom(zoom);
    scene.renderer->ResetCameraClippingRange();
    const PassAndNative images = RenderPassAndNative(scene, w.window, true);
    const int* region = images.region;
    SCOPED_TRACE("zoom " + std::to_string(zoom) + ", shaded region " + std::to_string(region[0]) +
      "," + std::to_string(region[1]) + " " + std::to_string(region[2]) + "x" +
      std::to_string(region[3]));
    EXPECT_GT(ExpectSameWhereUncovered(w.window, images.shaded, images.native, 4, region), 200);
    if (zoom == 4.0)
    {
      EXPECT_EQ(region[2] * region[3], 160 * 100);
    }
    if (zoom == 1.3)
    {
      EXPECT_EQ(region[0], 0);
      EXPECT_EQ(region[1], 0);
    }
  }
}

TEST(PassBehaviour, ASkyboxStaysBehindTheSurfacesAsVtkDrawsIt)
{
  // vtkSkybox draws through an actor and mapper of its own, out of the render pass's reach: the
  // pass draws it into the window as VTK does, behind the G-buffer's surfaces.
  Scene scene;
  vtkSmartPointer<vtkTexture> texture = CheckerTexture();
  vtkNew<vtkSkybox> sky;
  sky->SetProjectionToSphere();
  sky->SetTexture(texture);
  scene.renderer->AddActor(sky);
  Window w(160, 100);
  w.window->AddRenderer(scene.renderer);
  scene.renderer->ResetCamera();
  const PassAndNative images = RenderPassAndNative(scene, w.window, false);
  // The whole window, the sky included, within SPEC's tolerance of VTK's image.
  ExpectWithinSpec(Compare(images.shaded, images.native, nullptr));
  EXPECT_GT(scene.pass->GetLastCoveredPixels(), 1000);
  EXPECT_EQ(scene.pass->GetNumberOfRenderedProps(), 3); // the skybox and the two spheres
}

TEST(PassBehaviour, AFloorSkyboxHidesWhatLiesBelowItAsVtkDrawsIt)
{
  // A floor through the spheres' centres, seen from above: the floor's depth hides their lower
  // halves. Whether the G-buffer shares the window's depth (its own steps in the whole window)
  // or has its own (a delegate; a viewport smaller than the window).
  enum Setting
  {
    SharedDepth,
    Delegate,
    SmallerViewport
  };
  for (const Setting setting : { SharedDepth, Delegate, SmallerViewport })
  {
    Scene scene;
    vtkNew<vtkRenderStepsPass> steps;
    if (setting == Delegate)
    {
      scene.pass->SetDelegatePass(steps);
    }
    vtkNew<vtkSkybox> sky;
    sky->SetProjection(vtkSkybox::Floor);
    sky->SetFloorPlane(0.0, 1.0, 0.0, 0.0);
    sky->SetTexture(CheckerTexture());
    scene.renderer->AddActor(sky);
    if (setting == SmallerViewport)
    {
      scene.renderer->SetViewport(0.5, 0.0, 1.0, 1.0);
    }
    Window w(setting == SmallerViewport ? 320 : 160, 100);
    w.window->AddRenderer(scene.renderer);
    scene.renderer->ResetCamera();
    scene.renderer->GetActiveCamera()->Elevation(25.0);
    scene.renderer->ResetCameraClippingRange();
    // VTK's depth holds the floor too, which covers the whole viewport: the spheres above it
    // are 14-19% of that.
    scene.expected.covered = 0.1;
    const PassAndNative images = RenderPassAndNative(scene, w.window, false);
    SCOPED_TRACE("setting " + std::to_string(setting));
    ExpectWithinSpec(Compare(images.shaded, images.native, nullptr));
  }
}

TEST(PassBehaviour, WithoutEraseThePreviousFrameStaysAroundTheSurfaces)
{
  // A renderer that does not erase draws over its previous frame: where the right sphere was and
  // no longer is, inside the rectangle the composite writes, that frame's pixels must stay.
  const auto twoFrames = [](bool withPass)
  {
    Scene scene;
    if (!withPass)
    {
      scene.renderer->SetPass(nullptr);
    }
    Window w(160, 100);
    w.window->AddRenderer(scene.renderer);
    scene.renderer->ResetCamera();
    w.window->Render();
    scene.renderer->EraseOff();
    scene.right->SetPosition(0.35, 0.0, 0.0);
    w.window->Render();
    if (withPass)
    {
      ExpectShadedAtLeast(scene, 1000);
    }
    return Grab(w.window);
  };
  const std::vector<unsigned char> shaded = twoFrames(true);
  const std::vector<unsigned char> native = twoFrames(false);
  ExpectWithinSpec(Compare(shaded, native, nullptr));
}

TEST(PassBehaviour, TexturedBackgroundStaysExactlyAsVtkDrawsIt)
{
  // As with the gradient: no single color stands for a textured background.
  Scene scene;
  vtkSmartPointer<vtkTexture> texture = CheckerTexture();
  scene.renderer->TexturedBackgroundOn();
  scene.renderer->SetBackgroundTexture(texture);
  Window w(160, 100);
  w.window->AddRenderer(scene.renderer);
  scene.renderer->ResetCamera();
  const PassAndNative images = RenderPassAndNative(scene, w.window, false);
  EXPECT_GT(
    ExpectSameWhereUncovered(w.window, images.shaded, images.native, 3, images.region), 1000);
  ExpectWithinSpec(Compare(images.shaded, images.native, nullptr));
}

TEST(PassBehaviour, StereoEyesAsVtksOwnRenderStepsDrawThem)
{
  // VTK 9.2 separates the eyes in vtkOpenGLCamera::Render, which only its pass-less path runs:
  // under any render pass (vtkRenderStepsPass included) both eyes are drawn from the camera's
  // centre. The pass draws them as VTK's own render steps do, whichever eye or eyes a stereo
  // type draws.
  for (const int type : { VTK_STEREO_LEFT, VTK_STEREO_RIGHT, VTK_STEREO_ANAGLYPH })
  {
    std::vector<unsigned char> images[2];
    for (const bool withPass : { true, false })
    {
      Scene scene;
      vtkNew<vtkRenderStepsPass> steps;
      if (!withPass)
      {
        scene.renderer->SetPass(steps);
      }
      Window w(200, 100);
      w.window->AddRenderer(scene.renderer);
      w.window->SetStereoType(type);
      w.window->StereoRenderOn();
      scene.renderer->ResetCamera();
      w.window->Render();
      if (withPass)
      {
        ExpectShadedAtLeast(scene, 1000);
      }
      images[withPass ? 0 : 1] = Grab(w.window);
    }
    SCOPED_TRACE("stereo type " + std::to_string(type));
    ExpectWithinSpec(Compare(images[0], images[1], Scene::Background));
  }
}

TEST(PassBehaviour, FollowsTheDepthFormatOfTheFramebufferItDrawsInto)
{
  // First frames into the window (32-bit depth here), then inside a vtkFramebufferPass whose
  // RGBA8 target has 24-bit depth: the G-buffer's depth must change format with it, or the
  // copy into the target fails and the surfaces are lost.
  Scene scene;
  Window w(160, 100);
  w.window->AddRenderer(scene.renderer);
  scene.renderer->ResetCamera();
  w.window->Render();
  vtkNew<vtkFramebufferPass> framebuffer;
  framebuffer->SetDepthFormat(vtkTextureObject::Fixed24);
  framebuffer->SetDelegatePass(scene.pass);
  scene.renderer->SetPass(framebuffer);
  w.window->Render();
  const std::vector<unsigned char> shaded = Grab(w.window);
  // VTK's own steps in the same framebuffer pass (single-sampled, whatever the window's).
  vtkNew<vtkRenderStepsPass> steps;
  framebuffer->SetDelegatePass(steps);
  w.window->Render();
  const std::vector<unsigned char> native = Grab(w.window);
  if (tableshade::test::TestMultisamples() > 0)
  {
    // The framebuffer pass's copy into a multisampled window moves the window's depth at the
    // edges by a few pixels (2173 against the pass's 2168 here): no count to compare with.
    ExpectShadedAtLeast(scene, 2000);
  }
  else
  {
    ExpectShadedWhatVtkCovered(scene);
  }
  ExpectWithinSpec(Compare(shaded, native, Scene::Background));
  framebuffer->ReleaseGraphicsResources(w.window);
}

TEST(PassBehaviour, InsideAFramebufferPassWithAViewportOffTheOrigin)
{
  // vtkFramebufferPass renders its delegate into a framebuffer holding the viewport alone, from
  // its origin: the pass must composite there, not at the viewport's place in the window. The
  // reference is VTK's own shading through the same kind of enclosing pass.
  Scene scene;
  Window w(200, 100);
  scene.renderer->SetViewport(0.5, 0.0, 1.0, 1.0);
  w.window->AddRenderer(scene.renderer);
  scene.renderer->ResetCamera();
  vtkNew<vtkFramebufferPass> withTable;
  withTable->SetDelegatePass(scene.pass);
  scene.renderer->SetPass(withTable);
  w.window->Render();
  const std::vector<unsigned char> shaded = Grab(w.window);
  vtkNew<vtkRenderStepsPass> steps;
  vtkNew<vtkFramebufferPass> withVtk;
  withVtk->SetDelegatePass(steps);
  scene.renderer->SetPass(withVtk);
  w.window->Render();
  const std::vector<unsigned char> native = Grab(w.window);
  // vtkFramebufferPass copies color only: the window's depth does not show the surfaces.
  ExpectShadedAtLeast(scene, 1000);
  ExpectWithinSpec(Compare(shaded, native, Scene::Background));
  withTable->ReleaseGraphicsResources(w.window);
  withVtk->ReleaseGraphicsResources(w.window);
}

TEST(PassBehaviour, DelegateModeShadesWhatTheDelegateDraws)
{
  Scene scene;
  vtkNew<vtkRenderStepsPass> steps;
  scene.pass->SetDelegatePass(steps);
  ExpectWithinSpec(AgainstNativeIn(scene, 160, 100));
}

TEST(PassBehaviour, PickingStillWorks)
{
  Scene scene;
  Window w(160, 100);
  w.window->AddRenderer(scene.renderer);
  scene.renderer->ResetCamera();
  w.window->Render();
  int* size = w.window->GetSize();
  // The right sphere sits right of the centre, the left one left of it.
  vtkNew<vtkPropPicker> picker;
  ASSERT_TRUE(picker->Pick(size[0] * 0.75, size[1] * 0.5, 0.0, scene.renderer));
  EXPECT_EQ(picker->GetActor(), scene.right.Get());
  ASSERT_TRUE(picker->Pick(size[0] * 0.25, size[1] * 0.5, 0.0, scene.renderer));
  EXPECT_EQ(picker->GetActor(), scene.left.Get());

  vtkNew<vtkHardwareSelector> selector;
  selector->SetRenderer(scene.renderer);
  selector->SetArea(size[0] / 2 + 10, 0, size[0] - 1, size[1] - 1);
  selector->SetFieldAssociation(vtkDataObject::FIELD_ASSOCIATION_CELLS);
  vtkSmartPointer<vtkSelection> selection;
  selection.TakeReference(selector->Select());
  ASSERT_EQ(selection->GetNumberOfNodes(), 1u);
  EXPECT_EQ(selection->GetNode(0)->GetProperties()->Get(vtkSelectionNode::PROP()),
    static_cast<vtkObjectBase*>(scene.right.Get()));
  // And the pass shades again afterwards.
  ExpectWithinSpec(AgainstNative(w.window, { &scene }));
}

TEST(PassBehaviour, RendersAgainAfterReleasingGraphicsResources)
{
  Scene scene;
  Window w(120, 90);
  w.window->AddRenderer(scene.renderer);
  scene.renderer->ResetCamera();
  w.window->Render();
  scene.pass->ReleaseGraphicsResources(w.window);
  ExpectWithinSpec(AgainstNative(w.window, { &scene }));
}

} // namespace

#include "AllocationCounter.h"

namespace
{
// With STDThread on several threads (as many as the CPU has, up to 4) the pass's own threads
// shade each band of the read-back as it arrives. The frames turn the camera, so that rows
// still holding the previous frame's words would shade wrongly: every frame must equal the one
// shaded after the whole read-back.
TEST(PassBehaviour, ThreadsShadingDuringTheReadBackGiveTheSerialImage)
{
  Scene scene;
  Window w(1280, 960);
  w.window->AddRenderer(scene.renderer);
  scene.renderer->ResetCamera();
  vtkCamera* camera = scene.renderer->GetActiveCamera();
  vtkNew<vtkCamera> start;
  start->DeepCopy(camera);
  const auto frames = [&]
  {
    camera->DeepCopy(start);
    std::vector<std::vector<unsigned char>> images;
    for (int i = 0; i < 12; ++i)
    {
      camera->Azimuth(i % 2 == 0 ? 35.0 : -20.0);
      camera->Zoom(i % 2 == 0 ? 1.3 : 0.8);
      w.window->Render();
      images.push_back(Grab(w.window));
    }
    return images;
  };
  const std::string backend = vtkSMPTools::GetBackend();
  vtkSMPTools::SetBackend("Sequential");
  const auto serial = frames();
  vtkSMPTools::SetBackend("STDThread");
  vtkSMPTools::Initialize(4);
  ASSERT_STREQ(vtkSMPTools::GetBackend(), "STDThread");
  if (vtkSMPTools::GetEstimatedNumberOfThreads() < 2)
  {
    GTEST_SKIP() << "vtkSMPTools gives one thread here: nothing runs beside the read-back";
  }
  const auto threaded = frames();
  vtkSMPTools::SetBackend(backend.c_str());
  vtkSMPTools::Initialize();
  for (std::size_t i = 0; i < serial.size(); ++i)
  {
    const Agreement agreement = Compare(serial[i], threaded[i], nullptr);
    EXPECT_EQ(agreement.maxDifference, 0) << "frame " << i;
  }
}

// VTK allocates during any frame, and its render-pass hooks (vtkOpenGLRenderPass::PreRender and
// PostRender rebuild each prop's pass key) more so. What the pass must not do is allocate for
// its own buffers in steady state: the count per frame is the same over frames and the same
// at any window size. The counts are printed next to VTK's own.
TEST(PassBehaviour, SteadyStateAllocationsDoNotGrowWithFramesOrSize)
{
  Scene scene;
  Window w(160, 100);
  w.window->AddRenderer(scene.renderer);
  scene.renderer->ResetCamera();
  const auto perFrame = [&](int frames)
  {
    for (int i = 0; i < 3; ++i)
    {
      w.window->Render(); // warm-up: shaders, buffers, table rows
    }
    const std::size_t before = tableshade::test::AllocationCount();
    for (int i = 0; i < frames; ++i)
    {
      w.window->Render();
    }
    return (tableshade::test::AllocationCount() - before) / frames;
  };
  const std::size_t small = perFrame(5);
  const std::size_t smallLonger = perFrame(20);
  w.window->SetSize(480, 300);
  const std::size_t large = perFrame(5);
  vtkNew<vtkRenderStepsPass> steps;
  scene.renderer->SetPass(steps);
  const std::size_t vtkSteps = perFrame(5);
  scene.renderer->SetPass(nullptr);
  const std::size_t native = perFrame(5);
  std::printf("heap allocations per frame: pass %zu (160x100), %zu (20 frames), %zu (480x300); "
              "vtkRenderStepsPass %zu; no pass %zu\n",
    small, smallLonger, large, vtkSteps, native);
  // VTK's own count moves by a couple between runs of the suite (seen: 256 or 254); growth
  // from the pass would be one allocation per frame at least, or per resize.
  EXPECT_LE(smallLonger, small + 2);
  EXPECT_LE(large, small + 2);
  // Beyond VTK's own render steps the pass's VTK calls allocate 64 times a frame here
  // (bench/tableshade_allocation_sources): 30 more checked state calls, two allocations each in
  // a VTK that checks its state (Debian's does), PreRender's render-pass keys (3 a prop), two
  // framebuffer pushes and the composite texture's unit. The bound leaves room for a few more
  // state calls, not for a pipeline request per prop (21 allocations each, PropBoundsCache.h).
  // Multisampled, the classification, gathering and composite stages add about 105 checked
  // state calls and 18 texture units (the same tool with 4 samples: 401 against VTK's 164).
  EXPECT_LE(small, vtkSteps + (tableshade::test::TestMultisamples() > 0 ? 260 : 80));
}
} // namespace

TEST(PassBehaviour, TableResolutionReachesTheFramesTable)
{
  // The resolution set on the pass is the one its frame's table is built at, frame after frame.
  Scene scene;
  Window w(160, 100);
  w.window->AddRenderer(scene.renderer);
  scene.renderer->ResetCamera();
  for (int resolution : { 64, 4096, 1024 })
  {
    scene.pass->SetTableResolution(resolution);
    w.window->Render();
    EXPECT_EQ(scene.pass->GetFrameBuffer().Table().Resolution(), resolution);
  }
}
