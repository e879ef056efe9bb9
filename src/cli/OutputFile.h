// SPDX-License-Identifier: BSD-3-Clause
#ifndef TABLESHADE_CLI_OUTPUT_FILE_H
#define TABLESHADE_CLI_OUTPUT_FILE_H

#include <cstddef>
#include <string>

namespace tableshade::cli
{

/// The file an output path writes: the path itself, or what its symbolic links name. Throws a
/// one-line UsageError for what a write must not replace: a directory, a device, a pipe or a
/// socket (they are never unlinked), a loop of links.
std::string OutputTarget(const std::string& path);

/// Throws a one-line UsageError when writing `output` would replace the file `input` (the same
/// file through any links), before anything is read.
void RefuseOutputOverInput(const std::string& output, const std::string& input);

/// Throws a one-line UsageError when outputs `a` and `b` would write the same file (through
/// links too): the second would silently replace the first.
void RefuseSameOutputs(const std::string& a, const std::string& b);

/// Writes `size` bytes to a new file beside `target` and renames it over `target`, so that a
/// failed write (a full disk, a file size limit) leaves what `target` held as it was, and
/// removes only the file it made. Throws a one-line UsageError "cannot write 'shown': reason".
void WriteFileAtomically(
  const std::string& target, const std::string& shown, const void* data, std::size_t size);

} // namespace tableshade::cli

#endif
