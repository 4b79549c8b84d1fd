#include "NodeClassification.h"

#include "LargeArrays.h"

#include <vtkSMPTools.h>

#include <algorithm>
#include <vector>

namespace m3c
{
template <typename Material>
void ClassifyNodes(std::size_t numberOfPoints, const long long* cellPoints, int cellSize,
  std::size_t numberOfCells, const Material* pairs, std::uint8_t* nodeTypes,
  long long* curveNeighbours)
{
  // Most nodes see one pair only: remember the first cell met at each point and mark the
  // points that meet another pair; only those junction candidates need their full sets.
  // mark[p]: -1 unseen, c >= 0 first cell, <= -2 junction candidate number -(mark + 2).
  LargeArray<long long> mark(numberOfPoints, -1);
  std::vector<long long> junctions;
  for (std::size_t c = 0; c < numberOfCells; ++c)
  {
    for (int k = 0; k < cellSize; ++k)
    {
      const long long p = cellPoints[c * cellSize + k];
      const long long first = mark[p];
      if (first == -1)
      {
        mark[p] = static_cast<long long>(c);
      }
      else if (first >= 0 &&
        (pairs[2 * first] != pairs[2 * c] || pairs[2 * first + 1] != pairs[2 * c + 1]))
      {
        mark[p] = -2 - static_cast<long long>(junctions.size());
        junctions.push_back(p);
      }
    }
  }
  auto junctionOf = [&](long long p) { return mark[p] <= -2 ? -2 - mark[p] : -1; };
  std::fill(nodeTypes, nodeTypes + numberOfPoints, SimpleNode);
  if (curveNeighbours)
  {
    std::fill(curveNeighbours, curveNeighbours + 2 * numberOfPoints, -1);
  }
  const std::size_t count = junctions.size();
  if (count == 0)
  {
    return;
  }

  // Cells around each junction candidate, grouped by candidate (a counting sort, so
  // each group lists its cells in increasing order).
  std::vector<std::size_t> start(count + 1, 0);
  for (std::size_t c = 0; c < numberOfCells * cellSize; ++c)
  {
    const long long j = junctionOf(cellPoints[c]);
    start[j + 1] += j >= 0 ? 1 : 0;
  }
  for (std::size_t j = 0; j < count; ++j)
  {
    start[j + 1] += start[j];
  }
  std::vector<std::size_t> cells(start[count]);
  {
    std::vector<std::size_t> filled(start.begin(), start.end() - 1);
    for (std::size_t c = 0; c < numberOfCells * cellSize; ++c)
    {
      const long long j = junctionOf(cellPoints[c]);
      if (j >= 0)
      {
        cells[filled[j]++] = c / cellSize;
      }
    }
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
        for (std::size_t i = start[j]; i < start[j + 1]; ++i)
        {
          *end++ = pairs[2 * cells[i]];
          *end++ = pairs[2 * cells[i] + 1];
        }
        std::sort(set, end);
        setSize[j] = static_cast<std::size_t>(std::unique(set, end) - set);
      }
    });

  vtkSMPTools::For(0, count,
    [&](std::size_t first, std::size_t past)
    {
      std::vector<long long> neighbours;
      for (std::size_t j = first; j < past; ++j)
      {
        const long long point = junctions[j];
        neighbours.clear();
        for (std::size_t i = start[j]; i < start[j + 1]; ++i)
        {
          const long long* cell = cellPoints + cells[i] * cellSize;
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
          const long long other = junctionOf(n);
          if (other >= 0)
          {
            const Material* otherSet = setValues.data() + 2 * start[other];
            if (std::includes(otherSet, otherSet + setSize[other], set, set + setSize[j]))
            {
              along[std::min(holdingAll++, 1)] = n;
            }
          }
        }
        nodeTypes[point] = holdingAll == 2 ? EdgeNode : CornerNode;
        if (curveNeighbours && holdingAll == 2)
        {
          curveNeighbours[2 * point] = along[0];
          curveNeighbours[2 * point + 1] = along[1];
        }
      }
    });
}

template void ClassifyNodes<std::uint8_t>(
  std::size_t, const long long*, int, std::size_t, const std::uint8_t*, std::uint8_t*, long long*);
template void ClassifyNodes<std::uint16_t>(
  std::size_t, const long long*, int, std::size_t, const std::uint16_t*, std::uint8_t*, long long*);
template void ClassifyNodes<std::uint32_t>(
  std::size_t, const long long*, int, std::size_t, const std::uint32_t*, std::uint8_t*, long long*);
template void ClassifyNodes<long long>(
  std::size_t, const long long*, int, std::size_t, const long long*, std::uint8_t*, long long*);
}
