// SPDX-License-Identifier: BSD-3-Clause
#ifndef TABLESHADE_CLI_IMAGE_DIFF_H
#define TABLESHADE_CLI_IMAGE_DIFF_H

#include "RgbImage.h"

#include <array>
#include <string>

namespace tableshade::cli
{

struct ImageDifference
{
  int maxDifference = 0;     // largest per-channel difference, in 1/255 units
  double shareWithin1 = 100; // % of compared pixels whose every channel is within 1/255
  double psnr = 0;           // dB over the compared pixels; infinite when identical
  long comparedPixels = 0;
  long coveredPixels[2] = { 0, 0 }; // with a background: each image's pixels unlike it
};

/// Compares two images of the same size. With `background` set, pixels equal to it in both
/// images are left out: SPEC's "covered pixels"; and each image's pixels unlike it are counted.
ImageDifference DiffImages(
  const RgbImage& a, const RgbImage& b, const std::array<int, 3>* background);

/// `tableshade diff A.png B.png [--max D] [--within1 P] [--background R,G,B]
/// [--heatmap OUT.png] [--side-by-side OUT.png]` (B the reference).
int RunDiff(int argc, char** argv, int first);

} // namespace tableshade::cli

#endif
