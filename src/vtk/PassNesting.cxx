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
#include "vtkSSAOPass.h"
#include "vtkSequencePass.h"
#include "vtkValuePass.h"

namespace tableshade::rendering
{
namespace
{
// Deeper delegation than this is taken for a cycle: no VTK or ParaView arrangement nests so.
constexpr int DeepestDelegation = 32;

// The passes `pass` hands the drawing to, each given to `visit` until it returns true.
template<typename Visit>
bool AnyDelegate(vtkRenderPass* pass, const Visit& visit)
{
  if (auto* processing = vtkImageProcessingPass::SafeDownCast(pass))
  {
    return processing->GetDelegatePass() != nullptr && visit(processing->GetDelegatePass());
  }
  if (auto* camera = vtkCameraPass::SafeDownCast(pass))
  {
    return camera->GetDelegatePass() != nullptr && visit(camera->GetDelegatePass());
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
template<typename Found>
bool AnyInDelegation(vtkRenderPass* pass, const Found& found, int depth)
{
  if (pass == nullptr || depth > DeepestDelegation)
  {
    return false;
  }
  return found(pass) || AnyDelegate(pass,
                          [&found, depth](vtkRenderPass* next)
                          { return AnyInDelegation(next, found, depth + 1); });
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
  return AnyInDelegation(
    from, [target](vtkRenderPass* pass) { return pass == target; }, 0);
}

vtkRenderPass* UnsuitableDelegateIn(vtkRenderPass* from)
{
  vtkRenderPass* unsuitable = nullptr;
  AnyInDelegation(
    from,
    [&unsuitable](vtkRenderPass* pass)
    {
      const bool drawsAnImage = vtkImageProcessingPass::SafeDownCast(pass) != nullptr;
      unsuitable = DrawsThroughHooks(pass) || drawsAnImage ? pass : nullptr;
      return unsuitable != nullptr;
    },
    0);
  return unsuitable;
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
