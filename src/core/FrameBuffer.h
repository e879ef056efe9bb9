// SPDX-License-Identifier: BSD-3-Clause
#ifndef TABLESHADE_FRAME_BUFFER_H
#define TABLESHADE_FRAME_BUFFER_H

#include "GBufferPacking.h"
#include "PointSprites.h"
#include "SpecularTable.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace tableshade
{

/**
 * The CPU frame buffer of the patent: the G-buffer exactly as the GPU packed it (GBufferPacking.h,
 * so that read-back writes straight into it), the shaded 8-bit output and the specular table.
 * Pixels are stored row by row from the bottom row up, as OpenGL reads them back; 28 bytes a
 * pixel in all.
 *
 * Resize() reallocates only when the size changes, so steady-state frames allocate nothing;
 * AllocationCount() makes that observable.
 */
class FrameBuffer
{
public:
  static constexpr std::size_t SurfaceWords = 4;
  /// Surface, flags, depth and output words.
  static constexpr std::size_t BytesPerPixel = (SurfaceWords + 3) * sizeof(std::uint32_t);

  explicit FrameBuffer(int tableResolution = SpecularTable::DefaultResolution);

  /// Negative sizes are taken as 0; a 0-sized buffer is valid and holds no pixel.
  void Resize(int width, int height);
  int Width() const { return this->Width_; }
  int Height() const { return this->Height_; }
  std::size_t PixelCount() const
  {
    return static_cast<std::size_t>(this->Width_) * static_cast<std::size_t>(this->Height_);
  }
  /// How many times the pixel storage was (re)allocated since construction.
  std::uint64_t AllocationCount() const { return this->AllocationCount_; }

  /// SurfaceWords per pixel: the RGBA32UI target of the G-buffer.
  std::uint32_t* Surface() { return this->Surface_.data(); }
  const std::uint32_t* Surface() const { return this->Surface_.data(); }
  /// One word per pixel: the flags target of the G-buffer (R32UI).
  std::uint32_t* Flags() { return this->Flags_.data(); }
  const std::uint32_t* Flags() const { return this->Flags_.data(); }
  /// One word per pixel: the depth target of the G-buffer (R32UI). The pass reads it back only
  /// when the shading reads it (ShadingKernel::ReadsDepth(): positional lights); stale otherwise.
  std::uint32_t* Depth() { return this->Depth_.data(); }
  const std::uint32_t* Depth() const { return this->Depth_.data(); }
  /// One RGBA8 color per pixel, red in the least significant byte (GL_UNSIGNED_INT_8_8_8_8_REV).
  /// The kernel writes the covered pixels, opaque; the others keep what the caller put there
  /// (the pass: the window's color) or take the kernel's background word
  /// (ShadingKernel::SetBackground). Zero after (re)allocation.
  std::uint32_t* Output() { return this->Output_.data(); }
  const std::uint32_t* Output() const { return this->Output_.data(); }

  /// The tag of the frame the G-buffer words belong to (GBufferPacking.h): pixels whose tag
  /// differs are background. 1 after construction and ClearInputs().
  std::uint32_t FrameTag() const { return this->FrameTag_; }
  /// Moves to the next frame's tag; when the tags have run out, clears the flags words and
  /// starts over at 1 instead, and returns false (a GPU target must then be cleared too).
  bool NextFrameTag();

  /// This frame's point sprites: which row fields carry a sprite class, and each class's
  /// radius. None after construction; the G-buffer's writer sets them every frame.
  const PointSprites& Sprites() const { return this->Sprites_; }
  void SetSprites(const PointSprites& sprites) { this->Sprites_ = sprites; }

  GBufferPixel Pixel(int x, int y) const;
  void SetPixel(int x, int y, const GBufferPixel& pixel);
  /// Every pixel background (flags words zeroed, tag 1).
  void ClearInputs();

  SpecularTable& Table() { return this->Table_; }
  const SpecularTable& Table() const { return this->Table_; }
  /// Replaces the table (dropping its rows) only when the resolution differs.
  void SetTableResolution(int resolution);

private:
  std::size_t Index(int x, int y) const
  {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(this->Width_) +
      static_cast<std::size_t>(x);
  }

  int Width_ = 0;
  int Height_ = 0;
  std::uint64_t AllocationCount_ = 0;
  std::uint32_t FrameTag_ = 1;
  PointSprites Sprites_;
  std::vector<std::uint32_t> Surface_;
  std::vector<std::uint32_t> Flags_;
  std::vector<std::uint32_t> Depth_;
  std::vector<std::uint32_t> Output_;
  SpecularTable Table_;
};

} // namespace tableshade

#endif
