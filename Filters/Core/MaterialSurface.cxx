#include "MaterialSurface.h"

#include <vtkSMPThreadLocal.h>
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

// localIds: one entry per shared point, all -1, and left so; it maps the material's points
// to their local ids meanwhile.
MaterialSurface BuildSurface(long long label, const CellSelection& selection,
  const long long* cellPoints, int cellSize, const long long* boundaryLabels,
  std::vector<long long>& localIds)
{
  MaterialSurface surface;
  surface.Label = label;
  surface.SharedCellIds = selection.Cells;
  std::vector<long long>& shared = surface.SharedPointIds;
  for (const std::size_t cell : selection.Cells)
  {
    for (const long long* id = cellPoints + cell * cellSize;
         id < cellPoints + (cell + 1) * cellSize; ++id)
    {
      if (localIds[*id] < 0)
      {
        localIds[*id] = 0;
        shared.push_back(*id);
      }
    }
  }
  std::sort(shared.begin(), shared.end());
  for (std::size_t local = 0; local < shared.size(); ++local)
  {
    localIds[shared[local]] = static_cast<long long>(local);
  }

  surface.CellPoints.resize(selection.Cells.size() * cellSize);
  surface.Neighbours.resize(selection.Cells.size());
  for (std::size_t k = 0; k < selection.Cells.size(); ++k)
  {
    const std::size_t cell = selection.Cells[k];
    long long* corners = &surface.CellPoints[k * cellSize];
    for (int corner = 0; corner < cellSize; ++corner)
    {
      corners[corner] = localIds[cellPoints[cell * cellSize + corner]];
    }
    if (selection.Reversed[k])
    {
      // (a, b, c) -> (a, c, b) and (a, b) -> (b, a): the same cell, facing the other way.
      std::swap(corners[cellSize - 2], corners[cellSize - 1]);
    }
    const long long* pair = boundaryLabels + 2 * cell;
    surface.Neighbours[k] = selection.Reversed[k] ? pair[0] : pair[1];
  }
  for (const long long id : shared)
  {
    localIds[id] = -1;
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
  vtkSMPThreadLocal<std::vector<long long>> localIds;
  vtkSMPTools::For(0, static_cast<long long>(labels.size()),
    [&](long long begin, long long end)
    {
      std::vector<long long>& local = localIds.Local();
      local.resize(numPoints, -1);
      for (long long i = begin; i < end; ++i)
      {
        surfaces[i] =
          BuildSurface(labels[i], selections[i], cellPoints, cellSize, boundaryLabels, local);
      }
    });
  return surfaces;
}
}
