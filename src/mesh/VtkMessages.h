// SPDX-License-Identifier: BSD-3-Clause
#ifndef TABLESHADE_MESH_VTK_MESSAGES_H
#define TABLESHADE_MESH_VTK_MESSAGES_H

#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkAlgorithm;
class vtkCallbackCommand;
class vtkObject;
class vtkOutputWindow;
class vtkStringOutputWindow;

namespace tableshade::mesh
{

/// The reason in a VTK error or warning text, on one line: "ERROR: In file.cxx, line N\n
/// vtkClass (0x...): reason\n" and "Generic Warning: In file.cxx, line N\nreason" give "reason".
std::string MessageText(std::string text);

/// Takes what VTK prints while it lives, instead of printing it, so that a reader's warnings can
/// be told apart: those that leave a mesh with memory it never filled, those that only drop a
/// part. VTK 9 also logs each warning to stderr before the output window shows it: that log is
/// off meanwhile.
class ScopedOutputCapture
{
public:
  ScopedOutputCapture();
  ~ScopedOutputCapture();
  ScopedOutputCapture(const ScopedOutputCapture&) = delete;
  ScopedOutputCapture& operator=(const ScopedOutputCapture&) = delete;

  /// The reasons of what was printed, one a message (VTK ends each with a blank line).
  std::vector<std::string> Messages();

private:
  vtkSmartPointer<vtkOutputWindow> Previous;
  vtkLogger::Verbosity PreviousVerbosity;
  vtkNew<vtkStringOutputWindow> Capture;
};

/// Collects the first error an algorithm or its executive, or another object, reports,
/// instead of printing it.
struct ErrorCatcher
{
  std::string message;
  vtkNew<vtkCallbackCommand> command;

  ErrorCatcher();
  ~ErrorCatcher();
  void Watch(vtkAlgorithm* algorithm);
  void Watch(vtkObject* object);
};

} // namespace tableshade::mesh

#endif
