// SPDX-License-Identifier: BSD-3-Clause
// The pass in a real (offscreen, Xvfb) render window: what the G-buffer captures, and the
// shaded output against the core's double-precision reference on that same G-buffer.
#include "ReferenceShading.h"
#include "WindowImage.h"
#include "vtkTableShadingPass.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkCullerCollection.h>
#include <vtkLight.h>
#include <vtkMapper.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLCamera.h>
#include <vtkOpenGLPolyDataMapper.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderStepsPass.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkShader.h>
#include <vtkShaderProgram.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkVersionMacros.h>
#include <vtk_glew.h>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace
{
using tableshade::GBufferPixel;

// The view-space z of the window's pixel (x, y) at window depth `depth`: on the pixel's ray, as
// the camera projects (the viewport is the whole window).
double ViewZOfWindowDepth(vtkRenderer* renderer, int x, int y, double depth)
{
  const int* size = renderer->GetRenderWindow()->GetSize();
  vtkNew<vtkMatrix4x4> inverse;
  inverse->DeepCopy(renderer->GetActiveCamera()->GetProjectionTransformMatrix(
    static_cast<double>(size[0]) / size[1], -1.0, 1.0));
  inverse->Invert();
  const double ndc[4] = { 2.0 * (x + 0.5) / size[0] - 1.0, 2.0 * (y + 0.5) / size[1] - 1.0,
    2.0 * depth - 1.0, 1.0 };
  double view[4];
  inverse->MultiplyPoint(ndc, view);
  return view[2] / view[3];
}

// The depth word holds VTK's own vertexVC.z; the window's 24-bit depth gives the same z to
// within its precision.
::testing::AssertionResult SameViewZ(
  vtkRenderer* renderer, int x, int y, float viewZ, float windowDepth)
{
  const double expected = ViewZOfWindowDepth(renderer, x, y, windowDepth);
  if (viewZ < 0.0f && std::abs(viewZ - expected) <= 1e-3 * std::abs(expected))
  {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure() << "pixel " << x << "," << y << ": view z " << viewZ
                                       << ", from the window's depth " << expected;
}

bool InRegion(const int region[4], int x, int y)
{
  return x >= region[0] && y >= region[1] && x < region[0] + region[2] && y < region[1] + region[3];
}

// A positional light without a cone, in front of the sphere: its shading needs every pixel's depth.
vtkSmartPointer<vtkLight> PointLightInFront()
{
  auto light = vtkSmartPointer<vtkLight>::New();
  light->SetPositional(true);
  light->SetConeAngle(180.0);
  light->SetPosition(0.0, 0.0, 4.0);
  return light;
}

struct SphereScene
{
  vtkNew<vtkSphereSource> source;
  vtkNew<vtkPolyDataMapper> mapper;
  vtkNew<vtkActor> actor;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkTableShadingPass> pass;
  vtkNew<vtkRenderWindow> window;

  explicit SphereScene(int size = 96)
  {
    this->source->SetThetaResolution(48);
    this->source->SetPhiResolution(24);
    this->mapper->SetInputConnection(this->source->GetOutputPort());
    this->actor->SetMapper(this->mapper);
    vtkProperty* property = this->actor->GetProperty();
    property->SetColor(0.2, 0.5, 0.9);
    property->SetAmbient(0.2);
    property->SetDiffuse(0.7);
    property->SetSpecular(0.4);
    property->SetSpecularPower(30.0);
    this->renderer->AddActor(this->actor);
    this->renderer->SetPass(this->pass);
    this->window->SetOffScreenRendering(1);
    this->window->SetMultiSamples(0);
    this->window->SetSize(size, size);
    this->window->AddRenderer(this->renderer);
    this->renderer->ResetCamera();
  }
};

TEST(PassGBuffer, CapturesAmbientNormalsMaterialAndDepth)
{
  SphereScene scene;
  // Only positional lights need the surfaces' depth: VTK's headlight alone leaves the depth
  // words as they were (zero, in a new frame buffer).
  scene.window->Render();
  const tableshade::FrameBuffer& frame = scene.pass->GetFrameBuffer();
  ASSERT_GT(scene.pass->GetLastCoveredPixels(), 0);
  EXPECT_EQ(std::count(frame.Depth(), frame.Depth() + frame.PixelCount(), 0u),
    static_cast<long>(frame.PixelCount()));
  // Closer: the depth words of the next frame cannot be left from this one.
  scene.renderer->GetActiveCamera()->Dolly(1.2);
  scene.renderer->ResetCameraClippingRange();
  const vtkSmartPointer<vtkLight> positional = PointLightInFront();
  scene.renderer->AddLight(positional);
  scene.window->Render();
  ASSERT_EQ(frame.Width(), 96);
  ASSERT_EQ(frame.Height(), 96);
  std::vector<float> windowDepth(96 * 96);
  scene.window->GetZbufferData(0, 0, 95, 95, windowDepth.data());
  const int* region = scene.pass->GetLastShadedRegion();
  long covered = 0;
  for (int y = region[1]; y < region[1] + region[3]; ++y)
  {
    for (int x = region[0]; x < region[0] + region[2]; ++x)
    {
      const GBufferPixel pixel = frame.Pixel(x, y);
      if (!pixel.covered)
      {
        continue;
      }
      ++covered;
      ASSERT_TRUE(pixel.lit) << "pixel " << x << "," << y;
      // The window's depth buffer holds the same surface, in 24 bits.
      ASSERT_TRUE(SameViewZ(
        scene.renderer, x, y, pixel.viewZ, windowDepth[static_cast<std::size_t>(y) * 96 + x]));
      // Octahedral normals are not unit length; the kernel divides by |N|.
      const glm::vec3 n = pixel.normal;
      ASSERT_GT(glm::length(n), 0.5f) << "pixel " << x << "," << y;
      ASSERT_GT(n.z, -1e-3f) << "pixel " << x << "," << y << ": normals face the viewer";
      // Colors travel as 12-bit values (GBufferPacking.h): within half a step.
      constexpr float step = 0.5f / 4095.0f + 1e-6f;
      ASSERT_NEAR(pixel.ambient.r, 0.2f * 0.2f, step);
      ASSERT_NEAR(pixel.ambient.b, 0.2f * 0.9f, step);
      ASSERT_NEAR(pixel.diffuse.g, 0.7f * 0.5f, step);
      // vtkProperty::SetColor sets the specular color too.
      ASSERT_NEAR(pixel.specular.r, 0.4f * 0.2f, step);
      ASSERT_GE(pixel.row, 0);
      ASSERT_EQ(frame.Table().RowExponent(static_cast<tableshade::SpecularRow>(pixel.row)), 30.0f);
    }
  }
  EXPECT_EQ(covered, scene.pass->GetLastCoveredPixels());
  EXPECT_GT(covered, 96 * 96 / 5);
  // The centre pixel faces the camera.
  ASSERT_TRUE(InRegion(region, 48, 48));
  const glm::vec3 middle = frame.Pixel(48, 48).normal;
  EXPECT_GT(middle.z / glm::length(middle), 0.99f);
}

// Reads the G-buffer's third draw buffer (the depth words') as a mapper draws: its
// UpdateShaderEvent follows the pass's SetShaderParameters, just before the draw call. It can
// also switch a light on there, as an application's observer might.
class DrawBufferProbe : public vtkCommand
{
public:
  static DrawBufferProbe* New() { return new DrawBufferProbe; }
  void Execute(vtkObject*, unsigned long, void*) override
  {
    GLint buffer = -1;
    glGetIntegerv(GL_DRAW_BUFFER2, &buffer);
    this->DepthWordsBuffer = buffer;
    ++this->Draws;
    if (this->SwitchOn != nullptr)
    {
      this->SwitchOn->SwitchOn();
    }
  }
  GLint DepthWordsBuffer = -1;
  int Draws = 0;
  vtkLight* SwitchOn = nullptr;
};

// Every covered pixel's depth word against the window's depth buffer, the same surface in 24 bits.
void ExpectDepthWordsOfTheWindow(SphereScene& scene, const char* what)
{
  const int size = scene.window->GetSize()[0];
  std::vector<float> windowDepth(static_cast<std::size_t>(size) * size);
  scene.window->GetZbufferData(0, 0, size - 1, size - 1, windowDepth.data());
  const tableshade::FrameBuffer& frame = scene.pass->GetFrameBuffer();
  long covered = 0;
  for (int y = 0; y < size; ++y)
  {
    for (int x = 0; x < size; ++x)
    {
      const GBufferPixel pixel = frame.Pixel(x, y);
      if (pixel.covered)
      {
        ++covered;
        ASSERT_TRUE(SameViewZ(
          scene.renderer, x, y, pixel.viewZ, windowDepth[static_cast<std::size_t>(y) * size + x]))
          << what;
      }
    }
  }
  EXPECT_GT(covered, size * size / 5) << what;
}

// Only frames whose shading reads the depth words draw them, through the pass's own render
// steps and through a delegate's, and a frame after one that drew them leaves them out again.
TEST(PassGBuffer, DrawsTheDepthWordsOnlyForFramesThatReadThem)
{
  SphereScene scene;
  vtkNew<DrawBufferProbe> probe;
  scene.mapper->AddObserver(vtkCommand::UpdateShaderEvent, probe);
  const vtkSmartPointer<vtkLight> positional = PointLightInFront();
  vtkNew<vtkRenderStepsPass> steps;
  for (vtkRenderPass* delegate :
    { static_cast<vtkRenderPass*>(nullptr), static_cast<vtkRenderPass*>(steps.Get()) })
  {
    scene.pass->SetDelegatePass(delegate);
    const char* what = delegate == nullptr ? "own steps" : "delegate";
    scene.window->Render(); // VTK's headlight alone
    ASSERT_GT(probe->Draws, 0) << what;
    EXPECT_EQ(probe->DepthWordsBuffer, GL_NONE) << what;
    scene.renderer->AddLight(positional);
    scene.window->Render();
    EXPECT_EQ(probe->DepthWordsBuffer, GL_COLOR_ATTACHMENT2) << what;
    ExpectDepthWordsOfTheWindow(scene, what);
    scene.renderer->RemoveLight(positional);
    scene.window->Render();
    EXPECT_EQ(probe->DepthWordsBuffer, GL_NONE) << what;
  }
}

// A positional light that is off when the frame starts and switched on while the G-buffer is
// drawn is shaded with this frame's depth: the draw counts every positional light.
TEST(PassGBuffer, ALightSwitchedOnDuringTheDrawHasItsDepth)
{
  SphereScene scene;
  scene.window->Render();
  scene.renderer->GetActiveCamera()->Dolly(1.2);
  scene.renderer->ResetCameraClippingRange();
  const vtkSmartPointer<vtkLight> positional = PointLightInFront();
  positional->SwitchOff();
  scene.renderer->AddLight(positional);
  vtkNew<DrawBufferProbe> probe;
  probe->SwitchOn = positional;
  scene.mapper->AddObserver(vtkCommand::UpdateShaderEvent, probe);
  scene.window->Render();
  ASSERT_TRUE(positional->GetSwitch());
  EXPECT_EQ(probe->DepthWordsBuffer, GL_COLOR_ATTACHMENT2);
  ExpectDepthWordsOfTheWindow(scene, "switched on in the draw");
}

TEST(PassGBuffer, ShadedRegionHoldsEveryPixelVtkCovers)
{
  // VTK's own depth buffer says which pixels the geometry covers; the pass's region, from the
  // projected bounds, must hold them all, and stay well short of the whole window.
  SphereScene scene(160);
  scene.actor->SetPosition(0.4, -0.3, 0.0);
  scene.renderer->GetActiveCamera()->Azimuth(35.0);
  scene.renderer->GetActiveCamera()->Zoom(0.6);
  scene.renderer->SetPass(nullptr);
  scene.window->Render();
  std::vector<float> depth(160 * 160);
  scene.window->GetZbufferData(0, 0, 159, 159, depth.data());
  scene.renderer->SetPass(scene.pass);
  scene.window->Render();
  const int* region = scene.pass->GetLastShadedRegion();
  long vtkCovered = 0;
  for (int y = 0; y < 160; ++y)
  {
    for (int x = 0; x < 160; ++x)
    {
      if (depth[static_cast<std::size_t>(y) * 160 + x] < 1.0f)
      {
        ++vtkCovered;
        ASSERT_TRUE(InRegion(region, x, y)) << "pixel " << x << "," << y;
      }
    }
  }
  EXPECT_GT(vtkCovered, 1000);
  EXPECT_EQ(scene.pass->GetLastCoveredPixels(), vtkCovered);
  EXPECT_LT(static_cast<long>(region[2]) * region[3], 160 * 160 / 2);
  std::printf("region %d,%d %dx%d holds the %ld covered pixels\n", region[0], region[1], region[2],
    region[3], vtkCovered);
}

// Counts the requests for its bounds, each of which asks the pipeline for an update.
class BoundsCountingMapper : public vtkOpenGLPolyDataMapper
{
public:
  static BoundsCountingMapper* New();
  vtkTypeMacro(BoundsCountingMapper, vtkOpenGLPolyDataMapper);
  using Superclass::GetBounds;
  double* GetBounds() override
  {
    ++this->Requests;
    return this->Superclass::GetBounds();
  }
  int Requests = 0;
};
vtkStandardNewMacro(BoundsCountingMapper);

// The pass keeps the bounds of a plain actor between frames (each request allocates in VTK's
// pipeline). Without VTK's culler, which would bring the data up to date before the pass runs,
// the region must still follow a change of the data, of the actor and of its property, in the
// very frame of the change: as a new pass, which knows no earlier frame, finds it.
TEST(PassGBuffer, ShadedRegionFollowsEachChangeWithoutAskingForBoundsInBetween)
{
  SphereScene scene(128);
  vtkNew<BoundsCountingMapper> counting;
  counting->SetInputConnection(scene.source->GetOutputPort());
  scene.actor->SetMapper(counting);
  scene.renderer->GetCullers()->RemoveAllItems();
  scene.renderer->GetActiveCamera()->Zoom(0.5);
  scene.window->Render();
  scene.window->Render();
  const int steady = counting->Requests;
  for (int i = 0; i < 3; ++i)
  {
    scene.window->Render();
  }
  EXPECT_EQ(counting->Requests, steady) << "bounds asked for with nothing changed";

  const auto regionOf = [](vtkTableShadingPass* pass)
  { return std::vector<int>(pass->GetLastShadedRegion(), pass->GetLastShadedRegion() + 4); };
  std::vector<int> previous = regionOf(scene.pass);
  const auto expectAsANewPass = [&](const char* change)
  {
    scene.window->Render();
    const std::vector<int> region = regionOf(scene.pass);
    EXPECT_NE(region, previous) << change << ": a change that does not move the region";
    previous = region;
    const std::vector<unsigned char> image = tableshade::test::GrabRGB(scene.window);
    vtkNew<vtkTableShadingPass> fresh;
    fresh->SetLocalViewer(scene.pass->GetLocalViewer());
    scene.renderer->SetPass(fresh);
    scene.window->Render();
    EXPECT_EQ(region, regionOf(fresh)) << change;
    EXPECT_EQ(
      tableshade::test::CompareImages(image, tableshade::test::GrabRGB(scene.window)).maxDifference,
      0)
      << change;
    scene.renderer->SetPass(scene.pass);
  };
  scene.source->SetCenter(0.6, 0.2, 0.0); // the data
  expectAsANewPass("source moved");
  scene.actor->SetPosition(-0.8, 0.0, 0.0); // the actor's matrix
  expectAsANewPass("actor moved");
  scene.actor->GetProperty()->SetRepresentationToPoints(); // the property: wide points
  scene.actor->GetProperty()->SetPointSize(9.0f);
  expectAsANewPass("point size");
  vtkNew<vtkSphereSource> other; // another input
  other->SetCenter(0.0, -0.7, 0.0);
  other->SetRadius(0.2);
  counting->SetInputConnection(other->GetOutputPort());
  expectAsANewPass("input replaced");
}

// The window's depth after the pass against VTK's own, pixel by pixel. With its own render steps
// the pass draws the G-buffer against the window's depth itself: VTK's exactly, also when the
// depth buffer is preserved. A delegate draws into the G-buffer's own depth, which the composite
// copies (same format as the window's: exactly VTK's) or, with the depth buffer preserved,
// writes from its shader for the covered pixels.
TEST(PassGBuffer, WindowDepthIsVtksWhetherSharedCopiedOrDrawn)
{
  SphereScene scene(128);
  scene.actor->SetPosition(0.3, 0.2, 0.0);
  scene.renderer->GetActiveCamera()->Zoom(0.8);
  const std::size_t pixels = 128 * 128;
  const auto depthOf = [&scene, pixels](vtkRenderPass* pass)
  {
    scene.renderer->SetPass(pass);
    scene.window->Render();
    std::vector<float> depth(pixels);
    scene.window->GetZbufferData(0, 0, 127, 127, depth.data());
    return depth;
  };
  const std::vector<float> native = depthOf(nullptr);
  const long vtkCovered =
    std::count_if(native.begin(), native.end(), [](float z) { return z < 1.0f; });
  ASSERT_GT(vtkCovered, 2000);

  const auto expectSameDepth = [&native, pixels](
                                 const std::vector<float>& depth, float tolerance, const char* how)
  {
    float worst = 0.0f;
    for (std::size_t i = 0; i < pixels; ++i)
    {
      worst = std::max(worst, std::abs(depth[i] - native[i]));
    }
    EXPECT_LE(worst, tolerance) << how;
  };
  // An empty frame clears the depth; a frame after it with the depth preserved has no clear to
  // rely on.
  const auto withDepthPreserved = [&](vtkRenderPass* pass)
  {
    scene.actor->VisibilityOff();
    depthOf(nullptr);
    scene.actor->VisibilityOn();
    scene.renderer->PreserveDepthBufferOn();
    std::vector<float> depth = depthOf(pass);
    scene.renderer->PreserveDepthBufferOff();
    return depth;
  };
  expectSameDepth(depthOf(scene.pass), 0.0f, "shared");
  EXPECT_EQ(scene.pass->GetLastCoveredPixels(), vtkCovered);
  expectSameDepth(withDepthPreserved(scene.pass), 0.0f, "shared, depth preserved");
  EXPECT_EQ(scene.pass->GetLastCoveredPixels(), vtkCovered);

  vtkNew<vtkRenderStepsPass> steps;
  scene.pass->SetDelegatePass(steps);
  expectSameDepth(depthOf(scene.pass), 0.0f, "copied");
  EXPECT_EQ(scene.pass->GetLastCoveredPixels(), vtkCovered);
  // Through a float texture and gl_FragDepth: a few float steps below 1.
  expectSameDepth(withDepthPreserved(scene.pass), 4.0f * 0x1p-24f, "drawn by the composite shader");
  EXPECT_EQ(scene.pass->GetLastCoveredPixels(), vtkCovered);
}

TEST(PassGBuffer, PixelsOfEarlierFramesNeverCountAsCovered)
{
  // The flags target is cleared only when its 15 frame tags run out: a sphere moving across
  // the window for 40 frames (two wraps) must cover exactly the pixels VTK's own render covers,
  // frame by frame, never a pixel left from an earlier frame.
  SphereScene scene(120);
  scene.renderer->GetActiveCamera()->Zoom(0.5);
  std::vector<float> depth(120 * 120);
  for (int frame = 0; frame < 40; ++frame)
  {
    scene.actor->SetPosition(-1.5 + 0.075 * frame, 0.02 * frame, 0.0);
    scene.renderer->SetPass(nullptr);
    scene.window->Render();
    scene.window->GetZbufferData(0, 0, 119, 119, depth.data());
    const long vtkCovered =
      std::count_if(depth.begin(), depth.end(), [](float z) { return z < 1.0f; });
    scene.renderer->SetPass(scene.pass);
    scene.window->Render();
    ASSERT_GT(vtkCovered, 100) << "frame " << frame;
    ASSERT_EQ(scene.pass->GetLastCoveredPixels(), vtkCovered) << "frame " << frame;
  }
}

TEST(PassGBuffer, MatchesTheReferenceOnTheCapturedGBuffer)
{
  SphereScene scene(128);
  // Halfway model, several lights of every kind.
  scene.renderer->AutomaticLightCreationOff();
  vtkNew<vtkLight> key;
  key->SetLightTypeToCameraLight();
  key->SetPosition(0.5, 0.6, 1.0);
  key->SetFocalPoint(0.0, 0.0, 0.0);
  key->SetColor(1.0, 0.9, 0.8);
  vtkNew<vtkLight> headlight;
  headlight->SetLightTypeToHeadlight();
  headlight->SetIntensity(0.4);
  vtkNew<vtkLight> spot;
  spot->SetLightTypeToSceneLight();
  spot->SetPositional(true);
  spot->SetPosition(-1.0, 1.5, 3.0);
  spot->SetFocalPoint(0.0, 0.0, 0.0);
  spot->SetConeAngle(20.0);
  spot->SetExponent(3.0);
  spot->SetAttenuationValues(1.0, 0.1, 0.0);
  scene.renderer->AddLight(key);
  scene.renderer->AddLight(headlight);
  scene.renderer->AddLight(spot);
  scene.window->Render();

  // The same lights and camera, as the reference wants them.
  std::vector<tableshade::Light> lights;
  vtkCamera* camera = scene.renderer->GetActiveCamera();
  vtkMatrix4x4* view = camera->GetModelViewTransformMatrix();
  for (vtkLight* light : { key.Get(), headlight.Get(), spot.Get() })
  {
    double p[4] = { 0, 0, 0, 1 };
    double f[4] = { 0, 0, 0, 1 };
    light->GetTransformedPosition(p);
    light->GetTransformedFocalPoint(f);
    double pv[4];
    double fv[4];
    view->MultiplyPoint(p, pv);
    view->MultiplyPoint(f, fv);
    tableshade::Light l;
    const double* c = light->GetDiffuseColor();
    l.color = glm::vec3(c[0], c[1], c[2]) * static_cast<float>(light->GetIntensity());
    const glm::vec3 travel(fv[0] - pv[0], fv[1] - pv[1], fv[2] - pv[2]);
    l.positional = light->GetPositional() != 0;
    l.position = { pv[0], pv[1], pv[2] };
    l.direction = l.positional ? travel : -travel;
    const double* a = light->GetAttenuationValues();
    l.attenuation = { a[0], a[1], a[2] };
    l.coneAngle = static_cast<float>(light->GetConeAngle());
    l.spotExponent = static_cast<float>(light->GetExponent());
    lights.push_back(l);
  }
  vtkMatrix4x4* wcvc = nullptr;
  vtkMatrix3x3* normals = nullptr;
  vtkMatrix4x4* vcdc = nullptr;
  vtkMatrix4x4* wcdc = nullptr;
  vtkOpenGLCamera::SafeDownCast(camera)->GetKeyMatrices(scene.renderer, wcvc, normals, vcdc, wcdc);
  tableshade::ViewProjection projection;
  for (int column = 0; column < 4; ++column)
  {
    for (int row = 0; row < 4; ++row)
    {
      projection.projection[column][row] = static_cast<float>(vcdc->GetElement(column, row));
    }
  }
  tableshade::ShadingSettings settings;
  settings.model = tableshade::SpecularModel::Halfway;
  settings.localViewer = true;

  const tableshade::FrameBuffer& frame = scene.pass->GetFrameBuffer();
  const double tableError = frame.Table().ErrorBound();
  double worst = 0.0;
  long compared = 0;
  for (int y = 0; y < frame.Height(); ++y)
  {
    for (int x = 0; x < frame.Width(); ++x)
    {
      const std::size_t i = static_cast<std::size_t>(y) * frame.Width() + x;
      if (!InRegion(scene.pass->GetLastShadedRegion(), x, y) || !frame.Pixel(x, y).covered)
      {
        continue;
      }
      const tableshade::test::ReferencePixel reference =
        tableshade::test::ReferenceShade(frame, lights, settings, projection, x, y);
      if (reference.nearDiscontinuity)
      {
        continue;
      }
      // The reference reads this very capture, so a capture that lost the lighting would agree
      // with it: every pixel of the lit sphere must be captured lit.
      ASSERT_TRUE(frame.Pixel(x, y).lit) << "pixel " << x << "," << y;
      ++compared;
      for (int c = 0; c < 3; ++c)
      {
        const double got = ((frame.Output()[i] >> (8 * c)) & 0xFFu) / 255.0;
        const double weight = reference.specularWeight[c] + reference.spotWeight[c];
        // The output is 8-bit: rounding adds up to half a step to the kernel's own allowance.
        const double tolerance = 0.5 / 255.0 + tableError * weight + 2.0e-4 * (1.0 + weight);
        const double difference = std::abs(got - reference.color[c]);
        worst = std::max(worst, difference);
        ASSERT_LE(difference, tolerance) << "pixel " << x << "," << y << " channel " << c;
      }
    }
  }
  std::printf("pass output vs reference on the captured G-buffer: %ld pixels, worst %.3f/255\n",
    compared, worst * 255.0);
  EXPECT_GT(compared, 128 * 128 / 5);
  EXPECT_EQ(scene.pass->GetLastLitPixels(), scene.pass->GetLastCoveredPixels());
}

// Collects the fragment code of the G-buffer's shaders (those writing tableSurface) as the
// mapper binds them.
class GBufferShaderProbe : public vtkCommand
{
public:
  static GBufferShaderProbe* New() { return new GBufferShaderProbe; }
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    auto* program = static_cast<vtkShaderProgram*>(data);
    const std::string code = program->GetFragmentShader()->GetSource();
    if (code.find("tableSurface") != std::string::npos)
    {
      this->Sources.push_back(code);
    }
  }
  std::vector<std::string> Sources;
};

// ParaView's coincident-topology default, lines and points offset from faces, for one scope:
// the settings are vtkMapper's process-wide ones.
struct ParaViewCoincidentOffsets
{
  int mode = vtkMapper::GetResolveCoincidentTopology();
  double lineFactor = 0.0;
  double lineUnits = 0.0;
  double pointUnits = 0.0;
  ParaViewCoincidentOffsets()
  {
    vtkMapper::GetResolveCoincidentTopologyLineOffsetParameters(lineFactor, lineUnits);
    vtkMapper::GetResolveCoincidentTopologyPointOffsetParameter(pointUnits);
    vtkMapper::SetResolveCoincidentTopologyToPolygonOffset();
    vtkMapper::SetResolveCoincidentTopologyLineOffsetParameters(0.0, -4.0);
    vtkMapper::SetResolveCoincidentTopologyPointOffsetParameter(-8.0);
  }
  ~ParaViewCoincidentOffsets()
  {
    vtkMapper::SetResolveCoincidentTopology(this->mode);
    vtkMapper::SetResolveCoincidentTopologyLineOffsetParameters(lineFactor, lineUnits);
    vtkMapper::SetResolveCoincidentTopologyPointOffsetParameter(pointUnits);
  }
};

// VTK 9.2's imposters under a coincident offset take the depth's slope from gl_FragDepth
// before writing it (undefined in GLSL: under ParaView's defaults which imposter was in front
// changed from frame to frame). The G-buffer's shader writes it first.
TEST(PassGBuffer, ImpostersUnderACoincidentOffsetWriteTheDepthBeforeReadingIt)
{
  const ParaViewCoincidentOffsets offsets;
  for (const bool tubes : { false, true })
  {
    SphereScene scene;
    vtkProperty* property = scene.actor->GetProperty();
    property->SetRepresentation(tubes ? VTK_WIREFRAME : VTK_POINTS);
    property->SetLineWidth(4.0);
    property->SetPointSize(8.0);
    property->SetRenderLinesAsTubes(tubes);
    property->SetRenderPointsAsSpheres(!tubes);
    vtkNew<GBufferShaderProbe> probe;
    scene.mapper->AddObserver(vtkCommand::UpdateShaderEvent, probe);
    scene.window->Render();
    ASSERT_FALSE(probe->Sources.empty()) << (tubes ? "tubes" : "spheres");
    int readingDepth = 0;
    for (const std::string& code : probe->Sources)
    {
      const std::size_t read =
        std::min(code.find("dFdx(gl_FragDepth)"), code.find("dFdy(gl_FragDepth)"));
      if (read != std::string::npos)
      {
        ++readingDepth;
        EXPECT_LT(code.find("gl_FragDepth =", code.find("void main()")), read)
          << (tubes ? "tubes" : "spheres") << ": gl_FragDepth read before it is written";
      }
    }
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 2, 0)
    EXPECT_GT(readingDepth, 0) << (tubes ? "tubes" : "spheres")
                               << ": VTK 9.2's imposter code reads gl_FragDepth's slope";
#endif
    EXPECT_GT(scene.pass->GetLastCoveredPixels(), 0);
    // The sprites, 8 pixels wide, are of the frame's first class (lit at their centres).
    const tableshade::PointSprites& sprites = scene.pass->GetFrameBuffer().Sprites();
    EXPECT_EQ(sprites.radius[1], tubes ? 0.0f : 4.0f);
    EXPECT_EQ(sprites.radius[2], 0.0f);
  }
}

} // namespace
