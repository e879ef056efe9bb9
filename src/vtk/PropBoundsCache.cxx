// SPDX-License-Identifier: BSD-3-Clause
#include "PropBoundsCache.h"

#include "vtkActor.h"
#include "vtkDataObject.h"
#include "vtkMapper.h"
#include "vtkPolyData.h"
#include "vtkProp.h"
#include "vtkVersion.h"

#include <algorithm>
#include <cstring>

namespace tableshade::rendering
{

bool PropBoundsCache::Key::operator==(const Key& other) const
{
  return this->prop == other.prop && this->propTime == other.propTime &&
    this->mapper == other.mapper && this->mapperTime == other.mapperTime &&
    this->input == other.input && this->inputTime == other.inputTime;
}

bool PropBoundsCache::KeyOf(vtkProp* prop, Key& key)
{
  vtkActor* actor = vtkActor::SafeDownCast(prop);
  if (actor == nullptr)
  {
    return false;
  }
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 2, 0)
  // VTK 9.2's props can live in physical or device coordinates (VR): bounds of another space.
  if (actor->GetCoordinateSystem() != vtkProp3D::WORLD)
  {
    return false;
  }
#endif
  // Subclasses may bound themselves otherwise: a follower turns with the camera, a LOD actor
  // draws other mappers.
  const char* name = actor->GetClassName();
  if (std::strcmp(name, "vtkOpenGLActor") != 0 && std::strcmp(name, "vtkActor") != 0)
  {
    return false;
  }
  // A glyph mapper's second input, a composite mapper's blocks: not in the key.
  vtkMapper* mapper = actor->GetMapper();
  if (mapper == nullptr || mapper->GetNumberOfInputPorts() != 1 ||
    mapper->GetNumberOfInputConnections(0) != 1)
  {
    return false;
  }
  vtkDataObject* input = mapper->GetInputDataObject(0, 0);
  if (vtkPolyData::SafeDownCast(input) == nullptr)
  {
    return false;
  }
  key = { prop, actor->GetMTime(), mapper, mapper->GetMTime(), input, input->GetMTime() };
  return true;
}

const double* PropBoundsCache::BoundsOf(std::size_t slot, vtkProp* prop)
{
  if (slot >= this->Entries.size())
  {
    this->Entries.resize(slot + 1);
  }
  Entry& entry = this->Entries[slot];
  Key key;
  if (KeyOf(prop, key) && key == entry.key)
  {
    return entry.bounded ? entry.bounds : nullptr;
  }
  const double* bounds = prop->GetBounds();
  // Keyed after the request, which may have brought the input up to date.
  if (!KeyOf(prop, entry.key))
  {
    entry.key = Key{};
  }
  entry.bounded = bounds != nullptr;
  if (bounds != nullptr)
  {
    std::copy_n(bounds, 6, entry.bounds);
  }
  return bounds;
}

} // namespace tableshade::rendering
