// SPDX-License-Identifier: BSD-3-Clause
// The command line's child process sends its mesh through a pipe (PolyDataStream): what comes
// back must be the same arrays, value for value, with the same roles.
#include "PolyDataStream.h"

#include <gtest/gtest.h>

#include <vtkBitArray.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkShortArray.h>
#include <vtkTypeInt32Array.h>

#include <thread>
#include <unistd.h>

namespace
{

// Sends `mesh` through a pipe and reads it back; a thread writes, since a mesh can be larger
// than the pipe holds.
vtkSmartPointer<vtkPolyData> RoundTrip(vtkPolyData* mesh, bool cutShort = false)
{
  int fds[2];
  EXPECT_EQ(pipe(fds), 0);
  std::thread writer(
    [&]
    {
      if (cutShort)
      {
        const char partial[5] = { 1, 0, 0, 0, 0 };
        write(fds[1], partial, sizeof partial);
      }
      else
      {
        EXPECT_TRUE(tableshade::mesh::WritePolyData(fds[1], mesh));
      }
      close(fds[1]);
    });
  vtkSmartPointer<vtkPolyData> received = tableshade::mesh::ReadPolyData(fds[0]);
  writer.join();
  close(fds[0]);
  return received;
}

void ExpectSameArray(vtkDataArray* sent, vtkDataArray* received)
{
  ASSERT_NE(received, nullptr);
  EXPECT_EQ(received->GetDataType(), sent->GetDataType());
  EXPECT_STREQ(received->GetName(), sent->GetName());
  ASSERT_EQ(received->GetNumberOfComponents(), sent->GetNumberOfComponents());
  ASSERT_EQ(received->GetNumberOfTuples(), sent->GetNumberOfTuples());
  // As doubles: vtkBitArray gives no variants, and every value here is exact in a double.
  for (vtkIdType t = 0; t < sent->GetNumberOfTuples(); ++t)
  {
    for (int c = 0; c < sent->GetNumberOfComponents(); ++c)
    {
      ASSERT_EQ(received->GetComponent(t, c), sent->GetComponent(t, c)) << t << ", " << c;
    }
  }
}

vtkSmartPointer<vtkPolyData> MeshWithEveryKindOfArray()
{
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (int i = 0; i < 11; ++i)
  {
    points->InsertNextPoint(0.1 * i, 1.0 / (i + 1), -0.3 * i);
  }
  mesh->SetPoints(points);
  // 32-bit cell arrays (as a 5.1 legacy file's vtktypeint32 gives) and vtkIdType ones.
  vtkNew<vtkTypeInt32Array> offsets;
  vtkNew<vtkTypeInt32Array> connectivity;
  for (int value : { 0, 3, 7 })
  {
    offsets->InsertNextValue(value);
  }
  for (int value : { 0, 1, 2, 3, 4, 5, 6 })
  {
    connectivity->InsertNextValue(value);
  }
  vtkNew<vtkCellArray> polys;
  polys->SetData(offsets, connectivity);
  mesh->SetPolys(polys);
  vtkNew<vtkCellArray> lines;
  const vtkIdType line[3] = { 7, 8, 9 };
  lines->InsertNextCell(3, line);
  mesh->SetLines(lines);

  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  vtkNew<vtkBitArray> bits; // packed eight to a byte: 11 values end in a partial byte
  bits->SetName("bits");
  vtkNew<vtkDoubleArray> uv;
  uv->SetName("uv");
  uv->SetNumberOfComponents(2);
  for (int i = 0; i < 11; ++i)
  {
    normals->InsertNextTuple3(0.0, 0.6, 0.8 - 0.01 * i);
    bits->InsertNextValue(i % 3 == 0 ? 1 : 0);
    uv->InsertNextTuple2(0.25 * i, -1e300);
  }
  mesh->GetPointData()->SetNormals(normals);
  mesh->GetPointData()->SetScalars(bits);
  mesh->GetPointData()->SetTCoords(uv);
  vtkNew<vtkShortArray> material;
  material->SetName("material");
  for (short value : { -7, 300, 12 })
  {
    material->InsertNextValue(value);
  }
  mesh->GetCellData()->AddArray(material);
  return mesh;
}

TEST(PolyDataStream, EveryArrayComesBackValueForValueWithItsRole)
{
  vtkSmartPointer<vtkPolyData> sent = MeshWithEveryKindOfArray();
  vtkSmartPointer<vtkPolyData> received = RoundTrip(sent);
  ASSERT_NE(received, nullptr);
  ExpectSameArray(sent->GetPoints()->GetData(), received->GetPoints()->GetData());
  ExpectSameArray(sent->GetPolys()->GetOffsetsArray(), received->GetPolys()->GetOffsetsArray());
  ExpectSameArray(
    sent->GetPolys()->GetConnectivityArray(), received->GetPolys()->GetConnectivityArray());
  ExpectSameArray(
    sent->GetLines()->GetConnectivityArray(), received->GetLines()->GetConnectivityArray());
  EXPECT_EQ(received->GetNumberOfVerts(), 0);
  EXPECT_EQ(received->GetNumberOfStrips(), 0);
  ExpectSameArray(sent->GetPointData()->GetNormals(), received->GetPointData()->GetNormals());
  ExpectSameArray(sent->GetPointData()->GetScalars(), received->GetPointData()->GetScalars());
  ExpectSameArray(sent->GetPointData()->GetTCoords(), received->GetPointData()->GetTCoords());
  ExpectSameArray(
    sent->GetCellData()->GetArray("material"), received->GetCellData()->GetArray("material"));
  EXPECT_EQ(received->GetCellData()->GetScalars(), nullptr);
}

TEST(PolyDataStream, AMeshWithoutPointsComesBackEmpty)
{
  vtkNew<vtkPolyData> empty;
  vtkSmartPointer<vtkPolyData> received = RoundTrip(empty);
  ASSERT_NE(received, nullptr);
  EXPECT_EQ(received->GetNumberOfPoints(), 0);
  EXPECT_EQ(received->GetNumberOfCells(), 0);
}

TEST(PolyDataStream, AStreamCutShortGivesNoMesh)
{
  EXPECT_EQ(RoundTrip(nullptr, true), nullptr);
}

} // namespace
