// SPDX-License-Identifier: BSD-3-Clause
#include "ReportCommand.h"

#include "Arguments.h"
#include "OutputFile.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

namespace tableshade::cli
{
namespace
{
// The largest picture a report inlines.
constexpr std::uintmax_t LargestPicture = 64u << 20;

// One test's .result file: "key value" lines.
using Result = std::map<std::string, std::string>;

Result ReadResult(const std::filesystem::path& path)
{
  Result result;
  std::ifstream file(path);
  for (std::string line; std::getline(file, line);)
  {
    const std::size_t space = line.find(' ');
    if (space != std::string::npos)
    {
      result[line.substr(0, space)] = line.substr(space + 1);
    }
  }
  return result;
}

std::string Escaped(const std::string& text)
{
  std::string html;
  for (const char c : text)
  {
    switch (c)
    {
      case '<':
        html += "&lt;";
        break;
      case '>':
        html += "&gt;";
        break;
      case '&':
        html += "&amp;";
        break;
      case '"':
        html += "&quot;";
        break;
      default:
        html += c;
    }
  }
  return html;
}

std::string Base64(const std::string& bytes)
{
  static const char* const Digits =
    "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string text;
  text.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3)
  {
    const std::size_t left = std::min<std::size_t>(3, bytes.size() - i);
    unsigned int word = 0;
    for (std::size_t k = 0; k < 3; ++k)
    {
      word = word << 8 | (k < left ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    }
    for (std::size_t k = 0; k < 4; ++k)
    {
      text += k <= left ? Digits[(word >> (18 - 6 * k)) & 63u] : '=';
    }
  }
  return text;
}

// A PNG inlined as an <img>, or why it is not there.
std::string Picture(const std::string& path, const std::string& caption)
{
  std::error_code error;
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  std::string bytes;
  if (!error && size <= LargestPicture && std::filesystem::is_regular_file(path, error))
  {
    std::ifstream file(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
  }
  std::string html = "<figure>";
  if (bytes.size() > 8 && bytes.compare(1, 3, "PNG") == 0)
  {
    html +=
      "<img alt=\"" + Escaped(caption) + "\" src=\"data:image/png;base64," + Base64(bytes) + "\">";
  }
  else
  {
    html += "<div class=\"missing\">no picture: " + Escaped(path) + "</div>";
  }
  return html + "<figcaption>" + Escaped(caption) + "</figcaption></figure>\n";
}

const char* const Style = R"(<style>
body { font-family: sans-serif; background: #1b1d22; color: #ddd; margin: 1.5em; }
h1 { font-size: 1.4em; } h2 { font-size: 1.1em; margin: 0.2em 0; }
section { border: 1px solid #444; border-radius: 6px; padding: 0.8em; margin: 1em 0; }
section.fail { border-color: #d55; } .status { font-weight: bold; }
.fail .status { color: #f77; } .pass .status { color: #7d7; }
figure { display: inline-block; margin: 0.4em; vertical-align: top; }
img { max-width: 480px; image-rendering: pixelated; display: block; }
figcaption { font-size: 0.8em; color: #aaa; max-width: 320px; overflow-wrap: anywhere; }
.missing { color: #f77; width: 240px; }
code { color: #cde; }
</style>)";
} // namespace

int RunReport(int argc, char** argv, int first)
{
  std::string directory;
  std::string output;
  ArgumentCursor cursor(argc, argv, first);
  while (!cursor.Done())
  {
    const std::string argument = cursor.Next();
    if (argument == "-o" || argument == "--output")
    {
      output = cursor.Value(argument);
    }
    else if (!argument.empty() && argument[0] == '-')
    {
      throw UsageError("unknown option '" + argument + "' (see tableshade --help)");
    }
    else if (directory.empty())
    {
      directory = argument;
    }
    else
    {
      throw UsageError("report takes one directory");
    }
  }
  if (directory.empty() || output.empty())
  {
    throw UsageError("report takes a directory and -o: tableshade report DIR -o report.html");
  }
  std::error_code error;
  if (!std::filesystem::is_directory(directory, error))
  {
    throw UsageError("cannot read '" + directory + "': not a directory");
  }
  OutputTarget(output);
  std::vector<Result> results;
  const auto options = std::filesystem::directory_options::skip_permission_denied;
  for (auto it = std::filesystem::recursive_directory_iterator(directory, options, error);
       !error && it != std::filesystem::recursive_directory_iterator(); it.increment(error))
  {
    if (it->path().extension() == ".result" && it->is_regular_file(error))
    {
      results.push_back(ReadResult(it->path()));
    }
  }
  if (error)
  {
    throw UsageError("cannot read '" + directory + "': " + error.message());
  }
  // Failures first, then by name.
  std::sort(results.begin(), results.end(),
    [](Result& a, Result& b)
    {
      return std::make_pair(a["status"] != "fail", a["name"]) <
        std::make_pair(b["status"] != "fail", b["name"]);
    });
  const auto failed =
    std::count_if(results.begin(), results.end(), [](Result& r) { return r["status"] == "fail"; });
  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>TableShade image tests"
       << "</title>\n"
       << Style << "</head><body>\n<h1>Image tests: " << failed << " of " << results.size()
       << " failed</h1>\n";
  for (Result& result : results)
  {
    const bool pass = result["status"] == "pass";
    html << "<section class=\"" << (pass ? "pass" : "fail") << "\"><h2>" << Escaped(result["name"])
         << " <span class=\"status\">" << (pass ? "passed" : "FAILED") << "</span></h2>\n<p><code>"
         << Escaped(result["figures"]) << "</code> (limits <code>" << Escaped(result["limits"])
         << "</code>)</p>\n"
         << Picture(result["image"], "rendered: " + result["image"])
         << Picture(result["baseline"], "baseline: " + result["baseline"])
         << Picture(result["heatmap"], "difference") << "</section>\n";
  }
  html << "</body></html>\n";
  const std::string page = html.str();
  WriteFileAtomically(OutputTarget(output), output, page.data(), page.size());
  std::printf("%s: %lld of %zu tests failed\n", output.c_str(), static_cast<long long>(failed),
    results.size());
  return 0;
}

} // namespace tableshade::cli
