// SPDX-License-Identifier: BSD-3-Clause
#include "OutputFile.h"

#include "Arguments.h"
#include "DescriptorIo.h"
#include "InputFile.h"

#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

namespace tableshade::cli
{
using mesh::NonRegularKind;
using mesh::WriteAll;

namespace
{
std::string Directory(const std::string& path)
{
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
}

std::string Base(const std::string& path)
{
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// The target of a symbolic link, relative links taken from the link's directory.
std::string LinkTarget(const std::string& link)
{
  std::vector<char> buffer(PATH_MAX + 1);
  const ssize_t length = readlink(link.c_str(), buffer.data(), PATH_MAX);
  if (length < 0)
  {
    throw UsageError("cannot write '" + link + "': " + std::strerror(errno));
  }
  const std::string target(buffer.data(), static_cast<std::size_t>(length));
  return target[0] == '/' ? target : Directory(link) + "/" + target;
}

} // namespace

std::string OutputTarget(const std::string& path)
{
  std::string target = path;
  // Links are followed by hand: the rename at the end must replace the file, not the link.
  for (int hops = 0;; ++hops)
  {
    struct stat info
    {
    };
    if (lstat(target.c_str(), &info) != 0)
    {
      return target; // a new file (a missing directory fails at the write)
    }
    if (S_ISLNK(info.st_mode))
    {
      if (hops == 40)
      {
        throw UsageError("cannot write '" + path + "': a loop of symbolic links");
      }
      target = LinkTarget(target);
      continue;
    }
    if (S_ISDIR(info.st_mode))
    {
      throw UsageError("cannot write '" + path + "': it is a directory");
    }
    if (!S_ISREG(info.st_mode))
    {
      throw UsageError("cannot write '" + path + "': it is not a regular file (" +
        NonRegularKind(info.st_mode) + "), and the command does not replace one");
    }
    return target;
  }
}

void RefuseOutputOverInput(const std::string& output, const std::string& input)
{
  struct stat out
  {
  };
  struct stat in
  {
  };
  if (stat(output.c_str(), &out) == 0 && stat(input.c_str(), &in) == 0 && out.st_dev == in.st_dev &&
    out.st_ino == in.st_ino)
  {
    throw UsageError(
      "the output '" + output + "' is the input '" + input + "': choose another output");
  }
}

void RefuseSameOutputs(const std::string& a, const std::string& b)
{
  // Where each would be written: its target's directory resolved, and its name.
  const auto place = [](const std::string& path)
  {
    const std::string target = OutputTarget(path);
    std::vector<char> buffer(PATH_MAX + 1);
    const char* directory = realpath(Directory(target).c_str(), buffer.data());
    return (directory != nullptr ? std::string(directory) : Directory(target)) + "/" + Base(target);
  };
  if (place(a) == place(b))
  {
    throw UsageError("the outputs '" + a + "' and '" + b + "' are the same file: choose two");
  }
}

void WriteFileAtomically(
  const std::string& target, const std::string& shown, const void* data, std::size_t size)
{
  std::string temporary = Directory(target) + "/." + Base(target) + ".tableshade-XXXXXX";
  const int fd = mkstemp(&temporary[0]);
  if (fd < 0)
  {
    throw UsageError("cannot write '" + shown + "': " + std::strerror(errno));
  }
  // The mode a new file would have, or the one the replaced file had.
  struct stat existing
  {
  };
  const mode_t mask = umask(0);
  umask(mask);
  const mode_t mode =
    stat(target.c_str(), &existing) == 0 ? existing.st_mode & 07777 : 0666 & ~mask;
  // On disk before the rename, so that the name never points at a file cut short.
  const bool written = fchmod(fd, mode) == 0 && WriteAll(fd, data, size) && fsync(fd) == 0;
  const int writeError = errno;
  const bool closed = close(fd) == 0;
  // What the target became meanwhile (a device moved there) is refused, not replaced.
  struct stat now
  {
  };
  const bool replaceable = lstat(target.c_str(), &now) != 0 || S_ISREG(now.st_mode);
  if (!written || !closed || !replaceable || rename(temporary.c_str(), target.c_str()) != 0)
  {
    const int error = !written ? writeError : errno;
    unlink(temporary.c_str());
    throw UsageError("cannot write '" + shown + "': " +
      (written && closed && !replaceable ? std::string("it is no longer a regular file")
                                         : std::string(std::strerror(error))));
  }
}

} // namespace tableshade::cli
