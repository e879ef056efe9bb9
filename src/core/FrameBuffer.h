// SPDX-License-Identifier: BSD-3-Clause
#ifndef TABLESHADE_FRAME_BUFFER_H
#define TABLESHADE_FRAME_BUFFER_H

#include "SpecularTable.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace tableshade
{

/// The per-pixel float planes of a frame, stored as a structure of arrays.
enum class Plane : int
{
  // Inputs, as the GPU rendered them.
  AmbientR,
  AmbientG,
  AmbientB,
  /// Window depth in [0, 1]; 1 (the far plane) means no surface covers the pixel.
  Depth,
  /// Interpolated view-space surface normal; need not be unit length (the kernel divides).
  NormalX,
  NormalY,
  NormalZ,
  /// Diffuse coefficient times diffuse (or scalar-mapped) colour.
  DiffuseR,
  DiffuseG,
  DiffuseB,
  /// Specular coefficient times specular colour.
  SpecularR,
  SpecularG,
  SpecularB,
  // Output: ambient + diffuse + specular, clamped to [0, 1].
  OutputR,
  OutputG,
  OutputB,
  Count
};

/**
 * The CPU frame buffer of the patent: every per-pixel buffer one frame needs and the specular
 * table. Pixels are stored row by row from the bottom row up, as OpenGL reads them back.
 *
 * Resize() reallocates only when the size changes, so steady-state frames allocate nothing;
 * AllocationCount() makes that observable.
 */
class FrameBuffer
{
public:
  explicit FrameBuffer(int tableResolution = SpecularTable::DefaultResolution);

  /// Negative sizes are taken as 0; a 0-sized buffer is valid and holds no pixel.
  void Resize(int width, int height);
  int Width() const { return this->Width_; }
  int Height() const { return this->Height_; }
  std::size_t PixelCount() const
  {
    return static_cast<std::size_t>(this->Width_) * static_cast<std::size_t>(this->Height_);
  }
  /// How many times the pixel planes were (re)allocated since construction.
  std::uint64_t AllocationCount() const { return this->AllocationCount_; }
  /// Bytes of pixel storage per pixel (planes and row indices; the table comes on top).
  static constexpr std::size_t BytesPerPixel =
    static_cast<std::size_t>(Plane::Count) * sizeof(float) + sizeof(SpecularRow);

  float* Data(Plane plane);
  const float* Data(Plane plane) const;
  /// Per pixel: the SpecularTable row of the surface's specular power.
  SpecularRow* SpecularRows() { return this->Rows_.data(); }
  const SpecularRow* SpecularRows() const { return this->Rows_.data(); }

  SpecularTable& Table() { return this->Table_; }
  const SpecularTable& Table() const { return this->Table_; }
  /// Replaces the table (dropping its rows) only when the resolution differs.
  void SetTableResolution(int resolution);

  /// Sets every input plane to "background": ambient `background`, depth 1, no material.
  void ClearInputs(float backgroundR, float backgroundG, float backgroundB);

private:
  int Width_ = 0;
  int Height_ = 0;
  std::size_t PlaneStride_ = 0;
  std::uint64_t AllocationCount_ = 0;
  std::vector<float> Planes_;
  std::vector<SpecularRow> Rows_;
  SpecularTable Table_;
};

} // namespace tableshade

#endif
