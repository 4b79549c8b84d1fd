// The regions of a multi-material triangle surface: the connected pieces of each
// material's boundary, and the volume each encloses. Shared by the smoothing and the
// decimation filters, which must not let a region collapse. Plain C++.
#ifndef m3c_MaterialRegions_h
#define m3c_MaterialRegions_h

#include "CompressedLists.h"
#include "vtkFiltersMultiMaterialModule.h" // For export macro

#include <cstddef>
#include <vector>

namespace m3c
{
struct MaterialRegions
{
  /// Two per triangle: the region on the side of its first material (pairs[2 t]), then on
  /// the side of its second.
  std::vector<long long> OfSide;
  /// Per region: some edge of it has no other triangle that goes on with its material (a
  /// surface with a border); the volume of such a region means nothing.
  std::vector<char> Open;
};

/// cellPoints: 3 ids per triangle; pairs: 2 materials per triangle. Two triangle sides
/// belong to one region when the triangles share an edge and the sides face the same
/// material. cellsAround: the cells around each point (CompressedLists.h), if the caller
/// has them; otherwise they are built here. Threaded; the numbering is the same for any
/// number of threads (regions in the order of their first triangle side).
VTKFILTERSMULTIMATERIAL_EXPORT MaterialRegions NumberRegions(std::size_t numberOfPoints,
  const long long* cellPoints, std::size_t numberOfCells, const long long* pairs,
  const CompressedLists* cellsAround = nullptr);

/// The volume each region encloses, from the triangles' orientation (a normal points out
/// of its first material): positive for a closed region, whatever its shape.
VTKFILTERSMULTIMATERIAL_EXPORT std::vector<double> RegionVolumes(const MaterialRegions& regions,
  const double* points, const long long* cellPoints, std::size_t numberOfCells);
}

#endif
