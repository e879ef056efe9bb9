// SPDX-License-Identifier: BSD-3-Clause
#ifndef TABLESHADE_CLI_RENDER_COMMAND_H
#define TABLESHADE_CLI_RENDER_COMMAND_H

#include <array>
#include <string>

namespace tableshade::cli
{

struct RenderOptions
{
  std::string mesh;
  std::string output = "tableshade.png";
  int width = 960;
  int height = 540;
  double azimuth = 0.0;
  double elevation = 0.0;
  double zoom = 1.0;
  std::array<double, 3> color{ 0.85, 0.78, 0.62 };
  double ambient = 0.1;
  double diffuse = 0.8;
  double specular = 0.5;
  double specularPower = 30.0;
  std::array<double, 3> background{ 0.1, 0.12, 0.18 };
  /// "headlight", "kit", "spot" or a count of camera lights.
  std::string lights = "headlight";
  std::string scalars;
  bool hasRange = false;
  std::array<double, 2> range{ 0.0, 1.0 };
  bool addElevation = false;
  bool extraSphere = false;
  double glassOpacity = 0.0;
  bool parallel = false;
  std::string model = "halfway";
  std::string viewer = "local";
  bool native = false;
  /// Time the pass against VTK's own shading, frame pairs in one process.
  bool compare = false;
  int frames = 1;
  int tableResolution = 1024;
  /// The window's multisamples; -1 leaves VTK's default (8 where the GL offers them).
  int multiSamples = -1;
  /// Where to write what the pass shaded in the written frame (WriteStats), or "".
  std::string stats;
};

/// Parses `tableshade render` arguments from argv[first]; throws UsageError.
RenderOptions ParseRenderOptions(int argc, char** argv, int first);
/// Renders and writes the PNG; prints the output's path (and stage medians with frames > 1).
int RunRender(const RenderOptions& options);
void PrintRenderUsage();

} // namespace tableshade::cli

#endif
