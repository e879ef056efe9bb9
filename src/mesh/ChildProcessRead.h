// SPDX-License-Identifier: BSD-3-Clause
#ifndef TABLESHADE_MESH_CHILD_PROCESS_READ_H
#define TABLESHADE_MESH_CHILD_PROCESS_READ_H

#include <vtkSmartPointer.h>

#include <functional>
#include <string>

class vtkPolyData;

namespace tableshade::mesh
{

/**
 * Runs `read` in a child process and returns the polydata it made, passed back through a pipe
 * (PolyDataStream). VTK's readers and filters crash or abort on broken files in more ways
 * than checks made before reading can foresee (a fuzzer kept finding new ones): in a child, such
 * a crash becomes a one-line InputError naming `path` and the signal, and the command ends as it
 * does for any other unreadable file. An InputError thrown by `read` is rethrown here with its
 * message; other exceptions become one naming `path`. Where no child can be started, `read`
 * runs in this process. What the child prints on stderr is passed on only when it ends as it
 * should: a crash gives the one line. `checkUnchanged` runs once the child has ended, before
 * anything is passed on or thrown: a file that changed while it was read makes it throw its
 * own line, whatever the child hit.
 */
vtkSmartPointer<vtkPolyData> ReadInChildProcess(const std::string& path,
  const std::function<vtkSmartPointer<vtkPolyData>()>& read,
  const std::function<void()>& checkUnchanged);

} // namespace tableshade::mesh

#endif
