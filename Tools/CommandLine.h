// m3c's command line: the options of a run, their defaults (the filters' own) and the
// parser (CLI11).
#ifndef m3c_tool_CommandLine_h
#define m3c_tool_CommandLine_h

#include "Screenshot.h"

#include <string>
#include <vector>

namespace m3c::tool
{
enum class OutputFormat
{
  XMLPolyData,
  LegacyVTK,
  PLY,
  STL,
  OBJ
};

enum class VolumeMeshFormat
{
  TetGen,
  Medit,
  Gmsh
};

struct VolumeMeshExport
{
  std::string Option; // the option that asked for it, for messages
  std::string Path;
  VolumeMeshFormat Format;
};

struct Options
{
  std::string Input;
  int Layer = -1;     // the component of INPUT read; -1 for all
  std::string Output; // empty: no file of the whole surface (other outputs only)
  OutputFormat Writer = OutputFormat::XMLPolyData;
  std::string StatsPath;
  std::string ScreenshotPath;
  m3c::ScreenshotOptions Screenshot;
  std::vector<VolumeMeshExport> VolumeMeshExports;
  /// --split: one file per material in this directory ("" for none), in SplitFormat. STL
  /// by default: binary STL is what 3D printing and CAD take, and for an axis-aligned
  /// image (single-precision points) it keeps every coordinate exactly.
  std::string SplitDirectory;
  OutputFormat SplitFormat = OutputFormat::STL;
  /// --gltf: every material's surface in one glTF 2.0 file, a named, coloured mesh each.
  std::string GltfPath;
  int Threads = 0; // 0: all cores
  bool Quiet = false;
  bool CheckClosure = false;

  // vtkMultiMaterialMarchingCubes
  long long Background = 0;
  std::vector<long long> Priority;
  std::vector<long long> Labels;
  bool AllowFragmentedLabels = false;
  /// The label table: given with --label-table or found beside the input ("" for none).
  std::string LabelTable;
  bool LabelTableFound = false; // found beside the input, not given
  /// The input carries the table (a Slicer segmentation's segments); LabelTable is then "".
  bool LabelTableInInput = false;

  // vtkMultiMaterialSmooth; SmoothIterations 0 (the tool's default) leaves it out
  int SmoothIterations = 0;
  int SmoothMethod = 0;
  double Relaxation = 0.0;
  double PassBand = 0.0;
  bool ConstrainMotion = true;
  double ConstraintDistance = 0.0; // 0: half the smallest voxel spacing

  // vtkMultiMaterialDecimate; Decimate 0 (the tool's default) leaves it out
  double Decimate = 0.0;
  int DecimateMethod = 0;
  double MaxError = 0.0;

  /// --pieces: the image meshed, smoothed and decimated in this many blocks, one after
  /// another, joined into one surface (1: in one piece).
  int Pieces = 1;
  /// --memory-limit: MiB the run should stay under, Pieces chosen for it (0: no limit),
  /// and the peak estimated with those pieces.
  double MemoryLimit = 0.0;
  double EstimatedPeakMiB = 0.0;
};

/// The extension of a surface format, with its dot (".stl").
std::string ExtensionOf(OutputFormat format);

/// The options of a run without any given: the filters' defaults (read from freshly made
/// filters), except that smoothing and decimation are off.
Options DefaultOptions();

/// Fills `options` from the command line; a usage error throws ToolError (exit 2). False
/// when --help or --version was printed and nothing else is to be done.
bool ParseCommandLine(int argc, char* argv[], Options& options);
}

#endif
