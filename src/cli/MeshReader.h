// SPDX-License-Identifier: BSD-3-Clause
#ifndef TABLESHADE_CLI_MESH_READER_H
#define TABLESHADE_CLI_MESH_READER_H

#include <vtkSmartPointer.h>

#include <string>

class vtkPolyData;

namespace tableshade::cli
{

/**
 * Reads a mesh file (.vtp .vtk .ply .stl .obj, or a VTK XML dataset whose surface is taken) as
 * polydata. Throws UsageError with a one-line reason for a missing, unreadable, empty,
 * unrecognised, corrupt or cell-less file. The result has point normals: where the file has
 * none they are computed by vtkPolyDataNormals (splitting off, consistent ordering). Files are
 * read in a child process (ReadInChildProcess), so that VTK crashing on one is such a reason too.
 */
vtkSmartPointer<vtkPolyData> ReadMesh(const std::string& path);

} // namespace tableshade::cli

#endif
