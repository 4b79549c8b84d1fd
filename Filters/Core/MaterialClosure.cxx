#include "MaterialClosure.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <unordered_map>

namespace m3c
{
namespace
{
// Ids below 2^31 let a directed edge pack into one 64-bit key (lo | hi | reversed), which
// radix-sorts several times faster than a struct sorts.
constexpr long long PackableIdLimit = 1LL << 31;
constexpr int RadixBits = 11;

struct DirectedKey
{
  long long Lo;
  long long Hi;
  int Reversed;

  bool operator<(const DirectedKey& other) const
  {
    if (this->Lo != other.Lo)
    {
      return this->Lo < other.Lo;
    }
    if (this->Hi != other.Hi)
    {
      return this->Hi < other.Hi;
    }
    return this->Reversed < other.Reversed;
  }
};

// idBits: bits needed for the largest point id, so the key has only 2 * idBits + 1 bits
// and the radix sort needs few passes.
inline std::uint64_t PackKey(long long lo, long long hi, int reversed, int idBits)
{
  return (static_cast<std::uint64_t>(lo) << (idBits + 1)) | (static_cast<std::uint64_t>(hi) << 1) |
    static_cast<std::uint64_t>(reversed);
}

// LSD radix sort of keys that use only their low keyBits bits.
void RadixSort(std::vector<std::uint64_t>& keys, std::vector<std::uint64_t>& scratch, int keyBits)
{
  constexpr std::size_t bucketCount = std::size_t(1) << RadixBits;
  constexpr std::uint64_t digitMask = bucketCount - 1;
  scratch.resize(keys.size());
  std::vector<std::size_t> offsets(bucketCount);
  for (int shift = 0; shift < keyBits; shift += RadixBits)
  {
    std::fill(offsets.begin(), offsets.end(), 0);
    for (const std::uint64_t key : keys)
    {
      ++offsets[(key >> shift) & digitMask];
    }
    std::size_t sum = 0;
    for (std::size_t& offset : offsets)
    {
      const std::size_t count = offset;
      offset = sum;
      sum += count;
    }
    for (const std::uint64_t key : keys)
    {
      scratch[offsets[(key >> shift) & digitMask]++] = key;
    }
    keys.swap(scratch);
  }
}

// After sorting, keys of one undirected edge (or one point) are adjacent, forward ones
// first; the unmatched count of the group is |forward - reversed|.
template <typename Key, typename SameGroup, typename IsReversed>
std::size_t CountUnmatchedInSorted(
  const std::vector<Key>& keys, SameGroup sameGroup, IsReversed isReversed)
{
  std::size_t unmatched = 0;
  std::size_t begin = 0;
  while (begin < keys.size())
  {
    std::size_t end = begin + 1;
    while (end < keys.size() && sameGroup(keys[begin], keys[end]))
    {
      ++end;
    }
    std::size_t reversedCount = 0;
    for (std::size_t i = begin; i < end; ++i)
    {
      reversedCount += isReversed(keys[i]) ? 1 : 0;
    }
    const std::size_t forwardCount = (end - begin) - reversedCount;
    unmatched +=
      forwardCount > reversedCount ? forwardCount - reversedCount : reversedCount - forwardCount;
    begin = end;
  }
  return unmatched;
}

// Calls emit(lo, hi, reversed) for every directed element of one oriented cell: the three
// edges of a triangle, or the two end points of a segment (hi = 0, reversed = incoming).
template <typename Emit>
void EmitDirectedElements(const long long* points, int cellSize, bool flipped, Emit emit)
{
  if (cellSize == 2)
  {
    const long long from = flipped ? points[1] : points[0];
    const long long to = flipped ? points[0] : points[1];
    emit(from, 0LL, 0);
    emit(to, 0LL, 1);
    return;
  }
  for (int k = 0; k < 3; ++k)
  {
    long long from = points[k];
    long long to = points[(k + 1) % 3];
    if (flipped)
    {
      std::swap(from, to);
    }
    if (from < to)
    {
      emit(from, to, 0);
    }
    else
    {
      emit(to, from, 1);
    }
  }
}
}

std::vector<std::pair<long long, std::size_t>> CountUnmatchedEdges(const long long* cellPoints,
  int cellSize, std::size_t numCells, const long long* boundaryLabels, long long background)
{
  std::vector<std::pair<long long, std::size_t>> result;
  if ((cellSize != 2 && cellSize != 3) || numCells == 0 || !cellPoints || !boundaryLabels)
  {
    return result;
  }

  // Dense material indices in label order, so the result comes out sorted.
  std::vector<long long> labels;
  {
    std::unordered_map<long long, char> seen;
    long long lastLabel = background;
    for (std::size_t i = 0; i < 2 * numCells; ++i)
    {
      const long long label = boundaryLabels[i];
      // Neighbouring cells mostly share labels; skip the hash for repeats.
      if (label == background || label == lastLabel)
      {
        continue;
      }
      lastLabel = label;
      if (seen.emplace(label, 0).second)
      {
        labels.push_back(label);
      }
    }
  }
  std::sort(labels.begin(), labels.end());
  std::unordered_map<long long, std::size_t> indexOfLabel;
  for (std::size_t m = 0; m < labels.size(); ++m)
  {
    indexOfLabel.emplace(labels[m], m);
  }

  // Bucket the oriented cells by material (cell * 2 + flipped), counting sort style, so
  // each material's edges can be sorted on their own and memory stays at one material.
  // Both passes look the label up only when it changes from the previous entry.
  auto forEachMaterialEntry = [&](auto visit)
  {
    long long lastLabel = background;
    std::size_t lastIndex = 0;
    for (std::size_t i = 0; i < 2 * numCells; ++i)
    {
      const long long label = boundaryLabels[i];
      if (label == background)
      {
        continue;
      }
      if (label != lastLabel)
      {
        lastLabel = label;
        lastIndex = indexOfLabel.find(label)->second;
      }
      visit(i, lastIndex);
    }
  };
  std::vector<std::size_t> bucketStart(labels.size() + 1, 0);
  forEachMaterialEntry([&](std::size_t, std::size_t m) { ++bucketStart[m + 1]; });
  for (std::size_t m = 0; m < labels.size(); ++m)
  {
    bucketStart[m + 1] += bucketStart[m];
  }
  // Entry i is component i % 2 of cell i / 2: component 1 sees the cell reversed.
  std::vector<std::size_t> orientedCells(bucketStart.back());
  {
    std::vector<std::size_t> fill(bucketStart.begin(), bucketStart.end() - 1);
    forEachMaterialEntry([&](std::size_t i, std::size_t m) { orientedCells[fill[m]++] = i; });
  }

  long long maxId = 0;
  long long minId = 0;
  for (std::size_t i = 0; i < numCells * static_cast<std::size_t>(cellSize); ++i)
  {
    maxId = std::max(maxId, cellPoints[i]);
    minId = std::min(minId, cellPoints[i]);
  }
  const bool packable = minId >= 0 && maxId < PackableIdLimit;
  int idBits = 1;
  while ((1LL << idBits) <= maxId)
  {
    ++idBits;
  }

  std::vector<std::uint64_t> packedKeys;
  std::vector<std::uint64_t> radixScratch;
  std::vector<DirectedKey> wideKeys;
  result.reserve(labels.size());
  for (std::size_t m = 0; m < labels.size(); ++m)
  {
    const std::size_t count = bucketStart[m + 1] - bucketStart[m];
    const std::size_t elementsPerCell = cellSize == 3 ? 3 : 2;
    std::size_t unmatched = 0;
    if (packable)
    {
      packedKeys.clear();
      packedKeys.reserve(count * elementsPerCell);
      for (std::size_t j = bucketStart[m]; j < bucketStart[m + 1]; ++j)
      {
        const std::size_t entry = orientedCells[j];
        EmitDirectedElements(cellPoints + (entry / 2) * cellSize, cellSize, (entry % 2) == 1,
          [&](long long lo, long long hi, int reversed)
          { packedKeys.push_back(PackKey(lo, hi, reversed, idBits)); });
      }
      RadixSort(packedKeys, radixScratch, 2 * idBits + 1);
      unmatched = CountUnmatchedInSorted(
        packedKeys, [](std::uint64_t a, std::uint64_t b) { return (a >> 1) == (b >> 1); },
        [](std::uint64_t a) { return (a & 1) != 0; });
    }
    else
    {
      wideKeys.clear();
      wideKeys.reserve(count * elementsPerCell);
      for (std::size_t j = bucketStart[m]; j < bucketStart[m + 1]; ++j)
      {
        const std::size_t entry = orientedCells[j];
        EmitDirectedElements(cellPoints + (entry / 2) * cellSize, cellSize, (entry % 2) == 1,
          [&](long long lo, long long hi, int reversed) {
            wideKeys.push_back(DirectedKey{ lo, hi, reversed });
          });
      }
      std::sort(wideKeys.begin(), wideKeys.end());
      unmatched = CountUnmatchedInSorted(
        wideKeys,
        [](const DirectedKey& a, const DirectedKey& b) { return a.Lo == b.Lo && a.Hi == b.Hi; },
        [](const DirectedKey& a) { return a.Reversed != 0; });
    }
    result.emplace_back(labels[m], unmatched);
  }
  return result;
}
}
