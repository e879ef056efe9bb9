// SPDX-License-Identifier: BSD-3-Clause
#include "MultisampledShaders.h"

namespace tableshade::rendering
{

// Each sample's surface: 0 for the first sample's, 1 and up for the others in the order they
// first appear, 15 for none (a sample with another frame's tag). The first sample's words go
// to the single-sampled targets as they are, with the count of the other surfaces. SAMPLES is
// a constant, so that the loops unroll: an interior pixel costs its samples' fetches and one
// comparison each with the first.
const char* const SampleClassifyShader = R"(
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
const char* const SampleGatherShader = R"(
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

// What the composite writes of a pixel's samples: the first sample's surface's color from the
// frame, the others' from the compact list, and the G-buffer's depth; each sample exactly its
// own surface's, so that what VTK draws afterwards into the uncovered samples, and its
// resolve, meet what they meet in VTK's own frame. Three ways:
// - MASKED (GL 4.0's gl_SampleMask, the depth copied beforehand), a quad: once a pixel, the
//   first sample's surface into the samples that show it.
// - MASKED and SLOTS, a point at each slot's pixel: its surface into the samples that show it.
// - otherwise a quad a sample (sampleIndex, under the sample mask), with its depth; the slot
//   found by a binary search of the slots' pixel words.
const char* const SampleCompositeShader = R"(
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

} // namespace tableshade::rendering
