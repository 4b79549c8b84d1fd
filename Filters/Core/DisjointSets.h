// Union-find over the sides of a surface's cells: the regions of MaterialRegions.h, joined
// by many threads at once, and the shells of the volume-mesh export, joined by one.
// Plain C++, header only.
#ifndef m3c_DisjointSets_h
#define m3c_DisjointSets_h

#include "LargeArrays.h"

#include <atomic>
#include <cstddef>
#include <utility>

namespace m3c
{
/// Sets of 0 .. size - 1 that several threads may join at once: a root is only ever
/// linked below a smaller one, by compare-and-swap, so no cycle can form, the sets do not
/// depend on the order of the joins, and the root of a set is its smallest element.
class DisjointSets
{
public:
  explicit DisjointSets(std::size_t size)
    : Parent(size)
  {
    for (std::size_t i = 0; i < size; ++i)
    {
      this->Parent[i].store(i, std::memory_order_relaxed);
    }
  }

  std::size_t Root(std::size_t i) const
  {
    for (;;)
    {
      std::size_t parent = this->Parent[i].load(std::memory_order_relaxed);
      if (parent == i)
      {
        return i;
      }
      const std::size_t grandparent = this->Parent[parent].load(std::memory_order_relaxed);
      if (grandparent == parent)
      {
        return parent;
      }
      // Path halving; losing the race to another thread only leaves a longer path.
      this->Parent[i].compare_exchange_weak(parent, grandparent, std::memory_order_relaxed);
      i = grandparent;
    }
  }

  void Join(std::size_t a, std::size_t b)
  {
    for (;;)
    {
      a = this->Root(a);
      b = this->Root(b);
      if (a == b)
      {
        return;
      }
      if (a < b)
      {
        std::swap(a, b);
      }
      std::size_t expected = a;
      if (this->Parent[a].compare_exchange_strong(expected, b, std::memory_order_relaxed))
      {
        return;
      }
    }
  }

private:
  mutable LargeArray<std::atomic<std::size_t>> Parent;
};
}

#endif
