// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer over the kernel's inputs: arbitrary bits for every G-buffer word, arbitrary floats
// for the lights, the materials' exponents and the projection. Whatever comes in, every color
// must be finite and in [0, 1], and the 8-bit output its rounding.
#include "ShadingKernel.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace
{
// Reads the fuzzer's bytes as floats; zeros once they run out.
class Floats
{
public:
  Floats(const std::uint8_t* data, std::size_t size)
    : Data(data)
    , Size(size)
  {
  }
  float Next()
  {
    float value = 0.0f;
    if (this->Offset + sizeof value <= this->Size)
    {
      std::memcpy(&value, this->Data + this->Offset, sizeof value);
      this->Offset += sizeof value;
    }
    return value;
  }
  glm::vec3 Next3() { return { this->Next(), this->Next(), this->Next() }; }
  std::uint32_t NextWord()
  {
    const float value = this->Next();
    std::uint32_t word = 0;
    std::memcpy(&word, &value, sizeof word);
    return word;
  }

private:
  const std::uint8_t* Data;
  std::size_t Size;
  std::size_t Offset = 0;
};
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  Floats in(data, size);
  tableshade::FrameBuffer frame(64);
  frame.Resize(5, 3);
  const float exponents[3] = { in.Next(), in.Next(), in.Next() };
  for (float n : exponents)
  {
    frame.Table().RowFor(n);
  }
  for (std::size_t i = 0; i < frame.PixelCount(); ++i)
  {
    for (std::size_t w = 0; w < tableshade::FrameBuffer::SurfaceWords; ++w)
    {
      frame.Surface()[tableshade::FrameBuffer::SurfaceWords * i + w] = in.NextWord();
    }
    frame.Flags()[i] = in.NextWord();
    frame.Depth()[i] = in.NextWord();
    if (i % 2 == 1)
    {
      // Half the pixels carry the frame's tag, so that their arbitrary words are shaded.
      constexpr int shift = tableshade::packing::FrameTagShift;
      std::uint32_t& flags = frame.Flags()[i];
      flags = (flags & ((1u << shift) - 1u)) | frame.FrameTag() << shift;
    }
  }
  std::vector<tableshade::Light> lights(3);
  for (tableshade::Light& light : lights)
  {
    light.positional = in.Next() > 0.0f;
    light.color = in.Next3();
    light.direction = in.Next3();
    light.position = in.Next3();
    light.attenuation = in.Next3();
    light.coneAngle = in.Next();
    light.spotExponent = in.Next();
  }
  tableshade::ShadingSettings settings;
  settings.model =
    in.Next() > 0.0f ? tableshade::SpecularModel::Reflection : tableshade::SpecularModel::Halfway;
  settings.localViewer = in.Next() > 0.0f;
  tableshade::ViewProjection view;
  in.Next(); // once the projection's kind, which the matrix now tells; kept for the corpus
  for (int c = 0; c < 4; ++c)
  {
    for (int r = 0; r < 4; ++r)
    {
      view.projection[c][r] = in.Next();
    }
  }
  tableshade::ShadingKernel kernel;
  kernel.Prepare(frame, lights, settings, view);
  tableshade::LinearImage linear(frame.Width(), frame.Height());
  kernel.ShadeRect(frame, { 0, 0, frame.Width(), frame.Height() }, &linear);
  for (std::size_t i = 0; i < frame.PixelCount(); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      const float v = linear.Data(c)[i];
      if (!(std::isfinite(v) && v >= 0.0f && v <= 1.0f))
      {
        std::abort();
      }
      if (((frame.Output()[i] >> (8 * c)) & 0xFFu) != static_cast<std::uint32_t>(v * 255.0f + 0.5f))
      {
        std::abort();
      }
    }
  }
  return 0;
}
