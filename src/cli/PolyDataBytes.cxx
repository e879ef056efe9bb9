// SPDX-License-Identifier: BSD-3-Clause
#include "PolyDataBytes.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <cstdint>
#include <cstring>

namespace tableshade::cli
{
namespace
{

void PutInt(std::string& out, int64_t value)
{
  out.append(reinterpret_cast<const char*>(&value), sizeof value);
}

// An array as its type (-1: none), name, components, tuples and raw values.
void PutArray(std::string& out, vtkDataArray* array)
{
  PutInt(out, array != nullptr ? array->GetDataType() : -1);
  if (array == nullptr)
  {
    return;
  }
  const std::string name = array->GetName() != nullptr ? array->GetName() : "";
  PutInt(out, static_cast<int64_t>(name.size()));
  out += name;
  PutInt(out, array->GetNumberOfComponents());
  PutInt(out, array->GetNumberOfTuples());
  const size_t size =
    static_cast<size_t>(array->GetNumberOfValues()) * static_cast<size_t>(array->GetDataTypeSize());
  if (size > 0)
  {
    out.append(static_cast<const char*>(array->GetVoidPointer(0)), size);
  }
}

void PutArrays(std::string& out, vtkDataSetAttributes* data)
{
  int numeric = 0;
  for (int i = 0; i < data->GetNumberOfArrays(); ++i)
  {
    numeric += data->GetArray(i) != nullptr ? 1 : 0;
  }
  PutInt(out, numeric);
  for (int i = 0; i < data->GetNumberOfArrays(); ++i)
  {
    if (vtkDataArray* array = data->GetArray(i))
    {
      PutInt(out, data->IsArrayAnAttribute(i));
      PutArray(out, array);
    }
  }
}

// Takes PolyDataToBytes' records off the front of `bytes`; `ok` turns false at the first record
// that is cut short or names no array type.
struct ByteReader
{
  const std::string& bytes;
  size_t at;
  bool ok = true;

  int64_t Int()
  {
    int64_t value = 0;
    if (!this->ok || this->bytes.size() - this->at < sizeof value)
    {
      this->ok = false;
      return 0;
    }
    std::memcpy(&value, this->bytes.data() + this->at, sizeof value);
    this->at += sizeof value;
    return value;
  }

  bool Take(void* to, int64_t size)
  {
    this->ok = this->ok && size >= 0 && this->bytes.size() - this->at >= static_cast<size_t>(size);
    if (this->ok && size > 0)
    {
      std::memcpy(to, this->bytes.data() + this->at, static_cast<size_t>(size));
      this->at += static_cast<size_t>(size);
    }
    return this->ok;
  }

  vtkSmartPointer<vtkDataArray> Array()
  {
    const int64_t type = this->Int();
    if (!this->ok || type < 0)
    {
      return nullptr;
    }
    std::string name(static_cast<size_t>(std::max<int64_t>(0, this->Int())), '\0');
    this->Take(name.data(), static_cast<int64_t>(name.size()));
    const int64_t components = this->Int();
    const int64_t tuples = this->Int();
    auto array = vtk::TakeSmartPointer(vtkDataArray::CreateDataArray(static_cast<int>(type)));
    if (!this->ok || array == nullptr || components < 1 || tuples < 0)
    {
      this->ok = false;
      return nullptr;
    }
    array->SetNumberOfComponents(static_cast<int>(components));
    array->SetNumberOfTuples(tuples);
    array->SetName(name.empty() ? nullptr : name.c_str());
    const int64_t size = tuples * components * array->GetDataTypeSize();
    return this->Take(size > 0 ? array->GetVoidPointer(0) : nullptr, size) ? array : nullptr;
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

std::string PolyDataToBytes(vtkPolyData* mesh)
{
  std::string out;
  PutArray(out, mesh->GetPoints() != nullptr ? mesh->GetPoints()->GetData() : nullptr);
  for (vtkCellArray* cells :
    { mesh->GetVerts(), mesh->GetLines(), mesh->GetPolys(), mesh->GetStrips() })
  {
    PutArray(out, cells->GetOffsetsArray());
    PutArray(out, cells->GetConnectivityArray());
  }
  PutArrays(out, mesh->GetPointData());
  PutArrays(out, mesh->GetCellData());
  return out;
}

vtkSmartPointer<vtkPolyData> PolyDataFromBytes(const std::string& bytes, size_t offset)
{
  ByteReader reader{ bytes, offset };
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

} // namespace tableshade::cli
