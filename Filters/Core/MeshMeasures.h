// Per-material measures of a multi-material boundary mesh: cell count, boundary area and
// enclosed volume.
//
// Plain C++, no VTK. In 3D the cells are triangles, in 2D line segments; every cell
// separates the two materials of its BoundaryLabels pair and is oriented from component 0
// into component 1 (see Documentation/Conventions.md).
#ifndef m3c_MeshMeasures_h
#define m3c_MeshMeasures_h

#include <cstddef>
#include <vector>

namespace m3c
{
struct MaterialMeasure
{
  long long label;   // material label
  std::size_t cells; // triangles (3D) or segments (2D) bounding it
  double area;       // total triangle area (3D) or total segment length (2D)
  double volume;     // enclosed volume (3D) or enclosed area (2D, w.r.t. planeNormal),
                     // > 0 for a correctly oriented closed boundary
};

/// points: numPoints * 3 doubles; cellPoints: numCells * cellSize point ids (cellSize 3 =
/// triangles, 2 = segments); boundaryLabels: numCells * 2 values (comp0, comp1).
/// A triangle's right-hand normal points from comp0 into comp1; for a segment a->b,
/// (b - a) x planeNormal points from comp0 into comp1 (planeNormal is used only when
/// cellSize == 2 and may be null otherwise).
///
/// Volume comes from the divergence theorem, so it is exact only for a closed boundary.
/// A cell with comp0 == comp1 counts once for that label and adds no volume.
/// Returns one entry per label present in boundaryLabels except `background`, sorted by
/// label. Throws std::invalid_argument for a cellSize other than 2 or 3 or a zero
/// planeNormal in 2D, and std::out_of_range for a point id outside [0, numPoints).
std::vector<MaterialMeasure> MeasureMaterials(const double* points, std::size_t numPoints,
  const long long* cellPoints, int cellSize, std::size_t numCells, const long long* boundaryLabels,
  long long background, const double planeNormal[3]);
}

#endif
