// SPDX-License-Identifier: BSD-3-Clause
#include "PngCheck.h"

#include "Arguments.h"

#include <zlib.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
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

// The bytes of a row of `columns` pixels of `bits` each, its filter byte included.
std::uint64_t RowBytes(std::uint64_t columns, int bits)
{
  return 1 + (columns * static_cast<std::uint64_t>(bits) + 7) / 8;
}

std::vector<RowRun> DeclaredRows(
  std::uint64_t width, std::uint64_t height, int bits, bool interlaced)
{
  if (!interlaced)
  {
    return { { height, RowBytes(width, bits) } };
  }
  // Adam7: each pass's first column and row, and its steps.
  const int passes[7][4] = { { 0, 0, 8, 8 }, { 4, 0, 8, 8 }, { 0, 4, 4, 8 }, { 2, 0, 4, 4 },
    { 0, 2, 2, 4 }, { 1, 0, 2, 2 }, { 0, 1, 1, 2 } };
  std::vector<RowRun> runs;
  for (const auto& pass : passes)
  {
    const std::uint64_t columns =
      width > static_cast<std::uint64_t>(pass[0]) ? (width - pass[0] + pass[2] - 1) / pass[2] : 0;
    const std::uint64_t rows =
      height > static_cast<std::uint64_t>(pass[1]) ? (height - pass[1] + pass[3] - 1) / pass[3] : 0;
    if (columns > 0 && rows > 0)
    {
      runs.push_back({ rows, RowBytes(columns, bits) });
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

void CheckPngBytes(const std::string& path, const unsigned char* bytes, std::size_t size)
{
  const auto refuse = [&path](const std::string& why)
  { throw UsageError("cannot read '" + path + "': " + why); };
  static const unsigned char Signature[8] = { 0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n' };
  if (size < 8 || std::memcmp(bytes, Signature, 8) != 0)
  {
    refuse("not a PNG file");
  }
  std::size_t offset = 8;
  std::unique_ptr<ImageDataCheck> data;
  int colorType = -1;
  bool sawPalette = false;
  bool sawData = false;
  bool dataEnded = false;
  for (int chunk = 0;; ++chunk)
  {
    if (offset + 12 > size)
    {
      refuse("truncated PNG file (no IEND chunk)");
    }
    const std::uint64_t length = BigEndian(bytes + offset);
    const unsigned char* kind = bytes + offset + 4;
    const std::string type(reinterpret_cast<const char*>(kind), 4);
    const bool letters = std::all_of(kind, kind + 4,
      [](unsigned char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z'); });
    if (!letters)
    {
      refuse("corrupt PNG file (a chunk type that is not four letters)");
    }
    if (length > 0x7FFFFFFFu || offset + 12 + length > size)
    {
      refuse("truncated PNG file (its " + type + " chunk runs past the end)");
    }
    const unsigned char* body = kind + 4;
    const auto crc =
      static_cast<std::uint32_t>(crc32(crc32(0L, kind, 4), body, static_cast<uInt>(length)));
    if (BigEndian(body + length) != crc)
    {
      refuse("corrupt PNG file (CRC error in its " + type + " chunk)");
    }
    offset += 12 + length;
    if ((chunk == 0) != (type == "IHDR"))
    {
      refuse(chunk == 0 ? "corrupt PNG file (it does not start with an IHDR chunk)"
                        : "corrupt PNG file (a second IHDR chunk)");
    }
    // What libpng stops on besides: image data in pieces with other chunks between them,
    // critical chunks (an upper-case first letter) it does not know, a misplaced palette.
    if (type == "IDAT" && dataEnded)
    {
      refuse("corrupt PNG file (its IDAT chunks are not consecutive)");
    }
    dataEnded = sawData && type != "IDAT";
    const bool critical = kind[0] >= 'A' && kind[0] <= 'Z';
    if (critical && type != "IHDR" && type != "PLTE" && type != "IDAT" && type != "IEND")
    {
      refuse("corrupt PNG file (an unknown critical chunk '" + type + "')");
    }
    if (type == "IHDR")
    {
      if (length != 13)
      {
        refuse("corrupt PNG file (its IHDR chunk is not 13 bytes)");
      }
      const std::uint64_t width = BigEndian(body);
      const std::uint64_t height = BigEndian(body + 4);
      const int depth = body[8];
      colorType = body[9];
      if (width == 0 || height == 0 || width > 0x7FFFFFFFu || height > 0x7FFFFFFFu)
      {
        refuse("corrupt PNG file (an image of " + std::to_string(width) + "x" +
          std::to_string(height) + " pixels)");
      }
      // VTK's reader expands a palette to RGB; the comparisons take 8-bit RGB(A).
      const bool palette = colorType == 3 && (depth == 1 || depth == 2 || depth == 4 || depth == 8);
      if (!palette && (depth != 8 || (colorType != 2 && colorType != 6)))
      {
        refuse("expected an 8-bit RGB or RGBA PNG, or one with a palette");
      }
      if (width * height > static_cast<std::uint64_t>(MaximumPngPixels))
      {
        refuse("a " + std::to_string(width) + "x" + std::to_string(height) +
          " image, more than the " + std::to_string(MaximumPngPixels) +
          " pixels the command reads");
      }
      if (body[10] != 0 || body[11] != 0 || body[12] > 1)
      {
        refuse("corrupt PNG file (unknown compression, filter or interlace method)");
      }
      // Bits a pixel: 24, 32, or the palette index's depth.
      const int bits = colorType == 6 ? 32 : colorType == 2 ? 24 : depth;
      data = std::make_unique<ImageDataCheck>(DeclaredRows(width, height, bits, body[12] == 1));
    }
    else if (type == "PLTE")
    {
      if (sawData || sawPalette || length == 0 || length % 3 != 0 || length > 768)
      {
        refuse("corrupt PNG file (a palette out of place or of a wrong size)");
      }
      sawPalette = true;
    }
    else if (type == "IDAT")
    {
      if (colorType == 3 && !sawPalette)
      {
        refuse("corrupt PNG file (image data before its palette)");
      }
      sawData = true;
      const std::string problem = data->Feed(body, static_cast<std::size_t>(length));
      if (!problem.empty())
      {
        refuse(problem);
      }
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
