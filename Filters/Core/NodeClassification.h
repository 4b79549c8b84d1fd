// Node classes of a multi-material surface (Documentation/Method.md, "Node classes"): a
// node's material set is the union of the material pairs of the cells around it. Simple:
// two materials. Edge: three or more, with exactly two neighbours whose sets hold all of the
// node's materials (the node lies on a junction curve). Corner: any other node with three
// or more materials.
// Shared by the extractor, the smoothing and the decimation filters. Plain C++.
#ifndef m3c_NodeClassification_h
#define m3c_NodeClassification_h

#include <cstddef>
#include <cstdint>

namespace m3c
{
struct CompressedLists;

enum NodeType : std::uint8_t
{
  SimpleNode = 0,
  EdgeNode = 1,
  CornerNode = 2
};

/// cellPoints: cellSize (2 or 3) point ids per cell; pairs: the 2 materials of each cell,
/// in the same order for the same two materials. Writes one NodeType per point (points in
/// no cell are simple). When curveNeighbours is given (2 per point), each edge node gets
/// its two neighbours along the junction curve (smaller id first) and every other point
/// -1, -1: the smoothing filter moves edge nodes along them. cellsAround: the cells around
/// each point (CompressedLists.h), if the caller has them; otherwise they are built here.
/// Threaded; the result does not depend on the number of threads.
template <typename Material>
void ClassifyNodes(std::size_t numberOfPoints, const long long* cellPoints, int cellSize,
  std::size_t numberOfCells, const Material* pairs, std::uint8_t* nodeTypes,
  long long* curveNeighbours = nullptr, const CompressedLists* cellsAround = nullptr);
}

#endif
