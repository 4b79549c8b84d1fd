// The decimation's region guard (Decimation.h): the volume each closed region (a
// connected piece of a material's surface, MaterialRegions.h) encloses, kept up to date
// step by step, so that no step lets a region collapse. Plain C++.
#ifndef m3c_DecimationRegions_h
#define m3c_DecimationRegions_h

#include "DecimationMesh.h"
#include "DecimationSteps.h"
#include "LargeArrays.h"

#include <array>
#include <utility>
#include <vector>

namespace m3c
{
struct CompressedLists;

namespace decimation
{
class DecimationRegions
{
public:
  explicit DecimationRegions(const DecimationMesh& mesh)
    : Mesh(mesh)
  {
  }

  // Regions: the connected pieces of each material's surface (MaterialRegions.h); a
  // triangle has one on each side, here in Keys order. `around`: the triangles around
  // each input point (CompressedLists.h).
  void NumberRegions(
    const long long* triangles, const long long* materials, const CompressedLists& around);

  // The regions' enclosed volumes. Only closed regions are guarded; the volume of an open
  // one means nothing.
  void MeasureRegions();

  // No closed region may shrink below a tenth of its volume in the input, so that no step
  // flattens a small cavity or piece to nothing (an octahedron that becomes a
  // tetrahedron keeps about a fifth).
  bool KeepsRegions(Id u, const Option& option, Scratch& s) const;

  // The regions keep a tenth of their input volume after these changes (see RegionChanges).
  bool KeepVolume(const std::vector<std::pair<Id, double>>& changes) const;

  // Adds the changes of an accepted step (see RegionChanges) to the regions' volumes.
  void Apply(const std::vector<std::pair<Id, double>>& changes);

private:
  double VolumeUnder(Id t, const V3 corners[3]) const;
  void RegionChanges(Id u, const Option& option, Scratch& s) const;

  const DecimationMesh& Mesh;
  LargeArray<std::array<Id, 2>> Regions;   // see NumberRegions
  std::vector<char> RegionOpen;            // has a border, see NumberRegions
  std::vector<double> RegionVolume;        // enclosed, as now
  std::vector<double> RegionInitialVolume; // as in the input; 0 for open regions
  V3 VolumeOrigin{ 0, 0, 0 };              // near the surface, for fewer cancellations
};
}
}

#endif
