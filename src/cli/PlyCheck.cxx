// SPDX-License-Identifier: BSD-3-Clause
#include "PlyCheck.h"

#include "Arguments.h"

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

namespace tableshade::cli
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

// What a PLY header declares: its elements, each with its count and its properties' sizes.
struct PlyLayout
{
  struct Property
  {
    int bytes;     // fixed size, or the list's count size
    int itemBytes; // list items; 0 for a scalar
  };
  struct Element
  {
    std::string name;
    unsigned long long count;
    std::vector<Property> properties;
  };
  std::vector<Element> elements;
  bool binary = false;
  bool bigEndian = false;
};

// Reads the header of the PLY file `file` (opened on `path`), leaving `file` at its body.
PlyLayout ReadPlyHeader(std::ifstream& file, const std::string& path)
{
  std::string line;
  std::getline(file, line);
  if (line.rfind("ply", 0) != 0)
  {
    throw UsageError("cannot read '" + path + "': not a PLY file (no 'ply' header)");
  }
  PlyLayout layout;
  while (std::getline(file, line))
  {
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "format")
    {
      std::string format;
      words >> format;
      layout.binary = format != "ascii";
      layout.bigEndian = format == "binary_big_endian";
    }
    else if (keyword == "element")
    {
      PlyLayout::Element element{ {}, 0, {} };
      words >> element.name >> element.count;
      layout.elements.push_back(element);
    }
    else if (keyword == "property" && !layout.elements.empty())
    {
      std::string type;
      words >> type;
      auto& properties = layout.elements.back().properties;
      if (type == "list")
      {
        std::string countType;
        std::string itemType;
        words >> countType >> itemType;
        properties.push_back({ PlyScalarBytes(countType), PlyScalarBytes(itemType) });
      }
      else
      {
        properties.push_back({ PlyScalarBytes(type), 0 });
      }
      if (properties.back().bytes == 0)
      {
        throw UsageError("cannot read '" + path + "': unknown PLY property type in '" + line + "'");
      }
    }
    else if (keyword == "end_header")
    {
      break;
    }
  }
  if (!file)
  {
    throw UsageError("cannot read '" + path + "': the PLY header has no end_header");
  }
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

// Every element and list of a binary body must fit in the file.
void WalkBinaryPly(std::ifstream& file, const PlyLayout& layout, const std::string& path)
{
  // A seek past the end succeeds: positions are checked against the size.
  const std::streampos body = file.tellg();
  file.seekg(0, std::ios::end);
  const std::streampos size = file.tellg();
  file.seekg(body);
  for (const PlyLayout::Element& element : layout.elements)
  {
    for (unsigned long long e = 0; e < element.count; ++e)
    {
      for (const PlyLayout::Property& property : element.properties)
      {
        std::streamoff skip = property.bytes;
        if (property.itemBytes > 0)
        {
          const unsigned long long count = ReadPlyCount(file, property.bytes, layout.bigEndian);
          if (count == ~0ull || count > (1ull << 32))
          {
            throw UsageError("cannot read '" + path + "': truncated or corrupt binary PLY");
          }
          skip = static_cast<std::streamoff>(
            count * static_cast<unsigned long long>(property.itemBytes));
        }
        if (skip > 0 && (!file.seekg(skip, std::ios::cur) || file.tellg() > size))
        {
          throw UsageError("cannot read '" + path + "': truncated or corrupt binary PLY");
        }
        if (file.peek() == std::char_traits<char>::eof() &&
            !(e + 1 == element.count && &property == &element.properties.back() &&
              &element == &layout.elements.back()))
        {
          throw UsageError("cannot read '" + path + "': truncated binary PLY");
        }
      }
    }
    file.clear();
  }
}

// An ASCII body holds each element on a line of its own: a value for each scalar property, and
// for each list its count and then that many values. VTK's reader asserts where a line holds
// fewer, and allocates whatever count a list claims.
void WalkAsciiPly(std::ifstream& file, const PlyLayout& layout, const std::string& path)
{
  const auto corrupt =
    [&](const PlyLayout::Element& element, unsigned long long item, const std::string& why)
  {
    return UsageError("cannot read '" + path + "': corrupt ASCII PLY (" + element.name + " " +
                      std::to_string(item) + " of " + std::to_string(element.count) + ": " + why +
                      ")");
  };
  std::string line;
  for (const PlyLayout::Element& element : layout.elements)
  {
    for (unsigned long long item = 0; item < element.count; ++item)
    {
      if (!std::getline(file, line))
      {
        throw corrupt(element, item, "the file ends");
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
        char* end = nullptr;
        errno = 0;
        const unsigned long long count = std::strtoull(word.c_str(), &end, 10);
        if (word[0] == '-' || *end != '\0' || errno != 0 || count > line.size())
        {
          throw corrupt(element, item, "a list count of '" + word + "'");
        }
        for (unsigned long long k = 0; k < count; ++k)
        {
          if (!(words >> word))
          {
            throw corrupt(element, item, "a list shorter than its count");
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

} // namespace tableshade::cli
