/**
 * @class   vtkMultiMaterialSmooth
 * @brief   smooths a multi-material surface so that it stays one shared surface
 *
 * vtkMultiMaterialSmooth moves the points of a vtkMultiMaterialMarchingCubes output
 * (triangles, or the segments of a 2D image) and never changes its cells, so every
 * material stays closed and every interface stays shared. Nodes are classified as in
 * Wu and Sullivan's M3C: corner nodes (where junction curves meet) never move, edge
 * nodes (on a junction curve of three or more materials) move only from their two
 * neighbours along the curve, simple nodes smooth over all their neighbours. Nodes on
 * the image border patches (field data "BorderPlanes" of the extractor) stay on their
 * plane.
 *
 * Methods:
 * - WINDOWED_SINC (default): Taubin's windowed sinc low-pass filter, the method of
 *   vtkWindowedSincPolyDataFilter, applied to the constrained averaging operator: a
 *   Chebyshev polynomial of degree NumberOfIterations with a Nuttall window and the
 *   cut-off PassBand. It removes the stair steps without the shrinking of Laplacian
 *   smoothing.
 * - LAPLACIAN: the paper's x <- x + lambda (mean - x), NumberOfIterations passes with
 *   lambda = RelaxationFactor.
 *
 * Guards: with ConstrainMotion on (default) no point ends farther than
 * ConstraintDistance from where the extractor put it (by default half the smallest
 * voxel spacing, read from the input's field data "VoxelSpacing"). A move that would
 * flip a cell against its original orientation is refused for that point. A closed
 * region (a connected piece of one material's boundary) that kept less than half of its
 * enclosed volume (2D: area) goes back to its input position, so small islands of a
 * label stay. With PreventIntersections on (default) points of cells that cross other
 * cells after smoothing go back to their input positions until no cell crosses another.
 *
 * Output: the input's cells, cell data, field data and point data, with new points of
 * the input's precision; point data "NodeType" is passed on (computed when missing).
 * The work is threaded with vtkSMPTools and the output is identical for any number of
 * threads.
 *
 * Pieces: asked for one piece of several (pvbatch or pvserver over MPI ranks, or a
 * streamed pipeline), the filter asks its input for GetGhostLevelsNeeded() more ghost
 * levels than requested of it. vtkMultiMaterialMarchingCubes meshes its block grown by
 * that many voxels and marks the cells of the neighbours' cubes as ghost cells; the
 * filter smooths them too, so every point of the piece's own cells moves as in the run
 * on the whole surface, then drops the ghost cells and the points only they used.
 * Appending the pieces and merging coincident points gives the smoothing of the whole
 * surface (Documentation/Pieces.md).
 */

#ifndef vtkMultiMaterialSmooth_h
#define vtkMultiMaterialSmooth_h

#include "vtkFiltersMultiMaterialModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class VTKFILTERSMULTIMATERIAL_EXPORT vtkMultiMaterialSmooth : public vtkPolyDataAlgorithm
{
public:
  static vtkMultiMaterialSmooth* New();
  vtkTypeMacro(vtkMultiMaterialSmooth, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum
  {
    LAPLACIAN = 0,
    WINDOWED_SINC = 1
  };

  ///@{
  /**
   * WINDOWED_SINC (default) or LAPLACIAN, see the class description.
   */
  vtkSetClampMacro(SmoothingMethod, int, LAPLACIAN, WINDOWED_SINC);
  vtkGetMacro(SmoothingMethod, int);
  void SetSmoothingMethodToLaplacian() { this->SetSmoothingMethod(LAPLACIAN); }
  void SetSmoothingMethodToWindowedSinc() { this->SetSmoothingMethod(WINDOWED_SINC); }
  ///@}

  ///@{
  /**
   * Laplacian passes, or the degree of the windowed sinc filter (default 40). Either way
   * every point averages its neighbours that many times, as in as many iterations of
   * vtkWindowedSincPolyDataFilter. 0 passes the input through. Negative values are an
   * error.
   */
  vtkSetMacro(NumberOfIterations, int);
  vtkGetMacro(NumberOfIterations, int);
  ///@}

  ///@{
  /**
   * LAPLACIAN: lambda, the fraction of the way to its neighbours' mean a point moves in
   * a pass (default 0.5, the paper's). Must lie in (0, 1].
   */
  vtkSetMacro(RelaxationFactor, double);
  vtkGetMacro(RelaxationFactor, double);
  ///@}

  ///@{
  /**
   * WINDOWED_SINC: the pass-band frequency k_PB (default 0.15), on the spectrum [0, 2]
   * of the Laplacian I - W: lower values smooth more but need a higher degree to resolve
   * the cut-off (with too few iterations the truncated filter shrinks the surface: at
   * 0.15, 40 keep brain-atlas volumes within 0.25% in the median). Must lie in (0, 2).
   */
  vtkSetMacro(PassBand, double);
  vtkGetMacro(PassBand, double);
  ///@}

  ///@{
  /**
   * Bound how far a point may move from its input position (default on).
   */
  vtkSetMacro(ConstrainMotion, bool);
  vtkGetMacro(ConstrainMotion, bool);
  vtkBooleanMacro(ConstrainMotion, bool);
  ///@}

  ///@{
  /**
   * The bound of ConstrainMotion in world units. 0 (default): half the smallest voxel
   * spacing of the input's field data "VoxelSpacing"; without it the filter reports an
   * error. Negative values are an error.
   */
  vtkSetMacro(ConstraintDistance, double);
  vtkGetMacro(ConstraintDistance, double);
  ///@}

  ///@{
  /**
   * Undo the moves that make cells cross other cells (default on). Off saves a search
   * over the whole surface but gives up the guarantee of no intersections.
   */
  vtkSetMacro(PreventIntersections, bool);
  vtkGetMacro(PreventIntersections, bool);
  vtkBooleanMacro(PreventIntersections, bool);
  ///@}

  /**
   * After a run: point moves refused because a cell would have flipped, summed over the
   * passes, and points put back to their input position to keep a region or to undo
   * crossings.
   */
  vtkGetMacro(NumberOfFoldsPrevented, vtkIdType);
  vtkGetMacro(NumberOfPointsRestored, vtkIdType);

  /**
   * After a run: its wall time in seconds, by part: the set-up (cells around points,
   * node classes, stencils), the smoothing passes (with the displacement bound and the
   * fold guard), the region guard and the crossing guard (0 when off). The benchmark
   * prints them.
   */
  vtkGetVector4Macro(PartTimes, double);

  /**
   * The ghost levels (voxels) a piece needs around it so that its own points move as in
   * the whole surface: a pass moves a point from neighbours at most one cube away, so
   * NumberOfIterations levels for the passes, and GuardGhostLevels more for the guards,
   * which judge final positions a few cells around a point.
   */
  int GetGhostLevelsNeeded() const { return this->NumberOfIterations + GuardGhostLevels; }
  static constexpr int GuardGhostLevels = 8;

protected:
  vtkMultiMaterialSmooth() = default;
  ~vtkMultiMaterialSmooth() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int SmoothingMethod = WINDOWED_SINC;
  int NumberOfIterations = 40;
  double RelaxationFactor = 0.5;
  double PassBand = 0.15;
  bool ConstrainMotion = true;
  double ConstraintDistance = 0.0;
  bool PreventIntersections = true;
  vtkIdType NumberOfFoldsPrevented = 0;
  vtkIdType NumberOfPointsRestored = 0;
  double PartTimes[4] = { 0, 0, 0, 0 };

private:
  vtkMultiMaterialSmooth(const vtkMultiMaterialSmooth&) = delete;
  void operator=(const vtkMultiMaterialSmooth&) = delete;
};

#endif
