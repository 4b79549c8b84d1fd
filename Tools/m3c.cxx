// m3c: mesh a label image with vtkMultiMaterialMarchingCubes from the command line.
//
// Reads a segmented image, extracts the shared multi-material surface, writes it, and
// reports per-material figures. Failures end with one "m3c: error: ..." line on stderr and
// never leave a partial output file: everything is written to a temporary file next to
// the target and renamed over it only when complete. The parts, one job each:
// CommandLine (options), Input (reading), MemoryPlan (--memory-limit), Meshing (the
// filters), Analysis (figures), SurfaceWriters, PlainFormats, SplitOutput, GltfOutput,
// VolumeMeshInputs, StatsJson, Screenshot (outputs), Summary, FileOutput (atomic files),
// VtkMessages (VTK's errors), Messages (failing).

#include "Analysis.h"
#include "CommandLine.h"
#include "FileOutput.h"
#include "GltfOutput.h"
#include "Input.h"
#include "KeepFreedMemory.h"
#include "LabelTableFiles.h"
#include "MemoryPlan.h"
#include "Meshing.h"
#include "Messages.h"
#include "ProgressBar.h"
#include "Screenshot.h"
#include "SplitOutput.h"
#include "StatsJson.h"
#include "Summary.h"
#include "SurfaceWriters.h"
#include "VolumeMeshInputs.h"
#include "VtkMessages.h"

#include "WallClock.h"

#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkSMPTools.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <new>
#include <thread>
#include <unistd.h>

namespace m3c::tool
{
namespace
{
using Clock = std::chrono::steady_clock;

// What a 2D image (line segments) cannot give, known before meshing.
void RefuseFlatImageOutputs(vtkImageData* image, const Options& options)
{
  if (FlatAxisOf(image) < 0)
  {
    return;
  }
  if (!options.Output.empty() &&
    (options.Writer == OutputFormat::PLY || options.Writer == OutputFormat::STL))
  {
    Fail("cannot write " + Quoted(options.Output) +
      ": a 2D image gives line segments, which .ply and .stl cannot hold; use .vtp, .vtk or .obj");
  }
  if (!options.SplitDirectory.empty() &&
    (options.SplitFormat == OutputFormat::PLY || options.SplitFormat == OutputFormat::STL))
  {
    Fail("cannot write --split files as ." + ExtensionOf(options.SplitFormat).substr(1) +
      ": a 2D image gives line segments; use --split-format vtp, vtk or obj");
  }
  if (!options.VolumeMeshExports.empty())
  {
    Fail(options.VolumeMeshExports.front().Option +
      ": a 2D image gives line segments, not the closed surfaces a volume mesh needs");
  }
}

// A table given is checked before the image is read, to fail fast; one found beside the
// input only after, as the image may bring its own names, which win (then it is not read).
void CheckLabelTable(const Options& options, bool found)
{
  m3c::LabelTable table;
  std::string error;
  if (!options.LabelTable.empty() && options.LabelTableFound == found &&
    !m3c::ReadLabelTable(options.LabelTable, table, error))
  {
    Fail(error +
      (options.LabelTableFound ? " (found beside the input; --no-label-table ignores it)" : ""));
  }
}

// The table a segmentation carries wins over one found beside it; one given wins over both.
void UseLabelTableOfInput(vtkImageData* image, Options& options)
{
  if (!image->GetFieldData()->GetAbstractArray("LabelValues") ||
    (!options.LabelTable.empty() && !options.LabelTableFound))
  {
    return;
  }
  options.LabelTable.clear();
  options.LabelTableFound = false;
  options.LabelTableInInput = true;
}

// --memory-limit: the fewest blocks whose estimated peak fits, or a clear refusal.
void ChoosePieces(vtkImageData* image, Options& options)
{
  const double limit = options.MemoryLimit * 1024.0 * 1024.0;
  const MemoryPlan plan = PlanPieces(image, options, limit);
  if (plan.Pieces == 0)
  {
    Fail("--memory-limit " + std::to_string(std::lround(options.MemoryLimit)) +
      " MiB: a surface of about " + std::to_string(std::lround(plan.Triangles / 1e6)) +
      " M triangles needs about " + std::to_string(std::lround(plan.PeakBytes / 1048576.0)) +
      " MiB even in " + std::to_string(MostPlannedPieces) + " blocks; raise the limit");
  }
  options.Pieces = plan.Pieces;
  options.EstimatedPeakMiB = plan.PeakBytes / 1048576.0;
}

// Every file a run writes, reserved before meshing so that an unwritable destination
// fails fast.
struct Outputs
{
  explicit Outputs(const Options& options)
  {
    if (!options.Output.empty())
    {
      this->Surface = std::make_unique<AtomicOutput>(options.Output, "output");
    }
    if (!options.StatsPath.empty())
    {
      this->Stats = std::make_unique<AtomicOutput>(options.StatsPath, "stats");
    }
    for (const VolumeMeshExport& volumeExport : options.VolumeMeshExports)
    {
      this->VolumeMeshes.push_back(std::make_unique<AtomicOutput>(volumeExport.Path, "export"));
    }
    if (!options.ScreenshotPath.empty())
    {
      this->Screenshot = std::make_unique<AtomicOutput>(options.ScreenshotPath, "screenshot");
    }
    if (!options.GltfPath.empty())
    {
      this->Gltf = std::make_unique<AtomicOutput>(options.GltfPath, "gltf");
    }
    if (!options.SplitDirectory.empty())
    {
      PrepareSplitDirectory(options.SplitDirectory);
    }
  }

  std::vector<std::string> VolumeMeshPaths() const
  {
    std::vector<std::string> paths;
    for (const auto& output : this->VolumeMeshes)
    {
      paths.push_back(output->TemporaryPath());
    }
    return paths;
  }

  void CommitAll()
  {
    if (this->Surface)
    {
      this->Surface->Commit();
    }
    if (this->Stats)
    {
      this->Stats->Commit();
    }
    for (const auto& output : this->VolumeMeshes)
    {
      output->Commit();
    }
    if (this->Screenshot)
    {
      this->Screenshot->Commit();
    }
    if (this->Gltf)
    {
      this->Gltf->Commit();
    }
  }

  std::unique_ptr<AtomicOutput> Surface;
  std::unique_ptr<AtomicOutput> Stats;
  std::vector<std::unique_ptr<AtomicOutput>> VolumeMeshes;
  std::unique_ptr<AtomicOutput> Screenshot;
  std::unique_ptr<AtomicOutput> Gltf;
};

int Run(int argc, char* argv[])
{
  Options options;
  if (!ParseCommandLine(argc, argv, options))
  {
    return 0;
  }
  // TBB cannot run more threads than cores and prints a warning when asked to.
  const int cores = static_cast<int>(std::thread::hardware_concurrency());
  vtkSMPTools::Initialize(cores > 0 ? std::min(options.Threads, cores) : options.Threads);
  if (!options.Quiet && isatty(STDERR_FILENO))
  {
    TheProgressBar().Enable();
  }

  CheckLabelTable(options, false);
  Timings timings;
  auto start = Clock::now();
  const vtkSmartPointer<vtkImageData> image =
    ReadImage(options.Input, options.Layer, options.Quiet);
  UseLabelTableOfInput(image, options);
  CheckLabelTable(options, true);
  timings.Read = m3c::SecondsSince(start);
  if (options.MemoryLimit > 0.0)
  {
    ChoosePieces(image, options);
  }
  RefuseFlatImageOutputs(image, options);
  Outputs outputs(options);

  start = Clock::now();
  const MeshResult mesh = Mesh(image, options);
  timings.Mesh = m3c::SecondsSince(start);

  Analysis analysis;
  if (!options.Quiet || outputs.Stats)
  {
    analysis = Analyse(image, mesh, options, static_cast<bool>(outputs.Stats));
    timings.Check = analysis.Seconds;
  }

  start = Clock::now();
  if (outputs.Surface)
  {
    WriteSurface(mesh.Surface, mesh.CellSize,
      { options.Output, outputs.Surface->TemporaryPath(), options.Writer, nullptr });
  }
  const bool split = !options.SplitDirectory.empty();
  const MaterialBlocks materials =
    split || outputs.Gltf ? ExtractMaterials(mesh) : MaterialBlocks();
  const std::size_t splitFiles = split ? WriteSplitSurfaces(materials, mesh.CellSize, options) : 0;
  const std::size_t gltfMeshes =
    outputs.Gltf ? WriteGltf(materials, options, outputs.Gltf->TemporaryPath()) : 0;
  timings.Write = m3c::SecondsSince(start);
  if (outputs.Stats)
  {
    WriteStats(outputs.Stats->TemporaryPath(), image, mesh, analysis, options, timings);
  }
  m3c::PiecewiseLinearComplex complex;
  start = Clock::now();
  if (!outputs.VolumeMeshes.empty())
  {
    complex = WriteVolumeMeshInputs(mesh, options, outputs.VolumeMeshPaths());
  }
  const double exportSeconds = m3c::SecondsSince(start);
  if (outputs.Screenshot)
  {
    try
    {
      m3c::SaveScreenshot(mesh.Surface, options.Screenshot, outputs.Screenshot->TemporaryPath());
    }
    catch (const std::runtime_error& error)
    {
      Fail("cannot render the screenshot " + Quoted(options.ScreenshotPath) + ": " + error.what());
    }
  }
  outputs.CommitAll();

  if (!options.Quiet)
  {
    PrintSummary(image, mesh, analysis, options, timings);
    if (!options.SplitDirectory.empty())
    {
      std::printf("  split      %zu files in %s\n", splitFiles, options.SplitDirectory.c_str());
    }
    if (outputs.Gltf)
    {
      std::printf("  gltf       %zu meshes in %s\n", gltfMeshes, options.GltfPath.c_str());
    }
    if (!outputs.VolumeMeshes.empty())
    {
      std::printf("  export     %zu material regions, %zu holes, %zu interfaces (%.2f s)\n",
        complex.regions.size(), complex.holes.size(), complex.interfaces.size(), exportSeconds);
    }
  }
  return 0;
}
}
}

int main(int argc, char* argv[])
{
  using namespace m3c::tool;
  // One job per process: freed arrays are better kept than faulted in again.
  m3c::KeepFreedMemory();
  CaptureVtkOutput();
  RemoveTemporariesOnSignals();

  int exitCode = 0;
  try
  {
    exitCode = Run(argc, argv);
  }
  catch (const ToolError& error)
  {
    TheProgressBar().Abandon();
    std::fprintf(stderr, "m3c: error: %s\n", error.what());
    exitCode = error.ExitCode;
  }
  catch (const std::bad_alloc&)
  {
    std::fprintf(stderr, "m3c: error: out of memory\n");
    exitCode = ExitFailure;
  }
  catch (const std::exception& error)
  {
    std::fprintf(stderr, "m3c: error: %s\n", error.what());
    exitCode = ExitFailure;
  }
  ReleaseVtkOutput();
  return exitCode;
}
