// SPDX-License-Identifier: BSD-3-Clause
#include "MeshReader.h"

#include "Arguments.h"

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkDataSet.h>
#include <vtkDataSetSurfaceFilter.h>
#include <vtkExecutive.h>
#include <vtkGenericDataObjectReader.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkPLYReader.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataNormals.h>
#include <vtkSTLReader.h>
#include <vtkSphereSource.h>
#include <vtkXMLGenericDataObjectReader.h>
#include <vtkXMLPolyDataReader.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

namespace tableshade::cli
{
namespace
{
// Collects the first error message VTK reports, instead of printing it.
struct ErrorCatcher
{
  std::string message;
  vtkNew<vtkCallbackCommand> command;

  ErrorCatcher()
  {
    this->command->SetClientData(this);
    this->command->SetCallback(
      [](vtkObject*, unsigned long, void* clientData, void* callData)
      {
        auto* self = static_cast<ErrorCatcher*>(clientData);
        if (self->message.empty() && callData != nullptr)
        {
          std::string text = static_cast<const char*>(callData);
          text.erase(std::remove(text.begin(), text.end(), '\n'), text.end());
          self->message = text;
        }
      });
  }
  void Watch(vtkAlgorithm* algorithm)
  {
    algorithm->AddObserver(vtkCommand::ErrorEvent, this->command);
    algorithm->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, this->command);
  }
};

std::string Extension(const std::string& path)
{
  const std::size_t dot = path.find_last_of('.');
  const std::size_t slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
  {
    return "";
  }
  std::string extension = path.substr(dot);
  std::transform(extension.begin(),
    extension.end(),
    extension.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

vtkSmartPointer<vtkAlgorithm> ReaderFor(const std::string& path, const std::string& extension)
{
  if (extension == ".vtp")
  {
    auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    reader->SetFileName(path.c_str());
    return reader;
  }
  if (extension == ".vtu" || extension == ".vti" || extension == ".vts" || extension == ".vtr")
  {
    auto reader = vtkSmartPointer<vtkXMLGenericDataObjectReader>::New();
    reader->SetFileName(path.c_str());
    return reader;
  }
  if (extension == ".vtk")
  {
    auto reader = vtkSmartPointer<vtkGenericDataObjectReader>::New();
    reader->SetFileName(path.c_str());
    return reader;
  }
  if (extension == ".ply")
  {
    auto reader = vtkSmartPointer<vtkPLYReader>::New();
    reader->SetFileName(path.c_str());
    return reader;
  }
  if (extension == ".stl")
  {
    auto reader = vtkSmartPointer<vtkSTLReader>::New();
    reader->SetFileName(path.c_str());
    return reader;
  }
  if (extension == ".obj")
  {
    auto reader = vtkSmartPointer<vtkOBJReader>::New();
    reader->SetFileName(path.c_str());
    return reader;
  }
  return nullptr;
}

void CheckFile(const std::string& path)
{
  struct stat info
  {
  };
  if (stat(path.c_str(), &info) != 0)
  {
    throw UsageError("cannot read '" + path + "': no such file");
  }
  if (S_ISDIR(info.st_mode))
  {
    throw UsageError("cannot read '" + path + "': it is a directory");
  }
  if (access(path.c_str(), R_OK) != 0)
  {
    throw UsageError("cannot read '" + path + "': permission denied");
  }
  if (info.st_size == 0)
  {
    throw UsageError("cannot read '" + path + "': the file is empty");
  }
}

int PlyScalarBytes(const std::string& type)
{
  if (type == "char" || type == "uchar" || type == "int8" || type == "uint8")
  {
    return 1;
  }
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16")
  {
    return 2;
  }
  if (type == "int" || type == "uint" || type == "float" || type == "int32" || type == "uint32" ||
      type == "float32")
  {
    return 4;
  }
  if (type == "double" || type == "float64")
  {
    return 8;
  }
  return 0;
}

// What a PLY header declares: its elements, each with its count and its properties' sizes.
struct PlyLayout
{
  struct Property
  {
    int bytes;     // fixed size, or the list's count size
    int itemBytes; // list items; 0 for a scalar
  };
  struct Element
  {
    unsigned long long count;
    std::vector<Property> properties;
  };
  std::vector<Element> elements;
  bool binary = false;
  bool bigEndian = false;
};

// Reads the header of the PLY file `file` (opened on `path`), leaving `file` at its body.
PlyLayout ReadPlyHeader(std::ifstream& file, const std::string& path)
{
  std::string line;
  std::getline(file, line);
  if (line.rfind("ply", 0) != 0)
  {
    throw UsageError("cannot read '" + path + "': not a PLY file (no 'ply' header)");
  }
  PlyLayout layout;
  while (std::getline(file, line))
  {
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "format")
    {
      std::string format;
      words >> format;
      layout.binary = format != "ascii";
      layout.bigEndian = format == "binary_big_endian";
    }
    else if (keyword == "element")
    {
      std::string name;
      PlyLayout::Element element{ 0, {} };
      words >> name >> element.count;
      layout.elements.push_back(element);
    }
    else if (keyword == "property" && !layout.elements.empty())
    {
      std::string type;
      words >> type;
      auto& properties = layout.elements.back().properties;
      if (type == "list")
      {
        std::string countType;
        std::string itemType;
        words >> countType >> itemType;
        properties.push_back({ PlyScalarBytes(countType), PlyScalarBytes(itemType) });
      }
      else
      {
        properties.push_back({ PlyScalarBytes(type), 0 });
      }
      if (properties.back().bytes == 0)
      {
        throw UsageError("cannot read '" + path + "': unknown PLY property type in '" + line + "'");
      }
    }
    else if (keyword == "end_header")
    {
      break;
    }
  }
  if (!file)
  {
    throw UsageError("cannot read '" + path + "': the PLY header has no end_header");
  }
  return layout;
}

// An unsigned integer of `bytes` bytes from `file`, or ~0 where the file ends first.
unsigned long long ReadPlyCount(std::ifstream& file, int bytes, bool bigEndian)
{
  unsigned char raw[8] = {};
  if (!file.read(reinterpret_cast<char*>(raw), bytes))
  {
    return ~0ull;
  }
  unsigned long long value = 0;
  for (int i = 0; i < bytes; ++i)
  {
    const int shift = bigEndian ? 8 * (bytes - 1 - i) : 8 * i;
    value |= static_cast<unsigned long long>(raw[i]) << shift;
  }
  return value;
}

// VTK's PLY reader reads past the end of a truncated binary file (it crashed here), so binary
// PLY files are walked element by element first: every element and list must fit in the file.
void CheckBinaryPly(const std::string& path)
{
  std::ifstream file(path, std::ios::binary);
  const PlyLayout layout = ReadPlyHeader(file, path);
  if (!layout.binary)
  {
    return;
  }
  // A seek past the end succeeds: positions are checked against the size.
  const std::streampos body = file.tellg();
  file.seekg(0, std::ios::end);
  const std::streampos size = file.tellg();
  file.seekg(body);
  for (const PlyLayout::Element& element : layout.elements)
  {
    for (unsigned long long e = 0; e < element.count; ++e)
    {
      for (const PlyLayout::Property& property : element.properties)
      {
        std::streamoff skip = property.bytes;
        if (property.itemBytes > 0)
        {
          const unsigned long long count = ReadPlyCount(file, property.bytes, layout.bigEndian);
          if (count == ~0ull || count > (1ull << 32))
          {
            throw UsageError("cannot read '" + path + "': truncated or corrupt binary PLY");
          }
          skip = static_cast<std::streamoff>(
            count * static_cast<unsigned long long>(property.itemBytes));
        }
        if (skip > 0 && (!file.seekg(skip, std::ios::cur) || file.tellg() > size))
        {
          throw UsageError("cannot read '" + path + "': truncated or corrupt binary PLY");
        }
        if (file.peek() == std::char_traits<char>::eof() &&
            !(e + 1 == element.count && &property == &element.properties.back() &&
              &element == &layout.elements.back()))
        {
          throw UsageError("cannot read '" + path + "': truncated binary PLY");
        }
      }
    }
    file.clear();
  }
}

// A binary STL is an 80-byte header, a triangle count and 50 bytes per triangle.
void CheckBinaryStl(const std::string& path)
{
  std::ifstream file(path, std::ios::binary | std::ios::ate);
  const auto size = static_cast<unsigned long long>(file.tellg());
  file.seekg(0);
  std::string start(5, '\0');
  file.read(&start[0], 5);
  if (start == "solid" && size >= 84)
  {
    // An ASCII STL, or a binary one whose header starts with "solid": VTK's test decides.
    file.seekg(80);
  }
  else if (size < 84)
  {
    throw UsageError("cannot read '" + path + "': too short for an STL file");
  }
  file.seekg(80);
  unsigned char raw[4] = {};
  file.read(reinterpret_cast<char*>(raw), 4);
  const unsigned long long triangles =
    raw[0] | raw[1] << 8 | raw[2] << 16 | static_cast<unsigned long long>(raw[3]) << 24;
  if (start != "solid" && size < 84 + 50 * triangles)
  {
    throw UsageError("cannot read '" + path + "': truncated binary STL (" +
                     std::to_string(triangles) + " triangles announced)");
  }
}

// "sphere:N": a UV sphere of about N triangles (theta resolution twice phi's).
vtkSmartPointer<vtkPolyData> ProceduralSphere(const std::string& spec)
{
  const std::string count = spec.substr(7);
  char* end = nullptr;
  const double triangles = std::strtod(count.c_str(), &end);
  if (count.empty() || *end != '\0' || !(triangles >= 8.0) || triangles > 2.0e7)
  {
    throw UsageError("bad mesh '" + spec + "': expected sphere:TRIANGLES, 8..20000000");
  }
  const int phi = std::max(3, static_cast<int>(std::lround(0.5 + std::sqrt(triangles / 4.0))));
  vtkNew<vtkSphereSource> sphere;
  sphere->SetPhiResolution(phi);
  sphere->SetThetaResolution(2 * phi);
  sphere->Update();
  return sphere->GetOutput();
}
} // namespace

vtkSmartPointer<vtkPolyData> ReadMesh(const std::string& path)
{
  if (path.rfind("sphere:", 0) == 0)
  {
    return ProceduralSphere(path);
  }
  CheckFile(path);
  const std::string extension = Extension(path);
  vtkSmartPointer<vtkAlgorithm> reader = ReaderFor(path, extension);
  if (!reader)
  {
    throw UsageError("cannot read '" + path + "': unknown extension '" + extension +
                     "' (expected .vtp .vtk .ply .stl .obj .vtu .vti .vts .vtr)");
  }
  if (extension == ".ply")
  {
    CheckBinaryPly(path);
  }
  else if (extension == ".stl")
  {
    CheckBinaryStl(path);
  }
  ErrorCatcher errors;
  errors.Watch(reader);
  reader->Update();
  if (!errors.message.empty())
  {
    throw UsageError("cannot read '" + path + "': " + errors.message);
  }
  vtkDataObject* output = reader->GetOutputDataObject(0);
  vtkSmartPointer<vtkPolyData> mesh = vtkPolyData::SafeDownCast(output);
  if (!mesh)
  {
    vtkDataSet* dataset = vtkDataSet::SafeDownCast(output);
    if (dataset == nullptr)
    {
      throw UsageError("cannot read '" + path + "': it holds no dataset");
    }
    vtkNew<vtkDataSetSurfaceFilter> surface;
    surface->SetInputData(dataset);
    surface->Update();
    mesh = surface->GetOutput();
  }
  if (mesh->GetNumberOfCells() == 0 || mesh->GetNumberOfPoints() == 0)
  {
    throw UsageError("cannot read '" + path + "': it holds no cells (empty or corrupt)");
  }
  const bool surfaceCells = mesh->GetNumberOfPolys() + mesh->GetNumberOfStrips() > 0;
  if (surfaceCells && mesh->GetPointData()->GetNormals() == nullptr)
  {
    vtkNew<vtkPolyDataNormals> normals;
    normals->SetInputData(mesh);
    normals->ComputePointNormalsOn();
    normals->ComputeCellNormalsOff();
    normals->SplittingOff();
    normals->ConsistencyOn();
    normals->Update();
    mesh = normals->GetOutput();
  }
  return mesh;
}

} // namespace tableshade::cli
