// Compressed lists, and the ones the core builds most often: the cells around each point.
// Plain C++ (vtkSMPTools for threads), header only.
#ifndef m3c_CompressedLists_h
#define m3c_CompressedLists_h

#include "LargeArrays.h"

#include <vtkSMPTools.h>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <limits>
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
/// forKeysOf(i, visit) calls visit(key) at most once for each key of item i. A counting
/// sort in which the threads count and fill at once, so each list comes in no particular
/// order. `items` holds integers (any type); `start` and `items` are vectors (any
/// allocator). The counts are kept in start's value type, which must hold numberOfItems;
/// a narrow one halves the memory the sort goes through. Returns false, start and items
/// then unspecified, when that type cannot hold the number of entries.
template <typename ForKeysOf, typename Starts, typename Items>
bool ListByKeyInParallel(std::size_t numberOfKeys, std::size_t numberOfItems, ForKeysOf&& forKeysOf,
  Starts& start, Items& items)
{
  using Item = typename Items::value_type;
  using Count = typename Starts::value_type;
  LargeArray<std::atomic<Count>> fill(numberOfKeys); // all zero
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
    start[k] = static_cast<Count>(entries);
    entries += fill[k].load(std::memory_order_relaxed);
    fill[k].store(start[k], std::memory_order_relaxed);
  }
  start[numberOfKeys] = static_cast<Count>(entries);
  if (entries > static_cast<std::size_t>(std::numeric_limits<Count>::max()))
  {
    return false;
  }
  items.resize(entries);
  forEachEntry([&](std::size_t key, std::size_t i)
    { items[fill[key].fetch_add(1, std::memory_order_relaxed)] = static_cast<Item>(i); });
  return true;
}

/// Items listed under keys by ListByKeyInParallel, in the Narrow integer type when they
/// fit, else in 64-bit ones: what the uniform grids of the crossing search and the
/// decimation build for every search or round (KeyedLists, 32-bit when it can).
template <typename Narrow>
class KeyedListsOf
{
public:
  /// Lists items 0 to numberOfItems - 1 under keys 0 to numberOfKeys - 1 (see
  /// ListByKeyInParallel), replacing what was listed before.
  template <typename ForKeysOf>
  void Build(std::size_t numberOfKeys, std::size_t numberOfItems, ForKeysOf&& forKeysOf)
  {
    this->InNarrowType = numberOfItems <= std::numeric_limits<Narrow>::max() &&
      ListByKeyInParallel(
        numberOfKeys, numberOfItems, forKeysOf, this->NarrowStart, this->NarrowItems);
    if (this->InNarrowType)
    {
      this->WideStart = {};
      this->WideItems = {};
    }
    else
    {
      this->NarrowStart = {};
      this->NarrowItems = {};
      ListByKeyInParallel(numberOfKeys, numberOfItems, forKeysOf, this->WideStart, this->WideItems);
    }
  }

  std::size_t NumberOfKeys() const
  {
    const std::size_t starts =
      this->InNarrowType ? this->NarrowStart.size() : this->WideStart.size();
    return starts > 0 ? starts - 1 : 0;
  }

  /// Whether the lists are held in the narrow type.
  bool IsNarrow() const { return this->InNarrowType; }

  /// Where the items of `key` begin in the lists; they end where those of key + 1 begin.
  std::size_t Begin(std::size_t key) const
  {
    return this->InNarrowType ? this->NarrowStart[key] : this->WideStart[key];
  }

  std::size_t Item(std::size_t at) const
  {
    return this->InNarrowType ? this->NarrowItems[at] : this->WideItems[at];
  }

private:
  bool InNarrowType = true;
  LargeArray<Narrow> NarrowStart, NarrowItems;
  LargeArray<std::size_t> WideStart, WideItems;
};

using KeyedLists = KeyedListsOf<std::uint32_t>;
}

#endif
