// The region numbering shared by the smoothing and decimation guards (MaterialRegions.h),
// checked against a plain map of facets (edges; 2D: points) on random multi-material
// surfaces.
#include "MaterialRegions.h"
#include "TestImages.h"
#include "vtkMultiMaterialMarchingCubes.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDataArrayRange.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>
#include <vtkUnsignedCharArray.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <numeric>
#include <utility>
#include <vector>

namespace
{
struct Surface
{
  std::size_t NumberOfPoints = 0;
  int CellSize = 3;
  std::vector<long long> Cells, Pairs;
};

Surface RandomSurface(unsigned seed, double noise, bool flat)
{
  const int dims[3] = { 11, 9, flat ? 1 : 8 };
  vtkNew<vtkMultiMaterialMarchingCubes> extractor;
  extractor->SetInputData(
    mmtest::MakeImage<vtkUnsignedCharArray>(dims, mmtest::RandomLabels(dims, 5, noise, seed)));
  extractor->Update();
  vtkPolyData* mesh = extractor->GetOutput();
  Surface surface;
  surface.NumberOfPoints = static_cast<std::size_t>(mesh->GetNumberOfPoints());
  surface.CellSize = flat ? 2 : 3;
  vtkCellArray* cells = flat ? mesh->GetLines() : mesh->GetPolys();
  const auto ids = vtk::DataArrayValueRange<1>(cells->GetConnectivityArray());
  surface.Cells.assign(ids.begin(), ids.end());
  const auto pairs = vtk::DataArrayValueRange<2>(mesh->GetCellData()->GetArray("BoundaryLabels"));
  surface.Pairs.assign(pairs.begin(), pairs.end());
  return surface;
}

// The oracle: every facet's cells from a map, sides joined serially; regions as sets of
// sides (a partition), and which sides lie on an open region.
struct Partition
{
  std::vector<std::size_t> Representative; // per side: the smallest side of its region
  std::vector<char> OpenSide;              // per side: its region is open
};

Partition Oracle(const Surface& s)
{
  const std::size_t sides = s.Pairs.size();
  std::vector<std::size_t> parent(sides);
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  auto root = [&](std::size_t i)
  {
    while (parent[i] != i)
    {
      i = parent[i];
    }
    return i;
  };
  std::map<std::pair<long long, long long>, std::vector<std::size_t>> facets;
  const int n = s.CellSize;
  for (std::size_t t = 0; t < s.Cells.size() / n; ++t)
  {
    for (int e = 0; e < n; ++e)
    {
      const long long a = s.Cells[n * t + e];
      facets[std::minmax(a, n == 3 ? s.Cells[n * t + (e + 1) % 3] : a)].push_back(t);
    }
  }
  std::vector<char> open(sides, 0);
  for (const auto& [facet, cellsOfFacet] : facets)
  {
    for (const std::size_t t : cellsOfFacet)
    {
      for (int side = 0; side < 2; ++side)
      {
        bool goesOn = false;
        for (const std::size_t other : cellsOfFacet)
        {
          for (int otherSide = 0; other != t && otherSide < 2; ++otherSide)
          {
            if (s.Pairs[2 * t + side] == s.Pairs[2 * other + otherSide])
            {
              goesOn = true;
              const std::size_t a = root(2 * t + side), b = root(2 * other + otherSide);
              parent[std::max(a, b)] = std::min(a, b);
            }
          }
        }
        open[2 * t + side] |= !goesOn;
      }
    }
  }
  Partition partition{ std::vector<std::size_t>(sides), std::vector<char>(sides, 0) };
  std::vector<char> openRoot(sides, 0);
  for (std::size_t side = 0; side < sides; ++side)
  {
    partition.Representative[side] = root(side);
    openRoot[root(side)] |= open[side];
  }
  for (std::size_t side = 0; side < sides; ++side)
  {
    partition.OpenSide[side] = openRoot[partition.Representative[side]];
  }
  return partition;
}
}

// Same regions as the oracle (numbered in the order of their first side, so the numbers
// are known too), for 1 and 2 threads, with the cells around the points given or not.
TEST(MaterialRegions, AgreeWithAFacetMapForAnyThreadCount)
{
  std::size_t closedRegions = 0, openRegions = 0;
  for (unsigned seed = 1; seed <= 12; ++seed)
  {
    Surface s = RandomSurface(seed, 0.05 * (seed % 6), seed > 6);
    if (seed % 3 == 0) // cut holes: some regions get a border
    {
      Surface cut = s;
      cut.Cells.clear();
      cut.Pairs.clear();
      for (std::size_t c = 0; c < s.Pairs.size() / 2; ++c)
      {
        if (c % 29 != 5)
        {
          cut.Cells.insert(cut.Cells.end(), s.Cells.begin() + s.CellSize * c,
            s.Cells.begin() + s.CellSize * (c + 1));
          cut.Pairs.insert(cut.Pairs.end(), s.Pairs.begin() + 2 * c, s.Pairs.begin() + 2 * c + 2);
        }
      }
      s = cut;
    }
    const Partition expected = Oracle(s);
    // The numbering the oracle's partition implies: by first side.
    m3c::LargeArray<long long> expectedNumber(s.Pairs.size());
    std::map<std::size_t, long long> numberOf;
    for (std::size_t side = 0; side < s.Pairs.size(); ++side)
    {
      const auto found =
        numberOf.emplace(expected.Representative[side], static_cast<long long>(numberOf.size()));
      expectedNumber[side] = found.first->second;
    }
    const std::size_t cells = s.Cells.size() / s.CellSize;
    const m3c::CompressedLists around = m3c::CellsAroundPoints(
      s.NumberOfPoints, s.Cells.data(), s.CellSize, cells, [](std::size_t) { return false; });
    for (const int threads : { 1, 2 })
    {
      vtkSMPTools::Initialize(threads);
      for (const m3c::CompressedLists* given : { &around, (const m3c::CompressedLists*)nullptr })
      {
        const m3c::MaterialRegions regions = m3c::NumberRegions(
          s.NumberOfPoints, s.Cells.data(), s.CellSize, cells, s.Pairs.data(), given);
        ASSERT_EQ(regions.OfSide, expectedNumber) << "seed " << seed << ", threads " << threads;
        ASSERT_EQ(regions.Open.size(), numberOf.size());
        for (std::size_t side = 0; side < s.Pairs.size(); ++side)
        {
          ASSERT_EQ(regions.Open[regions.OfSide[side]] != 0, expected.OpenSide[side] != 0)
            << "seed " << seed << ", side " << side;
        }
      }
    }
    closedRegions += std::count(expected.OpenSide.begin(), expected.OpenSide.end(), 0) > 0;
    openRegions += std::count(expected.OpenSide.begin(), expected.OpenSide.end(), 1) > 0;
  }
  vtkSMPTools::Initialize(0);
  EXPECT_GT(closedRegions, 6u);
  EXPECT_GT(openRegions, 2u);
}
