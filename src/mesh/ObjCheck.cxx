// SPDX-License-Identifier: BSD-3-Clause
#include "ObjCheck.h"

#include "InputError.h"

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace tableshade::mesh
{
namespace
{
// How many vertices, texture coordinates and normals the file defines.
struct ObjCounts
{
  long long vertices = 0;
  long long textureCoordinates = 0;
  long long normals = 0;
};

void Count(const std::string& keyword, ObjCounts& counts)
{
  counts.vertices += keyword == "v" ? 1 : 0;
  counts.textureCoordinates += keyword == "vt" ? 1 : 0;
  counts.normals += keyword == "vn" ? 1 : 0;
}

// vtkOBJReader's longest line.
constexpr std::size_t LongestLine = 262144;

// The next line of an OBJ file into `line`; false at the end. Refuses what no OBJ line can be,
// before it is held whole: longer than vtkOBJReader reads, or with a NUL byte (binary data, as
// of a binary file named .obj; a sparse file's zeros).
bool NextLine(std::streambuf& file, std::string& line, long long number, const std::string& path)
{
  line.clear();
  int c = file.sbumpc();
  if (c == std::char_traits<char>::eof())
  {
    return false;
  }
  for (; c != std::char_traits<char>::eof() && c != '\n'; c = file.sbumpc())
  {
    if (c == '\0' || line.size() == LongestLine)
    {
      throw InputError("cannot read '" + path + "': not an OBJ file (line " +
        std::to_string(number) +
        (c == '\0' ? " holds binary data)" : " is longer than 262144 bytes)"));
    }
    line.push_back(static_cast<char>(c));
  }
  return true;
}

ObjCounts CountDefinitions(std::ifstream& file, const std::string& path)
{
  ObjCounts counts;
  std::string line;
  for (long long number = 1; NextLine(*file.rdbuf(), line, number, path); ++number)
  {
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    Count(keyword, counts);
  }
  return counts;
}

// Whether `index` names an item: 1..total, or -defined..-1 counted back from the last one
// defined before its line (vtkOBJReader resolves them so: one reaching further crashed it). An
// empty reference ("1//3" has no texture coordinate) names none and is fine.
bool Names(const std::string& index, long long total, long long defined)
{
  if (index.empty())
  {
    return true;
  }
  char* end = nullptr;
  errno = 0;
  const long long value = std::strtoll(index.c_str(), &end, 10);
  return *end == '\0' && errno == 0 && value != 0 && value >= -defined && value <= total;
}

// What is wrong with the vertex references of a face, line or point ("v", "v/vt", "v//vn",
// "v/vt/vn"), or nothing: each must name what the file has, all in the same form (vtkOBJReader
// crashed on "f 1/ 2//1 3//1", a face with normals for some of its vertices).
std::string ReferenceProblem(
  std::istringstream& words, const ObjCounts& counts, const ObjCounts& defined)
{
  int firstForm = -1;
  for (std::string reference; words >> reference;)
  {
    if (reference[0] == '#')
    {
      break; // a comment to the line's end
    }
    const std::size_t first = reference.find('/');
    const std::size_t second = first == std::string::npos ? first : reference.find('/', first + 1);
    const std::string vertex = reference.substr(0, first);
    const std::string texture =
      first == std::string::npos ? std::string() : reference.substr(first + 1, second - first - 1);
    const std::string normal =
      second == std::string::npos ? std::string() : reference.substr(second + 1);
    const int form = (texture.empty() ? 0 : 1) + (normal.empty() ? 0 : 2);
    firstForm = firstForm < 0 ? form : firstForm;
    if (form != firstForm)
    {
      return "mixes the forms v, v/vt, v//vn and v/vt/vn";
    }
    if (vertex.empty() || !Names(vertex, counts.vertices, defined.vertices) ||
      !Names(texture, counts.textureCoordinates, defined.textureCoordinates) ||
      !Names(normal, counts.normals, defined.normals))
    {
      return "names a vertex, texture coordinate or normal the file does not have";
    }
  }
  return {};
}
} // namespace

void CheckObjFile(const std::string& path)
{
  std::ifstream file(path, std::ios::binary);
  const ObjCounts counts = CountDefinitions(file, path);
  file.clear();
  file.seekg(0);
  ObjCounts defined;
  std::string line;
  for (long long number = 1; NextLine(*file.rdbuf(), line, number, path); ++number)
  {
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    Count(keyword, defined);
    if (keyword != "f" && keyword != "l" && keyword != "p")
    {
      continue;
    }
    const std::string problem = ReferenceProblem(words, counts, defined);
    if (!problem.empty())
    {
      throw InputError("cannot read '" + path + "': corrupt OBJ (line " + std::to_string(number) +
        " " + problem + ")");
    }
  }
}

} // namespace tableshade::mesh
