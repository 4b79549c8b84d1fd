// The decimation's uniform grid of boxes (Decimation.h): the triangles near a step, and
// the steps of a round near each other, are found through it. Plain C++ (vtkSMPTools for
// threads), header only.
#ifndef m3c_BoxGrid_h
#define m3c_BoxGrid_h

#include "CompressedLists.h"
#include "Vector3.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

namespace m3c
{
using FloatBox = std::array<float, 6>; // xmin xmax ymin ymax zmin zmax

// Items (triangles, or the round's steps) bucketed by the cells of a uniform grid
// that their bounding boxes overlap, in compressed rows. Built at once and in parallel:
// rebuilding it each round costs less than keeping a changing one up to date. Items are
// numbered in 32 bits, as the decimation's triangles are.
class BoxGrid
{
public:
  // Sets the cells (about `cellSize` wide, at most maxCells of them, over `bounds`; boxes
  // outside go to the border cells).
  void Shape(const double bounds[6], double cellSize, std::size_t maxCells)
  {
    double size = cellSize;
    for (;;)
    {
      std::size_t cells = 1;
      for (int k = 0; k < 3; ++k)
      {
        this->Dims[k] = static_cast<long long>((bounds[2 * k + 1] - bounds[2 * k]) / size) + 1;
        cells *= static_cast<std::size_t>(this->Dims[k]);
      }
      if (cells <= maxCells)
      {
        this->Cells = cells;
        break;
      }
      size *= 1.26;
    }
    this->Size = size;
    for (int k = 0; k < 3; ++k)
    {
      this->Origin[k] = bounds[2 * k];
    }
  }

  // A box of floats that holds the given one (what Fill takes), or with `keep` false, the
  // box of an item left out.
  static FloatBox Rounded(const double box[6], bool keep)
  {
    FloatBox rounded;
    for (int k = 0; k < 6; k += 2)
    {
      rounded[k] = keep ? FloatBelow(box[k]) : std::numeric_limits<float>::quiet_NaN();
      rounded[k + 1] = keep ? FloatAbove(box[k + 1]) : rounded[k];
    }
    return rounded;
  }

  // Fills the grid with items 0 to count - 1 and their boxes (see Rounded), which must
  // stay in place while the grid is used. A cell lists its items in no particular order:
  // whoever reads them must not depend on it.
  void Fill(std::size_t count, const FloatBox* boxes)
  {
    this->ItemBoxes = boxes;
    this->Lists.Build(this->Cells, count,
      [&](std::size_t i, auto&& visit)
      {
        const FloatBox& b = boxes[i];
        const double box[6] = { b[0], b[1], b[2], b[3], b[4], b[5] };
        this->ForCells(
          box, [&](std::size_t cell, const long long*, const long long*) { visit(cell); });
      });
  }

  // Calls visit(item) once for each item whose box overlaps `box`, in the first cell
  // (along each axis) that both cover.
  template <typename Visit>
  void Find(const double box[6], Visit&& visit) const
  {
    this->ForCells(box,
      [&](std::size_t cell, const long long at[3], const long long low[3])
      {
        for (std::size_t k = this->Lists.Begin(cell), past = this->Lists.Begin(cell + 1); k < past;
             ++k)
        {
          const std::int32_t item = static_cast<std::int32_t>(this->Lists.Item(k));
          if (!this->Overlaps(item, box))
          {
            continue;
          }
          // An item is listed from its own first cell on: unless the search starts later
          // along an axis, this must be that cell.
          const FloatBox& b = this->ItemBoxes[item];
          auto firstAlong = [&](int axis)
          { return at[axis] == low[axis] || this->CellOf(axis, b[2 * axis]) == at[axis]; };
          const bool first = firstAlong(0) && firstAlong(1) && firstAlong(2);
          if (first)
          {
            visit(item);
          }
        }
      });
  }

  bool Overlaps(std::int32_t item, const double box[6]) const
  {
    const FloatBox& b = this->ItemBoxes[item];
    return b[0] <= box[1] && b[1] >= box[0] && b[2] <= box[3] && b[3] >= box[2] && b[4] <= box[5] &&
      b[5] >= box[4];
  }

private:
  // The cell holding `coordinate` along `axis`, clamped to the grid before the conversion,
  // which far or infinite coordinates would overflow.
  long long CellOf(int axis, double coordinate) const
  {
    const double last = static_cast<double>(this->Dims[axis] - 1);
    return static_cast<long long>(
      std::clamp(std::floor((coordinate - this->Origin[axis]) / this->Size), 0.0, last));
  }

  // The cells the box covers along each axis; false for an empty box (the union of none)
  // or a left-out item (NaN), which cover none.
  bool CellRange(const double box[6], long long low[3], long long high[3]) const
  {
    for (int k = 0; k < 3; ++k)
    {
      if (!(box[2 * k] <= box[2 * k + 1]))
      {
        return false;
      }
      low[k] = this->CellOf(k, box[2 * k]);
      high[k] = this->CellOf(k, box[2 * k + 1]);
    }
    return true;
  }

  // Calls function(cell, at, low) for every cell the box covers: `at` is the cell's
  // position along each axis, `low` the box's first cell.
  template <typename Function>
  void ForCells(const double box[6], Function&& function) const
  {
    long long low[3], high[3];
    if (!this->CellRange(box, low, high))
    {
      return;
    }
    long long at[3];
    for (at[2] = low[2]; at[2] <= high[2]; ++at[2])
      for (at[1] = low[1]; at[1] <= high[1]; ++at[1])
        for (at[0] = low[0]; at[0] <= high[0]; ++at[0])
        {
          function(
            static_cast<std::size_t>((at[2] * this->Dims[1] + at[1]) * this->Dims[0] + at[0]), at,
            low);
        }
  }

  std::size_t Cells = 1;
  KeyedLists Lists;                    // the items of each cell
  const FloatBox* ItemBoxes = nullptr; // see Fill
  double Origin[3] = {};
  double Size = 1;
  long long Dims[3] = { 1, 1, 1 };
};
}

#endif
