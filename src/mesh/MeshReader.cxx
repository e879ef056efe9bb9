// SPDX-License-Identifier: BSD-3-Clause
#include "MeshReader.h"

#include "CellShapes.h"
#include "ChildProcessRead.h"
#include "DeclaredCounts.h"
#include "InputError.h"
#include "InputFile.h"
#include "ObjCheck.h"
#include "PlyCheck.h"
#include "PrintableText.h"
#include "VtkMessages.h"

#include <vtkAlgorithm.h>
#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkDataSet.h>
#include <vtkDataSetSurfaceFilter.h>
#include <vtkGenericDataObjectReader.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkPLYReader.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataNormals.h>
#include <vtkRectilinearGrid.h>
#include <vtkSMPTools.h>
#include <vtkSTLReader.h>
#include <vtkSphereSource.h>
#include <vtkStructuredGrid.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLGenericDataObjectReader.h>
#include <vtkXMLPolyDataReader.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

namespace tableshade::mesh
{
namespace
{
// The most cells a mesh the command makes may have: a procedural sphere's triangles, a
// structured dataset's surface quads.
constexpr double MaximumCells = 2.0e7;

std::string Extension(const std::string& path)
{
  const std::size_t dot = path.find_last_of('.');
  const std::size_t slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
  {
    return "";
  }
  std::string extension = path.substr(dot);
  std::transform(extension.begin(), extension.end(), extension.begin(),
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

// Whether every point id of `cells` names one of `points` points: VTK's filters index with them
// unchecked (vtkPolyDataNormals crashed on a face naming point 9 of 3, and on a negative id).
bool PointIdsInRange(vtkCellArray* cells, vtkIdType points)
{
  vtkDataArray* ids = cells != nullptr ? cells->GetConnectivityArray() : nullptr;
  if (ids == nullptr || ids->GetNumberOfTuples() == 0)
  {
    return true;
  }
  double range[2];
  ids->GetRange(range, 0);
  return range[0] >= 0.0 && range[1] < static_cast<double>(points);
}

// VTK's filters trust a dataset's cells: they index with its offsets, point ids and cell types
// unchecked.
void CheckCells(vtkDataObject* data, const std::string& path)
{
  std::vector<vtkCellArray*> arrays;
  vtkIdType points = 0;
  auto* grid = vtkUnstructuredGrid::SafeDownCast(data);
  if (auto* mesh = vtkPolyData::SafeDownCast(data))
  {
    arrays = { mesh->GetVerts(), mesh->GetLines(), mesh->GetPolys(), mesh->GetStrips() };
    points = mesh->GetNumberOfPoints();
  }
  else if (grid != nullptr)
  {
    arrays = { grid->GetCells() };
    points = grid->GetNumberOfPoints();
  }
  for (vtkCellArray* cells : arrays)
  {
    // A 5.1 legacy file's offsets are taken as they are: vtkPolyData's bounds ran past the
    // connectivity where one was changed.
    if (cells != nullptr && !cells->IsValid())
    {
      throw InputError("cannot read '" + path +
        "': its cell offsets are out of order or run past the connectivity");
    }
    if (!PointIdsInRange(cells, points))
    {
      throw InputError("cannot read '" + path + "': a cell names a point the file does not have");
    }
  }
  // The shapes last: their check reads each cell through the offsets checked above.
  const std::string problem = grid != nullptr ? CellShapeProblem(grid) : std::string();
  if (!problem.empty())
  {
    throw InputError("cannot read '" + path + "': " + problem);
  }
}

// A structured dataset's surface has a quad for each boundary face of its cells; the surface
// filter allocates them all at once, and aborts the process where that fails (an image of
// 100001^3 points asked for 6e10). Too large a surface is refused first.
void CheckSurfaceSize(vtkDataSet* dataset, const std::string& path)
{
  int dimensions[3] = { 0, 0, 0 };
  if (auto* image = vtkImageData::SafeDownCast(dataset))
  {
    image->GetDimensions(dimensions);
  }
  else if (auto* rectilinear = vtkRectilinearGrid::SafeDownCast(dataset))
  {
    rectilinear->GetDimensions(dimensions);
  }
  else if (auto* structured = vtkStructuredGrid::SafeDownCast(dataset))
  {
    structured->GetDimensions(dimensions);
  }
  else
  {
    return;
  }
  // A flat dataset's surface is the dataset itself; a solid one's, its six sides.
  double cells[3];
  double extended[3];
  int solid = 0;
  for (int i = 0; i < 3; ++i)
  {
    cells[i] = std::max(0.0, static_cast<double>(dimensions[i]) - 1.0);
    extended[i] = std::max(1.0, cells[i]);
    solid += cells[i] > 0.0 ? 1 : 0;
  }
  const double quads = solid == 3
    ? 2.0 * (cells[0] * cells[1] + cells[1] * cells[2] + cells[0] * cells[2])
    : extended[0] * extended[1] * extended[2];
  if (quads > MaximumCells)
  {
    std::ostringstream count;
    count << std::setprecision(3) << quads;
    throw InputError("cannot render '" + path + "': its surface would have " + count.str() +
      " cells, more than the 20000000 the command renders");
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
    throw InputError("cannot read '" + path + "': too short for an STL file");
  }
  file.seekg(80);
  unsigned char raw[4] = {};
  file.read(reinterpret_cast<char*>(raw), 4);
  const unsigned long long triangles =
    raw[0] | raw[1] << 8 | raw[2] << 16 | static_cast<unsigned long long>(raw[3]) << 24;
  if (start != "solid" && size < 84 + 50 * triangles)
  {
    throw InputError("cannot read '" + path + "': truncated binary STL (" +
      std::to_string(triangles) + " triangles announced)");
  }
  // vtkSTLReader trusts a binary file's length over its count (many files hold a bogus one) and
  // reads every triangle the length implies: a sparse 2 GB file of zeros held 43 million.
  const unsigned long long implied = size >= 84 ? (size - 84) / 50 : 0;
  if (start != "solid" && static_cast<double>(std::max(implied, triangles)) > MaximumCells)
  {
    throw InputError("cannot read '" + path + "': a binary STL of " +
      std::to_string(std::max(implied, triangles)) +
      " triangles, more than the 20000000 the command renders");
  }
}

// The first bytes of a text format must be its own, checked before any line is read whole: a
// 2 GB file of zeros (one "line") took the line checks 30-60 s and 4-8 GB of memory.
void CheckFormatStart(const std::string& path, const std::string& extension)
{
  std::ifstream file(path, std::ios::binary);
  std::string start(512, '\0');
  file.read(&start[0], static_cast<std::streamsize>(start.size()));
  start.resize(static_cast<std::size_t>(file.gcount()));
  const auto refuse = [&path](const std::string& what)
  { throw InputError("cannot read '" + path + "': not " + what + " file (it starts otherwise)"); };
  // PLY's first line is the word "ply", with blanks and a carriage return around it as VTK
  // reads it.
  if (extension == ".ply")
  {
    const std::string first = start.substr(0, start.find('\n'));
    const std::size_t word = first.find_first_not_of(" \t\r");
    if (first.size() == start.size() || word == std::string::npos ||
      first.compare(word, 3, "ply") != 0 ||
      first.find_first_not_of(" \t\r", word + 3) != std::string::npos)
    {
      refuse("a PLY");
    }
  }
  if (extension == ".vtk" && start.rfind("# vtk DataFile Version", 0) != 0)
  {
    refuse("a legacy VTK");
  }
  if (extension != ".ply" && extension != ".vtk" && extension != ".stl" && extension != ".obj")
  {
    // XML: a byte-order mark and blanks, then markup; no binary data before it.
    const std::size_t first =
      start.find_first_not_of(" \t\r\n", start.rfind("\xEF\xBB\xBF", 0) == 0 ? 3 : 0);
    if (first == std::string::npos || start[first] != '<' || start.find('\0') < start.find('>'))
    {
      refuse("a VTK XML");
    }
  }
}

// What VTK's reader for `extension` would crash or abort on, refused before it reads the file.
void CheckBeforeReading(const std::string& path, const std::string& extension)
{
  CheckFormatStart(path, extension);
  if (extension == ".ply")
  {
    CheckPlyFile(path);
  }
  else if (extension == ".obj")
  {
    CheckObjFile(path);
  }
  else if (extension == ".stl")
  {
    CheckBinaryStl(path);
  }
  else
  {
    // The VTK formats, legacy and XML (ReaderFor knows no others).
    CheckDeclaredCounts(path, extension != ".vtk");
  }
}

// "sphere:N": a UV sphere of about N triangles (theta resolution twice phi's).
vtkSmartPointer<vtkPolyData> ProceduralSphere(const std::string& spec)
{
  const std::string count = spec.substr(7);
  char* end = nullptr;
  const double triangles = std::strtod(count.c_str(), &end);
  if (count.empty() || *end != '\0' || !(triangles >= 8.0) || triangles > MaximumCells)
  {
    throw InputError("bad mesh '" + spec + "': expected sphere:TRIANGLES, 8..20000000");
  }
  const int phi = std::max(3, static_cast<int>(std::lround(0.5 + std::sqrt(triangles / 4.0))));
  vtkNew<vtkSphereSource> sphere;
  sphere->SetPhiResolution(phi);
  sphere->SetThetaResolution(2 * phi);
  sphere->Update();
  return sphere->GetOutput();
}

vtkSmartPointer<vtkPolyData> ReadMeshFile(const std::string& path)
{
  CheckReadableFile(path);
  const std::string extension = Extension(path);
  vtkSmartPointer<vtkAlgorithm> reader = ReaderFor(path, extension);
  if (!reader)
  {
    throw InputError("cannot read '" + path + "': unknown extension '" + extension +
      "' (expected .vtp .vtk .ply .stl .obj .vtu .vti .vts .vtr)");
  }
  CheckBeforeReading(path, extension);
  ErrorCatcher errors;
  errors.Watch(reader);
  std::vector<std::string> printed;
  {
    ScopedOutputCapture capture;
    reader->Update();
    printed = capture.Messages();
  }
  if (!errors.message.empty())
  {
    throw InputError("cannot read '" + path + "': " + errors.message);
  }
  for (const std::string& message : printed)
  {
    // vtkDataReader warns so where a file holds less data than it declares, and keeps the
    // array at the declared size, unfilled (ASCII, then binary).
    if (message.find("mismatch of datasize") != std::string::npos ||
      message.find("Error reading binary data") != std::string::npos)
    {
      throw InputError("cannot read '" + path + "': " + message);
    }
    std::cerr << "tableshade: warning: " << PrintableLine("'" + path + "': " + message) << "\n";
  }
  vtkDataObject* output = reader->GetOutputDataObject(0);
  CheckCells(output, path);
  vtkSmartPointer<vtkPolyData> mesh = vtkPolyData::SafeDownCast(output);
  if (!mesh)
  {
    vtkDataSet* dataset = vtkDataSet::SafeDownCast(output);
    if (dataset == nullptr)
    {
      throw InputError("cannot read '" + path + "': it holds no dataset");
    }
    CheckSurfaceSize(dataset, path);
    vtkNew<vtkDataSetSurfaceFilter> surface;
    surface->SetInputData(dataset);
    surface->Update();
    mesh = surface->GetOutput();
  }
  if (mesh->GetNumberOfCells() == 0 || mesh->GetNumberOfPoints() == 0)
  {
    throw InputError("cannot read '" + path + "': it holds no cells (empty or corrupt)");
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
    // On one thread: VTK 9.2's filter sums the polygon normals in an order that changes from
    // run to run on several, so the same file gave images a few pixels apart.
    vtkSMPTools::LocalScope(
      vtkSMPTools::Config{ 1, "Sequential", false }, [&normals] { normals->Update(); });
    mesh = normals->GetOutput();
  }
  return mesh;
}
} // namespace

vtkSmartPointer<vtkPolyData> ReadMesh(const std::string& path)
{
  if (path.rfind("sphere:", 0) == 0)
  {
    return ProceduralSphere(path);
  }
  const FileIdentity before = CheckReadableFile(path);
  const auto checkUnchanged = [&path, &before]
  {
    if (CurrentIdentity(path) != before)
    {
      throw InputError("cannot read '" + path + "': the file changed while it was read");
    }
  };
  return ReadInChildProcess(
    path, [&path] { return ReadMeshFile(path); }, checkUnchanged);
}

} // namespace tableshade::mesh
