// Which cells of a surface meet other than along the points and edges they share: the
// guard the smoothing filter uses so that moving points never makes triangles cross.
//
// Plain C++ (threads through vtkSMPTools). Triangles (3D) or segments (2D, lying in one
// plane). Two cells sharing point ids may touch only there; cells sharing no id may not
// touch at all. Near-contacts count: an orientation whose signed distance is below
// tolerance * (the pair's longest box side) counts as zero, so the answer errs towards
// "crossing" and survives later rounding of the coordinates.
#ifndef m3c_CellCrossings_h
#define m3c_CellCrossings_h

#include <cstddef>
#include <memory>
#include <vector>

namespace m3c
{
struct CompressedLists;

/// Near-contacts within this share of the pair's longest box side count as contacts.
constexpr double DefaultCrossingTolerance = 1e-8;

/// points: 3 coordinates per point, read on every search (they may change in between);
/// cellPoints: cellSize (2 or 3) ids per cell. Each search returns the ids of every cell
/// that takes part in an improper contact, sorted, each once. Pairs sharing points are
/// judged around each point, except where the triangles around a point form one fan
/// that is a height field over their summed normal and turns once around it (then none
/// of them meet beyond what they share); pairs sharing none are judged where their boxes
/// overlap, in a uniform grid, so the cost grows linearly with the number of cells for
/// meshes of even cell size. Degenerate cells (repeated ids) are ignored.
class CrossingSearch
{
public:
  /// cellsAround: the cells around each point (CompressedLists.h), if the caller has
  /// them, to be used while the search lives; the search lists them itself when some cell
  /// is degenerate.
  CrossingSearch(const double* points, const long long* cellPoints, int cellSize,
    std::size_t numberOfCells, double tolerance = DefaultCrossingTolerance,
    const CompressedLists* cellsAround = nullptr);
  ~CrossingSearch();
  CrossingSearch(const CrossingSearch&) = delete;
  CrossingSearch& operator=(const CrossingSearch&) = delete;

  /// Judges every pair.
  std::vector<std::size_t> FindAll();

  /// Judges only pairs with a cell flagged in `flagged` (one flag per cell): after a
  /// local change, only the cells around it need a second look. Only the points of cells
  /// flagged here or in earlier calls may have moved since the first search; the grid of
  /// that search is reused, so a call costs about as much as the flagged cells.
  std::vector<std::size_t> FindAmong(const std::vector<char>& flagged);

private:
  class Internals;
  std::unique_ptr<Internals> Impl;
};

/// A single search: every pair, or with `candidates` the pairs with a flagged cell.
std::vector<std::size_t> FindCrossingCells(const double* points, const long long* cellPoints,
  int cellSize, std::size_t numberOfCells, double tolerance = DefaultCrossingTolerance,
  const std::vector<char>* candidates = nullptr);
}

#endif
