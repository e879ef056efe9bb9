// SPDX-License-Identifier: BSD-3-Clause
#include "DeclaredCounts.h"

#include "InputError.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <utility>

namespace tableshade::mesh
{
namespace
{
// How many values an XML file's byte may hold: bit arrays pack 8 values a byte, which zlib
// (and LZ4) compress at most 1032:1 and LZMA about 7,000:1 (6,781:1 measured on 64 MB of
// zeros); unknown compressors are taken as LZMA. Uncompressed, 1100 leaves ample room.
constexpr double UncompressedLimit = 1100.0;
constexpr double ZlibLimit = 8.0 * 1040.0;
constexpr double LzmaLimit = 8.0 * 7500.0;

// A count as a message gives it: whole numbers as they are, larger ones in scientific notation.
std::string CountText(double count)
{
  if (count < 1.0e18)
  {
    return std::to_string(static_cast<unsigned long long>(count));
  }
  std::ostringstream text;
  text << count;
  return text.str();
}

void Refuse(const std::string& path, const std::string& what, double count, double size, bool xml)
{
  throw InputError("cannot read '" + path + "': its header declares " + what + " " +
    CountText(count) + ", more than a file of " + CountText(size) + " bytes can hold" +
    (xml ? " compressed" : ""));
}

// The keywords of a legacy file after which come counts of points, cells or values.
bool CountsFollow(const std::string& keyword)
{
  static const char* const keywords[] = { "POINTS", "VERTICES", "LINES", "POLYGONS",
    "TRIANGLE_STRIPS", "CELLS", "CELL_TYPES", "POINT_DATA", "CELL_DATA", "X_COORDINATES",
    "Y_COORDINATES", "Z_COORDINATES" };
  for (const char* candidate : keywords)
  {
    if (keyword == candidate)
    {
      return true;
    }
  }
  return false;
}

std::string Upper(std::string text)
{
  for (char& c : text)
  {
    c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  }
  return text;
}

// Whether the keyword starts a block of cells in the format before 5.1: "POLYGONS n size", then
// `size` integers, each cell its point count and its points.
bool CellBlock(const std::string& keyword)
{
  return keyword == "VERTICES" || keyword == "LINES" || keyword == "POLYGONS" ||
    keyword == "TRIANGLE_STRIPS" || keyword == "CELLS";
}

// The next integer of a cell block: a word of an ASCII file, a big-endian int32 of a binary one.
bool NextInteger(std::ifstream& file, bool binary, long long& value)
{
  if (!binary)
  {
    return static_cast<bool>(file >> value);
  }
  unsigned char raw[4];
  if (!file.read(reinterpret_cast<char*>(raw), 4))
  {
    return false;
  }
  value = static_cast<std::int32_t>(
    static_cast<std::uint32_t>(raw[0]) << 24 | raw[1] << 16 | raw[2] << 8 | raw[3]);
  return true;
}

// Walks a cell block of `cells` cells in `size` integers: VTK's reader trusts each cell's point
// count (it crashed on 999999993 in a block of 8).
bool CellsFit(std::ifstream& file, bool binary, double cells, double size)
{
  double walked = 0.0;
  double read = 0.0;
  while (read < size)
  {
    long long points = 0;
    if (!NextInteger(file, binary, points) || points < 0 || read + 1.0 + points > size)
    {
      return false;
    }
    read += 1.0;
    for (long long k = 0; k < points; ++k, read += 1.0)
    {
      long long id = 0;
      if (!NextInteger(file, binary, id))
      {
        return false;
      }
    }
    walked += 1.0;
  }
  return walked == cells;
}

void CheckLegacy(std::ifstream& file, const std::string& path, double size)
{
  std::string line;
  std::getline(file, line);
  // Version 5.1 keeps cells as offsets and connectivity arrays instead.
  const bool cellBlocks = line.find("Version 5") == std::string::npos;
  std::getline(file, line); // the title
  std::getline(file, line);
  const bool binary = Upper(line).rfind("BINARY", 0) == 0;
  // A bit array packs 8 values a byte.
  const double limit = 8.0 * size;
  while (std::getline(file, line))
  {
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    keyword = Upper(keyword); // VTK's reader takes keywords in any case
    if (!CountsFollow(keyword))
    {
      continue;
    }
    double counts[2] = { 0.0, 0.0 };
    int found = 0;
    for (double count = 0.0; found < 2 && words >> count; ++found)
    {
      if (count > limit)
      {
        Refuse(path, keyword, count, size, false);
      }
      counts[found] = count;
    }
    // "POLYGONS n size" alone on its line: a FIELD array of that name has a type after it.
    std::string more;
    const bool block = found == 2 && !(words >> more);
    if (cellBlocks && block && CellBlock(keyword) && !CellsFit(file, binary, counts[0], counts[1]))
    {
      throw InputError(
        "cannot read '" + path + "': its " + keyword + " do not fit the size their header gives");
    }
  }
}

// The point count of an Extent="x0 x1 y0 y1 z0 z1" attribute's value.
double ExtentPoints(const std::string& extent)
{
  std::istringstream values(extent);
  double bounds[6] = { 0, 0, 0, 0, 0, 0 };
  for (double& bound : bounds)
  {
    values >> bound;
  }
  double points = 1.0;
  for (int i = 0; i < 3; ++i)
  {
    points *= std::max(0.0, bounds[2 * i + 1] - bounds[2 * i] + 1.0);
  }
  return points;
}

// Whether the element `name` (PointData, CellData) holds a DataArray somewhere in `text`.
bool HoldsArrays(const std::string& text, const std::string& name)
{
  for (std::size_t open = text.find("<" + name); open != std::string::npos;
       open = text.find("<" + name, open + 1))
  {
    const std::size_t close = text.find("</" + name, open);
    if (text.find("<DataArray", open) < close)
    {
      return true;
    }
  }
  return false;
}

// The value of the attribute whose name ends at `at` in `text` ("=" and a quoted value after
// it, spaces allowed), or nothing; at most 256 characters of it are read.
std::optional<std::string> AttributeValue(const std::string& text, std::size_t at)
{
  at = text.find_first_not_of(" \t\r\n", at);
  if (at == std::string::npos || text[at] != '=')
  {
    return std::nullopt;
  }
  at = text.find_first_not_of(" \t\r\n", at + 1);
  if (at == std::string::npos || (text[at] != '"' && text[at] != '\''))
  {
    return std::nullopt;
  }
  const std::size_t end = text.find(text[at], at + 1);
  if (end == std::string::npos || end - at > 257)
  {
    return std::nullopt;
  }
  return text.substr(at + 1, end - at - 1);
}

// A declared count's value: its digits as a double (inf where there are hundreds), or -1 where
// it is not a whole number.
double CountValue(const std::string& value)
{
  const std::size_t first = value.find_first_not_of(' ');
  const std::size_t last = value.find_last_not_of(' ');
  if (first == std::string::npos)
  {
    return -1.0;
  }
  double count = 0.0;
  for (std::size_t k = first; k <= last; ++k)
  {
    if (value[k] < '0' || value[k] > '9')
    {
      return -1.0;
    }
    count = 10.0 * count + (value[k] - '0');
  }
  return count;
}

// How an XML file's binary arrays begin: its header_type's word size, its byte order, and its
// compressor; compressed arrays start with a header of block count, block size, last block's
// size, then each block's compressed size.
struct BinaryLayout
{
  int wordSize = 4;
  bool bigEndian = false;
  std::string compressor; // empty for none
};

// Walks the attributes of the tag that starts at `at` in `text`, giving each name and value to
// `visit` until it returns true; returns where the tag ends (its '>'), or npos. Values may hold
// '>' (VTK's writer leaves it unescaped in array names) and names follow any white space.
template <typename Visit>
std::size_t WalkTag(const std::string& text, std::size_t at, Visit visit)
{
  static const char* const space = " \t\r\n";
  std::size_t i = text.find_first_of(" \t\r\n/>", at);
  while (i != std::string::npos)
  {
    i = text.find_first_not_of(space, i);
    if (i == std::string::npos || text[i] == '>')
    {
      return i;
    }
    if (text[i] == '/')
    {
      ++i;
      continue;
    }
    const std::size_t nameEnd = text.find_first_of(" \t\r\n=/>", i);
    const std::size_t equals = text.find_first_not_of(space, nameEnd);
    if (equals == std::string::npos || text[equals] != '=')
    {
      i = equals; // a name without a value: not XML, skipped
      continue;
    }
    const std::size_t open = text.find_first_not_of(space, equals + 1);
    if (open == std::string::npos || (text[open] != '"' && text[open] != '\''))
    {
      return std::string::npos;
    }
    const std::size_t close = text.find(text[open], open + 1);
    if (close == std::string::npos)
    {
      return std::string::npos;
    }
    if (visit(text.substr(i, nameEnd - i), text.substr(open + 1, close - open - 1)))
    {
      return close;
    }
    i = close + 1;
  }
  return std::string::npos;
}

// The value of attribute `name` in the tag that starts at `at` in `text`, or nothing.
std::optional<std::string> TagAttribute(const std::string& text, std::size_t at, const char* name)
{
  std::optional<std::string> found;
  WalkTag(text, at,
    [&](const std::string& attribute, const std::string& value)
    {
      if (attribute == name)
      {
        found = value;
      }
      return found.has_value();
    });
  return found;
}

// Where the tag that starts at `at` ends (its '>'), or npos.
std::size_t TagEnd(const std::string& text, std::size_t at)
{
  return WalkTag(text, at, [](const std::string&, const std::string&) { return false; });
}

BinaryLayout LayoutOf(const std::string& text)
{
  BinaryLayout layout;
  const std::size_t root = text.find("<VTKFile");
  if (root == std::string::npos)
  {
    return layout;
  }
  layout.wordSize = TagAttribute(text, root, "header_type").value_or("") == "UInt64" ? 8 : 4;
  layout.bigEndian = TagAttribute(text, root, "byte_order").value_or("") == "BigEndian";
  layout.compressor = TagAttribute(text, root, "compressor").value_or("");
  return layout;
}

// The bytes of base64 `chars` (whole groups of four), or nothing where one is not base64.
std::optional<std::string> Base64Bytes(const std::string& chars)
{
  static const std::string alphabet =
    "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string bytes;
  for (std::size_t group = 0; group + 4 <= chars.size(); group += 4)
  {
    std::uint32_t bits = 0;
    for (std::size_t k = group; k < group + 4; ++k)
    {
      const std::size_t value = alphabet.find(chars[k]);
      if (value == std::string::npos)
      {
        return std::nullopt;
      }
      bits = bits << 6 | static_cast<std::uint32_t>(value);
    }
    bytes += static_cast<char>(bits >> 16);
    bytes += static_cast<char>(bits >> 8 & 0xFFu);
    bytes += static_cast<char>(bits & 0xFFu);
  }
  return bytes;
}

// A header's first word, the block count, from its raw bytes.
double FirstWord(const std::string& bytes, const BinaryLayout& layout)
{
  double value = 0.0;
  for (int k = 0; k < layout.wordSize; ++k)
  {
    const int at = layout.bigEndian ? k : layout.wordSize - 1 - k;
    value = 256.0 * value + static_cast<unsigned char>(bytes[static_cast<std::size_t>(at)]);
  }
  return value;
}

// A compressed header that starts `bytes` (raw, at least its first word) and has `room` bytes
// from its start to the end of its data: the block sizes it declares must fit there.
void CheckBlockHeader(const std::string& path, const std::string& array, const std::string& bytes,
  double room, const BinaryLayout& layout)
{
  if (bytes.size() < static_cast<std::size_t>(layout.wordSize))
  {
    return; // too short to say; VTK's parser reports it
  }
  const double blocks = FirstWord(bytes, layout);
  if ((3.0 + blocks) * layout.wordSize > room)
  {
    const std::string which = array.empty() ? "an unnamed array" : "its array '" + array + "'";
    throw InputError("cannot read '" + path + "': " + which + " declares " + CountText(blocks) +
      " compressed blocks, more than the " + CountText(std::max(0.0, room)) +
      " bytes after it can hold");
  }
}

// `count` bytes of the file from `at`, fewer at its end.
std::string BytesAt(std::ifstream& file, std::streamoff at, std::size_t count)
{
  std::string bytes(count, '\0');
  file.clear();
  file.seekg(at);
  file.read(bytes.data(), static_cast<std::streamsize>(count));
  bytes.resize(static_cast<std::size_t>(std::max<std::streamsize>(0, file.gcount())));
  return bytes;
}

// Where the appended data whose tag starts at `tag` begins (after its '_'), and whether it is
// base64; -1 where there is none.
std::pair<std::streamoff, bool> AppendedStart(std::ifstream& file, std::streamoff tag)
{
  if (tag < 0)
  {
    return { -1, false };
  }
  const std::string head = BytesAt(file, tag, 1024);
  const std::size_t close = TagEnd(head, 0);
  const std::size_t marker = close == std::string::npos ? close : head.find('_', close);
  if (marker == std::string::npos)
  {
    return { -1, false };
  }
  const bool base64 = TagAttribute(head, 0, "encoding").value_or("") == "base64";
  return { tag + static_cast<std::streamoff>(marker) + 1, base64 };
}

// Whether `text` at `at` starts a DataArray or an Array (field data's strings) element.
bool ArrayTag(const std::string& text, std::size_t at)
{
  return text.compare(at, 6, "<Array") == 0 || text.compare(at, 10, "<DataArray") == 0;
}

// What an array's tag says of where its data is, read in one walk of the tag.
struct ArrayPlace
{
  std::string format;
  std::string name;
  std::string offset;
  std::size_t tagEnd = std::string::npos;
};

ArrayPlace PlaceOf(const std::string& text, std::size_t at)
{
  ArrayPlace place;
  place.tagEnd = WalkTag(text, at,
    [&](const std::string& attribute, const std::string& value)
    {
      std::string* field = attribute == "format" ? &place.format
        : attribute == "Name"                    ? &place.name
        : attribute == "offset"                  ? &place.offset
                                                 : nullptr;
      if (field != nullptr && field->empty())
      {
        *field = value;
      }
      return false;
    });
  return place;
}

// Each compressed array's block count against the bytes that follow its header: VTK's parser
// sizes the block list from it before reading the list (4294967295 blocks declared in a 28 KB
// .vtp: 16.8 GB resident and 80 s before VTK gave up). Inline base64 arrays and raw or base64
// appended ones; a header that cannot be decoded is left to VTK.
void CheckBlockCounts(std::ifstream& file, const std::string& path, const std::string& text,
  const BinaryLayout& layout, std::streamoff appendedTag, double size)
{
  if (layout.compressor.empty())
  {
    return;
  }
  const auto [appended, appendedBase64] = AppendedStart(file, appendedTag);
  const std::size_t headerChars = layout.wordSize == 8 ? 12 : 8; // the first word, in base64
  for (std::size_t at = text.find('<'); at != std::string::npos; at = text.find('<', at + 1))
  {
    if (!ArrayTag(text, at))
    {
      continue;
    }
    const ArrayPlace place = PlaceOf(text, at);
    if (place.tagEnd == std::string::npos)
    {
      continue;
    }
    const std::string& array = place.name;
    if (place.format == "binary")
    {
      const std::size_t begin = text.find_first_not_of(" \t\r\n", place.tagEnd + 1);
      const std::size_t end = text.find('<', begin);
      if (begin < end && end != std::string::npos)
      {
        if (const auto bytes = Base64Bytes(text.substr(begin, headerChars)))
        {
          CheckBlockHeader(path, array, *bytes, 0.75 * static_cast<double>(end - begin), layout);
        }
      }
    }
    else if (place.format == "appended" && appended >= 0)
    {
      const double offset = CountValue(place.offset);
      if (offset < 0.0 || appended + offset >= size)
      {
        continue;
      }
      const std::streamoff start = appended + static_cast<std::streamoff>(offset);
      const double room = size - static_cast<double>(start);
      if (!appendedBase64)
      {
        CheckBlockHeader(path, array, BytesAt(file, start, 8), room, layout);
      }
      else if (const auto bytes = Base64Bytes(BytesAt(file, start, headerChars)))
      {
        CheckBlockHeader(path, array, *bytes, 0.75 * room, layout);
      }
    }
  }
}

double ValuesPerByteLimit(const BinaryLayout& layout)
{
  const std::string& compressor = layout.compressor;
  if (compressor.empty())
  {
    return UncompressedLimit;
  }
  if (compressor == "vtkZLibDataCompressor" || compressor == "vtkLZ4DataCompressor")
  {
    return ZlibLimit;
  }
  return LzmaLimit;
}

void CheckXml(std::ifstream& file, const std::string& path, double size)
{
  // The declarations: everything before raw appended data.
  std::string text;
  std::string line;
  std::streamoff appendedTag = -1;
  for (std::streamoff start = 0; std::getline(file, line); start = file.tellg())
  {
    const std::size_t tag = line.find("<AppendedData");
    text.append(line, 0, tag);
    if (tag != std::string::npos)
    {
      appendedTag = start + static_cast<std::streamoff>(tag);
      break;
    }
    text += '\n';
  }
  const BinaryLayout layout = LayoutOf(text);
  CheckBlockCounts(file, path, text, layout, appendedTag, size);
  const double limit = ValuesPerByteLimit(layout) * size;
  for (std::size_t at = text.find("NumberOf"); at != std::string::npos;
       at = text.find("NumberOf", at + 1))
  {
    std::size_t end = at + 8;
    while (end < text.size() && std::isalpha(static_cast<unsigned char>(text[end])))
    {
      ++end;
    }
    const std::optional<std::string> value = AttributeValue(text, end);
    const double count = value ? CountValue(*value) : -1.0;
    if (count > limit)
    {
      Refuse(path, text.substr(at, end - at), count, size, true);
    }
  }
  // A structured piece's arrays hold a value for each point (or cell) of its extent.
  if (!HoldsArrays(text, "PointData") && !HoldsArrays(text, "CellData"))
  {
    return;
  }
  for (std::size_t at = text.find("Extent"); at != std::string::npos;
       at = text.find("Extent", at + 1))
  {
    const std::optional<std::string> value = AttributeValue(text, at + 6);
    const double points = value ? ExtentPoints(*value) : 0.0;
    if (points > limit)
    {
      Refuse(path, "an extent with arrays, of points", points, size, true);
    }
  }
}
} // namespace

void CheckDeclaredCounts(const std::string& path, bool xml)
{
  std::ifstream file(path, std::ios::binary | std::ios::ate);
  const double size = static_cast<double>(file.tellg());
  file.seekg(0);
  if (xml)
  {
    CheckXml(file, path, size);
  }
  else
  {
    CheckLegacy(file, path, size);
  }
}

} // namespace tableshade::mesh
