// SPDX-License-Identifier: BSD-3-Clause
#ifndef TABLESHADE_MESH_POLY_DATA_STREAM_H
#define TABLESHADE_MESH_POLY_DATA_STREAM_H

#include <vtkSmartPointer.h>

class vtkPolyData;

namespace tableshade::mesh
{

/**
 * Writes polydata to a pipe for another process of this program: the points, the four cell
 * arrays and every numeric point and cell data array (name, type, components, which attribute
 * it is, bit arrays included), each straight from its memory. String arrays, field data and
 * information keys are left out: rendering uses none of them. Straight from memory is quicker
 * than VTK's own writers and readers, or a string holding the whole mesh (its copies and page
 * faults). Returns false where a write fails.
 */
bool WritePolyData(int fd, vtkPolyData* mesh);

/// Reads what WritePolyData wrote, each array straight into its memory; nullptr where the
/// stream ends early or holds what WritePolyData never writes.
vtkSmartPointer<vtkPolyData> ReadPolyData(int fd);

} // namespace tableshade::mesh

#endif
