// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTableShadingPass.h"

#include "CoveredColumns.h"
#include "FrameBuffer.h"
#include "GBufferPacking.h"
#include "ShadingKernel.h"
#include "TaskRunner.h"

#include "vtkActor.h"
#include "vtkAssembly.h"
#include "vtkBoundingBox.h"
#include "vtkCamera.h"
#include "vtkCameraPass.h"
#include "vtkDualDepthPeelingPass.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkLightsPass.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpaquePass.h"
#include "vtkOpenGLCamera.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLPolyDataMapper.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderUtilities.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLRenderer.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLVertexBufferObjectGroup.h"
#include "vtkOrderIndependentTranslucentPass.h"
#include "vtkOverlayPass.h"
#include "vtkProp.h"
#include "vtkProp3DCollection.h"
#include "vtkPropAssembly.h"
#include "vtkPropCollection.h"
#include "vtkProperty.h"
#include "vtkRenderPassCollection.h"
#include "vtkRenderState.h"
#include "vtkSMPTools.h"
#include "vtkSequencePass.h"
#include "vtkShaderProgram.h"
#include "vtkShaderProperty.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"
#include "vtkTimeStamp.h"
#include "vtkTranslucentPass.h"
#include "vtkVolumetricPass.h"
#include "vtk_glew.h"

#include <glm/common.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <iterator>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace
{
// G-buffer colour attachments, in the order the fragment shader writes them: the integer
// texels of GBufferPacking.h, which the read-back copies into the FrameBuffer as they are.
enum Attachment : unsigned int
{
  SurfaceTarget = 0, // RGBA32UI
  FlagsTarget,       // R32UI: row, flags and frame tag, which mark the covered pixels
  DepthWordTarget,   // R32UI: depth, read back only when the shading reads it (ReadsDepth)
  TargetCount
};

// How many bands the G-buffer is read back in at most, each shaded while the next is read.
// llvmpipe's 1080p bunny, read-back plus shade: one band 2.5-3.8 ms, 8 bands 2.0-2.7 ms, 16
// about 0.1 ms less than 8 and more no better (bench/RESULTS.md); a band costs 4 to 9 GL calls
// (the window's colour and the depth are read only when needed).
constexpr int ReadBands = 16;

// GLSL 1.50 has integer outputs but no layout locations, and VTK binds only its own vec4
// outputs; GLSL ES 3.00 and GLSL 3.30 have the locations built in. In GLSL ES 3.00 a fragment
// shader's integers are mediump unless declared otherwise (VTK declares only floats and
// samplers), too few bits for the packed 32-bit words; highp is required of every ES 3.0
// fragment stage.
const char* const PackingExtension = R"(//VTK::System::Dec
#if __VERSION__ < 330 && !defined(GL_ES)
#extension GL_ARB_explicit_attrib_location : require
#endif
#ifdef GL_ES
precision highp int;
#endif
)";

// A colour packed as GBufferPacking.h holds it; in the fragment stage, and in the vertex stage
// where the material is uniform (PackMaterialPerVertex).
const char* const ColourPacking = R"(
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
uint tableDepth()
{
  return uint(clamp(gl_FragCoord.z, 0.0, 1.0) * 4294967040.0);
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
    uint tableRow = uint(gl_FrontFacing ? tableRowFront : tableRowBack) & 4095u;
    tableSurface = uvec4(tableOctahedral(normalVCVSOutput), tableA.x, tableD.x, tableS.x);
    tableFlags = tableRow | tableCovered() | (tableLit ? 8192u : 0u) | (tableA.y << 16u) |
      (tableD.y << 20u) | (tableS.y << 24u);
    tableDepthWord = tableDepth();
  }
)";

const char* const FragmentMaterial = R"(uvec2 tableA = tableTriple(ambientColor * tableModulation);
    uvec2 tableD = tableTriple(diffuseColor * tableModulation);
    uvec2 tableS = tableTriple(specularColor * tableModulation);)";

// The same words from the vertex stage, as the uniforms' values are the same for every vertex.
const char* const VertexMaterial = R"(uvec2 tableA = uvec2(tableMaterial.x, tableMaterial.w & 15u);
    uvec2 tableD = uvec2(tableMaterial.y, (tableMaterial.w >> 4u) & 15u);
    uvec2 tableS = uvec2(tableMaterial.z, tableMaterial.w >> 8u);)";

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
    uvec2 tableA = tableTriple(ambientIntensity * ambientColorUniform);
    uvec2 tableD = tableTriple(diffuseIntensity * diffuseColorUniform);
    uvec2 tableS = tableTriple(specularIntensity * specularColorUniform);
    tableMaterial =
      uvec4(tableA.x, tableD.x, tableS.x, tableA.y | (tableD.y << 4u) | (tableS.y << 8u));
  }
)";

// Unlit fragments keep VTK's colour as their "ambient", without a normal or a material.
const char* const PackUnlit = R"(
  {
    uvec2 tableA = tableTriple(tableVtkColor[0].rgb);
    tableSurface = uvec4(0u, tableA.x, 0u, 0u);
    tableFlags = tableCovered() | (tableA.y << 16u);
    tableDepthWord = tableDepth();
  }
)";

// VTK's fragment shaders end in an alpha test, which discards a fragment whose alpha is not
// positive. A shader that can discard has its depth tested after it runs, so llvmpipe runs it
// on hidden fragments too. In the opaque step the test cannot fire: VTK draws a prop there
// only when its opacity and its colours' alphas are 1 (composite blocks included), unless the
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
// scalar colours (per vertex, or from its colour texture); a mapper whose colours are not all
// opaque is drawn in the translucent step
// (PassBehaviour.ScalarColoursWithTransparentValuesStayAsVtkDrawsThem).
const char* const OpaqueStepAlphas[] = { "float opacity = opacityUniform;",
  "float opacity = opacityUniform * vertexColorVSOutput.a;",
  "float opacity = opacityUniform * texColor.a;" };

void DropAlphaTestOfOpaqueProps(std::string& fragmentShader)
{
  // The opacity is set once; the colour is written once, with that alpha, and read only by the
  // test (no texture or other step changes it).
  const bool opaqueAlpha = std::any_of(std::begin(OpaqueStepAlphas),
                             std::end(OpaqueStepAlphas),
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

// Whether `prop` is an actor forced opaque, or holds one among its parts (assemblies nest).
// Walks the parts' collections as they are: no path objects, nothing allocated.
bool HoldsForcedOpaqueActor(vtkProp* prop)
{
  if (vtkActor* actor = vtkActor::SafeDownCast(prop))
  {
    return actor->GetForceOpaque();
  }
  vtkCollection* parts = nullptr;
  if (vtkAssembly* assembly = vtkAssembly::SafeDownCast(prop))
  {
    parts = assembly->GetParts();
  }
  else if (vtkPropAssembly* propAssembly = vtkPropAssembly::SafeDownCast(prop))
  {
    parts = propAssembly->GetParts();
  }
  if (parts == nullptr)
  {
    return false;
  }
  vtkCollectionSimpleIterator it;
  parts->InitTraversal(it);
  while (vtkObject* part = parts->GetNextItemAsObject(it))
  {
    if (HoldsForcedOpaqueActor(vtkProp::SafeDownCast(part)))
    {
      return true;
    }
  }
  return false;
}

// The G-buffer's first `count` targets as the draw buffers, GL_NONE for the others. Draw buffers
// are the bound framebuffer's own state, which VTK's cache does not follow across bindings
// (measured: vtkOpenGLFramebufferObject::ActivateDrawBuffers(1) after 3 targets left all 3 on),
// so GL is told every time; the cache is given the same list, for VTK's own later calls.
void DrawIntoTargets(vtkOpenGLState* state, unsigned int count)
{
  unsigned int buffers[TargetCount];
  for (unsigned int i = 0; i < TargetCount; ++i)
  {
    buffers[i] = i < count ? GL_COLOR_ATTACHMENT0 + i : GL_NONE;
  }
  state->vtkglDrawBuffers(TargetCount, buffers);
  glDrawBuffers(TargetCount, buffers);
}

// Whether `framebuffer` is the draw framebuffer now: a delegate may draw some props into a
// framebuffer of its own, whose draw buffers are not the pass's to set.
bool IsDrawFramebuffer(vtkOpenGLState* state, vtkOpenGLFramebufferObject* framebuffer)
{
  unsigned int binding = 0;
  unsigned int buffer = 0;
  state->GetCurrentDrawFramebufferState(binding, buffer);
  return binding == framebuffer->GetFBOIndex();
}

// Whether the renderer holds a positional light, switched on or not: code run during the draw
// (an observer, a delegate's lights pass) may switch a light on, and CollectLights then takes it.
bool AnyPositionalLight(vtkRenderer* renderer)
{
  vtkLightCollection* lights = renderer->GetLights();
  vtkCollectionSimpleIterator it;
  lights->InitTraversal(it);
  while (vtkLight* light = lights->GetNextLight(it))
  {
    if (light->GetPositional())
    {
      return true;
    }
  }
  return false;
}

// The shader rewrites read VTK's own generated code; code an application adds through the
// prop's shader property (ParaView's Shader Replacements too) can change colours or alpha in
// ways they cannot see, so they stand aside for it.
bool HasUserShaderCode(vtkProp* prop)
{
  vtkShaderProperty* shaders = prop != nullptr ? prop->GetShaderProperty() : nullptr;
  return shaders != nullptr &&
         (shaders->HasVertexShaderCode() || shaders->HasFragmentShaderCode() ||
           shaders->HasGeometryShaderCode() || shaders->GetNumberOfShaderReplacements() > 0);
}

// Packing the three colours of a material is the costliest part of the G-buffer shader's own
// work that could be told apart (llvmpipe, 1080p 50k-triangle sphere: the draw took about 2 ms
// less with the packed colour words made constants, more than the normal or depth words).
// Where VTK computes them from the material's uniforms alone (no scalars, textures, back-face
// property or edges), the vertex stage packs them instead and hands them on flat. Returns
// false, changing nothing, where the shaders do not have that form.
bool PackMaterialPerVertex(std::string& vertexShader,
  const std::string& geometryShader,
  std::string& fragmentShader)
{
  const char* const uniformColours[] = {
    "vec3 ambientColor = ambientIntensity * ambientColorUniform;",
    "vec3 diffuseColor = diffuseIntensity * diffuseColorUniform;",
    "vec3 specularColor = specularIntensity * specularColorUniform;"
  };
  // A composite mapper's block colour replaces scalar colours by the same products.
  const char* const blockColour = "if (OverridesColor) {\n"
                                  "    ambientColor = ambientColorUniform * ambientIntensity;\n"
                                  "    diffuseColor = diffuseColorUniform * diffuseIntensity; }";
  const std::size_t assignments = fragmentShader.find(blockColour) != std::string::npos ? 3 + 2 : 3;
  bool uniform = geometryShader.empty() && Occurrences(fragmentShader, "Color =") == assignments;
  for (const char* update : { "Color *=", "Color +=", "Color -=", "Color /=" })
  {
    uniform = uniform && fragmentShader.find(update) == std::string::npos;
  }
  for (const char* colour : uniformColours)
  {
    uniform = uniform && fragmentShader.find(colour) != std::string::npos;
  }
  // The declarations added below must not meet ones of the same names.
  for (const char* name : { "ambientIntensity",
         "ambientColorUniform",
         "diffuseIntensity",
         "diffuseColorUniform",
         "specularIntensity",
         "specularColorUniform",
         "tableMaterial" })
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
  vertexShader.insert(main, std::string(VertexMaterialDeclarations) + ColourPacking);
  vtkShaderProgram::Substitute(fragmentShader,
    "//VTK::TableShade::Dec",
    "flat in uvec4 tableMaterial;\n//VTK::TableShade::Dec",
    false);
  return true;
}

// Runs the core kernel's tasks as the application's vtkSMPTools set-up says: its back end and
// its thread count. VTK 9.2's STDThread back end starts and joins new threads in every For,
// which cost as much as the shading itself (a 1080p frame's shade stage: 3.2 ms through it,
// 1.6 ms on threads that stay); with that back end the tasks run on a pool of the same
// number of threads that lives as long as the pass. Other back ends keep threads of their own.
class SMPTaskRunner final : public tableshade::TaskRunner
{
public:
  void Run(int count, tableshade::TaskFunction function, void* context) override
  {
    if (this->UsePool())
    {
      this->Pool->Run(count, function, context);
      return;
    }
    vtkSMPTools::For(0,
      count,
      1,
      [function, context](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType i = begin; i < end; ++i)
        {
          function(context, static_cast<int>(i));
        }
      });
  }
  // Only threads of the pass's own can start while the calling thread leads: vtkSMPTools::For
  // returns when its tasks are done.
  void RunWhile(tableshade::TaskFunction lead,
    void* leadContext,
    int count,
    tableshade::TaskFunction function,
    void* context) override
  {
    if (this->UsePool())
    {
      this->Pool->RunWhile(lead, leadContext, count, function, context);
      return;
    }
    lead(leadContext, 0);
    this->Run(count, function, context);
  }
  int ThreadCount() const override { return vtkSMPTools::GetEstimatedNumberOfThreads(); }

private:
  // Whether the tasks run on the pool, which is (re)made here to the set-up's thread count.
  bool UsePool()
  {
    const int threads = vtkSMPTools::GetEstimatedNumberOfThreads();
    if (threads > 1 && std::strcmp(vtkSMPTools::GetBackend(), "STDThread") == 0)
    {
      if (!this->Pool || this->Pool->ThreadCount() != threads)
      {
        this->Pool.reset(new tableshade::ThreadPool(threads));
      }
      return true;
    }
    this->Pool.reset();
    return false;
  }

  std::unique_ptr<tableshade::ThreadPool> Pool;
};

// A row index no table reaches: the kernel adds no specular term there.
constexpr tableshade::SpecularRow NoSpecularRow = 0xFFFF;

double Milliseconds(std::chrono::steady_clock::time_point from,
  std::chrono::steady_clock::time_point to)
{
  return std::chrono::duration<double, std::milli>(to - from).count();
}

// The matrix VTK stores row-major, in glm's column-major form (the same matrix).
glm::mat4 ToGlm(vtkMatrix4x4* m)
{
  glm::mat4 result(1.0f);
  for (int row = 0; row < 4; ++row)
  {
    for (int column = 0; column < 4; ++column)
    {
      result[column][row] = static_cast<float>(m->GetElement(row, column));
    }
  }
  return result;
}

glm::vec3 ToVec3(const double v[3])
{
  return { static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]) };
}

// The pixels of a width x height viewport that the props can cover: their bounding boxes
// projected by the matrix the mappers use, widened by the widest line or point. The whole
// viewport when a prop has no bounds or a box reaches behind the eye.
tableshade::PixelRect ProjectedBounds(const vtkRenderState* s,
  const glm::mat4& worldToClip,
  int width,
  int height)
{
  const tableshade::PixelRect whole{ 0, 0, width, height };
  vtkBoundingBox box;
  double widest = 1.0;
  for (int i = 0; i < s->GetPropArrayCount(); ++i)
  {
    vtkProp* prop = s->GetPropArray()[i];
    if (prop == nullptr || !prop->GetVisibility())
    {
      continue;
    }
    const double* bounds = prop->GetBounds();
    if (bounds == nullptr)
    {
      return whole;
    }
    if (!vtkMath::AreBoundsInitialized(bounds))
    {
      continue; // nothing to draw (empty data)
    }
    if (!std::isfinite(bounds[0] + bounds[1] + bounds[2] + bounds[3] + bounds[4] + bounds[5]))
    {
      return whole; // infinite coordinates: what they draw is not bounded
    }
    box.AddBounds(bounds);
    if (vtkActor* actor = vtkActor::SafeDownCast(prop))
    {
      vtkProperty* property = actor->GetProperty();
      widest = std::max({ widest,
        static_cast<double>(property->GetLineWidth()),
        static_cast<double>(property->GetPointSize()) });
    }
  }
  if (!box.IsValid())
  {
    return {};
  }
  glm::vec2 low(2.0f);
  glm::vec2 high(-2.0f);
  for (int corner = 0; corner < 8; ++corner)
  {
    double point[3];
    box.GetCorner(corner, point);
    const glm::vec4 clip = worldToClip * glm::vec4(ToVec3(point), 1.0f);
    if (!(clip.w > 1e-6f * (std::abs(clip.x) + std::abs(clip.y) + std::abs(clip.z))))
    {
      return whole; // at or behind the eye: the projection is unbounded
    }
    const glm::vec2 ndc = glm::clamp(glm::vec2(clip) / clip.w, glm::vec2(-2.0f), glm::vec2(2.0f));
    low = glm::min(low, ndc);
    high = glm::max(high, ndc);
  }
  // Rasterisation rounds to pixel centres, wide lines and points reach half their width out.
  const int margin = 2 + static_cast<int>(std::ceil(widest / 2.0));
  const auto pixel = [](float ndc, int size) { return (ndc + 1.0f) * 0.5f * size; };
  const int x0 = static_cast<int>(std::floor(pixel(low.x, width))) - margin;
  const int y0 = static_cast<int>(std::floor(pixel(low.y, height))) - margin;
  const int x1 = static_cast<int>(std::ceil(pixel(high.x, width))) + margin;
  const int y1 = static_cast<int>(std::ceil(pixel(high.y, height))) + margin;
  return tableshade::PixelRect{ x0, y0, x1 - x0, y1 - y0 }.ClippedTo(width, height);
}

const char* const CompositeShader = R"(
//VTK::System::Dec
in vec2 texCoord;
uniform sampler2D shadedColor;
uniform sampler2D shadedDepth;
//VTK::Output::Dec
void main()
{
  float depth = texture(shadedDepth, texCoord).r;
  if (depth >= 1.0)
  {
    discard;
  }
  gl_FragData[0] = texture(shadedColor, texCoord);
  gl_FragDepth = depth;
}
)";

// Rows of `width` pixels of 4-byte multiples for one transfer between the GPU and CPU memory.
// VTK caches the alignments and the upload row length, and its own transfers trust the cache:
// those go through the state. It does not cache the read row length; that one is set directly,
// sparing the state's per-call check (which, in a VTK built with its OpenGL checks, queries the
// whole cached state back and allocates).
class ScopedRowLayout
{
public:
  enum Transfer
  {
    Read,
    Upload
  };
  ScopedRowLayout(vtkOpenGLState* state, Transfer transfer, int width)
    : State(state)
    , Direction(transfer)
  {
    if (transfer == Read)
    {
      this->State->vtkglPixelStorei(GL_PACK_ALIGNMENT, 4);
      glPixelStorei(GL_PACK_ROW_LENGTH, width);
    }
    else
    {
      this->State->vtkglPixelStorei(GL_UNPACK_ALIGNMENT, 4);
      this->State->vtkglPixelStorei(GL_UNPACK_ROW_LENGTH, width);
    }
  }
  ~ScopedRowLayout()
  {
    if (this->Direction == Read)
    {
      glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    }
    else
    {
      this->State->vtkglPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    }
  }
  ScopedRowLayout(const ScopedRowLayout&) = delete;
  ScopedRowLayout& operator=(const ScopedRowLayout&) = delete;

private:
  vtkOpenGLState* State;
  Transfer Direction;
};

// What the composite draws into: the framebuffer bound for drawing when the pass starts (the
// window's, or a delegating pass's). The copy composite needs its depth in a format a depth
// target can take, and one RGBA8 colour buffer that reads back as the output's words.
struct WindowTarget
{
  unsigned int framebuffer = 0;
  unsigned int colorBuffer = GL_NONE;
  int depthFormat = -1; // a vtkTextureObject depth format, -1 for none usable
  bool rgba8 = false;

  bool Copyable() const { return this->rgba8 && this->depthFormat >= 0; }
};

// The window's colour under the covered rectangle, read band by band beside the G-buffer's for
// the copy composite, which writes the uncovered pixels back unchanged. The window's framebuffer
// is bound for each band by glBindFramebuffer itself and the one bound before it again after,
// and its read buffer is given back at the end, so that VTK's record of both stays true without
// a state call per band.
class WindowColorBands
{
public:
  // Reads nothing unless `enabled`. The pack row layout is the caller's.
  WindowColorBands(bool enabled, const WindowTarget& window, int originX, int originY)
    : Enabled(enabled)
    , Window(window.framebuffer)
    , OriginX(originX)
    , OriginY(originY)
  {
    if (this->Enabled)
    {
      glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &this->Bound);
      glBindFramebuffer(GL_READ_FRAMEBUFFER, this->Window);
      glGetIntegerv(GL_READ_BUFFER, &this->WindowReadBuffer);
      glReadBuffer(window.colorBuffer);
      glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(this->Bound));
    }
  }
  ~WindowColorBands()
  {
    if (this->Enabled)
    {
      glBindFramebuffer(GL_READ_FRAMEBUFFER, this->Window);
      glReadBuffer(static_cast<GLenum>(this->WindowReadBuffer));
      glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(this->Bound));
    }
  }
  WindowColorBands(const WindowColorBands&) = delete;
  WindowColorBands& operator=(const WindowColorBands&) = delete;

  // The band's RGBA8 pixels to `output`'s pixel at (band.x, band.y), red in the least
  // significant byte, as the output holds them.
  void Read(const tableshade::PixelRect& band, std::uint32_t* output, int rowLength) const
  {
    if (this->Enabled)
    {
      glBindFramebuffer(GL_READ_FRAMEBUFFER, this->Window);
      glReadPixels(this->OriginX + band.x,
        this->OriginY + band.y,
        band.width,
        band.height,
        GL_RGBA,
        GL_UNSIGNED_INT_8_8_8_8_REV,
        output + static_cast<std::size_t>(band.y) * rowLength + band.x);
      glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(this->Bound));
    }
  }

private:
  bool Enabled;
  GLuint Window;
  int OriginX;
  int OriginY;
  GLint Bound = 0;
  GLint WindowReadBuffer = GL_NONE;
};

// The vtkTextureObject depth format equal to the attachment's, -1 for depth with stencil
// (which a depth-only target cannot match) or none.
int DepthFormatOf(GLenum attachment)
{
  GLint objectType = GL_NONE;
  glGetFramebufferAttachmentParameteriv(
    GL_DRAW_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &objectType);
  if (objectType == GL_NONE)
  {
    return -1;
  }
  GLint depthBits = 0;
  GLint stencilBits = 0;
  GLint componentType = GL_NONE;
  glGetFramebufferAttachmentParameteriv(
    GL_DRAW_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, &depthBits);
  glGetFramebufferAttachmentParameteriv(
    GL_DRAW_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE, &stencilBits);
  glGetFramebufferAttachmentParameteriv(
    GL_DRAW_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE, &componentType);
  if (stencilBits != 0)
  {
    return -1;
  }
  if (componentType == GL_FLOAT && depthBits == 32)
  {
    return vtkTextureObject::Float32;
  }
  if (componentType == GL_UNSIGNED_NORMALIZED)
  {
    switch (depthBits)
    {
      case 16:
        return vtkTextureObject::Fixed16;
      case 24:
        return vtkTextureObject::Fixed24;
      case 32:
        return vtkTextureObject::Fixed32;
      default:
        break;
    }
  }
  return -1;
}

bool IsRgba8(GLenum attachment)
{
  GLint objectType = GL_NONE;
  glGetFramebufferAttachmentParameteriv(
    GL_DRAW_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &objectType);
  if (objectType == GL_NONE)
  {
    return false;
  }
  GLint componentType = GL_NONE;
  glGetFramebufferAttachmentParameteriv(
    GL_DRAW_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE, &componentType);
  const GLenum sizes[4] = { GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE,
    GL_FRAMEBUFFER_ATTACHMENT_GREEN_SIZE,
    GL_FRAMEBUFFER_ATTACHMENT_BLUE_SIZE,
    GL_FRAMEBUFFER_ATTACHMENT_ALPHA_SIZE };
  for (const GLenum size : sizes)
  {
    GLint bits = 0;
    glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, attachment, size, &bits);
    if (bits != 8)
    {
      return false;
    }
  }
  return componentType == GL_UNSIGNED_NORMALIZED;
}

// A handful of state queries, no synchronisation with the driver.
WindowTarget QueryDrawFramebuffer()
{
  WindowTarget target;
  GLint framebuffer = 0;
  GLint samples = 0;
  GLint second = GL_NONE;
  GLint first = GL_NONE;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &framebuffer);
  glGetIntegerv(GL_SAMPLES, &samples);
  glGetIntegerv(GL_DRAW_BUFFER0, &first);
  glGetIntegerv(GL_DRAW_BUFFER1, &second);
  // VTK draws into framebuffer objects of its own; the default framebuffer, and multisampled
  // ones (a single-sampled source cannot be blitted into them), get the drawn composite.
  if (framebuffer == 0 || samples != 0)
  {
    return target;
  }
  target.framebuffer = static_cast<unsigned int>(framebuffer);
  target.depthFormat = DepthFormatOf(GL_DEPTH_ATTACHMENT);
  target.colorBuffer = static_cast<unsigned int>(first);
  target.rgba8 = first != GL_NONE && second == GL_NONE && IsRgba8(static_cast<GLenum>(first));
  return target;
}

// VTK's framebuffer object that the composite draws into (the window's render framebuffer or an
// enclosing pass's), when it is bound for drawing, its colour copyable, and it holds the G-buffer
// at its origin. Null otherwise.
vtkOpenGLFramebufferObject* VtkTarget(const vtkRenderState* s,
  vtkOpenGLRenderWindow* window,
  const WindowTarget& target,
  int x,
  int y)
{
  vtkOpenGLFramebufferObject* framebuffer =
    s->GetFrameBuffer() != nullptr ? vtkOpenGLFramebufferObject::SafeDownCast(s->GetFrameBuffer())
                                   : window->GetRenderFramebuffer();
  if (framebuffer == nullptr || target.framebuffer == 0 || !target.rgba8 || x != 0 || y != 0 ||
      framebuffer->GetFBOIndex() != target.framebuffer)
  {
    return nullptr;
  }
  return framebuffer;
}

// A single-sampled 2D texture exactly the size of the G-buffer.
bool MatchesGBuffer(vtkTextureObject* texture, int width, int height)
{
  return texture != nullptr && texture->GetTarget() == GL_TEXTURE_2D &&
         texture->GetSamples() == 0 && texture->GetWidth() == static_cast<unsigned int>(width) &&
         texture->GetHeight() == static_cast<unsigned int>(height);
}

// The depth texture of VtkTarget, when the G-buffer can be drawn against it in place of its own.
vtkTextureObject* ShareableDepth(vtkOpenGLFramebufferObject* framebuffer, int width, int height)
{
  vtkTextureObject* depth =
    framebuffer != nullptr ? framebuffer->GetDepthAttachmentAsTextureObject() : nullptr;
  return MatchesGBuffer(depth, width, height) ? depth : nullptr;
}

// The colour texture that VtkTarget draws into, when the shaded colour can be uploaded into it
// in place of a blit: linear, since an upload stores the bytes as they are where drawing (and
// the blit) would encode them for an sRGB texture.
vtkTextureObject* UploadableColor(vtkOpenGLFramebufferObject* framebuffer,
  const WindowTarget& target,
  int width,
  int height)
{
  if (framebuffer == nullptr || target.colorBuffer < GL_COLOR_ATTACHMENT0 ||
      target.colorBuffer >= GL_COLOR_ATTACHMENT0 + 16)
  {
    return nullptr;
  }
  GLint encoding = GL_NONE;
  glGetFramebufferAttachmentParameteriv(
    GL_DRAW_FRAMEBUFFER, target.colorBuffer, GL_FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING, &encoding);
  if (encoding != GL_LINEAR)
  {
    return nullptr;
  }
  vtkTextureObject* color =
    framebuffer->GetColorAttachmentAsTextureObject(target.colorBuffer - GL_COLOR_ATTACHMENT0);
  return MatchesGBuffer(color, width, height) ? color : nullptr;
}
} // namespace

// The opaque step of the pass's own render-steps chain: hands the opaque geometry to the pass
// unless a hardware selector is rendering.
class vtkTableShadingOpaqueStep : public vtkRenderPass
{
public:
  static vtkTableShadingOpaqueStep* New();
  vtkTypeMacro(vtkTableShadingOpaqueStep, vtkRenderPass);

  vtkTableShadingPass* Owner = nullptr;
  vtkNew<vtkOpaquePass> Geometry;

  void Render(const vtkRenderState* s) override
  {
    if (s->GetRenderer()->GetSelector() != nullptr || this->Owner == nullptr)
    {
      this->Geometry->Render(s);
    }
    else
    {
      this->Owner->RenderTableShaded(s, this->Geometry);
    }
    this->NumberOfRenderedProps = this->Geometry->GetNumberOfRenderedProps();
  }
  void ReleaseGraphicsResources(vtkWindow* w) override
  {
    this->Geometry->ReleaseGraphicsResources(w);
  }

protected:
  vtkTableShadingOpaqueStep() = default;
  ~vtkTableShadingOpaqueStep() override = default;
};
vtkStandardNewMacro(vtkTableShadingOpaqueStep);

// The translucent step, chosen as vtkOpenGLRenderer chooses its own: dual depth peeling when
// the renderer asks for depth peeling, order-independent transparency otherwise.
class vtkTableShadingTranslucentStep : public vtkRenderPass
{
public:
  static vtkTableShadingTranslucentStep* New();
  vtkTypeMacro(vtkTableShadingTranslucentStep, vtkRenderPass);

  vtkNew<vtkTranslucentPass> Geometry;
  vtkNew<vtkOrderIndependentTranslucentPass> OrderIndependent;
  vtkNew<vtkDualDepthPeelingPass> DepthPeeling;

  void Render(const vtkRenderState* s) override
  {
    // As vtkRenderer does: the translucent passes do full-screen work even with nothing to
    // draw, so they run only when a prop has translucent geometry.
    bool translucent = false;
    for (int i = 0; i < s->GetPropArrayCount() && !translucent; ++i)
    {
      translucent = s->GetPropArray()[i]->HasTranslucentPolygonalGeometry() != 0;
    }
    this->NumberOfRenderedProps = 0;
    if (!translucent)
    {
      return;
    }
    vtkRenderer* renderer = s->GetRenderer();
    vtkRenderPass* chosen = this->OrderIndependent;
    if (renderer->GetUseDepthPeeling())
    {
      this->DepthPeeling->SetMaximumNumberOfPeels(renderer->GetMaximumNumberOfPeels());
      this->DepthPeeling->SetOcclusionRatio(renderer->GetOcclusionRatio());
      chosen = this->DepthPeeling;
    }
    chosen->Render(s);
    this->NumberOfRenderedProps = chosen->GetNumberOfRenderedProps();
  }
  void ReleaseGraphicsResources(vtkWindow* w) override
  {
    this->OrderIndependent->ReleaseGraphicsResources(w);
    this->DepthPeeling->ReleaseGraphicsResources(w);
    this->Geometry->ReleaseGraphicsResources(w);
  }

protected:
  vtkTableShadingTranslucentStep()
  {
    this->OrderIndependent->SetTranslucentPass(this->Geometry);
    this->DepthPeeling->SetTranslucentPass(this->Geometry);
  }
  ~vtkTableShadingTranslucentStep() override = default;
};
vtkStandardNewMacro(vtkTableShadingTranslucentStep);

struct vtkTableShadingPass::Internals
{
  tableshade::FrameBuffer Frame;
  tableshade::ShadingKernel Kernel;
  std::vector<tableshade::Light> Lights;
  SMPTaskRunner Runner;
  // The G-buffer's rows read back so far this frame, and when ReadTargets read the last.
  tableshade::RowGate Gate;
  std::chrono::steady_clock::time_point ReadDone;
  // This frame's: whether ReadTargets reads the window's colour too, from where.
  bool ReadWindowColor = false;
  WindowTarget Window;
  int WindowOrigin[2] = { 0, 0 };
  // This frame's: the colour texture of the target whose depth the G-buffer shares, or null.
  vtkTextureObject* TargetColor = nullptr;

  vtkSmartPointer<vtkOpenGLFramebufferObject> GBuffer;
  vtkSmartPointer<vtkTextureObject> Targets[TargetCount];
  vtkSmartPointer<vtkTextureObject> Depth;
  vtkSmartPointer<vtkTextureObject> Shaded;
  // The shaded colour and the G-buffer's depth, the copy composite's source.
  vtkSmartPointer<vtkOpenGLFramebufferObject> CompositeSource;
  vtkOpenGLQuadHelper* Quad = nullptr; // the drawn composite
  int Width = 0;
  int Height = 0;

  // The standard render steps, run when the pass has no delegate.
  vtkNew<vtkCameraPass> Camera;
  vtkNew<vtkSequencePass> Steps;
  vtkNew<vtkTableShadingOpaqueStep> Opaque;

  Internals()
  {
    vtkNew<vtkRenderPassCollection> passes;
    vtkNew<vtkLightsPass> lights;
    vtkNew<vtkTableShadingTranslucentStep> translucent;
    vtkNew<vtkVolumetricPass> volumes;
    vtkNew<vtkOverlayPass> overlays;
    passes->AddItem(lights);
    passes->AddItem(this->Opaque);
    passes->AddItem(translucent);
    passes->AddItem(volumes);
    passes->AddItem(overlays);
    this->Steps->SetPasses(passes);
    this->Camera->SetDelegatePass(this->Steps);
  }

  void Release(vtkWindow* w)
  {
    delete this->Quad;
    this->Quad = nullptr;
    static_assert(TargetCount == 3, "every G-buffer target is released below");
    for (auto* texture :
      { &this->Targets[0], &this->Targets[1], &this->Targets[2], &this->Depth, &this->Shaded })
    {
      if (*texture)
      {
        (*texture)->ReleaseGraphicsResources(w);
      }
      *texture = nullptr;
    }
    for (auto* framebuffer : { &this->GBuffer, &this->CompositeSource })
    {
      if (*framebuffer)
      {
        (*framebuffer)->ReleaseGraphicsResources(w);
      }
      *framebuffer = nullptr;
    }
    this->Width = 0;
    this->Height = 0;
    this->FlagsCleared = false;
  }

  // The G-buffer draws against `depth`: its own target, or the one of the framebuffer it is
  // composited into (ShareableDepth), which then needs neither a clear nor a copy.
  void AttachDepth(vtkTextureObject* depth)
  {
    if (depth != this->GBuffer->GetDepthAttachmentAsTextureObject())
    {
      this->GBuffer->AddDepthAttachment(depth);
    }
  }

  // False while the G-buffer draws against the target's depth.
  bool HasOwnDepth() { return this->GBuffer->GetDepthAttachmentAsTextureObject() == this->Depth; }

  vtkSmartPointer<vtkTextureObject> MakeTexture(vtkOpenGLRenderWindow* window)
  {
    auto texture = vtkSmartPointer<vtkTextureObject>::New();
    texture->SetContext(window);
    texture->SetMinificationFilter(vtkTextureObject::Nearest);
    texture->SetMagnificationFilter(vtkTextureObject::Nearest);
    texture->SetWrapS(vtkTextureObject::ClampToEdge);
    texture->SetWrapT(vtkTextureObject::ClampToEdge);
    return texture;
  }

  // Creates the GPU targets on first use and resizes them when the viewport's size changes. The
  // depth target takes the window's depth format where a copy can use it (windowDepth >= 0).
  void PrepareTargets(vtkOpenGLRenderWindow* window, int width, int height, int windowDepth)
  {
    const int depthFormat = windowDepth >= 0 ? windowDepth : this->DepthFormat;
    const bool resized = width != this->Width || height != this->Height;
    if (!this->GBuffer)
    {
      const int components[TargetCount] = { 4, 1, 1 };
      const unsigned int formats[TargetCount][2] = {
        { GL_RGBA32UI, GL_RGBA_INTEGER }, { GL_R32UI, GL_RED_INTEGER }, { GL_R32UI, GL_RED_INTEGER }
      };
      for (unsigned int i = 0; i < TargetCount; ++i)
      {
        this->Targets[i] = this->MakeTexture(window);
        this->Targets[i]->SetInternalFormat(formats[i][0]);
        this->Targets[i]->SetFormat(formats[i][1]);
        this->Targets[i]->SetDataType(GL_UNSIGNED_INT);
        this->Targets[i]->Allocate2D(width, height, components[i], VTK_UNSIGNED_INT);
      }
      this->Depth = this->MakeTexture(window);
      this->Depth->AllocateDepth(width, height, depthFormat);
      this->DepthFormat = depthFormat;
      this->Shaded = this->MakeTexture(window);
      this->Shaded->Allocate2D(width, height, 4, VTK_UNSIGNED_CHAR);
      this->GBuffer = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
      this->GBuffer->SetContext(window);
      window->GetState()->PushFramebufferBindings();
      this->GBuffer->Bind();
      for (unsigned int i = 0; i < TargetCount; ++i)
      {
        this->GBuffer->AddColorAttachment(i, this->Targets[i]);
      }
      this->GBuffer->AddDepthAttachment(this->Depth);
      this->CompositeSource = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
      this->CompositeSource->SetContext(window);
      this->CompositeSource->Bind();
      this->CompositeSource->AddColorAttachment(0, this->Shaded);
      this->CompositeSource->AddDepthAttachment(this->Depth);
      window->GetState()->PopFramebufferBindings();
    }
    else
    {
      if (depthFormat != this->DepthFormat)
      {
        // AllocateDepth keeps a format once set: forget it first.
        this->Depth->ResetFormatAndType();
        this->Depth->AllocateDepth(width, height, depthFormat);
        this->DepthFormat = depthFormat;
      }
      else if (resized)
      {
        this->Depth->Resize(width, height);
      }
      if (resized)
      {
        for (auto& target : this->Targets)
        {
          target->Resize(width, height);
        }
        this->Shaded->Resize(width, height);
      }
    }
    if (resized)
    {
      this->FlagsCleared = false;
    }
    this->Width = width;
    this->Height = height;
    this->Frame.Resize(width, height);
  }

  static void ReadTargets(void* context, int);
  void CollectLights(vtkRenderer* renderer, vtkCamera* camera);
  void CompositeInto(vtkOpenGLRenderWindow* window, bool copy, int originX, int originY);
  void CopyInto(vtkOpenGLState* state, int originX, int originY);
  void DrawInto(vtkOpenGLRenderWindow* window);

  // The part of the viewport the opaque props can cover (their projected bounds): only it is
  // read back, shaded, uploaded and composited.
  tableshade::PixelRect Covered;
  // The depth target's vtkTextureObject format.
  int DepthFormat = vtkTextureObject::Float32;
  // False until the flags target has been cleared since it was (re)allocated.
  bool FlagsCleared = false;
  // This frame's: whether the G-buffer draw writes the depth-word target. Whenever the kernel
  // reads the depth words (ShadingKernel::ReadsDepth), it does.
  bool DrawsDepthWords = true;
  // Whether the shaders built now may drop VTK's alpha test (DropAlphaTestOfOpaqueProps):
  // only for the pass's own opaque step, while no actor (assembly parts included) is forced
  // opaque. ShaderStage changes with it, so that the mappers rebuild their shaders.
  bool DropAlphaTest = false;
  vtkTimeStamp ShaderStage;
};

vtkStandardNewMacro(vtkTableShadingPass);

vtkTableShadingPass::vtkTableShadingPass()
  : Impl(new Internals)
{
  this->Impl->Opaque->Owner = this;
}

vtkTableShadingPass::~vtkTableShadingPass()
{
  this->Impl->Opaque->Owner = nullptr;
  // Without a window at hand the GL objects are left to the context's destruction.
  delete this->Impl->Quad;
}

const tableshade::FrameBuffer& vtkTableShadingPass::GetFrameBuffer() const
{
  return this->Impl->Frame;
}

void vtkTableShadingPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SpecularModel: " << (this->SpecularModel == HALFWAY ? "Halfway" : "Reflection")
     << "\n";
  os << indent << "LocalViewer: " << (this->LocalViewer ? "On" : "Off") << "\n";
  os << indent << "TableResolution: " << this->TableResolution << "\n";
  os << indent << "TableRows: " << this->Impl->Frame.Table().RowCount() << "\n";
  os << indent << "LastCoveredPixels: " << this->LastCoveredPixels << "\n";
  os << indent << "LastShadedRegion: " << this->LastShadedRegion[0] << ", "
     << this->LastShadedRegion[1] << ", " << this->LastShadedRegion[2] << " x "
     << this->LastShadedRegion[3] << "\n";
  os << indent << "LastStageTimes (ms): G-buffer " << this->StageTimes[0] << ", read-back "
     << this->StageTimes[1] << ", shade " << this->StageTimes[2] << ", composite "
     << this->StageTimes[3] << "\n";
}

void vtkTableShadingPass::CheckGLError(const char* stage)
{
#ifdef TABLESHADE_CHECK_GL_ERRORS
  // Only in builds that ask for it: glGetError synchronises with the driver.
  for (GLenum error = glGetError(); error != GL_NO_ERROR; error = glGetError())
  {
    vtkErrorMacro("OpenGL error 0x" << std::hex << error << std::dec << " after " << stage);
  }
#else
  (void)stage;
#endif
}

void vtkTableShadingPass::Render(const vtkRenderState* s)
{
  vtkOpenGLClearErrorMacro();
  this->NumberOfRenderedProps = 0;
  vtkRenderer* renderer = s->GetRenderer();
  if (renderer->GetSelector() != nullptr)
  {
    // A hardware selector numbers the props itself; only the renderer's own geometry update
    // does that, so the pass steps aside and renders as a renderer without a pass would.
    this->UpdateCamera(renderer);
    this->UpdateLightGeometry(renderer);
    this->UpdateLights(renderer);
    this->UpdateGeometry(renderer);
    this->NumberOfRenderedProps = renderer->GetNumberOfPropsRendered();
    return;
  }
  if (this->DelegatePass == nullptr)
  {
    this->Impl->Camera->Render(s);
    this->NumberOfRenderedProps = this->Impl->Camera->GetNumberOfRenderedProps();
  }
  else
  {
    this->RenderTableShaded(s, this->DelegatePass);
  }
  vtkOpenGLCheckErrorMacro("failed after Render");
}

void vtkTableShadingPass::RenderTableShaded(const vtkRenderState* s, vtkRenderPass* geometry)
{
  using Clock = std::chrono::steady_clock;
  vtkOpenGLRenderer* renderer = vtkOpenGLRenderer::SafeDownCast(s->GetRenderer());
  vtkOpenGLRenderWindow* window =
    renderer ? vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow()) : nullptr;
  if (window == nullptr)
  {
    vtkErrorMacro("vtkTableShadingPass needs a vtkOpenGLRenderer in a vtkOpenGLRenderWindow.");
    return;
  }
  int width = 0;
  int height = 0;
  int x = 0;
  int y = 0;
  if (s->GetFrameBuffer() == nullptr)
  {
    renderer->GetTiledSizeAndOrigin(&width, &height, &x, &y);
  }
  else
  {
    // An enclosing pass's framebuffer holds this renderer's viewport alone, from its origin (as
    // vtkFramebufferPass and vtkSSAOPass lay theirs out).
    int size[2] = { 0, 0 };
    s->GetWindowSize(size);
    width = size[0];
    height = size[1];
  }
  if (width <= 0 || height <= 0)
  {
    this->LastCoveredPixels = 0;
    std::fill_n(this->LastShadedRegion, 4, 0);
    return;
  }
  const bool ownSteps = geometry != this->DelegatePass;
  this->Impl->Frame.SetTableResolution(this->TableResolution);
  // Queried while the window's draw framebuffer (the composite's target) is bound.
  const WindowTarget target = QueryDrawFramebuffer();
  // With its own render steps the pass draws the opaque geometry where VTK would, after the
  // camera pass has cleared (or, as asked, kept) the target's depth: the G-buffer can use it.
  vtkOpenGLFramebufferObject* vtkTarget = VtkTarget(s, window, target, x, y);
  vtkTextureObject* sharedDepth = ownSteps ? ShareableDepth(vtkTarget, width, height) : nullptr;
  // The G-buffer drawn into the target's depth leaves the composite only colour to write:
  // straight into the target's colour texture where it has one.
  this->Impl->TargetColor =
    sharedDepth != nullptr ? UploadableColor(vtkTarget, target, width, height) : nullptr;
  this->Impl->PrepareTargets(
    window, width, height, sharedDepth == nullptr && target.Copyable() ? target.depthFormat : -1);
  this->Impl->AttachDepth(sharedDepth != nullptr ? sharedDepth : this->Impl->Depth.Get());
  vtkOpenGLState* state = window->GetState();

  vtkCamera* camera = renderer->GetActiveCamera();
  vtkMatrix4x4* worldToView = nullptr;
  vtkMatrix3x3* normalMatrix = nullptr;
  vtkMatrix4x4* viewToDisplay = nullptr;
  vtkMatrix4x4* worldToDisplay = nullptr;
  vtkOpenGLCamera::SafeDownCast(camera)->GetKeyMatrices(
    renderer, worldToView, normalMatrix, viewToDisplay, worldToDisplay);
  // The key matrices (the very ones the mappers use) are stored transposed for OpenGL.
  this->Impl->Covered = ProjectedBounds(s, glm::transpose(ToGlm(worldToDisplay)), width, height);
  const tableshade::PixelRect& covered = this->Impl->Covered;
  this->LastShadedRegion[0] = covered.x;
  this->LastShadedRegion[1] = covered.y;
  this->LastShadedRegion[2] = covered.width;
  this->LastShadedRegion[3] = covered.height;

  // This frame's tag (GBufferPacking.h): the flags target is cleared only when the
  // targets are new or the tags have run out (NextFrameTag() then clears the CPU words itself).
  bool clearFlags = true;
  if (!this->Impl->FlagsCleared)
  {
    this->Impl->Frame.ClearInputs();
    this->Impl->FlagsCleared = true;
  }
  else
  {
    clearFlags = !this->Impl->Frame.NextFrameTag();
  }

  // VTK does not rebuild a shader when ForceOpaque changes: the stage time below makes it.
  bool forcedOpaque = false;
  for (int i = 0; i < s->GetPropArrayCount() && !forcedOpaque; ++i)
  {
    forcedOpaque = HoldsForcedOpaqueActor(s->GetPropArray()[i]);
  }
  const bool dropAlphaTest = ownSteps && !forcedOpaque;
  if (dropAlphaTest != this->Impl->DropAlphaTest)
  {
    this->Impl->DropAlphaTest = dropAlphaTest;
    this->Impl->ShaderStage.Modified();
  }

  // The window's rectangle. A delegate clears the G-buffer, not the window: the background is
  // drawn here, before the G-buffer, whose draw touches no window colour, so that the window's
  // colour is there to be read before the shading starts.
  vtkOpenGLState::ScopedglViewport savedViewport(state);
  vtkOpenGLState::ScopedglScissor savedScissor(state);
  vtkOpenGLState::ScopedglEnableDisable savedScissorTest(state, GL_SCISSOR_TEST);
  state->vtkglViewport(x, y, width, height);
  state->vtkglScissor(x, y, width, height);
  state->vtkglEnable(GL_SCISSOR_TEST);
  if (!ownSteps && window->GetErase() && renderer->GetErase())
  {
    renderer->Clear();
  }
  // The copy composite writes the whole rectangle's colour: the window's own pixels where
  // nothing is covered (read back with the G-buffer). A shared depth already holds the surfaces'
  // depth; otherwise the G-buffer's is copied too, which holds 1.0 where nothing is covered, as the
  // window does once vtkOpenGLRenderer::Clear() has cleared it (unless the depth is preserved).
  // PrepareTargets gave the G-buffer's depth the target's format.
  const bool copy =
    !covered.Empty() &&
    (sharedDepth != nullptr || (target.Copyable() && window->GetErase() && renderer->GetErase() &&
                                 !renderer->GetPreserveDepthBuffer()));
  tableshade::ShadingSettings settings;
  settings.model = this->SpecularModel == REFLECTION ? tableshade::SpecularModel::Reflection
                                                     : tableshade::SpecularModel::Halfway;
  settings.localViewer = this->LocalViewer;
  tableshade::ViewProjection view;
  view.projection = glm::transpose(ToGlm(viewToDisplay));
  view.parallel = camera->GetParallelProjection() != 0;
  // The depth words are drawn only for a frame whose shading reads them: decided before the
  // draw, in which a delegate's lights pass may still move the lights (and an observer switch
  // one on), by which lights are positional.
  this->Impl->DrawsDepthWords =
    tableshade::ShadingKernel::ReadsDepth(AnyPositionalLight(renderer), settings, view);
  const Clock::time_point start = Clock::now();

  // 1. The ambient pass and the G-buffer, in one draw of the geometry.
  state->PushFramebufferBindings();
  {
    vtkOpenGLState::ScopedglViewport savedWindowViewport(state);
    vtkOpenGLState::ScopedglScissor savedWindowScissor(state);
    vtkOpenGLState::ScopedglEnableDisable savedWindowScissorTest(state, GL_SCISSOR_TEST);
    // The G-buffer holds data, not colours to blend.
    vtkOpenGLState::ScopedglEnableDisable savedBlend(state, GL_BLEND);
    state->vtkglDisable(GL_BLEND);
    this->Impl->GBuffer->Bind();
    // StartNonOrtho records the targets' size, which a delegate's camera pass reads
    // (vtkRenderState::GetWindowSize); the viewport and enables it sets are set here anyway.
    const int* lastSize = this->Impl->GBuffer->GetLastSize();
    if (lastSize[0] != width || lastSize[1] != height)
    {
      this->Impl->GBuffer->StartNonOrtho(width, height);
    }
    // The window's viewport and scissor are in window coordinates; the G-buffer holds this
    // renderer's viewport alone. Only the covered rectangle is used, but whole-target clears
    // are the fast ones (llvmpipe measured 4K G-buffer stages of 33 ms scissored, 30 ms whole).
    state->vtkglViewport(0, 0, width, height);
    state->vtkglScissor(0, 0, width, height);
    state->vtkglEnable(GL_SCISSOR_TEST);
    state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    if (sharedDepth == nullptr)
    {
      state->vtkglClearDepth(1.0);
      state->vtkglDepthMask(GL_TRUE);
      state->vtkglClear(GL_DEPTH_BUFFER_BIT);
    }
    // Flags of earlier frames' tags mark the background, zero words (tag 0) too; the surface
    // and depth-word targets need no clearing.
    if (clearFlags)
    {
      DrawIntoTargets(state, TargetCount);
      const GLuint background[4] = { 0, 0, 0, 0 };
      glClearBufferuiv(GL_COLOR, FlagsTarget, background);
    }
    // Until a polygonal mapper draws (SetShaderParameters), only the surface target is a draw
    // buffer: a delegate's glClear, undefined on integer targets, cannot touch the other targets.
    DrawIntoTargets(state, 1);
    // A state naming the G-buffer, so that a delegate's camera pass draws into its origin.
    vtkRenderState gbufferState(renderer);
    gbufferState.SetPropArrayAndCount(s->GetPropArray(), s->GetPropArrayCount());
    gbufferState.SetRequiredKeys(s->GetRequiredKeys());
    gbufferState.SetFrameBuffer(this->Impl->GBuffer);
    this->PreRender(&gbufferState);
    geometry->Render(&gbufferState);
    this->NumberOfRenderedProps += geometry->GetNumberOfRenderedProps();
    this->PostRender(&gbufferState);
    glFinish();
    this->CheckGLError("drawing the G-buffer");
    const Clock::time_point drawn = Clock::now();
    this->Impl->ReadWindowColor = copy;
    this->Impl->Window = target;
    this->Impl->WindowOrigin[0] = x;
    this->Impl->WindowOrigin[1] = y;

    // 2. and 3. Read-back into the CPU frame buffer, band by band, and diffuse and
    // table-driven specular for every light on the CPU: the runner's other threads shade each
    // band while this one reads the next.
    this->Impl->CollectLights(renderer, camera);
    this->Impl->Kernel.Prepare(this->Impl->Frame, this->Impl->Lights, settings, view);
    if (this->Impl->Kernel.ReadsDepth() && !this->Impl->DrawsDepthWords)
    {
      vtkWarningMacro("A light became positional while the G-buffer was drawn: this frame "
                      "shades it with the depth words of an earlier frame, the next with its own.");
    }
    const Clock::time_point prepared = Clock::now();
    this->LastCoveredPixels =
      static_cast<vtkIdType>(this->Impl->Kernel.ShadeWhile(this->Impl->Frame,
        this->Impl->Runner,
        covered,
        this->Impl->Gate,
        &Internals::ReadTargets,
        this->Impl.get()));
    this->CheckGLError("reading the G-buffer back");
    const Clock::time_point shaded = Clock::now();
    this->StageTimes[0] = Milliseconds(start, drawn);
    this->StageTimes[1] = Milliseconds(prepared, this->Impl->ReadDone);
    this->StageTimes[2] =
      Milliseconds(drawn, prepared) + Milliseconds(this->Impl->ReadDone, shaded);
  }
  state->PopFramebufferBindings();
  const Clock::time_point compositeStart = Clock::now();

  // 4. Composite colour and depth into the window.
  if (!covered.Empty())
  {
    state->vtkglScissor(x + covered.x, y + covered.y, covered.width, covered.height);
    this->Impl->CompositeInto(window, copy, x, y);
  }
  this->CheckGLError("compositing");
  this->StageTimes[3] = Milliseconds(compositeStart, Clock::now());
}

// The G-buffer's targets, covered rectangle only, straight into the frame buffer's packed
// storage, in bands of whole kernel tasks, each opened to the shading threads as it arrives: the
// flags of the whole band, then the surface words (and the depth words, when the shading reads
// them) between the band's covered columns; with each band the window's own colour under it,
// where the composite needs it, into the output.
void vtkTableShadingPass::Internals::ReadTargets(void* context, int)
{
  auto* self = static_cast<Internals*>(context);
  const tableshade::PixelRect& r = self->Covered;
  if (!r.Empty())
  {
    const ScopedRowLayout layout(
      self->GBuffer->GetContext()->GetState(), ScopedRowLayout::Read, self->Width);
    // Within the bands the read buffer changes by glReadBuffer itself and ends as this call
    // set it, so VTK's record of it (the state's and the framebuffer's) stays true without a
    // state call per band: VTK builds that check the state after every call (Debian's do)
    // allocate in each.
    self->GBuffer->ActivateReadBuffer(SurfaceTarget);
    const WindowColorBands windowColor(
      self->ReadWindowColor, self->Window, self->WindowOrigin[0], self->WindowOrigin[1]);
    const bool readDepth = self->Kernel.ReadsDepth();
    constexpr int Task = tableshade::ShadingKernel::RowsPerTask;
    const int tasks = (r.height + Task - 1) / Task;
    const int bandRows = Task * ((tasks + ReadBands - 1) / ReadBands);
    // An integer target's pixels of `part` into `plane`, `words` a pixel; it stays the read
    // buffer.
    const auto readTarget = [self](unsigned int target,
                              const tableshade::PixelRect& part,
                              GLenum format,
                              std::size_t words,
                              std::uint32_t* plane)
    {
      glReadBuffer(GL_COLOR_ATTACHMENT0 + target);
      if (!part.Empty())
      {
        const std::size_t first = static_cast<std::size_t>(part.y) * self->Width + part.x;
        glReadPixels(
          part.x, part.y, part.width, part.height, format, GL_UNSIGNED_INT, plane + words * first);
      }
    };
    for (int y = r.y; y < r.y + r.height; y += bandRows)
    {
      const int rows = std::min(bandRows, r.y + r.height - y);
      const tableshade::PixelRect band{ r.x, y, r.width, rows };
      windowColor.Read(band, self->Frame.Output(), self->Width);
      readTarget(FlagsTarget, band, GL_RED_INTEGER, 1, self->Frame.Flags());
      // The other words are read only between the band's outermost covered columns, which its
      // flags show: the kernel uses no other pixel's.
      const tableshade::PixelRect columns = tableshade::CoveredColumns(self->Frame, band);
      if (readDepth)
      {
        readTarget(DepthWordTarget, columns, GL_RED_INTEGER, 1, self->Frame.Depth());
      }
      readTarget(SurfaceTarget,
        columns,
        GL_RGBA_INTEGER,
        tableshade::FrameBuffer::SurfaceWords,
        self->Frame.Surface());
      self->Gate.Open(y + rows);
    }
  }
  self->ReadDone = std::chrono::steady_clock::now();
}

// The renderer's lights in view coordinates, as vtkOpenGLRenderer hands them to its shaders.
void vtkTableShadingPass::Internals::CollectLights(vtkRenderer* renderer, vtkCamera* camera)
{
  this->Lights.clear();
  const glm::mat4 worldToView = ToGlm(camera->GetModelViewTransformMatrix());
  const glm::mat3 rotation(worldToView);
  vtkLightCollection* lights = renderer->GetLights();
  vtkCollectionSimpleIterator it;
  lights->InitTraversal(it);
  while (vtkLight* light = lights->GetNextLight(it))
  {
    if (!light->GetSwitch() || !(light->GetIntensity() > 0.0))
    {
      continue;
    }
    tableshade::Light shading;
    shading.color = ToVec3(light->GetDiffuseColor()) * static_cast<float>(light->GetIntensity());
    double position[3];
    double focalPoint[3];
    light->GetTransformedPosition(position);
    light->GetTransformedFocalPoint(focalPoint);
    // VTK's light direction runs from the light to its focal point.
    const glm::vec3 travel = rotation * (ToVec3(focalPoint) - ToVec3(position));
    shading.positional = light->GetPositional() != 0;
    if (shading.positional)
    {
      shading.position = glm::vec3(worldToView * glm::vec4(ToVec3(position), 1.0f));
      shading.direction = travel;
      shading.attenuation = ToVec3(light->GetAttenuationValues());
      shading.coneAngle = static_cast<float>(light->GetConeAngle());
      shading.spotExponent = static_cast<float>(light->GetExponent());
    }
    else
    {
      shading.direction = -travel;
    }
    this->Lights.push_back(shading);
  }
}

// The output's rectangle is uploaded; then either copied, with the G-buffer's own depth unless
// the target's depth was drawn into directly (a blit, which drivers do as a copy when the
// formats match), or drawn by a quad that writes the covered pixels' colour and depth and
// discards the others.
void vtkTableShadingPass::Internals::CompositeInto(vtkOpenGLRenderWindow* window,
  bool copy,
  int originX,
  int originY)
{
  const tableshade::PixelRect& r = this->Covered;
  vtkOpenGLState* state = window->GetState();
  // Only with the target's own depth is there a TargetColor. The upload writes every channel of
  // the rectangle, whatever the scissor and the masks, as the copy's blit does with them set so.
  const bool direct = copy && this->TargetColor != nullptr;
  vtkTextureObject* destination = direct ? this->TargetColor : this->Shaded.Get();
  // On a texture unit of its own: the active one may hold a texture VTK still counts on.
  destination->Activate();
  {
    const ScopedRowLayout layout(state, ScopedRowLayout::Upload, this->Width);
    glTexSubImage2D(GL_TEXTURE_2D,
      0,
      r.x,
      r.y,
      r.width,
      r.height,
      GL_RGBA,
      GL_UNSIGNED_INT_8_8_8_8_REV,
      this->Frame.Output() + static_cast<std::size_t>(r.y) * this->Width + r.x);
  }
  destination->Deactivate();
  if (!copy)
  {
    this->DrawInto(window);
  }
  else if (!direct)
  {
    this->CopyInto(state, originX, originY);
  }
}

void vtkTableShadingPass::Internals::CopyInto(vtkOpenGLState* state, int originX, int originY)
{
  const tableshade::PixelRect& r = this->Covered;
  const bool withDepth = this->HasOwnDepth();
  // The blit honours the scissor test and the write masks; a scissored blit is no plain copy.
  // The depth mask matters only when depth is copied.
  vtkOpenGLState::ScopedglEnableDisable savedScissorTest(state, GL_SCISSOR_TEST);
  vtkOpenGLState::ScopedglColorMask savedColorMask(state);
  std::optional<vtkOpenGLState::ScopedglDepthMask> savedDepthMask;
  if (withDepth)
  {
    savedDepthMask.emplace(state);
    state->vtkglDepthMask(GL_TRUE);
  }
  state->vtkglDisable(GL_SCISSOR_TEST);
  state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  state->PushReadFramebufferBinding();
  this->CompositeSource->Bind(GL_READ_FRAMEBUFFER);
  this->CompositeSource->ActivateReadBuffer(0);
  state->vtkglBlitFramebuffer(r.x,
    r.y,
    r.x + r.width,
    r.y + r.height,
    originX + r.x,
    originY + r.y,
    originX + r.x + r.width,
    originY + r.y + r.height,
    withDepth ? GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT : GL_COLOR_BUFFER_BIT,
    GL_NEAREST);
  state->PopReadFramebufferBinding();
}

void vtkTableShadingPass::Internals::DrawInto(vtkOpenGLRenderWindow* window)
{
  vtkOpenGLState* state = window->GetState();
  if (this->Quad == nullptr)
  {
    this->Quad = new vtkOpenGLQuadHelper(window,
      vtkOpenGLRenderUtilities::GetFullScreenQuadVertexShader().c_str(),
      CompositeShader,
      "");
  }
  else
  {
    window->GetShaderCache()->ReadyShaderProgram(this->Quad->Program);
  }
  if (this->Quad->Program == nullptr || !this->Quad->Program->GetCompiled())
  {
    vtkGenericWarningMacro("vtkTableShadingPass: the composite shader did not compile.");
    return;
  }
  vtkOpenGLState::ScopedglEnableDisable savedBlend(state, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable savedDepthTest(state, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglDepthFunc savedDepthFunc(state);
  vtkOpenGLState::ScopedglDepthMask savedDepthMask(state);
  vtkOpenGLState::ScopedglColorMask savedColorMask(state);
  state->vtkglDisable(GL_BLEND);
  state->vtkglEnable(GL_DEPTH_TEST);
  state->vtkglDepthFunc(GL_ALWAYS);
  state->vtkglDepthMask(GL_TRUE);
  state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  this->Shaded->Activate();
  this->Depth->Activate();
  this->Quad->Program->SetUniformi("shadedColor", this->Shaded->GetTextureUnit());
  this->Quad->Program->SetUniformi("shadedDepth", this->Depth->GetTextureUnit());
  this->Quad->Render();
  this->Depth->Deactivate();
  this->Shaded->Deactivate();
}

void vtkTableShadingPass::ReleaseGraphicsResources(vtkWindow* w)
{
  this->Superclass::ReleaseGraphicsResources(w);
  this->Impl->Camera->ReleaseGraphicsResources(w);
  this->Impl->Release(w);
}

bool vtkTableShadingPass::PreReplaceShaderValues(std::string&,
  std::string&,
  std::string& fragmentShader,
  vtkAbstractMapper* mapper,
  vtkProp*)
{
  if (vtkOpenGLPolyDataMapper::SafeDownCast(mapper) != nullptr)
  {
    // After the texture step, so that nothing modulates the packed values afterwards.
    vtkShaderProgram::Substitute(fragmentShader,
      "//VTK::TCoord::Impl",
      "//VTK::TCoord::Impl\n  //VTK::TableShade::Impl\n",
      false);
    vtkShaderProgram::Substitute(
      fragmentShader, "//VTK::Light::Dec", "//VTK::Light::Dec\n//VTK::TableShade::Dec\n", false);
  }
  return true;
}

bool vtkTableShadingPass::PostReplaceShaderValues(std::string& vertexShader,
  std::string& geometryShader,
  std::string& fragmentShader,
  vtkAbstractMapper* mapper,
  vtkProp* prop)
{
  vtkOpenGLPolyDataMapper* polyDataMapper = vtkOpenGLPolyDataMapper::SafeDownCast(mapper);
  if (polyDataMapper == nullptr)
  {
    return true;
  }
  const bool userCode = HasUserShaderCode(prop);
  // A lit shader has a per-fragment normal and the material's colours; then the mapper's own
  // lighting result is replaced by the ambient term and the G-buffer. An unlit one (lighting
  // off, lines without normals) keeps VTK's colour, with no normal: the CPU adds nothing. So
  // does VTK's physically based shading, which is not the Phong model the table computes.
  const bool physicallyBased = fragmentShader.find("metallicUniform") != std::string::npos;
  const bool lit = !physicallyBased &&
                   fragmentShader.find("normalVCVSOutput") != std::string::npos &&
                   fragmentShader.find("specularColor") != std::string::npos &&
                   fragmentShader.find("ambientColor") != std::string::npos;
  if (lit)
  {
    vtkShaderProgram::Substitute(fragmentShader, "//VTK::TableShade::Impl", PackLit, false);
    // A texture that VTK multiplies onto the lit colour (vtkOpenGLPolyDataMapper's TCoord::Impl,
    // e.g. vtkImageActor's slice) multiplies every term here, ambient to specular: the same sum.
    const bool modulated =
      fragmentShader.find("gl_FragData[0] * tcolor") != std::string::npos ||
      fragmentShader.find("clamp(gl_FragData[0],0.0,1.0) * tcolor") != std::string::npos;
    const bool frontOnly = fragmentShader.find("showTexturesOnBackface") != std::string::npos;
    const char* modulation =
      !modulated  ? "vec3(1.0)"
      : frontOnly ? "(gl_FrontFacing || showTexturesOnBackface) ? tcolor.rgb : vec3(1.0)"
                  : "tcolor.rgb";
    vtkShaderProgram::Substitute(
      fragmentShader, "//VTK::TableShade::Modulation", modulation, false);
    // The vertex stage runs once a vertex and, in llvmpipe, on one thread; the fragment stage
    // once a fragment, on all. The material goes where there are fewer: at 1080p a 25k-point
    // sphere drew faster packing per vertex, a 500k-point one slower (an eighth of the
    // viewport's pixels, the threshold, lies between them). The mapper's vertex buffer is built
    // by now; a composite mapper's holds all its blocks.
    vtkOpenGLVertexBufferObjectGroup* vertices = polyDataMapper->GetVBOs();
    const int vertexCount = vertices != nullptr ? vertices->GetNumberOfTuples("vertexMC") : 0;
    const bool fewVertices =
      vertexCount > 0 && static_cast<vtkIdType>(vertexCount) * 8 <
                           static_cast<vtkIdType>(this->Impl->Width) * this->Impl->Height;
    const bool perVertex = !modulated && fewVertices && !userCode &&
                           PackMaterialPerVertex(vertexShader, geometryShader, fragmentShader);
    vtkShaderProgram::Substitute(fragmentShader,
      "//VTK::TableShade::Material",
      perVertex ? VertexMaterial : FragmentMaterial,
      false);
  }
  else
  {
    vtkShaderProgram::Substitute(fragmentShader, "//VTK::TableShade::Impl", PackUnlit, false);
  }
  // DropAlphaTest is off while any actor of the frame, assembly parts included, is forced
  // opaque; the opacity argument holds for actors only.
  if (this->Impl->DropAlphaTest && vtkActor::SafeDownCast(prop) != nullptr && !userCode)
  {
    DropAlphaTestOfOpaqueProps(fragmentShader);
  }
  vtkShaderProgram::Substitute(fragmentShader,
    "//VTK::TableShade::Dec",
    std::string(ColourPacking) + PackingDeclarations,
    false);
  vtkShaderProgram::Substitute(fragmentShader, "gl_FragData[", "tableVtkColor[", true);
  vtkShaderProgram::Substitute(fragmentShader, "//VTK::System::Dec", PackingExtension, false);
  return true;
}

vtkMTimeType vtkTableShadingPass::GetShaderStageMTime()
{
  return this->Impl->ShaderStage.GetMTime();
}

bool vtkTableShadingPass::SetShaderParameters(vtkShaderProgram* program,
  vtkAbstractMapper* mapper,
  vtkProp* prop,
  vtkOpenGLVertexArrayObject*)
{
  if (!this->Impl->GBuffer)
  {
    return true;
  }
  const bool polyData = vtkOpenGLPolyDataMapper::SafeDownCast(mapper) != nullptr;
  vtkOpenGLState* state = this->Impl->GBuffer->GetContext()->GetState();
  if (IsDrawFramebuffer(state, this->Impl->GBuffer))
  {
    const unsigned int targets = this->Impl->DrawsDepthWords ? TargetCount : DepthWordTarget;
    // Other mappers (volumes, images) only know one colour output.
    DrawIntoTargets(state, polyData ? targets : 1u);
  }
  if (polyData && program != nullptr && program->IsUniformUsed("tableRowFront"))
  {
    // The table row of the material's specular power (and of the back faces' own property).
    tableshade::SpecularTable& table = this->Impl->Frame.Table();
    const auto rowField = [&table](vtkProperty* property)
    {
      return property != nullptr
               ? table.RowFor(static_cast<float>(property->GetSpecularPower())) + 1
               : 0;
    };
    vtkActor* actor = vtkActor::SafeDownCast(prop);
    const int front = actor != nullptr ? rowField(actor->GetProperty()) : 0;
    const int back = actor != nullptr && actor->GetBackfaceProperty() != nullptr
                       ? rowField(actor->GetBackfaceProperty())
                       : front;
    program->SetUniformi("tableRowFront", front);
    program->SetUniformi("tableRowBack", back);
  }
  if (polyData && program != nullptr && program->IsUniformUsed("tableFrameTag"))
  {
    program->SetUniformi("tableFrameTag", static_cast<int>(this->Impl->Frame.FrameTag()));
  }
  return true;
}
