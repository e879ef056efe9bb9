// SPDX-License-Identifier: BSD-3-Clause
// Point counts the command line's cell check takes, against what VTK 9.2's cells read (a sweep
// of one cell a file found where VTK crashed, tests/ROBUSTNESS.md).
#include "CellShapes.h"

#include <gtest/gtest.h>

#include <vtkCellType.h>

using tableshade::mesh::PointCountFits;

TEST(CellShapes, FixedSizeCellsNeedTheirPointsAndMayHaveMore)
{
  EXPECT_FALSE(PointCountFits(VTK_HEXAHEDRON, 3, nullptr)); // VTK read past it
  EXPECT_TRUE(PointCountFits(VTK_HEXAHEDRON, 8, nullptr));
  EXPECT_TRUE(PointCountFits(VTK_HEXAHEDRON, 9, nullptr)); // VTK ignores the ninth
  EXPECT_FALSE(PointCountFits(VTK_PYRAMID, 4, nullptr));
  EXPECT_FALSE(PointCountFits(VTK_TRIQUADRATIC_HEXAHEDRON, 26, nullptr));
}

TEST(CellShapes, VariableSizeCellsTakeAnyCountAsPolydataDoes)
{
  for (int type : { VTK_POLY_VERTEX, VTK_POLY_LINE, VTK_TRIANGLE_STRIP, VTK_POLYGON })
  {
    EXPECT_TRUE(PointCountFits(type, 0, nullptr)) << type;
    EXPECT_TRUE(PointCountFits(type, 2, nullptr)) << type;
  }
  EXPECT_FALSE(PointCountFits(VTK_QUADRATIC_POLYGON, 5, nullptr));
  EXPECT_TRUE(PointCountFits(VTK_QUADRATIC_POLYGON, 7, nullptr));
}

TEST(CellShapes, HigherOrderCountsMustGiveAnOrder)
{
  EXPECT_FALSE(PointCountFits(VTK_LAGRANGE_TETRAHEDRON, 3, nullptr)); // VTK's assertion
  EXPECT_TRUE(PointCountFits(VTK_LAGRANGE_TETRAHEDRON, 10, nullptr));
  EXPECT_TRUE(PointCountFits(VTK_LAGRANGE_TETRAHEDRON, 15, nullptr));
  EXPECT_FALSE(PointCountFits(VTK_LAGRANGE_TETRAHEDRON, 16, nullptr));
  EXPECT_TRUE(PointCountFits(VTK_BEZIER_TRIANGLE, 7, nullptr));
  EXPECT_TRUE(PointCountFits(VTK_LAGRANGE_QUADRILATERAL, 9, nullptr));
  EXPECT_FALSE(PointCountFits(VTK_LAGRANGE_QUADRILATERAL, 10, nullptr));
  EXPECT_TRUE(PointCountFits(VTK_LAGRANGE_HEXAHEDRON, 27, nullptr));
  EXPECT_FALSE(PointCountFits(VTK_LAGRANGE_HEXAHEDRON, 26, nullptr));
  EXPECT_TRUE(PointCountFits(VTK_LAGRANGE_WEDGE, 21, nullptr));
  EXPECT_FALSE(PointCountFits(VTK_LAGRANGE_CURVE, 1, nullptr));
}

TEST(CellShapes, DegreesGiveTheCountOfQuadrilateralsHexahedraAndWedges)
{
  const double quad[3] = { 2, 3, 1 };
  EXPECT_TRUE(PointCountFits(VTK_LAGRANGE_QUADRILATERAL, 12, quad));
  EXPECT_FALSE(PointCountFits(VTK_LAGRANGE_QUADRILATERAL, 9, quad));
  const double hex[3] = { 1, 2, 3 };
  EXPECT_TRUE(PointCountFits(VTK_BEZIER_HEXAHEDRON, 24, hex));
  const double wedge[3] = { 2, 2, 2 };
  EXPECT_TRUE(PointCountFits(VTK_LAGRANGE_WEDGE, 18, wedge));
  EXPECT_TRUE(PointCountFits(VTK_LAGRANGE_WEDGE, 21, wedge)); // VTK's 21-point quadratic wedge
  EXPECT_FALSE(PointCountFits(VTK_LAGRANGE_WEDGE, 20, wedge));
  const double fractional[3] = { 1.5, 1, 1 };
  EXPECT_FALSE(PointCountFits(VTK_LAGRANGE_QUADRILATERAL, 4, fractional));
}

TEST(CellShapes, TypesVtkBuildsNoCellForFitNothing)
{
  for (int type :
    { int(VTK_PARAMETRIC_CURVE), int(VTK_HIGHER_ORDER_EDGE), int(VTK_LAGRANGE_PYRAMID), 200 })
  {
    EXPECT_FALSE(PointCountFits(type, 5, nullptr)) << type;
  }
}
