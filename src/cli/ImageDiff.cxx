// SPDX-License-Identifier: BSD-3-Clause
#include "ImageDiff.h"

#include "Arguments.h"
#include "DiffPictures.h"
#include "OutputFile.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

namespace tableshade::cli
{
ImageDifference DiffImages(
  const RgbImage& first, const RgbImage& second, const std::array<int, 3>* background)
{
  if (first.width != second.width || first.height != second.height)
  {
    throw UsageError("images differ in size: " + std::to_string(first.width) + "x" +
      std::to_string(first.height) + " and " + std::to_string(second.width) + "x" +
      std::to_string(second.height));
  }
  ImageDifference result;
  long within = 0;
  double squared = 0.0;
  const long pixels = static_cast<long>(first.width) * first.height;
  for (long i = 0; i < pixels; ++i)
  {
    const unsigned char* x = first.pixels.data() + 3 * i;
    const unsigned char* y = second.pixels.data() + 3 * i;
    if (background != nullptr)
    {
      const auto isBackground = [background](const unsigned char* pixel)
      { return std::equal(background->begin(), background->end(), pixel); };
      const bool backgroundInA = isBackground(x);
      const bool backgroundInB = isBackground(y);
      result.coveredPixels[0] += backgroundInA ? 0 : 1;
      result.coveredPixels[1] += backgroundInB ? 0 : 1;
      if (backgroundInA && backgroundInB)
      {
        continue;
      }
    }
    int worst = 0;
    for (int c = 0; c < 3; ++c)
    {
      const int d = std::abs(static_cast<int>(x[c]) - static_cast<int>(y[c]));
      worst = d > worst ? d : worst;
      squared += static_cast<double>(d) * d;
    }
    result.maxDifference = worst > result.maxDifference ? worst : result.maxDifference;
    within += worst <= 1 ? 1 : 0;
    ++result.comparedPixels;
  }
  if (result.comparedPixels > 0)
  {
    result.shareWithin1 =
      100.0 * static_cast<double>(within) / static_cast<double>(result.comparedPixels);
    const double mse = squared / (3.0 * static_cast<double>(result.comparedPixels));
    result.psnr =
      mse > 0.0 ? 10.0 * std::log10(255.0 * 255.0 / mse) : std::numeric_limits<double>::infinity();
  }
  else
  {
    result.psnr = std::numeric_limits<double>::infinity();
  }
  return result;
}

int RunDiff(int argc, char** argv, int first)
{
  std::string images[2];
  int count = 0;
  int maxAllowed = -1;
  double minWithin = -1.0;
  std::string heatmapPath;
  std::string sideBySidePath;
  bool hasBackground = false;
  std::array<int, 3> background{};
  ArgumentCursor cursor(argc, argv, first);
  while (!cursor.Done())
  {
    const std::string argument = cursor.Next();
    if (argument == "--max")
    {
      maxAllowed = ParseInteger(argument, cursor.Value(argument), 0, 255);
    }
    else if (argument == "--within1")
    {
      minWithin = ParseNumber(argument, cursor.Value(argument), 0.0, 100.0);
    }
    else if (argument == "--heatmap")
    {
      heatmapPath = cursor.Value(argument);
    }
    else if (argument == "--side-by-side")
    {
      sideBySidePath = cursor.Value(argument);
    }
    else if (argument == "--background")
    {
      const auto rgb = ParseTriple(argument, cursor.Value(argument), 0.0, 1.0);
      for (int c = 0; c < 3; ++c)
      {
        background[c] = static_cast<int>(std::lround(rgb[c] * 255.0));
      }
      hasBackground = true;
    }
    else if (!argument.empty() && argument[0] == '-')
    {
      throw UsageError("unknown option '" + argument + "' (see tableshade --help)");
    }
    else if (count < 2)
    {
      images[count++] = argument;
    }
    else
    {
      throw UsageError("diff takes two images");
    }
  }
  if (count != 2)
  {
    throw UsageError("diff takes two images: tableshade diff A.png B.png");
  }
  // Before anything is read: outputs that must not be replaced, or would replace an input or
  // each other.
  if (!heatmapPath.empty() && !sideBySidePath.empty())
  {
    RefuseSameOutputs(heatmapPath, sideBySidePath);
  }
  for (const std::string& output : { heatmapPath, sideBySidePath })
  {
    if (!output.empty())
    {
      OutputTarget(output);
      RefuseOutputOverInput(output, images[0]);
      RefuseOutputOverInput(output, images[1]);
    }
  }
  const RgbImage image = ReadRgbPng(images[0]);
  const RgbImage reference = ReadRgbPng(images[1]);
  const ImageDifference d = DiffImages(image, reference, hasBackground ? &background : nullptr);
  // The pictures are written whether or not the limits pass: a failure is when they are wanted.
  if (!heatmapPath.empty() || !sideBySidePath.empty())
  {
    const RgbImage heatmap = DifferenceHeatmap(image, reference);
    if (!heatmapPath.empty())
    {
      WriteRgbPng(heatmap, heatmapPath);
    }
    if (!sideBySidePath.empty())
    {
      WriteRgbPng(SideBySide(image, reference, heatmap), sideBySidePath);
    }
  }
  std::printf("max difference %d/255, %.3f%% of %ld pixels within 1/255, PSNR %.2f dB\n",
    d.maxDifference, d.shareWithin1, d.comparedPixels, d.psnr);
  if (hasBackground)
  {
    std::printf("covered (unlike the background): %ld pixels in A, %ld in B\n", d.coveredPixels[0],
      d.coveredPixels[1]);
  }
  bool failed = false;
  if (maxAllowed >= 0 && d.maxDifference > maxAllowed)
  {
    std::fprintf(
      stderr, "tableshade: max difference %d/255 exceeds --max %d\n", d.maxDifference, maxAllowed);
    failed = true;
  }
  if (minWithin >= 0.0 && d.shareWithin1 < minWithin)
  {
    std::fprintf(
      stderr, "tableshade: %.3f%% within 1/255 is below --within1 %g\n", d.shareWithin1, minWithin);
    failed = true;
  }
  return failed ? 1 : 0;
}

} // namespace tableshade::cli
