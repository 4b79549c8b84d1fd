// The surface filters' shared input reading (SurfaceInput.h) on hand-made poly data: what
// it copies out of a valid surface, each refusal with its reason, and the field-array and
// output-array helpers.
#include "SurfaceInput.h"

#include <vtkBitArray.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace
{
// Two triangles of a unit square, material 1 against the background 0, and the labels in
// an int array.
vtkSmartPointer<vtkPolyData> TwoTriangles()
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  const double corners[4][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0.5 } };
  for (const auto& corner : corners)
  {
    points->InsertNextPoint(corner);
  }
  vtkNew<vtkCellArray> polys;
  const vtkIdType first[3] = { 0, 1, 2 }, second[3] = { 0, 2, 3 };
  polys->InsertNextCell(3, first);
  polys->InsertNextCell(3, second);
  vtkNew<vtkIntArray> labels;
  labels->SetName("BoundaryLabels");
  labels->SetNumberOfComponents(2);
  labels->InsertNextTuple2(1, 0);
  labels->InsertNextTuple2(0, 1);
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  surface->SetPoints(points);
  surface->SetPolys(polys);
  surface->GetCellData()->AddArray(labels);
  return surface;
}

// The labels replaced by an array of another type, or shape, holding `values`.
template <typename Array>
void SetLabels(vtkPolyData* surface, int components, const std::vector<double>& values)
{
  vtkNew<Array> labels;
  labels->SetName("BoundaryLabels");
  labels->SetNumberOfComponents(components);
  labels->SetNumberOfTuples(static_cast<vtkIdType>(values.size()) / components);
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    labels->SetValue(static_cast<vtkIdType>(i), values[i]);
  }
  surface->GetCellData()->RemoveArray("BoundaryLabels");
  surface->GetCellData()->AddArray(labels);
}

std::string Problem(vtkPolyData* surface)
{
  m3c::SurfaceArrays arrays;
  return m3c::ReadSurface(surface, arrays);
}

bool Mentions(const std::string& problem, const std::string& fragment)
{
  return problem.find(fragment) != std::string::npos;
}
}

TEST(SurfaceInput, ReadsTrianglesLabelsAndPoints)
{
  m3c::SurfaceArrays arrays;
  ASSERT_EQ(m3c::ReadSurface(TwoTriangles(), arrays), "");
  EXPECT_EQ(arrays.CellSize, 3);
  EXPECT_EQ(std::vector<long long>(arrays.CellPoints.begin(), arrays.CellPoints.end()),
    (std::vector<long long>{ 0, 1, 2, 0, 2, 3 }));
  EXPECT_EQ(std::vector<long long>(arrays.Pairs.begin(), arrays.Pairs.end()),
    (std::vector<long long>{ 1, 0, 0, 1 }));
  EXPECT_EQ(std::vector<double>(arrays.Points.begin(), arrays.Points.end()),
    (std::vector<double>{ 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0.5 }));
}

TEST(SurfaceInput, ReadsSegmentsAndIntegralFloatingPointLabels)
{
  auto surface = TwoTriangles();
  surface->SetPolys(nullptr);
  vtkNew<vtkCellArray> lines;
  const vtkIdType a[2] = { 3, 1 }, b[2] = { 1, 2 };
  lines->InsertNextCell(2, a);
  lines->InsertNextCell(2, b);
  surface->SetLines(lines);
  SetLabels<vtkDoubleArray>(surface, 2, { 4, -2, 3e15, 0 });
  m3c::SurfaceArrays arrays;
  ASSERT_EQ(m3c::ReadSurface(surface, arrays), "");
  EXPECT_EQ(arrays.CellSize, 2);
  EXPECT_EQ(std::vector<long long>(arrays.CellPoints.begin(), arrays.CellPoints.end()),
    (std::vector<long long>{ 3, 1, 1, 2 }));
  EXPECT_EQ(std::vector<long long>(arrays.Pairs.begin(), arrays.Pairs.end()),
    (std::vector<long long>{ 4, -2, 3000000000000000LL, 0 }));
  EXPECT_EQ(arrays.Points.size(), 12u);
}

TEST(SurfaceInput, RefusesCellsOtherThanTrianglesOrSegments)
{
  auto mixed = TwoTriangles();
  vtkNew<vtkCellArray> lines;
  const vtkIdType segment[2] = { 0, 1 };
  lines->InsertNextCell(2, segment);
  mixed->SetLines(lines);
  EXPECT_TRUE(Mentions(Problem(mixed), "not vertices, strips or a mix"));

  auto withVertex = TwoTriangles();
  vtkNew<vtkCellArray> verts;
  const vtkIdType vertex[1] = { 0 };
  verts->InsertNextCell(1, vertex);
  withVertex->SetVerts(verts);
  EXPECT_TRUE(Mentions(Problem(withVertex), "not vertices"));

  auto withQuad = TwoTriangles();
  const vtkIdType quad[4] = { 0, 1, 2, 3 };
  withQuad->GetPolys()->InsertNextCell(4, quad);
  SetLabels<vtkIntArray>(withQuad, 2, { 1, 0, 1, 0, 1, 0 });
  EXPECT_TRUE(Mentions(Problem(withQuad), "cell 2 has 4 points"));

  auto badId = TwoTriangles();
  const vtkIdType outside[3] = { 0, 1, 4 };
  badId->GetPolys()->InsertNextCell(3, outside);
  SetLabels<vtkIntArray>(badId, 2, { 1, 0, 1, 0, 1, 0 });
  EXPECT_TRUE(Mentions(Problem(badId), "point 4, which does not exist"));
}

TEST(SurfaceInput, RefusesMissingOrMalformedLabels)
{
  auto missing = TwoTriangles();
  missing->GetCellData()->RemoveArray("BoundaryLabels");
  EXPECT_TRUE(Mentions(Problem(missing), "no cell array \"BoundaryLabels\""));

  auto oneComponent = TwoTriangles();
  SetLabels<vtkIntArray>(oneComponent, 1, { 1, 0 });
  EXPECT_TRUE(Mentions(Problem(oneComponent), "2 components per cell"));

  auto tooFew = TwoTriangles();
  SetLabels<vtkIntArray>(tooFew, 2, { 1, 0 });
  EXPECT_TRUE(Mentions(Problem(tooFew), "2 components per cell"));

  auto fractional = TwoTriangles();
  SetLabels<vtkFloatArray>(fractional, 2, { 1, 0, 0.5, 1 });
  EXPECT_TRUE(Mentions(Problem(fractional), "not an integral label"));

  auto notFinite = TwoTriangles();
  SetLabels<vtkDoubleArray>(notFinite, 2, { 1, 0, std::numeric_limits<double>::infinity(), 1 });
  EXPECT_TRUE(Mentions(Problem(notFinite), "not an integral label"));

  auto bits = TwoTriangles();
  SetLabels<vtkBitArray>(bits, 2, { 1, 0, 0, 1 });
  EXPECT_TRUE(Mentions(Problem(bits), "unsupported type"));
}

TEST(SurfaceInput, RefusesPointsThatAreNotFinite)
{
  auto surface = TwoTriangles();
  surface->GetPoints()->SetPoint(2, 1, std::nan(""), 0);
  EXPECT_TRUE(Mentions(Problem(surface), "point 2 has a coordinate that is not finite"));
}

TEST(SurfaceInput, FieldArrayNeedsItsNameComponentsAndValues)
{
  auto surface = TwoTriangles();
  vtkNew<vtkDoubleArray> pair;
  pair->SetName("Pair");
  pair->SetNumberOfComponents(2);
  pair->InsertNextTuple2(3, 4);
  vtkNew<vtkDoubleArray> empty;
  empty->SetName("Empty");
  surface->GetFieldData()->AddArray(pair);
  surface->GetFieldData()->AddArray(empty);
  EXPECT_EQ(m3c::FieldArray(surface, "Pair", 2), pair.GetPointer());
  EXPECT_EQ(m3c::FieldArray(surface, "Pair", 1), nullptr);
  EXPECT_EQ(m3c::FieldArray(surface, "Empty", 1), nullptr);
  EXPECT_EQ(m3c::FieldArray(surface, "Absent", 2), nullptr);
}

TEST(SurfaceInput, ResizeInHugePagesSizesTheArray)
{
  for (const vtkIdType tuples : { vtkIdType(0), vtkIdType(5), vtkIdType(1) << 20 })
  {
    vtkNew<vtkFloatArray> array;
    array->SetNumberOfComponents(3);
    m3c::ResizeInHugePages(array, tuples);
    EXPECT_EQ(array->GetNumberOfTuples(), tuples);
    EXPECT_EQ(array->GetNumberOfComponents(), 3);
    if (tuples > 0)
    {
      array->SetTypedComponent(tuples - 1, 2, 7.0f); // the whole range is writable
      EXPECT_EQ(array->GetTypedComponent(tuples - 1, 2), 7.0f);
    }
  }
}
