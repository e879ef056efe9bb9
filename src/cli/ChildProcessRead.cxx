// SPDX-License-Identifier: BSD-3-Clause
#include "ChildProcessRead.h"

#include "Arguments.h"
#include "PolyDataBytes.h"

#include <vtkPolyData.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <iostream>
#include <sys/wait.h>
#include <unistd.h>

namespace tableshade::cli
{
namespace
{

// What the child sends first: the mesh follows, or the message of a UsageError, or of another
// exception.
constexpr char MeshFollows = 'M';
constexpr char UsageMessage = 'U';
constexpr char OtherMessage = 'E';

bool WriteAll(int fd, const char* data, size_t size)
{
  while (size > 0)
  {
    const ssize_t written = write(fd, data, size);
    if (written < 0 && errno == EINTR)
    {
      continue;
    }
    if (written <= 0)
    {
      return false;
    }
    data += written;
    size -= static_cast<size_t>(written);
  }
  return true;
}

std::string ReadAll(int fd)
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

// The child's whole life: read, send, and leave without running the parent's exit handlers.
[[noreturn]] void RunChild(int fd, const std::function<vtkSmartPointer<vtkPolyData>()>& read)
{
  char kind = OtherMessage;
  std::string payload;
  try
  {
    payload = PolyDataToBytes(read());
    kind = MeshFollows;
  }
  catch (const UsageError& error)
  {
    kind = UsageMessage;
    payload = error.what();
  }
  catch (const std::exception& error)
  {
    payload = error.what();
  }
  std::cerr.flush();
  const bool sent = WriteAll(fd, &kind, 1) && WriteAll(fd, payload.data(), payload.size());
  _exit(sent ? 0 : 1);
}

} // namespace

vtkSmartPointer<vtkPolyData> ReadInChildProcess(const std::string& path,
  const std::function<vtkSmartPointer<vtkPolyData>()>& read)
{
  int fds[2];
  if (pipe(fds) != 0)
  {
    return read();
  }
  // Whatever this process has buffered would otherwise be printed twice.
  std::fflush(nullptr);
  std::cout.flush();
  const pid_t child = fork();
  if (child < 0)
  {
    close(fds[0]);
    close(fds[1]);
    return read();
  }
  if (child == 0)
  {
    close(fds[0]);
    RunChild(fds[1], read);
  }
  close(fds[1]);
  std::string received = ReadAll(fds[0]);
  close(fds[0]);
  int status = 0;
  while (waitpid(child, &status, 0) < 0 && errno == EINTR)
  {
  }
  if (WIFSIGNALED(status))
  {
    throw UsageError("cannot read '" + path + "': VTK's reader or filters stopped on it (" +
                     strsignal(WTERMSIG(status)) + ")");
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || received.empty())
  {
    throw UsageError("cannot read '" + path + "': the process reading it ended early");
  }
  switch (received[0])
  {
    case MeshFollows:
      if (vtkSmartPointer<vtkPolyData> mesh = PolyDataFromBytes(received, 1))
      {
        return mesh;
      }
      throw UsageError("cannot read '" + path + "': the process reading it sent a cut mesh");
    case UsageMessage:
      throw UsageError(received.substr(1));
    default:
      throw UsageError("cannot read '" + path + "': " + received.substr(1));
  }
}

} // namespace tableshade::cli
