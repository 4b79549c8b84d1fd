// Which cells of a surface meet other than along the points and edges they share: the
// guard the smoothing filter uses so that moving points never makes triangles cross.
//
// Plain C++ (threads through vtkSMPTools). Triangles (3D) or segments (2D, lying in one
// plane). Two cells sharing point ids may touch only there; cells sharing no id may not
// touch at all. Near-contacts count: an orientation whose signed distance is below
// tolerance * (the pair's longest edge) counts as zero, so the answer errs towards
// "crossing" and survives later rounding of the coordinates.
#ifndef m3c_CellCrossings_h
#define m3c_CellCrossings_h

#include "vtkFiltersMultiMaterialModule.h" // For export macro

#include <cstddef>
#include <vector>

namespace m3c
{
/// points: 3 coordinates per point; cellPoints: cellSize (2 or 3) ids per cell. Returns the
/// ids of every cell that takes part in an improper contact, sorted, each once. Pairs
/// sharing points are judged around each point, except where the triangles around a
/// point form one fan that is a height field over their summed normal and turns once
/// around it (then none of them meet beyond what they share); pairs sharing none are
/// judged where their boxes overlap, in a uniform grid, so the cost grows linearly with
/// the number of cells for meshes of even cell size. Degenerate cells (repeated ids) are
/// ignored. With `candidates` (one flag per cell) only pairs with a flagged cell are
/// judged, and only the flagged cells are gridded: after a local change, only the cells
/// around it need a second look.
VTKFILTERSMULTIMATERIAL_EXPORT std::vector<std::size_t> FindCrossingCells(const double* points,
  const long long* cellPoints, int cellSize, std::size_t numberOfCells, double tolerance = 1e-8,
  const std::vector<char>* candidates = nullptr);
}

#endif
