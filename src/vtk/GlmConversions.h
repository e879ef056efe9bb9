// SPDX-License-Identifier: BSD-3-Clause
// Internal to TableShade::Rendering: VTK's matrices and vectors as the core's glm types.
#ifndef TABLESHADE_GLM_CONVERSIONS_H
#define TABLESHADE_GLM_CONVERSIONS_H

#include "vtkMatrix4x4.h"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace tableshade::rendering
{

/// The matrix VTK stores row-major, in glm's column-major form (the same matrix).
inline glm::mat4 ToGlm(vtkMatrix4x4* m)
{
  glm::mat4 result(1.0f);
  for (int row = 0; row < 4; ++row)
  {
    for (int column = 0; column < 4; ++column)
    {
      result[column][row] = static_cast<float>(m->GetElement(row, column));
    }
  }
  return result;
}

inline glm::vec3 ToVec3(const double v[3])
{
  return { static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]) };
}

} // namespace tableshade::rendering

#endif
