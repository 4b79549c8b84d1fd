// The regions of a multi-material surface: the connected pieces of each material's
// boundary, and the volume (2D: area) each encloses. Shared by the smoothing and the
// decimation filters, which must not let a region collapse. Plain C++.
#ifndef m3c_MaterialRegions_h
#define m3c_MaterialRegions_h

#include "CompressedLists.h"
#include "LargeArrays.h"
#include <cstddef>
#include <vector>

namespace m3c
{
struct MaterialRegions
{
  /// Two per cell: the region on the side of its first material (pairs[2 c]), then on the
  /// side of its second.
  LargeArray<long long> OfSide;
  /// Per region: some facet of it has no other cell that goes on with its material (a
  /// surface with a border); the volume of such a region means nothing.
  std::vector<char> Open;
};

/// cellPoints: cellSize ids per cell (3: triangles, 2: the segments of a 2D surface);
/// pairs: 2 materials per cell. Two cell sides belong to one region when the cells share a
/// facet (triangles an edge, segments a point) and the sides face the same material.
/// cellsAround: the cells around each point (CompressedLists.h), if the caller has them;
/// otherwise they are built here. Threaded; the numbering is the same for any number of
/// threads (regions in the order of their first cell side).
MaterialRegions NumberRegions(std::size_t numberOfPoints, const long long* cellPoints, int cellSize,
  std::size_t numberOfCells, const long long* pairs, const CompressedLists* cellsAround = nullptr);

/// The volume each region of a triangle surface encloses, from the triangles' orientation
/// (a normal points out of its first material): positive for a closed region, whatever
/// its shape.
std::vector<double> RegionVolumes(const MaterialRegions& regions, const double* points,
  const long long* cellPoints, std::size_t numberOfCells);

/// The vector area each region of a 2D surface encloses (3 components per region): for a
/// closed region, its area times the unit normal of the plane around which its curve runs
/// counter-clockwise. cellPoints: 2 ids per segment.
std::vector<double> RegionAreas(const MaterialRegions& regions, const double* points,
  const long long* cellPoints, std::size_t numberOfCells);
}

#endif
