#include "NodeClassification.h"

#include "CompressedLists.h"

#include <vtkSMPTools.h>

#include <algorithm>
#include <vector>

namespace m3c
{
template <typename Material>
void ClassifyNodes(std::size_t numberOfPoints, const long long* cellPoints, int cellSize,
  std::size_t numberOfCells, const Material* pairs, std::uint8_t* nodeTypes,
  long long* curveNeighbours, const CompressedLists* cellsAround)
{
  CompressedLists built;
  if (!cellsAround)
  {
    built = CellsAroundPoints(
      numberOfPoints, cellPoints, cellSize, numberOfCells, [](std::size_t) { return false; });
  }
  const CompressedLists& around = cellsAround ? *cellsAround : built;
  auto samePair = [pairs](std::size_t a, std::size_t b)
  { return pairs[2 * a] == pairs[2 * b] && pairs[2 * a + 1] == pairs[2 * b + 1]; };
  // Most nodes see one pair only; only the others, the junction candidates, need their
  // full material sets. Each candidate is marked a corner until its neighbours are seen.
  vtkSMPTools::For(0, numberOfPoints,
    [&](std::size_t first, std::size_t past)
    {
      for (std::size_t p = first; p < past; ++p)
      {
        const auto begin = around.Items.begin() + around.Start[p];
        const auto end = around.Items.begin() + around.Start[p + 1];
        const bool mixed = begin != end &&
          std::any_of(begin + 1, end, [&](long long c) { return !samePair(*begin, c); });
        nodeTypes[p] = mixed ? CornerNode : SimpleNode;
      }
    });
  std::vector<long long> junctions; // the candidates, in increasing order
  for (std::size_t p = 0; p < numberOfPoints; ++p)
  {
    if (nodeTypes[p] != SimpleNode)
    {
      junctions.push_back(static_cast<long long>(p));
    }
  }
  if (curveNeighbours)
  {
    std::fill(curveNeighbours, curveNeighbours + 2 * numberOfPoints, -1);
  }
  const std::size_t count = junctions.size();
  if (count == 0)
  {
    return;
  }
  auto cellsOf = [&](std::size_t j)
  {
    const long long p = junctions[j];
    return std::make_pair(
      around.Items.begin() + around.Start[p], around.Items.begin() + around.Start[p + 1]);
  };
  std::vector<std::size_t> start(count + 1, 0);
  for (std::size_t j = 0; j < count; ++j)
  {
    const auto cells = cellsOf(j);
    start[j + 1] = start[j] + static_cast<std::size_t>(cells.second - cells.first);
  }

  // Each candidate's material set, sorted, in a slot of twice its number of cells.
  std::vector<Material> setValues(2 * start[count]);
  std::vector<std::size_t> setSize(count);
  vtkSMPTools::For(0, count,
    [&](std::size_t first, std::size_t past)
    {
      for (std::size_t j = first; j < past; ++j)
      {
        Material* set = setValues.data() + 2 * start[j];
        Material* end = set;
        const auto cells = cellsOf(j);
        for (auto c = cells.first; c != cells.second; ++c)
        {
          *end++ = pairs[2 * *c];
          *end++ = pairs[2 * *c + 1];
        }
        std::sort(set, end);
        setSize[j] = static_cast<std::size_t>(std::unique(set, end) - set);
      }
    });

  // Written apart from nodeTypes, which the other threads read meanwhile.
  std::vector<char> onCurve(count);
  vtkSMPTools::For(0, count,
    [&](std::size_t first, std::size_t past)
    {
      std::vector<long long> neighbours;
      for (std::size_t j = first; j < past; ++j)
      {
        const long long point = junctions[j];
        neighbours.clear();
        const auto cells = cellsOf(j);
        for (auto c = cells.first; c != cells.second; ++c)
        {
          const long long* cell = cellPoints + *c * cellSize;
          for (int k = 0; k < cellSize; ++k)
          {
            if (cell[k] != point)
            {
              neighbours.push_back(cell[k]);
            }
          }
        }
        std::sort(neighbours.begin(), neighbours.end());
        neighbours.erase(std::unique(neighbours.begin(), neighbours.end()), neighbours.end());
        // A neighbour meeting one pair only cannot hold three or more materials.
        const Material* set = setValues.data() + 2 * start[j];
        int holdingAll = 0;
        long long along[2] = { -1, -1 };
        for (const long long n : neighbours)
        {
          if (nodeTypes[n] != SimpleNode)
          {
            const std::size_t other = static_cast<std::size_t>(
              std::lower_bound(junctions.begin(), junctions.end(), n) - junctions.begin());
            const Material* otherSet = setValues.data() + 2 * start[other];
            if (std::includes(otherSet, otherSet + setSize[other], set, set + setSize[j]))
            {
              along[std::min(holdingAll++, 1)] = n;
            }
          }
        }
        onCurve[j] = holdingAll == 2;
        if (curveNeighbours && holdingAll == 2)
        {
          curveNeighbours[2 * point] = along[0];
          curveNeighbours[2 * point + 1] = along[1];
        }
      }
    });
  for (std::size_t j = 0; j < count; ++j)
  {
    nodeTypes[junctions[j]] = onCurve[j] ? EdgeNode : CornerNode;
  }
}

template void ClassifyNodes<std::uint8_t>(std::size_t, const long long*, int, std::size_t,
  const std::uint8_t*, std::uint8_t*, long long*, const CompressedLists*);
template void ClassifyNodes<std::uint16_t>(std::size_t, const long long*, int, std::size_t,
  const std::uint16_t*, std::uint8_t*, long long*, const CompressedLists*);
template void ClassifyNodes<std::uint32_t>(std::size_t, const long long*, int, std::size_t,
  const std::uint32_t*, std::uint8_t*, long long*, const CompressedLists*);
template void ClassifyNodes<long long>(std::size_t, const long long*, int, std::size_t,
  const long long*, std::uint8_t*, long long*, const CompressedLists*);
}
