// SPDX-License-Identifier: BSD-3-Clause
#ifndef TABLESHADE_SHADING_KERNEL_H
#define TABLESHADE_SHADING_KERNEL_H

#include "FrameBuffer.h"
#include "Light.h"
#include "LinearImage.h"
#include "PixelRect.h"
#include "RowGate.h"
#include "ShadedPixels.h"
#include "ShadingSettings.h"
#include "TaskRunner.h"

#include <glm/mat4x4.hpp>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace tableshade
{
namespace detail
{
struct KernelAccess;
struct PreparedLight;
struct ShadeTask;
struct SpanInputs;
/// Shades pixels [xBegin, xEnd) of one row: the kernel's own with the table, or, through
/// KernelAccess, a variant of it built elsewhere (the testing library's measured ones).
using SpanShader = ShadedPixels (*)(const SpanInputs& inputs, int row, int xBegin, int xEnd);
}

/**
 * Elements 5 to 7 of the method: shades the covered pixels of a FrameBuffer under a set of
 * lights, with s^n from the frame's SpecularTable; the output is finite and in [0, 1] whatever
 * the inputs:
 *
 *   out = clamp(ambient + sum over lights of att * color * (d * Cd + s^n * Cs), 0, 1)
 *
 * Prepare() once per frame, then Shade() or ShadeRect(), which only read the kernel and may run
 * concurrently. Implementation notes: ShadingKernel.cxx.
 */
class ShadingKernel
{
public:
  /// The largest factor a positional light's attenuation takes.
  static constexpr float AttenuationLimit = 1.0e6f;
  /// Rows per task in Shade().
  static constexpr int RowsPerTask = 16;

  ShadingKernel();
  ~ShadingKernel();
  ShadingKernel(const ShadingKernel& other);
  ShadingKernel& operator=(const ShadingKernel& other);
  ShadingKernel(ShadingKernel&& other) noexcept;
  ShadingKernel& operator=(ShadingKernel&& other) noexcept;

  void Prepare(FrameBuffer& frame, const Light* lights, std::size_t lightCount,
    const ShadingSettings& settings, const ViewProjection& view);
  void Prepare(FrameBuffer& frame, const std::vector<Light>& lights,
    const ShadingSettings& settings, const ViewProjection& view)
  {
    this->Prepare(frame, lights.data(), lights.size(), settings, view);
  }

  /// What the uncovered pixels of a shaded rectangle become in the output: left as they are
  /// (no value, the default: e.g. the window's color read into them), or this RGBA8 word, for
  /// a background known to be one color. Kept until set again.
  void SetBackground(std::optional<std::uint32_t> rgba8) { this->Background_ = rgba8; }

  /// Shades the covered pixels of `rect` (clipped to the frame) into the frame's output, where
  /// the uncovered ones keep their value or take the background word (SetBackground); with
  /// `linear` (sized like the frame), also writes the colors before rounding there, 0 where
  /// uncovered. Returns how many pixels are covered, and how many of those are lit.
  ShadedPixels ShadeRect(
    FrameBuffer& frame, const PixelRect& rect, LinearImage* linear = nullptr) const;
  /// The same, RowsPerTask rows per task of `runner`.
  ShadedPixels Shade(FrameBuffer& frame, TaskRunner& runner, const PixelRect& rect,
    LinearImage* linear = nullptr) const;
  /// The same with the table, while `lead(leadContext, 0)` runs on the calling thread and
  /// makes the frame's rows ready, opening `gate` (closed here first) as it goes: each task
  /// waits for its own rows, so that the runner's other threads shade the bands already there.
  /// Once the lead returns every row counts as ready. The lead must not throw.
  ShadedPixels ShadeWhile(FrameBuffer& frame, TaskRunner& runner, const PixelRect& rect,
    RowGate& gate, TaskFunction lead, void* leadContext) const;
  /// Shades the whole frame.
  ShadedPixels Shade(FrameBuffer& frame, TaskRunner& runner, LinearImage* linear = nullptr) const
  {
    return this->Shade(frame, runner, { 0, 0, frame.Width(), frame.Height() }, linear);
  }

  /// Shades records that do not lie at their own pixel: the first `rows` rows of `records`,
  /// record k (row by row from the bottom, as a frame's pixels) at view pixel `pixels[k]`
  /// (x | y << 16) of a view of `viewWidth` x `viewHeight`, with the rows of `table` (the table
  /// the kernel was prepared with). The records' tag is `records.FrameTag()`. `pixels` holds a
  /// word for each record of those rows and RecordPadding more. Used for the further surfaces
  /// of multisampled pixels, packed apart from the frame.
  ShadedPixels ShadeRecords(FrameBuffer& records, int rows, const SpecularTable& table,
    const std::uint32_t* pixels, int viewWidth, int viewHeight, TaskRunner& runner) const;
  /// The words a record pixel array holds past the records (a vector's reach).
  static constexpr std::size_t RecordPadding = 64;
  /// Whether the prepared frame's shading reads the depth words: positional lights need the
  /// surfaces' positions, and so does a local viewer off the projection's centre (a sheared
  /// projection, as VTK's stereo makes); a local viewer at the centre needs only each pixel's
  /// ray. Otherwise the depth words need not be filled.
  bool ReadsDepth() const { return this->NeedDepth_; }
  /// What ReadsDepth() will say once a frame with these settings and view is prepared, given
  /// whether any of its lights is positional: known before the lights' positions are, e.g. to
  /// leave the depth words undrawn. Lights that Prepare() drops can only make it read less.
  static bool ReadsDepth(
    bool positionalLights, const ShadingSettings& settings, const ViewProjection& view);
  /// Lights that survived preparation (switched-off and degenerate lights are dropped).
  std::size_t ActiveLightCount() const;

private:
  struct RecordPlacement
  {
    const SpecularTable* table = nullptr;
    const std::uint32_t* pixels = nullptr;
    int viewWidth = 0;
    int viewHeight = 0;
  };
  ShadedPixels ShadeRectPlaced(FrameBuffer& frame, const PixelRect& rect, detail::SpanShader shader,
    LinearImage* linear, const RecordPlacement& placement) const;
  ShadedPixels ShadeWith(FrameBuffer& frame, TaskRunner& runner, const PixelRect& rect,
    detail::SpanShader shader, LinearImage* linear) const;
  friend struct detail::KernelAccess;
  friend struct detail::ShadeTask;

  std::vector<detail::PreparedLight> Lights_;
  ShadingSettings Settings_;
  glm::mat4 InverseProjection_{ 1.0f };
  std::optional<std::uint32_t> Background_;
  bool NeedPosition_ = false;
  bool NeedDepth_ = false;
  bool PerPixelViewer_ = false;
};

} // namespace tableshade

#endif
