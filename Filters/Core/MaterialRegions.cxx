#include "MaterialRegions.h"

#include "CompressedLists.h"
#include "Vector3.h"

#include <algorithm>
#include <numeric>

namespace m3c
{
MaterialRegions NumberRegions(std::size_t numberOfPoints, const long long* cellPoints,
  std::size_t numberOfCells, const long long* pairs)
{
  const CompressedLists around = CellsAroundPoints(
    numberOfPoints, cellPoints, 3, numberOfCells, [](std::size_t) { return false; });
  std::vector<std::size_t> parent(2 * numberOfCells);
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  auto root = [&](std::size_t i)
  {
    while (parent[i] != i)
    {
      i = parent[i] = parent[parent[i]];
    }
    return i;
  };
  std::vector<char> open(2 * numberOfCells, 0);
  for (std::size_t t = 0; t < numberOfCells; ++t)
  {
    const long long* ids = cellPoints + 3 * t;
    for (int e = 0; e < 3; ++e)
    {
      const long long a = ids[e], b = ids[(e + 1) % 3];
      bool goesOn[2] = { false, false };
      for (std::size_t i = around.Start[a]; i < around.Start[a + 1]; ++i)
      {
        const std::size_t other = static_cast<std::size_t>(around.Items[i]);
        const long long* otherIds = cellPoints + 3 * other;
        if (other == t || std::find(otherIds, otherIds + 3, b) == otherIds + 3)
        {
          continue;
        }
        for (int side = 0; side < 2; ++side)
        {
          for (int otherSide = 0; otherSide < 2; ++otherSide)
          {
            if (pairs[2 * t + side] == pairs[2 * other + otherSide])
            {
              goesOn[side] = true;
              const std::size_t i = root(2 * t + side), j = root(2 * other + otherSide);
              parent[std::max(i, j)] = std::min(i, j);
            }
          }
        }
      }
      open[2 * t] |= !goesOn[0];
      open[2 * t + 1] |= !goesOn[1];
    }
  }
  MaterialRegions regions;
  regions.OfSide.assign(2 * numberOfCells, -1);
  std::vector<long long> number(2 * numberOfCells, -1);
  for (std::size_t side = 0; side < 2 * numberOfCells; ++side)
  {
    long long& region = number[root(side)];
    if (region < 0)
    {
      region = static_cast<long long>(regions.Open.size());
      regions.Open.push_back(0);
    }
    regions.OfSide[side] = region;
    regions.Open[region] |= open[side];
  }
  return regions;
}

std::vector<double> RegionVolumes(const MaterialRegions& regions, const double* points,
  const long long* cellPoints, std::size_t numberOfCells)
{
  std::vector<double> volumes(regions.Open.size(), 0.0);
  if (numberOfCells == 0)
  {
    return volumes;
  }
  // Cones from a point near the surface, so that the sums cancel less.
  const Vector3 origin{ points[3 * cellPoints[0]], points[3 * cellPoints[0] + 1],
    points[3 * cellPoints[0] + 2] };
  auto corner = [&](long long id) {
    return Vector3{ points[3 * id], points[3 * id + 1], points[3 * id + 2] } - origin;
  };
  for (std::size_t t = 0; t < numberOfCells; ++t)
  {
    const long long* ids = cellPoints + 3 * t;
    const double cone = Dot(corner(ids[0]), Cross(corner(ids[1]), corner(ids[2]))) / 6.0;
    volumes[regions.OfSide[2 * t]] += cone;
    volumes[regions.OfSide[2 * t + 1]] -= cone;
  }
  return volumes;
}
}
