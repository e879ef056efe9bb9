// SPDX-License-Identifier: BSD-3-Clause
#include "MultisampledGBuffer.h"

#include "GBufferPacking.h"
#include "PixelRowLayout.h"
#include "ShadingKernel.h"

#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderUtilities.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <algorithm>

namespace tableshade::rendering
{
namespace
{
constexpr int MaximumSamples = 8;

// Each sample's surface: 0 for the first sample's, 1 and up for the others in the order they
// first appear, 15 for none (a sample with another frame's tag). The first sample's words go
// to the single-sampled targets as they are, with the count of the other surfaces. SAMPLES is
// a constant, so that the loops unroll: an interior pixel costs its samples' fetches and one
// comparison each with the first.
const char* const ClassifyShader = R"(
uniform highp usampler2DMS surfaceSamples;
uniform highp usampler2DMS flagsSamples;
uniform highp usampler2DMS wordSamples;
in vec2 texCoord;
uniform ivec2 size;
uniform int frameTag;
uniform int compareWords;
layout(location = 0) out uvec4 surfaceOut;
layout(location = 1) out uint flagsOut;
layout(location = 2) out uint depthWordOut;
layout(location = 3) out uint sampleMapOut;
void main()
{
  ivec2 p = ivec2(texCoord * vec2(size));
  uvec4 surface[SAMPLES];
  uint flags[SAMPLES];
  uint depthWord[SAMPLES];
  bool covered[SAMPLES];
  bool alike = true;
  for (int i = 0; i < SAMPLES; ++i)
  {
    flags[i] = texelFetch(flagsSamples, p, i).r;
    covered[i] = (flags[i] >> 28u) == uint(frameTag);
    surface[i] = covered[i] ? texelFetch(surfaceSamples, p, i) : uvec4(0u);
    depthWord[i] = compareWords != 0 || i == 0 ? texelFetch(wordSamples, p, i).r : 0u;
    alike = alike && flags[i] == flags[0] && surface[i] == surface[0] &&
      (compareWords == 0 || depthWord[i] == depthWord[0]);
  }
  uint map = 0u;
  uint next = 1u;
  if (!alike || !covered[0])
  {
    uint record[SAMPLES];
    map = 0xFFFFFFFFu;
    for (int i = 0; i < SAMPLES; ++i)
    {
      uint r = 15u;
      if (covered[i])
      {
        r = i == 0 ? 0u : 15u;
        for (int j = 0; j < i; ++j)
        {
          if (r == 15u && record[j] != 15u && flags[j] == flags[i] && surface[j] == surface[i] &&
            (compareWords == 0 || depthWord[j] == depthWord[i]))
          {
            r = record[j];
          }
        }
        if (r == 15u)
        {
          r = next;
          next += 1u;
        }
      }
      record[i] = r;
      map = (map & ~(15u << (4u * uint(i)))) | (r << (4u * uint(i)));
    }
  }
  uint extra = min(next - 1u, 3u) << 14u;
  uint mixed = map != 0u && map != 0xFFFFFFFFu ? 4096u : 0u;
  surfaceOut = surface[0];
  flagsOut = (covered[0] ? flags[0] : 0u) | extra | mixed;
  depthWordOut = depthWord[0];
  sampleMapOut = map;
}
)";

// A slot's surface: the words of the first sample that shows its record, tagged 1 (the record
// frame's own tag), or none.
const char* const GatherShader = R"(
uniform highp usampler2DMS surfaceSamples;
uniform highp usampler2DMS flagsSamples;
uniform highp usampler2DMS wordSamples;
uniform highp usampler2D sampleMap;
uniform highp usampler2D slotPixels;
uniform highp usampler2D slotRecords;
in vec2 texCoord;
uniform ivec2 size;
layout(location = 0) out uvec4 surfaceOut;
layout(location = 1) out uint flagsOut;
layout(location = 2) out uint depthWordOut;
void main()
{
  ivec2 t = ivec2(texCoord * vec2(size));
  uint record = texelFetch(slotRecords, t, 0).r;
  surfaceOut = uvec4(0u);
  flagsOut = 0u;
  depthWordOut = 0u;
  if (record == 0u)
  {
    return;
  }
  uint pixel = texelFetch(slotPixels, t, 0).r;
  ivec2 p = ivec2(int(pixel & 0xFFFFu), int(pixel >> 16u));
  uint map = texelFetch(sampleMap, p, 0).r;
  for (int i = 0; i < SAMPLES; ++i)
  {
    if (((map >> (4u * uint(i))) & 15u) == record)
    {
      surfaceOut = texelFetch(surfaceSamples, p, i);
      flagsOut = (texelFetch(flagsSamples, p, i).r & 0x0FFFFFFFu) | (1u << 28u);
      depthWordOut = texelFetch(wordSamples, p, i).r;
      return;
    }
  }
}
)";

// What the composite writes of a pixel's samples: the first sample's surface's colour from the
// frame, the others' from the compact list, and the G-buffer's depth; each sample exactly its
// own surface's, so that what VTK draws afterwards into the uncovered samples, and its
// resolve, meet what they meet in VTK's own frame. Three ways:
// - MASKED (GL 4.0's gl_SampleMask, the depth copied beforehand), a quad: once a pixel, the
//   first sample's surface into the samples that show it.
// - MASKED and SLOTS, a point at each slot's pixel: its surface into the samples that show it.
// - otherwise a quad a sample (sampleIndex, under the sample mask), with its depth; the slot
//   found by a binary search of the slots' pixel words.
const char* const CompositeShader = R"(
uniform sampler2D shadedColor;
uniform highp usampler2D sampleMap;
uniform sampler2DMS sampleDepth;
uniform highp usampler2D slotPixels;
uniform sampler2D slotColors;
uniform int slotCount;
uniform int slotWidth;
uniform int slotsComplete;
uniform int sampleIndex;
uniform ivec2 coveredFrom;
uniform ivec2 coveredTo;
#ifdef SLOTS
flat in ivec2 slotPixel;
flat in int slot;
flat in int slotRecord;
uniform ivec2 viewOrigin;
#else
in vec2 texCoord;
#endif
//VTK::Output::Dec
// The first slot of pixel p.
int firstSlot(ivec2 p)
{
  uint key = uint(p.x) | (uint(p.y) << 16u);
  int low = 0;
  int high = slotCount;
  while (low < high)
  {
    int middle = (low + high) / 2;
    if (texelFetch(slotPixels, ivec2(middle % slotWidth, middle / slotWidth), 0).r < key)
    {
      low = middle + 1;
    }
    else
    {
      high = middle;
    }
  }
  return low;
}
vec4 slotColor(int at)
{
  return texelFetch(slotColors, ivec2(at % slotWidth, at / slotWidth), 0);
}
// Whether pixel p's other surfaces have slots: all have, unless the frame's were cut short.
bool hasSlots(ivec2 p)
{
  if (slotsComplete != 0)
  {
    return true;
  }
  int at = firstSlot(p);
  uint key = uint(p.x) | (uint(p.y) << 16u);
  return at < slotCount &&
    texelFetch(slotPixels, ivec2(at % slotWidth, at / slotWidth), 0).r == key;
}
// The samples of `map` that show `record`.
int samplesShowing(uint map, uint record)
{
  int mask = 0;
  for (int i = 0; i < SAMPLES; ++i)
  {
    mask |= ((map >> (4u * uint(i))) & 15u) == record ? 1 << i : 0;
  }
  return mask;
}
void main()
{
#ifdef SLOTS
  ivec2 p = slotPixel;
  // A point wider than a pixel (a point size VTK left set) writes its pixel alone.
  if (ivec2(gl_FragCoord.xy) - viewOrigin != p)
  {
    discard;
  }
#else
  ivec2 p = ivec2(texCoord * vec2(textureSize(sampleMap, 0)));
#endif
  // The scissor as well: llvmpipe lets samples of the pixels just left of and below a
  // multisampled scissor box through.
  if (any(lessThan(p, coveredFrom)) || any(greaterThanEqual(p, coveredTo)))
  {
    discard;
  }
  uint map = texelFetch(sampleMap, p, 0).r;
#if defined(MASKED) && defined(SLOTS)
  int mask = samplesShowing(map, uint(slotRecord));
  if (mask == 0)
  {
    discard;
  }
  gl_SampleMask[0] = mask;
  gl_FragData[0] = slotColor(slot);
#elif defined(MASKED)
  int mask = map == 0u ? -1 : samplesShowing(map, 0u);
  if (map != 0u && !hasSlots(p))
  {
    // Its other surfaces lost: the first sample's stands for them.
    for (int i = 0; i < SAMPLES; ++i)
    {
      mask |= ((map >> (4u * uint(i))) & 15u) != 15u ? 1 << i : 0;
    }
  }
  if (mask == 0)
  {
    discard;
  }
  gl_SampleMask[0] = mask;
  gl_FragData[0] = texelFetch(shadedColor, p, 0);
#else
  uint record = (map >> (4u * uint(sampleIndex))) & 15u;
  if (record == 15u)
  {
    discard;
  }
  gl_FragData[0] = record == 0u || !hasSlots(p) ? texelFetch(shadedColor, p, 0)
                                               : slotColor(firstSlot(p) + int(record) - 1);
  gl_FragDepth = texelFetch(sampleDepth, p, sampleIndex).r;
#endif
}
)";

// A point at the centre of each slot's pixel, its slot by gl_VertexID.
const char* const SlotPointShader = R"(//VTK::System::Dec
uniform highp usampler2D slotPixels;
uniform highp usampler2D slotRecords;
uniform int slotWidth;
uniform ivec2 viewSize;
flat out ivec2 slotPixel;
flat out int slot;
flat out int slotRecord;
void main()
{
  ivec2 at = ivec2(gl_VertexID % slotWidth, gl_VertexID / slotWidth);
  uint word = texelFetch(slotPixels, at, 0).r;
  slot = gl_VertexID;
  slotRecord = int(texelFetch(slotRecords, at, 0).r);
  slotPixel = ivec2(int(word & 0xFFFFu), int(word >> 16u));
  gl_Position = vec4((vec2(slotPixel) + 0.5) / vec2(viewSize) * 2.0 - 1.0, 0.0, 1.0);
  gl_PointSize = 1.0;
}
)";

vtkSmartPointer<vtkTextureObject> MakeTexture(vtkOpenGLRenderWindow* window, int samples)
{
  auto texture = vtkSmartPointer<vtkTextureObject>::New();
  texture->SetContext(window);
  texture->SetSamples(static_cast<unsigned int>(samples));
  if (samples == 0)
  {
    texture->SetMinificationFilter(vtkTextureObject::Nearest);
    texture->SetMagnificationFilter(vtkTextureObject::Nearest);
    texture->SetWrapS(vtkTextureObject::ClampToEdge);
    texture->SetWrapT(vtkTextureObject::ClampToEdge);
  }
  return texture;
}

void AllocateUnsigned(vtkTextureObject* texture, int width, int height, bool four)
{
  texture->SetInternalFormat(four ? GL_RGBA32UI : GL_R32UI);
  texture->SetFormat(four ? GL_RGBA_INTEGER : GL_RED_INTEGER);
  texture->SetDataType(GL_UNSIGNED_INT);
  texture->Allocate2D(width, height, four ? 4 : 1, VTK_UNSIGNED_INT);
}

void ReleaseTexture(vtkSmartPointer<vtkTextureObject>& texture, vtkWindow* window)
{
  if (texture)
  {
    texture->ReleaseGraphicsResources(window);
  }
  texture = nullptr;
}

void ReleaseFramebuffer(vtkSmartPointer<vtkOpenGLFramebufferObject>& framebuffer, vtkWindow* window)
{
  if (framebuffer)
  {
    framebuffer->ReleaseGraphicsResources(window);
  }
  framebuffer = nullptr;
}

// The program of `quad`, made on first use from the code `fragment()` gives (only then: the
// steady frames build no string), ready to draw; null where it did not compile.
template<typename Code>
vtkShaderProgram* ReadyQuad(vtkOpenGLRenderWindow* window,
  vtkOpenGLQuadHelper*& quad,
  Code fragment)
{
  if (quad == nullptr)
  {
    quad = new vtkOpenGLQuadHelper(window,
      vtkOpenGLRenderUtilities::GetFullScreenQuadVertexShader().c_str(),
      fragment().c_str(),
      "");
  }
  else
  {
    window->GetShaderCache()->ReadyShaderProgram(quad->Program);
  }
  if (quad->Program == nullptr || !quad->Program->GetCompiled())
  {
    return nullptr;
  }
  return quad->Program;
}

// A framebuffer of `window` with `count` colour targets and, if given, a depth target; it is
// left bound (the caller pushes and pops the bindings).
vtkSmartPointer<vtkOpenGLFramebufferObject> MakeFramebuffer(vtkOpenGLRenderWindow* window,
  vtkTextureObject* const* colors,
  unsigned int count,
  vtkTextureObject* depth)
{
  auto framebuffer = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
  framebuffer->SetContext(window);
  framebuffer->Bind();
  for (unsigned int i = 0; i < count; ++i)
  {
    framebuffer->AddColorAttachment(i, colors[i]);
  }
  if (depth != nullptr)
  {
    framebuffer->AddDepthAttachment(depth);
  }
  return framebuffer;
}

const char* Incomplete(vtkOpenGLFramebufferObject* framebuffer)
{
  framebuffer->Bind(GL_DRAW_FRAMEBUFFER);
  const char* status = nullptr;
  return vtkOpenGLFramebufferObject::GetFrameBufferStatus(GL_DRAW_FRAMEBUFFER, status) ? nullptr
                                                                                       : status;
}

void DrawBuffers(unsigned int count)
{
  const GLenum buffers[4] = {
    GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2, GL_COLOR_ATTACHMENT3
  };
  glDrawBuffers(static_cast<GLsizei>(count), buffers);
}
} // namespace

MultisampledGBuffer::MultisampledGBuffer() = default;

MultisampledGBuffer::~MultisampledGBuffer()
{
  this->ReleaseQuads();
}

int MultisampledGBuffer::SupportedSamples(int samples)
{
  if (samples < 2 || samples > MaximumSamples)
  {
    return 0;
  }
  GLint integerSamples = 0;
  GLint depthSamples = 0;
  glGetIntegerv(GL_MAX_INTEGER_SAMPLES, &integerSamples);
  glGetIntegerv(GL_MAX_DEPTH_TEXTURE_SAMPLES, &depthSamples);
  return samples <= integerSamples && samples <= depthSamples ? samples : 0;
}

bool MultisampledGBuffer::Prepare(vtkOpenGLRenderWindow* window,
  int width,
  int height,
  int samples,
  int depthFormat,
  vtkTextureObject* const targets[TargetCount],
  std::string& problem)
{
  problem.clear();
  depthFormat = depthFormat >= 0 ? depthFormat : vtkTextureObject::Float32;
  if (this->MaxRows == 0)
  {
    GLint size = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &size);
    this->MaxRows = std::max(static_cast<int>(size), 1);
  }
  const bool sameTargets =
    this->Classified && this->Classified->GetColorAttachmentAsTextureObject(0) == targets[0];
  if (this->Multisampled && sameTargets && width == this->Width && height == this->Height &&
      samples == this->Samples_ && depthFormat == this->DepthFormat_)
  {
    return false;
  }
  if (samples != this->Samples_)
  {
    // Their code is made for a sample count.
    this->ReleaseQuads();
  }
  // Multisampled textures cannot be resized: all are made anew.
  for (auto& target : this->SampleTargets)
  {
    ReleaseTexture(target, window);
  }
  ReleaseTexture(this->SampleDepth, window);
  ReleaseTexture(this->SampleMap, window);
  ReleaseFramebuffer(this->Multisampled, window);
  ReleaseFramebuffer(this->Classified, window);
  for (unsigned int i = 0; i < TargetCount; ++i)
  {
    this->SampleTargets[i] = MakeTexture(window, samples);
    AllocateUnsigned(this->SampleTargets[i], width, height, i == SurfaceTarget);
  }
  this->SampleDepth = MakeTexture(window, samples);
  this->SampleDepth->AllocateDepth(width, height, depthFormat);
  this->DepthFormat_ = depthFormat;
  this->SampleMap = MakeTexture(window, 0);
  AllocateUnsigned(this->SampleMap, width, height, false);

  vtkOpenGLState* state = window->GetState();
  state->PushFramebufferBindings();
  vtkTextureObject* const sampleTargets[TargetCount] = {
    this->SampleTargets[0], this->SampleTargets[1], this->SampleTargets[2]
  };
  this->Multisampled = MakeFramebuffer(window, sampleTargets, TargetCount, this->SampleDepth);
  vtkTextureObject* const classified[TargetCount + 1] = {
    targets[0], targets[1], targets[2], this->SampleMap
  };
  this->Classified = MakeFramebuffer(window, classified, TargetCount + 1, nullptr);
  for (vtkOpenGLFramebufferObject* framebuffer :
    { this->Multisampled.Get(), this->Classified.Get() })
  {
    if (const char* status = Incomplete(framebuffer))
    {
      problem = std::string("its multisampled targets are incomplete, ") + status;
      break;
    }
  }
  state->PopFramebufferBindings();
  this->Width = width;
  this->Height = height;
  this->Samples_ = samples;
  return true;
}

void MultisampledGBuffer::Classify(vtkOpenGLRenderWindow* window,
  const PixelRect& covered,
  std::uint32_t frameTag,
  bool compareWords)
{
  vtkOpenGLState* state = window->GetState();
  this->Classified->Bind();
  if (covered.Empty())
  {
    return;
  }
  vtkShaderProgram* program =
    ReadyQuad(window, this->ClassifyQuad, [this] { return this->WithSamples(ClassifyShader); });
  if (program == nullptr)
  {
    // Nothing covered rather than the words of an earlier frame.
    vtkGenericWarningMacro("vtkTableShadingPass: the sample classification did not compile.");
    state->vtkglScissor(covered.x, covered.y, covered.width, covered.height);
    state->vtkglEnable(GL_SCISSOR_TEST);
    DrawBuffers(TargetCount + 1);
    const GLuint none[4] = { 0, 0, 0, 0 };
    glClearBufferuiv(GL_COLOR, FlagsTarget, none);
    this->Classified->ActivateDrawBuffers(TargetCount + 1);
    return;
  }
  vtkOpenGLState::ScopedglEnableDisable savedDepthTest(state, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable savedBlend(state, GL_BLEND);
  state->vtkglDisable(GL_DEPTH_TEST);
  state->vtkglDisable(GL_BLEND);
  state->vtkglViewport(0, 0, this->Width, this->Height);
  state->vtkglScissor(covered.x, covered.y, covered.width, covered.height);
  state->vtkglEnable(GL_SCISSOR_TEST);
  DrawBuffers(TargetCount + 1);
  for (unsigned int i = 0; i < TargetCount; ++i)
  {
    this->SampleTargets[i]->Activate();
  }
  program->SetUniformi("surfaceSamples", this->SampleTargets[SurfaceTarget]->GetTextureUnit());
  program->SetUniformi("flagsSamples", this->SampleTargets[FlagsTarget]->GetTextureUnit());
  program->SetUniformi("wordSamples", this->SampleTargets[DepthWordTarget]->GetTextureUnit());
  program->SetUniformi("frameTag", static_cast<int>(frameTag));
  program->SetUniformi("compareWords", compareWords ? 1 : 0);
  const int size[2] = { this->Width, this->Height };
  program->SetUniform2i("size", size);
  this->ClassifyQuad->Render();
  for (auto& target : this->SampleTargets)
  {
    target->Deactivate();
  }
  // The read-back reads the single-sampled targets one by one; the draw buffers are the
  // framebuffer's own state, told to VTK's record too.
  this->Classified->ActivateDrawBuffers(TargetCount + 1);
}

bool MultisampledGBuffer::PrepareSlotTargets(vtkOpenGLRenderWindow* window, int rows)
{
  if (rows <= this->SlotRows && this->Gathered)
  {
    return true;
  }
  int capacity = std::max(this->SlotRows, 1);
  while (capacity < rows)
  {
    capacity *= 2;
  }
  capacity = std::min(capacity, this->MaxRows);
  try
  {
    this->Records.Resize(SlotWidth, capacity);
  }
  catch (const std::bad_alloc&)
  {
    return false;
  }
  const auto allocate = [&](vtkSmartPointer<vtkTextureObject>& texture, bool four)
  {
    if (!texture)
    {
      texture = MakeTexture(window, 0);
      AllocateUnsigned(texture, SlotWidth, capacity, four);
    }
    else
    {
      texture->Resize(SlotWidth, capacity);
    }
  };
  allocate(this->SlotPixels, false);
  allocate(this->SlotRecords, false);
  for (unsigned int i = 0; i < TargetCount; ++i)
  {
    allocate(this->SlotTargets[i], i == SurfaceTarget);
  }
  if (!this->SlotColors)
  {
    this->SlotColors = MakeTexture(window, 0);
    this->SlotColors->Allocate2D(SlotWidth, capacity, 4, VTK_UNSIGNED_CHAR);
  }
  else
  {
    this->SlotColors->Resize(SlotWidth, capacity);
  }
  if (!this->Gathered)
  {
    vtkOpenGLState* state = window->GetState();
    state->PushFramebufferBindings();
    vtkTextureObject* const slotTargets[TargetCount] = {
      this->SlotTargets[0], this->SlotTargets[1], this->SlotTargets[2]
    };
    this->Gathered = MakeFramebuffer(window, slotTargets, TargetCount, nullptr);
    state->PopFramebufferBindings();
  }
  this->SlotRows = capacity;
  return true;
}

ShadedPixels MultisampledGBuffer::ShadeExtraRecords(vtkOpenGLRenderWindow* window,
  const ShadingKernel& kernel,
  const SpecularTable& table,
  TaskRunner& runner,
  bool readDepth)
{
  this->SlotBytesRead = 0;
  const int rows = this->Slots_.Rows(SlotWidth);
  if (rows == 0)
  {
    return {};
  }
  vtkShaderProgram* program =
    ReadyQuad(window, this->GatherQuad, [this] { return this->WithSamples(GatherShader); });
  if (program == nullptr || !this->PrepareSlotTargets(window, rows) ||
      !this->Slots_.Pad(SlotWidth, ShadingKernel::RecordPadding))
  {
    // The composite gives the edge pixels' samples their first surface instead.
    this->Slots_.Drop();
  }
  if (!this->Slots_.Complete())
  {
    if (!this->ReportedIncomplete)
    {
      vtkGenericWarningMacro("vtkTableShadingPass: the other surfaces of some edge pixels could "
                             "not be gathered (out of memory, too many for the GL's textures, "
                             "or the gathering did not compile): those samples show the first "
                             "sample's surface.");
      this->ReportedIncomplete = true;
    }
  }
  else
  {
    this->ReportedIncomplete = false;
  }
  if (this->Slots_.Count() == 0)
  {
    return {};
  }
  vtkOpenGLState* state = window->GetState();
  {
    const ScopedRowLayout layout(state, ScopedRowLayout::Upload, SlotWidth);
    for (const auto& upload : { std::make_pair(this->SlotPixels.Get(), this->Slots_.Pixels()),
           std::make_pair(this->SlotRecords.Get(), this->Slots_.Records()) })
    {
      upload.first->Activate();
      glTexSubImage2D(
        GL_TEXTURE_2D, 0, 0, 0, SlotWidth, rows, GL_RED_INTEGER, GL_UNSIGNED_INT, upload.second);
      upload.first->Deactivate();
    }
  }
  state->PushFramebufferBindings();
  this->Gathered->Bind();
  {
    vtkOpenGLState::ScopedglEnableDisable savedDepthTest(state, GL_DEPTH_TEST);
    vtkOpenGLState::ScopedglEnableDisable savedBlend(state, GL_BLEND);
    vtkOpenGLState::ScopedglViewport savedViewport(state);
    vtkOpenGLState::ScopedglScissor savedScissor(state);
    state->vtkglDisable(GL_DEPTH_TEST);
    state->vtkglDisable(GL_BLEND);
    state->vtkglViewport(0, 0, SlotWidth, rows);
    state->vtkglScissor(0, 0, SlotWidth, rows);
    DrawBuffers(TargetCount);
    for (auto& target : this->SampleTargets)
    {
      target->Activate();
    }
    this->SampleMap->Activate();
    this->SlotPixels->Activate();
    this->SlotRecords->Activate();
    program->SetUniformi("surfaceSamples", this->SampleTargets[SurfaceTarget]->GetTextureUnit());
    program->SetUniformi("flagsSamples", this->SampleTargets[FlagsTarget]->GetTextureUnit());
    program->SetUniformi("wordSamples", this->SampleTargets[DepthWordTarget]->GetTextureUnit());
    program->SetUniformi("sampleMap", this->SampleMap->GetTextureUnit());
    program->SetUniformi("slotPixels", this->SlotPixels->GetTextureUnit());
    program->SetUniformi("slotRecords", this->SlotRecords->GetTextureUnit());
    const int size[2] = { SlotWidth, rows };
    program->SetUniform2i("size", size);
    this->GatherQuad->Render();
    this->SlotRecords->Deactivate();
    this->SlotPixels->Deactivate();
    this->SampleMap->Deactivate();
    for (auto& target : this->SampleTargets)
    {
      target->Deactivate();
    }
    this->Gathered->ActivateDrawBuffers(TargetCount);

    // As in the frame's read-back: VTK's record says the surface target, where it ends.
    this->Gathered->ActivateReadBuffer(SurfaceTarget);
    const ScopedRowLayout layout(state, ScopedRowLayout::Read, SlotWidth);
    const auto read = [rows](unsigned int target, GLenum format, std::uint32_t* into)
    {
      glReadBuffer(GL_COLOR_ATTACHMENT0 + target);
      glReadPixels(0, 0, SlotWidth, rows, format, GL_UNSIGNED_INT, into);
    };
    read(FlagsTarget, GL_RED_INTEGER, this->Records.Flags());
    std::size_t words = FrameBuffer::SurfaceWords + 1;
    if (readDepth)
    {
      read(DepthWordTarget, GL_RED_INTEGER, this->Records.Depth());
      ++words;
    }
    read(SurfaceTarget, GL_RGBA_INTEGER, this->Records.Surface());
    this->SlotBytesRead =
      static_cast<std::size_t>(rows) * SlotWidth * words * sizeof(std::uint32_t);
  }
  state->PopFramebufferBindings();

  kernel.ShadeRecords(
    this->Records, rows, table, this->Slots_.Pixels(), this->Width, this->Height, runner);
  ShadedPixels firstUncovered;
  for (std::uint32_t slot : this->Slots_.UncoveredFirstSamples())
  {
    const std::uint32_t flags = this->Records.Flags()[slot];
    if ((flags >> packing::FrameTagShift) == this->Records.FrameTag())
    {
      ++firstUncovered.covered;
      firstUncovered.lit += (flags & packing::LitBit) != 0 ? 1 : 0;
    }
  }
  {
    const ScopedRowLayout layout(state, ScopedRowLayout::Upload, SlotWidth);
    this->SlotColors->Activate();
    glTexSubImage2D(GL_TEXTURE_2D,
      0,
      0,
      0,
      SlotWidth,
      rows,
      GL_RGBA,
      GL_UNSIGNED_INT_8_8_8_8_REV,
      this->Records.Output());
    this->SlotColors->Deactivate();
  }
  return firstUncovered;
}

bool MultisampledGBuffer::SampleMasks()
{
  // VTK's shaders are GLSL 1.50, where gl_SampleMask is the extension's.
  return GLEW_ARB_sample_shading;
}

std::string MultisampledGBuffer::CompositeCode(bool masked, bool slots) const
{
  return std::string("//VTK::System::Dec\n") +
         (masked ? "#if __VERSION__ < 400\n#extension GL_ARB_sample_shading : require\n#endif\n"
                   "#define MASKED\n"
                 : "") +
         (slots ? "#define SLOTS\n" : "") + "#define SAMPLES " + std::to_string(this->Samples_) +
         "\n" + CompositeShader;
}

void MultisampledGBuffer::SetCompositeInputs(vtkShaderProgram* program,
  vtkTextureObject* shadedColor,
  const PixelRect& covered)
{
  const bool slots = this->Slots_.Count() > 0 && this->SlotColors;
  // Without slots no sample shows another surface than its pixel's first: never read.
  program->SetUniformi(
    "slotPixels", slots ? this->SlotPixels->GetTextureUnit() : this->SampleMap->GetTextureUnit());
  program->SetUniformi(
    "slotColors", slots ? this->SlotColors->GetTextureUnit() : shadedColor->GetTextureUnit());
  program->SetUniformi("shadedColor", shadedColor->GetTextureUnit());
  program->SetUniformi("sampleMap", this->SampleMap->GetTextureUnit());
  program->SetUniformi("sampleDepth", this->SampleDepth->GetTextureUnit());
  program->SetUniformi("slotCount", static_cast<int>(this->Slots_.Count()));
  program->SetUniformi("slotWidth", SlotWidth);
  program->SetUniformi("slotsComplete", this->Slots_.Complete() ? 1 : 0);
  const int from[2] = { covered.x, covered.y };
  const int to[2] = { covered.x + covered.width, covered.y + covered.height };
  program->SetUniform2i("coveredFrom", from);
  program->SetUniform2i("coveredTo", to);
}

void MultisampledGBuffer::Composite(vtkOpenGLRenderWindow* window,
  vtkTextureObject* shadedColor,
  const PixelRect& covered,
  bool copyDepth)
{
  const bool slots = this->Slots_.Count() > 0 && this->SlotColors;
  bool masked = copyDepth && SampleMasks() && !this->MaskedFailed;
  vtkShaderProgram* program = nullptr;
  vtkShaderProgram* points = nullptr;
  if (masked)
  {
    program =
      ReadyQuad(window, this->MaskedQuad, [this] { return this->CompositeCode(true, false); });
    if (program != nullptr && slots)
    {
      if (this->SlotPointsProgram == nullptr)
      {
        const std::string code = this->CompositeCode(true, true);
        this->SlotPointsProgram =
          window->GetShaderCache()->ReadyShaderProgram(SlotPointShader, code.c_str(), "");
      }
      points = this->SlotPointsProgram != nullptr && this->SlotPointsProgram->GetCompiled()
                 ? this->SlotPointsProgram
                 : nullptr;
    }
    if (program == nullptr || (slots && points == nullptr))
    {
      // The draw a sample serves every GL.
      vtkGenericWarningMacro("vtkTableShadingPass: the sample-mask composite did not compile; "
                             "the composite draws a sample at a time instead.");
      this->MaskedFailed = true;
      masked = false;
    }
  }
  vtkOpenGLQuadHelper*& quad = masked ? this->MaskedQuad : this->CompositeQuad;
  if (!masked)
  {
    program =
      ReadyQuad(window, this->CompositeQuad, [this] { return this->CompositeCode(false, false); });
  }
  if (program == nullptr)
  {
    vtkGenericWarningMacro("vtkTableShadingPass: the multisampled composite did not compile.");
    return;
  }
  vtkOpenGLState* state = window->GetState();
  vtkOpenGLState::ScopedglEnableDisable savedBlend(state, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable savedDepthTest(state, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable savedMultisample(state, GL_MULTISAMPLE);
  vtkOpenGLState::ScopedglDepthFunc savedDepthFunc(state);
  vtkOpenGLState::ScopedglDepthMask savedDepthMask(state);
  vtkOpenGLState::ScopedglColorMask savedColorMask(state);
  state->vtkglDisable(GL_BLEND);
  state->vtkglEnable(GL_MULTISAMPLE);
  state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  state->vtkglDepthMask(GL_TRUE);
  if (copyDepth)
  {
    // Every sample's depth in one copy; the draws then write colour alone.
    this->CopyDepth(state, covered);
    state->vtkglDisable(GL_DEPTH_TEST);
  }
  else
  {
    // Against the target's own depth, which may hold what the G-buffer's did not (a depth
    // preserved, or left from the previous frame).
    state->vtkglEnable(GL_DEPTH_TEST);
    state->vtkglDepthFunc(GL_LEQUAL);
  }
  shadedColor->Activate();
  this->SampleMap->Activate();
  this->SampleDepth->Activate();
  if (slots)
  {
    this->SlotPixels->Activate();
    this->SlotRecords->Activate();
    this->SlotColors->Activate();
  }
  // The points' program, made ready above, is bound: the quad's again.
  window->GetShaderCache()->ReadyShaderProgram(program);
  this->SetCompositeInputs(program, shadedColor, covered);
  if (masked)
  {
    quad->Render();
    if (slots)
    {
      window->GetShaderCache()->ReadyShaderProgram(points);
      this->SetCompositeInputs(points, shadedColor, covered);
      points->SetUniformi("slotRecords", this->SlotRecords->GetTextureUnit());
      const int viewSize[2] = { this->Width, this->Height };
      points->SetUniform2i("viewSize", viewSize);
      int viewport[4];
      state->vtkglGetIntegerv(GL_VIEWPORT, viewport);
      points->SetUniform2i("viewOrigin", viewport);
      // The points' size is the shader's (VTK leaves glPointSize as its last points had it);
      // VTK does not track this switch.
      const GLboolean programPointSize = glIsEnabled(GL_PROGRAM_POINT_SIZE);
      glEnable(GL_PROGRAM_POINT_SIZE);
      this->SlotPoints->Bind();
      glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(this->Slots_.Count()));
      this->SlotPoints->Release();
      if (!programPointSize)
      {
        glDisable(GL_PROGRAM_POINT_SIZE);
      }
    }
  }
  else
  {
    // GL 3.2's sample mask writes one sample at a time, with its own depth.
    glEnable(GL_SAMPLE_MASK);
    for (int sample = 0; sample < this->Samples_; ++sample)
    {
      glSampleMaski(0, 1u << sample);
      program->SetUniformi("sampleIndex", sample);
      quad->Render();
    }
    glSampleMaski(0, ~0u);
    glDisable(GL_SAMPLE_MASK);
  }
  if (slots)
  {
    this->SlotColors->Deactivate();
    this->SlotRecords->Deactivate();
    this->SlotPixels->Deactivate();
  }
  this->SampleDepth->Deactivate();
  this->SampleMap->Deactivate();
  shadedColor->Deactivate();
}

void MultisampledGBuffer::LoadDepth(vtkOpenGLState* state, unsigned int framebuffer)
{
  vtkOpenGLState::ScopedglEnableDisable savedScissorTest(state, GL_SCISSOR_TEST);
  vtkOpenGLState::ScopedglDepthMask savedDepthMask(state);
  state->vtkglDisable(GL_SCISSOR_TEST);
  state->vtkglDepthMask(GL_TRUE);
  state->PushFramebufferBindings();
  this->Multisampled->Bind(GL_DRAW_FRAMEBUFFER);
  state->vtkglBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer);
  state->vtkglBlitFramebuffer(0,
    0,
    this->Width,
    this->Height,
    0,
    0,
    this->Width,
    this->Height,
    GL_DEPTH_BUFFER_BIT,
    GL_NEAREST);
  state->PopFramebufferBindings();
}

void MultisampledGBuffer::CopyDepth(vtkOpenGLState* state, const PixelRect& covered)
{
  // A multisampled blit copies sample for sample between identical rectangles; it honours the
  // scissor test, and copies nothing where the depth mask is off.
  vtkOpenGLState::ScopedglEnableDisable savedScissorTest(state, GL_SCISSOR_TEST);
  state->vtkglDisable(GL_SCISSOR_TEST);
  state->PushReadFramebufferBinding();
  this->Multisampled->Bind(GL_READ_FRAMEBUFFER);
  state->vtkglBlitFramebuffer(covered.x,
    covered.y,
    covered.x + covered.width,
    covered.y + covered.height,
    covered.x,
    covered.y,
    covered.x + covered.width,
    covered.y + covered.height,
    GL_DEPTH_BUFFER_BIT,
    GL_NEAREST);
  state->PopReadFramebufferBinding();
}

std::string MultisampledGBuffer::WithSamples(const char* code) const
{
  return std::string(IntegerOutputsPrelude()) + "#define SAMPLES " +
         std::to_string(this->Samples_) + "\n" + code;
}

void MultisampledGBuffer::ReleaseQuads()
{
  delete this->ClassifyQuad;
  delete this->GatherQuad;
  delete this->CompositeQuad;
  delete this->MaskedQuad;
  this->ClassifyQuad = nullptr;
  this->GatherQuad = nullptr;
  this->CompositeQuad = nullptr;
  this->MaskedQuad = nullptr;
  this->SlotPointsProgram = nullptr;
  this->MaskedFailed = false;
}

void MultisampledGBuffer::Release(vtkWindow* window)
{
  static_assert(TargetCount == 3, "every target is released below");
  this->ReleaseQuads();
  for (auto* texture : { &this->SampleTargets[0],
         &this->SampleTargets[1],
         &this->SampleTargets[2],
         &this->SampleDepth,
         &this->SampleMap,
         &this->SlotPixels,
         &this->SlotRecords,
         &this->SlotTargets[0],
         &this->SlotTargets[1],
         &this->SlotTargets[2],
         &this->SlotColors })
  {
    ReleaseTexture(*texture, window);
  }
  this->SlotPoints->ReleaseGraphicsResources();
  for (auto* framebuffer : { &this->Multisampled, &this->Classified, &this->Gathered })
  {
    ReleaseFramebuffer(*framebuffer, window);
  }
  this->Width = 0;
  this->Height = 0;
  this->Samples_ = 0;
  this->SlotRows = 0;
}

} // namespace tableshade::rendering
