// SPDX-License-Identifier: BSD-3-Clause
#ifndef TABLESHADE_CLI_RGB_IMAGE_H
#define TABLESHADE_CLI_RGB_IMAGE_H

#include <string>
#include <vector>

class vtkImageData;

namespace tableshade::cli
{

/// An 8-bit RGB image, its rows bottom first as VTK and OpenGL store them.
struct RgbImage
{
  int width = 0;
  int height = 0;
  std::vector<unsigned char> pixels; // 3 bytes a pixel

  unsigned char* At(int x, int y)
  {
    return this->pixels.data() + 3 * (static_cast<std::size_t>(y) * this->width + x);
  }
  const unsigned char* At(int x, int y) const
  {
    return this->pixels.data() + 3 * (static_cast<std::size_t>(y) * this->width + x);
  }
};

/// Reads an 8-bit RGB, RGBA (alpha dropped) or palette PNG: the file is read once, and the same
/// bytes are checked (CheckReadableFile, CheckPngBytes) and decoded; throws a one-line UsageError
/// (mesh::InputError where the file cannot be read).
RgbImage ReadRgbPng(const std::string& path);

/// Encodes `image` as a PNG and writes it to `path` (through its links) in one piece
/// (WriteFileAtomically); throws a one-line UsageError.
void WriteRgbPng(const RgbImage& image, const std::string& path);
void WritePng(vtkImageData* image, const std::string& path);

} // namespace tableshade::cli

#endif
