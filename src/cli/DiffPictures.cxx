// SPDX-License-Identifier: BSD-3-Clause
#include "DiffPictures.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>

namespace tableshade::cli
{
namespace
{
// The largest difference the scale tells apart, in 1/255 units: beyond it, its last color.
constexpr int ScaleTop = 64;
constexpr int LegendHeight = 30;
constexpr int LabelHeight = 14;

// Viridis at nine evenly spaced points.
constexpr std::array<std::array<float, 3>, 9> Viridis = { { { 68, 1, 84 }, { 71, 44, 122 },
  { 59, 81, 139 }, { 44, 113, 142 }, { 33, 144, 141 }, { 39, 173, 129 }, { 92, 200, 99 },
  { 170, 220, 50 }, { 253, 231, 37 } } };

void ScaleColor(int difference, unsigned char* rgb)
{
  const float t = std::clamp(std::log2(static_cast<float>(std::max(difference, 1))) /
      std::log2(static_cast<float>(ScaleTop)),
    0.0f, 1.0f);
  const float at = t * (Viridis.size() - 1);
  const std::size_t low = std::min<std::size_t>(static_cast<std::size_t>(at), Viridis.size() - 2);
  const float w = at - static_cast<float>(low);
  for (int c = 0; c < 3; ++c)
  {
    rgb[c] = static_cast<unsigned char>(
      std::lround((1.0f - w) * Viridis[low][c] + w * Viridis[low + 1][c]));
  }
}

// A 3x5 font for the labels: each glyph five rows of three bits, the top row first.
std::array<std::uint8_t, 5> Glyph(char c)
{
  switch (c)
  {
    case '0':
      return { 7, 5, 5, 5, 7 };
    case '1':
      return { 2, 6, 2, 2, 7 };
    case '2':
      return { 7, 1, 7, 4, 7 };
    case '3':
      return { 7, 1, 3, 1, 7 };
    case '4':
      return { 5, 5, 7, 1, 1 };
    case '5':
      return { 7, 4, 7, 1, 7 };
    case '6':
      return { 7, 4, 7, 5, 7 };
    case '7':
      return { 7, 1, 2, 2, 2 };
    case '8':
      return { 7, 5, 7, 5, 7 };
    case '9':
      return { 7, 5, 7, 1, 7 };
    case '+':
      return { 0, 2, 7, 2, 0 };
    case '/':
      return { 1, 1, 2, 4, 4 };
    case 'A':
      return { 2, 5, 7, 5, 5 };
    case 'B':
      return { 6, 5, 6, 5, 6 };
    case 'c':
      return { 0, 3, 4, 4, 3 };
    case 'd':
      return { 1, 3, 5, 5, 3 };
    case 'e':
      return { 0, 2, 7, 4, 3 };
    case 'f':
      return { 3, 4, 6, 4, 4 };
    case 'i':
      return { 2, 0, 2, 2, 2 };
    case 'n':
      return { 0, 6, 5, 5, 5 };
    case 'r':
      return { 0, 3, 4, 4, 4 };
    default:
      return { 0, 0, 0, 0, 0 };
  }
}

// `text` in white at scale 2, its top left corner at (x, top) counted from the image's top.
void DrawText(RgbImage& image, const std::string& text, int x, int top)
{
  constexpr int Scale = 2;
  for (const char c : text)
  {
    const std::array<std::uint8_t, 5> rows = Glyph(c);
    for (int row = 0; row < 5; ++row)
    {
      for (int column = 0; column < 3; ++column)
      {
        if ((rows[row] >> (2 - column) & 1) == 0)
        {
          continue;
        }
        for (int dy = 0; dy < Scale; ++dy)
        {
          for (int dx = 0; dx < Scale; ++dx)
          {
            const int px = x + Scale * column + dx;
            const int py = image.height - 1 - (top + Scale * row + dy);
            if (px >= 0 && px < image.width && py >= 0 && py < image.height)
            {
              std::fill_n(image.At(px, py), 3, 255);
            }
          }
        }
      }
    }
    x += 4 * Scale;
  }
}

// The scale along the bottom strip of `image`, with ticks labelled 1, 2, 4, ... 64+ (1/255).
void DrawLegend(RgbImage& image)
{
  const int margin = 8;
  const int barTop = image.height - LegendHeight + 4;
  // Room on the right for the unit, beside the bar.
  const int barWidth = std::max(1, image.width - 2 * margin - 40);
  for (int x = 0; x < barWidth; ++x)
  {
    unsigned char rgb[3];
    const float exponent =
      static_cast<float>(x) / barWidth * std::log2(static_cast<float>(ScaleTop));
    ScaleColor(static_cast<int>(std::lround(std::exp2(exponent))), rgb);
    for (int y = 0; y < 8; ++y)
    {
      const int py = image.height - 1 - (barTop + y);
      if (margin + x < image.width && py >= 0)
      {
        std::copy_n(rgb, 3, image.At(margin + x, py));
      }
    }
  }
  for (int tick = 1; tick <= ScaleTop; tick *= 2)
  {
    const int x = margin +
      static_cast<int>(std::log2(static_cast<float>(tick)) /
        std::log2(static_cast<float>(ScaleTop)) * (barWidth - 1));
    DrawText(
      image, std::to_string(tick) + (tick == ScaleTop ? "+" : ""), std::max(0, x - 3), barTop + 10);
  }
  DrawText(image, "/255", margin + barWidth + 6, barTop - 1);
}
} // namespace

RgbImage DifferenceHeatmap(const RgbImage& image, const RgbImage& reference)
{
  RgbImage heatmap;
  heatmap.width = reference.width;
  heatmap.height = reference.height + LegendHeight;
  heatmap.pixels.assign(3 * static_cast<std::size_t>(heatmap.width) * heatmap.height, 0);
  for (int y = 0; y < reference.height; ++y)
  {
    for (int x = 0; x < reference.width; ++x)
    {
      const unsigned char* a = image.At(x, y);
      const unsigned char* b = reference.At(x, y);
      int difference = 0;
      for (int c = 0; c < 3; ++c)
      {
        difference = std::max(difference, std::abs(static_cast<int>(a[c]) - b[c]));
      }
      unsigned char* out = heatmap.At(x, y + LegendHeight);
      if (difference == 0)
      {
        const int grey = (54 * b[0] + 183 * b[1] + 19 * b[2]) / 256 / 3;
        std::fill_n(out, 3, static_cast<unsigned char>(grey));
      }
      else
      {
        ScaleColor(difference, out);
      }
    }
  }
  DrawLegend(heatmap);
  return heatmap;
}

RgbImage SideBySide(const RgbImage& a, const RgbImage& b, const RgbImage& heatmap)
{
  constexpr int Gap = 4;
  RgbImage sheet;
  sheet.width = a.width + b.width + heatmap.width + 2 * Gap;
  sheet.height = std::max({ a.height, b.height, heatmap.height }) + LabelHeight;
  sheet.pixels.assign(3 * static_cast<std::size_t>(sheet.width) * sheet.height, 32);
  int left = 0;
  const std::pair<const RgbImage*, const char*> panels[] = { { &a, "A" }, { &b, "B" },
    { &heatmap, "difference" } };
  for (const auto& [panel, label] : panels)
  {
    // Top-aligned under the labels.
    const int bottom = sheet.height - LabelHeight - panel->height;
    for (int y = 0; y < panel->height; ++y)
    {
      std::copy_n(panel->At(0, y), 3 * panel->width, sheet.At(left, bottom + y));
    }
    DrawText(sheet, label, left + 2, 2);
    left += panel->width + Gap;
  }
  return sheet;
}

} // namespace tableshade::cli
