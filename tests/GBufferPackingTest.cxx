// SPDX-License-Identifier: BSD-3-Clause
#include "GBufferPacking.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace
{
using namespace tableshade::packing;

TEST(GBufferPacking, UnormPairsRoundTripWithinHalfAStep)
{
  std::mt19937 random(5);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (int i = 0; i < 100000; ++i)
  {
    const float a = unit(random);
    const float b = unit(random);
    float x = 0.0f;
    float y = 0.0f;
    UnpackUnormPair(PackUnormPair(a, b), x, y);
    ASSERT_LE(std::abs(x - a), 0.5f / UnormScale + 1e-7f);
    ASSERT_LE(std::abs(y - b), 0.5f / UnormScale + 1e-7f);
  }
  float x = 0.0f;
  float y = 0.0f;
  UnpackUnormPair(PackUnormPair(1.0f, 1.0f), x, y);
  EXPECT_EQ(x, 1.0f);
  EXPECT_EQ(y, 1.0f);
  // Out of range and NaN are clamped (NaN to 0).
  UnpackUnormPair(PackUnormPair(7.0f, std::numeric_limits<float>::quiet_NaN()), x, y);
  EXPECT_EQ(x, 1.0f);
  EXPECT_EQ(y, 0.0f);
}

TEST(GBufferPacking, OctahedralNormalsKeepTheirDirection)
{
  std::mt19937 random(6);
  std::normal_distribution<float> gauss;
  double worst = 0.0;
  for (int i = 0; i < 100000; ++i)
  {
    const glm::vec3 n = glm::normalize(glm::vec3(gauss(random), gauss(random), gauss(random)));
    const glm::vec3 back = glm::normalize(OctahedralDecode(OctahedralEncode(n)));
    worst = std::max(worst, static_cast<double>(glm::length(back - n)));
  }
  // Float precision: an s error this small moves s^128 by under 1e-4.
  EXPECT_LT(worst, 1e-6);
  for (const glm::vec3 axis :
    { glm::vec3(0, 0, 1), glm::vec3(0, 0, -1), glm::vec3(1, 0, 0), glm::vec3(0, -1, 0) })
  {
    EXPECT_LT(glm::length(glm::normalize(OctahedralDecode(OctahedralEncode(axis))) - axis), 1e-6f);
  }
}

} // namespace
