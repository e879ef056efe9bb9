// SPDX-License-Identifier: BSD-3-Clause
// tableshade: the command-line front end of TableShade.
#include "ShadingKernel.h"
#include "SyntheticScene.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

namespace
{
constexpr const char* DefaultOutput = "tableshade-default.png";

void PrintUsage(std::FILE* stream)
{
  std::fprintf(stream,
    "usage: tableshade [synthetic] [-o OUT.png] [--size WxH] [--threads N]\n"
    "\n"
    "With no arguments, shades the bundled default scene and writes %s in the\n"
    "current directory, then prints its path.\n"
    "\n"
    "  synthetic     shade a G-buffer of spheres ray-cast on the CPU (no GPU, no mesh)\n"
    "  -o PATH       output PNG (default %s)\n"
    "  --size WxH    image size in pixels (default 960x540)\n"
    "  --threads N   shading threads (default: all cores)\n",
    DefaultOutput, DefaultOutput);
}

[[noreturn]] void Fail(const std::string& message)
{
  std::fprintf(stderr, "tableshade: %s\n", message.c_str());
  std::exit(2);
}

bool ParseSize(const std::string& text, int& width, int& height)
{
  char separator = 0;
  char trailing = 0;
  return std::sscanf(text.c_str(), "%d%c%d%c", &width, &separator, &height, &trailing) == 3 &&
    (separator == 'x' || separator == 'X') && width > 0 && height > 0 && width <= 16384 &&
    height <= 16384;
}

// Writes the frame's output planes as an 8-bit RGB PNG; no file is left behind on failure.
void WritePng(const tableshade::FrameBuffer& frame, const std::string& path)
{
  {
    std::ofstream probe(path, std::ios::binary | std::ios::app);
    if (!probe)
    {
      Fail("cannot write '" + path + "'");
    }
  }
  vtkNew<vtkImageData> image;
  image->SetDimensions(frame.Width(), frame.Height(), 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* pixels = static_cast<unsigned char*>(image->GetScalarPointer());
  const tableshade::Plane planes[3] = { tableshade::Plane::OutputR, tableshade::Plane::OutputG,
    tableshade::Plane::OutputB };
  for (std::size_t i = 0; i < frame.PixelCount(); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      pixels[3 * i + c] =
        static_cast<unsigned char>(std::lround(frame.Data(planes[c])[i] * 255.0f));
    }
  }
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(image);
  writer->Write();
  if (writer->GetErrorCode() != 0)
  {
    std::remove(path.c_str());
    Fail("cannot write '" + path + "'");
  }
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

int main(int argc, char* argv[])
{
  std::string output = DefaultOutput;
  int width = 960;
  int height = 540;
  int threads = 0;
  for (int i = 1; i < argc; ++i)
  {
    const std::string argument = argv[i];
    const auto value = [&]() -> std::string
    {
      if (i + 1 >= argc)
      {
        Fail("option " + argument + " needs a value");
      }
      return argv[++i];
    };
    if (argument == "-h" || argument == "--help")
    {
      PrintUsage(stdout);
      return 0;
    }
    else if (argument == "synthetic")
    {
    }
    else if (argument == "-o" || argument == "--output")
    {
      output = value();
    }
    else if (argument == "--size")
    {
      const std::string size = value();
      if (!ParseSize(size, width, height))
      {
        Fail("bad --size '" + size + "': expected WxH, each 1..16384");
      }
    }
    else if (argument == "--threads")
    {
      const std::string count = value();
      char* end = nullptr;
      const long parsed = std::strtol(count.c_str(), &end, 10);
      if (end == count.c_str() || *end != '\0' || parsed < 1 || parsed > 1024)
      {
        Fail("bad --threads '" + count + "': expected 1..1024");
      }
      threads = static_cast<int>(parsed);
    }
    else
    {
      Fail("unknown argument '" + argument + "' (see tableshade --help)");
    }
  }

  tableshade::FrameBuffer frame;
  frame.Resize(width, height);
  const tableshade::SyntheticScene scene = tableshade::MakeSphereScene(frame);
  tableshade::ShadingKernel kernel;
  kernel.Prepare(frame, scene.lights, tableshade::ShadingSettings{}, scene.view);
  tableshade::ThreadPool pool(threads);
  kernel.Shade(frame, pool);
  WritePng(frame, output);
  std::printf("%s\n", AbsolutePath(output).c_str());
  return 0;
}
