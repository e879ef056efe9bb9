// SPDX-License-Identifier: BSD-3-Clause
#include "WindowImage.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkRenderWindow.h>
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

Agreement CompareImages(const std::vector<unsigned char>& a,
  const std::vector<unsigned char>& b,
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

} // namespace tableshade::test
