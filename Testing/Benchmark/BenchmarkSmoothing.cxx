// BenchmarkSmoothing: times vtkMultiMaterialSmooth against VTK's windowed-sinc smoother on
// the same M3C surface, in one process, warm, and reports the per-material volume change
// of each method. A plain timing program, not a test.
//
// Usage: BenchmarkSmoothing [--threads N] [--repeats R] [--iterations I] [files...]
// (default: the AAL and Harvard-Oxford atlases of mricron-data, 2 threads, 5 repeats,
// 20 iterations).

#include "BenchmarkCommon.h"
#include "MeshMeasures.h"
#include "vtkMultiMaterialMarchingCubes.h"
#include "vtkMultiMaterialSmooth.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataArrayRange.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkWindowedSincPolyDataFilter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <iostream>
#include <map>
#include <string>
#include <vector>

namespace
{
struct Options
{
  int Threads = 2;
  int Repeats = 5;
  int Iterations = 20;
  std::vector<std::string> Files;
};

bool ParseOptions(int argc, char* argv[], Options& options)
{
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    int* target = arg == "--threads" ? &options.Threads
      : arg == "--repeats"           ? &options.Repeats
      : arg == "--iterations"        ? &options.Iterations
                                     : nullptr;
    if (target)
    {
      if (i + 1 >= argc || (*target = std::atoi(argv[++i])) < 1)
      {
        std::cerr << "error: " << arg << " needs a positive integer\n";
        return false;
      }
    }
    else if (arg.compare(0, 2, "--") == 0)
    {
      std::cerr << "usage: " << argv[0]
                << " [--threads N] [--repeats R] [--iterations I] [files...]\n";
      return false;
    }
    else
    {
      options.Files.push_back(arg);
    }
  }
  if (options.Files.empty())
  {
    options.Files = { "/usr/share/mricron/templates/aal.nii.gz",
      "/usr/share/mricron/templates/HarvardOxford-cort-maxprob-thr0-1mm.nii.gz" };
  }
  return true;
}

// Enclosed volume per material.
std::map<long long, double> Volumes(vtkPolyData* mesh, long long background)
{
  std::vector<double> points(3 * mesh->GetNumberOfPoints());
  const auto coordinates = vtk::DataArrayValueRange<3>(mesh->GetPoints()->GetData());
  std::copy(coordinates.begin(), coordinates.end(), points.begin());
  const auto connectivity = vtk::DataArrayValueRange<1>(mesh->GetPolys()->GetConnectivityArray());
  std::vector<long long> triangles(connectivity.begin(), connectivity.end());
  const auto pairValues =
    vtk::DataArrayValueRange<2>(mesh->GetCellData()->GetArray("BoundaryLabels"));
  std::vector<long long> pairs(pairValues.begin(), pairValues.end());
  std::map<long long, double> volumes;
  for (const m3c::MaterialMeasure& m : m3c::MeasureMaterials(points.data(), points.size() / 3,
         triangles.data(), 3, triangles.size() / 3, pairs.data(), background, nullptr))
  {
    volumes[m.label] = m.volume;
  }
  return volumes;
}

// Median and largest |relative volume change| in percent, and the median signed change.
void PrintVolumeChange(const char* method, const std::map<long long, double>& before,
  const std::map<long long, double>& after)
{
  std::vector<double> signedChange, size;
  for (const auto& entry : before)
  {
    const double change = 100.0 * (after.at(entry.first) - entry.second) / entry.second;
    signedChange.push_back(change);
    size.push_back(std::fabs(change));
  }
  std::printf("  %-22s volume change per material: median |%.3f|%%, worst %.3f%%, median signed "
              "%+.3f%% (%zu materials)\n",
    method, Median(size), *std::max_element(size.begin(), size.end()), Median(signedChange),
    size.size());
}

void BenchmarkOneImage(const std::string& path, const Options& options)
{
  vtkSmartPointer<vtkImageData> image = ReadLabelImage(path);
  if (!image)
  {
    return;
  }
  vtkNew<vtkMultiMaterialMarchingCubes> extractor;
  extractor->SetInputData(image);
  extractor->Update();
  vtkPolyData* surface = extractor->GetOutput();
  std::printf("%s: %lld points, %lld triangles\n", BaseName(path).c_str(),
    static_cast<long long>(surface->GetNumberOfPoints()),
    static_cast<long long>(surface->GetNumberOfPolys()));
  const std::map<long long, double> before = Volumes(surface, 0);

  vtkNew<vtkMultiMaterialSmooth> sincM3C;
  sincM3C->SetInputData(surface);
  sincM3C->SetNumberOfIterations(options.Iterations);
  vtkNew<vtkMultiMaterialSmooth> unguarded; // the cost of the crossing guard
  unguarded->SetInputData(surface);
  unguarded->SetNumberOfIterations(options.Iterations);
  unguarded->PreventIntersectionsOff();
  vtkNew<vtkMultiMaterialSmooth> laplacian;
  laplacian->SetInputData(surface);
  laplacian->SetSmoothingMethodToLaplacian();
  laplacian->SetNumberOfIterations(options.Iterations);
  // VTK's smoother as a user would run it on this mesh: junction edges are non-manifold.
  vtkNew<vtkWindowedSincPolyDataFilter> sinc;
  sinc->SetInputData(surface);
  sinc->SetNumberOfIterations(options.Iterations);
  sinc->NonManifoldSmoothingOn();
  sinc->NormalizeCoordinatesOn();
  sinc->FeatureEdgeSmoothingOff();
  sinc->BoundarySmoothingOff();

  // Wall times of the filter's timed runs (after one warm-up run); afterEach is called
  // after each timed run.
  auto time = [&](vtkPolyDataAlgorithm* filter, const std::function<void()>& afterEach = nullptr)
  {
    bool warm = false;
    return TimeRepeats(
      [&]()
      {
        filter->Modified();
        filter->Update();
        if (afterEach && warm)
        {
          afterEach();
        }
        warm = true;
      },
      options.Repeats, 1);
  };
  // The guarded run's parts (vtkMultiMaterialSmooth::GetPartTimes) and what is left of
  // each run's time, medians of the repeats.
  std::vector<double> parts[5];
  const std::vector<double> m3cRuns = time(sincM3C,
    [&]()
    {
      for (int k = 0; k < 4; ++k)
      {
        parts[k].push_back(sincM3C->GetPartTimes()[k]);
      }
    });
  for (std::size_t run = 0; run < m3cRuns.size(); ++run)
  {
    parts[4].push_back(
      m3cRuns[run] - parts[0][run] - parts[1][run] - parts[2][run] - parts[3][run]);
  }
  double part[5];
  for (int k = 0; k < 5; ++k)
  {
    part[k] = Median(parts[k]);
  }
  const double m3cSeconds = Median(m3cRuns);
  const double unguardedSeconds = Median(time(unguarded));
  const double laplacianSeconds = Median(time(laplacian));
  const double sincSeconds = Median(time(sinc));
  std::printf("  %-22s %8.3f s  (%d passes; %lld folds refused, %lld points restored)\n",
    "M3C smooth, sinc", m3cSeconds, options.Iterations,
    static_cast<long long>(sincM3C->GetNumberOfFoldsPrevented()),
    static_cast<long long>(sincM3C->GetNumberOfPointsRestored()));
  std::printf("  %-22s %8.1f ns (guarded), %.1f ns (vtkWindowedSinc)\n", "per triangle",
    1e9 * m3cSeconds / surface->GetNumberOfPolys(),
    1e9 * sincSeconds / surface->GetNumberOfPolys());
  std::printf("  %-22s set-up %.3f s, passes %.3f s, region guard %.3f s, crossing guard %.3f s, "
              "the rest %.3f s\n",
    "  by part", part[0], part[1], part[2], part[3], part[4]);
  std::printf("  %-22s %8.3f s  (no crossing guard)   unguarded / VTK = %.2f\n", "M3C smooth, sinc",
    unguardedSeconds, unguardedSeconds / sincSeconds);
  std::printf("  %-22s %8.3f s  (%d passes)\n", "M3C smooth, Laplacian", laplacianSeconds,
    options.Iterations);
  std::printf("  %-22s %8.3f s  (%d iterations)   M3C / VTK = %.2f\n", "vtkWindowedSinc",
    sincSeconds, options.Iterations, m3cSeconds / sincSeconds);
  std::printf("  %-22s %8.3f s  (1.5 times vtkWindowedSinc's time)\n", "target", 1.5 * sincSeconds);
  PrintVolumeChange("M3C smooth, sinc", before, Volumes(sincM3C->GetOutput(), 0));
  PrintVolumeChange("M3C smooth, Laplacian", before, Volumes(laplacian->GetOutput(), 0));
  PrintVolumeChange("vtkWindowedSinc", before, Volumes(sinc->GetOutput(), 0));
}
}

int main(int argc, char* argv[])
{
  Options options;
  if (!ParseOptions(argc, argv, options))
  {
    return 2;
  }
  vtkSMPTools::Initialize(options.Threads);
  const bool keptFreedMemory = m3c::KeepFreedMemory();
  const MachineInfo machine = GetMachineInfo();
  std::printf("machine: %d processors (%s), VTK %s, SMP %s with %d threads, %d repeats (median)\n",
    machine.ProcessorCount, machine.CpuModel.c_str(), machine.VTKVersion.c_str(),
    machine.SMPBackend.c_str(), machine.SMPThreads, options.Repeats);
  std::printf("malloc keeps freed memory (warm pages for every method): %s\n",
    keptFreedMemory ? "yes" : "no");
  for (const std::string& file : options.Files)
  {
    BenchmarkOneImage(file, options);
  }
  return 0;
}
