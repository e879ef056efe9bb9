// SPDX-License-Identifier: BSD-3-Clause
// Internal to TableShade::Rendering.
#ifndef TABLESHADE_PROJECTED_BOUNDS_H
#define TABLESHADE_PROJECTED_BOUNDS_H

#include "PixelRect.h"

#include <glm/mat4x4.hpp>

class vtkProp;

namespace tableshade::rendering
{

class PropBoundsCache;

/// The pixels of a width x height viewport that the props can cover: their bounding boxes
/// projected by the matrix the mappers use, widened by the widest line or point. The whole
/// viewport when a prop has no bounds or a box reaches behind the eye.
tableshade::PixelRect ProjectedBounds(vtkProp* const* props, int propCount,
  PropBoundsCache& boundsOfProps, const glm::mat4& worldToClip, int width, int height);

} // namespace tableshade::rendering

#endif
