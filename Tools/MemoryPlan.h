// --memory-limit: the number of blocks (--pieces) that keeps m3c's peak memory under a
// limit, from an estimate of the surface's size and the peak bytes per triangle measured
// for each stage of the pipeline (Documentation/Pieces.md, "Memory").
#ifndef m3c_tool_MemoryPlan_h
#define m3c_tool_MemoryPlan_h

#include "CommandLine.h"

class vtkImageData;

namespace m3c::tool
{
/// The most blocks a plan tries.
inline constexpr int MostPlannedPieces = 4096;

struct MemoryPlan
{
  int Pieces = 0;         // 0: no number of blocks fits the limit
  double Triangles = 0.0; // the estimated size of the whole surface
  double PeakBytes = 0.0; // the estimated peak with Pieces blocks (or with the most tried)
};

/// The fewest blocks whose estimated peak stays under `limitBytes` for `image` meshed as
/// `options` say (smoothing's ghost layers, decimation's target).
MemoryPlan PlanPieces(vtkImageData* image, const Options& options, double limitBytes);
}

#endif
