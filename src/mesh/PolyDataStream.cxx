// SPDX-License-Identifier: BSD-3-Clause
#include "PolyDataStream.h"

#include "DescriptorIo.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <cstdint>
#include <string>

namespace tableshade::mesh
{
namespace
{

// Bounds on what a record may declare, far above any mesh the command renders (20M cells), so
// that a broken stream cannot ask for an allocation that overflows.
constexpr int64_t MaximumComponents = 1 << 16;
constexpr int64_t MaximumValues = int64_t(1) << 40;
constexpr int64_t MaximumName = 1 << 16;

// The bytes of `values` values of `array`'s type: vtkBitArray packs eight to a byte and
// reports a type size of 0.
int64_t ByteCount(vtkDataArray* array, int64_t values)
{
  return array->GetDataType() == VTK_BIT ? (values + 7) / 8 : values * array->GetDataTypeSize();
}

bool PutInt(int fd, int64_t value)
{
  return WriteAll(fd, &value, sizeof value);
}

// An array as its type (-1: none), name, components, tuples and raw values.
bool PutArray(int fd, vtkDataArray* array)
{
  if (array == nullptr)
  {
    return PutInt(fd, -1);
  }
  const std::string name = array->GetName() != nullptr ? array->GetName() : "";
  const int64_t size = ByteCount(array, array->GetNumberOfValues());
  return PutInt(fd, array->GetDataType()) && PutInt(fd, static_cast<int64_t>(name.size())) &&
    WriteAll(fd, name.data(), name.size()) && PutInt(fd, array->GetNumberOfComponents()) &&
    PutInt(fd, array->GetNumberOfTuples()) &&
    (size == 0 || WriteAll(fd, array->GetVoidPointer(0), static_cast<size_t>(size)));
}

bool PutArrays(int fd, vtkDataSetAttributes* data)
{
  int numeric = 0;
  for (int i = 0; i < data->GetNumberOfArrays(); ++i)
  {
    numeric += data->GetArray(i) != nullptr ? 1 : 0;
  }
  bool sent = PutInt(fd, numeric);
  for (int i = 0; sent && i < data->GetNumberOfArrays(); ++i)
  {
    if (vtkDataArray* array = data->GetArray(i))
    {
      sent = PutInt(fd, data->IsArrayAnAttribute(i)) && PutArray(fd, array);
    }
  }
  return sent;
}

// Takes WritePolyData's records off `fd`; `ok` turns false at the first one that ends early or
// is out of bounds. An array record of type -1 (a mesh without points) gives nullptr.
struct RecordReader
{
  int fd;
  bool ok = true;

  int64_t Int()
  {
    int64_t value = 0;
    this->ok = this->ok && ReadExactly(this->fd, &value, sizeof value);
    return this->ok ? value : 0;
  }

  vtkSmartPointer<vtkDataArray> Array()
  {
    const int64_t type = this->Int();
    if (type == -1)
    {
      return nullptr; // none was sent: not an error
    }
    const int64_t nameSize = this->Int();
    this->ok = this->ok && type >= 0 && nameSize >= 0 && nameSize <= MaximumName;
    std::string name(this->ok ? static_cast<size_t>(nameSize) : 0, '\0');
    this->ok = this->ok && ReadExactly(this->fd, name.data(), name.size());
    const int64_t components = this->Int();
    const int64_t tuples = this->Int();
    this->ok = this->ok && components >= 1 && components <= MaximumComponents && tuples >= 0 &&
      tuples <= MaximumValues / components;
    auto array = vtk::TakeSmartPointer(
      this->ok ? vtkDataArray::CreateDataArray(static_cast<int>(type)) : nullptr);
    if (array == nullptr)
    {
      this->ok = false;
      return nullptr;
    }
    array->SetNumberOfComponents(static_cast<int>(components));
    array->SetNumberOfTuples(tuples);
    array->SetName(name.empty() ? nullptr : name.c_str());
    const int64_t size = ByteCount(array, tuples * components);
    this->ok =
      size == 0 || ReadExactly(this->fd, array->GetVoidPointer(0), static_cast<size_t>(size));
    return this->ok ? array : nullptr;
  }

  void Arrays(vtkDataSetAttributes* data)
  {
    const int64_t count = this->Int();
    for (int64_t i = 0; this->ok && i < count; ++i)
    {
      const int64_t attribute = this->Int();
      vtkSmartPointer<vtkDataArray> array = this->Array();
      if (array != nullptr)
      {
        const int index = data->AddArray(array);
        if (attribute >= 0)
        {
          data->SetActiveAttribute(index, static_cast<int>(attribute));
        }
      }
    }
  }
};

} // namespace

bool WritePolyData(int fd, vtkPolyData* mesh)
{
  bool sent = PutArray(fd, mesh->GetPoints() != nullptr ? mesh->GetPoints()->GetData() : nullptr);
  for (vtkCellArray* cells :
    { mesh->GetVerts(), mesh->GetLines(), mesh->GetPolys(), mesh->GetStrips() })
  {
    sent =
      sent && PutArray(fd, cells->GetOffsetsArray()) && PutArray(fd, cells->GetConnectivityArray());
  }
  return sent && PutArrays(fd, mesh->GetPointData()) && PutArrays(fd, mesh->GetCellData());
}

vtkSmartPointer<vtkPolyData> ReadPolyData(int fd)
{
  RecordReader reader{ fd };
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  if (vtkSmartPointer<vtkDataArray> coordinates = reader.Array())
  {
    vtkNew<vtkPoints> points;
    points->SetData(coordinates);
    mesh->SetPoints(points);
  }
  vtkSmartPointer<vtkCellArray> cells[4];
  for (vtkSmartPointer<vtkCellArray>& array : cells)
  {
    vtkSmartPointer<vtkDataArray> offsets = reader.Array();
    vtkSmartPointer<vtkDataArray> connectivity = reader.Array();
    array = vtkSmartPointer<vtkCellArray>::New();
    if (!reader.ok || !array->SetData(offsets, connectivity))
    {
      return nullptr;
    }
  }
  mesh->SetVerts(cells[0]);
  mesh->SetLines(cells[1]);
  mesh->SetPolys(cells[2]);
  mesh->SetStrips(cells[3]);
  reader.Arrays(mesh->GetPointData());
  reader.Arrays(mesh->GetCellData());
  return reader.ok ? mesh : nullptr;
}

} // namespace tableshade::mesh
