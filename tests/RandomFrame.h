// SPDX-License-Identifier: BSD-3-Clause
#ifndef TABLESHADE_TESTS_RANDOM_FRAME_H
#define TABLESHADE_TESTS_RANDOM_FRAME_H

#include "FrameBuffer.h"
#include "Light.h"
#include "ShadingSettings.h"

#include <random>
#include <vector>

namespace tableshade::test
{

/// A G-buffer of unrelated random pixels and a random light set, for testing the kernel pixel
/// by pixel against the reference.
struct RandomFrame
{
  ViewProjection view;
  ShadingSettings settings;
  std::vector<Light> lights;
};

/// Fills every pixel of `frame` with a random surface (10% background, 3% unlit), normals of
/// random length between 1e-3 and 1e3 (packed, so only their direction travels), random
/// materials and exponents; makes 1 to `maxLights`
/// directional, positional and spot lights of random colors.
RandomFrame MakeRandomFrame(FrameBuffer& frame, std::mt19937& random, int maxLights);

} // namespace tableshade::test

#endif
