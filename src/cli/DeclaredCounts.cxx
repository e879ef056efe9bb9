// SPDX-License-Identifier: BSD-3-Clause
#include "DeclaredCounts.h"

#include "Arguments.h"

#include <cstdint>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

namespace tableshade::cli
{
namespace
{
constexpr double CompressionLimit = 1100.0;

void Refuse(const std::string& path, const std::string& what, double count, double size, bool xml)
{
  throw UsageError("cannot read '" + path + "': its header declares " + what + " " +
                   std::to_string(static_cast<unsigned long long>(count)) +
                   ", more than a file of " +
                   std::to_string(static_cast<unsigned long long>(size)) + " bytes can hold" +
                   (xml ? " compressed" : ""));
}

// The keywords of a legacy file after which come counts of points, cells or values.
bool CountsFollow(const std::string& keyword)
{
  static const char* const keywords[] = { "POINTS",
    "VERTICES",
    "LINES",
    "POLYGONS",
    "TRIANGLE_STRIPS",
    "CELLS",
    "CELL_TYPES",
    "POINT_DATA",
    "CELL_DATA",
    "X_COORDINATES",
    "Y_COORDINATES",
    "Z_COORDINATES" };
  for (const char* candidate : keywords)
  {
    if (keyword == candidate)
    {
      return true;
    }
  }
  return false;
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
  const bool binary = line.rfind("BINARY", 0) == 0;
  while (std::getline(file, line))
  {
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (!CountsFollow(keyword))
    {
      continue;
    }
    double counts[2] = { 0.0, 0.0 };
    int found = 0;
    for (double count = 0.0; found < 2 && words >> count; ++found)
    {
      if (count > size)
      {
        Refuse(path, keyword, count, size, false);
      }
      counts[found] = count;
    }
    if (cellBlocks && CellBlock(keyword) && found == 2 &&
        !CellsFit(file, binary, counts[0], counts[1]))
    {
      throw UsageError(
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
  const std::size_t open = text.find("<" + name);
  if (open == std::string::npos)
  {
    return false;
  }
  const std::size_t close = text.find("</" + name, open);
  return text.find("<DataArray", open) < close;
}

void CheckXml(std::ifstream& file, const std::string& path, double size)
{
  // The declarations: everything before raw appended data.
  std::string text;
  std::string line;
  while (std::getline(file, line) && line.find("<AppendedData") == std::string::npos)
  {
    text += line;
    text += '\n';
  }
  const double limit = CompressionLimit * size;
  static const std::regex count(R"re((NumberOf\w+)\s*=\s*"\s*([0-9]+)\s*")re");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), count);
       it != std::sregex_iterator();
       ++it)
  {
    const double value = std::stod((*it)[2].str());
    if (value > limit)
    {
      Refuse(path, (*it)[1].str(), value, size, true);
    }
  }
  // A structured piece's arrays hold a value for each point (or cell) of its extent.
  if (!HoldsArrays(text, "PointData") && !HoldsArrays(text, "CellData"))
  {
    return;
  }
  static const std::regex extent(R"re(\b(Whole)?Extent\s*=\s*"([^"]*)")re");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), extent);
       it != std::sregex_iterator();
       ++it)
  {
    const double points = ExtentPoints((*it)[2].str());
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

} // namespace tableshade::cli
