// Closure check of a multi-material surface, per material.
//
// Plain C++, no VTK. A material's part of the surface is the set of cells that carry its
// label, each oriented outward of the material. The part is closed and consistently
// oriented when every directed edge is matched by the reverse edge of another cell.
#ifndef m3c_MaterialClosure_h
#define m3c_MaterialClosure_h

#include <cstddef>
#include <utility>
#include <vector>

namespace m3c
{
/// Per non-background label, the number of directed edges of its cells (oriented outward
/// of the label: as-is when it is component 0, reversed when component 1) not matched by
/// an opposite one; 0 means closed and consistently oriented.
/// For segments (cellSize 2): per point, |outgoing - incoming|, summed over the points.
///
/// cellPoints holds numCells * cellSize point ids, boundaryLabels numCells * 2 labels.
/// The result is sorted by label and lists every non-background label that occurs.
/// cellSize must be 2 or 3; any other value gives an empty result.
std::vector<std::pair<long long, std::size_t>> CountUnmatchedEdges(const long long* cellPoints,
  int cellSize, std::size_t numCells, const long long* boundaryLabels, long long background);
}

#endif
