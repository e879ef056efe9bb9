// SPDX-License-Identifier: BSD-3-Clause
#include "InputFile.h"

#include "InputError.h"

#include <cerrno>
#include <cstring>
#include <sys/stat.h>
#include <unistd.h>

namespace tableshade::mesh
{
namespace
{
long long Nanoseconds(const struct timespec& time)
{
  return static_cast<long long>(time.tv_sec) * 1000000000LL + time.tv_nsec;
}
FileIdentity IdentityOf(const struct stat& info)
{
  FileIdentity identity;
  identity.device = info.st_dev;
  identity.inode = info.st_ino;
  identity.size = info.st_size;
  identity.modifiedNanoseconds = Nanoseconds(info.st_mtim);
  identity.changedNanoseconds = Nanoseconds(info.st_ctim);
  return identity;
}
} // namespace

bool FileIdentity::operator==(const FileIdentity& other) const
{
  return this->device == other.device && this->inode == other.inode && this->size == other.size &&
    this->modifiedNanoseconds == other.modifiedNanoseconds &&
    this->changedNanoseconds == other.changedNanoseconds;
}

FileIdentity CheckReadableFile(const std::string& path)
{
  struct stat info
  {
  };
  if (stat(path.c_str(), &info) != 0)
  {
    const int error = errno;
    throw InputError("cannot read '" + path + "': " +
      (error == ELOOP       ? std::string("a loop of symbolic links")
          : error == ENOENT ? std::string("no such file")
          : error == EACCES ? std::string("permission denied")
                            : std::string(std::strerror(error))));
  }
  if (S_ISDIR(info.st_mode))
  {
    throw InputError("cannot read '" + path + "': it is a directory");
  }
  if (!S_ISREG(info.st_mode))
  {
    throw InputError("cannot read '" + path + "': it is not a regular file (" +
      NonRegularKind(info.st_mode) + ")");
  }
  if (access(path.c_str(), R_OK) != 0)
  {
    throw InputError("cannot read '" + path + "': permission denied");
  }
  if (info.st_size == 0)
  {
    throw InputError("cannot read '" + path + "': the file is empty");
  }
  return IdentityOf(info);
}

const char* NonRegularKind(mode_t mode)
{
  return S_ISDIR(mode) ? "a directory"
    : S_ISFIFO(mode)   ? "a pipe"
    : S_ISSOCK(mode)   ? "a socket"
                       : "a device";
}

FileIdentity CurrentIdentity(const std::string& path)
{
  struct stat info
  {
  };
  return stat(path.c_str(), &info) == 0 ? IdentityOf(info) : FileIdentity{};
}

} // namespace tableshade::mesh
