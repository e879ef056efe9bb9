// SPDX-License-Identifier: BSD-3-Clause
#include "PrintableText.h"

#include <cstdint>
#include <cstdio>

namespace tableshade::mesh
{
namespace
{
// The length of the well-formed UTF-8 sequence of two bytes or more at `at`, or 0.
std::size_t Utf8Length(const std::string& text, std::size_t at)
{
  const auto byte = [&text](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  const unsigned char lead = byte(at);
  const std::size_t length = lead >= 0xF0 && lead <= 0xF4 ? 4
    : lead >= 0xE0                                        ? 3
    : lead >= 0xC2 && lead <= 0xDF                        ? 2
                                                          : 0;
  if (length == 0 || at + length > text.size())
  {
    return 0;
  }
  for (std::size_t i = 1; i < length; ++i)
  {
    if ((byte(at + i) & 0xC0) != 0x80)
    {
      return 0;
    }
  }
  return length;
}
std::uint32_t CodePoint(const std::string& text, std::size_t at, std::size_t length)
{
  const auto byte = [&text](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  std::uint32_t code = byte(at) & (0x7F >> length);
  for (std::size_t i = 1; i < length; ++i)
  {
    code = code << 6 | (byte(at + i) & 0x3F);
  }
  return code;
}

// Characters that break a line or steer a terminal though well-formed: C1 controls (NEL and
// CSI among them), the line and paragraph separators, and the bidirectional overrides.
bool Unsafe(std::uint32_t code)
{
  return (code >= 0x80 && code <= 0x9F) || code == 0x2028 || code == 0x2029 ||
    (code >= 0x202A && code <= 0x202E) || (code >= 0x2066 && code <= 0x2069);
}
} // namespace

std::string PrintableLine(const std::string& text, std::size_t limit)
{
  std::string line;
  std::size_t at = 0;
  for (; at < text.size() && line.size() < limit; ++at)
  {
    const unsigned char c = static_cast<unsigned char>(text[at]);
    if (c >= 0x20 && c < 0x7F)
    {
      line += static_cast<char>(c);
      continue;
    }
    const std::size_t length = c >= 0x80 ? Utf8Length(text, at) : 0;
    if (length > 0 && !Unsafe(CodePoint(text, at, length)))
    {
      line.append(text, at, length);
      at += length - 1;
      continue;
    }
    char escaped[5];
    std::snprintf(escaped, sizeof(escaped), "\\x%02X", c);
    line += escaped;
  }
  if (at < text.size())
  {
    line += "... (" + std::to_string(text.size()) + " bytes in all)";
  }
  return line;
}

} // namespace tableshade::mesh
