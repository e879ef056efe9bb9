// SPDX-License-Identifier: BSD-3-Clause
#include "Arguments.h"

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <vector>

namespace tableshade::cli
{
namespace
{
bool ToNumber(const std::string& text, double& value)
{
  if (text.empty())
  {
    return false;
  }
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return end != nullptr && *end == '\0' && std::isfinite(value);
}

std::vector<std::string> Split(const std::string& text, char separator)
{
  std::vector<std::string> parts;
  std::stringstream stream(text);
  std::string part;
  while (std::getline(stream, part, separator))
  {
    parts.push_back(part);
  }
  if (!text.empty() && text.back() == separator)
  {
    parts.emplace_back();
  }
  return parts;
}

std::string Range(double low, double high)
{
  std::ostringstream out;
  out << low << ".." << high;
  return out.str();
}
} // namespace

std::string ArgumentCursor::Value(const std::string& option)
{
  if (this->Done())
  {
    throw UsageError("option " + option + " needs a value");
  }
  return this->Next();
}

double ParseNumber(const std::string& option, const std::string& text, double low, double high)
{
  double value = 0.0;
  if (!ToNumber(text, value) || value < low || value > high)
  {
    throw UsageError("bad " + option + " '" + text + "': expected a number in " + Range(low, high));
  }
  return value;
}

int ParseInteger(const std::string& option, const std::string& text, int low, int high)
{
  const double value = ParseNumber(option, text, low, high);
  if (value != std::floor(value))
  {
    throw UsageError("bad " + option + " '" + text + "': expected a whole number");
  }
  return static_cast<int>(value);
}

std::array<double, 3> ParseTriple(
  const std::string& option, const std::string& text, double low, double high)
{
  const std::vector<std::string> parts = Split(text, ',');
  std::array<double, 3> values{};
  bool ok = parts.size() == 3;
  for (std::size_t i = 0; ok && i < 3; ++i)
  {
    ok = ToNumber(parts[i], values[i]) && values[i] >= low && values[i] <= high;
  }
  if (!ok)
  {
    throw UsageError(
      "bad " + option + " '" + text + "': expected R,G,B each in " + Range(low, high));
  }
  return values;
}

std::array<double, 2> ParsePair(const std::string& option, const std::string& text)
{
  const std::vector<std::string> parts = Split(text, ',');
  std::array<double, 2> values{};
  if (parts.size() != 2 || !ToNumber(parts[0], values[0]) || !ToNumber(parts[1], values[1]) ||
    !(values[0] < values[1]))
  {
    throw UsageError("bad " + option + " '" + text + "': expected LO,HI with LO < HI");
  }
  return values;
}

std::array<int, 2> ParseSize(const std::string& option, const std::string& text)
{
  std::vector<std::string> parts = Split(text, 'x');
  if (parts.size() != 2)
  {
    parts = Split(text, 'X');
  }
  double width = 0.0;
  double height = 0.0;
  if (parts.size() != 2 || !ToNumber(parts[0], width) || !ToNumber(parts[1], height) || width < 1 ||
    height < 1 || width > 16384 || height > 16384 || width != std::floor(width) ||
    height != std::floor(height))
  {
    throw UsageError("bad " + option + " '" + text + "': expected WxH, each 1..16384");
  }
  return { static_cast<int>(width), static_cast<int>(height) };
}

} // namespace tableshade::cli
