// SPDX-License-Identifier: BSD-3-Clause
#include "ReferenceShading.h"
#include "ShadingKernel.h"
#include "TaskRunner.h"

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

// Colors the G-buffer's 12 bits hold exactly, so that expected sums are exact too.
constexpr float Ambient = 400.0f / 4095.0f;
constexpr float Diffuse = 2048.0f / 4095.0f;
constexpr float Specular = 1638.0f / 4095.0f;

// A 1x1 frame whose pixel faces the camera from the middle of the view volume.
struct OnePixel
{
  FrameBuffer frame;
  GBufferPixel pixel;
  ViewProjection view;
  ShadingSettings settings;
  std::vector<Light> lights;

  OnePixel()
  {
    this->frame.Resize(1, 1);
    this->view.projection = glm::perspective(glm::radians(30.0f), 1.0f, 1.0f, 10.0f);
    this->pixel.covered = true;
    this->pixel.lit = true;
    this->pixel.viewZ = -4.0f;
    this->pixel.normal = { 0.0f, 0.0f, 1.0f };
    this->pixel.ambient = glm::vec3(Ambient);
    this->pixel.diffuse = glm::vec3(Diffuse);
    this->pixel.specular = glm::vec3(Specular);
    this->pixel.row = this->frame.Table().RowFor(20.0f);
    this->lights.push_back(Light{});
  }
  /// The kernel's color before rounding to 8 bits.
  glm::vec3 Shade()
  {
    this->frame.SetPixel(0, 0, this->pixel);
    return this->ShadePacked();
  }
  glm::vec3 ShadePacked()
  {
    ShadingKernel kernel;
    kernel.Prepare(this->frame, this->lights, this->settings, this->view);
    LinearImage linear(1, 1);
    kernel.ShadeRect(this->frame, { 0, 0, 1, 1 }, &linear);
    return { linear.At(0, 0, 0), linear.At(1, 0, 0), linear.At(2, 0, 0) };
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
  EXPECT_NEAR(c.x, Ambient + Diffuse + Specular * 1.0f, 1e-6f);
}

// VTK's headlight takes pow(max(0, N.z), SpecularPower): at SpecularPower 0 a pixel facing away
// from the light gets the whole specular term (pow(0, 0) = 1), and only its ambient otherwise.
TEST(KernelEdgeCases, ZeroPowerFacingAwayGivesTheWholeSpecularTermOnlyWhereAsked)
{
  for (const bool asked : { false, true })
  {
    for (const float power : { 0.0f, 20.0f })
    {
      OnePixel p;
      p.settings.localViewer = false;
      p.settings.zeroPowerFacingAway = asked;
      p.pixel.normal = { 0.0f, 0.6f, -0.8f };
      p.pixel.row = p.frame.Table().RowFor(power);
      const glm::vec3 c = p.Shade();
      const float expected = asked && power == 0.0f ? Ambient + Specular : Ambient;
      EXPECT_NEAR(c.x, expected, 1e-6f) << "asked " << asked << ", power " << power;
    }
  }
  // Facing the light, power 0 gives the whole specular term either way.
  OnePixel facing;
  facing.settings.localViewer = false;
  facing.pixel.row = facing.frame.Table().RowFor(0.0f);
  EXPECT_NEAR(facing.Shade().x, Ambient + Diffuse + Specular, 1e-6f);
}

TEST(KernelEdgeCases, ZeroLengthAndNonFiniteNormalsShadeAsAmbient)
{
  // The packing marks such pixels unlit (the G-buffer shader does the same).
  for (const glm::vec3 n : { glm::vec3(0.0f), glm::vec3(NaN, 0.0f, 1.0f),
         glm::vec3(Inf, 0.0f, 0.0f), glm::vec3(0.0f, -Inf, 0.0f) })
  {
    OnePixel p;
    p.pixel.normal = n;
    const glm::vec3 c = p.Shade();
    ExpectUnitInterval(c);
    EXPECT_FLOAT_EQ(c.x, Ambient) << n.x << " " << n.y << " " << n.z;
  }
}

TEST(KernelEdgeCases, TinyAndHugeNormalsShadeLikeUnitOnes)
{
  OnePixel unit;
  const glm::vec3 expected = unit.Shade();
  for (float length : { 1e-30f, 1e-6f, 1e-3f, 1e3f, 1e6f, 3e38f })
  {
    OnePixel p;
    p.pixel.normal = { 0.0f, 0.0f, length };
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
  p.pixel.normal = { 0.0f, 0.0f, -1.0f }; // facing the light
  const glm::vec3 c = p.Shade();
  ExpectUnitInterval(c);
  EXPECT_NEAR(c.x, Ambient + Diffuse, 1e-6f);
}

TEST(KernelEdgeCases, BackFacingToTheLightContributesNothing)
{
  OnePixel p;
  p.lights[0].direction = { 0.0f, 0.0f, -1.0f };
  EXPECT_FLOAT_EQ(p.Shade().x, Ambient);
}

TEST(KernelEdgeCases, NonFiniteInputsGiveFiniteOutput)
{
  OnePixel p;
  p.pixel.ambient.r = NaN;
  p.pixel.diffuse.g = Inf;
  p.pixel.specular.b = -Inf;
  p.pixel.viewZ = -2.0f;
  const glm::vec3 c = p.Shade();
  ExpectUnitInterval(c);
  EXPECT_EQ(c.y, 1.0f);

  for (const float z : { NaN, Inf, -Inf, 0.0f, 1e30f })
  {
    OnePixel q;
    q.pixel.viewZ = z;
    q.lights[0].positional = true; // the depth word is read
    q.lights[0].position = { 0.0f, 0.0f, 1.0f };
    ExpectUnitInterval(q.Shade());
  }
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
  EXPECT_FLOAT_EQ(c.x, Ambient);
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
  const test::ReferencePixel reference =
    test::ReferenceShade(p.frame, p.lights, p.settings, p.view, 0, 0);
  const glm::vec3 inside = p.Shade();
  EXPECT_NEAR(inside.x, reference.color.x, 1e-5);
  EXPECT_GT(inside.x, Ambient + Diffuse * 0.8f);
  // 31 degrees off: outside, ambient only.
  const float outsideAngle = glm::radians(31.0f);
  p.lights[0].direction = { std::sin(outsideAngle), 0.0f, -std::cos(outsideAngle) };
  EXPECT_FLOAT_EQ(p.Shade().x, Ambient);
  // A negative angle is its opposite, as VTK's shader takes its cosine.
  p.lights[0].coneAngle = -30.0f;
  EXPECT_FLOAT_EQ(p.Shade().x, Ambient);
  p.lights[0].direction = spot.direction;
  EXPECT_NEAR(p.Shade().x, inside.x, 1e-6f);
  // A cone of 90 degrees or more is no spot (VTK's rule): full light however it points.
  p.lights[0].coneAngle = 90.0f;
  p.lights[0].direction = { 1.0f, 0.0f, 0.0f };
  EXPECT_NEAR(p.Shade().x, Ambient + Diffuse + Specular, 1e-5f);
}

// VTK's shaders take max(0, s)^n: with a power of 0 the specular term is whole wherever the
// light reaches, also where the reflection points away from the viewer (R.V < 0).
TEST(KernelEdgeCases, PowerZeroGivesFullSpecularOnTheWholeLitSide)
{
  OnePixel p;
  p.settings.localViewer = false;
  p.settings.model = SpecularModel::Reflection;
  p.pixel.normal = glm::normalize(glm::vec3(2.0f, 0.0f, 1.0f)); // R = (0.8, 0, -0.6)
  p.pixel.row = p.frame.Table().RowFor(0.0f);
  const glm::vec3 c = p.Shade();
  const test::ReferencePixel reference =
    test::ReferenceShade(p.frame, p.lights, p.settings, p.view, 0, 0);
  const float diffuse = 1.0f / std::sqrt(5.0f);
  EXPECT_NEAR(c.x, Ambient + Diffuse * diffuse + Specular, 1e-3f);
  EXPECT_NEAR(reference.color.x, Ambient + Diffuse * diffuse + Specular, 1e-3);
  // Any positive power gives nothing there.
  p.pixel.row = p.frame.Table().RowFor(1.0f);
  EXPECT_NEAR(p.Shade().x, Ambient + Diffuse * diffuse, 1e-3f);
}

// Lights bright enough to overflow a float sum saturate the image, as VTK's do; a zero
// specular color times an infinite sum made NaN, stored as black.
TEST(KernelEdgeCases, OverbrightLightsSaturateInsteadOfOverflowing)
{
  OnePixel p;
  p.settings.localViewer = false;
  p.pixel.specular = glm::vec3(0.0f);
  p.lights[0].color = glm::vec3(3.0e38f, 0.0f, 0.0f);
  p.lights.push_back(p.lights[0]);
  glm::vec3 c = p.Shade();
  ExpectUnitInterval(c);
  EXPECT_EQ(c.x, 1.0f);
  EXPECT_FLOAT_EQ(c.y, Ambient);
  // An infinite component counts as the largest color; NaN as none.
  p.lights = { Light{} };
  p.lights[0].color = { Inf, NaN, 0.5f };
  c = p.Shade();
  EXPECT_EQ(c.x, 1.0f);
  EXPECT_FLOAT_EQ(c.y, Ambient);
  EXPECT_NEAR(c.z, Ambient + 0.5f * Diffuse, 1e-5f);
}

TEST(KernelEdgeCases, UncoveredPixelsKeepTheBackgroundTheOutputHolds)
{
  OnePixel p;
  p.pixel.covered = false;
  p.frame.Output()[0] = 0x80402010u;
  EXPECT_EQ(p.Shade(), glm::vec3(0.0f));
  EXPECT_EQ(p.frame.Output()[0], 0x80402010u);
}

TEST(KernelEdgeCases, OnlyCoveredPixelsOfTheRectangleAreWritten)
{
  // Rows wider than any vector, with a ragged tail, covered and uncovered pixels mixed within
  // vectors; two threads over the rows; a rectangle that leaves pixels on every side.
  const int width = 67;
  const int height = 9;
  OnePixel p;
  p.frame.Resize(width, height);
  for (int y = 0; y < height; ++y)
  {
    for (int x = 0; x < width; ++x)
    {
      GBufferPixel pixel = p.pixel;
      pixel.covered = (x * 7 + y * 3) % 5 < 2;
      p.frame.SetPixel(x, y, pixel);
      p.frame.Output()[y * width + x] = 0x01000000u + static_cast<std::uint32_t>(y * width + x);
    }
  }
  ShadingKernel kernel;
  kernel.Prepare(p.frame, p.lights, p.settings, p.view);
  ThreadPool pool(2);
  const PixelRect rect{ 2, 1, width - 5, height - 3 };
  const std::size_t covered = kernel.Shade(p.frame, pool, rect).covered;
  std::size_t written = 0;
  for (int y = 0; y < height; ++y)
  {
    for (int x = 0; x < width; ++x)
    {
      const std::uint32_t background = 0x01000000u + static_cast<std::uint32_t>(y * width + x);
      const std::uint32_t rgba = p.frame.Output()[y * width + x];
      const bool inside =
        x >= rect.x && y >= rect.y && x < rect.x + rect.width && y < rect.y + rect.height;
      if (inside && p.frame.Pixel(x, y).covered)
      {
        ++written;
        EXPECT_EQ(rgba >> 24, 0xFFu) << x << "," << y;
      }
      else
      {
        EXPECT_EQ(rgba, background) << x << "," << y;
      }
    }
  }
  EXPECT_EQ(written, covered);
  EXPECT_GT(written, 100u);
}

TEST(KernelEdgeCases, UnlitSurfacesKeepTheirColorOpaque)
{
  OnePixel p;
  p.pixel.lit = false;
  p.pixel.ambient = { 1.0f, 0.0f, 2048.0f / 4095.0f };
  EXPECT_EQ(p.Shade(), p.pixel.ambient);
  EXPECT_EQ(p.frame.Output()[0], 0xFF8000FFu);
}

TEST(KernelEdgeCases, UnknownTableRowGivesNoSpecular)
{
  OnePixel p;
  p.pixel.row = 999;
  p.settings.localViewer = false;
  EXPECT_NEAR(p.Shade().x, Ambient + Diffuse, 1e-6f);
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
  EXPECT_FLOAT_EQ(p.Shade().x, Ambient);
}

TEST(KernelEdgeCases, ArbitraryBitPatternsGiveFiniteOutputInTheUnitInterval)
{
  std::mt19937 random(99);
  const auto anyWord = [&] { return static_cast<std::uint32_t>(random()); };
  const auto anyFloat = [&]
  {
    const std::uint32_t bits = random();
    float value = 0.0f;
    std::memcpy(&value, &bits, sizeof value);
    return value;
  };
  for (int trial = 0; trial < 2000; ++trial)
  {
    // Every G-buffer word arbitrary, as an uncleared or corrupted target would hold them.
    OnePixel p;
    for (std::size_t w = 0; w < FrameBuffer::SurfaceWords; ++w)
    {
      p.frame.Surface()[w] = anyWord();
    }
    p.frame.Flags()[0] = anyWord();
    p.frame.Depth()[0] = anyWord();
    if (trial % 4 != 0)
    {
      // Mostly this frame's tag, so that the arbitrary words are shaded, not skipped.
      const std::uint32_t tag = p.frame.FrameTag() << packing::FrameTagShift;
      p.frame.Flags()[0] = (p.frame.Flags()[0] & ((1u << packing::FrameTagShift) - 1u)) | tag;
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
    ExpectUnitInterval(p.ShadePacked());
  }
}

} // namespace
