// BenchmarkDecimation: times vtkMultiMaterialDecimate (both methods) against VTK's
// vtkQuadricDecimation on the same multi-material surface, in one process, warm, medians
// of several repeats; then checks the 95% results against the contract
// (invariants, material topology, corners, sampled Hausdorff distance, per-material
// volume change). A plain timing program, not a test.
//
// Usage: BenchmarkDecimation [--threads N] [--repeats R] [--unsmoothed] [--skip-quadric]
//                            [--once edge-collapse|vertex-removal] [INPUT]
// INPUT: a label image, meshed with vtkMultiMaterialMarchingCubes and smoothed with
// vtkMultiMaterialSmooth (defaults; --unsmoothed: not smoothed), or a surface (.vtp);
// default the AAL atlas. --once times one 90% run of one method and stops (profiling).

#include "BenchmarkCommon.h"
#include "DecimationChecks.h"
#include "MeshChecks.h"
#include "vtkMultiMaterialDecimate.h"
#include "vtkMultiMaterialMarchingCubes.h"
#include "vtkMultiMaterialSmooth.h"

#include "vtkCellData.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkQuadricDecimation.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkXMLPolyDataReader.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

namespace
{
double Seconds(const std::function<void()>& work)
{
  return TimeRepeats(work, 1, 0).front();
}

// Median of `repeats` timed runs after one warm-up run.
double MedianSeconds(int repeats, const std::function<void()>& work)
{
  return Median(TimeRepeats(work, repeats, 1));
}

vtkSmartPointer<vtkPolyData> LoadSurface(const std::string& path, bool smooth)
{
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  if (EndsWith(path, ".vtp"))
  {
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    surface->DeepCopy(reader->GetOutput());
    return surface;
  }
  const auto image = ReadLabelImage(path);
  if (!image)
  {
    return surface;
  }
  vtkNew<vtkMultiMaterialMarchingCubes> m3c;
  m3c->SetInputData(image);
  vtkNew<vtkMultiMaterialSmooth> smoother;
  smoother->SetInputConnection(m3c->GetOutputPort());
  vtkPolyDataAlgorithm* last = smooth ? static_cast<vtkPolyDataAlgorithm*>(smoother) : m3c;
  last->Update();
  surface->DeepCopy(last->GetOutput());
  return surface;
}

// A run's output, and where its time went (vtkMultiMaterialDecimate::GetPartTimes).
struct Decimated
{
  vtkSmartPointer<vtkPolyData> Output;
  int Rounds = 0;
  double Parts[7] = {};
};

Decimated Decimate(vtkPolyData* input, int method, double target, bool guarded = true)
{
  vtkNew<vtkMultiMaterialDecimate> decimate;
  decimate->SetInputData(input);
  decimate->SetDecimationMethod(method);
  decimate->SetTargetReduction(target);
  decimate->SetPreventIntersections(guarded);
  decimate->Update();
  Decimated result;
  result.Output = vtkSmartPointer<vtkPolyData>::New();
  result.Output->ShallowCopy(decimate->GetOutput());
  result.Rounds = decimate->GetNumberOfRounds();
  decimate->GetPartTimes(result.Parts);
  return result;
}

void PrintParts(const Decimated& run)
{
  const char* names[7] = { "set-up", "grid", "costing", "choice", "checks", "conflicts",
    "applying" };
  std::cout << "    by part (" << run.Rounds << " rounds):" << std::fixed << std::setprecision(2);
  for (int k = 0; k < 7; ++k)
  {
    std::cout << (k ? ", " : " ") << names[k] << " " << run.Parts[k] << " s";
  }
  std::cout << "\n";
}

// The contract after decimation; prints one line per check and returns the failures.
int Audit(vtkPolyData* input, vtkPolyData* output, double spacing)
{
  int failures = 0;
  auto report = [&](const std::string& what, bool ok, const std::string& detail)
  {
    std::cout << "    " << std::left << std::setw(44) << what << (ok ? "ok  " : "FAIL") << "  "
              << detail << "\n";
    failures += !ok;
  };
  const auto invariants = mmtest::CheckInvariants(output, 0);
  report("invariants (closed, no intersections, ...)", invariants.ok(),
    invariants.ok() ? "" : invariants.problems.front());
  report("material pairs unchanged", mmtest::MaterialPairs(output) == mmtest::MaterialPairs(input),
    std::to_string(mmtest::MaterialPairs(output).size()) + " pairs");
  const auto before = mmtest::MaterialTopology(input, 0),
             after = mmtest::MaterialTopology(output, 0);
  report("components and Euler characteristic kept", before == after,
    std::to_string(before.size()) + " materials");
  const vtkIdType missing = mmtest::MissingCorners(input, output);
  report("corner nodes kept", missing == 0, std::to_string(missing) + " missing");
  const double hausdorff = mmtest::SampledHausdorff(input, output);
  report("sampled Hausdorff < 2 voxel spacings", hausdorff < 2 * spacing,
    std::to_string(hausdorff) + " (spacing " + std::to_string(spacing) + ")");
  const auto volumesBefore = mmtest::CheckInvariants(input, 0, { false }).materials;
  std::vector<double> changes;
  for (std::size_t m = 0; m < volumesBefore.size() && m < invariants.materials.size(); ++m)
  {
    changes.push_back(std::fabs(invariants.materials[m].volume - volumesBefore[m].volume) /
      volumesBefore[m].volume);
  }
  const double median = changes.empty() ? 0.0 : Median(changes);
  report("median per-material volume change < 1%", median < 0.01,
    std::to_string(100 * median) + "% (max " +
      std::to_string(100 * *std::max_element(changes.begin(), changes.end())) + "%)");
  return failures;
}
}

int main(int argc, char* argv[])
{
  int threads = 2, repeats = 3;
  bool quadric = true, smooth = true;
  int once = -1;
  std::string input = "/usr/share/mricron/templates/aal.nii.gz";
  for (int i = 1; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--threads") && i + 1 < argc)
    {
      threads = std::atoi(argv[++i]);
    }
    else if (!std::strcmp(argv[i], "--repeats") && i + 1 < argc)
    {
      repeats = std::max(1, std::atoi(argv[++i]));
    }
    else if (!std::strcmp(argv[i], "--unsmoothed"))
    {
      smooth = false;
    }
    else if (!std::strcmp(argv[i], "--skip-quadric"))
    {
      quadric = false;
    }
    else if (!std::strcmp(argv[i], "--once") && i + 1 < argc)
    {
      once = !std::strcmp(argv[++i], "vertex-removal") ? vtkMultiMaterialDecimate::VERTEX_REMOVAL
                                                       : vtkMultiMaterialDecimate::EDGE_COLLAPSE;
    }
    else if (argv[i][0] == '-')
    {
      std::cerr << "usage: " << argv[0]
                << " [--threads N] [--repeats R] [--unsmoothed] [--skip-quadric] [--once METHOD]"
                   " [INPUT]\n";
      return 2;
    }
    else
    {
      input = argv[i];
    }
  }
  std::cout << std::unitbuf; // progress shows while the long runs go
  m3c::KeepFreedMemory();
  vtkSMPTools::Initialize(threads);
  const MachineInfo machine = GetMachineInfo();
  std::cout << "machine: " << machine.CpuModel << ", " << machine.ProcessorCount
            << " processors; VTK " << machine.VTKVersion << ", SMP " << machine.SMPBackend
            << " with " << machine.SMPThreads << " threads\n";
  const auto surface = LoadSurface(input, smooth);
  if (surface->GetNumberOfCells() == 0)
  {
    std::cerr << "error: no surface from " << input << "\n";
    return 1;
  }
  double spacing = 1.0;
  if (vtkDataArray* voxel = surface->GetFieldData()->GetArray("VoxelSpacing"))
  {
    spacing =
      std::max({ voxel->GetComponent(0, 0), voxel->GetComponent(0, 1), voxel->GetComponent(0, 2) });
  }
  std::cout << "input: " << input << (smooth ? " (smoothed)" : "") << ": "
            << surface->GetNumberOfCells() << " triangles, " << surface->GetNumberOfPoints()
            << " points\n";

  if (once >= 0)
  {
    Decimated run;
    const double seconds = Seconds([&] { run = Decimate(surface, once, 0.9); });
    std::cout << "one 90% run: " << seconds << " s, " << run.Output->GetNumberOfCells()
              << " triangles\n";
    PrintParts(run);
    return 0;
  }
  std::cout << "\n90% target, median of " << repeats << " warm runs:\n";
  struct Row
  {
    std::string name;
    double seconds;
    vtkIdType triangles;
    Decimated last; // of the filter's runs; no output for VTK's
  };
  std::vector<Row> rows;
  // Edge collapse also without its intersection guard (PreventIntersectionsOff), for
  // what the guard costs.
  const struct
  {
    const char* name;
    int method;
    bool guarded;
  } configurations[] = {
    { "vtkMultiMaterialDecimate edge collapse", vtkMultiMaterialDecimate::EDGE_COLLAPSE, true },
    { "  the same, no intersection guard", vtkMultiMaterialDecimate::EDGE_COLLAPSE, false },
    { "vtkMultiMaterialDecimate vertex removal", vtkMultiMaterialDecimate::VERTEX_REMOVAL, true },
  };
  for (const auto& configuration : configurations)
  {
    Decimated run;
    const double seconds = MedianSeconds(
      repeats, [&] { run = Decimate(surface, configuration.method, 0.9, configuration.guarded); });
    rows.push_back({ configuration.name, seconds, run.Output->GetNumberOfCells(), run });
  }
  if (quadric)
  {
    vtkIdType triangles = 0;
    const double seconds = MedianSeconds(repeats,
      [&]
      {
        vtkNew<vtkQuadricDecimation> decimate;
        decimate->SetInputData(surface);
        decimate->SetTargetReduction(0.9);
        decimate->Update();
        triangles = decimate->GetOutput()->GetNumberOfCells();
      });
    rows.push_back({ "vtkQuadricDecimation (no constraints)", seconds, triangles, {} });
  }
  for (const Row& row : rows)
  {
    std::cout << "  " << std::left << std::setw(42) << row.name << std::right << std::setw(9)
              << std::fixed << std::setprecision(3) << row.seconds << " s  " << std::setw(9)
              << row.triangles << " triangles";
    std::cout << ", " << std::setprecision(0) << 1e9 * row.seconds / surface->GetNumberOfCells()
              << " ns per input triangle";
    if (quadric)
    {
      std::cout << "  (" << std::setprecision(1) << rows.back().seconds / row.seconds << "x)";
    }
    std::cout << "\n";
    if (row.last.Output)
    {
      PrintParts(row.last);
    }
  }

  int failures = 0;
  constexpr double auditTarget = 0.95;
  for (const int method :
    { vtkMultiMaterialDecimate::EDGE_COLLAPSE, vtkMultiMaterialDecimate::VERTEX_REMOVAL })
  {
    const auto output = Decimate(surface, method, auditTarget).Output;
    std::cout << "\n"
              << std::setprecision(0) << 100 * auditTarget << "% target, "
              << (method == vtkMultiMaterialDecimate::EDGE_COLLAPSE ? "edge collapse"
                                                                    : "vertex removal")
              << ": " << output->GetNumberOfCells() << " triangles (" << std::setprecision(2)
              << 100.0 * (1.0 - double(output->GetNumberOfCells()) / surface->GetNumberOfCells())
              << "% removed)\n";
    failures += Audit(surface, output, spacing);
  }
  return failures == 0 ? 0 : 1;
}
