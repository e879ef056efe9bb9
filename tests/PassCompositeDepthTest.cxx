// SPDX-License-Identifier: BSD-3-Clause
// The depth the composite leaves, on each of its paths, as what VTK draws after the pass sees it:
// a translucent sphere, drawn depth-tested after the opaque geometry, must pass behind the
// table-shaded spheres exactly where it passes behind VTK's own.
#include "WindowImage.h"
#include "vtkTableShadingPass.h"

#include <vtkActor.h>
#include <vtkCameraPass.h>
#include <vtkLightsPass.h>
#include <vtkNew.h>
#include <vtkOpaquePass.h>
#include <vtkPolyDataMapper.h>
#include <vtkPropCollection.h>
#include <vtkProperty.h>
#include <vtkRenderPassCollection.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSequencePass.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkTranslucentPass.h>

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace
{
vtkSmartPointer<vtkActor> SphereActor(double x, double z, double radius, double opacity)
{
  vtkNew<vtkSphereSource> source;
  source->SetCenter(x, 0.0, z);
  source->SetRadius(radius);
  source->SetThetaResolution(48);
  source->SetPhiResolution(24);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(source->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.9, 0.5, 0.3);
  actor->GetProperty()->SetSpecular(0.5);
  actor->GetProperty()->SetSpecularPower(40.0);
  actor->GetProperty()->SetOpacity(opacity);
  return actor;
}

// Camera, lights, `opaque` (the table pass or VTK's own opaque pass), then the translucent
// geometry, depth-tested against what `opaque` left.
vtkSmartPointer<vtkCameraPass> Steps(vtkRenderPass* opaque)
{
  vtkNew<vtkLightsPass> lights;
  vtkNew<vtkTranslucentPass> translucent;
  vtkNew<vtkRenderPassCollection> passes;
  passes->AddItem(lights);
  passes->AddItem(opaque);
  passes->AddItem(translucent);
  vtkNew<vtkSequencePass> sequence;
  sequence->SetPasses(passes);
  auto camera = vtkSmartPointer<vtkCameraPass>::New();
  camera->SetDelegatePass(sequence);
  return camera;
}

struct GlassScene
{
  static constexpr unsigned char Background[3] = { 26, 51, 77 };
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkTableShadingPass> pass;

  GlassScene()
  {
    this->renderer->AddActor(SphereActor(-0.5, 0.0, 0.6, 1.0));
    this->renderer->AddActor(SphereActor(0.6, 0.0, 0.5, 1.0));
    // Through both opaque spheres: behind them at the sides, in front of them in the middle.
    this->renderer->AddActor(SphereActor(0.05, 0.25, 0.45, 0.5));
    this->renderer->SetBackground(26 / 255.0, 51 / 255.0, 77 / 255.0);
    this->pass->SetLocalViewer(false);
    this->window->SetOffScreenRendering(1);
    this->window->SetMultiSamples(0);
    this->window->SetSize(200, 120);
    this->window->AddRenderer(this->renderer);
    this->renderer->ResetCamera();
  }

  // An empty frame first where the depth is preserved: it clears the depth, and nothing of an
  // earlier frame is left to rely on.
  std::vector<unsigned char> Frame(vtkRenderPass* pass, bool preserveDepth)
  {
    if (preserveDepth)
    {
      this->renderer->SetPass(nullptr);
      for (int visible = 0; visible < 2; ++visible)
      {
        vtkCollectionSimpleIterator it;
        this->renderer->GetViewProps()->InitTraversal(it);
        while (vtkProp* prop = this->renderer->GetViewProps()->GetNextProp(it))
        {
          prop->SetVisibility(visible);
        }
        if (visible == 0)
        {
          this->window->Render();
        }
      }
    }
    this->renderer->SetPass(pass);
    this->renderer->SetPreserveDepthBuffer(preserveDepth);
    this->window->Render();
    this->renderer->PreserveDepthBufferOff();
    return tableshade::test::GrabRGB(this->window);
  }
};

void ExpectLikeVtk(GlassScene& scene, vtkRenderPass* withTable, vtkRenderPass* withVtk,
  bool preserveDepth, const std::string& path)
{
  SCOPED_TRACE(path);
  const std::vector<unsigned char> shaded = scene.Frame(withTable, preserveDepth);
  const std::vector<unsigned char> native = scene.Frame(withVtk, preserveDepth);
  // The translucent sphere covers the opaque ones' middle: of what VTK's depth holds, they
  // are the most.
  EXPECT_TRUE(tableshade::test::ShadedWhatVtkCovered(
    scene.pass, tableshade::test::CoveredPixels(scene.renderer), { 0.8, 1.0 }));
  const tableshade::test::Agreement agreement =
    tableshade::test::CompareImages(shaded, native, GlassScene::Background);
  std::printf("%s: max %d/255, %.3f%% of %ld within 1/255\n", path.c_str(), agreement.maxDifference,
    agreement.shareWithin1, agreement.compared);
  EXPECT_TRUE(tableshade::test::WithinSpec(agreement, 2500));
}

TEST(PassCompositeDepth, UploadIntoTheWindowsOwnTargets)
{
  // Its own render steps in the window: the G-buffer is drawn against the window's depth, the
  // color uploaded into the window's color texture.
  GlassScene scene;
  ExpectLikeVtk(scene, scene.pass, nullptr, false, "upload");
}

TEST(PassCompositeDepth, CopyOfTheGBuffersDepth)
{
  // As a delegate's host inside other steps: the G-buffer has a depth of its own, which the
  // composite copies into the window with the color.
  GlassScene scene;
  vtkNew<vtkOpaquePass> delegate;
  scene.pass->SetDelegatePass(delegate);
  vtkNew<vtkOpaquePass> vtkOpaque;
  ExpectLikeVtk(scene, Steps(scene.pass), Steps(vtkOpaque), false, "copy");
}

TEST(PassCompositeDepth, QuadWritingTheCoveredPixelsDepth)
{
  // The same with the window's depth preserved: no copy can do, and a quad writes the covered
  // pixels' color and gl_FragDepth.
  GlassScene scene;
  vtkNew<vtkOpaquePass> delegate;
  scene.pass->SetDelegatePass(delegate);
  vtkNew<vtkOpaquePass> vtkOpaque;
  ExpectLikeVtk(scene, Steps(scene.pass), Steps(vtkOpaque), true, "quad");
}
} // namespace
