// SPDX-License-Identifier: BSD-3-Clause
// tableshade: render meshes with the table-shading pass, compare images.
#include "Arguments.h"
#include "ImageDiff.h"
#include "InputError.h"
#include "PrintableText.h"
#include "RenderCommand.h"
#include "ReportCommand.h"

#include <vtkSMPTools.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <string>

#ifndef TABLESHADE_DATA_DIR
#define TABLESHADE_DATA_DIR "data"
#endif

namespace
{
void PrintUsage()
{
  std::printf(
    "usage: tableshade                       render the default scene to tableshade-default.png\n"
    "       tableshade render MESH [options] render a mesh (tableshade render --help)\n"
    "       tableshade diff A.png B.png [--max D] [--within1 P] [--background R,G,B]\n"
    "                       [--heatmap OUT.png] [--side-by-side OUT.png]\n"
    "                                        compare images: max channel difference (1/255),\n"
    "                                        %% of pixels within 1/255, PSNR; exit 1 past a "
    "limit;\n"
    "                                        pictures of where they differ (B the reference)\n"
    "       tableshade report DIR -o report.html\n"
    "                                        one HTML page of the image tests under DIR\n"
    "                                        (tableshade_add_image_test's results)\n"
    "\n"
    "Shading threads come from vtkSMPTools: VTK_SMP_BACKEND_IN_USE and VTK_SMP_MAX_THREADS\n"
    "(STDThread over all cores unless set).\n");
}

// The bundled mesh, found beside the installed program or in the source tree.
std::string DefaultMesh()
{
  const char* environment = std::getenv("TABLESHADE_DATA");
  const std::string directory = environment != nullptr ? environment : TABLESHADE_DATA_DIR;
  return directory + "/bunny.ply";
}
} // namespace

int main(int argc, char* argv[])
{
  // A file size limit then fails the write (EFBIG), which is reported, instead of killing.
  std::signal(SIGXFSZ, SIG_IGN);
  if (std::getenv("VTK_SMP_BACKEND_IN_USE") == nullptr)
  {
    // ParaView's VTK defaults to the sequential back end.
    vtkSMPTools::SetBackend("STDThread");
  }
  try
  {
    const std::string command = argc > 1 ? argv[1] : "";
    if (command == "-h" || command == "--help" || command == "help")
    {
      PrintUsage();
      return 0;
    }
    if (command == "diff")
    {
      return tableshade::cli::RunDiff(argc, argv, 2);
    }
    if (command == "report")
    {
      return tableshade::cli::RunReport(argc, argv, 2);
    }
    if (command == "render")
    {
      for (int i = 2; i < argc; ++i)
      {
        if (std::string(argv[i]) == "--help" || std::string(argv[i]) == "-h")
        {
          tableshade::cli::PrintRenderUsage();
          return 0;
        }
      }
      return tableshade::cli::RunRender(tableshade::cli::ParseRenderOptions(argc, argv, 2));
    }
    if (argc > 1)
    {
      throw tableshade::cli::UsageError(
        "unknown command '" + command + "' (see tableshade --help)");
    }
    tableshade::cli::RenderOptions options;
    options.mesh = DefaultMesh();
    options.output = "tableshade-default.png";
    options.lights = "kit";
    options.extraSphere = true;
    options.width = 1280;
    options.height = 720;
    options.azimuth = 20.0;
    options.elevation = 10.0;
    return tableshade::cli::RunRender(options);
  }
  catch (const tableshade::cli::UsageError& error)
  {
    std::fprintf(stderr, "tableshade: %s\n", tableshade::mesh::PrintableLine(error.what()).c_str());
    return 2;
  }
  catch (const tableshade::mesh::InputError& error)
  {
    std::fprintf(stderr, "tableshade: %s\n", tableshade::mesh::PrintableLine(error.what()).c_str());
    return 2;
  }
  catch (const std::bad_alloc&)
  {
    // VTK's arrays and Mesa's buffers throw it through the render of a window too large for
    // the memory.
    std::fprintf(stderr, "tableshade: out of memory\n");
    return 2;
  }
}
