// SPDX-License-Identifier: BSD-3-Clause
// Internal to TableShade::Rendering.
#ifndef TABLESHADE_PASS_NESTING_H
#define TABLESHADE_PASS_NESTING_H

#include <string>

class vtkRenderPass;
class vtkRenderState;

namespace tableshade::rendering
{

/// Whether `from`, or a pass it hands the drawing to (through image-processing, camera, SSAA,
/// render-steps and sequence passes, however deep), is `target`. Each pass is looked into once:
/// a cycle among them ends the walk.
bool DelegatesTo(vtkRenderPass* from, vtkRenderPass* target);

/// Whether `pass` draws the geometry through shader hooks of its own, as the table pass does
/// (VTK's SSAO, value, hidden-line and lighting-map passes, a table pass): its hooks and the
/// G-buffer's cannot both rewrite a mapper's shaders.
bool DrawsThroughHooks(vtkRenderPass* pass);

/// The first pass that `from` is or hands the drawing to that cannot fill a G-buffer, or null:
/// one that draws through hooks of its own, or an image-processing pass (tone mapping, a
/// framebuffer pass, ...), which draws an image of its delegate instead of its surfaces.
vtkRenderPass* UnsuitableDelegateIn(vtkRenderPass* from);

/// The render pass other than `self` whose shader hooks the props of `s` carry now (it drew
/// them, through `self`, inside its own PreRender and PostRender), or null.
vtkRenderPass* EnclosingHookPass(const vtkRenderState* s, vtkRenderPass* self);

/// Why a frame of a pass with G-buffer hooks (`self`, handing the drawing to `delegate`)
/// cannot be table-shaded in its arrangement of passes: a value, compared from frame to frame
/// so that each arrangement is reported once.
struct NestingProblem
{
  enum Kind
  {
    None,
    OwnDelegate,        // `delegate` hands the drawing back to `self`
    UnsuitableDelegate, // `other`, among the delegates, cannot fill a G-buffer
    InsideHookPass      // `other`, around `self`, has hooks of its own
  };
  Kind kind = None;
  // The pass concerned: usable in the frame it was found in; later frames only compare it.
  vtkRenderPass* other = nullptr;

  bool operator==(const NestingProblem& o) const
  {
    return this->kind == o.kind && this->other == o.other;
  }
  bool operator!=(const NestingProblem& o) const { return !(*this == o); }
};

/// The first problem of the three, in that order, or none.
NestingProblem FindNestingProblem(
  vtkRenderPass* self, vtkRenderPass* delegate, const vtkRenderState* s);

/// What the pass's error says of a refused arrangement of passes (not None).
std::string NestingMessage(const NestingProblem& problem);

} // namespace tableshade::rendering

#endif
