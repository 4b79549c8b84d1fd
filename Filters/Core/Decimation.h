// Decimation of a multi-material surface (Documentation/Method.md, "Decimation") that keeps
// the output contract of Documentation/Conventions.md: every material stays closed with its
// topology, junction curves and corner nodes stay, no interface appears or vanishes, no
// triangle flips or crosses another.
//
// Both methods remove one node per step by moving it onto a neighbour (a half-edge
// collapse, which re-triangulates the node's hole as a fan from that neighbour) or, for
// the quadric method, by merging two nodes at a new position:
// - VertexRemoval (Schroeder-Zarge-Lorensen as in Method.md): a simple node is judged by its
//   distance to the area-weighted average plane of its triangles, an edge node by its
//   distance to the segment joining its two junction neighbours; the hole becomes the fan
//   of best minimum triangle quality among the neighbours allowed below.
// - EdgeCollapse (Garland-Heckbert quadrics): an edge is judged by the quadric error of
//   the merged node; two simple nodes merge at the quadric optimum, two nodes of one
//   junction curve at the best point of their edge, otherwise the node moves onto the
//   neighbour.
// Constraints shared by both: corner nodes and locked points never move, new triangles
// stay inside the given bounds (both for pieces); a node may move onto a neighbour
// only when the edge between them carries every material pair around the node (so
// junction nodes move along their curve only and no new adjacency appears); the link
// condition holds for every material's surface and for every pair's sheet (with its
// junction curve as boundary), so each keeps its topology; no new triangle is a duplicate,
// flips against the triangle it replaces, is a sliver, or touches any triangle other than
// along shared edges and points (TriangleContact.h; checked against nearby triangles in a
// uniform grid, BoxGrid.h, unless PreventCrossings is off); no closed region (a connected
// piece of a material's surface) keeps less than a tenth of the volume it encloses in the
// input.
//
// Steps run in rounds: costs of changed nodes are computed in parallel, the cheapest
// nodes with disjoint neighbourhoods are chosen in (cost, id) order and checked in
// parallel against the mesh before the round, then (in parallel too) against the new
// triangles of the earlier steps of the round; a serial pass in that order puts off
// merges next to an earlier merge's target and steps that would shrink a region too
// far, and the rest are applied in parallel. Steps put off try again next round. The
// result does not depend on the thread count.
// Plain C++ (vtkSMPTools for threads), no pipeline.
#ifndef m3c_Decimation_h
#define m3c_Decimation_h

#include <array>
#include <cstddef>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace m3c
{
enum class DecimationMethod
{
  VertexRemoval = 0,
  EdgeCollapse = 1
};

struct DecimationSettings
{
  DecimationMethod Method = DecimationMethod::EdgeCollapse;
  double TargetReduction = 0.9; // fraction of the triangles to remove, in [0, 1]
  // Bound on the distance between the input and output surfaces (both ways), tracked as
  // an accumulated estimate per triangle; infinity for no bound.
  double MaximumError = std::numeric_limits<double>::infinity();
  // Refuse steps whose new triangles would touch other triangles. Off saves the grid and
  // the searches in it but gives up the guarantee of no intersections.
  bool PreventCrossings = true;
  bool SinglePrecision = false; // output points are floats: moved points round first
  // Empty, or one flag per input point: a locked point is never moved or removed, as a
  // corner node is (a neighbour may still move onto it). Pieces lock their seams.
  std::vector<bool> LockedPoints;
  // Every new triangle keeps its corners strictly inside this box: low and high of the
  // corners' coordinate along each of BoundsAxes (three unit vectors, by default x, y, z;
  // a rotated image's axes for its pieces). A piece passes its block shrunk by more than
  // any piece's triangles reach out of their own block: then new triangles of two pieces
  // never meet each other, nor the other piece's old ones (Documentation/Pieces.md).
  std::array<double, 9> BoundsAxes = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  std::array<double, 6> Bounds = { -std::numeric_limits<double>::infinity(),
    std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
    std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
    std::numeric_limits<double>::infinity() };
  std::function<void(double)> Progress; // fraction done, may be empty
  std::function<bool()> AbortRequested; // may be empty
};

struct DecimatedSurface
{
  std::vector<double> Points;           // 3 per kept point
  std::vector<long long> KeptPoints;    // input id of each output point, increasing
  std::vector<long long> Triangles;     // 3 output point ids per output triangle
  std::vector<long long> KeptTriangles; // input id of each output triangle, increasing
  bool Aborted = false;
  // Where the time went: wall seconds of each part, summed over the rounds.
  int Rounds = 0;
  double SetUpSeconds = 0;     // keys, node classes, regions, lists, quadrics
  double GridSeconds = 0;      // the grid of the triangles, filled every round
  double CostingSeconds = 0;   // costs of the changed nodes
  double SelectionSeconds = 0; // the cheapest nodes with disjoint neighbourhoods
  double CheckSeconds = 0;     // each chosen step against the mesh
  double ConflictSeconds = 0;  // each valid step against the earlier ones of its round
  double ApplySeconds = 0;     // accepting the steps in order and applying them
};

/// points: 3 doubles per point; triangles: 3 point ids each; materials: 2 material
/// numbers per triangle (the two sides; any integers). Points in no triangle are dropped.
/// Throws std::invalid_argument for ids out of range, more than 2^31 - 1 points or
/// triangles, non-finite coordinates, or LockedPoints neither empty nor one per point.
DecimatedSurface DecimateSurface(const double* points, std::size_t numberOfPoints,
  const long long* triangles, std::size_t numberOfTriangles, const long long* materials,
  const DecimationSettings& settings);
}

#endif
