// m3c::FindCrossingCells, the smoothing filter's crossing guard, against hand-made pairs
// and against the independent pair test of MeshChecks on random triangle sets and on
// jittered extractor surfaces (whose closed fans take the search's certificate path).
#include "CellCrossings.h"
#include "CompressedLists.h"
#include "MeshChecks.h"
#include "TestImages.h"
#include "vtkMultiMaterialMarchingCubes.h"

#include <vtkCellArray.h>
#include <vtkDataArrayRange.h>
#include <vtkImageData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <vector>

namespace
{
std::vector<std::size_t> Crossing(
  const std::vector<double>& points, const std::vector<long long>& cells, int cellSize = 3)
{
  return m3c::FindCrossingCells(points.data(), cells.data(), cellSize, cells.size() / cellSize);
}

// A base triangle (0 1 2) in z = 0 and a second triangle (3 4 5 or sharing ids).
const std::vector<double> BasePoints{ 0, 0, 0, 4, 0, 0, 0, 4, 0 };

std::vector<double> With(std::vector<double> points, std::initializer_list<double> more)
{
  points.insert(points.end(), more);
  return points;
}

TEST(CellCrossings, HandMadePairs)
{
  using Cells = std::vector<long long>;
  const std::vector<std::size_t> both{ 0, 1 }, none{};
  // Separate, piercing, touching at a vertex without sharing it.
  EXPECT_EQ(
    Crossing(With(BasePoints, { 0, 0, 1, 4, 0, 1, 0, 4, 1 }), Cells{ 0, 1, 2, 3, 4, 5 }), none);
  EXPECT_EQ(
    Crossing(With(BasePoints, { 1, 1, -1, 1, 1, 1, 3, 3, 1 }), Cells{ 0, 1, 2, 3, 4, 5 }), both);
  EXPECT_EQ(
    Crossing(With(BasePoints, { 1, 1, 0, 1, 1, 3, 3, 3, 3 }), Cells{ 0, 1, 2, 3, 4, 5 }), both);
  // Sharing vertex 0: a fan neighbour is fine, a wedge inside the base is not.
  EXPECT_EQ(Crossing(With(BasePoints, { -4, 1, 0, -1, 4, 0 }), Cells{ 0, 1, 2, 0, 4, 3 }), none);
  EXPECT_EQ(Crossing(With(BasePoints, { 3, 1, 0, 1, 3, 0 }), Cells{ 0, 1, 2, 0, 3, 4 }), both);
  // Sharing vertex 0, not coplanar: the other triangle dips through the base.
  EXPECT_EQ(Crossing(With(BasePoints, { 2, 1, -1, 1, 2, 1 }), Cells{ 0, 1, 2, 0, 3, 4 }), both);
  EXPECT_EQ(Crossing(With(BasePoints, { 2, 1, 1, 1, 2, 2 }), Cells{ 0, 1, 2, 0, 3, 4 }), none);
  // Sharing edge 0-1: a flat neighbour or a fold upwards is fine, folded flat back is not.
  EXPECT_EQ(Crossing(With(BasePoints, { 2, -3, 0 }), Cells{ 0, 1, 2, 1, 0, 3 }), none);
  EXPECT_EQ(Crossing(With(BasePoints, { 2, 1, 2 }), Cells{ 0, 1, 2, 1, 0, 3 }), none);
  EXPECT_EQ(Crossing(With(BasePoints, { 2, 1, 0 }), Cells{ 0, 1, 2, 1, 0, 3 }), both);
  // The same triangle twice; a degenerate one is ignored.
  EXPECT_EQ(Crossing(BasePoints, Cells{ 0, 1, 2, 2, 0, 1 }), both);
  EXPECT_EQ(Crossing(BasePoints, Cells{ 0, 1, 2, 0, 0, 1 }), none);
}

TEST(CellCrossings, Segments)
{
  using Cells = std::vector<long long>;
  const std::vector<double> points{ 0, 0, 0, 2, 2, 0, 0, 2, 0, 2, 0, 0, 1, 1, 0, 4, 4, 0 };
  EXPECT_EQ(Crossing(points, Cells{ 0, 1, 2, 3 }, 2), (std::vector<std::size_t>{ 0, 1 }));
  EXPECT_EQ(Crossing(points, Cells{ 0, 2, 2, 1 }, 2), (std::vector<std::size_t>{}));
  // Collinear, sharing point 1, one folding back over the other.
  EXPECT_EQ(Crossing(points, Cells{ 0, 1, 1, 4 }, 2), (std::vector<std::size_t>{ 0, 1 }));
  EXPECT_EQ(Crossing(points, Cells{ 0, 1, 1, 5 }, 2), (std::vector<std::size_t>{}));
}

TEST(CellCrossings, CandidatesLimitThePairsJudged)
{
  const std::vector<double> points =
    With(With(BasePoints, { 1, 1, -1, 1, 1, 1, 3, 3, 1 }), { 10, 0, 0, 14, 0, 0, 10, 4, 0 });
  const std::vector<long long> cells{ 0, 1, 2, 3, 4, 5, 6, 7, 8 };
  const std::vector<char> third{ 0, 0, 1 }, first{ 1, 0, 0 };
  EXPECT_TRUE(m3c::FindCrossingCells(points.data(), cells.data(), 3, 3, 1e-8, &third).empty());
  EXPECT_EQ(m3c::FindCrossingCells(points.data(), cells.data(), 3, 3, 1e-8, &first),
    (std::vector<std::size_t>{ 0, 1 }));
}

// Cells of the pairs the brute-force pair test of MeshChecks calls improper (among the
// pairs with a flagged cell, when flags are given).
std::set<std::size_t> BruteForceCrossings(const std::vector<double>& points,
  const std::vector<long long>& cells, const std::vector<char>* candidates = nullptr)
{
  std::set<std::size_t> crossing;
  const std::size_t count = cells.size() / 3;
  for (std::size_t i = 0; i < count; ++i)
  {
    for (std::size_t j = i + 1; j < count; ++j)
    {
      if (candidates && !(*candidates)[i] && !(*candidates)[j])
      {
        continue;
      }
      double a[3][3], b[3][3];
      for (int v = 0; v < 3; ++v)
      {
        for (int k = 0; k < 3; ++k)
        {
          a[v][k] = points[3 * cells[3 * i + v] + k];
          b[v][k] = points[3 * cells[3 * j + v] + k];
        }
      }
      if (mmtest::TrianglesIntersectImproperly(a, &cells[3 * i], b, &cells[3 * j]))
      {
        crossing.insert(i);
        crossing.insert(j);
      }
    }
  }
  return crossing;
}

// The extractor's surface of a small random label image: closed, crossing-free.
void ExtractRandomSurface(unsigned seed, std::vector<double>& points, std::vector<long long>& cells)
{
  const int dims[3] = { 9, 8, 7 };
  vtkNew<vtkMultiMaterialMarchingCubes> extractor;
  extractor->SetInputData(
    mmtest::MakeImage<vtkUnsignedCharArray>(dims, mmtest::RandomLabels(dims, 4, 0.1, seed)));
  extractor->Update();
  vtkPolyData* surface = extractor->GetOutput();
  const auto coordinates = vtk::DataArrayValueRange<3>(surface->GetPoints()->GetData());
  points.assign(coordinates.begin(), coordinates.end());
  const auto ids = vtk::DataArrayValueRange<1>(surface->GetPolys()->GetConnectivityArray());
  cells.assign(ids.begin(), ids.end());
}

// A fan whose six corners turn twice around its centre, each seen positively along the
// z axis: a height field around every rim edge, yet two of its triangles cross. The
// search must not take it for an embedded fan.
TEST(CellCrossings, FanTurningTwiceIsNotCertified)
{
  const double pi = 3.14159265358979323846;
  const double heights[6] = { 0, 0.6, 0.45, 0.3, 0.15, 0.3 };
  std::vector<double> points{ 0, 0, 0 };
  std::vector<long long> cells;
  for (int i = 0; i < 6; ++i)
  {
    const double angle = 2 * pi * i / 3;
    points.insert(points.end(), { std::cos(angle), std::sin(angle), heights[i] });
    cells.insert(cells.end(), { 0, 1 + i, 1 + (i + 1) % 6 });
  }
  const std::set<std::size_t> expected = BruteForceCrossings(points, cells);
  EXPECT_TRUE(expected.count(0) && expected.count(3));
  const std::vector<std::size_t> found = Crossing(points, cells);
  EXPECT_EQ(std::set<std::size_t>(found.begin(), found.end()), expected);
}

// Closed multi-material surfaces with every point jittered: most fans stay embedded (the
// search certifies them instead of testing their pairs), some fold or cross. The search
// must still find exactly the cells of the improper pairs, with and without candidates.
TEST(CellCrossings, AgreesWithBruteForceOnJitteredSurfaces)
{
  std::mt19937 random(11);
  int crossingSurfaces = 0, cleanSurfaces = 0;
  for (const double jitter : { 0.02, 0.1, 0.25, 0.45 })
  {
    for (unsigned seed = 1; seed <= 3; ++seed)
    {
      std::vector<double> points;
      std::vector<long long> cells;
      ExtractRandomSurface(seed, points, cells);
      std::uniform_real_distribution<double> offset(-jitter, jitter);
      for (double& x : points)
      {
        x += offset(random);
      }
      const std::set<std::size_t> expected = BruteForceCrossings(points, cells);
      const std::vector<std::size_t> found = Crossing(points, cells);
      EXPECT_EQ(std::set<std::size_t>(found.begin(), found.end()), expected)
        << "jitter " << jitter << ", seed " << seed;
      // Candidates: every third cell; pairs with neither flagged are not judged.
      std::vector<char> candidates(cells.size() / 3, 0);
      for (std::size_t c = 0; c < candidates.size(); c += 3)
      {
        candidates[c] = 1;
      }
      const std::vector<std::size_t> foundAmongCandidates =
        m3c::FindCrossingCells(points.data(), cells.data(), 3, cells.size() / 3, 1e-8, &candidates);
      EXPECT_EQ(std::set<std::size_t>(foundAmongCandidates.begin(), foundAmongCandidates.end()),
        BruteForceCrossings(points, cells, &candidates))
        << "candidates, jitter " << jitter << ", seed " << seed;
      (expected.empty() ? cleanSurfaces : crossingSurfaces) += 1;
    }
  }
  EXPECT_GT(crossingSurfaces, 2);
  EXPECT_GT(cleanSurfaces, 2);
}

// One search object over rounds of local moves, as the smoothing filter's guard uses it:
// each round jitters a few points, flags the cells around them, and must find exactly
// what the brute force finds among the pairs with a flagged cell, although cells moved in
// earlier rounds are no longer where the grid of the first search put them.
TEST(CellCrossings, RepeatedSearchAfterLocalMoves)
{
  std::vector<double> points;
  std::vector<long long> cells;
  ExtractRandomSurface(5, points, cells);
  const std::size_t cellCount = cells.size() / 3;

  m3c::CrossingSearch search(points.data(), cells.data(), 3, cellCount);
  EXPECT_TRUE(search.FindAll().empty());
  std::mt19937 random(3);
  std::uniform_real_distribution<double> offset(-0.6, 0.6);
  std::uniform_int_distribution<std::size_t> anyPoint(0, points.size() / 3 - 1);
  int roundsWithCrossings = 0;
  for (int round = 0; round < 6; ++round)
  {
    std::vector<char> movedPoint(points.size() / 3, 0);
    for (int i = 0; i < 12; ++i)
    {
      const std::size_t p = anyPoint(random);
      movedPoint[p] = 1;
      for (int k = 0; k < 3; ++k)
      {
        points[3 * p + k] += offset(random);
      }
    }
    std::vector<char> flagged(cellCount, 0);
    for (std::size_t c = 0; c < cellCount; ++c)
    {
      flagged[c] =
        movedPoint[cells[3 * c]] || movedPoint[cells[3 * c + 1]] || movedPoint[cells[3 * c + 2]];
    }
    const std::set<std::size_t> expected = BruteForceCrossings(points, cells, &flagged);
    const std::vector<std::size_t> found = search.FindAmong(flagged);
    EXPECT_EQ(std::set<std::size_t>(found.begin(), found.end()), expected) << "round " << round;
    roundsWithCrossings += !expected.empty();
  }
  EXPECT_GT(roundsWithCrossings, 1);
}

// The caller's lists of the cells around each point (the smoothing filter's) give the
// answers the search's own give: on a jittered surface, in a first search and after local
// moves; and with a degenerate cell, which the caller's lists hold and the search's own
// leave out, so that the search builds its own.
TEST(CellCrossings, CallersCellsAroundPointsGiveTheSameAnswers)
{
  std::vector<double> points;
  std::vector<long long> cells;
  ExtractRandomSurface(2, points, cells);
  std::mt19937 random(5);
  std::uniform_real_distribution<double> offset(-0.3, 0.3);
  for (double& x : points)
  {
    x += offset(random);
  }
  for (const bool degenerate : { false, true })
  {
    if (degenerate)
    {
      // Repeats the first cell's first point: a cell the search ignores.
      cells.insert(cells.end(), { cells[0], cells[0], cells[1] });
    }
    const std::size_t cellCount = cells.size() / 3;
    const m3c::CompressedLists around = m3c::CellsAroundPoints(
      points.size() / 3, cells.data(), 3, cellCount, [](std::size_t) { return false; });
    m3c::CrossingSearch given(
      points.data(), cells.data(), 3, cellCount, m3c::DefaultCrossingTolerance, &around);
    m3c::CrossingSearch own(points.data(), cells.data(), 3, cellCount);
    const std::vector<std::size_t> found = given.FindAll();
    EXPECT_FALSE(found.empty());
    EXPECT_EQ(found, own.FindAll()) << "degenerate " << degenerate;
    std::vector<char> flagged(cellCount, 0);
    for (std::size_t c = 0; c < cellCount; c += 5)
    {
      flagged[c] = 1;
      points[3 * cells[3 * c]] += 0.2;
    }
    EXPECT_EQ(given.FindAmong(flagged), own.FindAmong(flagged)) << "degenerate " << degenerate;
  }
}

// Random triangles over a few shared points: the grid search finds exactly the cells of
// the pairs that the brute-force pair test of MeshChecks calls improper.
TEST(CellCrossings, AgreesWithBruteForceOnRandomTriangles)
{
  std::mt19937 random(7);
  std::uniform_real_distribution<double> coordinate(0.0, 6.0);
  int crossingSets = 0;
  for (int trial = 0; trial < 200; ++trial)
  {
    const int pointCount = 12 + trial % 20;
    std::vector<double> points;
    for (int i = 0; i < 3 * pointCount; ++i)
    {
      points.push_back(coordinate(random));
    }
    std::uniform_int_distribution<long long> anyPoint(0, pointCount - 1);
    std::vector<long long> cells;
    for (int c = 0; c < 10; ++c)
    {
      long long a = anyPoint(random), b = anyPoint(random), d = anyPoint(random);
      while (b == a)
      {
        b = anyPoint(random);
      }
      while (d == a || d == b)
      {
        d = anyPoint(random);
      }
      cells.insert(cells.end(), { a, b, d });
    }
    const std::set<std::size_t> expected = BruteForceCrossings(points, cells);
    const std::vector<std::size_t> found = Crossing(points, cells);
    EXPECT_EQ(std::set<std::size_t>(found.begin(), found.end()), expected) << "trial " << trial;
    crossingSets += !expected.empty();
  }
  EXPECT_GT(crossingSets, 50);
}
}
