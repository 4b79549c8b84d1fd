// Junction-aware smoothing of a multi-material surface (Documentation/Method.md,
// "Smoothing"), no VTK pipeline.
//
// Points move, cells never change. Both methods are built on one averaging operator W:
// a free point goes to the mean of its stencil (a simple node's neighbours, an edge
// node's two neighbours along its junction curve); corner nodes stay; a point on a fixed
// plane (an image border patch) moves only along it, one on two planes along their line,
// one on three stays.
// - Laplacian (the paper's): passes x <- x + lambda (W x - x); after each, a point whose
//   move would flip a cell against its original orientation (or collapse it) keeps its
//   previous position.
// - Windowed sinc (default): Taubin's low-pass filter, a windowed Chebyshev polynomial in
//   W, which removes stair steps without shrinking; at the end a point whose position
//   would flip a cell goes back to its start.
// No point ends farther than MaximumDisplacement from its start. Finally, points of cells
// that cross or touch other cells go back to their start positions, until no crossing
// remains. Every step reads the previous one only (Jacobi updates), so the result is the
// same for any number of threads.
#ifndef m3c_SurfaceSmoothing_h
#define m3c_SurfaceSmoothing_h

#include <array>
#include <cstddef>
#include <functional>
#include <limits>
#include <vector>

namespace m3c
{
enum class SmoothingMethod
{
  Laplacian,   // x += lambda * (mean - x), every pass
  WindowedSinc // Taubin's windowed sinc low-pass filter of the given degree
};

struct SmoothingSettings
{
  SmoothingMethod Method = SmoothingMethod::WindowedSinc;
  /// Laplacian passes, or the degree of the windowed sinc filter: either way the number
  /// of times every point averages its stencil.
  int Iterations = 40;
  /// Laplacian: lambda, in (0, 1].
  double Relaxation = 0.5;
  /// Windowed sinc: the pass-band frequency k_PB in (0, 2) on the spectrum of I - W.
  double PassBand = 0.15;
  /// How far a point may end from its start.
  double MaximumDisplacement = std::numeric_limits<double>::infinity();
  /// Planes (unit normal, offset: n.x = offset) whose points stay on them.
  std::vector<std::array<double, 4>> FixedPlanes;
  /// A point lies on a plane when within this distance of it.
  double PlaneTolerance = 0;
  /// The caller stores the result as float: positions are rounded to float after every
  /// pass, so the guards judge the coordinates that will be kept.
  bool RoundToFloat = false;
  /// Undo moves that make cells cross (a search over the whole surface at the end).
  bool PreventCrossings = true;
  /// Called on the calling thread with the fraction of work done.
  std::function<void(double)> Progress;
  /// Polled on the calling thread between passes; true stops the smoothing.
  std::function<bool()> AbortRequested;
};

struct SmoothingReport
{
  bool Aborted = false;
  std::size_t FoldsPrevented = 0; // point moves refused because a cell would flip
  std::size_t PointsRestored = 0; // points put back to their start to undo crossings
  // Wall time of each part of the run, in seconds: where the time goes.
  double SetUpSeconds = 0;         // cells around points, node classes, stencils
  double PassesSeconds = 0;        // the passes, the displacement bound, the fold guard
  double RegionGuardSeconds = 0;   // regions that lost half their volume go back
  double CrossingGuardSeconds = 0; // the crossing search and its undoing
};

/// points: 3 coordinates per point, smoothed in place. cellPoints: cellSize (2 or 3) ids
/// per cell; pairs: 2 materials per cell (the same order for the same two materials), from
/// which the node classes follow (NodeClassification.h). The input is assumed free of
/// flipped or crossing cells: the guards keep what holds at the start.
SmoothingReport SmoothSurface(double* points, std::size_t numberOfPoints,
  const long long* cellPoints, int cellSize, std::size_t numberOfCells, const long long* pairs,
  const SmoothingSettings& settings);
}

#endif
