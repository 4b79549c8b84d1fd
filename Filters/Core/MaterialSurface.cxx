#include "MaterialSurface.h"

#include <vtkSMPTools.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace m3c
{
namespace
{
// The cells of one material, as indices into the shared cell list, and whether each is
// reversed (the material is its component 1).
struct CellSelection
{
  std::vector<std::size_t> Cells;
  std::vector<bool> Reversed;
};

// One pass over the cells: each cell goes to the selections of the labels it carries.
std::vector<CellSelection> SelectCells(
  std::size_t numCells, const long long* boundaryLabels, const std::vector<long long>& labels)
{
  std::unordered_map<long long, std::size_t> indexOf;
  for (std::size_t i = 0; i < labels.size(); ++i)
  {
    if (!indexOf.emplace(labels[i], i).second)
    {
      throw std::invalid_argument("label " + std::to_string(labels[i]) + " is listed twice");
    }
  }
  std::vector<CellSelection> selections(labels.size());
  const auto add = [&](std::size_t cell, long long label, bool reversed)
  {
    const auto found = indexOf.find(label);
    if (found != indexOf.end())
    {
      selections[found->second].Cells.push_back(cell);
      selections[found->second].Reversed.push_back(reversed);
    }
  };
  for (std::size_t cell = 0; cell < numCells; ++cell)
  {
    const long long inside = boundaryLabels[2 * cell];
    const long long outside = boundaryLabels[2 * cell + 1];
    add(cell, inside, false);
    if (outside != inside)
    {
      add(cell, outside, true);
    }
  }
  return selections;
}

MaterialSurface BuildSurface(long long label, const CellSelection& selection,
  const long long* cellPoints, int cellSize, const long long* boundaryLabels)
{
  MaterialSurface surface;
  surface.Label = label;
  surface.SharedCellIds = selection.Cells;
  surface.Neighbours.reserve(selection.Cells.size());
  std::vector<long long>& ids = surface.SharedPointIds;
  ids.reserve(selection.Cells.size() * cellSize);
  for (const std::size_t cell : selection.Cells)
  {
    ids.insert(ids.end(), cellPoints + cell * cellSize, cellPoints + (cell + 1) * cellSize);
  }
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  ids.shrink_to_fit();

  surface.CellPoints.reserve(selection.Cells.size() * cellSize);
  for (std::size_t k = 0; k < selection.Cells.size(); ++k)
  {
    const std::size_t cell = selection.Cells[k];
    const long long* shared = cellPoints + cell * cellSize;
    const std::size_t first = surface.CellPoints.size();
    for (int corner = 0; corner < cellSize; ++corner)
    {
      surface.CellPoints.push_back(
        std::lower_bound(ids.begin(), ids.end(), shared[corner]) - ids.begin());
    }
    if (selection.Reversed[k])
    {
      // (a, b, c) -> (a, c, b) and (a, b) -> (b, a): the same cell, facing the other way.
      std::reverse(
        surface.CellPoints.begin() + first + (cellSize == 3 ? 1 : 0), surface.CellPoints.end());
    }
    const long long* pair = boundaryLabels + 2 * cell;
    surface.Neighbours.push_back(selection.Reversed[k] ? pair[0] : pair[1]);
  }
  return surface;
}
}

std::vector<MaterialSurface> ExtractMaterialSurfaces(const long long* cellPoints, int cellSize,
  std::size_t numCells, std::size_t numPoints, const long long* boundaryLabels,
  const std::vector<long long>& labels)
{
  if (cellSize != 2 && cellSize != 3)
  {
    throw std::invalid_argument("cell size must be 2 or 3, not " + std::to_string(cellSize));
  }
  for (std::size_t i = 0; i < numCells * cellSize; ++i)
  {
    if (cellPoints[i] < 0 || static_cast<std::size_t>(cellPoints[i]) >= numPoints)
    {
      throw std::out_of_range("cell " + std::to_string(i / cellSize) + " uses point " +
        std::to_string(cellPoints[i]) + " of " + std::to_string(numPoints));
    }
  }
  const std::vector<CellSelection> selections = SelectCells(numCells, boundaryLabels, labels);
  std::vector<MaterialSurface> surfaces(labels.size());
  vtkSMPTools::For(0, static_cast<long long>(labels.size()),
    [&](long long begin, long long end)
    {
      for (long long i = begin; i < end; ++i)
      {
        surfaces[i] = BuildSurface(labels[i], selections[i], cellPoints, cellSize, boundaryLabels);
      }
    });
  return surfaces;
}
}
