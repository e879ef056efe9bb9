// SPDX-License-Identifier: BSD-3-Clause
#include "DescriptorIo.h"

#include <cerrno>
#include <unistd.h>

namespace tableshade::cli
{

bool WriteAll(int fd, const void* data, size_t size)
{
  const char* bytes = static_cast<const char*>(data);
  while (size > 0)
  {
    const ssize_t written = write(fd, bytes, size);
    if (written < 0 && errno == EINTR)
    {
      continue;
    }
    if (written <= 0)
    {
      return false;
    }
    bytes += written;
    size -= static_cast<size_t>(written);
  }
  return true;
}

bool ReadExactly(int fd, void* data, size_t size)
{
  char* bytes = static_cast<char*>(data);
  while (size > 0)
  {
    const ssize_t count = read(fd, bytes, size);
    if (count < 0 && errno == EINTR)
    {
      continue;
    }
    if (count <= 0)
    {
      return false;
    }
    bytes += count;
    size -= static_cast<size_t>(count);
  }
  return true;
}

std::string ReadToEnd(int fd)
{
  std::string received;
  char buffer[1 << 16];
  for (;;)
  {
    const ssize_t count = read(fd, buffer, sizeof buffer);
    if (count < 0 && errno == EINTR)
    {
      continue;
    }
    if (count <= 0)
    {
      return received;
    }
    received.append(buffer, static_cast<size_t>(count));
  }
}

} // namespace tableshade::cli
