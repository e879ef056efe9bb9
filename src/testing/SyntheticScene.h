// SPDX-License-Identifier: BSD-3-Clause
#ifndef TABLESHADE_SYNTHETIC_SCENE_H
#define TABLESHADE_SYNTHETIC_SCENE_H

#include "FrameBuffer.h"
#include "Light.h"
#include "ShadingSettings.h"

#include <vector>

namespace tableshade::test
{

/// A G-buffer made without a GPU: spheres ray-cast in a perspective camera, with what a G-buffer
/// capture would store. For tests, benchmarks and demonstrations of the core alone.
struct SyntheticScene
{
  ViewProjection view;
  std::vector<Light> lights;
};

/**
 * Fills `frame` (already sized) with a row of spheres of different materials and specular
 * powers in front of a background, and returns the camera and a light set (a key light, a
 * fill light and a positional spot light). Normals are deliberately not unit length.
 */
SyntheticScene MakeSphereScene(FrameBuffer& frame);

} // namespace tableshade::test

#endif
