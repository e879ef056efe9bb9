// SPDX-License-Identifier: BSD-3-Clause
#ifndef TABLESHADE_CLI_PNG_CHECK_H
#define TABLESHADE_CLI_PNG_CHECK_H

#include <string>

namespace tableshade::cli
{

/// The most pixels an image the command reads may have: 16384 x 16384.
constexpr long long MaximumPngPixels = 16384LL * 16384LL;

/// Refuses, with one UsageError line, a PNG file that VTK's reader (libpng underneath) would
/// crash or abort on: a wrong signature; a first chunk that is no 13-byte IHDR; a chunk that
/// runs past the end of the file or whose CRC is wrong; anything but 8-bit RGB or RGBA; more
/// than MaximumPngPixels; no image data, or data that does not inflate to exactly the rows
/// the header declares, each with a valid filter; no IEND. Reads the file once, in bounded
/// memory, so a huge or sparse file is refused as fast as it is read.
void CheckPngFile(const std::string& path);

} // namespace tableshade::cli

#endif
