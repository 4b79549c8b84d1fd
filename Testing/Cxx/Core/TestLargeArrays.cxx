// The allocator of the core's per-point and per-cell arrays (LargeArrays.h): large blocks
// are whole, aligned huge pages that the kernel was asked to back with them; small ones
// behave as std::allocator's, over-aligned types included; contents survive growth. The
// filters' large output arrays carry the same advice.
#include "LargeArrays.h"
#include "TestImages.h"
#include "vtkMultiMaterialMarchingCubes.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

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

// Whether the huge pages of a block are advised: read at its first whole huge page (the
// part before it shares a mapping with whatever lies in front).
bool HugePagesAdvised(const void* data)
{
  const std::uintptr_t first =
    (Address(data) + m3c::HugePageSize - 1) / m3c::HugePageSize * m3c::HugePageSize;
  return MappingFlags(reinterpret_cast<const void*>(first)).find(" hg") != std::string::npos;
}

bool HugePagesOff()
{
#if defined(__linux__)
  return !std::ifstream("/sys/kernel/mm/transparent_hugepage/enabled");
#else
  return true;
#endif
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
  if (HugePagesOff())
  {
    GTEST_SKIP() << "no transparent huge pages here";
  }
  // "hg": the mapping carries MADV_HUGEPAGE, so faults fill it in 2 MiB pages.
  EXPECT_TRUE(HugePagesAdvised(values.data())) << MappingFlags(values.data());
}

TEST(LargeArrays, TheExtractorsLargeOutputArraysAreAdvised)
{
  if (HugePagesOff())
  {
    GTEST_SKIP() << "no transparent huge pages here";
  }
  // Connectivity, offsets and points of several MiB each.
  const int dims[3] = { 60, 60, 60 };
  vtkNew<vtkMultiMaterialMarchingCubes> extractor;
  extractor->SetInputData(
    mmtest::MakeImage<vtkUnsignedCharArray>(dims, mmtest::RandomLabels(dims, 5, 0.3, 7)));
  extractor->Update();
  vtkPolyData* surface = extractor->GetOutput();
  vtkCellArray* polys = surface->GetPolys();
  vtkDataArray* arrays[] = { polys->GetConnectivityArray(), polys->GetOffsetsArray(),
    surface->GetPoints()->GetData() };
  for (vtkDataArray* array : arrays)
  {
    const std::size_t bytes =
      static_cast<std::size_t>(array->GetNumberOfValues()) * array->GetDataTypeSize();
    ASSERT_GE(bytes, m3c::LargeAllocatorThreshold) << "the test volume is too small";
    void* data = array->GetVoidPointer(0);
    EXPECT_TRUE(HugePagesAdvised(data)) << bytes << " bytes: " << MappingFlags(data);
  }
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
