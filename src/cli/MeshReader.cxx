// SPDX-License-Identifier: BSD-3-Clause
#include "MeshReader.h"

#include "Arguments.h"
#include "DeclaredCounts.h"
#include "ObjCheck.h"
#include "PlyCheck.h"

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkDataSet.h>
#include <vtkDataSetSurfaceFilter.h>
#include <vtkExecutive.h>
#include <vtkGenericDataObjectReader.h>
#include <vtkImageData.h>
#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkOutputWindow.h>
#include <vtkPLYReader.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataNormals.h>
#include <vtkRectilinearGrid.h>
#include <vtkSTLReader.h>
#include <vtkSphereSource.h>
#include <vtkStringOutputWindow.h>
#include <vtkStructuredGrid.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLGenericDataObjectReader.h>
#include <vtkXMLPolyDataReader.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

namespace tableshade::cli
{
namespace
{
// The most cells a mesh the command makes may have: a procedural sphere's triangles, a
// structured dataset's surface quads.
constexpr double MaximumCells = 2.0e7;

// The reason in a VTK error or warning text, on one line: "ERROR: In file.cxx, line N\n
// vtkClass (0x...): reason\n" and "Generic Warning: In file.cxx, line N\nreason" give "reason".
std::string MessageText(std::string text)
{
  const std::size_t firstEnd = text.find('\n');
  if (firstEnd != std::string::npos && text.rfind(", line ", firstEnd) != std::string::npos)
  {
    text.erase(0, firstEnd + 1);
    const std::size_t origin = text.find(" (0x");
    const std::size_t reason = text.find("): ");
    if (origin != std::string::npos && reason != std::string::npos && origin < reason &&
        text.find_first_of(" \n") == origin)
    {
      text.erase(0, reason + 3);
    }
  }
  std::replace(text.begin(), text.end(), '\n', ' ');
  const std::size_t last = text.find_last_not_of(' ');
  text.erase(last == std::string::npos ? 0 : last + 1);
  return text;
}

// Takes what VTK prints while it lives, instead of printing it, so that ReadMesh can tell the
// warnings that leave a mesh with memory it never filled from those that only drop a part.
// VTK 9 also logs each warning to stderr before the output window shows it: that log is off
// meanwhile.
class ScopedOutputCapture
{
public:
  ScopedOutputCapture()
    : Previous(vtkOutputWindow::GetInstance())
    , PreviousVerbosity(vtkLogger::GetCurrentVerbosityCutoff())
  {
    vtkOutputWindow::SetInstance(this->Capture);
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  }
  ~ScopedOutputCapture()
  {
    vtkLogger::SetStderrVerbosity(this->PreviousVerbosity);
    vtkOutputWindow::SetInstance(this->Previous);
  }
  ScopedOutputCapture(const ScopedOutputCapture&) = delete;
  ScopedOutputCapture& operator=(const ScopedOutputCapture&) = delete;

  // The reasons of what was printed, one a message (VTK ends each with a blank line).
  std::vector<std::string> Messages()
  {
    std::vector<std::string> messages;
    const std::string text = this->Capture->GetOutput();
    for (std::size_t start = 0; start < text.size();)
    {
      const std::size_t end = std::min(text.find("\n\n", start), text.size());
      const std::string message = MessageText(text.substr(start, end - start));
      if (!message.empty())
      {
        messages.push_back(message);
      }
      start = end + 2;
    }
    return messages;
  }

private:
  vtkSmartPointer<vtkOutputWindow> Previous;
  vtkLogger::Verbosity PreviousVerbosity;
  vtkNew<vtkStringOutputWindow> Capture;
};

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
          self->message = MessageText(static_cast<const char*>(callData));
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

void CheckPointIds(vtkDataObject* data, const std::string& path)
{
  bool inRange = true;
  if (auto* mesh = vtkPolyData::SafeDownCast(data))
  {
    const vtkIdType points = mesh->GetNumberOfPoints();
    for (vtkCellArray* cells :
      { mesh->GetVerts(), mesh->GetLines(), mesh->GetPolys(), mesh->GetStrips() })
    {
      inRange = inRange && PointIdsInRange(cells, points);
    }
  }
  else if (auto* grid = vtkUnstructuredGrid::SafeDownCast(data))
  {
    inRange = PointIdsInRange(grid->GetCells(), grid->GetNumberOfPoints());
  }
  if (!inRange)
  {
    throw UsageError("cannot read '" + path + "': a cell names a point the file does not have");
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
  double cells[3];
  for (int i = 0; i < 3; ++i)
  {
    cells[i] = std::max(1.0, static_cast<double>(dimensions[i]) - 1.0);
  }
  const double quads = 2.0 * (cells[0] * cells[1] + cells[1] * cells[2] + cells[0] * cells[2]);
  if (quads > MaximumCells)
  {
    throw UsageError("cannot render '" + path + "': its surface would have " +
                     std::to_string(static_cast<long long>(quads)) +
                     " quads, more than the 20000000 cells the command renders");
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
  if (count.empty() || *end != '\0' || !(triangles >= 8.0) || triangles > MaximumCells)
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
    CheckPlyFile(path);
  }
  else if (extension == ".obj")
  {
    CheckObjFile(path);
  }
  else if (extension == ".vtk" || extension == ".vtp" || extension == ".vtu" ||
           extension == ".vti" || extension == ".vts" || extension == ".vtr")
  {
    CheckDeclaredCounts(path, extension != ".vtk");
  }
  else if (extension == ".stl")
  {
    CheckBinaryStl(path);
  }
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
    throw UsageError("cannot read '" + path + "': " + errors.message);
  }
  for (const std::string& message : printed)
  {
    // vtkDataReader warns so where a file holds less data than it declares, and keeps the
    // array at the declared size, unfilled.
    if (message.find("mismatch of datasize") != std::string::npos)
    {
      throw UsageError("cannot read '" + path + "': " + message);
    }
    std::cerr << "tableshade: warning: '" << path << "': " << message << "\n";
  }
  vtkDataObject* output = reader->GetOutputDataObject(0);
  CheckPointIds(output, path);
  vtkSmartPointer<vtkPolyData> mesh = vtkPolyData::SafeDownCast(output);
  if (!mesh)
  {
    vtkDataSet* dataset = vtkDataSet::SafeDownCast(output);
    if (dataset == nullptr)
    {
      throw UsageError("cannot read '" + path + "': it holds no dataset");
    }
    CheckSurfaceSize(dataset, path);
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
