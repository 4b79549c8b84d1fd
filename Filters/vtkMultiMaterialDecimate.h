/**
 * @class   vtkMultiMaterialDecimate
 * @brief   reduce a multi-material surface while keeping every material closed and every
 *          junction curve and corner in place
 *
 * vtkMultiMaterialDecimate simplifies the output of vtkMultiMaterialMarchingCubes (or of
 * vtkMultiMaterialSmooth): triangles with cell data "BoundaryLabels". It removes nodes one
 * at a time under the rules of Wu and Sullivan's M3C decimation:
 * - corner nodes (where junction curves meet) never move;
 * - a node on a junction curve moves only along its curve, so each curve keeps its ends
 *   and each interface its border;
 * - a node moves onto a neighbour only when no new pair of materials becomes adjacent;
 * - the link condition is kept for every material's surface and every interface sheet,
 *   so each material keeps its number of components and its Euler characteristic and no
 *   interface vanishes;
 * - no new triangle flips, is a sliver, duplicates another or, with PreventIntersections
 *   on (default), touches any other triangle except along shared edges and points.
 *
 * Two methods (DecimationMethod):
 * - EDGE_COLLAPSE (default): quadric error metric (Garland-Heckbert). Two simple nodes
 *   merge at the point of least quadric error, two nodes of one junction curve at the best
 *   point of their edge; otherwise the node moves onto its neighbour.
 * - VERTEX_REMOVAL: the paper's criterion (Schroeder-Zarge-Lorensen): a simple node's
 *   distance to the area-weighted average plane of its triangles, an edge node's distance
 *   to the segment joining its two junction neighbours. The hole is re-triangulated as a
 *   fan from the neighbour that gives the best minimum triangle quality (for an edge node
 *   one of its junction neighbours, so each material-pair group is re-triangulated
 *   separately). Points never move.
 *
 * Decimation stops when TargetReduction of the triangles are removed, when no node can go
 * without exceeding MaximumError, or when no allowed step remains, whichever comes first.
 * GetAchievedReduction() reports the outcome.
 *
 * Output (Documentation/Conventions.md): shared points of the input type; triangles only;
 * cell data and point data of the kept cells and points carried over (BoundaryLabels
 * included); "NodeType" recomputed; field data passed. Input of line segments (2D, M3S) is
 * passed through unchanged with AchievedReduction 0.
 *
 * The work is threaded with vtkSMPTools (costs and checks); the output is identical for
 * any number of threads.
 *
 * Errors (vtkErrorMacro, empty output): no "BoundaryLabels" with 2 components per cell,
 * vertices, strips, polygons other than triangles, or lines mixed with triangles,
 * non-finite points.
 *
 * Pieces: the filter does not yet decimate a piece of a distributed surface on its own
 * (the seams would crack). Asked for one piece of several, it asks its input for the
 * whole surface on the first piece, decimates it there and gives the other pieces an
 * empty output, so the gathered result is the serial one (Documentation/Pieces.md).
 */

#ifndef vtkMultiMaterialDecimate_h
#define vtkMultiMaterialDecimate_h

#include "vtkFiltersMultiMaterialModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class VTKFILTERSMULTIMATERIAL_EXPORT vtkMultiMaterialDecimate : public vtkPolyDataAlgorithm
{
public:
  static vtkMultiMaterialDecimate* New();
  vtkTypeMacro(vtkMultiMaterialDecimate, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum
  {
    VERTEX_REMOVAL = 0,
    EDGE_COLLAPSE = 1
  };

  ///@{
  /**
   * EDGE_COLLAPSE (default, quadric error) or VERTEX_REMOVAL (M3C's distance criteria,
   * points never move).
   */
  vtkSetClampMacro(DecimationMethod, int, VERTEX_REMOVAL, EDGE_COLLAPSE);
  vtkGetMacro(DecimationMethod, int);
  void SetDecimationMethodToVertexRemoval() { this->SetDecimationMethod(VERTEX_REMOVAL); }
  void SetDecimationMethodToEdgeCollapse() { this->SetDecimationMethod(EDGE_COLLAPSE); }
  ///@}

  ///@{
  /**
   * Fraction of the triangles to remove, clamped to [0, 1] (default 0.9). 0 leaves the
   * mesh as it is (NodeType is still recomputed).
   */
  vtkSetClampMacro(TargetReduction, double, 0.0, 1.0);
  vtkGetMacro(TargetReduction, double);
  ///@}

  ///@{
  /**
   * Bound on the distance between input and output surfaces, in world units (default
   * VTK_DOUBLE_MAX: no bound). Each triangle carries an accumulated estimate of its
   * distance to the input; a step that would take it above the bound is refused. Negative
   * values are clamped to 0 (no step allowed).
   */
  vtkSetClampMacro(MaximumError, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MaximumError, double);
  ///@}

  ///@{
  /**
   * Refuse the steps whose new triangles would touch other triangles (default on). Off
   * saves the grid of the triangles and the searches in it, close to half the time on a
   * large atlas, but gives up the guarantee of no intersections; every other rule stays.
   */
  vtkSetMacro(PreventIntersections, bool);
  vtkGetMacro(PreventIntersections, bool);
  vtkBooleanMacro(PreventIntersections, bool);
  ///@}

  /**
   * Fraction of the triangles removed by the last execution (0 before any).
   */
  vtkGetMacro(AchievedReduction, double);

  /**
   * After a run: its number of rounds, and its wall time in seconds by part: the set-up,
   * the grid of the triangles, the costing of changed nodes, the choice of each round's
   * steps, the checks of the steps against the mesh, their checks against each other,
   * and their application (each summed over the rounds; the grid and the checks against
   * each other are 0 with PreventIntersections off). The benchmark prints them.
   */
  vtkGetMacro(NumberOfRounds, int);
  vtkGetVectorMacro(PartTimes, double, 7);

protected:
  vtkMultiMaterialDecimate();
  ~vtkMultiMaterialDecimate() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int DecimationMethod = EDGE_COLLAPSE;
  double TargetReduction = 0.9;
  double MaximumError = VTK_DOUBLE_MAX;
  bool PreventIntersections = true;
  double AchievedReduction = 0.0;
  int NumberOfRounds = 0;
  double PartTimes[7] = { 0, 0, 0, 0, 0, 0, 0 };

private:
  vtkMultiMaterialDecimate(const vtkMultiMaterialDecimate&) = delete;
  void operator=(const vtkMultiMaterialDecimate&) = delete;
};

#endif
