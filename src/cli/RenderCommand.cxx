// SPDX-License-Identifier: BSD-3-Clause
#include "RenderCommand.h"

#include "Arguments.h"
#include "DisplayCheck.h"
#include "MeshReader.h"
#include "OutputFile.h"
#include "PrintableText.h"
#include "RgbImage.h"
#include "VtkMessages.h"

#include "vtkTableShadingPass.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkElevationFilter.h>
#include <vtkImageData.h>
#include <vtkLight.h>
#include <vtkLightKit.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <unistd.h>
#include <vector>

namespace tableshade::cli
{
using mesh::ErrorCatcher;
using mesh::PrintableLine;
using mesh::ReadMesh;
using mesh::ScopedOutputCapture;

namespace
{
double Median(std::vector<double> values)
{
  if (values.empty())
  {
    return 0.0;
  }
  std::sort(values.begin(), values.end());
  const std::size_t middle = values.size() / 2;
  return values.size() % 2 == 1 ? values[middle] : 0.5 * (values[middle - 1] + values[middle]);
}

void AddLights(vtkRenderer* renderer, const std::string& kind)
{
  renderer->AutomaticLightCreationOff();
  if (kind == "headlight")
  {
    vtkNew<vtkLight> light;
    light->SetLightTypeToHeadlight();
    renderer->AddLight(light);
  }
  else if (kind == "kit")
  {
    vtkNew<vtkLightKit> kit;
    kit->AddLightsToRenderer(renderer);
  }
  else if (kind == "spot")
  {
    // A positional spot light above and beside the camera, aimed at the focal point.
    vtkNew<vtkLight> spot;
    spot->SetLightTypeToCameraLight();
    spot->SetPositional(true);
    spot->SetPosition(0.15, 0.2, 1.0);
    spot->SetFocalPoint(0.0, 0.0, 0.0);
    spot->SetConeAngle(6.0);
    spot->SetExponent(2.0);
    spot->SetAttenuationValues(1.0, 0.0, 0.0);
    renderer->AddLight(spot);
    vtkNew<vtkLight> fill;
    fill->SetLightTypeToHeadlight();
    fill->SetIntensity(0.3);
    renderer->AddLight(fill);
  }
  else
  {
    // N camera lights on a 30-degree cone around the view direction, sharing unit intensity.
    const int count = std::stoi(kind);
    const double pi = 3.14159265358979323846;
    for (int i = 0; i < count; ++i)
    {
      const double around = 2.0 * pi * i / count;
      const double tilt = count == 1 ? 0.0 : pi / 6.0;
      vtkNew<vtkLight> light;
      light->SetLightTypeToCameraLight();
      light->SetPosition(
        std::sin(tilt) * std::cos(around), std::sin(tilt) * std::sin(around), std::cos(tilt));
      light->SetFocalPoint(0.0, 0.0, 0.0);
      light->SetIntensity(1.0 / count);
      light->SetColor(1.0, 1.0 - 0.3 * (i % 2), 1.0 - 0.3 * ((i + 1) % 2));
      renderer->AddLight(light);
    }
  }
}

vtkSmartPointer<vtkActor> MakeActor(vtkPolyData* mesh, const RenderOptions& options)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(mesh);
  if (!options.scalars.empty())
  {
    if (mesh->GetPointData()->GetArray(options.scalars.c_str()) == nullptr)
    {
      throw UsageError("no point array '" + options.scalars + "' in '" + options.mesh + "'");
    }
    mapper->ScalarVisibilityOn();
    mapper->SetScalarModeToUsePointFieldData();
    mapper->SelectColorArray(options.scalars.c_str());
    double range[2] = { options.range[0], options.range[1] };
    if (!options.hasRange)
    {
      mesh->GetPointData()->GetArray(options.scalars.c_str())->GetRange(range, 0);
    }
    mapper->SetScalarRange(range);
  }
  else
  {
    mapper->ScalarVisibilityOff();
  }
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  vtkProperty* property = actor->GetProperty();
  property->SetColor(options.color[0], options.color[1], options.color[2]);
  property->SetAmbient(options.ambient);
  property->SetDiffuse(options.diffuse);
  property->SetSpecular(options.specular);
  property->SetSpecularPower(options.specularPower);
  return actor;
}

// A sphere beside or in front of the mesh, for multi-actor and translucency scenes.
vtkSmartPointer<vtkActor> MakeSphere(const double bounds[6], bool inFront, double opacity)
{
  const double size =
    std::max({ bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4] });
  const double center[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
    0.5 * (bounds[4] + bounds[5]) };
  vtkNew<vtkSphereSource> source;
  source->SetThetaResolution(64);
  source->SetPhiResolution(32);
  source->SetRadius(0.3 * size);
  if (inFront)
  {
    source->SetCenter(center[0], center[1], bounds[5] + 0.35 * size);
  }
  else
  {
    source->SetCenter(bounds[1] + 0.35 * size, center[1], center[2]);
  }
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(source->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  vtkProperty* property = actor->GetProperty();
  property->SetColor(inFront ? 0.6 : 0.25, inFront ? 0.8 : 0.45, 0.95);
  property->SetAmbient(0.15);
  property->SetDiffuse(0.7);
  property->SetSpecular(0.8);
  property->SetSpecularPower(inFront ? 60.0 : 96.0);
  property->SetOpacity(inFront ? opacity : 1.0);
  return actor;
}

// The window's pixels as a PNG (WritePng). They come in a new[] buffer: where the memory runs
// out that throws std::bad_alloc, which main reports, where vtkWindowToImageFilter's
// allocation aborts the process.
void WriteWindow(vtkRenderWindow* window, const std::string& path)
{
  const int* size = window->GetSize();
  const vtkIdType values = static_cast<vtkIdType>(size[0]) * size[1] * 3;
  vtkNew<vtkUnsignedCharArray> pixels;
  pixels->SetNumberOfComponents(3);
  pixels->SetArray(window->GetPixelData(0, 0, size[0] - 1, size[1] - 1, 0), values, 0,
    vtkAbstractArray::VTK_DATA_ARRAY_DELETE);
  vtkNew<vtkImageData> image;
  image->SetDimensions(size[0], size[1], 1);
  image->GetPointData()->SetScalars(pixels);
  WritePng(image, path);
}

// The pass's figures of its last frame, for tests that must know the pass did shade.
void WriteStats(vtkTableShadingPass* pass, const std::string& path)
{
  const int* region = pass->GetLastShadedRegion();
  const std::string text = "covered " + std::to_string(pass->GetLastCoveredPixels()) + "\nlit " +
    std::to_string(pass->GetLastLitPixels()) + "\nregion " + std::to_string(region[0]) + " " +
    std::to_string(region[1]) + " " + std::to_string(region[2]) + " " + std::to_string(region[3]) +
    "\nmultisamples " + std::to_string(pass->GetLastMultisamples()) + "\nread_back_bytes " +
    std::to_string(pass->GetLastReadBackBytes()) + "\nedge_read_back_bytes " +
    std::to_string(pass->GetLastEdgeReadBackBytes()) + "\nedge_pixels " +
    std::to_string(pass->GetLastEdgePixels()) + "\n";
  WriteFileAtomically(OutputTarget(path), path, text.data(), text.size());
}

std::string AbsolutePath(const std::string& path)
{
  if (!path.empty() && path[0] == '/')
  {
    return path;
  }
  std::vector<char> buffer(4096);
  if (getcwd(buffer.data(), buffer.size()) == nullptr)
  {
    return path;
  }
  return std::string(buffer.data()) + "/" + path;
}
} // namespace

void PrintRenderUsage()
{
  std::printf(
    "usage: tableshade render MESH [-o OUT.png] [options]\n"
    "\n"
    "MESH: .vtp .vtk .ply .stl .obj (or .vtu .vti .vts .vtr, whose surface is taken). A mesh\n"
    "without point normals gets them from vtkPolyDataNormals (point normals, splitting off,\n"
    "consistent polygon ordering). MESH sphere:N is a procedural UV sphere of about N triangles.\n"
    "\n"
    "  -o PATH                  output PNG (default tableshade.png)\n"
    "  --size WxH               window size (default 960x540)\n"
    "  --azimuth DEG            camera azimuth after resetting the camera (default 0)\n"
    "  --elevation DEG          camera elevation after resetting the camera (default 0)\n"
    "  --zoom F                 camera zoom after resetting the camera (default 1)\n"
    "  --parallel               parallel projection\n"
    "  --color R,G,B            surface color, 0..1 (default 0.85,0.78,0.62)\n"
    "  --ambient A --diffuse D --specular S   coefficients, 0..1 (0.1, 0.8, 0.5)\n"
    "  --specular-power N       0..128 (default 30)\n"
    "  --background R,G,B       0..1 (default 0.1,0.12,0.18)\n"
    "  --lights L               headlight (default), kit (vtkLightKit), spot (a positional\n"
    "                           spot light and a dim headlight), or N camera lights 1..64\n"
    "  --scalars ARRAY          color by a point array; --range LO,HI (default: its range)\n"
    "  --elevation-scalars      add an 'Elevation' point array (vtkElevationFilter, along y)\n"
    "  --extra-sphere           a second actor, a sphere beside the mesh\n"
    "  --glass OPACITY          a translucent sphere in front of the mesh (0 < OPACITY < 1)\n"
    "  --model halfway|reflection|vtk   specular vector (default halfway, the patent's;\n"
    "                           vtk: as VTK shades, halfway and infinite viewer with a lone\n"
    "                           headlight, reflection and local viewer otherwise)\n"
    "  --viewer local|infinite  vector to the viewer (default local)\n"
    "  --table-resolution R     intervals per table row, 16..65536 (default 1024)\n"
    "  --multisamples N         the window's multisamples, 0..16 (default: VTK's, 8 where\n"
    "                           the GL offers them)\n"
    "  --native                 VTK's own shading instead of the pass\n"
    "  --stats PATH             write what the pass shaded in the written frame: lines\n"
    "                           'covered N', 'lit N' (pixels), 'region X Y W H',\n"
    "                           'multisamples N', 'read_back_bytes N',\n"
    "                           'edge_read_back_bytes N' and 'edge_pixels N'\n"
    "  --frames N               render N frames and print median times (default 1)\n"
    "  --compare                with --frames N: N frames of the pass and N of VTK's own\n"
    "                           shading in one process, in turn; medians and the median\n"
    "                           of the N per-pair ratios (the PNG is the pass's)\n");
}

RenderOptions ParseRenderOptions(int argc, char** argv, int first)
{
  RenderOptions options;
  ArgumentCursor cursor(argc, argv, first);
  while (!cursor.Done())
  {
    const std::string argument = cursor.Next();
    if (argument == "-o" || argument == "--output")
    {
      options.output = cursor.Value(argument);
    }
    else if (argument == "--size")
    {
      const auto size = ParseSize(argument, cursor.Value(argument));
      options.width = size[0];
      options.height = size[1];
    }
    else if (argument == "--azimuth")
    {
      options.azimuth = ParseNumber(argument, cursor.Value(argument), -360.0, 360.0);
    }
    else if (argument == "--elevation")
    {
      options.elevation = ParseNumber(argument, cursor.Value(argument), -89.0, 89.0);
    }
    else if (argument == "--zoom")
    {
      options.zoom = ParseNumber(argument, cursor.Value(argument), 0.01, 100.0);
    }
    else if (argument == "--parallel")
    {
      options.parallel = true;
    }
    else if (argument == "--color")
    {
      options.color = ParseTriple(argument, cursor.Value(argument), 0.0, 1.0);
    }
    else if (argument == "--background")
    {
      options.background = ParseTriple(argument, cursor.Value(argument), 0.0, 1.0);
    }
    else if (argument == "--ambient")
    {
      options.ambient = ParseNumber(argument, cursor.Value(argument), 0.0, 1.0);
    }
    else if (argument == "--diffuse")
    {
      options.diffuse = ParseNumber(argument, cursor.Value(argument), 0.0, 1.0);
    }
    else if (argument == "--specular")
    {
      options.specular = ParseNumber(argument, cursor.Value(argument), 0.0, 1.0);
    }
    else if (argument == "--specular-power")
    {
      options.specularPower = ParseNumber(argument, cursor.Value(argument), 0.0, 128.0);
    }
    else if (argument == "--lights")
    {
      options.lights = cursor.Value(argument);
      if (options.lights != "headlight" && options.lights != "kit" && options.lights != "spot")
      {
        options.lights = std::to_string(ParseInteger(argument, options.lights, 1, 64));
      }
    }
    else if (argument == "--scalars")
    {
      options.scalars = cursor.Value(argument);
    }
    else if (argument == "--range")
    {
      options.range = ParsePair(argument, cursor.Value(argument));
      options.hasRange = true;
    }
    else if (argument == "--elevation-scalars")
    {
      options.addElevation = true;
    }
    else if (argument == "--extra-sphere")
    {
      options.extraSphere = true;
    }
    else if (argument == "--glass")
    {
      options.glassOpacity = ParseNumber(argument, cursor.Value(argument), 0.01, 0.99);
    }
    else if (argument == "--model")
    {
      options.model = cursor.Value(argument);
      if (options.model != "halfway" && options.model != "reflection" && options.model != "vtk")
      {
        throw UsageError(
          "bad --model '" + options.model + "': expected halfway, reflection or vtk");
      }
    }
    else if (argument == "--viewer")
    {
      options.viewer = cursor.Value(argument);
      if (options.viewer != "local" && options.viewer != "infinite")
      {
        throw UsageError("bad --viewer '" + options.viewer + "': expected local or infinite");
      }
    }
    else if (argument == "--table-resolution")
    {
      options.tableResolution = ParseInteger(argument, cursor.Value(argument), 16, 65536);
    }
    else if (argument == "--multisamples")
    {
      options.multiSamples = ParseInteger(argument, cursor.Value(argument), 0, 16);
    }
    else if (argument == "--native")
    {
      options.native = true;
    }
    else if (argument == "--stats")
    {
      options.stats = cursor.Value(argument);
    }
    else if (argument == "--compare")
    {
      options.compare = true;
    }
    else if (argument == "--frames")
    {
      options.frames = ParseInteger(argument, cursor.Value(argument), 1, 100000);
    }
    else if (!argument.empty() && argument[0] == '-')
    {
      throw UsageError("unknown option '" + argument + "' (see tableshade render --help)");
    }
    else if (options.mesh.empty())
    {
      options.mesh = argument;
    }
    else
    {
      throw UsageError("unexpected argument '" + argument + "': one mesh only");
    }
  }
  if (options.mesh.empty())
  {
    throw UsageError("render needs a mesh file (see tableshade render --help)");
  }
  if (options.compare && options.native)
  {
    throw UsageError("--compare already renders VTK's own shading: drop --native");
  }
  if (!options.stats.empty() && options.native)
  {
    throw UsageError("--stats reports the pass's figures: drop --native");
  }
  return options;
}

namespace
{
// One window showing the scene, shaded by `pass`, or by VTK itself where it is null.
vtkSmartPointer<vtkRenderWindow> MakeWindow(
  vtkPolyData* mesh, const RenderOptions& options, vtkTableShadingPass* pass)
{
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(options.background[0], options.background[1], options.background[2]);
  renderer->AddActor(MakeActor(mesh, options));
  double bounds[6];
  mesh->GetBounds(bounds);
  if (options.extraSphere)
  {
    renderer->AddActor(MakeSphere(bounds, false, 1.0));
  }
  if (options.glassOpacity > 0.0)
  {
    renderer->AddActor(MakeSphere(bounds, true, options.glassOpacity));
  }
  AddLights(renderer, options.lights);
  if (pass != nullptr)
  {
    renderer->SetPass(pass);
  }

  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  window->SetOffScreenRendering(1);
  if (options.multiSamples >= 0)
  {
    window->SetMultiSamples(options.multiSamples);
  }
  window->SetSize(options.width, options.height);
  window->AddRenderer(renderer);

  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetParallelProjection(options.parallel);
  renderer->ResetCamera();
  camera->Azimuth(options.azimuth);
  camera->Elevation(options.elevation);
  camera->OrthogonalizeViewUp();
  camera->Zoom(options.zoom);
  renderer->ResetCameraClippingRange();
  return window;
}

double TimedFrame(vtkRenderWindow* window)
{
  const auto start = std::chrono::steady_clock::now();
  window->Render();
  window->WaitForCompletion();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
    .count();
}

struct StageTimes
{
  std::vector<double> stages[4];

  void Add(vtkTableShadingPass* pass)
  {
    this->stages[0].push_back(pass->GetLastGBufferTime());
    this->stages[1].push_back(pass->GetLastReadBackTime());
    this->stages[2].push_back(pass->GetLastShadeTime());
    this->stages[3].push_back(pass->GetLastCompositeTime());
  }
  void Print(vtkTableShadingPass* pass) const
  {
    const int* region = pass->GetLastShadedRegion();
    std::fprintf(stderr,
      " (G-buffer %.2f, read-back %.2f, shade %.2f, composite %.2f; %lld pixels covered in a "
      "%dx%d region)",
      Median(this->stages[0]), Median(this->stages[1]), Median(this->stages[2]),
      Median(this->stages[3]), static_cast<long long>(pass->GetLastCoveredPixels()), region[2],
      region[3]);
  }
};

// The pass's window and VTK's own, in one process, a frame of each in turn (which goes first
// alternates): both see the same machine, and each pair gives one ratio.
void CompareFrames(vtkRenderWindow* passWindow, vtkRenderWindow* nativeWindow,
  vtkTableShadingPass* pass, const RenderOptions& options)
{
  std::vector<double> passTimes;
  std::vector<double> nativeTimes;
  std::vector<double> ratios;
  StageTimes stages;
  for (int frame = 0; frame < options.frames; ++frame)
  {
    double passTime = 0.0;
    double nativeTime = 0.0;
    if (frame % 2 == 0)
    {
      passTime = TimedFrame(passWindow);
      nativeTime = TimedFrame(nativeWindow);
    }
    else
    {
      nativeTime = TimedFrame(nativeWindow);
      passTime = TimedFrame(passWindow);
    }
    stages.Add(pass);
    passTimes.push_back(passTime);
    nativeTimes.push_back(nativeTime);
    ratios.push_back(passTime / nativeTime);
  }
  std::fprintf(stderr,
    "compare %dx%d, %d frame pairs: pass median frame %.2f ms, native median frame %.2f ms, "
    "median ratio %.3f",
    options.width, options.height, options.frames, Median(passTimes), Median(nativeTimes),
    Median(ratios));
  stages.Print(pass);
  std::fprintf(stderr, "\n");
}
} // namespace

int RunRender(const RenderOptions& options)
{
  // Before anything is read: outputs that must not be replaced are refused (OutputTarget).
  OutputTarget(options.output);
  if (!options.stats.empty())
  {
    RefuseSameOutputs(options.output, options.stats);
  }
  if (options.mesh.rfind("sphere:", 0) != 0)
  {
    RefuseOutputOverInput(options.output, options.mesh);
    if (!options.stats.empty())
    {
      RefuseOutputOverInput(options.stats, options.mesh);
    }
  }
  CheckDisplay();
  vtkSmartPointer<vtkPolyData> mesh = ReadMesh(options.mesh);
  if (options.addElevation)
  {
    double bounds[6];
    mesh->GetBounds(bounds);
    vtkNew<vtkElevationFilter> elevation;
    elevation->SetInputData(mesh);
    elevation->SetLowPoint(0.0, bounds[2], 0.0);
    // A mesh flat in y gets 0 everywhere: vtkElevationFilter reports an error for a zero-length
    // direction and takes z instead.
    elevation->SetHighPoint(
      0.0, bounds[3] > bounds[2] ? bounds[3] : bounds[2] + std::max(1.0, std::abs(bounds[2])), 0.0);
    elevation->Update();
    mesh = vtkPolyData::SafeDownCast(elevation->GetOutput());
  }

  vtkNew<vtkTableShadingPass> pass;
  pass->SetSpecularModel(options.model == "reflection" ? vtkTableShadingPass::REFLECTION
      : options.model == "vtk"                         ? vtkTableShadingPass::AS_VTK
                                                       : vtkTableShadingPass::HALFWAY);
  pass->SetLocalViewer(options.viewer == "local");
  pass->SetTableResolution(options.tableResolution);
  vtkSmartPointer<vtkRenderWindow> window =
    MakeWindow(mesh, options, options.native ? nullptr : pass.Get());
  // The pass reports what keeps it from drawing (a G-buffer it cannot allocate) as an error.
  ErrorCatcher passErrors;
  passErrors.Watch(pass.Get());

  // VTK's messages while rendering are held back: where the pass cannot draw, its error alone
  // is printed, not the GL errors VTK logged on the way; otherwise they follow as warnings.
  std::vector<double> frameTimes;
  StageTimes stages;
  std::vector<std::string> messages;
  {
    ScopedOutputCapture capture;
    if (options.compare)
    {
      vtkSmartPointer<vtkRenderWindow> nativeWindow = MakeWindow(mesh, options, nullptr);
      CompareFrames(window, nativeWindow, pass, options);
    }
    else
    {
      for (int frame = 0; frame < options.frames; ++frame)
      {
        frameTimes.push_back(TimedFrame(window));
        stages.Add(pass);
      }
    }
    // The frame written, rendered apart as vtkWindowToImageFilter did before (its images are
    // the baselines').
    window->Render();
    messages = capture.Messages();
  }
  if (!passErrors.message.empty())
  {
    throw UsageError("cannot render at " + std::to_string(options.width) + "x" +
      std::to_string(options.height) + ": " + passErrors.message);
  }
  for (const std::string& message : messages)
  {
    std::fprintf(stderr, "tableshade: warning: %s\n", PrintableLine(message).c_str());
  }
  if (!options.compare && options.frames > 1)
  {
    std::fprintf(stderr, "%s %dx%d, %d frames: median frame %.2f ms",
      options.native ? "native" : "pass", options.width, options.height, options.frames,
      Median(frameTimes));
    if (!options.native)
    {
      stages.Print(pass);
    }
    std::fprintf(stderr, "\n");
  }
  WriteWindow(window, options.output);
  if (!options.stats.empty())
  {
    WriteStats(pass, options.stats);
  }
  std::printf("%s\n", AbsolutePath(options.output).c_str());
  return 0;
}

} // namespace tableshade::cli
