// SPDX-License-Identifier: BSD-3-Clause
#ifndef TABLESHADE_MESH_MESH_READER_H
#define TABLESHADE_MESH_MESH_READER_H

#include <vtkSmartPointer.h>

#include <string>

class vtkPolyData;

namespace tableshade::mesh
{

/**
 * Reads a mesh file (.vtp .vtk .ply .stl .obj, or a VTK XML dataset whose surface is taken) as
 * polydata. Throws InputError with a one-line reason for a missing, unreadable, empty,
 * unrecognised, corrupt or cell-less file. The result has point normals: where the file has
 * none they are computed by vtkPolyDataNormals (splitting off, consistent ordering). Files are
 * read in a child process (ReadInChildProcess), so that VTK crashing on one is such a reason too.
 */
vtkSmartPointer<vtkPolyData> ReadMesh(const std::string& path);

} // namespace tableshade::mesh

#endif
