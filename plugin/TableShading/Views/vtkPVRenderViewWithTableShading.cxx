// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPVRenderViewWithTableShading.h"

#include "vtkObjectFactory.h"
#include "vtkPVSynchronizedRenderer.h"
#include "vtkTableShadingPass.h"

#include <string>
#include <utility>

vtkStandardNewMacro(vtkPVRenderViewWithTableShading);

vtkPVRenderViewWithTableShading::vtkPVRenderViewWithTableShading()
{
  // vtkPVRenderView's constructor has initialised the synchronized renderers for this process
  // type; the geometry slot is then forwarded to IceT where IceT composites, and placed after
  // the camera pass on the renderer otherwise.
  this->SynchronizedRenderers->SetRenderPass(this->Pass);
}

// The synchronized renderers hold a reference to the pass; they go with the superclass.
vtkPVRenderViewWithTableShading::~vtkPVRenderViewWithTableShading() = default;

void vtkPVRenderViewWithTableShading::SetTableShading(bool enable)
{
  if (this->TableShading == enable)
  {
    return;
  }
  this->TableShading = enable;
  // nullptr gives back vtkPVDefaultPass, ParaView's own geometry pass.
  this->SynchronizedRenderers->SetRenderPass(enable ? this->Pass.GetPointer() : nullptr);
  this->Modified();
}

void vtkPVRenderViewWithTableShading::SetSpecularModel(int model)
{
  this->Pass->SetSpecularModel(model);
}

int vtkPVRenderViewWithTableShading::GetSpecularModel()
{
  return this->Pass->GetSpecularModel();
}

void vtkPVRenderViewWithTableShading::SetLocalViewer(bool local)
{
  this->Pass->SetLocalViewer(local);
}

bool vtkPVRenderViewWithTableShading::GetLocalViewer()
{
  return this->Pass->GetLocalViewer();
}

void vtkPVRenderViewWithTableShading::SetTableResolution(int resolution)
{
  this->Pass->SetTableResolution(resolution);
}

int vtkPVRenderViewWithTableShading::GetTableResolution()
{
  return this->Pass->GetTableResolution();
}

int vtkPVRenderViewWithTableShading::GetTableShadedPixels()
{
  return this->TableShading ? static_cast<int>(this->Pass->GetLastCoveredPixels()) : 0;
}

void vtkPVRenderViewWithTableShading::StillRender()
{
  this->WarnOfUnappliedSettings();
  this->Superclass::StillRender();
}

void vtkPVRenderViewWithTableShading::InteractiveRender()
{
  this->WarnOfUnappliedSettings();
  this->Superclass::InteractiveRender();
}

void vtkPVRenderViewWithTableShading::SetUseHiddenLineRemoval(bool use)
{
  this->HiddenLineRemoval = use;
  this->Superclass::SetUseHiddenLineRemoval(use);
}

void vtkPVRenderViewWithTableShading::WarnOfUnappliedSettings()
{
  std::string unapplied;
  if (this->TableShading)
  {
    const std::pair<bool, const char*> settings[] = { { this->UseSSAO, "Ambient Occlusion" },
      { this->HiddenLineRemoval, "Hidden Line Removal" } };
    for (const auto& [on, name] : settings)
    {
      if (on)
      {
        unapplied += (unapplied.empty() ? "" : ", ") + std::string(name);
      }
    }
  }
  if (!unapplied.empty() && unapplied != this->Unapplied)
  {
    vtkWarningMacro(<< unapplied
                    << " not applied while Table Shading is on: the table-shading "
                       "pass replaces the geometry pass they work with. Switch "
                       "Table Shading off to use them.");
  }
  this->Unapplied = unapplied;
}

vtkTableShadingPass* vtkPVRenderViewWithTableShading::GetTableShadingPass()
{
  return this->Pass;
}

void vtkPVRenderViewWithTableShading::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TableShading: " << (this->TableShading ? "On" : "Off") << "\n";
  os << indent << "Pass:\n";
  this->Pass->PrintSelf(os, indent.GetNextIndent());
}
