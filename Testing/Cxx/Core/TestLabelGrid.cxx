// The label grid (LabelGrid.h) on small hand-made blocks: the labels a block holds, in
// order and for every value type; the material table's priority, background and output
// order; and the padded grid of materials that the sweep reads.
#include "LabelGrid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace
{
// A contiguous block of dims points, x fastest.
template <typename Value>
m3c::LabelBlock<Value> Contiguous(const std::vector<Value>& values, int nx, int ny, int nz)
{
  return { values.data(), { nx, ny, nz }, { 1, nx, static_cast<long long>(nx) * ny } };
}

template <typename Value>
std::vector<long long> Labels(const m3c::LabelBlock<Value>& block)
{
  std::vector<long long> labels;
  std::string error;
  EXPECT_TRUE(m3c::CollectLabels(block, labels, error)) << error;
  EXPECT_TRUE(error.empty());
  return labels;
}

template <typename Value>
std::string Refusal(const std::vector<Value>& values)
{
  std::vector<long long> labels;
  std::string error;
  const auto block = Contiguous(values, static_cast<int>(values.size()), 1, 1);
  EXPECT_FALSE(m3c::CollectLabels(block, labels, error));
  return error;
}

// The grid's material at (i, j, k) of a grid of dims gridDims.
template <typename Material>
Material At(const std::vector<Material>& grid, const int gridDims[3], int i, int j, int k)
{
  return grid[(static_cast<std::size_t>(k) * gridDims[1] + j) * gridDims[0] + i];
}
}

TEST(LabelGrid, CollectLabelsGivesTheDistinctLabelsInIncreasingOrder)
{
  // Small integers take the dense table, wider ones and floating point the search.
  EXPECT_EQ(Labels(Contiguous<std::uint8_t>({ 7, 3, 3, 255, 0, 7, 3, 0 }, 2, 2, 2)),
    (std::vector<long long>{ 0, 3, 7, 255 }));
  EXPECT_EQ(Labels(Contiguous<short>({ -300, 12, 12, -300, 5, -1 }, 3, 2, 1)),
    (std::vector<long long>{ -300, -1, 5, 12 }));
  EXPECT_EQ(Labels(Contiguous<int>({ 100000, -2, 100000, 4, 4, 4 }, 1, 2, 3)),
    (std::vector<long long>{ -2, 4, 100000 }));
  EXPECT_EQ(Labels(Contiguous<double>({ 2.0, -0.0, 2.0, 1e15, 2.0, 2.0 }, 6, 1, 1)),
    (std::vector<long long>{ 0, 2, 1000000000000000LL }));
  EXPECT_EQ(Labels(Contiguous<unsigned long long>({ 9, 1ULL << 62, 9 }, 3, 1, 1)),
    (std::vector<long long>{ 9, 1LL << 62 }));
}

TEST(LabelGrid, CollectLabelsReadsOnlyThePointsOfItsStrides)
{
  // A 2x2x2 block inside a 4x3x2 array, every other x: the values 9 lie outside it.
  const std::vector<int> values = {
    1, 9, 2, 9, //
    9, 9, 9, 9, //
    3, 9, 1, 9, //
    4, 9, 2, 9, //
    9, 9, 9, 9, //
    5, 9, 4, 9, //
  };
  const m3c::LabelBlock<int> block{ values.data(), { 2, 2, 2 }, { 2, 8, 12 } };
  EXPECT_EQ(Labels(block), (std::vector<long long>{ 1, 2, 3, 4, 5 }));
  const std::vector<std::uint8_t> bytes(values.begin(), values.end());
  const m3c::LabelBlock<std::uint8_t> byteBlock{ bytes.data(), { 2, 2, 2 }, { 2, 8, 12 } };
  EXPECT_EQ(Labels(byteBlock), (std::vector<long long>{ 1, 2, 3, 4, 5 }));
}

TEST(LabelGrid, CollectLabelsRefusesValuesThatAreNotIntegerLabels)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double infinity = std::numeric_limits<double>::infinity();
  EXPECT_NE(Refusal<double>({ 1, 2.5, 3 }).find("2.5"), std::string::npos);
  EXPECT_NE(Refusal<double>({ 1, nan }).find("not integer labels"), std::string::npos);
  EXPECT_FALSE(Refusal<double>({ -infinity, 0 }).empty());
  EXPECT_FALSE(Refusal<float>({ 0, std::numeric_limits<float>::infinity() }).empty());
  EXPECT_FALSE(Refusal<double>({ 9223372036854775808.0 }).empty()); // 2^63
  EXPECT_FALSE(Refusal<unsigned long long>({ 1, 1ULL << 63 }).empty());
}

TEST(LabelGrid, MaterialTableOrdersByPriorityThenLabel)
{
  const std::vector<long long> present{ 0, 2, 5, 8, 11 };
  // 8 first, 2 next (its second mention ignored), 40 is absent; the others by label.
  const m3c::MaterialTable table = m3c::MakeMaterialTable(present, 5, { 8, 2, 40, 8 }, {});
  EXPECT_EQ(table.Labels, (std::vector<long long>{ 8, 2, 0, 5, 11 }));
  EXPECT_EQ(table.Background, 3u);
  // Output order: by label with the background (5) last: 0, 2, 8, 11, 5.
  EXPECT_EQ(table.OutputOrder, (std::vector<std::uint32_t>{ 2, 1, 0, 4, 3 }));
  const std::vector<std::pair<long long, std::uint32_t>> materialOfLabel{ { 0, 2 }, { 2, 1 },
    { 5, 3 }, { 8, 0 }, { 11, 4 } };
  EXPECT_EQ(table.MaterialOfLabel, materialOfLabel);
}

TEST(LabelGrid, MaterialTableTurnsUnselectedLabelsIntoBackground)
{
  const std::vector<long long> present{ 1, 2, 3, 4 };
  // Selecting 4 and 2 with the background 1; 3 is not selected.
  const m3c::MaterialTable table = m3c::MakeMaterialTable(present, 1, {}, { 4, 2 });
  EXPECT_EQ(table.Labels, (std::vector<long long>{ 1, 2, 4 }));
  EXPECT_EQ(table.Background, 0u);
  EXPECT_EQ(table.OutputOrder, (std::vector<std::uint32_t>{ 2, 0, 1 }));
  const std::vector<std::pair<long long, std::uint32_t>> materialOfLabel{ { 1, 0 }, { 2, 1 },
    { 3, 0 }, { 4, 2 } };
  EXPECT_EQ(table.MaterialOfLabel, materialOfLabel);

  // A background absent from the image is still a material.
  const m3c::MaterialTable absent = m3c::MakeMaterialTable({ 3, 7 }, 0, {}, {});
  EXPECT_EQ(absent.Labels, (std::vector<long long>{ 0, 3, 7 }));
  EXPECT_EQ(absent.Background, 0u);
}

TEST(LabelGrid, FillMaterialGridPadsWithTheBackgroundAndMapsEveryLabel)
{
  // A 3x2x2 block of labels without the background 0; 7 is not selected.
  const std::vector<short> values{ 4, 4, 9, -1, 9, 7, /**/ -1, -1, 4, 9, 4, -1 };
  const auto block = Contiguous(values, 3, 2, 2);
  const m3c::MaterialTable table = m3c::MakeMaterialTable(Labels(block), 0, { 9 }, { 9, -1, 4 });
  ASSERT_EQ(table.Labels, (std::vector<long long>{ 9, -1, 0, 4 }));
  const int padLow[3] = { 1, 0, 2 };
  const int padHigh[3] = { 0, 1, 1 };
  const int gridDims[3] = { 4, 3, 5 };
  const std::vector<float> floats(values.begin(), values.end());
  const auto floatBlock = Contiguous(floats, 3, 2, 2);
  std::vector<std::uint16_t> grid(4 * 3 * 5, 77);
  std::vector<std::uint8_t> floatGrid(grid.size(), 77);
  m3c::FillMaterialGrid(block, table, padLow, padHigh, grid.data());
  m3c::FillMaterialGrid(floatBlock, table, padLow, padHigh, floatGrid.data());
  for (int k = 0; k < gridDims[2]; ++k)
  {
    for (int j = 0; j < gridDims[1]; ++j)
    {
      for (int i = 0; i < gridDims[0]; ++i)
      {
        const int bi = i - padLow[0], bj = j - padLow[1], bk = k - padLow[2];
        const bool inside = bi >= 0 && bi < 3 && bj >= 0 && bj < 2 && bk >= 0 && bk < 2;
        const long long label = inside ? values[(bk * 2 + bj) * 3 + bi] : 0;
        const std::uint32_t expected = label == 9 ? 0 : label == -1 ? 1 : label == 4 ? 3 : 2;
        EXPECT_EQ(At(grid, gridDims, i, j, k), expected) << i << " " << j << " " << k;
        EXPECT_EQ(At(floatGrid, gridDims, i, j, k), expected) << i << " " << j << " " << k;
      }
    }
  }
}
