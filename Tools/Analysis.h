// m3c's figures of a meshed image: per material its cells, area, enclosed volume, voxels
// and whether its surface is closed, for the summary and --stats.
#ifndef m3c_tool_Analysis_h
#define m3c_tool_Analysis_h

#include "CommandLine.h"
#include "Meshing.h"

#include "MeshMeasures.h"

#include <cstddef>
#include <map>
#include <vector>

class vtkDataArray;
class vtkImageData;

namespace m3c::tool
{
struct MaterialFigures
{
  m3c::MaterialMeasure Measure{}; // with --stats; else only the label
  std::size_t UnmatchedEdges = 0;
  std::size_t Voxels = 0; // with --stats
};

struct Analysis
{
  std::vector<MaterialFigures> Materials; // every non-background label of the surface
  std::size_t ClosedCount = 0;
  std::vector<long long> OpenLabels;
  std::vector<long long> MissingSelectedLabels; // given with --labels, without a surface
  double VoxelVolume = 0.0;                     // 2D: the area of a pixel
  /// True when the oriented edges were matched (--check-closure, or a surface the filters
  /// do not guarantee closed); false when every material is closed by construction.
  bool ClosureChecked = false;
  double Seconds = 0.0;
};

/// Wall time of m3c's phases.
struct Timings
{
  double Read = 0.0;
  double Mesh = 0.0;
  double Check = 0.0; // Analyse()
  double Write = 0.0;
};

/// Grid points per label.
std::map<long long, std::size_t> CountLabels(vtkDataArray* scalars);

/// The figures of `mesh`; `measure` adds areas, volumes and voxel counts (--stats).
Analysis Analyse(vtkImageData* image, const MeshResult& mesh, const Options& options, bool measure);
}

#endif
