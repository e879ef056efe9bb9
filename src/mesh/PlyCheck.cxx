// SPDX-License-Identifier: BSD-3-Clause
#include "PlyCheck.h"

#include "InputError.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

namespace tableshade::mesh
{
namespace
{
int PlyScalarBytes(const std::string& type)
{
  if (type == "char" || type == "uchar" || type == "int8" || type == "uint8")
  {
    return 1;
  }
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16")
  {
    return 2;
  }
  if (type == "int" || type == "uint" || type == "float" || type == "int32" || type == "uint32" ||
    type == "float32")
  {
    return 4;
  }
  if (type == "double" || type == "float64")
  {
    return 8;
  }
  return 0;
}

// What a PLY header declares: its elements, each with its count and its properties.
struct PlyLayout
{
  struct Property
  {
    std::string name;
    int bytes;     // fixed size, or the list's count size
    int itemBytes; // list items; 0 for a scalar
    bool itemSigned = false;
    bool itemInteger = false;
  };
  struct Element
  {
    std::string name;
    unsigned long long count;
    std::vector<Property> properties;

    const Property* Find(const std::string& property) const
    {
      for (const Property& candidate : this->properties)
      {
        if (candidate.name == property)
        {
          return &candidate;
        }
      }
      return nullptr;
    }
  };
  std::vector<Element> elements;
  bool hasFormat = false;
  bool binary = false;
  bool bigEndian = false;

  const Element* Find(const std::string& element) const
  {
    for (const Element& candidate : this->elements)
    {
      if (candidate.name == element)
      {
        return &candidate;
      }
    }
    return nullptr;
  }

  // The faces' list of point indices, or null.
  const Property* FaceIndices() const
  {
    const Element* face = this->Find("face");
    if (face == nullptr)
    {
      return nullptr;
    }
    const Property* indices = face->Find("vertex_indices");
    return indices != nullptr ? indices : face->Find("vertex_index");
  }

  unsigned long long VertexCount() const { return this->Find("vertex")->count; }
};

// VTK's reader takes lines in 4,096-byte pieces: a longer line crashed it (header) or aborted it
// (ASCII body). Lines up to this many characters are left to it.
constexpr std::size_t LongestLine = 4000;

// A header line as an error message may quote it: printable characters, at most 60.
std::string Printable(const std::string& line)
{
  std::string text = line.substr(0, 60);
  for (char& c : text)
  {
    c = std::isprint(static_cast<unsigned char>(c)) ? c : '?';
  }
  return line.size() > 60 ? text + "..." : text;
}

std::vector<std::string> WordsOf(const std::string& line)
{
  std::istringstream stream(line);
  std::vector<std::string> words;
  for (std::string word; stream >> word;)
  {
    words.push_back(word);
  }
  return words;
}

// A count as VTK's reader takes it: decimal digits, within an int.
bool ParseCount(const std::string& word, unsigned long long& count)
{
  if (word.empty() || word.size() > 10 || word.find_first_not_of("0123456789") != std::string::npos)
  {
    return false;
  }
  count = std::stoull(word);
  return count <= 2147483647ull;
}

// One header line into `layout`; false where it is not PLY's grammar.
bool ReadHeaderLine(const std::vector<std::string>& words, PlyLayout& layout)
{
  const std::string& keyword = words[0];
  if (keyword == "comment" || keyword == "obj_info")
  {
    return true;
  }
  if (keyword == "format")
  {
    if (words.size() != 3)
    {
      return false;
    }
    const bool known =
      words[1] == "ascii" || words[1] == "binary_little_endian" || words[1] == "binary_big_endian";
    layout.hasFormat = known && !layout.hasFormat && layout.elements.empty();
    layout.binary = words[1] != "ascii";
    layout.bigEndian = words[1] == "binary_big_endian";
    return layout.hasFormat;
  }
  if (keyword == "element")
  {
    PlyLayout::Element element{ {}, 0, {} };
    if (words.size() != 3 || !ParseCount(words[2], element.count) || layout.Find(words[1]))
    {
      return false;
    }
    element.name = words[1];
    layout.elements.push_back(element);
    return true;
  }
  if (keyword != "property")
  {
    // VTK's reader passes over the keywords it does not know.
    return true;
  }
  if (layout.elements.empty())
  {
    return false;
  }
  auto& properties = layout.elements.back().properties;
  if (words.size() == 5 && words[1] == "list")
  {
    const auto integer = [](const std::string& type)
    { return type.find("float") == std::string::npos && type != "double"; };
    PlyLayout::Property list{ words[4], integer(words[2]) ? PlyScalarBytes(words[2]) : 0,
      PlyScalarBytes(words[3]) };
    list.itemSigned = words[3][0] != 'u';
    list.itemInteger = integer(words[3]);
    properties.push_back(list);
    return list.bytes > 0 && list.itemBytes > 0;
  }
  if (words.size() != 3)
  {
    return false;
  }
  properties.push_back({ words[2], PlyScalarBytes(words[1]), 0 });
  return properties.back().bytes > 0;
}

// What VTK's reader needs and does not check: vertices with x, y and z, and faces (where there
// are any) with their point indices as a list. It crashed on files without them.
void CheckReadable(const PlyLayout& layout, const std::string& path)
{
  const PlyLayout::Element* vertex = layout.Find("vertex");
  for (const char* axis : { "x", "y", "z" })
  {
    const PlyLayout::Property* property = vertex ? vertex->Find(axis) : nullptr;
    if (property == nullptr || property->itemBytes != 0)
    {
      throw InputError(
        "cannot read '" + path + "': the PLY header has no vertex element with x, y and z");
    }
  }
  for (const PlyLayout::Element& element : layout.elements)
  {
    // VTK's reader frees twice where an element has items but no properties.
    if (element.count > 0 && element.properties.empty())
    {
      throw InputError("cannot read '" + path + "': the PLY element '" + Printable(element.name) +
        "' has items but no properties");
    }
  }
  const PlyLayout::Property* indices = layout.FaceIndices();
  if (layout.Find("face") != nullptr &&
    (indices == nullptr || indices->itemBytes == 0 || !indices->itemInteger))
  {
    throw InputError("cannot read '" + path +
      "': the PLY header's face element has no vertex_indices list of integers");
  }
}

// Reads the header of the PLY file `file` (opened on `path`), leaving `file` at its body.
PlyLayout ReadPlyHeader(std::ifstream& file, const std::string& path)
{
  std::string line;
  std::getline(file, line);
  if (WordsOf(line) != std::vector<std::string>{ "ply" })
  {
    throw InputError("cannot read '" + path + "': not a PLY file (no 'ply' header)");
  }
  PlyLayout layout;
  int number = 1;
  bool ended = false;
  while (!ended && std::getline(file, line))
  {
    ++number;
    const std::vector<std::string> words = WordsOf(line);
    ended = words.size() == 1 && words[0] == "end_header";
    if (!ended && (words.empty() || line.size() > LongestLine || !ReadHeaderLine(words, layout)))
    {
      throw InputError("cannot read '" + path + "': corrupt PLY header (line " +
        std::to_string(number) + ": '" + Printable(line) + "')");
    }
  }
  if (!ended)
  {
    throw InputError("cannot read '" + path + "': the PLY header has no end_header");
  }
  if (!layout.hasFormat)
  {
    throw InputError("cannot read '" + path + "': the PLY header has no format line");
  }
  CheckReadable(layout, path);
  return layout;
}

// An unsigned integer of `bytes` bytes from `file`, or ~0 where the file ends first.
unsigned long long ReadPlyCount(std::ifstream& file, int bytes, bool bigEndian)
{
  unsigned char raw[8] = {};
  if (!file.read(reinterpret_cast<char*>(raw), bytes))
  {
    return ~0ull;
  }
  unsigned long long value = 0;
  for (int i = 0; i < bytes; ++i)
  {
    const int shift = bigEndian ? 8 * (bytes - 1 - i) : 8 * i;
    value |= static_cast<unsigned long long>(raw[i]) << shift;
  }
  return value;
}

// Reads a face's `count` point indices; false where one does not name one of `points` vertices
// (VTK's reader uses them as they are: it crashed on one past the end) or the file ends.
bool IndicesInRange(std::ifstream& file, const PlyLayout::Property& indices,
  unsigned long long count, bool bigEndian, unsigned long long points)
{
  const int bits = 8 * indices.itemBytes;
  for (unsigned long long k = 0; k < count; ++k)
  {
    const unsigned long long raw = ReadPlyCount(file, indices.itemBytes, bigEndian);
    const bool negative = indices.itemSigned && (raw >> (bits - 1)) != 0;
    if (raw == ~0ull || negative || raw >= points)
    {
      return false;
    }
  }
  return true;
}

// Reads past `bytes` bytes through the stream's buffer (a seek would discard it); false where
// the file ends first.
bool Skip(std::ifstream& file, unsigned long long bytes)
{
  while (bytes > 0)
  {
    const auto step = static_cast<std::streamsize>(std::min(bytes, 1ull << 30));
    if (file.ignore(step).gcount() != step)
    {
      return false;
    }
    bytes -= static_cast<unsigned long long>(step);
  }
  return true;
}

// The bytes of one item of `element`, where it has no lists; 0 where it has.
unsigned long long FixedBytes(const PlyLayout::Element& element)
{
  unsigned long long bytes = 0;
  for (const PlyLayout::Property& property : element.properties)
  {
    if (property.itemBytes > 0)
    {
      return 0;
    }
    bytes += static_cast<unsigned long long>(property.bytes);
  }
  return bytes;
}

// Every element and list of a binary body must fit in the file, and every face's indices name
// vertices it has.
void WalkBinaryPly(std::ifstream& file, const PlyLayout& layout, const std::string& path)
{
  const PlyLayout::Property* faceIndices = layout.FaceIndices();
  const unsigned long long points = layout.VertexCount();
  const InputError truncated("cannot read '" + path + "': truncated or corrupt binary PLY");
  for (const PlyLayout::Element& element : layout.elements)
  {
    // Elements without lists are passed over whole (CheckReadable leaves none without
    // properties but empty ones, which the loop below passes over at once).
    const unsigned long long fixed = FixedBytes(element);
    if (fixed > 0)
    {
      if (!Skip(file, element.count * fixed))
      {
        throw truncated;
      }
      continue;
    }
    for (unsigned long long e = 0; e < element.count; ++e)
    {
      for (const PlyLayout::Property& property : element.properties)
      {
        if (property.itemBytes == 0)
        {
          if (!Skip(file, static_cast<unsigned long long>(property.bytes)))
          {
            throw truncated;
          }
          continue;
        }
        const unsigned long long count = ReadPlyCount(file, property.bytes, layout.bigEndian);
        if (count == ~0ull || count > (1ull << 32))
        {
          throw truncated;
        }
        if (&property != faceIndices)
        {
          if (!Skip(file, count * static_cast<unsigned long long>(property.itemBytes)))
          {
            throw truncated;
          }
        }
        else if (!IndicesInRange(file, property, count, layout.bigEndian, points))
        {
          throw InputError("cannot read '" + path + "': face " + std::to_string(e) +
            " names a vertex the file does not have, or the file ends");
        }
      }
    }
  }
}

// Whether `word` is a point index, 0 to points - 1.
bool NamesVertex(const std::string& word, unsigned long long points)
{
  char* end = nullptr;
  errno = 0;
  const long long value = std::strtoll(word.c_str(), &end, 10);
  return *end == '\0' && errno == 0 && value >= 0 &&
    static_cast<unsigned long long>(value) < points;
}

// An ASCII body holds each element on a line of its own: a value for each scalar property, and
// for each list its count and then that many values. VTK's reader asserts where a line holds
// fewer, and allocates whatever count a list claims.
void WalkAsciiPly(std::ifstream& file, const PlyLayout& layout, const std::string& path)
{
  const auto corrupt =
    [&](const PlyLayout::Element& element, unsigned long long item, const std::string& why)
  {
    return InputError("cannot read '" + path + "': corrupt ASCII PLY (" + element.name + " " +
      std::to_string(item) + " of " + std::to_string(element.count) + ": " + why + ")");
  };
  const PlyLayout::Property* faceIndices = layout.FaceIndices();
  const unsigned long long points = layout.VertexCount();
  std::string line;
  for (const PlyLayout::Element& element : layout.elements)
  {
    for (unsigned long long item = 0; item < element.count; ++item)
    {
      if (!std::getline(file, line))
      {
        throw corrupt(element, item, "the file ends");
      }
      if (file.eof())
      {
        // VTK's reader aborts on a last line without its line end.
        throw corrupt(element, item, "the last line has no line end");
      }
      if (line.size() > LongestLine)
      {
        throw corrupt(element, item, "a line longer than 4000 characters");
      }
      std::istringstream words(line);
      std::string word;
      for (const PlyLayout::Property& property : element.properties)
      {
        if (!(words >> word))
        {
          throw corrupt(element, item, "fewer values than properties");
        }
        if (property.itemBytes == 0)
        {
          continue;
        }
        // VTK converts the count from its text as a number: "3.0" is 3.
        char* end = nullptr;
        const double number = std::strtod(word.c_str(), &end);
        if (*end != '\0' || !(number >= 0.0) || number != std::floor(number) ||
          number > static_cast<double>(line.size()))
        {
          throw corrupt(element, item, "a list count of '" + Printable(word) + "'");
        }
        const auto count = static_cast<unsigned long long>(number);
        for (unsigned long long k = 0; k < count; ++k)
        {
          if (!(words >> word))
          {
            throw corrupt(element, item, "a list shorter than its count");
          }
          if (&property == faceIndices && !NamesVertex(word, points))
          {
            throw corrupt(element, item, "no vertex " + Printable(word));
          }
        }
      }
    }
  }
}
} // namespace

void CheckPlyFile(const std::string& path)
{
  std::ifstream file(path, std::ios::binary);
  const PlyLayout layout = ReadPlyHeader(file, path);
  if (layout.binary)
  {
    WalkBinaryPly(file, layout, path);
  }
  else
  {
    WalkAsciiPly(file, layout, path);
  }
}

} // namespace tableshade::mesh
