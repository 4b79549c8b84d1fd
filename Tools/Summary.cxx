#include "Summary.h"

#include "Messages.h"

#include <vtkImageData.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>

#include <cstdio>
#include <string>

namespace m3c::tool
{
namespace
{
std::string WithThousands(long long value)
{
  std::string digits = std::to_string(value < 0 ? -value : value);
  for (int i = static_cast<int>(digits.size()) - 3; i > 0; i -= 3)
  {
    digits.insert(static_cast<std::size_t>(i), ",");
  }
  return (value < 0 ? "-" : "") + digits;
}
}

void PrintSummary(vtkImageData* image, const MeshResult& mesh, const Analysis& analysis,
  const Options& options, const Timings& timings)
{
  int dims[3];
  double spacing[3];
  image->GetDimensions(dims);
  image->GetSpacing(spacing);

  if (options.Output.empty())
  {
    std::printf("m3c: %s\n", options.Input.c_str());
  }
  else
  {
    std::printf("m3c: %s -> %s\n", options.Input.c_str(), options.Output.c_str());
  }
  std::printf("  input      %d x %d x %d grid points, spacing %g x %g x %g\n", dims[0], dims[1],
    dims[2], spacing[0], spacing[1], spacing[2]);
  std::printf(
    "  materials  %zu (background %lld)\n", analysis.Materials.size(), options.Background);
  if (!options.LabelTable.empty() || options.LabelTableInInput)
  {
    std::printf("  names      %s\n",
      Quoted(options.LabelTableInInput ? options.Input : options.LabelTable).c_str());
  }
  if (!analysis.MissingSelectedLabels.empty())
  {
    std::printf("  missing    selected labels without surface: %s\n",
      JoinLabels(analysis.MissingSelectedLabels).c_str());
  }
  std::printf("  points     %s\n", WithThousands(mesh.Surface->GetNumberOfPoints()).c_str());
  std::printf("  %-10s %s\n", mesh.CellSize == 3 ? "triangles" : "segments",
    WithThousands(mesh.Surface->GetNumberOfCells()).c_str());
  if (options.MemoryLimit > 0.0)
  {
    std::printf("  pieces     %d block%s for --memory-limit %.0f MiB (about %.0f MiB estimated)\n",
      options.Pieces, options.Pieces == 1 ? "" : "s", options.MemoryLimit,
      options.EstimatedPeakMiB);
  }
  else if (options.Pieces > 1)
  {
    std::printf("  pieces     %d blocks\n", options.Pieces);
  }
  if (mesh.AchievedReduction >= 0.0)
  {
    std::printf("  decimated  %.1f%% of the triangles removed\n", 100.0 * mesh.AchievedReduction);
  }
  std::printf("  closed     %zu of %zu materials", analysis.ClosedCount, analysis.Materials.size());
  if (!analysis.OpenLabels.empty())
  {
    std::printf(" (not closed: %s)", JoinLabels(analysis.OpenLabels).c_str());
  }
  std::printf("\n");
  const int threads = vtkSMPTools::GetEstimatedNumberOfThreads();
  std::printf("  time       read %.2f s, mesh %.2f s (%d thread%s), check %.2f s, write %.2f s\n",
    timings.Read, timings.Mesh, threads, threads == 1 ? "" : "s", timings.Check, timings.Write);
  std::fflush(stdout);
}
}
