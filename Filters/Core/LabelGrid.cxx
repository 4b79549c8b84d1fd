#include "LabelGrid.h"

#include <vtkSMPThreadLocal.h>
#include <vtkSMPTools.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>
#include <unordered_set>

namespace m3c
{
namespace
{
// Small integer types index a dense table; the others go through a search.
template <typename Value>
constexpr bool IsSmallInteger = std::is_integral<Value>::value && sizeof(Value) <= 2;

template <typename Value>
bool ToLabel(Value value, long long& label)
{
  if constexpr (std::is_floating_point<Value>::value)
  {
    // Labels in floating-point arrays must be whole numbers that a long long holds:
    // [-2^63, 2^63).
    constexpr double limit = 9223372036854775808.0;
    if (!std::isfinite(value) || std::floor(value) != value || double(value) >= limit ||
      double(value) < -limit)
    {
      return false;
    }
  }
  else if constexpr (std::is_unsigned<Value>::value && sizeof(Value) >= sizeof(long long))
  {
    if (value > static_cast<Value>(std::numeric_limits<long long>::max()))
    {
      return false;
    }
  }
  label = static_cast<long long>(value);
  return true;
}

template <typename Value, typename Visit>
void ForEachRow(const LabelBlock<Value>& block, Visit visit)
{
  for (int k = 0; k < block.Dims[2]; ++k)
  {
    for (int j = 0; j < block.Dims[1]; ++j)
    {
      visit(block.Origin + k * block.Strides[2] + j * block.Strides[1]);
    }
  }
}
}

template <typename Value>
bool CollectLabels(
  const LabelBlock<Value>& block, std::vector<long long>& labels, std::string& error)
{
  labels.clear();
  const int nx = block.Dims[0];
  const long long sx = block.Strides[0];
  if constexpr (IsSmallInteger<Value>)
  {
    constexpr long long lowest = std::numeric_limits<Value>::min();
    constexpr std::size_t range = std::size_t(std::numeric_limits<Value>::max() - lowest) + 1;
    vtkSMPThreadLocal<std::vector<char>> seenByThread;
    vtkSMPTools::For(0, block.Dims[2],
      [&](int firstLayer, int pastLayer)
      {
        std::vector<char>& seen = seenByThread.Local();
        seen.resize(range, 0);
        for (int k = firstLayer; k < pastLayer; ++k)
        {
          for (int j = 0; j < block.Dims[1]; ++j)
          {
            const Value* row = block.Origin + k * block.Strides[2] + j * block.Strides[1];
            for (int i = 0; i < nx; ++i)
            {
              seen[static_cast<long long>(row[i * sx]) - lowest] = 1;
            }
          }
        }
      });
    std::vector<char> seenAnywhere(range, 0);
    for (const auto& seen : seenByThread)
    {
      for (std::size_t v = 0; v < seen.size(); ++v)
      {
        seenAnywhere[v] |= seen[v];
      }
    }
    for (std::size_t v = 0; v < range; ++v)
    {
      if (seenAnywhere[v])
      {
        labels.push_back(static_cast<long long>(v) + lowest);
      }
    }
    return true;
  }
  else
  {
    std::unordered_set<long long> found;
    bool valid = true;
    Value bad = 0;
    ForEachRow(block,
      [&](const Value* row)
      {
        // Labels come in runs; only a change of value needs the set.
        for (int i = 0; i < nx && valid; ++i)
        {
          const Value value = row[i * sx];
          if (i > 0 && value == row[(i - 1) * sx])
          {
            continue;
          }
          long long label;
          if (!ToLabel(value, label))
          {
            valid = false;
            bad = value;
            break;
          }
          found.insert(label);
        }
      });
    if (!valid)
    {
      error = "the scalars are not integer labels (found the value " + std::to_string(bad) + ")";
      return false;
    }
    labels.assign(found.begin(), found.end());
    std::sort(labels.begin(), labels.end());
    return true;
  }
}

MaterialTable MakeMaterialTable(const std::vector<long long>& present, long long background,
  const std::vector<long long>& priority, const std::vector<long long>& selected)
{
  // Searched in sorted copies: images may hold many thousands of labels.
  std::vector<long long> selectedSorted(selected);
  std::sort(selectedSorted.begin(), selectedSorted.end());
  auto isSelected = [&](long long label)
  {
    return label == background || selectedSorted.empty() ||
      std::binary_search(selectedSorted.begin(), selectedSorted.end(), label);
  };
  // Each listed label's first place in the priority list.
  std::vector<std::pair<long long, long long>> listed;
  for (std::size_t place = 0; place < priority.size(); ++place)
  {
    listed.push_back({ priority[place], static_cast<long long>(place) });
  }
  std::stable_sort(
    listed.begin(), listed.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<long long> materials{ background };
  for (const long long label : present)
  {
    if (label != background && isSelected(label))
    {
      materials.push_back(label);
    }
  }
  // Priority order: position in the list first (unlisted labels after all listed ones),
  // then the label.
  auto priorityOf = [&](long long label)
  {
    const auto it = std::lower_bound(listed.begin(), listed.end(), label,
      [](const auto& entry, long long value) { return entry.first < value; });
    const bool isListed = it != listed.end() && it->first == label;
    return std::make_pair(
      isListed ? it->second : static_cast<long long>(priority.size()), isListed ? 0 : label);
  };
  std::sort(materials.begin(), materials.end(),
    [&](long long a, long long b) { return priorityOf(a) < priorityOf(b); });

  MaterialTable table;
  table.Labels = materials;
  const std::size_t count = materials.size();
  std::vector<std::uint32_t> byLabel(count);
  for (std::uint32_t m = 0; m < count; ++m)
  {
    byLabel[m] = m;
    if (materials[m] == background)
    {
      table.Background = m;
    }
  }
  std::sort(byLabel.begin(), byLabel.end(),
    [&](std::uint32_t a, std::uint32_t b)
    {
      const bool aBackground = a == table.Background, bBackground = b == table.Background;
      return aBackground != bBackground ? bBackground : materials[a] < materials[b];
    });
  table.OutputOrder.resize(count);
  for (std::uint32_t rank = 0; rank < count; ++rank)
  {
    table.OutputOrder[byLabel[rank]] = rank;
  }
  // The materials by label, background included: the labels present are looked up in it.
  std::vector<std::pair<long long, std::uint32_t>> materialOf(count);
  for (std::uint32_t m = 0; m < count; ++m)
  {
    materialOf[m] = { materials[m], m };
  }
  std::sort(materialOf.begin(), materialOf.end());
  for (const long long label : present)
  {
    const long long target = isSelected(label) ? label : background;
    const auto it = std::lower_bound(
      materialOf.begin(), materialOf.end(), std::make_pair(target, std::uint32_t(0)));
    table.MaterialOfLabel.push_back({ label, it->second });
  }
  return table;
}

template <typename Value, typename Material>
void FillMaterialGrid(const LabelBlock<Value>& block, const MaterialTable& table,
  const int padLow[3], const int padHigh[3], Material* grid)
{
  int gridDims[3];
  for (int a = 0; a < 3; ++a)
  {
    gridDims[a] = block.Dims[a] + padLow[a] + padHigh[a];
  }
  const std::size_t rowLength = gridDims[0], layerSize = rowLength * gridDims[1];
  const Material background = static_cast<Material>(table.Background);

  std::vector<Material> dense; // small integer types: material per value
  if constexpr (IsSmallInteger<Value>)
  {
    constexpr long long lowest = std::numeric_limits<Value>::min();
    dense.assign(std::size_t(std::numeric_limits<Value>::max()) - lowest + 1, background);
    for (const auto& entry : table.MaterialOfLabel)
    {
      dense[entry.first - lowest] = static_cast<Material>(entry.second);
    }
  }
  auto lookUp = [&](Value value) -> Material
  {
    if constexpr (IsSmallInteger<Value>)
    {
      return dense[static_cast<long long>(value) - std::numeric_limits<Value>::min()];
    }
    else
    {
      const long long label = static_cast<long long>(value);
      const auto& map = table.MaterialOfLabel;
      const auto it =
        std::lower_bound(map.begin(), map.end(), std::make_pair(label, std::uint32_t(0)));
      return static_cast<Material>(it->second);
    }
  };

  vtkSMPTools::For(0, gridDims[2],
    [&](int firstLayer, int pastLayer)
    {
      for (int kk = firstLayer; kk < pastLayer; ++kk)
      {
        Material* layer = grid + kk * layerSize;
        const int k = kk - padLow[2];
        if (k < 0 || k >= block.Dims[2])
        {
          std::fill(layer, layer + layerSize, background);
          continue;
        }
        for (int jj = 0; jj < gridDims[1]; ++jj)
        {
          Material* row = layer + jj * rowLength;
          const int j = jj - padLow[1];
          if (j < 0 || j >= block.Dims[1])
          {
            std::fill(row, row + rowLength, background);
            continue;
          }
          std::fill(row, row + padLow[0], background);
          std::fill(row + padLow[0] + block.Dims[0], row + rowLength, background);
          const Value* source = block.Origin + k * block.Strides[2] + j * block.Strides[1];
          Material* target = row + padLow[0];
          Value previous = source[0];
          Material material = lookUp(previous);
          for (int i = 0; i < block.Dims[0]; ++i)
          {
            const Value value = source[i * block.Strides[0]];
            if (value != previous)
            {
              previous = value;
              material = lookUp(value);
            }
            target[i] = material;
          }
        }
      }
    });
}

#define M3C_INSTANTIATE_VALUE(Value)                                                               \
  template bool CollectLabels<Value>(                                                              \
    const LabelBlock<Value>&, std::vector<long long>&, std::string&);                              \
  template void FillMaterialGrid<Value, std::uint8_t>(                                             \
    const LabelBlock<Value>&, const MaterialTable&, const int[3], const int[3], std::uint8_t*);    \
  template void FillMaterialGrid<Value, std::uint16_t>(                                            \
    const LabelBlock<Value>&, const MaterialTable&, const int[3], const int[3], std::uint16_t*);   \
  template void FillMaterialGrid<Value, std::uint32_t>(                                            \
    const LabelBlock<Value>&, const MaterialTable&, const int[3], const int[3], std::uint32_t*);
M3C_INSTANTIATE_VALUE(char)
M3C_INSTANTIATE_VALUE(signed char)
M3C_INSTANTIATE_VALUE(unsigned char)
M3C_INSTANTIATE_VALUE(short)
M3C_INSTANTIATE_VALUE(unsigned short)
M3C_INSTANTIATE_VALUE(int)
M3C_INSTANTIATE_VALUE(unsigned int)
M3C_INSTANTIATE_VALUE(long)
M3C_INSTANTIATE_VALUE(unsigned long)
M3C_INSTANTIATE_VALUE(long long)
M3C_INSTANTIATE_VALUE(unsigned long long)
M3C_INSTANTIATE_VALUE(float)
M3C_INSTANTIATE_VALUE(double)
#undef M3C_INSTANTIATE_VALUE
}
