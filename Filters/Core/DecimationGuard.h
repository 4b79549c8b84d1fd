// The decimation's intersection guard (Decimation.h): the triangles' boxes in a uniform
// grid (BoxGrid.h), through which a step's new triangles are checked against the
// triangles near them (TriangleContact.h), and the steps of a round against each other.
// Plain C++ (vtkSMPTools for threads).
#ifndef m3c_DecimationGuard_h
#define m3c_DecimationGuard_h

#include "BoxGrid.h"
#include "DecimationMesh.h"
#include "DecimationSteps.h"
#include "LargeArrays.h"

#include <cstddef>
#include <vector>

namespace m3c
{
namespace decimation
{
// Off (without PreventCrossings), it keeps no boxes and no grid: Start, UpdateBox and
// RefillGrid do nothing, and the decimator asks it no check.
class DecimationGuard
{
public:
  DecimationGuard(const DecimationMesh& mesh, bool on)
    : Mesh(mesh)
    , On(on)
  {
  }

  // The contact tolerance, the triangles' boxes and the grid's cells, before the rounds.
  void Start();

  // Keeps Boxes[t] the bounding box of t's current corners, or a left-out one when t is
  // dead. Only the intersection checks read the boxes: without them there are none.
  void UpdateBox(Id t);

  // The live triangles in the grid by their boxes now (reshaped when half are gone).
  void RefillGrid(std::size_t liveTriangles);

  // True when no new triangle touches another new one or a current triangle near it
  // (other than those the step replaces). The triangles near the step are gathered once,
  // with their corners and facets, for all the new ones.
  bool StaysApart(Id u, const Option& option, Scratch& s) const;

  // The round's valid steps in the round grid, by the region of their new triangles.
  void PlaceSteps(const std::vector<Outcome>& outcomes);

  // Steps of a round are checked against the mesh before the round: a new triangle of a
  // valid step may still touch a new triangle of an earlier one (their points differ).
  // Needs PlaceSteps first.
  bool MeetsEarlierStep(std::size_t step, const std::vector<Outcome>& outcomes, Scratch& s) const;

private:
  void ShapeGrid(std::size_t liveTriangles);

  const DecimationMesh& Mesh;
  const bool On;
  LargeArray<FloatBox> Boxes;        // see UpdateBox
  BoxGrid Grid;                      // the live triangles, filled each round
  BoxGrid RoundGrid;                 // the valid steps of the round, by their new triangles' region
  std::vector<FloatBox> StepRegions; // of the steps' new triangles
  std::size_t GridTriangles = 0;     // live triangles when the grids were shaped
  double GridBounds[6] = {};         // the points' bounds then
  double GridCellSize = 1;           // and the cell size
  double Tolerance = 0;
};
}
}

#endif
