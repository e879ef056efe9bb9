// SPDX-License-Identifier: BSD-3-Clause
// Internal to TableShade::Rendering: the pass's read-back stage, the G-buffer's words into the
// CPU frame buffer.
#ifndef TABLESHADE_READ_BACK_STAGE_H
#define TABLESHADE_READ_BACK_STAGE_H

#include "DrawTarget.h"
#include "RowGate.h"

#include <chrono>
#include <cstddef>

namespace tableshade
{
class FrameBuffer;
class ShadingKernel;
}

namespace tableshade::rendering
{

class GBufferStage;

/// The read-back stage: the G-buffer's targets, covered rectangle only, straight into the frame
/// buffer's packed storage, in bands that the shading threads take as each arrives (the gate);
/// with each band, where the copy composite needs it, the window's own color under it.
class ReadBackStage
{
public:
  /// Whether the read-back takes the window's color too, from `window` with the viewport at
  /// (originX, originY).
  void SetWindowColor(bool read, const WindowTarget& window, int originX, int originY);
  /// This frame's source and destination, before the shading starts: the read-back reads what
  /// `kernel` (as prepared for the frame) needs.
  void Begin(
    GBufferStage& gbuffer, tableshade::FrameBuffer& frame, const tableshade::ShadingKernel& kernel);
  /// Reads the frame's bands, opening the gate to each: ShadingKernel::ShadeWhile's lead, with
  /// the stage as `context`.
  static void ReadBands(void* context, int);

  tableshade::RowGate& Gate() { return this->Gate_; }
  /// When the last band was read.
  std::chrono::steady_clock::time_point Done() const { return this->ReadDone; }
  /// The G-buffer words read this frame, in bytes.
  std::size_t BytesRead() const { return this->BytesRead_; }

private:
  void Read();

  GBufferStage* Source = nullptr;
  tableshade::FrameBuffer* Frame = nullptr;
  const tableshade::ShadingKernel* Kernel = nullptr;
  tableshade::RowGate Gate_;
  std::chrono::steady_clock::time_point ReadDone;
  std::size_t BytesRead_ = 0;
  bool ReadWindowColor = false;
  WindowTarget Window;
  int WindowOrigin[2] = { 0, 0 };
};

} // namespace tableshade::rendering

#endif
