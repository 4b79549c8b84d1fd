// Compressed lists, and the ones the core builds most often: the cells around each point.
// Plain C++, header only.
#ifndef m3c_CompressedLists_h
#define m3c_CompressedLists_h

#include <cstddef>
#include <vector>

namespace m3c
{
/// The items of entry i are Items[Start[i] .. Start[i + 1]).
struct CompressedLists
{
  std::vector<std::size_t> Start;
  std::vector<long long> Items;
};

/// The cells around each of numberOfPoints points, each list in increasing order (a
/// counting sort); cells c with leaveOut(c) are not listed.
template <typename LeaveOut>
CompressedLists CellsAroundPoints(std::size_t numberOfPoints, const long long* cellPoints,
  int cellSize, std::size_t numberOfCells, LeaveOut&& leaveOut)
{
  CompressedLists around;
  around.Start.assign(numberOfPoints + 1, 0);
  for (std::size_t c = 0; c < numberOfCells; ++c)
  {
    for (int k = 0; k < cellSize && !leaveOut(c); ++k)
    {
      ++around.Start[cellPoints[c * cellSize + k] + 1];
    }
  }
  for (std::size_t p = 0; p < numberOfPoints; ++p)
  {
    around.Start[p + 1] += around.Start[p];
  }
  around.Items.resize(around.Start.back());
  std::vector<std::size_t> fill(around.Start.begin(), around.Start.end() - 1);
  for (std::size_t c = 0; c < numberOfCells; ++c)
  {
    for (int k = 0; k < cellSize && !leaveOut(c); ++k)
    {
      around.Items[fill[cellPoints[c * cellSize + k]]++] = static_cast<long long>(c);
    }
  }
  return around;
}
}

#endif
