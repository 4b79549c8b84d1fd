// The allocator of the core's per-point and per-cell arrays (LargeArrays.h): large blocks
// are whole, aligned huge pages that the kernel was asked to back with them; small ones
// behave as std::allocator's, over-aligned types included; contents survive growth.
#include "LargeArrays.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace
{
std::uintptr_t Address(const void* p)
{
  return reinterpret_cast<std::uintptr_t>(p);
}

// The VmFlags of the mapping that holds `p`, from /proc/self/smaps ("" if not found).
std::string MappingFlags(const void* p)
{
  std::ifstream smaps("/proc/self/smaps");
  std::string line;
  bool inside = false;
  while (std::getline(smaps, line))
  {
    std::uintptr_t low = 0, high = 0;
    char dash = 0;
    std::istringstream range(line);
    if (range >> std::hex >> low >> dash >> high && dash == '-')
    {
      inside = low <= Address(p) && Address(p) < high;
    }
    else if (inside && line.rfind("VmFlags:", 0) == 0)
    {
      return line;
    }
  }
  return "";
}

struct alignas(64) CacheLine
{
  char Bytes[64];
};
}

TEST(LargeArrays, LargeBlocksAreWholeHugePagesAdvisedAsSuch)
{
  m3c::LargeArray<double> values(m3c::LargeAllocatorThreshold / sizeof(double) + 1, 1.0);
  EXPECT_EQ(Address(values.data()) % m3c::HugePageSize, 0u);
#if defined(__linux__)
  if (!std::ifstream("/sys/kernel/mm/transparent_hugepage/enabled"))
  {
    GTEST_SKIP() << "this kernel has no transparent huge pages";
  }
  // "hg": the mapping carries MADV_HUGEPAGE, so faults fill it in 2 MiB pages.
  EXPECT_NE(MappingFlags(values.data()).find(" hg"), std::string::npos)
    << MappingFlags(values.data());
#endif
}

TEST(LargeArrays, OverAlignedTypesKeepTheirAlignmentAtEverySize)
{
  for (const std::size_t count : { std::size_t(3), m3c::LargeAllocatorThreshold / 64 + 5 })
  {
    m3c::LargeArray<CacheLine> lines(count);
    EXPECT_EQ(Address(lines.data()) % alignof(CacheLine), 0u) << count << " lines";
  }
}

TEST(LargeArrays, ContentsSurviveGrowthAcrossTheThreshold)
{
  // Grows by push_back from small blocks (std::allocator's) to large ones and back.
  const std::size_t count = 3 * m3c::LargeAllocatorThreshold / sizeof(std::int32_t);
  m3c::LargeArray<std::int32_t> grown;
  for (std::size_t i = 0; i < count; ++i)
  {
    grown.push_back(static_cast<std::int32_t>(i * 7));
  }
  std::vector<std::int32_t> expected(count);
  for (std::size_t i = 0; i < count; ++i)
  {
    expected[i] = static_cast<std::int32_t>(i * 7);
  }
  ASSERT_TRUE(std::equal(grown.begin(), grown.end(), expected.begin(), expected.end()));
  grown.resize(100);
  grown.shrink_to_fit();
  EXPECT_TRUE(std::equal(grown.begin(), grown.end(), expected.begin()));
  const m3c::LargeArray<std::int32_t> copy(expected.begin(), expected.end());
  EXPECT_TRUE(std::equal(copy.begin(), copy.end(), expected.begin(), expected.end()));
}

TEST(LargeArrays, RequestsBeyondTheAddressSpaceThrow)
{
  m3c::LargeAllocator<double> allocator;
  EXPECT_THROW(
    allocator.allocate(std::numeric_limits<std::size_t>::max() / 4), std::bad_array_new_length);
}
