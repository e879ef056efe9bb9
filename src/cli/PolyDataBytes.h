// SPDX-License-Identifier: BSD-3-Clause
#ifndef TABLESHADE_CLI_POLY_DATA_BYTES_H
#define TABLESHADE_CLI_POLY_DATA_BYTES_H

#include <vtkSmartPointer.h>

#include <string>

class vtkPolyData;

namespace tableshade::cli
{

/**
 * Polydata as bytes for another process of this program: the points, the four cell arrays and
 * every numeric point and cell data array (name, type, components, which attribute it is), each
 * as its raw memory. String arrays, field data and information keys are left out: rendering
 * uses none of them. VTK's own writers took seconds longer on a 5M-triangle mesh.
 */
std::string PolyDataToBytes(vtkPolyData* mesh);

/// The polydata of PolyDataToBytes' `bytes` from `offset` on; nullptr where they are cut short.
vtkSmartPointer<vtkPolyData> PolyDataFromBytes(const std::string& bytes, size_t offset);

} // namespace tableshade::cli

#endif
