// SPDX-License-Identifier: BSD-3-Clause
#ifndef TABLESHADE_CLI_PNG_CHECK_H
#define TABLESHADE_CLI_PNG_CHECK_H

#include <cstddef>
#include <string>

namespace tableshade::cli
{

/// The most pixels an image the command reads may have: 16384 x 16384.
constexpr long long MaximumPngPixels = 16384LL * 16384LL;

/// The largest PNG file the command reads: it holds the file in memory to check and decode
/// the very same bytes.
constexpr std::size_t MaximumPngBytes = std::size_t(1) << 30;

/// Refuses, with one UsageError line naming `path`, PNG bytes that VTK's reader (libpng
/// underneath) would crash or abort on: a wrong signature; a first chunk that is no 13-byte
/// IHDR, or a second one; a chunk that runs past the end, whose type is not four letters or
/// whose CRC is wrong; an unknown critical chunk; image data in pieces with other chunks
/// between them; anything but 8-bit RGB or RGBA or a palette (before the data); more than
/// MaximumPngPixels; no image data, or data that does not inflate to exactly the rows the
/// header declares, each with a valid filter; no IEND. Inflates in bounded memory.
void CheckPngBytes(const std::string& path, const unsigned char* bytes, std::size_t size);

} // namespace tableshade::cli

#endif
