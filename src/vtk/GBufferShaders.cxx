// SPDX-License-Identifier: BSD-3-Clause
#include "GBufferShaders.h"

#include "GBufferPacking.h"

#include "vtkShaderProgram.h"

#include <algorithm>
#include <cstring>
#include <iterator>
#include <string>

namespace tableshade::rendering
{
namespace
{
// GLSL 1.50 has integer outputs but no layout locations, and VTK binds only its own vec4
// outputs; GLSL ES 3.00 and GLSL 3.30 have the locations built in. In GLSL ES 3.00 a fragment
// shader's integers are mediump unless declared otherwise (VTK declares only floats and
// samplers), too few bits for the packed 32-bit words; highp is required of every ES 3.0
// fragment stage.
const char* const PackingExtension = R"(//VTK::System::Dec
#if __VERSION__ < 330 && !defined(GL_ES)
#extension GL_ARB_explicit_attrib_location : require
#extension GL_ARB_shader_bit_encoding : require
#endif
#ifdef GL_ES
precision highp int;
#endif
)";

// A color packed as GBufferPacking.h holds it; in the fragment stage, and in the vertex stage
// where the material is uniform (PackMaterialPerVertex).
const char* const ColorPacking = R"(
uint tableColor12(float v)
{
  return uint(clamp(v, 0.0, 1.0) * 4095.0 + 0.5);
}
// r | g << 12 | (b >> 4) << 24, and the low 4 bits of b.
uvec2 tableTriple(vec3 c)
{
  uint b = tableColor12(c.b);
  return uvec2(tableColor12(c.r) | (tableColor12(c.g) << 12u) | ((b >> 4u) << 24u), b & 15u);
}
// Whether a material's three colors lie in [0, 1], all that the 12-bit colors hold.
bool tableInUnitRange(vec3 a, vec3 d, vec3 s)
{
  return all(greaterThanEqual(min(min(a, d), s), vec3(0.0))) &&
    all(lessThanEqual(max(max(a, d), s), vec3(1.0)));
}
)";

// Writes the G-buffer in the layout of GBufferPacking.h; the two must agree. VTK's own writes to
// gl_FragData land in tableVtkColor instead (its code keeps working, e.g. its alpha discard).
const char* const PackingDeclarations = R"(
layout(location = 0) out uvec4 tableSurface;
layout(location = 1) out uint tableFlags;
layout(location = 2) out uint tableDepthWord;
vec4 tableVtkColor[2];
uniform int tableRowFront;
uniform int tableRowBack;
uniform int tableFrameTag;
uint tableSnorm16(float v)
{
  return uint(int(floor(clamp(v, -1.0, 1.0) * 32767.0 + 0.5))) & 0xFFFFu;
}
uint tableCovered()
{
  return uint(tableFrameTag) << 28u;
}
uint tableOctahedral(vec3 n)
{
  vec2 p = n.xy / max(abs(n.x) + abs(n.y) + abs(n.z), 1e-30);
  if (n.z < 0.0)
  {
    p = (1.0 - abs(p.yx)) * vec2(p.x >= 0.0 ? 1.0 : -1.0, p.y >= 0.0 ? 1.0 : -1.0);
  }
  return tableSnorm16(p.x) | (tableSnorm16(p.y) << 16u);
}
)";

const char* const PackLit = R"(
  {
    vec3 tableModulation = //VTK::TableShade::Modulation;
    float tableL1 = abs(normalVCVSOutput.x) + abs(normalVCVSOutput.y) + abs(normalVCVSOutput.z);
    bool tableLit = tableL1 > 0.0 && !isinf(tableL1) && !isnan(tableL1);
    //VTK::TableShade::Material
    int tableRowField = gl_FrontFacing ? tableRowFront : tableRowBack;
    uint tableRow = uint(max(tableRowField, 0)) & 4095u;
    bool tableAside = !tableInRange || tableRowField < 0;
    //VTK::TableShade::Sprite
    tableSurface = uvec4(tableOctahedral(//VTK::TableShade::Normal), tableA.x, tableD.x, tableS.x);
    tableFlags = tableRow | tableCovered() | (tableLit ? 8192u : 0u) | (tableA.y << 16u) |
      (tableD.y << 20u) | (tableS.y << 24u);
    tableDepthWord = floatBitsToUint(//VTK::TableShade::ViewZ);
    if (tableAside)
    {
      // VTK's own color, as its shader computed it, unlit.
      uvec2 tableOwn = tableTriple(tableVtkColor[0].rgb);
      tableSurface = uvec4(0u, tableOwn.x, 0u, 0u);
      tableFlags = tableCovered() | (tableOwn.y << 16u);
    }
  }
)";

// Colors beyond [0, 1] (vertex colors that a multisampled edge pixel extrapolates past its
// triangle, or a property's colors over 1, which VTK does not clamp) are lit by VTK before it
// clamps: such a fragment steps aside (tableInRange false), as the G-buffer's 12-bit colors hold
// [0, 1] only.
const char* const FragmentMaterial = R"(vec3 tableAmbient = ambientColor * tableModulation;
    vec3 tableDiffuse = diffuseColor * tableModulation;
    vec3 tableSpecular = specularColor * tableModulation;
    bool tableInRange = tableInUnitRange(tableAmbient, tableDiffuse, tableSpecular);
    uvec2 tableA = tableTriple(tableAmbient);
    uvec2 tableD = tableTriple(tableDiffuse);
    uvec2 tableS = tableTriple(tableSpecular);)";

// The same words from the vertex stage, as the uniforms' values are the same for every vertex.
// Bit 12 of the last word: a color beyond [0, 1] (the material's colors are not clamped by VTK).
const char* const VertexMaterial = R"(bool tableInRange = (tableMaterial.w & 4096u) == 0u;
    uvec2 tableA = uvec2(tableMaterial.x, tableMaterial.w & 15u);
    uvec2 tableD = uvec2(tableMaterial.y, (tableMaterial.w >> 4u) & 15u);
    uvec2 tableS = uvec2(tableMaterial.z, (tableMaterial.w >> 8u) & 15u);)";

const char* const VertexMaterialDeclarations = R"(
uniform float ambientIntensity;
uniform vec3 ambientColorUniform;
uniform float diffuseIntensity;
uniform vec3 diffuseColorUniform;
uniform float specularIntensity;
uniform vec3 specularColorUniform;
flat out uvec4 tableMaterial;
)";

const char* const VertexMaterialImpl = R"(
  {
    vec3 tableAmbient = ambientIntensity * ambientColorUniform;
    vec3 tableDiffuse = diffuseIntensity * diffuseColorUniform;
    vec3 tableSpecular = specularIntensity * specularColorUniform;
    bool tableInRange = tableInUnitRange(tableAmbient, tableDiffuse, tableSpecular);
    uvec2 tableA = tableTriple(tableAmbient);
    uvec2 tableD = tableTriple(tableDiffuse);
    uvec2 tableS = tableTriple(tableSpecular);
    tableMaterial = uvec4(tableA.x, tableD.x, tableS.x,
      tableA.y | (tableD.y << 4u) | (tableS.y << 8u) | (tableInRange ? 0u : 4096u));
  }
)";

// Unlit fragments keep VTK's color as their "ambient", without a normal or a material.
const char* const PackUnlit = R"(
  {
    uvec2 tableA = tableTriple(tableVtkColor[0].rgb);
    tableSurface = uvec4(0u, tableA.x, 0u, 0u);
    tableFlags = tableCovered() | (tableA.y << 16u);
    tableDepthWord = floatBitsToUint(//VTK::TableShade::ViewZ);
  }
)";

// VTK's fragment shaders end in an alpha test, which discards a fragment whose alpha is not
// positive. A shader that can discard has its depth tested after it runs, so llvmpipe runs it
// on hidden fragments too. In the opaque step the test cannot fire: VTK draws a prop there
// only when its opacity and its colors' alphas are 1 (composite blocks included), unless the
// actor is forced opaque. The test is then dropped where the alpha is one VTK computes so.
const char* const AlphaTest = "if (gl_FragData[0].a <= 0.0)\n    {\n    discard;\n    }";

std::size_t Occurrences(const std::string& text, const char* pattern)
{
  std::size_t count = 0;
  for (std::size_t at = text.find(pattern); at != std::string::npos;
       at = text.find(pattern, at + 1))
  {
    ++count;
  }
  return count;
}

// The opacity as VTK's mapper computes it: the material's alone, or times the alpha of the
// scalar colors (per vertex, or from its color texture); a mapper whose colors are not all
// opaque is drawn in the translucent step
// (PassBehaviour.ScalarColorsWithTransparentValuesStayAsVtkDrawsThem).
const char* const OpaqueStepAlphas[] = { "float opacity = opacityUniform;",
  "float opacity = opacityUniform * vertexColorVSOutput.a;",
  "float opacity = opacityUniform * texColor.a;" };

void DropAlphaTestOfOpaqueProps(std::string& fragmentShader)
{
  // The opacity is set once; the color is written once, with that alpha, and read only by the
  // test (no texture or other step changes it).
  const bool opaqueAlpha = std::any_of(std::begin(OpaqueStepAlphas), std::end(OpaqueStepAlphas),
                             [&fragmentShader](const char* alpha)
                             { return fragmentShader.find(alpha) != std::string::npos; }) &&
    Occurrences(fragmentShader, "opacity =") == 1 &&
    Occurrences(fragmentShader, "opacity *=") == 0 &&
    Occurrences(fragmentShader, "gl_FragData[0]") == 2 &&
    Occurrences(fragmentShader, ", opacity);") == 1;
  const std::size_t test = fragmentShader.find(AlphaTest);
  if (opaqueAlpha && test != std::string::npos)
  {
    fragmentShader.replace(test, std::strlen(AlphaTest), "// alpha test dropped: opacity is 1");
  }
}

// VTK 9.2's imposters (points as spheres, lines as tubes) under a coincident-topology offset
// take the depth's slope from gl_FragDepth before they write it, which GLSL leaves undefined:
// llvmpipe reads garbage there, now and then NaN, so which imposter is in front changes from
// frame to frame. The G-buffer's shader starts gl_FragDepth at the rasterized depth, whose slope
// is the one VTK means; it writes gl_FragDepth anyway, so no early depth test is lost.
void DefineDepthBeforeItIsRead(std::string& fragmentShader)
{
  if (fragmentShader.find("dFdx(gl_FragDepth)") == std::string::npos &&
    fragmentShader.find("dFdy(gl_FragDepth)") == std::string::npos)
  {
    return;
  }
  const std::size_t main = fragmentShader.find("void main()");
  const std::size_t body = main == std::string::npos ? main : fragmentShader.find('{', main);
  if (body != std::string::npos)
  {
    fragmentShader.insert(body + 1, "\n  gl_FragDepth = gl_FragCoord.z;");
  }
}

// VTK's point sprites (points as spheres, gl_PointCoord) are lit at the sprite's centre: their
// row field carries the sprite's class (GBufferPacking.h), which the stage sets per actor. One
// without a class (tableSpriteClass -1: the frame's classes are taken) steps aside.
void MarkPointSprites(std::string& fragmentShader)
{
  if (fragmentShader.find("gl_PointCoord") == std::string::npos)
  {
    return;
  }
  vtkShaderProgram::Substitute(fragmentShader, "//VTK::TableShade::Sprite",
    "tableRow |= uint(max(tableSpriteClass, 0)) << " +
      std::to_string(tableshade::packing::SpriteClassShift) +
      "u;\n    tableAside = tableAside || tableSpriteClass < 0;",
    false);
  vtkShaderProgram::Substitute(fragmentShader, "uniform int tableRowBack;",
    "uniform int tableRowBack;\nuniform int tableSpriteClass;", false);
}

// VTK gates each light's specular term on the side of its terminator the normal lies on
// (sign(df)), a step of the whole term. Rounding the normal to 16 bits moves N.L by up to about
// 5.3e-5, so a normal within 6e-5 of a terminator is first moved along the light to 6e-5 on
// VTK's side of it (FidelityMatrix's TerminatorStep). The lights are VTK's light code's own
// uniforms (lighting complexity 2 and 3); the headlight alone has none. Returns the declaration
// of tableOffTerminators(), or "" without such lights.
std::string OffTerminatorsDeclaration(const std::string& fragmentShader)
{
  const bool positional = fragmentShader.find("uniform int lightPositional0;") != std::string::npos;
  std::string code = "vec3 tableOffTerminators(vec3 n, vec3 vertex)\n{\n  vec3 toLight;\n"
                     "  float side;\n";
  int lights = 0;
  for (; fragmentShader.find("uniform vec3 lightDirectionVC" + std::to_string(lights) + ";") !=
       std::string::npos;
       ++lights)
  {
    const std::string i = std::to_string(lights);
    code += "  toLight = " +
      (positional ? "lightPositional" + i + " == 0 ? -lightDirectionVC" + i +
            " : normalize(lightPositionVC" + i + " - vertex);\n"
                  : "-lightDirectionVC" + i + ";\n");
    code += "  side = dot(n, toLight);\n"
            "  n += (abs(side) < 6e-5 ? (side > 0.0 ? 6e-5 : -6e-5) - side : 0.0) * toLight;\n";
  }
  return lights == 0 ? "" : code + "  return n;\n}\n";
}

// Packing the three colors of a material is the costliest part of the G-buffer shader's own
// work that could be told apart (more than the normal or depth words).
// Where VTK computes them from the material's uniforms alone (no scalars, textures, back-face
// property or edges), the vertex stage packs them instead and hands them on flat. Returns
// false, changing nothing, where the shaders do not have that form.
bool PackMaterialPerVertex(
  std::string& vertexShader, const std::string& geometryShader, std::string& fragmentShader)
{
  const char* const uniformColors[] = {
    "vec3 ambientColor = ambientIntensity * ambientColorUniform;",
    "vec3 diffuseColor = diffuseIntensity * diffuseColorUniform;",
    "vec3 specularColor = specularIntensity * specularColorUniform;"
  };
  // A composite mapper's block color replaces scalar colors by the same products.
  const char* const blockColor = "if (OverridesColor) {\n"
                                 "    ambientColor = ambientColorUniform * ambientIntensity;\n"
                                 "    diffuseColor = diffuseColorUniform * diffuseIntensity; }";
  const std::size_t assignments = fragmentShader.find(blockColor) != std::string::npos ? 3 + 2 : 3;
  bool uniform = geometryShader.empty() && Occurrences(fragmentShader, "Color =") == assignments;
  for (const char* update : { "Color *=", "Color +=", "Color -=", "Color /=" })
  {
    uniform = uniform && fragmentShader.find(update) == std::string::npos;
  }
  for (const char* color : uniformColors)
  {
    uniform = uniform && fragmentShader.find(color) != std::string::npos;
  }
  // The declarations added below must not meet ones of the same names.
  for (const char* name : { "ambientIntensity", "ambientColorUniform", "diffuseIntensity",
         "diffuseColorUniform", "specularIntensity", "specularColorUniform", "tableMaterial" })
  {
    uniform = uniform && vertexShader.find(name) == std::string::npos;
  }
  const std::size_t main = vertexShader.find("void main()");
  const std::size_t body = main == std::string::npos ? main : vertexShader.find('{', main);
  if (!uniform || body == std::string::npos)
  {
    return false;
  }
  vertexShader.insert(body + 1, VertexMaterialImpl);
  vertexShader.insert(main, std::string(VertexMaterialDeclarations) + ColorPacking);
  vtkShaderProgram::Substitute(fragmentShader, "//VTK::TableShade::Dec",
    "flat in uvec4 tableMaterial;\n//VTK::TableShade::Dec", false);
  return true;
}
} // namespace

const char* IntegerOutputsPrelude()
{
  return PackingExtension;
}

void MarkGBufferSites(std::string& fragmentShader)
{
  // After the texture step, so that nothing modulates the packed values afterwards.
  vtkShaderProgram::Substitute(fragmentShader, "//VTK::TCoord::Impl",
    "//VTK::TCoord::Impl\n  //VTK::TableShade::Impl\n", false);
  vtkShaderProgram::Substitute(
    fragmentShader, "//VTK::Light::Dec", "//VTK::Light::Dec\n//VTK::TableShade::Dec\n", false);
}

void WriteGBuffer(std::string& vertexShader, const std::string& geometryShader,
  std::string& fragmentShader, const GBufferShaderOptions& options)
{
  // A lit shader has a per-fragment normal and the material's colors; then the mapper's own
  // lighting result is replaced by the ambient term and the G-buffer. An unlit one (lighting
  // off, lines without normals) keeps VTK's color, with no normal: the CPU adds nothing. So
  // does VTK's physically based shading, which is not the Phong model the table computes.
  const bool physicallyBased = fragmentShader.find("metallicUniform") != std::string::npos;
  const bool lit = !physicallyBased &&
    fragmentShader.find("normalVCVSOutput") != std::string::npos &&
    fragmentShader.find("specularColor") != std::string::npos &&
    fragmentShader.find("ambientColor") != std::string::npos;
  if (lit)
  {
    vtkShaderProgram::Substitute(fragmentShader, "//VTK::TableShade::Impl", PackLit, false);
    // A texture that VTK multiplies onto the lit color (vtkOpenGLPolyDataMapper's TCoord::Impl,
    // e.g. vtkImageActor's slice) multiplies every term here, ambient to specular: the same sum.
    const bool modulated = fragmentShader.find("gl_FragData[0] * tcolor") != std::string::npos ||
      fragmentShader.find("clamp(gl_FragData[0],0.0,1.0) * tcolor") != std::string::npos;
    const bool frontOnly = fragmentShader.find("showTexturesOnBackface") != std::string::npos;
    const char* modulation = !modulated ? "vec3(1.0)"
      : frontOnly ? "(gl_FrontFacing || showTexturesOnBackface) ? tcolor.rgb : vec3(1.0)"
                  : "tcolor.rgb";
    vtkShaderProgram::Substitute(
      fragmentShader, "//VTK::TableShade::Modulation", modulation, false);
    // Where the caller counts few vertices (GBufferShaderOptions), the material is packed once
    // a vertex instead of once a fragment.
    const bool perVertex = !modulated && options.fewVertices && !options.userCode &&
      PackMaterialPerVertex(vertexShader, geometryShader, fragmentShader);
    vtkShaderProgram::Substitute(fragmentShader, "//VTK::TableShade::Material",
      perVertex ? VertexMaterial : FragmentMaterial, false);
  }
  else
  {
    vtkShaderProgram::Substitute(fragmentShader, "//VTK::TableShade::Impl", PackUnlit, false);
  }
  if (options.dropAlphaTest && !options.userCode)
  {
    DropAlphaTestOfOpaqueProps(fragmentShader);
  }
  DefineDepthBeforeItIsRead(fragmentShader);
  // The surface's view-space z as VTK's own lighting has it (vertexVC: a point sprite's centre,
  // a tube's point on the quad it rasterizes). VTK declares vertexVC wherever it lights;
  // without it (no light) the depth words are never read, and a perspective's 1/w stands in.
  const bool hasVertexVC = fragmentShader.find("vec4 vertexVC") != std::string::npos;
  vtkShaderProgram::Substitute(fragmentShader, "//VTK::TableShade::ViewZ",
    hasVertexVC ? "vertexVC.z" : "-1.0 / gl_FragCoord.w", true);
  const std::string offTerminators = lit ? OffTerminatorsDeclaration(fragmentShader) : "";
  const std::string vertex = hasVertexVC ? "vertexVC.xyz" : "vec3(0.0)";
  vtkShaderProgram::Substitute(fragmentShader, "//VTK::TableShade::Normal",
    offTerminators.empty() ? "normalVCVSOutput"
                           : "tableOffTerminators(normalVCVSOutput, " + vertex + ")",
    false);
  vtkShaderProgram::Substitute(fragmentShader, "//VTK::TableShade::Dec",
    std::string(ColorPacking) + PackingDeclarations + offTerminators, false);
  MarkPointSprites(fragmentShader);
  vtkShaderProgram::Substitute(fragmentShader, "gl_FragData[", "tableVtkColor[", true);
  vtkShaderProgram::Substitute(fragmentShader, "//VTK::System::Dec", PackingExtension, false);
}

} // namespace tableshade::rendering
