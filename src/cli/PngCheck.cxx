// SPDX-License-Identifier: BSD-3-Clause
#include "PngCheck.h"

#include "Arguments.h"

#include <zlib.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <memory>
#include <utility>
#include <vector>

namespace tableshade::cli
{
namespace
{
constexpr std::size_t PieceBytes = 1 << 16;

std::uint32_t BigEndian(const unsigned char* bytes)
{
  return static_cast<std::uint32_t>(bytes[0]) << 24 | static_cast<std::uint32_t>(bytes[1]) << 16 |
         static_cast<std::uint32_t>(bytes[2]) << 8 | bytes[3];
}

// The filtered rows the header declares, pass by pass (one pass, or Adam7's seven): how many,
// and the bytes of each, its filter byte included.
struct RowRun
{
  std::uint64_t rows;
  std::uint64_t bytes;
};

std::vector<RowRun> DeclaredRows(std::uint64_t width,
  std::uint64_t height,
  int channels,
  bool interlaced)
{
  if (!interlaced)
  {
    return { { height, 1 + width * channels } };
  }
  // Adam7: each pass's first column and row, and its steps.
  const int passes[7][4] = { { 0, 0, 8, 8 },
    { 4, 0, 8, 8 },
    { 0, 4, 4, 8 },
    { 2, 0, 4, 4 },
    { 0, 2, 2, 4 },
    { 1, 0, 2, 2 },
    { 0, 1, 1, 2 } };
  std::vector<RowRun> runs;
  for (const auto& pass : passes)
  {
    const std::uint64_t columns =
      width > static_cast<std::uint64_t>(pass[0]) ? (width - pass[0] + pass[2] - 1) / pass[2] : 0;
    const std::uint64_t rows =
      height > static_cast<std::uint64_t>(pass[1]) ? (height - pass[1] + pass[3] - 1) / pass[3] : 0;
    if (columns > 0 && rows > 0)
    {
      runs.push_back({ rows, 1 + columns * channels });
    }
  }
  return runs;
}

// Inflates the image data as it arrives and checks each row's filter byte (0 to 4), keeping
// only one piece of output at a time.
class ImageDataCheck
{
public:
  ImageDataCheck(std::vector<RowRun> runs)
    : Runs(std::move(runs))
    , Output(PieceBytes)
  {
    for (const RowRun& run : this->Runs)
    {
      this->Expected += run.rows * run.bytes;
    }
    std::memset(&this->Stream, 0, sizeof(this->Stream));
    this->Ready = inflateInit(&this->Stream) == Z_OK;
  }
  ~ImageDataCheck() { inflateEnd(&this->Stream); }
  ImageDataCheck(const ImageDataCheck&) = delete;
  ImageDataCheck& operator=(const ImageDataCheck&) = delete;

  // "" while the data is sound so far, else what is wrong.
  std::string Feed(const unsigned char* data, std::size_t size)
  {
    if (!this->Ready)
    {
      return "zlib could not start";
    }
    this->Stream.next_in = const_cast<unsigned char*>(data);
    this->Stream.avail_in = static_cast<uInt>(size);
    // On while input is left, or while a full output piece says more may be pending.
    while (!this->Ended)
    {
      this->Stream.next_out = this->Output.data();
      this->Stream.avail_out = static_cast<uInt>(this->Output.size());
      const int result = inflate(&this->Stream, Z_NO_FLUSH);
      if (result != Z_OK && result != Z_STREAM_END && result != Z_BUF_ERROR)
      {
        return std::string("its image data is corrupt (zlib: ") +
               (this->Stream.msg != nullptr ? this->Stream.msg : "error") + ")";
      }
      const std::string rows =
        this->CheckRows(this->Output.data(), this->Output.size() - this->Stream.avail_out);
      if (!rows.empty())
      {
        return rows;
      }
      this->Ended = result == Z_STREAM_END;
      if (result == Z_BUF_ERROR || (this->Stream.avail_in == 0 && this->Stream.avail_out > 0))
      {
        break;
      }
    }
    return "";
  }

  std::string Finish() const
  {
    if (!this->Ended || this->Inflated != this->Expected)
    {
      return "its image data holds " + std::to_string(this->Inflated) + " of the " +
             std::to_string(this->Expected) + " bytes its header declares";
    }
    return "";
  }

private:
  std::string CheckRows(const unsigned char* bytes, std::size_t size)
  {
    for (std::size_t i = 0; i < size; ++i, ++this->Inflated)
    {
      if (this->Run >= this->Runs.size())
      {
        return "its image data runs past the rows its header declares";
      }
      if (this->InRow == 0 && bytes[i] > 4)
      {
        return "its image data has a row with an unknown filter (" + std::to_string(bytes[i]) + ")";
      }
      if (++this->InRow == this->Runs[this->Run].bytes)
      {
        this->InRow = 0;
        if (++this->Row == this->Runs[this->Run].rows)
        {
          this->Row = 0;
          ++this->Run;
        }
      }
    }
    return "";
  }

  std::vector<RowRun> Runs;
  std::vector<unsigned char> Output;
  z_stream Stream;
  bool Ready = false;
  bool Ended = false;
  std::uint64_t Expected = 0;
  std::uint64_t Inflated = 0;
  std::size_t Run = 0;
  std::uint64_t Row = 0;
  std::uint64_t InRow = 0;
};
} // namespace

void CheckPngFile(const std::string& path)
{
  const auto refuse = [&path](const std::string& why)
  { throw UsageError("cannot read '" + path + "': " + why); };
  std::ifstream file(path, std::ios::binary | std::ios::ate);
  const std::uint64_t fileSize = static_cast<std::uint64_t>(file.tellg());
  file.seekg(0);
  static const unsigned char Signature[8] = { 0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n' };
  unsigned char head[8] = {};
  if (!file.read(reinterpret_cast<char*>(head), 8) || std::memcmp(head, Signature, 8) != 0)
  {
    refuse("not a PNG file");
  }
  std::uint64_t offset = 8;
  std::unique_ptr<ImageDataCheck> data;
  bool sawData = false;
  std::vector<unsigned char> piece(PieceBytes);
  for (int chunk = 0;; ++chunk)
  {
    unsigned char header[8];
    if (offset + 12 > fileSize || !file.read(reinterpret_cast<char*>(header), 8))
    {
      refuse("truncated PNG file (no IEND chunk)");
    }
    const std::uint64_t length = BigEndian(header);
    const std::string type(reinterpret_cast<const char*>(header + 4), 4);
    if (length > 0x7FFFFFFFu || offset + 12 + length > fileSize)
    {
      refuse("truncated PNG file (its " + type + " chunk runs past the end)");
    }
    if (chunk == 0 && (type != "IHDR" || length != 13))
    {
      refuse("corrupt PNG file (it does not start with a 13-byte IHDR chunk)");
    }
    std::uint32_t crc = static_cast<std::uint32_t>(crc32(0L, header + 4, 4));
    unsigned char ihdr[13] = {};
    for (std::uint64_t left = length; left > 0;)
    {
      const std::size_t part =
        static_cast<std::size_t>(std::min<std::uint64_t>(left, piece.size()));
      file.read(reinterpret_cast<char*>(piece.data()), static_cast<std::streamsize>(part));
      crc = static_cast<std::uint32_t>(crc32(crc, piece.data(), static_cast<uInt>(part)));
      if (type == "IHDR")
      {
        std::memcpy(ihdr, piece.data(), 13);
      }
      else if (type == "IDAT" && data)
      {
        const std::string problem = data->Feed(piece.data(), part);
        if (!problem.empty())
        {
          refuse(problem);
        }
      }
      left -= part;
    }
    unsigned char stored[4];
    file.read(reinterpret_cast<char*>(stored), 4);
    if (!file || BigEndian(stored) != crc)
    {
      refuse("corrupt PNG file (CRC error in its " + type + " chunk)");
    }
    offset += 12 + length;
    if (type == "IHDR")
    {
      const std::uint64_t width = BigEndian(ihdr);
      const std::uint64_t height = BigEndian(ihdr + 4);
      const int depth = ihdr[8];
      const int colorType = ihdr[9];
      if (width == 0 || height == 0 || width > 0x7FFFFFFFu || height > 0x7FFFFFFFu)
      {
        refuse("corrupt PNG file (an image of " + std::to_string(width) + "x" +
               std::to_string(height) + " pixels)");
      }
      if (depth != 8 || (colorType != 2 && colorType != 6))
      {
        refuse("expected an 8-bit RGB or RGBA PNG");
      }
      if (width * height > static_cast<std::uint64_t>(MaximumPngPixels))
      {
        refuse("a " + std::to_string(width) + "x" + std::to_string(height) +
               " image, more than the " + std::to_string(MaximumPngPixels) +
               " pixels the command reads");
      }
      if (ihdr[10] != 0 || ihdr[11] != 0 || ihdr[12] > 1)
      {
        refuse("corrupt PNG file (unknown compression, filter or interlace method)");
      }
      data = std::make_unique<ImageDataCheck>(
        DeclaredRows(width, height, colorType == 6 ? 4 : 3, ihdr[12] == 1));
    }
    else if (type == "IDAT")
    {
      sawData = true;
    }
    else if (type == "IEND")
    {
      break;
    }
  }
  if (!sawData)
  {
    refuse("corrupt PNG file (no image data)");
  }
  const std::string problem = data->Finish();
  if (!problem.empty())
  {
    refuse(problem);
  }
}

} // namespace tableshade::cli
