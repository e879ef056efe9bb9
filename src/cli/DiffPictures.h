// SPDX-License-Identifier: BSD-3-Clause
#ifndef TABLESHADE_CLI_DIFF_PICTURES_H
#define TABLESHADE_CLI_DIFF_PICTURES_H

#include "RgbImage.h"

namespace tableshade::cli
{

/// Where and how much `image` differs from `reference` (the same size): each pixel's largest
/// channel difference on a perceptual color scale (viridis, logarithmic from 1/255 to 64/255
/// and beyond), over a dimmed grey copy of the reference where they are equal; a legend in
/// 1/255 units below.
RgbImage DifferenceHeatmap(const RgbImage& image, const RgbImage& reference);

/// `a`, `b` and their heatmap side by side, each labelled above.
RgbImage SideBySide(const RgbImage& a, const RgbImage& b, const RgbImage& heatmap);

} // namespace tableshade::cli

#endif
