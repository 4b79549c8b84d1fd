// One material's surface out of the shared one (MaterialSurface.h) on hand-made cells: the
// material's cells, the ones where it is component 1 reversed, closed and outward (positive
// volume), its points renumbered compactly in the shared order, the shared face the same
// points in opposite orders; segments of a 2D surface alike; bad arguments refused.
#include "HandMadeCells.h"
#include "MaterialClosure.h"
#include "MaterialSurface.h"

#include <gtest/gtest.h>

#include <array>
#include <cstddef>
#include <stdexcept>
#include <vector>

namespace
{
using mmtest::Cells;
using mmtest::TetrahedraPoints;
using mmtest::TwoTetrahedra;

std::vector<m3c::MaterialSurface> Extract(
  const Cells& cells, std::vector<long long> labels, std::size_t numPoints = 5)
{
  return m3c::ExtractMaterialSurfaces(
    cells.Points.data(), cells.Size, cells.Count(), numPoints, cells.Labels.data(), labels);
}

// Signed volume enclosed by the material's triangles (divergence theorem), from the shared
// coordinates through SharedPointIds.
double Volume(const m3c::MaterialSurface& surface, const std::vector<double>& points)
{
  double sixTimes = 0.0;
  for (std::size_t cell = 0; cell < surface.CellPoints.size() / 3; ++cell)
  {
    std::array<const double*, 3> p;
    for (int k = 0; k < 3; ++k)
    {
      p[k] = &points[3 * surface.SharedPointIds[surface.CellPoints[3 * cell + k]]];
    }
    sixTimes += p[0][0] * (p[1][1] * p[2][2] - p[1][2] * p[2][1]) -
      p[0][1] * (p[1][0] * p[2][2] - p[1][2] * p[2][0]) +
      p[0][2] * (p[1][0] * p[2][1] - p[1][1] * p[2][0]);
  }
  return sixTimes / 6.0;
}

// The material's cells as a surface of its own (the material inside, its neighbours
// outside), for the closure count.
std::size_t UnmatchedEdges(const m3c::MaterialSurface& surface, int cellSize)
{
  std::vector<long long> pairs;
  for (const long long neighbour : surface.Neighbours)
  {
    pairs.insert(pairs.end(), { surface.Label, neighbour });
  }
  for (const auto& [label, count] : m3c::CountUnmatchedEdges(
         surface.CellPoints.data(), cellSize, surface.Neighbours.size(), pairs.data(), -1))
  {
    if (label == surface.Label)
    {
      return count;
    }
  }
  return static_cast<std::size_t>(-1);
}

// The cell's corners as shared point ids.
std::vector<long long> SharedCorners(
  const m3c::MaterialSurface& surface, std::size_t cell, int size)
{
  std::vector<long long> corners;
  for (int k = 0; k < size; ++k)
  {
    corners.push_back(surface.SharedPointIds[surface.CellPoints[size * cell + k]]);
  }
  return corners;
}
}

TEST(MaterialSurface, EachMaterialIsClosedAndOutward)
{
  const auto surfaces = Extract(TwoTetrahedra(), { 1, 2 });
  ASSERT_EQ(surfaces.size(), 2u);
  for (const m3c::MaterialSurface& surface : surfaces)
  {
    SCOPED_TRACE(surface.Label);
    EXPECT_EQ(surface.CellPoints.size(), 12u);
    EXPECT_EQ(UnmatchedEdges(surface, 3), 0u);
    EXPECT_NEAR(Volume(surface, TetrahedraPoints), 1.0 / 6.0, 1e-15);
  }
  EXPECT_EQ(surfaces[0].SharedCellIds, (std::vector<std::size_t>{ 3, 4, 5, 6 }));
  EXPECT_EQ(surfaces[0].Neighbours, (std::vector<long long>{ 2, 0, 0, 0 }));
  EXPECT_EQ(surfaces[1].SharedCellIds, (std::vector<std::size_t>{ 0, 1, 2, 3 }));
  EXPECT_EQ(surfaces[1].Neighbours, (std::vector<long long>{ 0, 0, 0, 1 }));
}

TEST(MaterialSurface, PointsAreRenumberedCompactlyInSharedOrder)
{
  const auto surfaces = Extract(TwoTetrahedra(), { 2, 1 });
  EXPECT_EQ(surfaces[0].Label, 2);
  EXPECT_EQ(surfaces[0].SharedPointIds, (std::vector<long long>{ 0, 1, 2, 4 }));
  EXPECT_EQ(surfaces[1].SharedPointIds, (std::vector<long long>{ 0, 1, 2, 3 }));
  // Material 2's apex (shared id 4) is its local point 3.
  EXPECT_EQ(
    std::vector<long long>(surfaces[0].CellPoints.begin(), surfaces[0].CellPoints.begin() + 3),
    (std::vector<long long>{ 0, 3, 1 }));
}

TEST(MaterialSurface, SharedFaceHasOppositeOrientations)
{
  const auto surfaces = Extract(TwoTetrahedra(), { 1, 2 });
  // Cell 3 of the shared surface: material 1's first cell, material 2's last.
  EXPECT_EQ(SharedCorners(surfaces[0], 0, 3), (std::vector<long long>{ 0, 2, 1 }));
  EXPECT_EQ(SharedCorners(surfaces[1], 3, 3), (std::vector<long long>{ 0, 1, 2 }));
}

TEST(MaterialSurface, ReversesSegmentsOfA2DSurface)
{
  // The unit square, material 1, beside the square [1, 2] x [0, 1], material 2; segments
  // run counter-clockwise around component 0 ((b - a) x z points out of it).
  Cells cells;
  cells.Size = 2;
  cells.Add({ 0, 1 }, 1, 0);
  cells.Add({ 1, 4 }, 2, 0);
  cells.Add({ 4, 5 }, 2, 0);
  cells.Add({ 5, 2 }, 2, 0);
  cells.Add({ 1, 2 }, 1, 2);
  cells.Add({ 2, 3 }, 1, 0);
  cells.Add({ 3, 0 }, 1, 0);
  const auto surfaces = Extract(cells, { 1, 2 }, 6);
  for (const m3c::MaterialSurface& surface : surfaces)
  {
    EXPECT_EQ(surface.CellPoints.size(), 8u);
    EXPECT_EQ(UnmatchedEdges(surface, 2), 0u);
  }
  EXPECT_EQ(SharedCorners(surfaces[0], 1, 2), (std::vector<long long>{ 1, 2 }));
  EXPECT_EQ(SharedCorners(surfaces[1], 3, 2), (std::vector<long long>{ 2, 1 }));
}

TEST(MaterialSurface, AbsentLabelGivesAnEmptySurface)
{
  const auto surfaces = Extract(TwoTetrahedra(), { 7 });
  ASSERT_EQ(surfaces.size(), 1u);
  EXPECT_EQ(surfaces[0].Label, 7);
  EXPECT_TRUE(surfaces[0].CellPoints.empty());
  EXPECT_TRUE(surfaces[0].SharedPointIds.empty());
}

TEST(MaterialSurface, RefusesBadArguments)
{
  Cells cells = TwoTetrahedra();
  EXPECT_THROW(Extract(cells, { 1, 2, 1 }), std::invalid_argument);
  cells.Size = 4;
  EXPECT_THROW(Extract(cells, { 1 }), std::invalid_argument);
  EXPECT_THROW(Extract(TwoTetrahedra(), { 1 }, 4), std::out_of_range);
  cells = TwoTetrahedra();
  cells.Points[5] = -1;
  EXPECT_THROW(Extract(cells, { 1 }), std::out_of_range);
}
