// SPDX-License-Identifier: BSD-3-Clause
#include "CellShapes.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace tableshade::mesh
{
namespace
{

// The point counts of uniform order p cells.
vtkIdType TriangleCount(vtkIdType p)
{
  return (p + 1) * (p + 2) / 2;
}

vtkIdType TetrahedronCount(vtkIdType p)
{
  return (p + 1) * (p + 2) * (p + 3) / 6;
}

vtkIdType QuadrilateralCount(vtkIdType p)
{
  return (p + 1) * (p + 1);
}

vtkIdType HexahedronCount(vtkIdType p)
{
  return (p + 1) * (p + 1) * (p + 1);
}

vtkIdType WedgeCount(vtkIdType p)
{
  return TriangleCount(p) * (p + 1);
}

// Whether `points` is countOf(p) for some order p >= 1 (countOf grows with p).
bool IsCountOfAnOrder(vtkIdType points, vtkIdType (*countOf)(vtkIdType))
{
  for (vtkIdType p = 1;; ++p)
  {
    const vtkIdType count = countOf(p);
    if (count >= points)
    {
      return count == points;
    }
  }
}

// The orders a cell's degrees give, or false where they are not whole numbers from 1 to 1000.
bool OrdersOf(const double* degrees, vtkIdType orders[3])
{
  for (int i = 0; i < 3; ++i)
  {
    if (!(degrees[i] >= 1.0 && degrees[i] <= 1000.0) || degrees[i] != std::floor(degrees[i]))
    {
      return false;
    }
    orders[i] = static_cast<vtkIdType>(degrees[i]);
  }
  return true;
}

// Lagrange and Bezier quadrilaterals, hexahedra and wedges whose dataset gives their degrees.
bool FitsDegrees(int type, vtkIdType points, const double* degrees)
{
  vtkIdType p[3];
  if (!OrdersOf(degrees, p))
  {
    return false;
  }
  switch (type)
  {
    case VTK_LAGRANGE_QUADRILATERAL:
    case VTK_BEZIER_QUADRILATERAL:
      return points == (p[0] + 1) * (p[1] + 1);
    case VTK_LAGRANGE_HEXAHEDRON:
    case VTK_BEZIER_HEXAHEDRON:
      return points == (p[0] + 1) * (p[1] + 1) * (p[2] + 1);
    default: // the wedges: one order across the triangle, and VTK's 21-point quadratic one
      return p[0] == p[1] &&
        (points == TriangleCount(p[0]) * (p[2] + 1) || (points == 21 && p[0] == 2 && p[2] == 2));
  }
}

bool FitsHigherOrder(int type, vtkIdType points, const double* degrees)
{
  switch (type)
  {
    case VTK_LAGRANGE_CURVE:
    case VTK_BEZIER_CURVE:
      return points >= 2;
    case VTK_LAGRANGE_TRIANGLE:
    case VTK_BEZIER_TRIANGLE:
      return points == 7 || IsCountOfAnOrder(points, TriangleCount);
    case VTK_LAGRANGE_TETRAHEDRON:
    case VTK_BEZIER_TETRAHEDRON:
      return points == 15 || IsCountOfAnOrder(points, TetrahedronCount);
    case VTK_LAGRANGE_QUADRILATERAL:
    case VTK_BEZIER_QUADRILATERAL:
      return degrees != nullptr ? FitsDegrees(type, points, degrees)
                                : IsCountOfAnOrder(points, QuadrilateralCount);
    case VTK_LAGRANGE_HEXAHEDRON:
    case VTK_BEZIER_HEXAHEDRON:
      return degrees != nullptr ? FitsDegrees(type, points, degrees)
                                : IsCountOfAnOrder(points, HexahedronCount);
    case VTK_LAGRANGE_WEDGE:
    case VTK_BEZIER_WEDGE:
      return degrees != nullptr ? FitsDegrees(type, points, degrees)
                                : points == 21 || IsCountOfAnOrder(points, WedgeCount);
    default:
      return false;
  }
}

// The point count of each fixed-size type, 0 for the others. VTK reads that many points of a
// cell and ignores any further ones.
vtkIdType FixedPointCount(int type)
{
  switch (type)
  {
    case VTK_VERTEX:
      return 1;
    case VTK_LINE:
      return 2;
    case VTK_TRIANGLE:
    case VTK_QUADRATIC_EDGE:
      return 3;
    case VTK_PIXEL:
    case VTK_QUAD:
    case VTK_TETRA:
    case VTK_CUBIC_LINE:
      return 4;
    case VTK_PYRAMID:
      return 5;
    case VTK_WEDGE:
    case VTK_QUADRATIC_TRIANGLE:
    case VTK_QUADRATIC_LINEAR_QUAD:
      return 6;
    case VTK_BIQUADRATIC_TRIANGLE:
      return 7;
    case VTK_VOXEL:
    case VTK_HEXAHEDRON:
    case VTK_QUADRATIC_QUAD:
      return 8;
    case VTK_BIQUADRATIC_QUAD:
      return 9;
    case VTK_PENTAGONAL_PRISM:
    case VTK_QUADRATIC_TETRA:
      return 10;
    case VTK_HEXAGONAL_PRISM:
    case VTK_QUADRATIC_LINEAR_WEDGE:
      return 12;
    case VTK_QUADRATIC_PYRAMID:
      return 13;
    case VTK_QUADRATIC_WEDGE:
      return 15;
    case VTK_BIQUADRATIC_QUADRATIC_WEDGE:
      return 18;
    case VTK_TRIQUADRATIC_PYRAMID:
      return 19;
    case VTK_QUADRATIC_HEXAHEDRON:
      return 20;
    case VTK_BIQUADRATIC_QUADRATIC_HEXAHEDRON:
      return 24;
    case VTK_TRIQUADRATIC_HEXAHEDRON:
      return 27;
    default:
      return 0;
  }
}

// Whether polyhedron `cell`'s face stream lies within the grid's faces and every face names
// three or more of the cell's own points.
bool PolyhedronFacesFit(vtkUnstructuredGrid* grid, vtkIdType cell)
{
  vtkNew<vtkIdList> cellPoints;
  grid->GetCells()->GetCellAtId(cell, cellPoints);
  vtkIdTypeArray* faces = grid->GetFaces();
  vtkIdTypeArray* locations = grid->GetFaceLocations();
  if (faces == nullptr || locations == nullptr || locations->GetNumberOfValues() <= cell)
  {
    return false;
  }
  const vtkIdType size = faces->GetNumberOfValues();
  vtkIdType at = locations->GetValue(cell);
  if (at < 0 || at >= size)
  {
    return false;
  }
  const vtkIdType faceCount = faces->GetValue(at++);
  std::vector<vtkIdType> own(cellPoints->begin(), cellPoints->end());
  std::sort(own.begin(), own.end());
  for (vtkIdType face = 0; face < faceCount; ++face)
  {
    const vtkIdType corners = at < size ? faces->GetValue(at++) : -1;
    if (corners < 3 || corners > size - at)
    {
      return false;
    }
    for (vtkIdType i = 0; i < corners; ++i)
    {
      if (!std::binary_search(own.begin(), own.end(), faces->GetValue(at++)))
      {
        return false;
      }
    }
  }
  return faceCount >= 4;
}

} // namespace

bool PointCountFits(int type, vtkIdType points, const double* degrees)
{
  if (const vtkIdType fixed = FixedPointCount(type))
  {
    return points >= fixed;
  }
  switch (type)
  {
    // The surface filter copies these as they are, as polydata holds them, whatever their size.
    case VTK_EMPTY_CELL:
    case VTK_POLY_VERTEX:
    case VTK_POLY_LINE:
    case VTK_TRIANGLE_STRIP:
    case VTK_POLYGON:
      return true;
    case VTK_CONVEX_POINT_SET:
      return points >= 1;
    case VTK_QUADRATIC_POLYGON: // a quadratic triangle or more; VTK takes odd counts too
      return points >= 6;
    case VTK_POLYHEDRON:
      return points >= 4;
    default:
      return FitsHigherOrder(type, points, degrees);
  }
}

std::string CellShapeProblem(vtkUnstructuredGrid* grid)
{
  vtkCellArray* cells = grid->GetCells();
  vtkUnsignedCharArray* types = grid->GetCellTypesArray();
  const vtkIdType count = cells != nullptr ? cells->GetNumberOfCells() : 0;
  if (count == 0)
  {
    return "";
  }
  if (types == nullptr || types->GetNumberOfValues() != count)
  {
    return "it has not one cell type for each cell";
  }
  vtkDataArray* degrees = grid->GetCellData()->GetHigherOrderDegrees();
  if (degrees != nullptr &&
    (degrees->GetNumberOfComponents() != 3 || degrees->GetNumberOfTuples() < count))
  {
    return "its higher-order degrees are not three for each cell";
  }
  for (vtkIdType cell = 0; cell < count; ++cell)
  {
    const int type = types->GetValue(cell);
    const vtkIdType size = cells->GetCellSize(cell);
    double cellDegrees[3];
    if (degrees != nullptr)
    {
      degrees->GetTuple(cell, cellDegrees);
    }
    if (!PointCountFits(type, size, degrees ? cellDegrees : nullptr))
    {
      return "cell " + std::to_string(cell) + " has " + std::to_string(size) +
        " points, which a cell of type " + std::to_string(type) + " cannot have";
    }
    if (type == VTK_POLYHEDRON && !PolyhedronFacesFit(grid, cell))
    {
      return "polyhedron " + std::to_string(cell) +
        "'s faces are missing, run past the face stream or name points not its own";
    }
  }
  return "";
}

} // namespace tableshade::mesh
