// SPDX-License-Identifier: BSD-3-Clause
#include "ChildProcessRead.h"

#include "DescriptorIo.h"
#include "InputError.h"
#include "PolyDataStream.h"

#include <vtkPolyData.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <iostream>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace tableshade::mesh
{
namespace
{

// What the child sends first: the mesh follows, or the message of an InputError, or of another
// exception.
constexpr char MeshFollows = 'M';
constexpr char UsageMessage = 'U';
constexpr char OtherMessage = 'E';

// The child's whole life: read, send, and leave without running the parent's exit handlers.
[[noreturn]] void RunChild(int fd, const std::function<vtkSmartPointer<vtkPolyData>()>& read)
{
  std::string message;
  char kind = OtherMessage;
  try
  {
    vtkSmartPointer<vtkPolyData> mesh = read();
    kind = MeshFollows;
    std::cerr.flush();
    const bool sent = WriteAll(fd, &kind, 1) && WritePolyData(fd, mesh);
    _exit(sent ? 0 : 1);
  }
  catch (const InputError& error)
  {
    kind = UsageMessage;
    message = error.what();
  }
  catch (const std::exception& error)
  {
    message = error.what();
  }
  std::cerr.flush();
  const bool sent = WriteAll(fd, &kind, 1) && WriteAll(fd, message.data(), message.size());
  _exit(sent ? 0 : 1);
}

// What the child sent: its kind, then the mesh or the message.
struct ChildReply
{
  char kind = 0;
  vtkSmartPointer<vtkPolyData> mesh;
  std::string message;
};

ChildReply Receive(int fd)
{
  ChildReply reply;
  if (ReadExactly(fd, &reply.kind, 1) && reply.kind == MeshFollows)
  {
    reply.mesh = ReadPolyData(fd);
  }
  // To the end, so that the child never waits on a full pipe.
  reply.message = ReadToEnd(fd);
  return reply;
}

// The child's wait status, or -1. SIGCHLD is at its default meanwhile: where this process
// inherited it ignored, children are reaped unasked and waitpid fails.
int WaitFor(pid_t child, const struct sigaction& previous)
{
  int status = 0;
  while (waitpid(child, &status, 0) < 0)
  {
    if (errno != EINTR)
    {
      status = -1;
      break;
    }
  }
  sigaction(SIGCHLD, &previous, nullptr);
  return status;
}

// What a signal that ended the child says of the file. SIGKILL comes from outside: the kernel's
// out-of-memory killer, or a user; the others are VTK's own crashes and aborts.
std::string SignalCause(int signal)
{
  if (signal == SIGKILL)
  {
    return "the process reading it was killed (Killed), as the system does when memory runs out";
  }
  return std::string("VTK's reader or filters stopped on it (") + strsignal(signal) + ")";
}

} // namespace

vtkSmartPointer<vtkPolyData> ReadInChildProcess(const std::string& path,
  const std::function<vtkSmartPointer<vtkPolyData>()>& read,
  const std::function<void()>& checkUnchanged)
{
  int fds[2];
  if (pipe(fds) != 0)
  {
    return read();
  }
  // The child's stderr, held back until it is known how the child ended.
  std::FILE* log = std::tmpfile();
  struct sigaction defaults
  {
  };
  defaults.sa_handler = SIG_DFL;
  struct sigaction previous
  {
  };
  sigaction(SIGCHLD, &defaults, &previous);
  // Whatever this process has buffered would otherwise be printed twice.
  std::fflush(nullptr);
  std::cout.flush();
  const pid_t parent = getpid();
  const pid_t child = fork();
  if (child == 0)
  {
    close(fds[0]);
    // A killed parent takes the child with it, instead of leaving it reading a large file.
    if (prctl(PR_SET_PDEATHSIG, SIGKILL) != 0 || getppid() != parent)
    {
      _exit(1);
    }
    if (log != nullptr)
    {
      dup2(fileno(log), STDERR_FILENO);
      // glibc's own last words (a double free) to that stderr too, not to the terminal.
      setenv("LIBC_FATAL_STDERR_", "1", 1);
    }
    RunChild(fds[1], read);
  }
  close(fds[1]);
  if (child < 0)
  {
    close(fds[0]);
    sigaction(SIGCHLD, &previous, nullptr);
    if (log != nullptr)
    {
      std::fclose(log);
    }
    return read();
  }
  const ChildReply reply = Receive(fds[0]);
  close(fds[0]);
  const int status = WaitFor(child, previous);
  std::string printed;
  if (log != nullptr)
  {
    lseek(fileno(log), 0, SEEK_SET);
    printed = ReadToEnd(fileno(log));
    std::fclose(log);
  }
  checkUnchanged();
  if (status != -1 && WIFSIGNALED(status))
  {
    throw InputError("cannot read '" + path + "': " + SignalCause(WTERMSIG(status)));
  }
  std::fwrite(printed.data(), 1, printed.size(), stderr);
  if (reply.mesh != nullptr)
  {
    return reply.mesh;
  }
  if (reply.kind == UsageMessage)
  {
    throw InputError(reply.message);
  }
  if (reply.kind == OtherMessage)
  {
    throw InputError("cannot read '" + path + "': " + reply.message);
  }
  throw InputError("cannot read '" + path + "': the process reading it ended early");
}

} // namespace tableshade::mesh
