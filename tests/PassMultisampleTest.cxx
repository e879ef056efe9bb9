// SPDX-License-Identifier: BSD-3-Clause
// The pass in multisampled windows, VTK's default: every edge antialiased as VTK's own image
// of the same scene, within SPEC's tolerance, on scenes with many edges.
#include "AllocationCounter.h"
#include "VtkStateCheck.h"
#include "WindowImage.h"
#include "vtkTableShadingPass.h"

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkConeSource.h>
#include <vtkGlyph3DMapper.h>
#include <vtkHardwareSelector.h>
#include <vtkLightKit.h>
#include <vtkNew.h>
#include <vtkPLYReader.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSelection.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

namespace
{
using tableshade::test::Agreement;
using tableshade::test::CompareImages;
using tableshade::test::GrabRGB;
using tableshade::test::WithinSpec;

enum class Lights
{
  Headlight,
  Kit
};

struct Scene
{
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkTableShadingPass> pass;

  Scene(int samples, bool parallel, Lights lights, int width = 320, int height = 240)
  {
    this->renderer->SetBackground(0.1, 0.2, 0.3);
    this->window->SetOffScreenRendering(1);
    this->window->SetMultiSamples(samples);
    this->window->SetSize(width, height);
    this->window->AddRenderer(this->renderer);
    this->renderer->GetActiveCamera()->SetParallelProjection(parallel);
    if (lights == Lights::Kit)
    {
      vtkNew<vtkLightKit> kit;
      kit->AddLightsToRenderer(this->renderer);
    }
    this->pass->SetSpecularModelToAsVTK();
    this->renderer->SetPass(this->pass);
  }

  void Frame()
  {
    this->renderer->ResetCamera();
    this->renderer->GetActiveCamera()->Azimuth(25.0);
    this->renderer->GetActiveCamera()->Elevation(15.0);
    this->renderer->ResetCameraClippingRange();
  }

  // The pass's image and VTK's own, and whether the pass shaded: every pixel that differs from
  // the background in VTK's image is one the pass counts covered (any sample), and lit.
  Agreement CompareWithVtk(long* vtkCovered = nullptr, bool vtkDrawsSomeProps = false)
  {
    this->renderer->SetPass(this->pass);
    this->window->Render();
    const std::vector<unsigned char> shaded = GrabRGB(this->window);
    const long covered = static_cast<long>(this->pass->GetLastCoveredPixels());
    const long lit = static_cast<long>(this->pass->GetLastLitPixels());
    this->renderer->SetPass(nullptr);
    this->window->Render();
    const std::vector<unsigned char> native = GrabRGB(this->window);
    this->renderer->SetPass(this->pass);
    // The scenes leave the bottom left corner to the background.
    const unsigned char background[3] = { native[0], native[1], native[2] };
    long unlikeBackground = 0;
    for (std::size_t i = 0; i + 2 < native.size(); i += 3)
    {
      unlikeBackground += native[i] != background[0] || native[i + 1] != background[1] ||
        native[i + 2] != background[2];
    }
    if (vtkDrawsSomeProps)
    {
      // Props left to VTK (lines, points) cover pixels the pass does not shade.
      EXPECT_LT(covered, unlikeBackground);
      EXPECT_GT(covered, unlikeBackground / 2);
    }
    else
    {
      EXPECT_EQ(covered, unlikeBackground) << "pixels the pass shaded against those VTK drew";
    }
    EXPECT_EQ(lit, covered);
    if (vtkCovered != nullptr)
    {
      *vtkCovered = unlikeBackground;
    }
    const Agreement agreement = CompareImages(shaded, native, background);
    std::printf("%s: %d samples, max %d/255, %.3f%% of %ld covered pixels within 1/255, %lld "
                "edge pixels\n",
      ::testing::UnitTest::GetInstance()->current_test_info()->name(),
      this->pass->GetLastMultisamples(), agreement.maxDifference, agreement.shareWithin1,
      agreement.compared, static_cast<long long>(this->pass->GetLastEdgePixels()));
    return agreement;
  }
};

vtkSmartPointer<vtkActor> Glyphs(double radius)
{
  vtkNew<vtkSphereSource> points;
  points->SetRadius(radius);
  points->SetThetaResolution(14);
  points->SetPhiResolution(10);
  vtkNew<vtkConeSource> cone;
  cone->SetResolution(12);
  cone->SetHeight(0.35);
  cone->SetRadius(0.12);
  vtkNew<vtkGlyph3DMapper> mapper;
  mapper->SetInputConnection(points->GetOutputPort());
  mapper->SetSourceConnection(cone->GetOutputPort());
  mapper->SetOrientationArray("Normals");
  mapper->SetScaleFactor(1.0);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.9, 0.6, 0.3);
  actor->GetProperty()->SetSpecular(0.6);
  actor->GetProperty()->SetSpecularPower(30.0);
  return actor;
}

vtkSmartPointer<vtkActor> Bunny()
{
  vtkNew<vtkPLYReader> reader;
  reader->SetFileName(TABLESHADE_TEST_DATA_DIR "/bunny.ply");
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputConnection(reader->GetOutputPort());
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(normals->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.85, 0.78, 0.62);
  actor->GetProperty()->SetSpecular(0.5);
  actor->GetProperty()->SetSpecularPower(40.0);
  return actor;
}

vtkSmartPointer<vtkActor> Ball(double x, double y, double z, double r, double opacity = 1.0)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(x, y, z);
  sphere->SetRadius(r);
  sphere->SetThetaResolution(40);
  sphere->SetPhiResolution(30);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(sphere->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.2, 0.4, 0.9);
  actor->GetProperty()->SetSpecular(0.7);
  actor->GetProperty()->SetSpecularPower(60.0);
  actor->GetProperty()->SetOpacity(opacity);
  return actor;
}

struct Configuration
{
  int samples;
  bool parallel;
  Lights lights;
};

std::string Name(const ::testing::TestParamInfo<Configuration>& info)
{
  return std::to_string(info.param.samples) + "Samples" +
    (info.param.parallel ? "Parallel" : "Perspective") +
    (info.param.lights == Lights::Kit ? "Kit" : "Headlight");
}

class Multisampled : public ::testing::TestWithParam<Configuration>
{
};

TEST_P(Multisampled, GlyphsLikeVtk)
{
  const Configuration c = GetParam();
  Scene scene(c.samples, c.parallel, c.lights);
  scene.renderer->AddActor(Glyphs(1.0));
  scene.Frame();
  long covered = 0;
  EXPECT_TRUE(WithinSpec(scene.CompareWithVtk(&covered), 5000));
  // Cones against each other and the background: many edge pixels.
  EXPECT_GT(scene.pass->GetLastCoveredPixels(), 5000);
  EXPECT_GT(scene.pass->GetLastEdgePixels(), 500);
  // The GL may give fewer samples than asked (llvmpipe: 4 for 8), never none here.
  EXPECT_GE(scene.pass->GetLastMultisamples(), std::min(c.samples, 4));
}

TEST_P(Multisampled, RealMeshAndActorsAgainstEachOtherLikeVtk)
{
  const Configuration c = GetParam();
  Scene scene(c.samples, c.parallel, c.lights);
  scene.renderer->AddActor(Bunny());
  // Spheres that cut into the bunny and stand in front of it: silhouettes against each other.
  scene.renderer->AddActor(Ball(-0.02, 0.12, 0.03, 0.035));
  scene.renderer->AddActor(Ball(0.04, 0.08, 0.06, 0.02));
  scene.renderer->AddActor(Ball(-0.07, 0.05, 0.0, 0.03));
  scene.Frame();
  EXPECT_TRUE(WithinSpec(scene.CompareWithVtk(), 5000));
  EXPECT_GE(scene.pass->GetLastMultisamples(), std::min(c.samples, 4));
}

INSTANTIATE_TEST_SUITE_P(PassMultisample, Multisampled,
  ::testing::Values(Configuration{ 4, false, Lights::Headlight },
    Configuration{ 8, false, Lights::Headlight }, Configuration{ 4, true, Lights::Kit },
    Configuration{ 8, false, Lights::Kit }, Configuration{ 8, true, Lights::Headlight },
    Configuration{ 8, true, Lights::Kit }),
  Name);

TEST(PassMultisample, SplitViewportsLikeVtk)
{
  Scene scene(8, false, Lights::Kit, 400, 240);
  scene.renderer->SetViewport(0.0, 0.0, 0.5, 1.0);
  scene.renderer->AddActor(Glyphs(1.0));
  scene.Frame();
  vtkNew<vtkRenderer> right;
  right->SetViewport(0.5, 0.0, 1.0, 1.0);
  right->SetBackground(0.1, 0.2, 0.3);
  right->AddActor(Bunny());
  vtkNew<vtkTableShadingPass> rightPass;
  rightPass->SetSpecularModelToAsVTK();
  right->SetPass(rightPass);
  scene.window->AddRenderer(right);
  right->ResetCamera();
  scene.window->Render();
  const std::vector<unsigned char> shaded = GrabRGB(scene.window);
  scene.renderer->SetPass(nullptr);
  right->SetPass(nullptr);
  scene.window->Render();
  const std::vector<unsigned char> native = GrabRGB(scene.window);
  EXPECT_TRUE(WithinSpec(CompareImages(shaded, native, native.data()), 5000));
  EXPECT_GT(rightPass->GetLastCoveredPixels(), 1000);
}

TEST(PassMultisample, TranslucentAfterOpaqueLikeVtk)
{
  for (const bool peeling : { false, true })
  {
    SCOPED_TRACE(peeling ? "depth peeling" : "order-independent transparency");
    // VTK 9.2's dual depth peeling copies a multisampled depth into a single-sampled texture,
    // which GL refuses: it reports the error drawing the scene alone too (the translucent
    // layers still come out as its own).
    const tableshade::test::ScopedVtkOwnGlErrors vtkOwn("vtkDualDepthPeelingPass");
    Scene scene(8, false, Lights::Headlight);
    scene.renderer->AddActor(Bunny());
    scene.renderer->AddActor(Ball(0.0, 0.1, 0.05, 0.05, 0.4));
    scene.renderer->SetUseDepthPeeling(peeling);
    scene.renderer->SetMaximumNumberOfPeels(8);
    scene.renderer->SetOcclusionRatio(0.0);
    scene.Frame();
    scene.window->Render();
    const std::vector<unsigned char> shaded = GrabRGB(scene.window);
    EXPECT_GT(scene.pass->GetLastLitPixels(), 1000);
    scene.renderer->SetPass(nullptr);
    scene.window->Render();
    const std::vector<unsigned char> native = GrabRGB(scene.window);
    EXPECT_TRUE(WithinSpec(CompareImages(shaded, native, native.data()), 5000));
  }
}

TEST(PassMultisample, FxaaInAMultisampledWindowAsVtk)
{
  const tableshade::test::ScopedVtkOwnGlErrors vtkOwn("vtkOpenGLFXAAFilter");
  Scene scene(8, false, Lights::Kit);
  scene.renderer->AddActor(Glyphs(1.0));
  scene.renderer->UseFXAAOn();
  scene.Frame();
  scene.window->Render();
  const std::vector<unsigned char> shaded = GrabRGB(scene.window);
  EXPECT_GT(scene.pass->GetLastLitPixels(), 5000);
  scene.renderer->SetPass(nullptr);
  scene.window->Render();
  const std::vector<unsigned char> native = GrabRGB(scene.window);
  // VTK 9.2's FXAA in a multisampled window (ParaView turns one off for the other) leaves the
  // frame with the background alone, drawing the scene without the pass too, and reports GL
  // errors doing so: the pass's frame is VTK's, pixel for pixel.
  const Agreement agreement = CompareImages(shaded, native);
  EXPECT_EQ(agreement.maxDifference, 0);
}

TEST(PassMultisample, PickingStillFindsTheActor)
{
  Scene scene(8, false, Lights::Headlight);
  vtkSmartPointer<vtkActor> bunny = Bunny();
  scene.renderer->AddActor(bunny);
  scene.Frame();
  scene.window->Render();
  vtkNew<vtkHardwareSelector> selector;
  selector->SetRenderer(scene.renderer);
  selector->SetArea(150, 110, 170, 130);
  vtkSmartPointer<vtkSelection> selection;
  selection.TakeReference(selector->Select());
  ASSERT_NE(selection, nullptr);
  EXPECT_GT(selection->GetNumberOfNodes(), 0u);
  // And the next frame is shaded again.
  scene.window->Render();
  EXPECT_GT(scene.pass->GetLastLitPixels(), 1000);
}

TEST(PassMultisample, InteriorPixelsAreShadedOnceAndEdgesReadBackApart)
{
  Scene scene(8, false, Lights::Headlight);
  scene.renderer->AddActor(Ball(0.0, 0.0, 0.0, 1.0));
  scene.Frame();
  scene.window->Render();
  // A sphere's silhouette holds a few hundred edge pixels against tens of thousands inside:
  // the extra records read back are a small part of the frame's.
  // llvmpipe gives 4 samples where 8 are asked.
  EXPECT_GE(scene.pass->GetLastMultisamples(), 4);
  const vtkIdType edges = scene.pass->GetLastEdgeReadBackBytes();
  EXPECT_GT(edges, 0);
  EXPECT_LT(edges, scene.pass->GetLastReadBackBytes() / 4);
}

// The multisampled stages allocate nothing of their own in steady state: the slots and the
// compact list only grow, and frames whose edges change (the camera turns) allocate no more
// per frame over 5 frames than over 20. The counts are printed next to VTK's own.
TEST(PassMultisample, SteadyStateAllocationsDoNotGrowWithFrames)
{
  Scene scene(8, false, Lights::Kit);
  scene.renderer->AddActor(Glyphs(1.0));
  scene.Frame();
  vtkCamera* camera = scene.renderer->GetActiveCamera();
  const auto perFrame = [&](int frames)
  {
    for (int i = 0; i < 4; ++i)
    {
      camera->Azimuth(i % 2 == 0 ? 7.0 : -7.0);
      scene.window->Render(); // warm-up: shaders, targets, the slots' capacity
    }
    const std::size_t before = tableshade::test::AllocationCount();
    for (int i = 0; i < frames; ++i)
    {
      camera->Azimuth(i % 2 == 0 ? 7.0 : -7.0);
      scene.window->Render();
    }
    return (tableshade::test::AllocationCount() - before) / frames;
  };
  const std::size_t few = perFrame(5);
  const std::size_t many = perFrame(20);
  EXPECT_GT(scene.pass->GetLastEdgePixels(), 0);
  scene.renderer->SetPass(nullptr);
  const std::size_t native = perFrame(5);
  std::printf("heap allocations per multisampled frame: pass %zu (5 frames), %zu (20 frames); "
              "no pass %zu\n",
    few, many, native);
  EXPECT_LE(many, few + 2);
  // Beyond VTK's frame: the pass's checked state calls and texture units (a VTK that checks
  // its state allocates twice in each; tableshade_allocation_sources with 4 samples counts
  // 296 of 401 there), not a vector or a string of the pass's own a frame.
  EXPECT_LE(few, native + 260);
}

// A window whose sample count changes back: the multisampled G-buffer drawn before holds
// frame tags that come round again, where the ball no longer is, before the tags run out and
// clear it (for one of the single-sampled stretches tried at least). No pixel of an earlier
// frame may come back (each G-buffer's flags start over when the other was drawn).
TEST(PassMultisample, ChangingTheSampleCountLeavesNoGhosts)
{
  for (const int stretch : { 13, 14, 15 })
  {
    SCOPED_TRACE(std::to_string(stretch) + " single-sampled frames");
    Scene scene(4, false, Lights::Headlight, 160, 120);
    vtkSmartPointer<vtkActor> ball = Ball(0.0, 0.0, 0.0, 1.0);
    scene.renderer->AddActor(ball);
    // The second ball holds the shaded rectangle open over where the first was.
    scene.renderer->AddActor(Ball(2.5, 0.0, 0.0, 0.6));
    scene.Frame();
    for (int frame = 0; frame < 20; ++frame)
    {
      scene.window->Render();
    }
    scene.window->SetMultiSamples(0);
    for (int frame = 0; frame < stretch; ++frame)
    {
      scene.window->Render();
    }
    scene.window->SetMultiSamples(4);
    ball->SetPosition(-1.2, 0.0, 0.0);
    long worst = 0;
    for (int frame = 0; frame < 16; ++frame)
    {
      worst = std::max(worst, static_cast<long>(scene.CompareWithVtk().maxDifference));
    }
    EXPECT_LE(worst, 2);
    EXPECT_GE(scene.pass->GetLastMultisamples(), 4);
  }
}

} // namespace
