#include "MaterialRegions.h"

#include "CompressedLists.h"
#include "DisjointSets.h"
#include "Vector3.h"

#include <vtkSMPTools.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <utility>

namespace m3c
{
MaterialRegions NumberRegions(std::size_t numberOfPoints, const long long* cellPoints, int cellSize,
  std::size_t numberOfCells, const long long* pairs, const CompressedLists* cellsAround)
{
  CompressedLists built;
  if (!cellsAround)
  {
    built = CellsAroundPoints(
      numberOfPoints, cellPoints, cellSize, numberOfCells, [](std::size_t) { return false; });
  }
  const CompressedLists& around = cellsAround ? *cellsAround : built;
  DisjointSets sides(2 * numberOfCells);
  // Written by several threads (a cell's facets are met at different points), rarely;
  // all zero to begin with.
  LargeArray<std::atomic<char>> open(2 * numberOfCells);
  // Each facet (a triangle's edge, a segment's end) is met once, at its smallest point:
  // there the cells around the point are grouped by the facet's other end. Within a
  // group the sides facing one material are joined; a side whose material no other cell
  // of the group faces is open.
  vtkSMPTools::For(0, numberOfPoints,
    [&](std::size_t first, std::size_t past)
    {
      std::vector<std::pair<long long, std::size_t>> facets; // (other end, cell)
      for (std::size_t p = first; p < past; ++p)
      {
        const long long point = static_cast<long long>(p);
        facets.clear();
        for (std::size_t i = around.Start[p]; i < around.Start[p + 1]; ++i)
        {
          const std::size_t cell = static_cast<std::size_t>(around.Items[i]);
          const long long* ids = cellPoints + cellSize * cell;
          for (int k = 0; k < cellSize; ++k)
          {
            if (cellSize == 2 ? ids[k] == point : ids[k] > point)
            {
              facets.emplace_back(ids[k], cell);
            }
          }
        }
        std::sort(facets.begin(), facets.end());
        for (std::size_t begin = 0, end; begin < facets.size(); begin = end)
        {
          for (end = begin + 1; end < facets.size() && facets[end].first == facets[begin].first;)
          {
            ++end;
          }
          for (std::size_t i = begin; i < end; ++i)
          {
            const std::size_t t = facets[i].second;
            bool goesOn[2] = { false, false };
            for (std::size_t j = begin; j < end; ++j)
            {
              const std::size_t other = facets[j].second;
              for (int side = 0; side < 2 && other != t; ++side)
              {
                for (int otherSide = 0; otherSide < 2; ++otherSide)
                {
                  if (pairs[2 * t + side] == pairs[2 * other + otherSide])
                  {
                    goesOn[side] = true;
                    if (t < other)
                    {
                      sides.Join(2 * t + side, 2 * other + otherSide);
                    }
                  }
                }
              }
            }
            for (int side = 0; side < 2; ++side)
            {
              if (!goesOn[side])
              {
                open[2 * t + side].store(1, std::memory_order_relaxed);
              }
            }
          }
        }
      }
    });
  // A root is the smallest side of its region, so numbering the roots in order numbers
  // the regions in the order of their first side, whatever the threads did.
  MaterialRegions regions;
  regions.OfSide.resize(2 * numberOfCells);
  vtkSMPTools::For(0, 2 * numberOfCells,
    [&](std::size_t first, std::size_t past)
    {
      for (std::size_t side = first; side < past; ++side)
      {
        regions.OfSide[side] = static_cast<long long>(sides.Root(side));
      }
    });
  LargeArray<long long> number(2 * numberOfCells);
  long long count = 0;
  for (std::size_t side = 0; side < 2 * numberOfCells; ++side)
  {
    number[side] = count;
    count += regions.OfSide[side] == static_cast<long long>(side);
  }
  vtkSMPTools::For(0, 2 * numberOfCells,
    [&](std::size_t first, std::size_t past)
    {
      for (std::size_t side = first; side < past; ++side)
      {
        regions.OfSide[side] = number[regions.OfSide[side]];
      }
    });
  regions.Open.assign(static_cast<std::size_t>(count), 0);
  for (std::size_t side = 0; side < 2 * numberOfCells; ++side)
  {
    regions.Open[regions.OfSide[side]] |= open[side].load(std::memory_order_relaxed);
  }
  return regions;
}

namespace
{
// Sums measure(corners) (Components numbers per cell, its corners relative to a point
// near the surface, so that the sums cancel less) into the region on each side of each
// cell: plus on its first material's side, minus on the other.
template <int Components, typename Measure>
std::vector<double> SumOverSides(const MaterialRegions& regions, const double* points,
  const long long* cellPoints, int cellSize, std::size_t numberOfCells, Measure&& measure)
{
  std::vector<double> sums(Components * regions.Open.size(), 0.0);
  if (numberOfCells == 0)
  {
    return sums;
  }
  const Vector3 origin = Load(points + 3 * cellPoints[0]);
  Vector3 corners[3];
  for (std::size_t c = 0; c < numberOfCells; ++c)
  {
    for (int k = 0; k < cellSize; ++k)
    {
      corners[k] = Load(points + 3 * cellPoints[cellSize * c + k]) - origin;
    }
    const std::array<double, Components> value = measure(corners);
    for (int k = 0; k < Components; ++k)
    {
      sums[Components * regions.OfSide[2 * c] + k] += value[k];
      sums[Components * regions.OfSide[2 * c + 1] + k] -= value[k];
    }
  }
  return sums;
}
}

std::vector<double> RegionAreas(const MaterialRegions& regions, const double* points,
  const long long* cellPoints, std::size_t numberOfCells)
{
  return SumOverSides<3>(regions, points, cellPoints, 2, numberOfCells,
    [](const Vector3* x)
    {
      const Vector3 area = 0.5 * Cross(x[0], x[1]);
      return std::array<double, 3>{ area[0], area[1], area[2] };
    });
}

std::vector<double> RegionVolumes(const MaterialRegions& regions, const double* points,
  const long long* cellPoints, std::size_t numberOfCells)
{
  return SumOverSides<1>(regions, points, cellPoints, 3, numberOfCells,
    [](const Vector3* x) { return std::array<double, 1>{ Dot(x[0], Cross(x[1], x[2])) / 6.0 }; });
}
}
