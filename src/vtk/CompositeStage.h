// SPDX-License-Identifier: BSD-3-Clause
// Internal to TableShade::Rendering: the pass's last stage, the shaded color and the depth
// composited into the window.
#ifndef TABLESHADE_COMPOSITE_STAGE_H
#define TABLESHADE_COMPOSITE_STAGE_H

#include "DrawTarget.h"

#include <cstdint>
#include <optional>

class vtkOpenGLQuadHelper;
class vtkOpenGLRenderWindow;
class vtkOpenGLState;
class vtkRenderWindow;
class vtkRenderer;
class vtkTextureObject;

namespace tableshade
{
class FrameBuffer;
struct PixelRect;
}

namespace tableshade::rendering
{

class GBufferStage;

/// The composite stage. The output's covered rectangle is uploaded, then copied into the window
/// where its framebuffer allows (straight into its color texture when the G-buffer drew against
/// its depth, else a blit of color and the G-buffer's depth), or drawn by a quad writing
/// gl_FragDepth; multisampled, every sample its own surface's color and depth.
class CompositeStage
{
public:
  CompositeStage() = default;
  ~CompositeStage();
  CompositeStage(const CompositeStage&) = delete;
  CompositeStage& operator=(const CompositeStage&) = delete;

  /// What this frame's composite needs of the read-back and the shading.
  struct Choice
  {
    /// The copy composite, which writes the whole rectangle's color.
    bool copy = false;
    /// The one color the clear left in the window, which the kernel writes into the
    /// rectangle's uncovered pixels; else those keep the window's own color...
    std::optional<std::uint32_t> background;
    /// ...read back with the G-buffer.
    bool readWindowColor = false;
  };

  /// The color texture of the target whose depth the G-buffer shares (UploadableColor), or
  /// null: the direct upload's destination.
  void SetTargetColor(vtkTextureObject* color) { this->TargetColor = color; }
  /// Chooses this frame's composite, once the G-buffer's covered rectangle is known.
  Choice Choose(vtkRenderer* renderer, vtkRenderWindow* window, const WindowTarget& target,
    const Viewport& viewport, const GBufferStage& gbuffer, bool sharedDepth) const;
  /// Composites the shaded output of `frame` into the window, whose viewport starts at
  /// (originX, originY); the scissor is the covered rectangle's.
  void Composite(vtkOpenGLRenderWindow* window, bool copy, int originX, int originY,
    GBufferStage& gbuffer, const tableshade::FrameBuffer& frame);

  /// Without a window at hand the quad's GL objects are left to the context's destruction.
  void Release();

private:
  void CopyInto(vtkOpenGLState* state, const GBufferStage& gbuffer, int originX, int originY);
  void DrawInto(vtkOpenGLRenderWindow* window, const GBufferStage& gbuffer);

  // This frame's: the color texture of the target whose depth the G-buffer shares, or null.
  vtkTextureObject* TargetColor = nullptr;
  vtkOpenGLQuadHelper* Quad = nullptr; // the drawn composite
};

} // namespace tableshade::rendering

#endif
