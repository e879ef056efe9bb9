// SPDX-License-Identifier: BSD-3-Clause
#include "PixelRowLayout.h"

#include "vtkOpenGLState.h"
#include "vtk_glew.h"

namespace tableshade::rendering
{

ScopedRowLayout::ScopedRowLayout(vtkOpenGLState* state, Transfer transfer, int width)
  : State(state)
  , Direction(transfer)
{
  if (transfer == Read)
  {
    this->State->vtkglPixelStorei(GL_PACK_ALIGNMENT, 4);
    glPixelStorei(GL_PACK_ROW_LENGTH, width);
  }
  else
  {
    this->State->vtkglPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    this->State->vtkglPixelStorei(GL_UNPACK_ROW_LENGTH, width);
  }
}

ScopedRowLayout::~ScopedRowLayout()
{
  if (this->Direction == Read)
  {
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  }
  else
  {
    this->State->vtkglPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  }
}

} // namespace tableshade::rendering
