// SPDX-License-Identifier: BSD-3-Clause
#include "SyntheticScene.h"

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>
#include <limits>

namespace tableshade::test
{
namespace
{
struct Sphere
{
  glm::vec3 center;
  float radius;
  glm::vec3 color;
  float specularPower;
};

constexpr float Ambient = 0.1f;
constexpr float Diffuse = 0.7f;
constexpr float Specular = 0.6f;

// Distance along the unit ray from the origin to the sphere, or infinity.
float Intersect(const glm::vec3& ray, const Sphere& sphere)
{
  const float b = glm::dot(ray, sphere.center);
  const float c = glm::dot(sphere.center, sphere.center) - sphere.radius * sphere.radius;
  const float discriminant = b * b - c;
  if (discriminant < 0.0f)
  {
    return std::numeric_limits<float>::infinity();
  }
  const float t = b - std::sqrt(discriminant);
  return t > 0.0f ? t : std::numeric_limits<float>::infinity();
}
} // namespace

SyntheticScene MakeSphereScene(FrameBuffer& frame)
{
  const Sphere spheres[] = {
    { { -2.6f, 0.0f, -10.0f }, 1.2f, { 0.9f, 0.3f, 0.2f }, 5.0f },
    { { 0.0f, 0.4f, -11.0f }, 1.5f, { 0.3f, 0.8f, 0.3f }, 30.0f },
    { { 2.6f, -0.2f, -9.5f }, 1.1f, { 0.3f, 0.4f, 0.95f }, 128.0f },
    { { 0.0f, -41.5f, -12.0f }, 40.0f, { 0.8f, 0.8f, 0.75f }, 7.3f },
  };
  SyntheticScene scene;
  const float aspect = frame.Height() > 0
    ? static_cast<float>(frame.Width()) / static_cast<float>(frame.Height())
    : 1.0f;
  scene.view.projection = glm::perspective(glm::radians(30.0f), aspect, 1.0f, 100.0f);

  Light key;
  key.direction = { -0.4f, 0.5f, 1.0f };
  key.color = { 0.8f, 0.8f, 0.75f };
  Light fill;
  fill.direction = { 0.7f, 0.1f, 0.6f };
  fill.color = { 0.25f, 0.25f, 0.3f };
  Light spot;
  spot.positional = true;
  spot.position = { 0.0f, 6.0f, -6.0f };
  spot.direction = glm::vec3(0.0f, -1.5f, -11.0f) - spot.position;
  spot.coneAngle = 35.0f;
  spot.spotExponent = 4.0f;
  spot.color = { 0.6f, 0.55f, 0.4f };
  spot.attenuation = { 1.0f, 0.02f, 0.0f };
  scene.lights = { key, fill, spot };

  SpecularTable& table = frame.Table();
  SpecularRow rows[4];
  for (int i = 0; i < 4; ++i)
  {
    rows[i] = table.RowFor(spheres[i].specularPower);
  }
  frame.ClearInputs();
  const glm::mat4 inverse = glm::inverse(scene.view.projection);
  for (int y = 0; y < frame.Height(); ++y)
  {
    for (int x = 0; x < frame.Width(); ++x)
    {
      const glm::vec4 ndc(2.0f * (x + 0.5f) / frame.Width() - 1.0f,
        2.0f * (y + 0.5f) / frame.Height() - 1.0f, 1.0f, 1.0f);
      const glm::vec4 far = inverse * ndc;
      const glm::vec3 ray = glm::normalize(glm::vec3(far) / far.w);
      float nearest = std::numeric_limits<float>::infinity();
      int hit = -1;
      for (int i = 0; i < 4; ++i)
      {
        const float t = Intersect(ray, spheres[i]);
        if (t < nearest)
        {
          nearest = t;
          hit = i;
        }
      }
      if (hit < 0)
      {
        continue;
      }
      const Sphere& sphere = spheres[hit];
      const glm::vec3 point = nearest * ray;
      GBufferPixel pixel;
      pixel.covered = true;
      pixel.lit = true;
      pixel.viewZ = point.z;
      // A non-unit normal, as interpolation leaves them: the kernel must divide by |N|.
      pixel.normal = (point - sphere.center) * (0.7f + 0.2f * hit);
      pixel.ambient = Ambient * sphere.color;
      pixel.diffuse = Diffuse * sphere.color;
      pixel.specular = glm::vec3(Specular);
      pixel.row = rows[hit];
      frame.SetPixel(x, y, pixel);
    }
  }
  return scene;
}

} // namespace tableshade::test
