// SPDX-License-Identifier: BSD-3-Clause
#include "GBufferPacking.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace
{
using tableshade::GBufferPixel;
using namespace tableshade::packing;

GBufferPixel RoundTrip(const GBufferPixel& pixel)
{
  std::uint32_t surface[4];
  std::uint32_t flags = 0;
  std::uint32_t depth = 0;
  PackPixel(pixel, 7, surface, flags, depth);
  return UnpackPixel(surface, flags, depth, 7);
}

// A point sprite's class travels above its row in frames with sprites; other frames read the
// whole row field, and rows at or past MaximumRowsWithSprites carry no class.
TEST(GBufferPacking, SpriteClassesTravelAboveTheRow)
{
  for (int spriteClass = 0; spriteClass < SpriteClasses; ++spriteClass)
  {
    for (const int row : { -1, 0, 7, MaximumRowsWithSprites - 1 })
    {
      GBufferPixel pixel;
      pixel.covered = true;
      pixel.lit = true;
      pixel.row = row;
      pixel.spriteClass = spriteClass;
      std::uint32_t surface[4];
      std::uint32_t flags = 0;
      std::uint32_t depth = 0;
      PackPixel(pixel, 3, surface, flags, depth);
      const GBufferPixel back = UnpackPixel(surface, flags, depth, 3, true);
      EXPECT_EQ(back.row, row) << spriteClass;
      EXPECT_EQ(back.spriteClass, spriteClass) << row;
      EXPECT_EQ(UnpackPixel(surface, flags, depth, 3, false).spriteClass, 0);
    }
  }
  GBufferPixel high;
  high.covered = true;
  high.row = MaximumRowsWithSprites;
  high.spriteClass = 2;
  std::uint32_t surface[4];
  std::uint32_t flags = 0;
  std::uint32_t depth = 0;
  PackPixel(high, 3, surface, flags, depth);
  EXPECT_EQ(UnpackPixel(surface, flags, depth, 3, false).row, MaximumRowsWithSprites);
  EXPECT_EQ((flags >> SpriteClassShift) & SpriteClassMask, 0u);
}

TEST(GBufferPacking, EveryFieldRoundTripsWithinItsQuantisation)
{
  std::mt19937 random(5);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  const float colorStep = 0.5f / static_cast<float>(ColorMax) + 1e-7f;
  for (int i = 0; i < 100000; ++i)
  {
    GBufferPixel pixel;
    pixel.covered = unit(random) < 0.5f;
    pixel.lit = unit(random) < 0.5f;
    pixel.viewZ = -std::ldexp(unit(random), static_cast<int>(unit(random) * 80.0f) - 40);
    pixel.ambient = { unit(random), unit(random), unit(random) };
    pixel.diffuse = { unit(random), unit(random), unit(random) };
    pixel.specular = { unit(random), unit(random), unit(random) };
    pixel.row = static_cast<int>(unit(random) * MaximumRows) - 1;
    const GBufferPixel back = RoundTrip(pixel);
    ASSERT_EQ(back.covered, pixel.covered);
    ASSERT_EQ(back.lit, pixel.lit);
    ASSERT_EQ(back.row, pixel.row);
    ASSERT_EQ(back.viewZ, pixel.viewZ); // a float's bits: exact at any clipping range
    for (int c = 0; c < 3; ++c)
    {
      ASSERT_NEAR(back.ambient[c], pixel.ambient[c], colorStep);
      ASSERT_NEAR(back.diffuse[c], pixel.diffuse[c], colorStep);
      ASSERT_NEAR(back.specular[c], pixel.specular[c], colorStep);
    }
  }
}

TEST(GBufferPacking, OnlyTheFramesOwnTagCountsAsCovered)
{
  GBufferPixel pixel;
  pixel.covered = true;
  std::uint32_t surface[4];
  std::uint32_t flags = 0;
  std::uint32_t depth = 0;
  PackPixel(pixel, 3, surface, flags, depth);
  EXPECT_TRUE(UnpackPixel(surface, flags, depth, 3).covered);
  for (std::uint32_t other = 0; other <= MaximumFrameTag; ++other)
  {
    EXPECT_EQ(UnpackPixel(surface, flags, depth, other).covered, other == 3) << other;
  }
  // A cleared word (tag 0) is no frame's, not even one whose tag is 0.
  EXPECT_FALSE(UnpackPixel(surface, 0u, depth, 0).covered);
}

TEST(GBufferPacking, OutOfRangeValuesAreClamped)
{
  const float nan = std::numeric_limits<float>::quiet_NaN();
  GBufferPixel pixel;
  pixel.viewZ = nan;
  pixel.ambient = { 7.0f, -1.0f, nan };
  pixel.normal = { nan, 0.0f, 1.0f };
  pixel.row = MaximumRows + 5;
  const GBufferPixel back = RoundTrip(pixel);
  EXPECT_TRUE(std::isnan(back.viewZ)); // kept as it is: the kernel gives a finite result
  EXPECT_EQ(back.ambient, glm::vec3(1.0f, 0.0f, 0.0f));
  EXPECT_EQ(back.row, -1);
  EXPECT_TRUE(std::isfinite(glm::length(back.normal)));
}

TEST(GBufferPacking, OctahedralNormalsKeepTheirDirection)
{
  std::mt19937 random(6);
  std::normal_distribution<float> gauss;
  double worst = 0.0;
  for (int i = 0; i < 100000; ++i)
  {
    GBufferPixel pixel;
    pixel.normal = glm::vec3(gauss(random), gauss(random), gauss(random)) * 37.0f;
    const glm::vec3 n = glm::normalize(pixel.normal);
    const glm::vec3 back = glm::normalize(RoundTrip(pixel).normal);
    // The chord between unit vectors is the angle to within 1e-12 here (acos near 1 is not).
    worst = std::max(worst, glm::length(glm::dvec3(back) - glm::dvec3(n)));
  }
  std::printf("octahedral 2 x 16 bits: worst angle %.3g rad\n", worst);
  // Measured 6.4e-5. At s^128 the steepest slope of s^n in the angle is sqrt(128 / e) = 6.9 a
  // radian: this bound keeps the specular error under 6.9e-4 = 0.18/255 per unit of light.
  EXPECT_LT(worst, 1e-4);
  for (const glm::vec3 axis :
    { glm::vec3(0, 0, 1), glm::vec3(0, 0, -1), glm::vec3(1, 0, 0), glm::vec3(0, -1, 0) })
  {
    GBufferPixel pixel;
    pixel.normal = axis;
    EXPECT_LT(glm::length(glm::normalize(RoundTrip(pixel).normal) - axis), 1e-6f);
  }
}

} // namespace
