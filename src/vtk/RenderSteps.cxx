// SPDX-License-Identifier: BSD-3-Clause
#include "RenderSteps.h"

#include "vtkCameraPass.h"
#include "vtkDualDepthPeelingPass.h"
#include "vtkLightsPass.h"
#include "vtkObjectFactory.h"
#include "vtkOpaquePass.h"
#include "vtkOpenGLFXAAFilter.h"
#include "vtkOpenGLRenderer.h"
#include "vtkOrderIndependentTranslucentPass.h"
#include "vtkOverlayPass.h"
#include "vtkProp.h"
#include "vtkRenderPassCollection.h"
#include "vtkRenderState.h"
#include "vtkSequencePass.h"
#include "vtkSmartPointer.h"
#include "vtkTranslucentPass.h"
#include "vtkVolumetricPass.h"

#include <utility>

// The opaque step: hands the opaque geometry to the table shading unless a hardware selector is
// rendering.
class vtkTableShadingOpaqueStep : public vtkRenderPass
{
public:
  static vtkTableShadingOpaqueStep* New();
  vtkTypeMacro(vtkTableShadingOpaqueStep, vtkRenderPass);

  tableshade::rendering::TableShadedDraw TableShaded;
  bool Shade = true;
  vtkNew<vtkOpaquePass> Geometry;

  void Render(const vtkRenderState* s) override
  {
    if (s->GetRenderer()->GetSelector() != nullptr || !this->Shade || !this->TableShaded)
    {
      this->Geometry->Render(s);
      this->NumberOfRenderedProps = this->Geometry->GetNumberOfRenderedProps();
    }
    else
    {
      this->NumberOfRenderedProps = this->TableShaded(s, this->Geometry);
    }
  }
  void ReleaseGraphicsResources(vtkWindow* w) override
  {
    this->Geometry->ReleaseGraphicsResources(w);
  }

protected:
  vtkTableShadingOpaqueStep() = default;
  ~vtkTableShadingOpaqueStep() override = default;
};
vtkStandardNewMacro(vtkTableShadingOpaqueStep);

// The translucent step, chosen as vtkOpenGLRenderer chooses its own: dual depth peeling when
// the renderer asks for depth peeling, order-independent transparency otherwise.
class vtkTableShadingTranslucentStep : public vtkRenderPass
{
public:
  static vtkTableShadingTranslucentStep* New();
  vtkTypeMacro(vtkTableShadingTranslucentStep, vtkRenderPass);

  vtkNew<vtkTranslucentPass> Geometry;
  vtkNew<vtkOrderIndependentTranslucentPass> OrderIndependent;
  vtkNew<vtkDualDepthPeelingPass> DepthPeeling;

  void Render(const vtkRenderState* s) override
  {
    // As vtkRenderer does: the translucent passes do full-screen work even with nothing to
    // draw, so they run only when a prop has translucent geometry.
    bool translucent = false;
    for (int i = 0; i < s->GetPropArrayCount() && !translucent; ++i)
    {
      translucent = s->GetPropArray()[i]->HasTranslucentPolygonalGeometry() != 0;
    }
    this->NumberOfRenderedProps = 0;
    if (!translucent)
    {
      return;
    }
    vtkRenderer* renderer = s->GetRenderer();
    vtkRenderPass* chosen = this->OrderIndependent;
    if (renderer->GetUseDepthPeeling())
    {
      this->DepthPeeling->SetMaximumNumberOfPeels(renderer->GetMaximumNumberOfPeels());
      this->DepthPeeling->SetOcclusionRatio(renderer->GetOcclusionRatio());
      chosen = this->DepthPeeling;
    }
    chosen->Render(s);
    this->NumberOfRenderedProps = chosen->GetNumberOfRenderedProps();
  }
  void ReleaseGraphicsResources(vtkWindow* w) override
  {
    this->OrderIndependent->ReleaseGraphicsResources(w);
    this->DepthPeeling->ReleaseGraphicsResources(w);
    this->Geometry->ReleaseGraphicsResources(w);
  }

protected:
  vtkTableShadingTranslucentStep()
  {
    this->OrderIndependent->SetTranslucentPass(this->Geometry);
    this->DepthPeeling->SetTranslucentPass(this->Geometry);
  }
  ~vtkTableShadingTranslucentStep() override = default;
};
vtkStandardNewMacro(vtkTableShadingTranslucentStep);

// FXAA where the renderer asks for it, where vtkOpenGLRenderer applies it without a pass: after
// the opaque and translucent geometry, before volumes and overlays (text is already smooth).
class vtkTableShadingFXAAStep : public vtkRenderPass
{
public:
  static vtkTableShadingFXAAStep* New();
  vtkTypeMacro(vtkTableShadingFXAAStep, vtkRenderPass);

  void Render(const vtkRenderState* s) override
  {
    this->NumberOfRenderedProps = 0;
    vtkOpenGLRenderer* renderer = vtkOpenGLRenderer::SafeDownCast(s->GetRenderer());
    if (renderer == nullptr || !renderer->GetUseFXAA() || renderer->GetSelector() != nullptr)
    {
      return;
    }
    if (!this->Filter)
    {
      this->Filter = vtkSmartPointer<vtkOpenGLFXAAFilter>::New();
    }
    if (renderer->GetFXAAOptions() != nullptr)
    {
      this->Filter->UpdateConfiguration(renderer->GetFXAAOptions());
    }
    this->Filter->Execute(renderer);
  }
  void ReleaseGraphicsResources(vtkWindow*) override
  {
    if (this->Filter)
    {
      this->Filter->ReleaseGraphicsResources();
    }
  }

protected:
  vtkTableShadingFXAAStep() = default;
  ~vtkTableShadingFXAAStep() override = default;

private:
  vtkSmartPointer<vtkOpenGLFXAAFilter> Filter;
};
vtkStandardNewMacro(vtkTableShadingFXAAStep);

namespace tableshade::rendering
{

RenderSteps::RenderSteps(TableShadedDraw tableShaded)
{
  vtkNew<vtkRenderPassCollection> passes;
  vtkNew<vtkLightsPass> lights;
  vtkNew<vtkTableShadingTranslucentStep> translucent;
  vtkNew<vtkTableShadingFXAAStep> antialiasing;
  vtkNew<vtkVolumetricPass> volumes;
  vtkNew<vtkOverlayPass> overlays;
  passes->AddItem(lights);
  passes->AddItem(this->Opaque);
  passes->AddItem(translucent);
  passes->AddItem(antialiasing);
  passes->AddItem(volumes);
  passes->AddItem(overlays);
  this->Steps->SetPasses(passes);
  this->Camera->SetDelegatePass(this->Steps);
  this->Opaque->TableShaded = std::move(tableShaded);
}

RenderSteps::~RenderSteps()
{
  // Nothing is handed to the table shading once its owner is going.
  this->Opaque->TableShaded = nullptr;
}

int RenderSteps::Render(const vtkRenderState* s, bool tableShaded)
{
  this->Opaque->Shade = tableShaded;
  this->Camera->Render(s);
  this->Opaque->Shade = true;
  return this->Camera->GetNumberOfRenderedProps();
}

void RenderSteps::ReleaseGraphicsResources(vtkWindow* w)
{
  this->Camera->ReleaseGraphicsResources(w);
}

int DrawAsVtkDoes(const std::vector<vtkProp*>& props, const vtkRenderState* s)
{
  int rendered = 0;
  for (vtkProp* prop : props)
  {
    rendered += s->GetRequiredKeys() == nullptr
      ? prop->RenderOpaqueGeometry(s->GetRenderer())
      : prop->RenderFilteredOpaqueGeometry(s->GetRenderer(), s->GetRequiredKeys());
  }
  return rendered;
}

} // namespace tableshade::rendering
