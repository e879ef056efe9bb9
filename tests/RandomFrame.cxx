// SPDX-License-Identifier: BSD-3-Clause
#include "RandomFrame.h"

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>

namespace tableshade::test
{
namespace
{
float Uniform(std::mt19937& random, float low, float high)
{
  return std::uniform_real_distribution<float>(low, high)(random);
}

glm::vec3 Direction(std::mt19937& random)
{
  std::normal_distribution<float> gauss;
  return glm::normalize(glm::vec3(gauss(random), gauss(random), gauss(random)));
}

glm::vec3 Color(std::mt19937& random, float high)
{
  return { Uniform(random, 0.0f, high), Uniform(random, 0.0f, high), Uniform(random, 0.0f, high) };
}
} // namespace

RandomFrame MakeRandomFrame(FrameBuffer& frame, std::mt19937& random, int maxLights)
{
  RandomFrame result;
  const bool parallel = Uniform(random, 0.0f, 1.0f) < 0.3f;
  result.view.projection = parallel
    ? glm::ortho(-4.0f, 4.0f, -3.0f, 3.0f, 0.5f, 40.0f)
    : glm::perspective(glm::radians(Uniform(random, 20.0f, 60.0f)), 4.0f / 3.0f, 0.5f, 40.0f);
  result.settings.model =
    Uniform(random, 0.0f, 1.0f) < 0.5f ? SpecularModel::Halfway : SpecularModel::Reflection;
  result.settings.localViewer = Uniform(random, 0.0f, 1.0f) < 0.5f;

  const int lightCount = std::uniform_int_distribution<int>(1, maxLights)(random);
  for (int i = 0; i < lightCount; ++i)
  {
    Light light;
    light.color = Color(random, 1.0f) * Uniform(random, 0.2f, 1.5f);
    const int kind = std::uniform_int_distribution<int>(0, 2)(random);
    light.positional = kind > 0;
    light.direction = Direction(random);
    light.position = { Uniform(random, -6.0f, 6.0f), Uniform(random, -6.0f, 6.0f),
      Uniform(random, -20.0f, 3.0f) };
    light.attenuation = { 1.0f, Uniform(random, 0.0f, 0.1f), Uniform(random, 0.0f, 0.01f) };
    if (kind == 2)
    {
      light.coneAngle = Uniform(random, 10.0f, 89.0f);
      light.spotExponent = Uniform(random, 0.0f, 128.0f);
      // Aim roughly at the view volume so that cones cover pixels.
      light.direction =
        glm::normalize(glm::vec3(0.0f, 0.0f, -10.0f) - light.position + 3.0f * Direction(random));
    }
    result.lights.push_back(light);
  }

  const float exponents[] = { 0.0f, 0.5f, 1.0f, 7.3f, 40.0f, 127.9f, 128.0f,
    Uniform(random, 0.0f, 128.0f) };
  SpecularRow rows[8];
  for (int i = 0; i < 8; ++i)
  {
    rows[i] = frame.Table().RowFor(exponents[i]);
  }
  frame.ClearInputs();
  for (int y = 0; y < frame.Height(); ++y)
  {
    for (int x = 0; x < frame.Width(); ++x)
    {
      if (Uniform(random, 0.0f, 1.0f) < 0.1f)
      {
        continue;
      }
      GBufferPixel pixel;
      pixel.covered = true;
      // A few surfaces drawn without lighting, as lines without normals are.
      pixel.lit = Uniform(random, 0.0f, 1.0f) >= 0.03f;
      pixel.normal = Direction(random) * std::pow(10.0f, Uniform(random, -3.0f, 3.0f));
      pixel.ambient = Color(random, 0.3f);
      pixel.diffuse = Color(random, 0.8f);
      pixel.specular = Color(random, 0.8f);
      pixel.viewZ = -Uniform(random, 0.6f, 39.0f); // inside the clipping range, 0.5 to 40
      pixel.row = rows[std::uniform_int_distribution<int>(0, 7)(random)];
      frame.SetPixel(x, y, pixel);
    }
  }
  return result;
}

} // namespace tableshade::test
