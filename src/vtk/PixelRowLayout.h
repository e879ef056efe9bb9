// SPDX-License-Identifier: BSD-3-Clause
// Internal to TableShade::Rendering.
#ifndef TABLESHADE_PIXEL_ROW_LAYOUT_H
#define TABLESHADE_PIXEL_ROW_LAYOUT_H

class vtkOpenGLState;

namespace tableshade::rendering
{

/// Rows of `width` pixels of 4-byte multiples for one transfer between the GPU and CPU memory,
/// for the lifetime of the object. VTK caches the alignments and the upload row length, and its
/// own transfers trust the cache: those go through the state. It does not cache the read row
/// length; that one is set directly, sparing the state's per-call check (which, in a VTK built
/// with its OpenGL checks, queries the whole cached state back and allocates).
class ScopedRowLayout
{
public:
  enum Transfer
  {
    Read,
    Upload
  };
  ScopedRowLayout(vtkOpenGLState* state, Transfer transfer, int width);
  ~ScopedRowLayout();
  ScopedRowLayout(const ScopedRowLayout&) = delete;
  ScopedRowLayout& operator=(const ScopedRowLayout&) = delete;

private:
  vtkOpenGLState* State;
  Transfer Direction;
};

} // namespace tableshade::rendering

#endif
