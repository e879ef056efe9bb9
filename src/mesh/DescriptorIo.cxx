// SPDX-License-Identifier: BSD-3-Clause
#include "DescriptorIo.h"

#include <cerrno>
#include <unistd.h>

namespace tableshade::mesh
{
namespace
{

// Calls `step(done)` (a read or a write of what is left after `done` bytes) until `size` bytes
// have gone, retrying interrupted calls; false where one fails or the other end is closed.
template <typename Step>
bool TransferAll(size_t size, const Step& step)
{
  size_t done = 0;
  while (done < size)
  {
    const ssize_t count = step(done);
    if (count < 0 && errno == EINTR)
    {
      continue;
    }
    if (count <= 0)
    {
      return false;
    }
    done += static_cast<size_t>(count);
  }
  return true;
}

} // namespace

bool WriteAll(int fd, const void* data, size_t size)
{
  const char* bytes = static_cast<const char*>(data);
  return TransferAll(size, [&](size_t done) { return write(fd, bytes + done, size - done); });
}

bool ReadExactly(int fd, void* data, size_t size)
{
  char* bytes = static_cast<char*>(data);
  return TransferAll(size, [&](size_t done) { return read(fd, bytes + done, size - done); });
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

} // namespace tableshade::mesh
