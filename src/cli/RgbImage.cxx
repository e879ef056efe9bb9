// SPDX-License-Identifier: BSD-3-Clause
#include "RgbImage.h"

#include "Arguments.h"
#include "InputFile.h"
#include "OutputFile.h"
#include "PngCheck.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

#include <cstdint>
#include <cstdio>
#include <fcntl.h>
#include <fstream>
#include <unistd.h>

namespace tableshade::cli
{
using mesh::CheckReadableFile;
using mesh::FileIdentity;

namespace
{
// Sends this process's stderr to /dev/null for the life of a scope.
class ScopedStderrToNull
{
public:
  ScopedStderrToNull()
    : Saved(dup(STDERR_FILENO))
  {
    std::fflush(stderr);
    const int null = open("/dev/null", O_WRONLY);
    if (null >= 0)
    {
      dup2(null, STDERR_FILENO);
      close(null);
    }
  }
  ~ScopedStderrToNull()
  {
    std::fflush(stderr);
    if (this->Saved >= 0)
    {
      dup2(this->Saved, STDERR_FILENO);
      close(this->Saved);
    }
  }
  ScopedStderrToNull(const ScopedStderrToNull&) = delete;
  ScopedStderrToNull& operator=(const ScopedStderrToNull&) = delete;

private:
  int Saved;
};
} // namespace

RgbImage ReadRgbPng(const std::string& path)
{
  const FileIdentity file = CheckReadableFile(path);
  if (static_cast<std::uint64_t>(file.size) > MaximumPngBytes)
  {
    throw UsageError("cannot read '" + path + "': a PNG file of " + std::to_string(file.size) +
      " bytes, more than the " + std::to_string(MaximumPngBytes) + " the command reads");
  }
  // The bytes are read once, then checked and decoded: libpng, under VTK's reader, crashed on
  // truncated and corrupt files and aborted on huge ones, also on a file that changed between
  // a check and the read.
  std::vector<unsigned char> bytes(static_cast<std::size_t>(file.size));
  std::ifstream in(path, std::ios::binary);
  in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  bytes.resize(static_cast<std::size_t>(in.gcount()));
  CheckPngBytes(path, bytes.data(), bytes.size());
  vtkNew<vtkPNGReader> reader;
  reader->SetMemoryBuffer(bytes.data());
  reader->SetMemoryBufferLength(static_cast<vtkIdType>(bytes.size()));
  {
    // libpng prints warnings of its own about files that decode well (interlaced, bytes after
    // the image data): they are not the command's one line. What failed shows below.
    const ScopedStderrToNull quiet;
    reader->Update();
  }
  vtkImageData* data = reader->GetOutput();
  if (data == nullptr || data->GetNumberOfPoints() == 0 ||
    data->GetScalarType() != VTK_UNSIGNED_CHAR || data->GetNumberOfScalarComponents() < 3)
  {
    throw UsageError(
      "cannot read '" + path + "': expected an 8-bit RGB or RGBA PNG, or one with a palette");
  }
  int dimensions[3];
  data->GetDimensions(dimensions);
  RgbImage image;
  image.width = dimensions[0];
  image.height = dimensions[1];
  const int components = data->GetNumberOfScalarComponents();
  const auto* from = static_cast<const unsigned char*>(data->GetScalarPointer());
  const std::size_t count = static_cast<std::size_t>(image.width) * image.height;
  image.pixels.resize(3 * count);
  for (std::size_t i = 0; i < count; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      image.pixels[3 * i + c] = from[components * i + c];
    }
  }
  return image;
}

void WriteRgbPng(const RgbImage& image, const std::string& path)
{
  vtkNew<vtkUnsignedCharArray> pixels;
  pixels->SetNumberOfComponents(3);
  pixels->SetArray(const_cast<unsigned char*>(image.pixels.data()),
    static_cast<vtkIdType>(image.pixels.size()), 1);
  vtkNew<vtkImageData> data;
  data->SetDimensions(image.width, image.height, 1);
  data->GetPointData()->SetScalars(pixels);
  WritePng(data, path);
}

void WritePng(vtkImageData* image, const std::string& path)
{
  // Encoded in memory: VTK's writer deletes the file it fails to write, whatever that file was.
  vtkNew<vtkPNGWriter> writer;
  writer->WriteToMemoryOn();
  writer->SetInputData(image);
  writer->Write();
  vtkUnsignedCharArray* png = writer->GetResult();
  if (writer->GetErrorCode() != 0 || png == nullptr)
  {
    throw UsageError("cannot write '" + path + "': the PNG could not be encoded");
  }
  WriteFileAtomically(OutputTarget(path), path, png->GetPointer(0),
    static_cast<std::size_t>(png->GetNumberOfValues()));
}

} // namespace tableshade::cli
