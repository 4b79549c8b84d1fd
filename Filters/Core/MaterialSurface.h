// One material's closed surface as a view of the shared multi-material surface.
//
// Plain C++, no VTK. A material's surface is the set of cells that carry its label in
// their BoundaryLabels pair. A cell's right-hand normal points out of component 0
// (Documentation/Conventions.md), so the cells where the material is component 1 are
// reversed to point out of it too. The material's points are renumbered compactly, with
// a map back to the shared point ids, so that two materials' surfaces can be matched
// point for point along their interface.
#ifndef m3c_MaterialSurface_h
#define m3c_MaterialSurface_h

#include <cstddef>
#include <vector>

namespace m3c
{
struct MaterialSurface
{
  long long Label = 0;
  /// cellSize local point ids per cell, in the order of the shared surface's cells, each
  /// cell oriented outward of the material.
  std::vector<long long> CellPoints;
  /// Per local point, its id in the shared surface; increasing, so local ids follow the
  /// shared order.
  std::vector<long long> SharedPointIds;
  /// Per cell, its id in the shared surface.
  std::vector<std::size_t> SharedCellIds;
  /// Per cell, the material on its other side.
  std::vector<long long> Neighbours;
};

/// The surfaces of `labels` (distinct; one entry each, in the order given; a label that no
/// cell carries gives an empty surface) from numCells cells of cellSize (3 triangles, 2
/// segments) point ids in cellPoints and their BoundaryLabels pairs in boundaryLabels.
/// A cell whose two components are both the label counts once, as it is.
/// The materials are built in parallel (vtkSMPTools); the result does not depend on the
/// number of threads. Throws std::invalid_argument for a cellSize other than 2 or 3 or a
/// label listed twice, and std::out_of_range for a point id outside [0, numPoints).
std::vector<MaterialSurface> ExtractMaterialSurfaces(const long long* cellPoints, int cellSize,
  std::size_t numCells, std::size_t numPoints, const long long* boundaryLabels,
  const std::vector<long long>& labels);
}

#endif
