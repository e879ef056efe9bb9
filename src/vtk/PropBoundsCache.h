// SPDX-License-Identifier: BSD-3-Clause
// Internal to TableShade::Rendering.
#ifndef TABLESHADE_PROP_BOUNDS_CACHE_H
#define TABLESHADE_PROP_BOUNDS_CACHE_H

#include "vtkType.h"

#include <cstddef>
#include <vector>

class vtkDataObject;
class vtkMapper;
class vtkProp;

namespace tableshade::rendering
{

/// Each prop's vtkProp::GetBounds(), kept between frames while nothing it depends on has
/// changed. GetBounds() asks the mapper's pipeline for an update, which allocates even when
/// nothing executes; VTK's own frustum culler has already
/// made that request this frame, and the draw another. Kept only for plain actors in world
/// coordinates whose mapper draws one polydata: their bounds follow from the actor's, the mapper's
/// and the data's modification times, which VTK's global clock makes unique (a new object at a
/// freed one's address is newer), so the pointers are compared, never dereferenced. Any other prop
/// is asked every frame. Asked after the draw, which has brought the mapper's input up to date.
class PropBoundsCache
{
public:
  /// The bounds of `prop`, the `slot`-th prop this frame; nullptr where it has none.
  const double* BoundsOf(std::size_t slot, vtkProp* prop);

private:
  struct Key
  {
    vtkProp* prop = nullptr;
    vtkMTimeType propTime = 0;
    vtkMapper* mapper = nullptr;
    vtkMTimeType mapperTime = 0;
    vtkDataObject* input = nullptr;
    vtkMTimeType inputTime = 0;

    bool operator==(const Key& other) const;
  };
  struct Entry
  {
    Key key;
    bool bounded = false;
    double bounds[6] = { 0, 0, 0, 0, 0, 0 };
  };

  static bool KeyOf(vtkProp* prop, Key& key);

  std::vector<Entry> Entries;
};

} // namespace tableshade::rendering

#endif
