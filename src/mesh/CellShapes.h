// SPDX-License-Identifier: BSD-3-Clause
#ifndef TABLESHADE_MESH_CELL_SHAPES_H
#define TABLESHADE_MESH_CELL_SHAPES_H

#include <vtkType.h>

#include <string>

class vtkUnstructuredGrid;

namespace tableshade::mesh
{

/**
 * Whether a cell of VTK type `type` can have `points` points: at least as many as a fixed-size
 * type reads (VTK ignores the others), and for the others a count from which VTK can tell the
 * cell's order. `degrees`, where the dataset has higher-order degrees, is the cell's three of
 * them; Lagrange and Bezier quadrilaterals, hexahedra and wedges then take their point count
 * from it, as VTK does. Types VTK builds no cell for (parametric, the abstract higher-order
 * ones, the higher-order pyramids) fit nothing.
 */
bool PointCountFits(int type, vtkIdType points, const double* degrees);

/**
 * Why VTK's filters cannot take `grid`'s cells as they are, or "" where they can: a cell whose
 * point count does not fit its type (vtkDataSetSurfaceFilter read past a hexahedron of 3 points,
 * and a Lagrange tetrahedron of 3 points failed an assertion), or a polyhedron whose faces are
 * missing, run past the face stream or name points the grid does not have.
 */
std::string CellShapeProblem(vtkUnstructuredGrid* grid);

} // namespace tableshade::mesh

#endif
