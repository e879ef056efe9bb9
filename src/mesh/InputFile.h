// SPDX-License-Identifier: BSD-3-Clause
#ifndef TABLESHADE_MESH_INPUT_FILE_H
#define TABLESHADE_MESH_INPUT_FILE_H

#include <string>
#include <sys/types.h>

namespace tableshade::mesh
{

/// What a readable input file is, from stat: for telling whether it changed while it was read.
struct FileIdentity
{
  dev_t device = 0;
  ino_t inode = 0;
  off_t size = 0;
  long long modifiedNanoseconds = 0;
  long long changedNanoseconds = 0;

  bool operator==(const FileIdentity& other) const;
  bool operator!=(const FileIdentity& other) const { return !(*this == other); }
};

/// What a file that is not a regular one is, for messages: "a directory", "a pipe", "a socket"
/// or "a device".
const char* NonRegularKind(mode_t mode);

/// What `path` is now: its identity, or an empty one where it is gone.
FileIdentity CurrentIdentity(const std::string& path);

/// Throws InputError with one line unless `path` names a non-empty regular file this process may
/// read: no such file, a loop of symbolic links, a directory, a pipe, a socket or a device
/// (readers would block on a pipe, and they seek), permission denied, empty. Returns what the
/// file is now.
FileIdentity CheckReadableFile(const std::string& path);

} // namespace tableshade::mesh

#endif
