// Compressed lists, and the ones the core builds most often: the cells around each point.
// Plain C++ (vtkSMPTools for threads), header only.
#ifndef m3c_CompressedLists_h
#define m3c_CompressedLists_h

#include "LargeArrays.h"

#include <vtkSMPTools.h>

#include <atomic>
#include <cstddef>
#include <vector>

namespace m3c
{
/// The items of entry i are Items[Start[i] .. Start[i + 1]).
struct CompressedLists
{
  LargeArray<std::size_t> Start;
  LargeArray<long long> Items;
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
  LargeArray<std::size_t> fill(around.Start.begin(), around.Start.end() - 1);
  for (std::size_t c = 0; c < numberOfCells; ++c)
  {
    for (int k = 0; k < cellSize && !leaveOut(c); ++k)
    {
      around.Items[fill[cellPoints[c * cellSize + k]]++] = static_cast<long long>(c);
    }
  }
  return around;
}

/// Lists items 0 to numberOfItems - 1 under keys 0 to numberOfKeys - 1, in parallel:
/// forKeysOf(i, visit) calls visit(key) once for each key of item i. A counting sort in
/// which the threads count and fill at once, so each list comes in no particular order.
/// `items` holds integers (any type); `start` and `items` are vectors (any allocator).
template <typename ForKeysOf, typename Starts, typename Items>
void ListByKeyInParallel(std::size_t numberOfKeys, std::size_t numberOfItems, ForKeysOf&& forKeysOf,
  Starts& start, Items& items)
{
  using Item = typename Items::value_type;
  LargeArray<std::atomic<std::size_t>> fill(numberOfKeys); // all zero
  auto forEachEntry = [&](auto&& visit)
  {
    vtkSMPTools::For(0, numberOfItems,
      [&](std::size_t first, std::size_t past)
      {
        for (std::size_t i = first; i < past; ++i)
        {
          forKeysOf(i, [&](std::size_t key) { visit(key, i); });
        }
      });
  };
  forEachEntry(
    [&](std::size_t key, std::size_t) { fill[key].fetch_add(1, std::memory_order_relaxed); });
  start.resize(numberOfKeys + 1);
  std::size_t entries = 0;
  for (std::size_t k = 0; k < numberOfKeys; ++k)
  {
    start[k] = entries;
    entries += fill[k].load(std::memory_order_relaxed);
    fill[k].store(start[k], std::memory_order_relaxed);
  }
  start[numberOfKeys] = entries;
  items.resize(entries);
  forEachEntry([&](std::size_t key, std::size_t i)
    { items[fill[key].fetch_add(1, std::memory_order_relaxed)] = static_cast<Item>(i); });
}
}

#endif
