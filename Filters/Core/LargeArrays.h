// Arrays of the size of a mesh, in transparent huge pages where the system offers them.
// Plain C++, header only.
//
// A filter run allocates a few hundred megabytes of per-point and per-cell arrays and
// frees them at the end. Unless the program keeps freed memory (as m3c does), malloc
// gives such blocks back to the system, and the next run faults every 4 KiB page in
// again: from Python, that made the smoothing filter two to three times slower than the
// same run in a program with warm memory. In 2 MiB pages the faults are 512 times fewer,
// and scattered reads miss the TLB less often. Blocks still come from operator new
// (malloc), so a program's own malloc settings keep working.
#ifndef m3c_LargeArrays_h
#define m3c_LargeArrays_h

#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <new>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace m3c
{
constexpr std::size_t HugePageSize = std::size_t(2) << 20;
/// Blocks below this size are left to std::allocator: from it on, rounding a block up to
/// whole huge pages adds less than half of what it holds.
constexpr std::size_t LargeAllocatorThreshold = 2 * HugePageSize;

/// Asks the kernel to back the whole huge pages within [data, data + bytes) with huge
/// pages when they are first touched (Linux: madvise MADV_HUGEPAGE; elsewhere, or with
/// huge pages off, nothing). Only advice: pages touched already stay as they are.
inline void AdviseHugePages(void* data, std::size_t bytes)
{
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  const std::uintptr_t begin = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t first = (begin + HugePageSize - 1) / HugePageSize * HugePageSize;
  const std::uintptr_t past = (begin + bytes) / HugePageSize * HugePageSize;
  if (bytes >= LargeAllocatorThreshold && first < past)
  {
    madvise(reinterpret_cast<void*>(first), past - first, MADV_HUGEPAGE);
  }
#else
  (void)data;
  (void)bytes;
#endif
}

/// std::allocator, except that blocks of LargeAllocatorThreshold bytes or more are
/// aligned to and rounded up to whole huge pages, advised as such (AdviseHugePages).
template <typename T>
struct LargeAllocator
{
  using value_type = T;

  LargeAllocator() = default;
  template <typename U>
  LargeAllocator(const LargeAllocator<U>&) noexcept
  {
  }

  static_assert(alignof(T) <= HugePageSize, "huge pages align to 2 MiB at most");

  T* allocate(std::size_t n)
  {
    if (n > (std::numeric_limits<std::size_t>::max() - HugePageSize) / sizeof(T))
    {
      throw std::bad_array_new_length();
    }
    const std::size_t bytes = n * sizeof(T);
    if (bytes < LargeAllocatorThreshold)
    {
      return std::allocator<T>().allocate(n);
    }
    const std::size_t rounded = RoundedUp(bytes);
    void* block = ::operator new(rounded, std::align_val_t(HugePageSize));
    AdviseHugePages(block, rounded);
    return static_cast<T*>(block);
  }

  void deallocate(T* p, std::size_t n) noexcept
  {
    if (n * sizeof(T) < LargeAllocatorThreshold)
    {
      std::allocator<T>().deallocate(p, n);
    }
    else
    {
      ::operator delete(p, std::align_val_t(HugePageSize));
    }
  }

  template <typename U>
  bool operator==(const LargeAllocator<U>&) const noexcept
  {
    return true;
  }
  template <typename U>
  bool operator!=(const LargeAllocator<U>&) const noexcept
  {
    return false;
  }

private:
  static std::size_t RoundedUp(std::size_t bytes)
  {
    return (bytes + HugePageSize - 1) / HugePageSize * HugePageSize;
  }
};

/// A std::vector for per-point and per-cell data.
template <typename T>
using LargeArray = std::vector<T, LargeAllocator<T>>;
}

#endif
