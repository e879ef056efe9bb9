// SPDX-License-Identifier: BSD-3-Clause
#include "ReferenceShading.h"
#include "ShadingKernel.h"

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/trigonometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

namespace
{
using namespace tableshade;

constexpr float NaN = std::numeric_limits<float>::quiet_NaN();
constexpr float Inf = std::numeric_limits<float>::infinity();

// A 1x1 frame whose pixel faces the camera from the middle of the view volume.
struct OnePixel
{
  FrameBuffer frame;
  ViewProjection view;
  ShadingSettings settings;
  std::vector<Light> lights;

  OnePixel()
  {
    this->frame.Resize(1, 1);
    this->frame.ClearInputs(0.0f, 0.0f, 0.0f);
    this->view.projection = glm::perspective(glm::radians(30.0f), 1.0f, 1.0f, 10.0f);
    this->Set(Plane::Depth, 0.9f);
    this->SetNormal(0.0f, 0.0f, 1.0f);
    this->Set(Plane::AmbientR, 0.1f);
    this->Set(Plane::AmbientG, 0.1f);
    this->Set(Plane::AmbientB, 0.1f);
    for (Plane p : { Plane::DiffuseR, Plane::DiffuseG, Plane::DiffuseB })
    {
      this->Set(p, 0.5f);
    }
    for (Plane p : { Plane::SpecularR, Plane::SpecularG, Plane::SpecularB })
    {
      this->Set(p, 0.4f);
    }
    this->frame.SpecularRows()[0] = this->frame.Table().RowFor(20.0f);
    this->lights.push_back(Light{});
  }
  void Set(Plane plane, float value) { this->frame.Data(plane)[0] = value; }
  void SetNormal(float x, float y, float z)
  {
    this->Set(Plane::NormalX, x);
    this->Set(Plane::NormalY, y);
    this->Set(Plane::NormalZ, z);
  }
  glm::vec3 Shade()
  {
    ShadingKernel kernel;
    kernel.Prepare(this->frame, this->lights, this->settings, this->view);
    kernel.ShadeRows(this->frame, 0, 1);
    return { this->frame.Data(Plane::OutputR)[0],
      this->frame.Data(Plane::OutputG)[0],
      this->frame.Data(Plane::OutputB)[0] };
  }
};

void ExpectUnitInterval(const glm::vec3& c)
{
  for (int i = 0; i < 3; ++i)
  {
    EXPECT_TRUE(std::isfinite(c[i]));
    EXPECT_GE(c[i], 0.0f);
    EXPECT_LE(c[i], 1.0f);
  }
}

TEST(KernelEdgeCases, HeadOnHeadlightGivesAmbientPlusDiffusePlusFullSpecular)
{
  OnePixel p;
  p.settings.localViewer = false;
  const glm::vec3 c = p.Shade();
  EXPECT_NEAR(c.x, 0.1f + 0.5f + 0.4f * 1.0f, 1e-6f);
}

TEST(KernelEdgeCases, ZeroLengthAndNonFiniteNormalsShadeAsAmbient)
{
  for (const glm::vec3 n : { glm::vec3(0.0f),
         glm::vec3(NaN, 0.0f, 1.0f),
         glm::vec3(Inf, 0.0f, 0.0f),
         glm::vec3(1e-30f, 0.0f, 0.0f),
         glm::vec3(3e38f, 3e38f, 3e38f) })
  {
    OnePixel p;
    p.SetNormal(n.x, n.y, n.z);
    const glm::vec3 c = p.Shade();
    ExpectUnitInterval(c);
    EXPECT_FLOAT_EQ(c.x, 0.1f) << n.x << " " << n.y << " " << n.z;
  }
}

TEST(KernelEdgeCases, TinyAndHugeNormalsShadeLikeUnitOnes)
{
  OnePixel unit;
  const glm::vec3 expected = unit.Shade();
  for (float length : { 1e-6f, 1e-3f, 1e3f, 1e6f })
  {
    OnePixel p;
    p.SetNormal(0.0f, 0.0f, length);
    const glm::vec3 c = p.Shade();
    EXPECT_NEAR(c.x, expected.x, 1e-6f) << length;
  }
}

TEST(KernelEdgeCases, DegenerateHalfwayVectorGivesNoSpecular)
{
  // L = -V: the light is straight behind the surface as seen from the viewer.
  OnePixel p;
  p.settings.localViewer = false;
  p.lights[0].direction = { 0.0f, 0.0f, -1.0f };
  p.SetNormal(0.0f, 0.0f, -1.0f); // facing the light
  const glm::vec3 c = p.Shade();
  ExpectUnitInterval(c);
  EXPECT_NEAR(c.x, 0.1f + 0.5f, 1e-6f);
}

TEST(KernelEdgeCases, BackFacingToTheLightContributesNothing)
{
  OnePixel p;
  p.lights[0].direction = { 0.0f, 0.0f, -1.0f };
  EXPECT_FLOAT_EQ(p.Shade().x, 0.1f);
}

TEST(KernelEdgeCases, NonFiniteInputsGiveFiniteOutput)
{
  OnePixel p;
  p.Set(Plane::AmbientR, NaN);
  p.Set(Plane::DiffuseG, Inf);
  p.Set(Plane::SpecularB, -Inf);
  p.Set(Plane::Depth, 0.5f);
  const glm::vec3 c = p.Shade();
  ExpectUnitInterval(c);
  EXPECT_EQ(c.y, 1.0f);

  OnePixel q;
  q.Set(Plane::Depth, NaN);
  ExpectUnitInterval(q.Shade());
}

TEST(KernelEdgeCases, BrokenLightsAreSwitchedOff)
{
  OnePixel p;
  p.lights[0].color = { NaN, 1.0f, 1.0f };
  Light zeroDirection;
  zeroDirection.direction = glm::vec3(0.0f);
  Light farAway;
  farAway.positional = true;
  farAway.position = { Inf, 0.0f, 0.0f };
  Light nonPositive;
  nonPositive.positional = true;
  nonPositive.position = { 0.0f, 0.0f, 0.0f };
  nonPositive.attenuation = { 0.0f, 0.0f, 0.0f };
  p.lights.push_back(zeroDirection);
  p.lights.push_back(farAway);
  p.lights.push_back(nonPositive);
  const glm::vec3 c = p.Shade();
  EXPECT_FLOAT_EQ(c.x, 0.1f);
}

TEST(KernelEdgeCases, PositionalLightOnTheSurfaceIsFinite)
{
  OnePixel p;
  p.Shade();
  // Put the light exactly where the pixel's surface point is.
  const glm::mat4 inverse = glm::inverse(p.view.projection);
  const glm::vec4 point = inverse * glm::vec4(0.0f, 0.0f, 2.0f * 0.9f - 1.0f, 1.0f);
  p.lights[0].positional = true;
  p.lights[0].position = glm::vec3(point) / point.w;
  p.lights[0].attenuation = { 0.0f, 1.0f, 0.0f };
  ExpectUnitInterval(p.Shade());
}

TEST(KernelEdgeCases, SpotConeEdgeIsHardAndFalloffUsesTheTable)
{
  OnePixel p;
  p.Shade();
  const glm::mat4 inverse = glm::inverse(p.view.projection);
  const glm::vec4 h = inverse * glm::vec4(0.0f, 0.0f, 2.0f * 0.9f - 1.0f, 1.0f);
  const glm::vec3 point = glm::vec3(h) / h.w;
  Light spot;
  spot.positional = true;
  spot.position = point + glm::vec3(0.0f, 0.0f, 2.0f);
  spot.coneAngle = 30.0f;
  spot.spotExponent = 2.0f;
  // Axis 20 degrees off the surface point: inside the cone, falloff cos(20)^2.
  const float angle = glm::radians(20.0f);
  spot.direction = { std::sin(angle), 0.0f, -std::cos(angle) };
  p.lights = { spot };
  p.settings.localViewer = false;
  const ReferencePixel reference = ReferenceShade(p.frame, p.lights, p.settings, p.view, 0, 0);
  const glm::vec3 inside = p.Shade();
  EXPECT_NEAR(inside.x, reference.color.x, 1e-5);
  EXPECT_GT(inside.x, 0.1f + 0.5f * 0.8f);
  // 31 degrees off: outside, ambient only.
  const float outsideAngle = glm::radians(31.0f);
  p.lights[0].direction = { std::sin(outsideAngle), 0.0f, -std::cos(outsideAngle) };
  EXPECT_FLOAT_EQ(p.Shade().x, 0.1f);
  // A cone of 90 degrees or more is no spot (VTK's rule): full light however it points.
  p.lights[0].coneAngle = 90.0f;
  p.lights[0].direction = { 1.0f, 0.0f, 0.0f };
  EXPECT_NEAR(p.Shade().x, 0.1f + 0.5f + 0.4f, 1e-5f);
}

TEST(KernelEdgeCases, UncoveredPixelsKeepTheirAmbientColour)
{
  OnePixel p;
  p.Set(Plane::Depth, 1.0f);
  p.Set(Plane::AmbientR, 0.25f);
  EXPECT_FLOAT_EQ(p.Shade().x, 0.25f);
}

TEST(KernelEdgeCases, UnknownTableRowGivesNoSpecular)
{
  OnePixel p;
  p.frame.SpecularRows()[0] = 999;
  p.settings.localViewer = false;
  EXPECT_NEAR(p.Shade().x, 0.1f + 0.5f, 1e-6f);
}

TEST(KernelEdgeCases, EmptyFramesAndNoLights)
{
  FrameBuffer empty;
  empty.Resize(0, 0);
  ShadingKernel kernel;
  kernel.Prepare(empty, {}, ShadingSettings{}, ViewProjection{});
  SerialRunner runner;
  kernel.Shade(empty, runner);
  OnePixel p;
  p.lights.clear();
  EXPECT_FLOAT_EQ(p.Shade().x, 0.1f);
}

TEST(KernelEdgeCases, ArbitraryBitPatternsGiveFiniteOutputInTheUnitInterval)
{
  std::mt19937 random(99);
  const auto anyFloat = [&]
  {
    const std::uint32_t bits = random();
    float value = 0.0f;
    std::memcpy(&value, &bits, sizeof value);
    return value;
  };
  for (int trial = 0; trial < 2000; ++trial)
  {
    OnePixel p;
    for (int plane = 0; plane < static_cast<int>(Plane::OutputR); ++plane)
    {
      p.Set(static_cast<Plane>(plane), anyFloat());
    }
    Light light;
    light.positional = trial % 2 == 0;
    light.color = { anyFloat(), anyFloat(), anyFloat() };
    light.direction = { anyFloat(), anyFloat(), anyFloat() };
    light.position = { anyFloat(), anyFloat(), anyFloat() };
    light.attenuation = { anyFloat(), anyFloat(), anyFloat() };
    light.coneAngle = anyFloat();
    light.spotExponent = anyFloat();
    p.lights = { light, light };
    p.settings.model = trial % 3 == 0 ? SpecularModel::Reflection : SpecularModel::Halfway;
    ExpectUnitInterval(p.Shade());
  }
}

} // namespace
