// SPDX-License-Identifier: BSD-3-Clause
#include "DeclaredCounts.h"

#include "Arguments.h"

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

void CheckLegacy(std::ifstream& file, const std::string& path, double size)
{
  std::string line;
  while (std::getline(file, line))
  {
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (!CountsFollow(keyword))
    {
      continue;
    }
    double count = 0.0;
    while (words >> count)
    {
      if (count > size)
      {
        Refuse(path, keyword, count, size, false);
      }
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
