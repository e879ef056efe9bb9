// SPDX-License-Identifier: BSD-3-Clause
// Internal to TableShade::Rendering: the code that makes VTK's polygonal mappers write the
// G-buffer (GBufferPacking.h) in the same draw as the ambient color.
#ifndef TABLESHADE_GBUFFER_SHADERS_H
#define TABLESHADE_GBUFFER_SHADERS_H

#include <string>

namespace tableshade::rendering
{

/// G-buffer color attachments, in the order the fragment shader writes them: the integer
/// texels of GBufferPacking.h, which the read-back copies into the FrameBuffer as they are.
enum GBufferTarget : unsigned int
{
  SurfaceTarget = 0, // RGBA32UI
  FlagsTarget,       // R32UI: row, flags and frame tag, which mark the covered pixels
  DepthWordTarget,   // R32UI: depth, read back only when the shading reads it (ReadsDepth)
  TargetCount
};

/// What WriteGBuffer may do beyond the rewrite every shader gets.
struct GBufferShaderOptions
{
  /// The prop carries code of the application's own (its vtkShaderProperty): the rewrites that
  /// read VTK's generated code to change it (per-vertex material, alpha test) stand aside.
  bool userCode = false;
  /// The mesh has few vertices against the viewport's pixels: the material's colors, where
  /// VTK takes them from uniforms alone, are packed once a vertex instead of once a fragment.
  bool fewVertices = false;
  /// The prop is drawn in the pass's own opaque step with nothing forced opaque: VTK's alpha
  /// test is dropped where it cannot fire.
  bool dropAlphaTest = false;
};

/// The start of a fragment shader that writes integer outputs at explicit locations: VTK's
/// system declarations and what GLSL 1.50 and GLSL ES 3.00 need for them.
const char* IntegerOutputsPrelude();

/// Before VTK substitutes its own code: marks where the G-buffer code goes in a polygonal
/// mapper's fragment shader.
void MarkGBufferSites(std::string& fragmentShader);

/// After VTK's substitutions: the fragment shader writes the G-buffer's targets; VTK's own
/// color becomes the packed ambient term (or, unlit, the whole color).
void WriteGBuffer(std::string& vertexShader, const std::string& geometryShader,
  std::string& fragmentShader, const GBufferShaderOptions& options);

} // namespace tableshade::rendering

#endif
