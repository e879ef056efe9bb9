// SPDX-License-Identifier: BSD-3-Clause
#include "WindowImage.h"

#include "vtkTableShadingPass.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <cstdlib>

namespace tableshade::test
{

namespace
{
std::vector<unsigned char> Grab(vtkRenderWindow* window, bool alpha)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  if (alpha)
  {
    grab->SetInputBufferTypeToRGBA();
  }
  else
  {
    grab->SetInputBufferTypeToRGB();
  }
  grab->ShouldRerenderOff();
  grab->Update();
  auto* pixels =
    vtkUnsignedCharArray::SafeDownCast(grab->GetOutput()->GetPointData()->GetScalars());
  return { pixels->GetPointer(0), pixels->GetPointer(0) + pixels->GetNumberOfValues() };
}
} // namespace

std::vector<unsigned char> GrabRGB(vtkRenderWindow* window)
{
  return Grab(window, false);
}

std::vector<unsigned char> GrabRGBA(vtkRenderWindow* window)
{
  return Grab(window, true);
}

Agreement CompareImages(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b,
  const unsigned char* background)
{
  Agreement result;
  long within = 0;
  const std::size_t size = std::min(a.size(), b.size());
  for (std::size_t i = 0; i + 2 < size; i += 3)
  {
    bool backgroundInBoth = background != nullptr;
    int worst = 0;
    for (int c = 0; c < 3; ++c)
    {
      if (background != nullptr)
      {
        backgroundInBoth =
          backgroundInBoth && a[i + c] == background[c] && b[i + c] == background[c];
      }
      worst = std::max(worst, std::abs(a[i + c] - b[i + c]));
    }
    if (backgroundInBoth)
    {
      continue;
    }
    ++result.compared;
    within += worst <= 1 ? 1 : 0;
    result.maxDifference = std::max(result.maxDifference, worst);
  }
  result.shareWithin1 = result.compared > 0 ? 100.0 * within / result.compared : 100.0;
  return result;
}

::testing::AssertionResult WithinSpec(const Agreement& agreement, long leastCompared)
{
  if (agreement.compared > leastCompared && agreement.maxDifference <= 2 &&
    agreement.shareWithin1 >= 99.5)
  {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure()
    << "max " << agreement.maxDifference << "/255, " << agreement.shareWithin1 << "% of "
    << agreement.compared << " pixels within 1/255 (SPEC: 2/255, 99.5%, over more than "
    << leastCompared << " pixels)";
}

int TestMultisamples()
{
  const char* samples = std::getenv("TABLESHADE_TEST_MULTISAMPLES");
  return samples != nullptr ? std::atoi(samples) : 0;
}

long CoveredPixels(vtkRenderer* renderer)
{
  int width = 0;
  int height = 0;
  int x = 0;
  int y = 0;
  renderer->GetTiledSizeAndOrigin(&width, &height, &x, &y);
  if (width <= 0 || height <= 0)
  {
    return 0;
  }
  std::vector<float> depth(static_cast<std::size_t>(width) * height);
  renderer->GetRenderWindow()->GetZbufferData(x, y, x + width - 1, y + height - 1, depth.data());
  return static_cast<long>(
    std::count_if(depth.begin(), depth.end(), [](float z) { return z < 1.0f; }));
}

::testing::AssertionResult ShadedWhatVtkCovered(
  vtkTableShadingPass* pass, long vtkCovered, ExpectedShading expected)
{
  const long covered = static_cast<long>(pass->GetLastCoveredPixels());
  const long lit = static_cast<long>(pass->GetLastLitPixels());
  // Multisampled, the pass counts a pixel any of whose samples is covered, VTK's resolved depth
  // one sample's: the pass's count may exceed it by the edge pixels, those whose samples differ.
  const long edges = static_cast<long>(pass->GetLastEdgePixels());
  const bool coveredAsExpected = expected.covered >= 1.0
    ? covered >= vtkCovered && covered <= vtkCovered + edges
    : covered <= vtkCovered + edges && covered > 0 &&
      static_cast<double>(covered) >= expected.covered * vtkCovered;
  const bool litAsExpected = expected.lit >= 1.0 ? lit == covered
    : expected.lit <= 0.0                        ? lit == 0
                                                 : lit > 0 && lit >= expected.lit * covered;
  if (coveredAsExpected && litAsExpected)
  {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure()
    << "the pass shaded " << covered << " pixels (" << lit << " lit, " << edges
    << " edge pixels) where VTK covers " << vtkCovered << "; expected shares: " << expected.covered
    << " covered, " << expected.lit << " lit";
}

} // namespace tableshade::test
