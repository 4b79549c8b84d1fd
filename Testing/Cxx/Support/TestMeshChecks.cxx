// The test-side checkers must catch what they are for, or every filter test that relies on
// them proves nothing. Hand-built meshes with one known defect each, plus scale tests.
#include "MeshChecks.h"
#include "MeshMeasures.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnsignedCharArray.h>

#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <iostream>
#include <random>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

namespace
{
// ---- Triangle pairs -------------------------------------------------------------------------

struct IntTriangle
{
  std::array<std::array<long long, 3>, 3> P;
  std::array<long long, 3> Ids;
};

// The same triangle with its vertices rotated and optionally reversed.
IntTriangle Permuted(const IntTriangle& t, int rotation, bool reversed)
{
  IntTriangle result;
  for (int i = 0; i < 3; ++i)
  {
    const int source = reversed ? (rotation + 3 - i) % 3 : (rotation + i) % 3;
    result.P[i] = t.P[source];
    result.Ids[i] = t.Ids[source];
  }
  return result;
}

bool ExactTest(const IntTriangle& a, const IntTriangle& b)
{
  long long pa[3][3];
  long long pb[3][3];
  for (int i = 0; i < 3; ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      pa[i][k] = a.P[i][k];
      pb[i][k] = b.P[i][k];
    }
  }
  return mmtest::TrianglesIntersectImproperly(pa, a.Ids.data(), pb, b.Ids.data());
}

// Double test after an affine map that is not exact in floating point: contacts then hold
// only up to rounding, which the relative tolerance must absorb.
bool DoubleTest(const IntTriangle& a, const IntTriangle& b, bool transformed)
{
  const double matrix[3][3] = { { 0.7, 0.2, 0.1 }, { -0.3, 0.9, 0.05 }, { 0.15, -0.1, 1.1 } };
  const double offset[3] = { 1000.3, -7.7, 3.1 };
  auto map = [&](const std::array<long long, 3>& p, double out[3])
  {
    for (int r = 0; r < 3; ++r)
    {
      out[r] = transformed
        ? matrix[r][0] * p[0] + matrix[r][1] * p[1] + matrix[r][2] * p[2] + offset[r]
        : static_cast<double>(p[r]);
    }
  };
  double pa[3][3];
  double pb[3][3];
  for (int i = 0; i < 3; ++i)
  {
    map(a.P[i], pa[i]);
    map(b.P[i], pb[i]);
  }
  return mmtest::TrianglesIntersectImproperly(pa, a.Ids.data(), pb, b.Ids.data());
}

// The answer must not depend on vertex order, orientation, argument order or kernel.
void ExpectPair(const IntTriangle& a, const IntTriangle& b, bool expected)
{
  for (int rotationA = 0; rotationA < 3; ++rotationA)
  {
    for (int rotationB = 0; rotationB < 3; ++rotationB)
    {
      for (int flips = 0; flips < 4; ++flips)
      {
        const IntTriangle pa = Permuted(a, rotationA, flips & 1);
        const IntTriangle pb = Permuted(b, rotationB, flips & 2);
        SCOPED_TRACE(testing::Message()
          << "rotations " << rotationA << "," << rotationB << " flips " << flips);
        EXPECT_EQ(ExactTest(pa, pb), expected);
        EXPECT_EQ(ExactTest(pb, pa), expected);
        EXPECT_EQ(DoubleTest(pa, pb, false), expected);
        EXPECT_EQ(DoubleTest(pb, pa, false), expected);
        EXPECT_EQ(DoubleTest(pa, pb, true), expected);
        EXPECT_EQ(DoubleTest(pb, pa, true), expected);
      }
    }
  }
}

// Base triangle of most cases: in z = 0, legs along x and y.
const IntTriangle Base{ { { { 0, 0, 0 }, { 4, 0, 0 }, { 0, 4, 0 } } }, { 0, 1, 2 } };

IntTriangle Other(std::array<long long, 3> p, std::array<long long, 3> q,
  std::array<long long, 3> r, std::array<long long, 3> ids)
{
  return { { { p, q, r } }, ids };
}

TEST(TrianglePair, CrossingIsImproper)
{
  ExpectPair(Base, Other({ 1, 1, -2 }, { 1, 1, 2 }, { 5, 5, 0 }, { 3, 4, 5 }), true);
}

TEST(TrianglePair, SharedEdgeIsFine)
{
  ExpectPair(Base, Other({ 0, 0, 0 }, { 4, 0, 0 }, { 0, 0, 4 }, { 0, 1, 3 }), false);
  // Sharply folded over the base but not coplanar: still only the edge in common.
  ExpectPair(Base, Other({ 0, 0, 0 }, { 4, 0, 0 }, { 1, 3, 1 }, { 0, 1, 3 }), false);
  // Coplanar, on the other side of the edge.
  ExpectPair(Base, Other({ 0, 0, 0 }, { 4, 0, 0 }, { 2, -3, 0 }, { 0, 1, 3 }), false);
}

TEST(TrianglePair, SharedEdgeFoldedBackCoplanarIsImproper)
{
  ExpectPair(Base, Other({ 0, 0, 0 }, { 4, 0, 0 }, { 1, 1, 0 }, { 0, 1, 3 }), true);
  ExpectPair(Base, Other({ 0, 0, 0 }, { 4, 0, 0 }, { 5, 2, 0 }, { 0, 1, 3 }), true);
}

TEST(TrianglePair, SharedVertexOnlyIsFine)
{
  ExpectPair(Base, Other({ 0, 0, 0 }, { -4, 0, 1 }, { 0, -4, 2 }, { 0, 3, 4 }), false);
  // Coplanar, opposite corner (bow tie).
  ExpectPair(Base, Other({ 0, 0, 0 }, { -4, 0, 0 }, { 0, -4, 0 }, { 0, 3, 4 }), false);
  // Coplanar neighbours in a fan that share only the vertex.
  ExpectPair(Base, Other({ 0, 0, 0 }, { -1, 4, 0 }, { -4, 1, 0 }, { 0, 3, 4 }), false);
  // An edge from the shared vertex in the base plane, but outside the base's corner.
  ExpectPair(Base, Other({ 0, 0, 0 }, { -1, -1, 0 }, { 0, 0, 3 }, { 0, 3, 4 }), false);
  // The opposite edge passes over the base without touching it.
  ExpectPair(Base, Other({ 0, 0, 0 }, { 1, 1, 1 }, { 1, 1, 3 }, { 0, 3, 4 }), false);
}

TEST(TrianglePair, SharedVertexWithMoreContactIsImproper)
{
  // The opposite edge pierces the base.
  ExpectPair(Base, Other({ 0, 0, 0 }, { 1, 1, -2 }, { 1, 1, 2 }, { 0, 3, 4 }), true);
  // An edge from the shared vertex runs inside the base.
  ExpectPair(Base, Other({ 0, 0, 0 }, { 1, 1, 0 }, { 0, 0, 3 }, { 0, 3, 4 }), true);
  // An edge from the shared vertex runs along part of a base edge.
  ExpectPair(Base, Other({ 0, 0, 0 }, { 0, 2, 0 }, { -3, 3, 0 }, { 0, 3, 4 }), true);
  ExpectPair(Base, Other({ 0, 0, 0 }, { 2, 0, 0 }, { 1, -1, 3 }, { 0, 3, 4 }), true);
  // Coplanar corners overlapping.
  ExpectPair(Base, Other({ 0, 0, 0 }, { 3, 1, 0 }, { -1, 3, 0 }, { 0, 3, 4 }), true);
  // The far vertex touches the base's opposite edge.
  ExpectPair(Base, Other({ 0, 0, 0 }, { 2, 2, 0 }, { 1, 1, 4 }, { 0, 3, 4 }), true);
}

TEST(TrianglePair, TouchingIsImproper)
{
  // A vertex on the interior.
  ExpectPair(Base, Other({ 1, 1, 0 }, { 3, 3, 4 }, { 0, 3, 4 }, { 3, 4, 5 }), true);
  // A vertex on an edge.
  ExpectPair(Base, Other({ 2, 0, 0 }, { 2, 1, 3 }, { 3, 2, 3 }, { 3, 4, 5 }), true);
  // Edge across edge at a single point.
  ExpectPair(Base, Other({ 2, -1, 1 }, { 2, 1, -1 }, { 2, -5, -5 }, { 3, 4, 5 }), true);
  // A vertex at the same place as a base vertex, under another id (unmerged point).
  ExpectPair(Base, Other({ 4, 0, 0 }, { 5, 1, 3 }, { 6, -1, 2 }, { 3, 4, 5 }), true);
}

TEST(TrianglePair, CoplanarOverlapIsImproper)
{
  ExpectPair(Base, Other({ 1, 1, 0 }, { 5, 1, 0 }, { 1, 5, 0 }, { 3, 4, 5 }), true);
  ExpectPair(Base, Other({ 1, 1, 0 }, { 2, 1, 0 }, { 1, 2, 0 }, { 3, 4, 5 }), true);     // inside
  ExpectPair(Base, Other({ -1, -1, 0 }, { 9, -1, 0 }, { -1, 9, 0 }, { 3, 4, 5 }), true); // around
}

TEST(TrianglePair, SeparateIsFine)
{
  ExpectPair(Base, Other({ 5, 5, 0 }, { 6, 5, 0 }, { 5, 6, 0 }, { 3, 4, 5 }), false);  // coplanar
  ExpectPair(Base, Other({ 0, 0, 1 }, { 4, 0, 1 }, { 0, 4, 1 }, { 3, 4, 5 }), false);  // parallel
  ExpectPair(Base, Other({ 3, 3, -2 }, { 3, 3, 2 }, { 9, 9, 0 }, { 3, 4, 5 }), false); // near miss
}

TEST(TrianglePair, SameTriangleTwiceIsImproperAndDegenerateIsNot)
{
  ExpectPair(Base, Other({ 0, 0, 0 }, { 4, 0, 0 }, { 0, 4, 0 }, { 0, 1, 2 }), true);
  // Degeneracy is reported by its own check, not as an intersection.
  ExpectPair(Base, Other({ 1, 1, -2 }, { 1, 1, 2 }, { 1, 1, 2 }, { 3, 4, 4 }), false);
  ExpectPair(Base, Other({ 1, 1, -2 }, { 1, 1, 2 }, { 1, 1, 6 }, { 3, 4, 5 }), false);
}

TEST(TrianglePair, ExactNearLimit)
{
  // Large coordinates with a contact one unit wide: any rounding would lose it.
  const long long big = (1LL << 29) - 1;
  const IntTriangle a{ { { { -big, -big, 0 }, { big, -big, 0 }, { -big, big, 0 } } }, { 0, 1, 2 } };
  const IntTriangle touching{ { { { -1, -1, 0 }, { big, big, big }, { -big, big, big } } },
    { 3, 4, 5 } };
  const IntTriangle above{ { { { -1, -1, 1 }, { big, big, big }, { -big, big, big } } },
    { 3, 4, 5 } };
  EXPECT_TRUE(ExactTest(a, touching));
  EXPECT_FALSE(ExactTest(a, above));
}

// Random small-integer pairs are full of contacts, shared ids and coplanar cases. The
// tolerance kernel, even after an inexact affine map, must agree with the exact one there.
// (The exact test itself was cross-checked against a rational-arithmetic clipping oracle.)
TEST(TrianglePair, KernelsAgreeOnRandomPairs)
{
  std::mt19937 random(12345);
  std::uniform_int_distribution<int> coordinate(-2, 2);
  std::uniform_int_distribution<int> sharedCount(0, 3);
  int improper = 0;
  int compared = 0;
  for (int trial = 0; trial < 20000; ++trial)
  {
    IntTriangle a{ {}, { 0, 1, 2 } };
    IntTriangle b{ {}, { 3, 4, 5 } };
    const bool flat = trial % 3 == 0; // many coplanar pairs
    for (IntTriangle* t : { &a, &b })
    {
      for (auto& p : t->P)
      {
        p = { coordinate(random), coordinate(random), flat ? 0 : coordinate(random) };
      }
    }
    const int shared = sharedCount(random);
    for (int s = 0; s < shared; ++s)
    {
      const int slot = (s + trial) % 3;
      b.P[slot] = a.P[s];
      b.Ids[slot] = a.Ids[s];
    }
    const bool expected = ExactTest(a, b);
    improper += expected;
    ++compared;
    ASSERT_EQ(DoubleTest(a, b, false), expected) << "trial " << trial;
    ASSERT_EQ(DoubleTest(a, b, true), expected) << "trial " << trial;
    ASSERT_EQ(ExactTest(b, a), expected) << "trial " << trial;
  }
  // Both answers must be common, or the comparison proves little.
  EXPECT_GT(improper, compared / 5);
  EXPECT_LT(improper, compared * 4 / 5);
}

TEST(TrianglePair, DoubleToleranceIsRelative)
{
  const long long ids[3] = { 0, 1, 2 };
  const long long otherIds[3] = { 3, 4, 5 };
  const long long edgeIds[3] = { 0, 1, 3 };
  const double base[3][3] = { { 0, 0, 0 }, { 1e-3, 0, 0 }, { 0, 1e-3, 0 } };
  // Pierces the base by 1e-9 of its size: far above the tolerance, an intersection.
  const double crossing[3][3] = { { 2e-4, 2e-4, -1e-12 }, { 2e-4, 2e-4, 1e-3 },
    { 9e-4, 9e-4, 1e-3 } };
  EXPECT_TRUE(mmtest::TrianglesIntersectImproperly(base, ids, crossing, otherIds));
  // Stays 1e-9 of its size above the base: separate.
  const double above[3][3] = { { 2e-4, 2e-4, 1e-12 }, { 2e-4, 2e-4, 1e-3 }, { 9e-4, 9e-4, 1e-3 } };
  EXPECT_FALSE(mmtest::TrianglesIntersectImproperly(base, ids, above, otherIds));
  // Folded over a shared edge at an angle of 1e-6: no overlap (only the edge in common).
  const double folded[3][3] = { { 0, 0, 0 }, { 1e-3, 0, 0 }, { 2e-4, 5e-4, 5e-10 } };
  EXPECT_FALSE(mmtest::TrianglesIntersectImproperly(base, ids, folded, edgeIds));
  // Folded at an angle below the tolerance: overlapping.
  const double flat[3][3] = { { 0, 0, 0 }, { 1e-3, 0, 0 }, { 2e-4, 5e-4, 1e-17 } };
  EXPECT_TRUE(mmtest::TrianglesIntersectImproperly(base, ids, flat, edgeIds));

  // Fan neighbours that share only a vertex, tilted against each other by about 2e-10:
  // their opposite edges cross the other's plane at a grazing angle far from the other
  // triangle (found on a smoothed interface plane; once a false positive).
  const double fanA[3][3] = { { -8.4750433, 5.97481775, 0 },
    { -8.32167339, 5.5833497, -2.22620908e-10 }, { -8.02284527, 6.52262115, 0 } };
  const double fanB[3][3] = { { -8.02284527, 6.52262115, 0 },
    { -7.35497713, 6.58342409, -1.41324591e-10 }, { -7.52586126, 7.02583599, 0 } };
  const long long fanIdsA[3] = { 1517, 1516, 1542 };
  const long long fanIdsB[3] = { 1542, 1544, 1545 };
  EXPECT_FALSE(mmtest::TrianglesIntersectImproperly(fanA, fanIdsA, fanB, fanIdsB));
}

// ---- Mesh building ----------------------------------------------------------------------------

struct MeshSpec
{
  std::vector<std::array<double, 3>> Points;
  std::vector<std::vector<long long>> Cells; // 3 ids: triangle, 2 ids: segment
  std::vector<std::array<long long, 2>> Labels;
  std::vector<int> NodeTypes; // empty: all 0 (every point between two materials)
};

vtkSmartPointer<vtkPolyData> Build(const MeshSpec& spec)
{
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  for (const auto& p : spec.Points)
  {
    points->InsertNextPoint(p.data());
  }
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  for (const auto& cell : spec.Cells)
  {
    std::vector<vtkIdType> ids(cell.begin(), cell.end());
    (cell.size() == 2 ? lines : polys)
      ->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  }
  auto labels = vtkSmartPointer<vtkIntArray>::New(); // any integer type is allowed
  labels->SetName("BoundaryLabels");
  labels->SetNumberOfComponents(2);
  for (const auto& pair : spec.Labels)
  {
    labels->InsertNextTypedTuple(
      std::array<int, 2>{ static_cast<int>(pair[0]), static_cast<int>(pair[1]) }.data());
  }
  auto nodeTypes = vtkSmartPointer<vtkUnsignedCharArray>::New();
  nodeTypes->SetName("NodeType");
  nodeTypes->SetNumberOfValues(static_cast<vtkIdType>(spec.Points.size()));
  for (std::size_t i = 0; i < spec.Points.size(); ++i)
  {
    nodeTypes->SetValue(static_cast<vtkIdType>(i),
      static_cast<unsigned char>(spec.NodeTypes.empty() ? 0 : spec.NodeTypes[i]));
  }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  if (polys->GetNumberOfCells() > 0)
  {
    mesh->SetPolys(polys);
  }
  if (lines->GetNumberOfCells() > 0)
  {
    mesh->SetLines(lines);
  }
  mesh->GetCellData()->AddArray(labels);
  mesh->GetPointData()->AddArray(nodeTypes);
  return mesh;
}

// Tetrahedron with vertices at the origin and at 2 on each axis; material 1 inside,
// background 0 outside (component 1), triangles facing out.
MeshSpec Tetrahedron()
{
  MeshSpec spec;
  spec.Points = { { 0, 0, 0 }, { 2, 0, 0 }, { 0, 2, 0 }, { 0, 0, 2 } };
  spec.Cells = { { 0, 2, 1 }, { 0, 1, 3 }, { 0, 3, 2 }, { 1, 2, 3 } };
  spec.Labels.assign(4, { 1, 0 });
  return spec;
}

bool HasProblem(const mmtest::InvariantReport& report, const std::string& fragment)
{
  for (const std::string& problem : report.problems)
  {
    if (problem.find(fragment) != std::string::npos)
    {
      return true;
    }
  }
  return false;
}

// Voxel boundary surface of a label volume (grid-vertex coordinates, one quad per face
// between different labels, the outside counting as the background), oriented and labelled
// per Documentation/Conventions.md. Each quad is split along the diagonal from its first corner.
MeshSpec VoxelSurface(int nx, int ny, int nz, const std::function<long long(int, int, int)>& label,
  long long background)
{
  MeshSpec spec;
  std::unordered_map<long long, long long> pointOfVertex;
  auto vertex = [&](int i, int j, int k)
  {
    const long long key = (static_cast<long long>(k) * (ny + 1) + j) * (nx + 1) + i;
    auto found = pointOfVertex.find(key);
    if (found != pointOfVertex.end())
    {
      return found->second;
    }
    const long long id = static_cast<long long>(spec.Points.size());
    spec.Points.push_back({ double(i), double(j), double(k) });
    pointOfVertex.emplace(key, id);
    return id;
  };
  const int dims[3] = { nx, ny, nz };
  auto labelAt = [&](const int c[3])
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      if (c[axis] < 0 || c[axis] >= dims[axis])
      {
        return background;
      }
    }
    return label(c[0], c[1], c[2]);
  };
  for (int axis = 0; axis < 3; ++axis)
  {
    const int u = (axis + 1) % 3;
    const int v = (axis + 2) % 3;
    int c[3];
    for (c[axis] = 0; c[axis] <= dims[axis]; ++c[axis])
    {
      for (c[u] = 0; c[u] < dims[u]; ++c[u])
      {
        for (c[v] = 0; c[v] < dims[v]; ++c[v])
        {
          int below[3] = { c[0], c[1], c[2] };
          --below[axis];
          long long first = labelAt(below); // the quad's normal +axis points out of it
          long long second = labelAt(c);
          if (first == second)
          {
            continue;
          }
          int corner[4][3];
          for (int q = 0; q < 4; ++q)
          {
            corner[q][0] = c[0];
            corner[q][1] = c[1];
            corner[q][2] = c[2];
          }
          ++corner[1][u];
          ++corner[2][u];
          ++corner[2][v];
          ++corner[3][v];
          long long ids[4];
          for (int q = 0; q < 4; ++q)
          {
            ids[q] = vertex(corner[q][0], corner[q][1], corner[q][2]);
          }
          const bool swap = first == background || (second != background && first > second);
          if (swap)
          {
            std::swap(first, second);
            spec.Cells.push_back({ ids[0], ids[2], ids[1] });
            spec.Cells.push_back({ ids[0], ids[3], ids[2] });
          }
          else
          {
            spec.Cells.push_back({ ids[0], ids[1], ids[2] });
            spec.Cells.push_back({ ids[0], ids[2], ids[3] });
          }
          spec.Labels.push_back({ first, second });
          spec.Labels.push_back({ first, second });
        }
      }
    }
  }
  return spec;
}

long long PointAt(const MeshSpec& spec, std::array<double, 3> p)
{
  for (std::size_t i = 0; i < spec.Points.size(); ++i)
  {
    if (spec.Points[i] == p)
    {
      return static_cast<long long>(i);
    }
  }
  throw std::runtime_error("no such point");
}

// ---- Invariant reports --------------------------------------------------------------------

TEST(CheckInvariants, ClosedTetrahedronIsValid)
{
  const auto mesh = Build(Tetrahedron());
  const mmtest::InvariantReport report = mmtest::CheckInvariants(mesh, 0);
  ASSERT_TRUE(report.ok()) << mmtest::Describe(report);
  ASSERT_EQ(report.materials.size(), 1u);
  EXPECT_EQ(report.materials[0].label, 1);
  EXPECT_EQ(report.materials[0].cells, 4u);
  EXPECT_EQ(report.materials[0].volume, 8.0 / 6.0); // exact: integer mesh
  // Three right triangles of legs 2, one equilateral of side 2 sqrt(2).
  EXPECT_NEAR(report.materials[0].area, 3 * 2.0 + 2.0 * std::sqrt(3.0), 1e-12);
}

TEST(CheckInvariants, EmptyMeshIsValid)
{
  const auto mesh = vtkSmartPointer<vtkPolyData>::New();
  EXPECT_TRUE(mmtest::CheckInvariants(mesh, 0).ok());
}

TEST(CheckInvariants, FlippedTriangleIsNotClosed)
{
  MeshSpec spec = Tetrahedron();
  std::swap(spec.Cells[3][1], spec.Cells[3][2]);
  const mmtest::InvariantReport report = mmtest::CheckInvariants(Build(spec), 0);
  EXPECT_FALSE(report.ok());
  EXPECT_TRUE(HasProblem(report, "material 1 is not closed")) << mmtest::Describe(report);
}

TEST(CheckInvariants, InsideOutIsNotPositive)
{
  MeshSpec spec = Tetrahedron();
  for (auto& cell : spec.Cells)
  {
    std::swap(cell[1], cell[2]);
  }
  const mmtest::InvariantReport report = mmtest::CheckInvariants(Build(spec), 0);
  EXPECT_TRUE(HasProblem(report, "non-positive volume")) << mmtest::Describe(report);
  EXPECT_FALSE(HasProblem(report, "not closed")) << mmtest::Describe(report);
}

TEST(CheckInvariants, MissingTriangleIsNotClosed)
{
  MeshSpec spec = Tetrahedron();
  spec.Cells.pop_back();
  spec.Labels.pop_back();
  const mmtest::InvariantReport report = mmtest::CheckInvariants(Build(spec), 0);
  EXPECT_TRUE(HasProblem(report, "not closed")) << mmtest::Describe(report);
  // Open surfaces are allowed on request.
  mmtest::InvariantOptions open;
  open.expectClosed = false;
  EXPECT_TRUE(mmtest::CheckInvariants(Build(spec), 0, open).ok());
}

TEST(CheckInvariants, DuplicateTriangle)
{
  MeshSpec spec = Tetrahedron();
  spec.Cells.push_back({ 1, 3, 2 }); // the same points as cell 3, either orientation
  spec.Labels.push_back({ 1, 0 });
  const mmtest::InvariantReport report = mmtest::CheckInvariants(Build(spec), 0);
  EXPECT_TRUE(HasProblem(report, "duplicate cells")) << mmtest::Describe(report);
  EXPECT_TRUE(HasProblem(report, "cells 3 and 4")) << mmtest::Describe(report);
}

TEST(CheckInvariants, CoincidentUnmergedPoints)
{
  MeshSpec spec = Tetrahedron();
  spec.Points.push_back(spec.Points[3]);
  spec.Cells[3][2] = 4; // one face uses the copy of the apex
  const mmtest::InvariantReport report = mmtest::CheckInvariants(Build(spec), 0);
  EXPECT_TRUE(HasProblem(report, "coincident unmerged points; first: points 3 and 4"))
    << mmtest::Describe(report);
}

TEST(CheckInvariants, UnusedPoint)
{
  MeshSpec spec = Tetrahedron();
  spec.Points.push_back({ 5, 5, 5 });
  const mmtest::InvariantReport report = mmtest::CheckInvariants(Build(spec), 0);
  EXPECT_TRUE(HasProblem(report, "unused points; first: point 4")) << mmtest::Describe(report);
}

TEST(CheckInvariants, DegenerateTriangles)
{
  MeshSpec spec = Tetrahedron();
  spec.Cells.push_back({ 0, 1, 1 });
  spec.Labels.push_back({ 1, 0 });
  spec.Points.push_back({ 1, 0, 0 }); // on the edge 0-1
  spec.Cells.push_back({ 0, 1, 4 });
  spec.Labels.push_back({ 1, 0 });
  const mmtest::InvariantReport report = mmtest::CheckInvariants(Build(spec), 0);
  EXPECT_TRUE(HasProblem(report, "repeated point; first: cell 4")) << mmtest::Describe(report);
  EXPECT_TRUE(HasProblem(report, "zero area; first: cell 5")) << mmtest::Describe(report);
}

TEST(CheckInvariants, WrongNodeType)
{
  MeshSpec spec = Tetrahedron();
  spec.NodeTypes = { 0, 0, 2, 0 };
  const mmtest::InvariantReport report = mmtest::CheckInvariants(Build(spec), 0);
  EXPECT_TRUE(HasProblem(report, "first: point 2 has 2, expected 0")) << mmtest::Describe(report);
}

TEST(CheckInvariants, NodeTypeArrayMustExistAsUnsignedChar)
{
  auto mesh = Build(Tetrahedron());
  mesh->GetPointData()->RemoveArray("NodeType");
  EXPECT_TRUE(HasProblem(mmtest::CheckInvariants(mesh, 0), "NodeType is missing"));
  auto wrongType = vtkSmartPointer<vtkIntArray>::New();
  wrongType->SetName("NodeType");
  wrongType->SetNumberOfValues(4);
  wrongType->Fill(0);
  mesh->GetPointData()->AddArray(wrongType);
  EXPECT_TRUE(HasProblem(mmtest::CheckInvariants(mesh, 0), "expected unsigned char"));
}

TEST(CheckInvariants, BoundaryLabelRules)
{
  auto expectProblem = [](std::array<long long, 2> labels, const std::string& fragment)
  {
    MeshSpec spec = Tetrahedron();
    spec.Labels[2] = labels;
    const mmtest::InvariantReport report =
      mmtest::CheckInvariants(Build(spec), 0, mmtest::InvariantOptions{ true, false, { 0, 0, 1 } });
    EXPECT_TRUE(HasProblem(report, fragment)) << mmtest::Describe(report);
  };
  expectProblem({ 1, 1 }, "the same material on both sides; first: cell 2");
  expectProblem({ 0, 1 }, "the background as component 0; first: cell 2");
  expectProblem({ 3, 2 }, "component 0 > component 1");

  auto mesh = Build(Tetrahedron());
  mesh->GetCellData()->RemoveArray("BoundaryLabels");
  EXPECT_TRUE(HasProblem(mmtest::CheckInvariants(mesh, 0), "BoundaryLabels is missing"));
  auto oneComponent = vtkSmartPointer<vtkIntArray>::New();
  oneComponent->SetName("BoundaryLabels");
  oneComponent->SetNumberOfValues(4);
  oneComponent->Fill(1);
  mesh->GetCellData()->AddArray(oneComponent);
  EXPECT_TRUE(HasProblem(mmtest::CheckInvariants(mesh, 0), "1 components, expected 2"));

  // 64-bit labels beyond the range of double are read exactly.
  auto wide = vtkSmartPointer<vtkTypeInt64Array>::New();
  wide->SetName("BoundaryLabels");
  wide->SetNumberOfComponents(2);
  const long long huge = (1LL << 62) + 1;
  for (int i = 0; i < 4; ++i)
  {
    wide->InsertNextTypedTuple(std::array<vtkTypeInt64, 2>{ huge, 0 }.data());
  }
  mesh->GetCellData()->RemoveArray("BoundaryLabels");
  mesh->GetCellData()->AddArray(wide);
  const mmtest::InvariantReport report = mmtest::CheckInvariants(mesh, 0);
  ASSERT_TRUE(report.ok()) << mmtest::Describe(report);
  EXPECT_EQ(report.materials.at(0).label, huge);
}

TEST(CheckInvariants, CellTypes)
{
  MeshSpec spec = Tetrahedron();
  spec.Cells.push_back({ 0, 1 });
  spec.Labels.push_back({ 1, 0 });
  EXPECT_TRUE(HasProblem(mmtest::CheckInvariants(Build(spec), 0), "mixes"));

  MeshSpec quad;
  quad.Points = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 } };
  quad.Cells = { { 0, 1, 2, 3 } };
  quad.Labels = { { 1, 0 } };
  EXPECT_TRUE(HasProblem(mmtest::CheckInvariants(Build(quad), 0), "not triangles; first: cell 0"));
}

TEST(CheckInvariants, IntersectingClosedSurfaces)
{
  // Two closed tetrahedra of different materials, the second piercing the first.
  MeshSpec spec = Tetrahedron();
  for (int i = 0; i < 4; ++i)
  {
    const auto& p = spec.Points[i];
    spec.Points.push_back({ p[0] + 0.5, p[1] + 0.5, p[2] + 0.5 });
    std::vector<long long> cell = spec.Cells[i];
    for (long long& id : cell)
    {
      id += 4;
    }
    spec.Cells.push_back(cell);
    spec.Labels.push_back({ 2, 0 });
  }
  const mmtest::InvariantReport report = mmtest::CheckInvariants(Build(spec), 0);
  EXPECT_TRUE(HasProblem(report, "intersect improperly")) << mmtest::Describe(report);
  EXPECT_EQ(report.problems.size(), 1u) << mmtest::Describe(report);
  mmtest::InvariantOptions noIntersections;
  noIntersections.checkIntersections = false;
  EXPECT_TRUE(mmtest::CheckInvariants(Build(spec), 0, noIntersections).ok());
}

// Three half-planes (quads 2 x 1 cells) meet along the z axis: a junction line with points
// at z = 0, 1, 2 between materials 1, 2, 3. The middle point has exactly two neighbours on
// the line (an edge node), the ends one each (corners).
TEST(CheckInvariants, ThreeMaterialJunctionLine)
{
  MeshSpec spec;
  for (int z = 0; z <= 2; ++z)
  {
    spec.Points.push_back({ 0, 0, double(z) });
  }
  // Half-plane directions, the materials on each side and the direction from the smaller
  // label into the larger one.
  struct Sheet
  {
    std::array<double, 3> Direction;
    std::array<long long, 2> Labels;
    std::array<double, 3> Normal;
  };
  const Sheet sheets[3] = { { { 0, 2, 0 }, { 1, 2 }, { -1, 0, 0 } },
    { { -2, 0, 0 }, { 2, 3 }, { 0, -1, 0 } }, { { 2, -2, 0 }, { 1, 3 }, { -1, -1, 0 } } };
  auto addOriented = [&](long long p, long long q, long long r, const Sheet& sheet)
  {
    const auto& a = spec.Points[p];
    const auto& b = spec.Points[q];
    const auto& c = spec.Points[r];
    const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
    const double n[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
      u[0] * v[1] - u[1] * v[0] };
    const bool along = n[0] * sheet.Normal[0] + n[1] * sheet.Normal[1] + n[2] * sheet.Normal[2] > 0;
    spec.Cells.push_back(
      along ? std::vector<long long>{ p, q, r } : std::vector<long long>{ p, r, q });
    spec.Labels.push_back(sheet.Labels);
  };
  for (const Sheet& sheet : sheets)
  {
    const long long outer = static_cast<long long>(spec.Points.size());
    for (int z = 0; z <= 2; ++z)
    {
      spec.Points.push_back({ sheet.Direction[0], sheet.Direction[1], double(z) });
    }
    for (int z = 0; z < 2; ++z)
    {
      addOriented(z, outer + z, outer + z + 1, sheet);
      addOriented(z, outer + z + 1, z + 1, sheet);
    }
  }
  spec.NodeTypes.assign(spec.Points.size(), 0);
  spec.NodeTypes[0] = 2;
  spec.NodeTypes[1] = 1;
  spec.NodeTypes[2] = 2;
  mmtest::InvariantOptions open;
  open.expectClosed = false;
  const mmtest::InvariantReport report = mmtest::CheckInvariants(Build(spec), 0, open);
  EXPECT_TRUE(report.ok()) << mmtest::Describe(report);

  spec.NodeTypes[1] = 2;
  EXPECT_TRUE(HasProblem(mmtest::CheckInvariants(Build(spec), 0, open),
    "first: point 1 has 2, expected 1 (materials {1,2,3})"));
  spec.NodeTypes[1] = 1;
  spec.NodeTypes[0] = 1;
  EXPECT_TRUE(
    HasProblem(mmtest::CheckInvariants(Build(spec), 0, open), "first: point 0 has 1, expected 2"));
}

// Two unit voxels, materials 1 and 2, in the background: a closed three-material surface.
// The junction square at x = 1 is split along the diagonal (1,0,0)-(1,1,1), which gives
// those two points three full neighbours (corners) and the other two exactly two (edge).
TEST(CheckInvariants, TwoVoxelBoxWithJunctionSquare)
{
  MeshSpec spec = VoxelSurface(
    2, 1, 1, [](int i, int, int) { return i == 0 ? 1LL : 2LL; }, 0);
  spec.NodeTypes.assign(spec.Points.size(), 0);
  spec.NodeTypes[PointAt(spec, { 1, 0, 0 })] = 2;
  spec.NodeTypes[PointAt(spec, { 1, 1, 1 })] = 2;
  spec.NodeTypes[PointAt(spec, { 1, 1, 0 })] = 1;
  spec.NodeTypes[PointAt(spec, { 1, 0, 1 })] = 1;
  const mmtest::InvariantReport report = mmtest::CheckInvariants(Build(spec), 0);
  ASSERT_TRUE(report.ok()) << mmtest::Describe(report);
  ASSERT_EQ(report.materials.size(), 2u);
  for (const auto& material : report.materials)
  {
    EXPECT_EQ(material.cells, 12u);
    EXPECT_EQ(material.volume, 1.0);
    EXPECT_DOUBLE_EQ(material.area, 6.0);
  }
}

// ---- 2D ---------------------------------------------------------------------------------------

MeshSpec UnitSquareOutline()
{
  MeshSpec spec;
  spec.Points = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 } };
  // Counter-clockwise seen from +z: (b - a) x z points out of material 1.
  spec.Cells = { { 0, 1 }, { 1, 2 }, { 2, 3 }, { 3, 0 } };
  spec.Labels.assign(4, { 1, 0 });
  return spec;
}

TEST(CheckInvariants, SquareOutline2D)
{
  const mmtest::InvariantReport report = mmtest::CheckInvariants(Build(UnitSquareOutline()), 0);
  ASSERT_TRUE(report.ok()) << mmtest::Describe(report);
  ASSERT_EQ(report.materials.size(), 1u);
  EXPECT_EQ(report.materials[0].volume, 1.0);
  EXPECT_EQ(report.materials[0].area, 4.0);

  // Seen from -z the same outline runs clockwise: inside out.
  mmtest::InvariantOptions fromBelow;
  fromBelow.planeNormal[2] = -1;
  EXPECT_TRUE(HasProblem(
    mmtest::CheckInvariants(Build(UnitSquareOutline()), 0, fromBelow), "non-positive area"));

  MeshSpec flipped = UnitSquareOutline();
  std::swap(flipped.Cells[1][0], flipped.Cells[1][1]);
  EXPECT_TRUE(HasProblem(mmtest::CheckInvariants(Build(flipped), 0),
    "material 1 is not closed and consistently oriented: 2 unbalanced points"));
}

// ---- MeasureMaterials ---------------------------------------------------------------------

TEST(MeasureMaterials, UnitCubeSurface)
{
  for (const double shift : { 0.0, 1e6 })
  {
    MeshSpec spec = VoxelSurface(
      1, 1, 1, [](int, int, int) { return 7LL; }, 0);
    std::vector<double> points;
    for (const auto& p : spec.Points)
    {
      points.insert(points.end(), { p[0] + shift, p[1] - shift, p[2] + shift });
    }
    std::vector<long long> ids;
    std::vector<long long> labels;
    for (std::size_t i = 0; i < spec.Cells.size(); ++i)
    {
      ids.insert(ids.end(), spec.Cells[i].begin(), spec.Cells[i].end());
      labels.insert(labels.end(), spec.Labels[i].begin(), spec.Labels[i].end());
    }
    const auto measures = m3c::MeasureMaterials(points.data(), spec.Points.size(), ids.data(), 3,
      spec.Cells.size(), labels.data(), 0, nullptr);
    ASSERT_EQ(measures.size(), 1u);
    EXPECT_EQ(measures[0].label, 7);
    EXPECT_EQ(measures[0].cells, 12u);
    EXPECT_DOUBLE_EQ(measures[0].area, 6.0);
    EXPECT_DOUBLE_EQ(measures[0].volume, 1.0);

    // With the background taken as an ordinary label, it sees the cube from outside.
    const auto both = m3c::MeasureMaterials(points.data(), spec.Points.size(), ids.data(), 3,
      spec.Cells.size(), labels.data(), -1, nullptr);
    ASSERT_EQ(both.size(), 2u);
    EXPECT_EQ(both[0].label, 0);
    EXPECT_DOUBLE_EQ(both[0].volume, -1.0);
  }
}

TEST(MeasureMaterials, UnitSquare2D)
{
  const double points[] = { 0, 0, 5, 1, 0, 5, 1, 1, 5, 0, 1, 5 };
  const long long ids[] = { 0, 1, 1, 2, 2, 3, 3, 0 };
  const long long labels[] = { 1, 0, 1, 0, 1, 0, 1, 0 };
  const double normal[3] = { 0, 0, 3 }; // need not be unit length
  const auto measures = m3c::MeasureMaterials(points, 4, ids, 2, 4, labels, 0, normal);
  ASSERT_EQ(measures.size(), 1u);
  EXPECT_EQ(measures[0].cells, 4u);
  EXPECT_DOUBLE_EQ(measures[0].area, 4.0);
  EXPECT_DOUBLE_EQ(measures[0].volume, 1.0);
}

TEST(MeasureMaterials, RejectsBadInput)
{
  const double points[] = { 0, 0, 0, 1, 0, 0 };
  const long long ids[] = { 0, 1 };
  const long long badIds[] = { 0, 2 };
  const long long labels[] = { 1, 0 };
  const double zero[3] = { 0, 0, 0 };
  const double z[3] = { 0, 0, 1 };
  EXPECT_THROW(m3c::MeasureMaterials(points, 2, ids, 4, 1, labels, 0, z), std::invalid_argument);
  EXPECT_THROW(m3c::MeasureMaterials(points, 2, ids, 2, 1, labels, 0, zero), std::invalid_argument);
  EXPECT_THROW(m3c::MeasureMaterials(points, 2, badIds, 2, 1, labels, 0, z), std::out_of_range);
}

// ---- Whole-mesh search at scale -------------------------------------------------------------

double SecondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Icosphere: an icosahedron subdivided `levels` times, 20 * 4^levels triangles.
vtkSmartPointer<vtkPolyData> Icosphere(int levels)
{
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<std::array<double, 3>> points = { { -1, t, 0 }, { 1, t, 0 }, { -1, -t, 0 },
    { 1, -t, 0 }, { 0, -1, t }, { 0, 1, t }, { 0, -1, -t }, { 0, 1, -t }, { t, 0, -1 }, { t, 0, 1 },
    { -t, 0, -1 }, { -t, 0, 1 } };
  std::vector<std::array<long long, 3>> faces = { { 0, 11, 5 }, { 0, 5, 1 }, { 0, 1, 7 },
    { 0, 7, 10 }, { 0, 10, 11 }, { 1, 5, 9 }, { 5, 11, 4 }, { 11, 10, 2 }, { 10, 7, 6 },
    { 7, 1, 8 }, { 3, 9, 4 }, { 3, 4, 2 }, { 3, 2, 6 }, { 3, 6, 8 }, { 3, 8, 9 }, { 4, 9, 5 },
    { 2, 4, 11 }, { 6, 2, 10 }, { 8, 6, 7 }, { 9, 8, 1 } };
  auto normalize = [](std::array<double, 3>& p)
  {
    const double length = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    for (double& x : p)
    {
      x /= length;
    }
  };
  for (auto& p : points)
  {
    normalize(p);
  }
  for (int level = 0; level < levels; ++level)
  {
    std::unordered_map<std::uint64_t, long long> midpoints;
    auto midpoint = [&](long long a, long long b)
    {
      const std::uint64_t key = (static_cast<std::uint64_t>(std::min(a, b)) << 32) |
        static_cast<std::uint64_t>(std::max(a, b));
      auto found = midpoints.find(key);
      if (found != midpoints.end())
      {
        return found->second;
      }
      std::array<double, 3> m;
      for (int k = 0; k < 3; ++k)
      {
        m[k] = 0.5 * (points[a][k] + points[b][k]);
      }
      normalize(m);
      points.push_back(m);
      const long long id = static_cast<long long>(points.size()) - 1;
      midpoints.emplace(key, id);
      return id;
    };
    std::vector<std::array<long long, 3>> finer;
    finer.reserve(4 * faces.size());
    for (const auto& f : faces)
    {
      const long long ab = midpoint(f[0], f[1]);
      const long long bc = midpoint(f[1], f[2]);
      const long long ca = midpoint(f[2], f[0]);
      finer.push_back({ f[0], ab, ca });
      finer.push_back({ f[1], bc, ab });
      finer.push_back({ f[2], ca, bc });
      finer.push_back({ ab, bc, ca });
    }
    faces.swap(finer);
  }
  auto vtkPointsOut = vtkSmartPointer<vtkPoints>::New();
  vtkPointsOut->SetDataTypeToDouble();
  vtkPointsOut->SetNumberOfPoints(static_cast<vtkIdType>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    vtkPointsOut->SetPoint(static_cast<vtkIdType>(i), points[i].data());
  }
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  polys->AllocateExact(
    static_cast<vtkIdType>(faces.size()), 3 * static_cast<vtkIdType>(faces.size()));
  for (const auto& f : faces)
  {
    const vtkIdType ids[3] = { f[0], f[1], f[2] };
    polys->InsertNextCell(3, ids);
  }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(vtkPointsOut);
  mesh->SetPolys(polys);
  return mesh;
}

TEST(FindIntersectingTriangles, SmallMeshReportsCellIds)
{
  MeshSpec spec = Tetrahedron();
  spec.Points.push_back({ 0.5, 0.5, -1 });
  spec.Points.push_back({ 0.5, 0.5, 1 });
  spec.Points.push_back({ 3, 3, 3 });
  spec.Cells.push_back({ 4, 5, 6 }); // pierces the base (cell 0) and the slanted face (3)
  spec.Labels.push_back({ 2, 0 });
  const auto pairs = mmtest::FindIntersectingTriangles(Build(spec));
  ASSERT_EQ(pairs.size(), 2u);
  EXPECT_EQ(pairs[0], std::make_pair(vtkIdType(0), vtkIdType(4)));
  EXPECT_EQ(pairs[1], std::make_pair(vtkIdType(3), vtkIdType(4)));
  EXPECT_EQ(mmtest::FindIntersectingTriangles(Build(spec), 1).size(), 1u);
  EXPECT_TRUE(mmtest::FindIntersectingTriangles(Build(Tetrahedron())).empty());
}

TEST(FindIntersectingTriangles, MillionTriangleSphereIsClean)
{
  const auto mesh = Icosphere(8); // 1,310,720 triangles, double coordinates
  ASSERT_EQ(mesh->GetNumberOfCells(), 1310720);
  const auto start = std::chrono::steady_clock::now();
  const auto pairs = mmtest::FindIntersectingTriangles(mesh);
  const double seconds = SecondsSince(start);
  std::cout << "[ timing ] icosphere " << mesh->GetNumberOfCells()
            << " triangles (double test): " << seconds << " s" << std::endl;
  EXPECT_TRUE(pairs.empty());
  EXPECT_LT(seconds, 20.0);

  // One triangle through the sphere's wall must be found among them all.
  const vtkIdType a = mesh->GetPoints()->InsertNextPoint(0.99, 0.0, 0.0);
  const vtkIdType b = mesh->GetPoints()->InsertNextPoint(1.01, 0.0, 0.0);
  const vtkIdType c = mesh->GetPoints()->InsertNextPoint(1.0, 0.003, 0.0);
  const vtkIdType ids[3] = { a, b, c };
  mesh->GetPolys()->InsertNextCell(3, ids);
  mesh->Modified();
  const auto found = mmtest::FindIntersectingTriangles(mesh);
  ASSERT_FALSE(found.empty());
  for (const auto& pair : found)
  {
    EXPECT_EQ(pair.second, 1310720);
  }
}

// Digital ball: voxels whose centres lie within the radius. Its voxel surface has integer
// coordinates (the exact test) and many coplanar neighbours, a hard case for false alarms.
TEST(FindIntersectingTriangles, MillionTriangleVoxelBallIsClean)
{
  const int n = 330;
  const double radius = 163.0;
  std::vector<unsigned char> inside(static_cast<std::size_t>(n) * n * n);
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        const double x = i + 0.5 - n / 2.0;
        const double y = j + 0.5 - n / 2.0;
        const double z = k + 0.5 - n / 2.0;
        inside[(static_cast<std::size_t>(k) * n + j) * n + i] =
          x * x + y * y + z * z <= radius * radius;
      }
    }
  }
  MeshSpec spec = VoxelSurface(
    n, n, n,
    [&](int i, int j, int k)
    { return static_cast<long long>(inside[(static_cast<std::size_t>(k) * n + j) * n + i]); },
    0);
  const auto mesh = Build(spec);
  std::cout << "[ timing ] voxel ball " << mesh->GetNumberOfCells() << " triangles" << std::endl;
  ASSERT_GT(mesh->GetNumberOfCells(), 1000000);

  auto start = std::chrono::steady_clock::now();
  const auto pairs = mmtest::FindIntersectingTriangles(mesh);
  const double searchSeconds = SecondsSince(start);
  std::cout << "[ timing ] voxel ball intersection search (exact test): " << searchSeconds << " s"
            << std::endl;
  EXPECT_TRUE(pairs.empty());
  // A bound against a search gone quadratic (hours), not a speed test; the sanitizer
  // build is 5-10 times slower (22.7 s there under load).
#if defined(__SANITIZE_ADDRESS__)
  EXPECT_LT(searchSeconds, 120.0);
#else
  EXPECT_LT(searchSeconds, 20.0);
#endif

  start = std::chrono::steady_clock::now();
  const mmtest::InvariantReport report = mmtest::CheckInvariants(mesh, 0);
  std::cout << "[ timing ] voxel ball CheckInvariants: " << SecondsSince(start) << " s"
            << std::endl;
  EXPECT_TRUE(report.ok()) << mmtest::Describe(report);
  ASSERT_EQ(report.materials.size(), 1u);
  const double voxelCount = static_cast<double>(std::count(inside.begin(), inside.end(), 1));
  EXPECT_EQ(report.materials[0].volume, voxelCount);

  // Anisotropic spacing: the same surface through the double test, where coplanar
  // neighbours are coplanar only up to rounding.
  vtkPoints* points = mesh->GetPoints();
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    double p[3];
    points->GetPoint(i, p);
    points->SetPoint(i, 0.3 * p[0] + 12.7, 0.45 * p[1] - 3.1, 1.1 * p[2]);
  }
  points->Modified();
  start = std::chrono::steady_clock::now();
  EXPECT_TRUE(mmtest::FindIntersectingTriangles(mesh).empty());
  std::cout << "[ timing ] voxel ball intersection search, spacing (0.3, 0.45, 1.1) (double test): "
            << SecondsSince(start) << " s" << std::endl;
}
}
