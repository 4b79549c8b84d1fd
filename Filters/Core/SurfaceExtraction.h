// The M3C sweep over a volume of material indices (and M3S over a plane), no VTK
// pipeline. Materials are indices in priority order: a smaller index has the higher
// connectivity priority. Closing layers, label mapping and world placement are the
// caller's (see LabelGrid.h).
//
// The 3D sweep runs in two threaded passes over blocks of cube rows, as VTK's
// flying-edges filters do: the first finds the surface cubes and counts their points and
// triangles, prefix sums give every block its output range, the second writes. Points
// are numbered by the cube that owns them in grid order, so the output is the same for
// any number of threads.
#ifndef m3c_SurfaceExtraction_h
#define m3c_SurfaceExtraction_h

#include "LargeArrays.h"
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

namespace m3c
{
struct ExtractionSettings
{
  /// World position = IndexToWorld * (2i, 2j, 2k, 1) for grid point (i, j, k) of the
  /// material grid: nodes have integer "doubled" index coordinates.
  double IndexToWorld[3][4] = { { 0.5, 0, 0, 0 }, { 0, 0.5, 0, 0 }, { 0, 0, 0.5, 0 } };
  /// Added to the doubled index coordinates before IndexToWorld: where the grid's first
  /// point lies in the doubled index space of the whole image. A block of the image then
  /// places a point it shares with a neighbour from the same numbers, so bit for bit where
  /// the neighbour and the whole image do.
  double IndexOffset[3] = { 0, 0, 0 };
  /// Per material: its place in the output's component order. A boundary's component 0
  /// is the material with the smaller value, and triangles are oriented from it.
  std::vector<std::uint32_t> OutputOrder;
  /// IndexToWorld reverses orientation (negative determinant): triangles are flipped so
  /// that normals still point from component 0 into component 1 in world space.
  bool Mirrored = false;
  /// Called on the calling thread with the fraction of work done.
  std::function<void(double)> Progress;
  /// Polled on the calling thread between blocks of work; true stops the sweep.
  std::function<bool()> AbortRequested;
};

template <typename Material>
class VolumeSurface
{
public:
  /// values: dims[0] * dims[1] * dims[2] materials, x fastest. Kept by pointer.
  VolumeSurface(const Material* values, const int dims[3], ExtractionSettings settings);
  ~VolumeSurface();
  VolumeSurface(const VolumeSurface&) = delete;
  VolumeSurface& operator=(const VolumeSurface&) = delete;

  /// First pass. False when aborted.
  bool Count();
  std::size_t GetNumberOfPoints() const;
  std::size_t GetNumberOfTriangles() const;
  /// Cubes with more than one material among their corners, after Count().
  std::size_t GetNumberOfSurfaceCubes() const;

  /// Second pass, after Count(), into caller-allocated arrays: 3 coordinates per point,
  /// 3 point ids per triangle, 2 materials per triangle (component 0, component 1), and
  /// the NodeType of every point (NodeClassification.h), which the cube cases give: a
  /// mid-edge node always separates the two materials of its edge, and the face and cube
  /// centres are classed from their cubes' CubeCase::Holders. False when aborted.
  template <typename Real>
  bool Write(
    Real* points, long long* triangles, Material* boundaryMaterials, std::uint8_t* nodeTypes);

private:
  struct Internals;
  std::unique_ptr<Internals> Impl;
};

/// Labels fragmented like the intensities of an MRI or CT rather than a segmentation's:
/// the surface crosses at least FragmentedMinimumCubes cubes (fewer say little) with more
/// than FragmentedTrianglesPerCube triangles per cube on average. Measured on real images
/// (Documentation/MultiMaterialMarchingCubes.md, "Intensity images"): segmentations give
/// 2.3 to 6.0, T1 templates 14 to 20.
constexpr std::size_t FragmentedMinimumCubes = 10000;
constexpr double FragmentedTrianglesPerCube = 10.0;
inline bool LooksFragmented(std::size_t triangles, std::size_t surfaceCubes)
{
  return surfaceCubes >= FragmentedMinimumCubes &&
    double(triangles) > FragmentedTrianglesPerCube * double(surfaceCubes);
}

template <typename Material>
struct PlaneContours
{
  std::vector<double> Points;              // 3 per point
  std::vector<long long> Segments;         // 2 per segment
  std::vector<Material> BoundaryMaterials; // 2 per segment (component 0, component 1)
};

/// M3S over a plane of dims[0] x dims[1] materials (u fastest); IndexToWorld maps
/// (2u, 2v, 0) + IndexOffset. Segments a -> b are oriented so that (b - a) x n points from
/// component 0 into component 1, n being the world image of the third index axis (flipped when
/// Mirrored). Serial: planes are small.
template <typename Material>
PlaneContours<Material> ExtractPlaneContours(
  const Material* values, const int dims[2], const ExtractionSettings& settings);
}

#endif
