// SPDX-License-Identifier: BSD-3-Clause
#include "ProjectedBounds.h"

#include "GlmConversions.h"
#include "PropBoundsCache.h"

#include "vtkActor.h"
#include "vtkBoundingBox.h"
#include "vtkMath.h"
#include "vtkProp.h"
#include "vtkProperty.h"

#include <glm/common.hpp>

#include <algorithm>
#include <cmath>

namespace tableshade::rendering
{

tableshade::PixelRect ProjectedBounds(vtkProp* const* props, int propCount,
  PropBoundsCache& boundsOfProps, const glm::mat4& worldToClip, int width, int height)
{
  const tableshade::PixelRect whole{ 0, 0, width, height };
  vtkBoundingBox box;
  double widest = 1.0;
  for (int i = 0; i < propCount; ++i)
  {
    vtkProp* prop = props[i];
    if (prop == nullptr || !prop->GetVisibility())
    {
      continue;
    }
    const double* bounds = boundsOfProps.BoundsOf(static_cast<std::size_t>(i), prop);
    if (bounds == nullptr)
    {
      return whole;
    }
    if (!vtkMath::AreBoundsInitialized(bounds))
    {
      continue; // nothing to draw (empty data)
    }
    if (!std::isfinite(bounds[0] + bounds[1] + bounds[2] + bounds[3] + bounds[4] + bounds[5]))
    {
      return whole; // infinite coordinates: what they draw is not bounded
    }
    box.AddBounds(bounds);
    if (vtkActor* actor = vtkActor::SafeDownCast(prop))
    {
      vtkProperty* property = actor->GetProperty();
      widest = std::max({ widest, static_cast<double>(property->GetLineWidth()),
        static_cast<double>(property->GetPointSize()) });
    }
  }
  if (!box.IsValid())
  {
    return {};
  }
  glm::vec2 low(2.0f);
  glm::vec2 high(-2.0f);
  for (int corner = 0; corner < 8; ++corner)
  {
    double point[3];
    box.GetCorner(corner, point);
    const glm::vec4 clip = worldToClip * glm::vec4(ToVec3(point), 1.0f);
    if (!(clip.w > 1e-6f * (std::abs(clip.x) + std::abs(clip.y) + std::abs(clip.z))))
    {
      return whole; // at or behind the eye: the projection is unbounded
    }
    const glm::vec2 ndc = glm::clamp(glm::vec2(clip) / clip.w, glm::vec2(-2.0f), glm::vec2(2.0f));
    low = glm::min(low, ndc);
    high = glm::max(high, ndc);
  }
  // Rasterisation rounds to pixel centres, wide lines and points reach half their width out.
  const int margin = 2 + static_cast<int>(std::ceil(widest / 2.0));
  const auto pixel = [](float ndc, int size) { return (ndc + 1.0f) * 0.5f * size; };
  const int x0 = static_cast<int>(std::floor(pixel(low.x, width))) - margin;
  const int y0 = static_cast<int>(std::floor(pixel(low.y, height))) - margin;
  const int x1 = static_cast<int>(std::ceil(pixel(high.x, width))) + margin;
  const int y1 = static_cast<int>(std::ceil(pixel(high.y, height))) + margin;
  return tableshade::PixelRect{ x0, y0, x1 - x0, y1 - y0 }.ClippedTo(width, height);
}

} // namespace tableshade::rendering
