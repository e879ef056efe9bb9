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

namespace tableshade::cli
{

RgbImage ReadRgbPng(const std::string& path)
{
  CheckReadableFile(path);
  // libpng, under VTK's reader, crashed on truncated and corrupt files and aborted on huge ones.
  CheckPngFile(path);
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* data = reader->GetOutput();
  if (data == nullptr || data->GetNumberOfPoints() == 0 ||
      data->GetScalarType() != VTK_UNSIGNED_CHAR || data->GetNumberOfScalarComponents() < 3)
  {
    throw UsageError("cannot read '" + path + "': expected an 8-bit RGB or RGBA PNG");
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
    static_cast<vtkIdType>(image.pixels.size()),
    1);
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
  WriteFileAtomically(OutputTarget(path),
    path,
    png->GetPointer(0),
    static_cast<std::size_t>(png->GetNumberOfValues()));
}

} // namespace tableshade::cli
