#include "NodeClassification.h"

#include <algorithm>
#include <utility>
#include <vector>

namespace m3c
{
template <typename Material>
void ClassifyNodes(std::size_t numberOfPoints, const long long* cellPoints, int cellSize,
  std::size_t numberOfCells, const Material* pairs, std::uint8_t* nodeTypes)
{
  // Most nodes see one pair only: remember the first pair met at each point and mark the
  // points that meet another; only those junction candidates need their full sets.
  constexpr std::size_t unseen = static_cast<std::size_t>(-1);
  std::vector<std::size_t> firstCell(numberOfPoints, unseen);
  std::vector<long long> junctionIndex(numberOfPoints, -1);
  std::vector<long long> junctions;
  for (std::size_t c = 0; c < numberOfCells; ++c)
  {
    for (int k = 0; k < cellSize; ++k)
    {
      const long long p = cellPoints[c * cellSize + k];
      const std::size_t first = firstCell[p];
      if (first == unseen)
      {
        firstCell[p] = c;
      }
      else if (junctionIndex[p] < 0 &&
        (pairs[2 * first] != pairs[2 * c] || pairs[2 * first + 1] != pairs[2 * c + 1]))
      {
        junctionIndex[p] = static_cast<long long>(junctions.size());
        junctions.push_back(p);
      }
    }
  }
  std::fill(nodeTypes, nodeTypes + numberOfPoints, SimpleNode);
  if (junctions.empty())
  {
    return;
  }

  // Cells around each junction candidate, grouped by candidate.
  std::vector<std::pair<long long, std::size_t>> incidence;
  for (std::size_t c = 0; c < numberOfCells; ++c)
  {
    for (int k = 0; k < cellSize; ++k)
    {
      const long long j = junctionIndex[cellPoints[c * cellSize + k]];
      if (j >= 0)
      {
        incidence.push_back({ j, c });
      }
    }
  }
  std::sort(incidence.begin(), incidence.end());
  std::vector<std::size_t> start(junctions.size() + 1, incidence.size());
  for (std::size_t i = incidence.size(); i-- > 0;)
  {
    start[incidence[i].first] = i;
  }
  for (std::size_t j = junctions.size(); j-- > 0;)
  {
    start[j] = std::min(start[j], start[j + 1]);
  }

  std::vector<std::vector<Material>> sets(junctions.size());
  for (std::size_t j = 0; j < junctions.size(); ++j)
  {
    auto& set = sets[j];
    for (std::size_t i = start[j]; i < start[j + 1]; ++i)
    {
      set.push_back(pairs[2 * incidence[i].second]);
      set.push_back(pairs[2 * incidence[i].second + 1]);
    }
    std::sort(set.begin(), set.end());
    set.erase(std::unique(set.begin(), set.end()), set.end());
  }
  std::vector<long long> neighbours;
  for (std::size_t j = 0; j < junctions.size(); ++j)
  {
    const long long point = junctions[j];
    neighbours.clear();
    for (std::size_t i = start[j]; i < start[j + 1]; ++i)
    {
      const long long* cell = cellPoints + incidence[i].second * cellSize;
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
    int holdingAll = 0;
    for (const long long n : neighbours)
    {
      const long long other = junctionIndex[n];
      holdingAll += other >= 0 &&
        std::includes(sets[other].begin(), sets[other].end(), sets[j].begin(), sets[j].end());
    }
    nodeTypes[point] = holdingAll == 2 ? EdgeNode : CornerNode;
  }
}

template void ClassifyNodes<std::uint8_t>(std::size_t, const long long*, int, std::size_t, const std::uint8_t*, std::uint8_t*);
template void ClassifyNodes<std::uint16_t>(std::size_t, const long long*, int, std::size_t, const std::uint16_t*, std::uint8_t*);
template void ClassifyNodes<std::uint32_t>(std::size_t, const long long*, int, std::size_t, const std::uint32_t*, std::uint8_t*);
template void ClassifyNodes<long long>(std::size_t, const long long*, int, std::size_t, const long long*, std::uint8_t*);
}
