// SPDX-License-Identifier: BSD-3-Clause
// What the pass tests read back from a render window, and SPEC's measure of two such images.
#ifndef TABLESHADE_TESTS_WINDOW_IMAGE_H
#define TABLESHADE_TESTS_WINDOW_IMAGE_H

#include <gtest/gtest.h>

#include <vector>

class vtkRenderWindow;
class vtkRenderer;
class vtkTableShadingPass;

namespace tableshade::test
{

/// The multisamples of the test windows that do not set their own: 0, or
/// TABLESHADE_TEST_MULTISAMPLES (CTest runs the behaviour and robustness suites both ways).
int TestMultisamples();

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
Agreement CompareImages(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b,
  const unsigned char* background = nullptr);

/// SPEC's tolerance: every channel within 2/255, at least 99.5% of the compared pixels within
/// 1/255, over more than `leastCompared` pixels.
::testing::AssertionResult WithinSpec(const Agreement& agreement, long leastCompared);

/// The pixels of `renderer`'s viewport that the window's last frame covered: its depth there is
/// nearer than the far plane.
long CoveredPixels(vtkRenderer* renderer);

/// What a pass-vs-VTK comparison expects the pass to have shaded, as shares: of the pixels VTK
/// covers, those the pass shades (1: exactly all; less, where VTK also draws what the pass does
/// not shade, such as a layer below: at least that share), and of those, the lit ones (1: all;
/// 0: none, for surfaces drawn without lighting; else at least that share).
struct ExpectedShading
{
  double covered = 1.0;
  double lit = 1.0;
};

/// Whether the pass's last frame table-shaded what VTK's own frame of the scene covered
/// (`vtkCovered`, CoveredPixels() after it) as `expected` says. Every pass-vs-VTK comparison
/// asks it, so that a pass that leaves the drawing to VTK cannot pass one by matching VTK.
::testing::AssertionResult ShadedWhatVtkCovered(
  vtkTableShadingPass* pass, long vtkCovered, ExpectedShading expected = {});

} // namespace tableshade::test

#endif
