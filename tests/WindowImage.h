// SPDX-License-Identifier: BSD-3-Clause
// What the pass tests read back from a render window, and SPEC's measure of two such images.
#ifndef TABLESHADE_TESTS_WINDOW_IMAGE_H
#define TABLESHADE_TESTS_WINDOW_IMAGE_H

#include <vector>

class vtkRenderWindow;

namespace tableshade::test
{

/// The window's last rendered frame as RGB bytes, bottom row first.
std::vector<unsigned char> GrabRGB(vtkRenderWindow* window);
/// The same as RGBA bytes, alpha included.
std::vector<unsigned char> GrabRGBA(vtkRenderWindow* window);

struct Agreement
{
  int maxDifference = 0;       // largest per-channel difference, in 1/255
  double shareWithin1 = 100.0; // % of compared pixels with every channel within 1/255
  long compared = 0;
};

/// Compares two RGB images pixel by pixel. With `background` set, pixels equal to it in both
/// images are left out (SPEC's "covered pixels"); without, every pixel counts.
Agreement CompareImages(const std::vector<unsigned char>& a,
  const std::vector<unsigned char>& b,
  const unsigned char* background = nullptr);

} // namespace tableshade::test

#endif
