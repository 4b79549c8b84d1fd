// Test-side measures of what decimation must keep: per-material topology, the set of
// material pairs, corner nodes, and the two-sided distance between two surfaces.
// Shared by the decimation tests and the decimation benchmark.
#ifndef mmtest_DecimationChecks_h
#define mmtest_DecimationChecks_h

#include <vtkPolyData.h> // For DecimationReference's destructor
#include <vtkSmartPointer.h>
#include <vtkType.h>

#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace mmtest
{
struct SurfaceTopology
{
  long long components = 0;
  long long euler = 0; // V - E + F
  bool operator==(const SurfaceTopology& other) const
  {
    return components == other.components && euler == other.euler;
  }
};

/// For each material label in BoundaryLabels (background excluded): the connected
/// components (through shared points) and the Euler characteristic of its triangles.
std::map<long long, SurfaceTopology> MaterialTopology(vtkPolyData* mesh, long long background);

/// The enclosed volume of each region: each connected piece (through shared points) of
/// each label's triangles, background included, with the triangles oriented out of their
/// first BoundaryLabels component. The outside of the background comes out negative.
std::vector<double> RegionVolumes(vtkPolyData* mesh);

/// The same for the segments of a 2D surface in the plane with unit normal planeNormal:
/// the area each region encloses, positive around its material.
std::vector<double> RegionAreas(vtkPolyData* mesh, const double planeNormal[3]);

/// The (smaller, larger) label pairs present in BoundaryLabels.
std::set<std::pair<long long, long long>> MaterialPairs(vtkPolyData* mesh);

/// Number of points of `before` with NodeType corner (2) that are missing from `after` as a
/// corner point at exactly the same coordinates.
vtkIdType MissingCorners(vtkPolyData* before, vtkPolyData* after);

/// Two-sided Hausdorff distance between the triangle surfaces, sampled at every point,
/// every triangle centre and edge midpoint of each mesh (at most `maxSamples` triangles
/// per side, evenly spread), against the other mesh's triangles.
double SampledHausdorff(vtkPolyData* a, vtkPolyData* b, vtkIdType maxSamples = 200000);

/// What a surface's decimations are compared with (computed once per surface).
struct DecimationReference
{
  explicit DecimationReference(vtkPolyData* input);
  vtkSmartPointer<vtkPolyData> Mesh;
  std::set<std::pair<long long, long long>> Pairs;
  std::map<long long, SurfaceTopology> Topology;
};

/// What `output`, a decimation of the reference's surface, breaks of what decimation
/// keeps: the contract (no intersections only when `intersections` asks for it), the
/// material pairs, each material's components and Euler characteristic, the corners.
/// Empty when it keeps everything.
std::string DecimationProblems(
  const DecimationReference& reference, vtkPolyData* output, bool intersections = true);
}

#endif
