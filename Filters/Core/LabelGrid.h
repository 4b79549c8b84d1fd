// From an image's label values to the grid of material indices that the sweep reads:
// which labels are present, their priority order, the background, and the closing layers.
// Plain C++, no VTK pipeline.
#ifndef m3c_LabelGrid_h
#define m3c_LabelGrid_h

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace m3c
{
/// A block of label values: dims points, x fastest, with element strides per axis.
template <typename Value>
struct LabelBlock
{
  const Value* Origin;
  int Dims[3];
  long long Strides[3];
};

/// The distinct labels of a block in increasing order. Fails, with a message, when a value
/// is not an integer (NaN, infinite or fractional floating-point values).
template <typename Value>
bool CollectLabels(
  const LabelBlock<Value>& block, std::vector<long long>& labels, std::string& error);

struct MaterialTable
{
  /// Material index -> label; index order is connectivity priority order.
  std::vector<long long> Labels;
  std::uint32_t Background = 0;
  /// Per material: its rank by label with the background last (the output's component
  /// order, Documentation/Conventions.md).
  std::vector<std::uint32_t> OutputOrder;
  /// Every label present in the image -> its material (the background's for labels not
  /// selected), sorted by label.
  std::vector<std::pair<long long, std::uint32_t>> MaterialOfLabel;
};

/// Priority: labels listed in `priority` first, in that order, then the others by
/// increasing label. With `selected` non-empty, labels not in it become background.
MaterialTable MakeMaterialTable(const std::vector<long long>& present, long long background,
  const std::vector<long long>& priority, const std::vector<long long>& selected);

/// Writes the block's materials into `grid`, whose dims are the block's plus padLow and
/// padHigh layers per axis; the layers hold the background. Threaded.
template <typename Value, typename Material>
void FillMaterialGrid(const LabelBlock<Value>& block, const MaterialTable& table,
  const int padLow[3], const int padHigh[3], Material* grid);
}

#endif
