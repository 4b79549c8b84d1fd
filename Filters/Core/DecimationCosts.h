// The decimation's costs (Decimation.h): which neighbours a node may move onto, the
// options of removing it and their priority (quadric error or, for vertex removal,
// distance to its plane or curve), and the distance bound of the triangles a step makes.
// Plain C++ (vtkSMPTools for threads).
#ifndef m3c_DecimationCosts_h
#define m3c_DecimationCosts_h

#include "Decimation.h"
#include "DecimationMesh.h"
#include "DecimationSteps.h"
#include "LargeArrays.h"
#include "Quadric.h"

namespace m3c
{
namespace decimation
{
class DecimationCosts
{
public:
  DecimationCosts(const DecimationMesh& mesh, const DecimationSettings& settings)
    : Mesh(mesh)
    , Settings(settings)
  {
  }

  // Room for the nodes' best options, and every triangle's distance bound 0.
  void Start();

  // With the quadric method, each point's quadric: the planes of the triangles around it,
  // weighted by their areas.
  void MeasureQuadrics();

  // The ways to remove u, best first (ties by target id).
  void OptionsOf(Id u, Scratch& s) const;

  // Priority of removing u (smaller first), infinity when u cannot go. For the quadric
  // method, notes u's best option: it stays the best until u is touched and costed again.
  double NodeCost(Id u, Scratch& s);

  // The option NodeCost noted.
  const Option& BestOf(Id u) const { return this->Best[u]; }

  // Accumulated distance bound of the new triangles: the old bound of the patch plus the
  // distance between the old and new patches, sampled both ways at the moved nodes and at
  // points a sixth of an edge apart on their triangles.
  double PatchError(Id u, const Option& option, const Scratch& s) const;

  // An applied step: a merge's quadrics summed at the node kept, the step's bound on its
  // new triangles. Steps of a round with disjoint neighbourhoods may go in parallel.
  void Apply(const Outcome& outcome);

private:
  void AllowedTargets(Id u, Scratch& s) const;
  V3 Rounded(V3 p) const;

  const DecimationMesh& Mesh;
  const DecimationSettings& Settings;
  LargeArray<Option> Best; // see NodeCost
  LargeArray<float> TriError;
  LargeArray<Quadric> Quadrics;
};
}
}

#endif
