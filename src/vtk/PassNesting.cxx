// SPDX-License-Identifier: BSD-3-Clause
#include "PassNesting.h"

#include "vtkCameraPass.h"
#include "vtkHiddenLineRemovalPass.h"
#include "vtkImageProcessingPass.h"
#include "vtkInformation.h"
#include "vtkInformationObjectBaseVectorKey.h"
#include "vtkLightingMapPass.h"
#include "vtkOpenGLRenderPass.h"
#include "vtkProp.h"
#include "vtkRenderPassCollection.h"
#include "vtkRenderState.h"
#include "vtkRenderStepsPass.h"
#include "vtkSSAAPass.h"
#include "vtkSSAOPass.h"
#include "vtkSequencePass.h"
#include "vtkValuePass.h"

#include <algorithm>
#include <array>
#include <initializer_list>

namespace tableshade::rendering
{
namespace
{
// The passes met in one walk: each is looked into once, so a cycle ends the walk and a pass
// listed many times costs one visit. More passes than this end it too: no VTK or ParaView
// arrangement holds so many.
struct Walk
{
  std::array<vtkRenderPass*, 64> seen{};
  std::size_t count = 0;

  // False for a pass met before, or past the limit.
  bool Enter(vtkRenderPass* pass)
  {
    if (this->count == this->seen.size() ||
      std::find(this->seen.begin(), this->seen.begin() + this->count, pass) !=
        this->seen.begin() + this->count)
    {
      return false;
    }
    this->seen[this->count++] = pass;
    return true;
  }
};

// The passes `pass` hands the drawing to, each given to `visit` until it returns true.
template <typename Visit>
bool AnyDelegate(vtkRenderPass* pass, const Visit& visit)
{
  const auto any = [&visit](std::initializer_list<vtkRenderPass*> passes)
  {
    return std::any_of(passes.begin(), passes.end(),
      [&visit](vtkRenderPass* next) { return next != nullptr && visit(next); });
  };
  if (auto* processing = vtkImageProcessingPass::SafeDownCast(pass))
  {
    return any({ processing->GetDelegatePass() });
  }
  if (auto* camera = vtkCameraPass::SafeDownCast(pass))
  {
    return any({ camera->GetDelegatePass() });
  }
  if (auto* supersampling = vtkSSAAPass::SafeDownCast(pass))
  {
    return any({ supersampling->GetDelegatePass() });
  }
  if (auto* steps = vtkRenderStepsPass::SafeDownCast(pass))
  {
    return any({ steps->GetCameraPass(), steps->GetLightsPass(), steps->GetOpaquePass(),
      steps->GetTranslucentPass(), steps->GetVolumetricPass(), steps->GetOverlayPass(),
      steps->GetPostProcessPass() });
  }
  if (auto* sequence = vtkSequencePass::SafeDownCast(pass))
  {
    vtkRenderPassCollection* passes = sequence->GetPasses();
    if (passes == nullptr)
    {
      return false;
    }
    vtkCollectionSimpleIterator it;
    passes->InitTraversal(it);
    while (vtkRenderPass* step = passes->GetNextRenderPass(it))
    {
      if (visit(step))
      {
        return true;
      }
    }
  }
  return false;
}

// Whether `pass`, or one it hands the drawing to, satisfies `found`.
template <typename Found>
bool AnyInDelegation(vtkRenderPass* pass, const Found& found, Walk& walk)
{
  if (pass == nullptr || !walk.Enter(pass))
  {
    return false;
  }
  return found(pass) ||
    AnyDelegate(
      pass, [&found, &walk](vtkRenderPass* next) { return AnyInDelegation(next, found, walk); });
}

} // namespace

bool DrawsThroughHooks(vtkRenderPass* pass)
{
  return vtkSSAOPass::SafeDownCast(pass) != nullptr ||
    vtkValuePass::SafeDownCast(pass) != nullptr ||
    vtkHiddenLineRemovalPass::SafeDownCast(pass) != nullptr ||
    vtkLightingMapPass::SafeDownCast(pass) != nullptr ||
    (pass != nullptr && pass->IsA("vtkTableShadingPass"));
}

bool DelegatesTo(vtkRenderPass* from, vtkRenderPass* target)
{
  Walk walk;
  return AnyInDelegation(
    from, [target](vtkRenderPass* pass) { return pass == target; }, walk);
}

vtkRenderPass* UnsuitableDelegateIn(vtkRenderPass* from)
{
  vtkRenderPass* unsuitable = nullptr;
  Walk walk;
  AnyInDelegation(
    from,
    [&unsuitable](vtkRenderPass* pass)
    {
      const bool drawsAnImage = vtkImageProcessingPass::SafeDownCast(pass) != nullptr;
      unsuitable = DrawsThroughHooks(pass) || drawsAnImage ? pass : nullptr;
      return unsuitable != nullptr;
    },
    walk);
  return unsuitable;
}

NestingProblem FindNestingProblem(
  vtkRenderPass* self, vtkRenderPass* delegate, const vtkRenderState* s)
{
  if (DelegatesTo(delegate, self))
  {
    return { NestingProblem::OwnDelegate, delegate };
  }
  if (vtkRenderPass* unsuitable = UnsuitableDelegateIn(delegate))
  {
    return { NestingProblem::UnsuitableDelegate, unsuitable };
  }
  if (vtkRenderPass* enclosing = EnclosingHookPass(s, self))
  {
    return { NestingProblem::InsideHookPass, enclosing };
  }
  return {};
}

std::string NestingMessage(const NestingProblem& problem)
{
  switch (problem.kind)
  {
    case NestingProblem::OwnDelegate:
      return "vtkTableShadingPass is its own delegate through other passes: the frame is drawn "
             "as VTK draws without a delegate, not table-shaded.";
    case NestingProblem::UnsuitableDelegate:
      return std::string("vtkTableShadingPass hands the drawing to a ") +
        problem.other->GetClassName() +
        ", which draws an image of what it renders, or through shader hooks of its own, "
        "not the surfaces the G-buffer captures: the delegate draws the frame, not "
        "table-shaded.";
    case NestingProblem::InsideHookPass:
    default:
      return std::string("vtkTableShadingPass is drawn inside a ") + problem.other->GetClassName() +
        ", whose shader hooks the G-buffer's cannot share: the frame is drawn as VTK draws "
        "it, not table-shaded.";
  }
}

vtkRenderPass* EnclosingHookPass(const vtkRenderState* s, vtkRenderPass* self)
{
  vtkInformationObjectBaseVectorKey* key = vtkOpenGLRenderPass::RenderPasses();
  for (int i = 0; i < s->GetPropArrayCount(); ++i)
  {
    vtkInformation* keys = s->GetPropArray()[i]->GetPropertyKeys();
    if (keys == nullptr || !keys->Has(key))
    {
      continue;
    }
    for (int j = 0; j < key->Length(keys); ++j)
    {
      auto* pass = vtkRenderPass::SafeDownCast(key->Get(keys, j));
      if (pass != nullptr && pass != self && DrawsThroughHooks(pass))
      {
        return pass;
      }
    }
  }
  return nullptr;
}

} // namespace tableshade::rendering
