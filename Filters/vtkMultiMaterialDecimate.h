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
 * Pieces and streaming (Documentation/Pieces.md): asked for one piece of several, or with
 * NumberOfStreamDivisions above 1, the filter decimates its input piece by piece (phase 1):
 * each piece inside the block the extractor meshed it from, shrunk by how far smoothing
 * may have moved points across it ("PieceBlock" and "PieceReach" field data), with every
 * point outside that shrunk block locked, so that no two pieces' triangles can meet and
 * seams stay identical; with half of MaximumError; the band along the seams stays at full
 * resolution and the rest goes to the target. Then (phase 2) it joins the decimated
 * pieces, merging their seams, on one owner and decimates the bands (two rings of points
 * around them free, the rest locked), towards TargetReduction of the triangles there were
 * before phase 1, with the other half of MaximumError: the stream divisions of one piece
 * in this process, and
 * over MPI (the global vtkMultiProcessController has as many processes as there are
 * pieces, one piece per rank) every rank's on the first rank, which outputs the whole
 * surface while the others output nothing. A piece asked for by a pipeline that streams
 * this filter's output itself keeps its seams locked (phase 1 only). A piece without
 * the field data (not made by the extractor, or smoothed with ConstrainMotion off) is not
 * touched in phase 1 and decimated in phase 2 only. Phase 2 guards the volume of regions
 * against the joined pieces, not against the input.
 */

#ifndef vtkMultiMaterialDecimate_h
#define vtkMultiMaterialDecimate_h

#include "vtkFiltersMultiMaterialModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"
#include "vtkSmartPointer.h" // For Divisions

#include <vector> // For Divisions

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

  ///@{
  /**
   * Number of pieces each requested piece is read and decimated in, one after another
   * (default 1): the input pipeline (extractor and smoother) then holds one division's
   * surface at a time, so peak memory follows the division, not the image. The divisions
   * are released and joined into one surface at the end (see the class description).
   */
  vtkSetClampMacro(NumberOfStreamDivisions, int, 1, VTK_INT_MAX);
  vtkGetMacro(NumberOfStreamDivisions, int);
  ///@}

protected:
  vtkMultiMaterialDecimate();
  ~vtkMultiMaterialDecimate() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  struct Run;
  // Decimates `input` into `output` as `run` says; false after an error (reported).
  bool Decimate(vtkPolyData* input, vtkPolyData* output, const Run& run, double progressFrom,
    double progressShare);

  int DecimationMethod = EDGE_COLLAPSE;
  double TargetReduction = 0.9;
  double MaximumError = VTK_DOUBLE_MAX;
  bool PreventIntersections = true;
  double AchievedReduction = 0.0;
  int NumberOfRounds = 0;
  double PartTimes[7] = { 0, 0, 0, 0, 0, 0, 0 };
  int NumberOfStreamDivisions = 1;

  // Phase 1's state across the executions of one request.
  int CurrentDivision = 0;
  std::vector<vtkSmartPointer<vtkPolyData>> Divisions;
  bool DivisionsFailed = false;
  vtkIdType InputTriangles = 0;

private:
  vtkMultiMaterialDecimate(const vtkMultiMaterialDecimate&) = delete;
  void operator=(const vtkMultiMaterialDecimate&) = delete;
};

#endif
