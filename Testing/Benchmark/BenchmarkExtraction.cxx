// BenchmarkExtraction: times vtkMultiMaterialMarchingCubes (M3C) against VTK's discrete
// flying edges on label images, in one process, and reports wall time, time per output
// triangle, output size and peak memory per method. A plain timing program, not a test.
//
// Usage: BenchmarkExtraction [--threads N] [--repeats R] [--warmup W] [--skip-large]
//                            [--skip-per-label] [--only NAME]... [files...]

#include "BenchmarkCommon.h"
#include "vtkMultiMaterialMarchingCubes.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDiscreteFlyingEdges3D.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataAlgorithm.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"

#include <fcntl.h>
#include <malloc.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace
{
const char* const DefaultTemplateDir = "/usr/share/mricron/templates/";
constexpr double UpsampleFactor = 2.5;
const char* const UpsampledName = "AAL upsampled 2.5x";
// Above this many voxels, or this many labels, the per-label loop would take many
// minutes; it is skipped.
constexpr vtkIdType LargeImageVoxels = 50000000;
constexpr std::size_t ManyLabels = 200;
// A method whose first run takes longer than this is timed once, without warm-up:
// flying edges makes one pass over the image per label, minutes for thousands of them.
constexpr double LongRunSeconds = 20.0;

// The junction-dense volumes of the benchmark set (MakeWarpedCells): cells a few voxels
// wide, so that most surface cubes touch three or more materials, as in segmentations
// of cells and grains.
struct CellVolume
{
  const char* Name;
  int Size; // points per axis
  double CellSize;
  int Labels;
  unsigned Seed;
};
const CellVolume CellVolumes[] = {
  { "warped cells, 9,400 labels", 140, 3.5, 9400, 1 },
  { "warped cells, 50 labels", 200, 3.5, 50, 2 },
};

struct Options
{
  int Threads = 2;
  int Repeats = 5;
  int Warmup = 2;
  bool SkipLarge = false;
  bool SkipPerLabel = false;
  std::vector<std::string> Only; // names of the images to run (parts of them)
  std::vector<std::string> Files;

  bool Selects(const std::string& name) const
  {
    return this->Only.empty() ||
      std::any_of(this->Only.begin(), this->Only.end(),
        [&](const std::string& part) { return name.find(part) != std::string::npos; });
  }
};

struct BenchmarkImage
{
  std::string Name;
  std::string Source;
  vtkSmartPointer<vtkImageData> Image;
  bool Large = false;
};

struct MemoryUsage
{
  bool PeakResetWorked = false;
  long long RssBeforeKiB = -1;
  long long HighWaterKiB = -1;
};

struct Measurement
{
  std::string Method;
  std::string Label;
  std::vector<double> Seconds;
  double MedianSeconds = 0.0;
  double MinSeconds = 0.0;
  vtkIdType Triangles = 0;
  vtkIdType Points = 0;
  vtkIdType CoincidentTriangles = 0;
  MemoryUsage Memory;     // not measured (-1) for a method timed once
  bool TimedOnce = false; // its first run took longer than LongRunSeconds
  int FilterRuns = 1;
  // Only for M3C, from BoundaryLabels.
  bool HasInterfaceCounts = false;
  vtkIdType BackgroundTriangles = 0;
  vtkIdType MaterialMaterialTriangles = 0;
  vtkIdType SameLabelTriangles = 0;
  size_t LabelPairs = 0;
};

using FilterList = std::vector<vtkSmartPointer<vtkPolyDataAlgorithm>>;
using PipelineFactory = std::function<FilterList()>;

//------------------------------------------------------------------------------
void PrintUsage(const char* program)
{
  std::cerr << "Usage: " << program
            << " [--threads N (default 2)] [--repeats R (default 5)] [--warmup W (default 2)]"
               " [--skip-large] [--skip-per-label] [--only NAME]... [files...]\n"
               "Files: label images (.nii, .nii.gz, .hdr, .mha, .mhd, .vti). Without files, the"
               " benchmark set: AAL and Harvard-Oxford from "
            << DefaultTemplateDir
            << ", AAL upsampled 2.5x, and the warped-cell volumes, made in memory. --only runs"
               " the images whose name contains NAME.\n";
}

bool ParsePositive(const char* text, int minimum, int& value)
{
  char* end = nullptr;
  const long parsed = std::strtol(text, &end, 10);
  if (end == text || *end != '\0' || parsed < minimum || parsed > 100000)
  {
    return false;
  }
  value = static_cast<int>(parsed);
  return true;
}

bool ParseOptions(int argc, char* argv[], Options& options)
{
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    auto needsValue = [&](int minimum, int& value)
    {
      if (i + 1 >= argc || !ParsePositive(argv[i + 1], minimum, value))
      {
        std::cerr << "error: " << arg << " needs an integer >= " << minimum << "\n";
        return false;
      }
      ++i;
      return true;
    };
    if (arg == "--threads")
    {
      if (!needsValue(1, options.Threads))
      {
        return false;
      }
    }
    else if (arg == "--repeats")
    {
      if (!needsValue(1, options.Repeats))
      {
        return false;
      }
    }
    else if (arg == "--warmup")
    {
      if (!needsValue(0, options.Warmup))
      {
        return false;
      }
    }
    else if (arg == "--skip-large")
    {
      options.SkipLarge = true;
    }
    else if (arg == "--skip-per-label")
    {
      options.SkipPerLabel = true;
    }
    else if (arg == "--only")
    {
      if (i + 1 >= argc)
      {
        std::cerr << "error: --only needs (part of) an image name\n";
        return false;
      }
      options.Only.push_back(argv[++i]);
    }
    else if (arg == "-h" || arg == "--help")
    {
      PrintUsage(argv[0]);
      std::exit(EXIT_SUCCESS);
    }
    else if (!arg.empty() && arg[0] == '-')
    {
      std::cerr << "error: unknown option " << arg << "\n";
      return false;
    }
    else
    {
      options.Files.push_back(arg);
    }
  }
  return true;
}

//------------------------------------------------------------------------------
// Memory, from the kernel's own accounting of this process.
long long ReadStatusKiB(const char* key)
{
  std::ifstream status("/proc/self/status");
  std::string line;
  const size_t keyLength = std::strlen(key);
  while (std::getline(status, line))
  {
    if (line.compare(0, keyLength, key) == 0 && line.size() > keyLength && line[keyLength] == ':')
    {
      return std::atoll(line.c_str() + keyLength + 1);
    }
  }
  return -1;
}

// Writing "5" to clear_refs resets VmHWM to the current RSS (Linux >= 4.0).
bool ResetPeakRss()
{
  const int fd = open("/proc/self/clear_refs", O_WRONLY);
  if (fd < 0)
  {
    return false;
  }
  const bool written = write(fd, "5", 1) == 1;
  close(fd);
  return written;
}

double KiBToMiB(long long kib)
{
  return kib < 0 ? -1.0 : static_cast<double>(kib) / 1024.0;
}

//------------------------------------------------------------------------------
//------------------------------------------------------------------------------
//------------------------------------------------------------------------------
//------------------------------------------------------------------------------
template <typename T>
void CollectLabels(const T* values, vtkIdType count, std::set<long long>& labels)
{
  // Neighbouring voxels mostly share a label, so the set is touched rarely.
  bool first = true;
  T previous{};
  for (vtkIdType i = 0; i < count; ++i)
  {
    if (first || values[i] != previous)
    {
      labels.insert(static_cast<long long>(values[i]));
      previous = values[i];
      first = false;
    }
  }
}

std::vector<long long> LabelsPresent(vtkImageData* image)
{
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  std::set<long long> labels;
  switch (scalars->GetDataType())
  {
    vtkTemplateMacro(CollectLabels(static_cast<const VTK_TT*>(scalars->GetVoidPointer(0)),
      scalars->GetNumberOfTuples(), labels));
  }
  return std::vector<long long>(labels.begin(), labels.end());
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkDiscreteFlyingEdges3D> MakeFlyingEdges(
  vtkImageData* image, const std::vector<long long>& values)
{
  auto flyingEdges = vtkSmartPointer<vtkDiscreteFlyingEdges3D>::New();
  flyingEdges->SetInputData(image);
  // M3C computes none of these either; leaving them on would time extra work.
  flyingEdges->ComputeNormalsOff();
  flyingEdges->ComputeGradientsOff();
  flyingEdges->ComputeScalarsOff();
  flyingEdges->InterpolateAttributesOff();
  flyingEdges->SetNumberOfContours(static_cast<int>(values.size()));
  for (size_t i = 0; i < values.size(); ++i)
  {
    flyingEdges->SetValue(static_cast<int>(i), static_cast<double>(values[i]));
  }
  return flyingEdges;
}

void RunFilters(const FilterList& filters)
{
  for (const auto& filter : filters)
  {
    filter->Modified();
    filter->Update();
  }
}

vtkIdType CountTriangles(const FilterList& filters)
{
  vtkIdType count = 0;
  for (const auto& filter : filters)
  {
    count += filter->GetOutput()->GetNumberOfPolys();
  }
  return count;
}

vtkIdType CountPoints(const FilterList& filters)
{
  vtkIdType count = 0;
  for (const auto& filter : filters)
  {
    count += filter->GetOutput()->GetNumberOfPoints();
  }
  return count;
}

// Triangles whose three vertex positions equal those of another triangle: an interface
// written twice. Positions, not point ids, because flying edges does not share points
// between labels.
vtkIdType CountCoincidentTriangles(const FilterList& filters)
{
  using Key = std::array<float, 9>;
  std::vector<Key> keys;
  keys.reserve(static_cast<size_t>(CountTriangles(filters)));
  for (const auto& filter : filters)
  {
    vtkPolyData* mesh = filter->GetOutput();
    vtkPoints* points = mesh->GetPoints();
    vtkCellArray* polys = mesh->GetPolys();
    if (!points || !polys)
    {
      continue;
    }
    for (vtkIdType cell = 0; cell < polys->GetNumberOfCells(); ++cell)
    {
      vtkIdType cellSize;
      const vtkIdType* cellPoints;
      polys->GetCellAtId(cell, cellSize, cellPoints);
      if (cellSize != 3)
      {
        continue;
      }
      std::array<std::array<float, 3>, 3> corners;
      for (int c = 0; c < 3; ++c)
      {
        double x[3];
        points->GetPoint(cellPoints[c], x);
        corners[c] = { static_cast<float>(x[0]), static_cast<float>(x[1]),
          static_cast<float>(x[2]) };
      }
      std::sort(corners.begin(), corners.end());
      Key key;
      for (int c = 0; c < 3; ++c)
      {
        std::copy(corners[c].begin(), corners[c].end(), key.begin() + 3 * c);
      }
      keys.push_back(key);
    }
  }
  std::sort(keys.begin(), keys.end());
  vtkIdType coincident = 0;
  for (size_t i = 0; i < keys.size();)
  {
    size_t end = i + 1;
    while (end < keys.size() && keys[end] == keys[i])
    {
      ++end;
    }
    if (end - i > 1)
    {
      coincident += static_cast<vtkIdType>(end - i);
    }
    i = end;
  }
  return coincident;
}

void CountInterfaces(vtkPolyData* mesh, long long backgroundLabel, Measurement& measurement)
{
  vtkDataArray* boundaryLabels = mesh->GetCellData()->GetArray("BoundaryLabels");
  if (!boundaryLabels || boundaryLabels->GetNumberOfComponents() != 2)
  {
    return;
  }
  std::set<std::pair<long long, long long>> pairs;
  for (vtkIdType cell = 0; cell < boundaryLabels->GetNumberOfTuples(); ++cell)
  {
    const auto first = static_cast<long long>(boundaryLabels->GetComponent(cell, 0));
    const auto second = static_cast<long long>(boundaryLabels->GetComponent(cell, 1));
    pairs.emplace(first, second);
    if (first == second)
    {
      ++measurement.SameLabelTriangles;
    }
    else if (first == backgroundLabel || second == backgroundLabel)
    {
      ++measurement.BackgroundTriangles;
    }
    else
    {
      ++measurement.MaterialMaterialTriangles;
    }
  }
  measurement.LabelPairs = pairs.size();
  measurement.HasInterfaceCounts = true;
}

//------------------------------------------------------------------------------
MemoryUsage MeasurePeakMemory(const PipelineFactory& makePipeline)
{
  MemoryUsage usage;
  // Hand freed heap back to the kernel so that the baseline RSS is what is really live.
  malloc_trim(0);
  usage.RssBeforeKiB = ReadStatusKiB("VmRSS");
  usage.PeakResetWorked = ResetPeakRss();
  {
    FilterList filters = makePipeline();
    RunFilters(filters);
    usage.HighWaterKiB = ReadStatusKiB("VmHWM");
  }
  malloc_trim(0);
  return usage;
}

Measurement MeasureMethod(const std::string& method, const std::string& label,
  const PipelineFactory& makePipeline, const Options& options)
{
  Measurement measurement;
  measurement.Method = method;
  measurement.Label = label;

  FilterList filters = makePipeline();
  measurement.FilterRuns = static_cast<int>(filters.size());
  const auto runFilters = [&filters]() { RunFilters(filters); };
  // The first run warms up, or is the only one timed when it is long.
  const double first = TimeRepeats(runFilters, 1, 0).front();
  measurement.TimedOnce = first > LongRunSeconds;
  if (measurement.TimedOnce || options.Warmup == 0)
  {
    measurement.Seconds.push_back(first);
  }
  if (!measurement.TimedOnce)
  {
    const int left = options.Repeats - static_cast<int>(measurement.Seconds.size());
    const std::vector<double> more = TimeRepeats(runFilters, left, std::max(options.Warmup - 1, 0));
    measurement.Seconds.insert(measurement.Seconds.end(), more.begin(), more.end());
  }
  measurement.MedianSeconds = Median(measurement.Seconds);
  measurement.MinSeconds =
    *std::min_element(measurement.Seconds.begin(), measurement.Seconds.end());
  // Memory last: its trimming and peak reset disturb the heap and page state that the
  // timed runs rely on. A fresh pipeline, so the peak includes building the output.
  if (!measurement.TimedOnce)
  {
    measurement.Memory = MeasurePeakMemory(makePipeline);
  }
  measurement.Triangles = CountTriangles(filters);
  measurement.Points = CountPoints(filters);
  measurement.CoincidentTriangles = CountCoincidentTriangles(filters);
  if (method == "m3c")
  {
    auto* m3c = vtkMultiMaterialMarchingCubes::SafeDownCast(filters.front());
    CountInterfaces(filters.front()->GetOutput(), m3c->GetBackgroundLabel(), measurement);
  }
  return measurement;
}

double NanosecondsPerTriangle(const Measurement& m)
{
  return 1e9 * m.MedianSeconds / static_cast<double>(std::max<vtkIdType>(1, m.Triangles));
}

// How junction-dense an image is: its cubes whose corners hold two or more labels (the
// surface cubes) and those with three or more.
struct CubeShares
{
  long long Surface = 0;
  long long Junction = 0;
};

template <typename T>
CubeShares CountCubeShares(const T* values, const int dims[3])
{
  const std::size_t sy = dims[0], sz = sy * dims[1];
  CubeShares shares;
  for (int k = 0; k + 1 < dims[2]; ++k)
  {
    for (int j = 0; j + 1 < dims[1]; ++j)
    {
      for (int i = 0; i + 1 < dims[0]; ++i)
      {
        const T* p = values + k * sz + j * sy + i;
        const T v[8] = { p[0], p[1], p[sy], p[sy + 1], p[sz], p[sz + 1], p[sz + sy],
          p[sz + sy + 1] };
        int distinct = 0;
        for (int c = 0; c < 8 && distinct < 3; ++c)
        {
          distinct += std::find(v, v + c, v[c]) == v + c ? 1 : 0;
        }
        shares.Surface += distinct >= 2 ? 1 : 0;
        shares.Junction += distinct >= 3 ? 1 : 0;
      }
    }
  }
  return shares;
}

CubeShares CountCubeShares(vtkImageData* image)
{
  int dims[3];
  image->GetDimensions(dims);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  switch (scalars->GetDataType())
  {
    vtkTemplateMacro(
      return CountCubeShares(static_cast<const VTK_TT*>(scalars->GetVoidPointer(0)), dims));
  }
  return {};
}

// One line of the closing table: M3C's time per output triangle on each image.
struct Summary
{
  std::string Image;
  std::size_t Labels = 0;
  CubeShares Cubes;
  vtkIdType Triangles = 0;
  double M3CSeconds = 0.0;
  double FlyingEdgesSeconds = 0.0;   // given every label
  bool FlyingEdgesEstimated = false; // from a sample of the labels
};

//------------------------------------------------------------------------------
std::string JsonString(const std::string& text)
{
  std::string quoted = "\"";
  for (char c : text)
  {
    if (c == '"' || c == '\\')
    {
      quoted += '\\';
    }
    quoted += c;
  }
  return quoted + "\"";
}

std::string WithThousands(long long value)
{
  std::string digits = std::to_string(value < 0 ? -value : value);
  for (int i = static_cast<int>(digits.size()) - 3; i > 0; i -= 3)
  {
    digits.insert(static_cast<size_t>(i), ",");
  }
  return (value < 0 ? "-" : "") + digits;
}

std::string Fixed(double value, int decimals)
{
  std::ostringstream text;
  text << std::fixed << std::setprecision(decimals) << value;
  return text.str();
}

void PrintJson(const MachineInfo& machine, const Options& options, const BenchmarkImage& image,
  size_t materialCount, const Measurement& measurement, double m3cMedian)
{
  int dims[3];
  image.Image->GetDimensions(dims);
  std::ostringstream json;
  json << std::setprecision(6);
  json << "BENCH {\"image\":" << JsonString(image.Name)
       << ",\"source\":" << JsonString(image.Source) << ",\"dims\":[" << dims[0] << "," << dims[1]
       << "," << dims[2] << "]"
       << ",\"voxels\":" << image.Image->GetNumberOfPoints() << ",\"scalar_type\":"
       << JsonString(image.Image->GetPointData()->GetScalars()->GetDataTypeAsString())
       << ",\"materials_nonzero\":" << materialCount
       << ",\"method\":" << JsonString(measurement.Method)
       << ",\"filter_runs\":" << measurement.FilterRuns << ",\"threads\":" << options.Threads
       << ",\"warmup\":" << options.Warmup << ",\"repeats\":" << options.Repeats
       << ",\"times_s\":[";
  for (size_t i = 0; i < measurement.Seconds.size(); ++i)
  {
    json << (i ? "," : "") << measurement.Seconds[i];
  }
  json << "],\"median_s\":" << measurement.MedianSeconds << ",\"min_s\":" << measurement.MinSeconds
       << ",\"time_ratio_vs_m3c\":" << measurement.MedianSeconds / m3cMedian
       << ",\"ns_per_triangle\":" << NanosecondsPerTriangle(measurement)
       << ",\"timed_once\":" << (measurement.TimedOnce ? "true" : "false")
       << ",\"triangles\":" << measurement.Triangles << ",\"points\":" << measurement.Points
       << ",\"coincident_triangles\":" << measurement.CoincidentTriangles;
  if (measurement.HasInterfaceCounts)
  {
    json << ",\"background_triangles\":" << measurement.BackgroundTriangles
         << ",\"material_material_triangles\":" << measurement.MaterialMaterialTriangles
         << ",\"same_label_triangles\":" << measurement.SameLabelTriangles
         << ",\"label_pairs\":" << measurement.LabelPairs;
  }
  json << ",\"peak_reset\":" << (measurement.Memory.PeakResetWorked ? "true" : "false")
       << ",\"rss_before_mib\":" << KiBToMiB(measurement.Memory.RssBeforeKiB)
       << ",\"peak_minus_before_mib\":"
       << KiBToMiB(measurement.Memory.HighWaterKiB - measurement.Memory.RssBeforeKiB)
       << ",\"vmhwm_mib\":" << KiBToMiB(measurement.Memory.HighWaterKiB)
       << ",\"nproc\":" << machine.ProcessorCount << ",\"cpu\":" << JsonString(machine.CpuModel)
       << ",\"vtk\":" << JsonString(machine.VTKVersion)
       << ",\"smp_backend\":" << JsonString(machine.SMPBackend) << "}";
  std::cout << json.str() << std::endl;
}

void PrintImageReport(const MachineInfo& machine, const Options& options,
  const BenchmarkImage& image, const Summary& summary, const std::vector<Measurement>& measurements,
  const std::string& perLabelSkipReason)
{
  const std::size_t materialCount = summary.Labels;
  const CubeShares& cubes = summary.Cubes;
  int dims[3];
  image.Image->GetDimensions(dims);
  const double m3cMedian = measurements.front().MedianSeconds;

  std::cout << "\n== " << image.Name << "  (" << image.Source << ")\n"
            << "   " << dims[0] << " x " << dims[1] << " x " << dims[2] << " = "
            << WithThousands(image.Image->GetNumberOfPoints()) << " voxels, "
            << image.Image->GetPointData()->GetScalars()->GetDataTypeAsString() << ", "
            << materialCount << " non-zero labels, spacing " << image.Image->GetSpacing()[0]
            << "\n   " << WithThousands(cubes.Surface) << " surface cubes, "
            << Fixed(100.0 * cubes.Junction / std::max(1LL, cubes.Surface), 1)
            << "% of them with three or more labels\n\n";

  std::cout << std::left << std::setw(30) << "method" << std::right << std::setw(10) << "median s"
            << std::setw(10) << "min s" << std::setw(9) << "x M3C" << std::setw(9) << "ns/tri"
            << std::setw(13) << "triangles" << std::setw(13) << "points" << std::setw(13)
            << "coincident" << std::setw(12) << "peak+ MiB" << std::setw(11) << "HWM MiB"
            << "\n";
  std::cout << std::string(130, '-') << "\n";
  for (const Measurement& m : measurements)
  {
    std::cout << std::left << std::setw(30) << m.Label << std::right << std::setw(10)
              << Fixed(m.MedianSeconds, 3) << std::setw(10) << Fixed(m.MinSeconds, 3)
              << std::setw(9) << Fixed(m.MedianSeconds / m3cMedian, 2) << std::setw(9)
              << Fixed(NanosecondsPerTriangle(m), 1) << std::setw(13) << WithThousands(m.Triangles)
              << std::setw(13) << WithThousands(m.Points) << std::setw(13)
              << WithThousands(m.CoincidentTriangles);
    if (m.TimedOnce)
    {
      std::cout << std::setw(23) << "-"
                << "  (timed once, no warm-up: the first run was long)";
    }
    else
    {
      std::cout << std::setw(12)
                << Fixed(KiBToMiB(m.Memory.HighWaterKiB - m.Memory.RssBeforeKiB), 1)
                << std::setw(11) << Fixed(KiBToMiB(m.Memory.HighWaterKiB), 1)
                << (m.Memory.PeakResetWorked ? "" : "  (peak reset failed: HWM is process-wide)");
    }
    std::cout << "\n";
  }

  const Measurement& m3c = measurements.front();
  std::cout << "\n   Interfaces written once by M3C: " << WithThousands(m3c.Triangles)
            << " triangles, each carrying one BoundaryLabels pair";
  if (m3c.HasInterfaceCounts)
  {
    std::cout << " (" << m3c.LabelPairs << " distinct pairs; "
              << WithThousands(m3c.BackgroundTriangles) << " against background, "
              << WithThousands(m3c.MaterialMaterialTriangles) << " between two materials";
    if (m3c.SameLabelTriangles)
    {
      std::cout << ", " << WithThousands(m3c.SameLabelTriangles)
                << " with the SAME label on both sides!";
    }
    std::cout << ")";
  }
  std::cout << "; " << WithThousands(m3c.CoincidentTriangles) << " coincident.\n";
  for (size_t i = 1; i < measurements.size(); ++i)
  {
    const Measurement& m = measurements[i];
    std::cout << "   " << m.Label << ": " << WithThousands(m.Triangles) << " triangles ("
              << Fixed(static_cast<double>(m.Triangles) / std::max<vtkIdType>(1, m3c.Triangles), 2)
              << "x M3C), " << WithThousands(m.CoincidentTriangles)
              << " of them coincide with another triangle (a material-material interface written"
                 " once per side).\n";
  }
  if (summary.FlyingEdgesEstimated)
  {
    std::cout << "   Flying edges given all " << materialCount
              << " values, estimated from its time for " << ManyLabels << ": "
              << Fixed(summary.FlyingEdgesSeconds, 1) << " s ("
              << Fixed(summary.FlyingEdgesSeconds / m3cMedian, 1) << "x M3C).\n";
  }
  if (!perLabelSkipReason.empty())
  {
    std::cout << "   Per-label flying edges loop skipped (" << perLabelSkipReason << ").\n";
  }
  std::cout << "   Columns: times over " << options.Repeats << " runs after " << options.Warmup
            << " warm-up runs; 'x M3C' = median / M3C median; 'ns/tri' = median / output"
               " triangles; 'coincident' = triangles whose 3"
               " vertex positions match another's; 'peak+' = VmHWM minus VmRSS before the"
               " method (fresh pipeline, output included); HWM = absolute VmHWM.\n";
  std::cout << std::endl;

  for (const Measurement& m : measurements)
  {
    PrintJson(machine, options, image, materialCount, m, m3cMedian);
  }
}

//------------------------------------------------------------------------------
Summary BenchmarkOneImage(
  const MachineInfo& machine, const Options& options, const BenchmarkImage& image)
{
  const std::vector<long long> allLabels = LabelsPresent(image.Image);
  std::vector<long long> materials;
  std::copy_if(allLabels.begin(), allLabels.end(), std::back_inserter(materials),
    [](long long label) { return label != 0; });
  vtkImageData* input = image.Image;

  std::vector<Measurement> measurements;
  std::cerr << "[" << image.Name << "] M3C ..." << std::endl;
  measurements.push_back(MeasureMethod(
    "m3c", "M3C (all labels, 1 pass)",
    [input]()
    {
      auto m3c = vtkSmartPointer<vtkMultiMaterialMarchingCubes>::New();
      m3c->SetInputData(input);
      return FilterList{ m3c };
    },
    options));

  // Flying edges makes one pass over the image per value, minutes for thousands of
  // labels: it is then given ManyLabels of them, evenly spread, and its time for all is
  // estimated as growing with the number of values.
  std::vector<long long> values;
  for (std::size_t v = 0; v < std::min(materials.size(), ManyLabels); ++v)
  {
    values.push_back(materials[v * materials.size() / std::min(materials.size(), ManyLabels)]);
  }
  const bool sampled = values.size() < materials.size();
  std::cerr << "[" << image.Name << "] discrete flying edges, "
            << (sampled ? std::to_string(values.size()) + " labels" : "all labels") << " ..."
            << std::endl;
  measurements.push_back(MeasureMethod(
    "flying_edges_all",
    "FlyingEdges (" + (sampled ? std::to_string(values.size()) + " of " : std::string()) +
      std::to_string(materials.size()) + " values)",
    [input, &values]() { return FilterList{ MakeFlyingEdges(input, values) }; }, options));
  const double flyingEdgesScale =
    double(materials.size()) / double(std::max<std::size_t>(values.size(), 1));

  std::string perLabelSkipReason;
  if (options.SkipPerLabel)
  {
    perLabelSkipReason = "--skip-per-label";
  }
  else if (image.Large)
  {
    perLabelSkipReason = "large image";
  }
  else if (materials.size() > ManyLabels)
  {
    perLabelSkipReason = std::to_string(materials.size()) + " labels";
  }
  if (perLabelSkipReason.empty())
  {
    std::cerr << "[" << image.Name << "] discrete flying edges, one filter per label ..."
              << std::endl;
    measurements.push_back(MeasureMethod(
      "flying_edges_per_label", "FlyingEdges per label (x" + std::to_string(materials.size()) + ")",
      [input, &materials]()
      {
        // Every label's surface is kept, as a user collecting the meshes would.
        FilterList filters;
        for (long long label : materials)
        {
          filters.push_back(MakeFlyingEdges(input, { label }));
        }
        return filters;
      },
      options));
  }

  Summary summary;
  summary.Image = image.Name;
  summary.Labels = materials.size();
  summary.Cubes = CountCubeShares(input);
  summary.Triangles = measurements[0].Triangles;
  summary.M3CSeconds = measurements[0].MedianSeconds;
  summary.FlyingEdgesSeconds = measurements[1].MedianSeconds * flyingEdgesScale;
  summary.FlyingEdgesEstimated = sampled;
  PrintImageReport(machine, options, image, summary, measurements, perLabelSkipReason);
  return summary;
}

// M3C's time per output triangle across the images, against the first (AAL in the
// benchmark set), so that growth with size and with junction density shows.
void PrintSummary(const std::vector<Summary>& summaries)
{
  if (summaries.empty())
  {
    return;
  }
  const double reference =
    summaries.front().M3CSeconds / std::max<vtkIdType>(1, summaries.front().Triangles);
  std::cout << "\n== M3C per output triangle (against " << summaries.front().Image << ")\n\n"
            << std::left << std::setw(30) << "image" << std::right << std::setw(8) << "labels"
            << std::setw(11) << "junction%" << std::setw(13) << "triangles" << std::setw(10)
            << "M3C s" << std::setw(9) << "ns/tri" << std::setw(8) << "x ref" << std::setw(12)
            << "M3C / FE"
            << "\n"
            << std::string(101, '-') << "\n";
  for (const Summary& s : summaries)
  {
    const double perTriangle = s.M3CSeconds / std::max<vtkIdType>(1, s.Triangles);
    std::cout << std::left << std::setw(30) << s.Image << std::right << std::setw(8) << s.Labels
              << std::setw(11)
              << Fixed(100.0 * s.Cubes.Junction / std::max(1LL, s.Cubes.Surface), 1)
              << std::setw(13) << WithThousands(s.Triangles) << std::setw(10)
              << Fixed(s.M3CSeconds, 3) << std::setw(9) << Fixed(1e9 * perTriangle, 1)
              << std::setw(8) << Fixed(perTriangle / reference, 2) << std::setw(12)
              << Fixed(s.M3CSeconds / s.FlyingEdgesSeconds, 3)
              << (s.FlyingEdgesEstimated ? " (FE estimated)" : "") << "\n";
    std::cout << "BENCH {\"summary\":" << JsonString(s.Image) << ",\"labels\":" << s.Labels
              << ",\"surface_cubes\":" << s.Cubes.Surface
              << ",\"junction_cubes\":" << s.Cubes.Junction << ",\"triangles\":" << s.Triangles
              << ",\"m3c_s\":" << s.M3CSeconds << ",\"ns_per_triangle\":" << 1e9 * perTriangle
              << ",\"per_triangle_vs_reference\":" << perTriangle / reference
              << ",\"m3c_vs_flying_edges_all\":" << s.M3CSeconds / s.FlyingEdgesSeconds
              << ",\"flying_edges_estimated\":" << (s.FlyingEdgesEstimated ? "true" : "false")
              << "}" << std::endl;
  }
  std::cout << "   junction% = surface cubes with three or more labels; x ref = M3C's time per"
               " triangle over the first image's; M3C / FE = M3C's median over flying edges'"
               " given every label (estimated from its time for "
            << ManyLabels << " of them where there are more).\n";
}
} // namespace

//------------------------------------------------------------------------------
int main(int argc, char* argv[])
{
  Options options;
  if (!ParseOptions(argc, argv, options))
  {
    PrintUsage(argv[0]);
    return EXIT_FAILURE;
  }
  vtkSMPTools::Initialize(options.Threads);
  const MachineInfo machine = GetMachineInfo();
  // Keep freed memory in the process: every method frees and reallocates large arrays on
  // each run, and on these virtual machines first-touch page faults cost more than the
  // meshing itself. Timed warm runs then measure computation, alike for all methods.
  const bool keptFreedMemory = m3c::KeepFreedMemory();

  std::cout << "BenchmarkExtraction: vtkMultiMaterialMarchingCubes vs vtkDiscreteFlyingEdges3D\n"
            << "machine: nproc " << machine.ProcessorCount << ", CPU " << machine.CpuModel << "\n"
            << "VTK " << machine.VTKVersion << ", SMP backend " << machine.SMPBackend << ", "
            << machine.SMPThreads << " threads (--threads " << options.Threads << ")\n"
            << "glibc keeps freed memory: " << (keptFreedMemory ? "yes" : "no") << "\n"
            << "repeats " << options.Repeats << ", warm-up " << options.Warmup
            << "; flying edges with normals, gradients, scalars and attribute interpolation off\n";
  std::cout << "BENCH {\"machine\":{\"nproc\":" << machine.ProcessorCount
            << ",\"cpu\":" << JsonString(machine.CpuModel)
            << ",\"vtk\":" << JsonString(machine.VTKVersion)
            << ",\"smp_backend\":" << JsonString(machine.SMPBackend)
            << ",\"smp_threads\":" << machine.SMPThreads << "},\"threads\":" << options.Threads
            << ",\"repeats\":" << options.Repeats << ",\"warmup\":" << options.Warmup << "}"
            << std::endl;

  bool allGood = true;
  std::vector<Summary> summaries;
  auto run = [&](BenchmarkImage image)
  {
    if (!options.Selects(image.Name))
    {
      return;
    }
    int dims[3];
    image.Image->GetDimensions(dims);
    if (dims[0] < 2 || dims[1] < 2 || dims[2] < 2)
    {
      std::cerr << "skipping 2D image " << image.Source << ": flying edges 3D needs a volume\n";
      return;
    }
    image.Large = image.Image->GetNumberOfPoints() > LargeImageVoxels;
    if (image.Large && options.SkipLarge)
    {
      std::cerr << "skipping large image " << image.Name << " (--skip-large)\n";
      return;
    }
    summaries.push_back(BenchmarkOneImage(machine, options, image));
  };

  if (!options.Files.empty())
  {
    for (const std::string& file : options.Files)
    {
      BenchmarkImage image{ BaseName(file), file, ReadLabelImage(file) };
      if (image.Image)
      {
        run(image);
      }
      allGood = allGood && image.Image;
    }
    PrintSummary(summaries);
    return allGood ? EXIT_SUCCESS : EXIT_FAILURE;
  }

  // The benchmark set: the atlases users bring, a 110 M voxel image and junction-dense
  // volumes of warped cells, each made only when selected.
  const std::string aalPath = std::string(DefaultTemplateDir) + "aal.nii.gz";
  vtkSmartPointer<vtkImageData> aal = ReadLabelImage(aalPath);
  allGood = allGood && aal;
  if (aal)
  {
    run({ "AAL", aalPath, aal });
  }
  const std::string harvardOxford =
    std::string(DefaultTemplateDir) + "HarvardOxford-cort-maxprob-thr0-1mm.nii.gz";
  if (options.Selects("Harvard-Oxford cortical"))
  {
    BenchmarkImage image{ "Harvard-Oxford cortical", harvardOxford, ReadLabelImage(harvardOxford) };
    allGood = allGood && image.Image;
    if (image.Image)
    {
      run(image);
    }
  }
  if (aal && !options.SkipLarge && options.Selects(UpsampledName))
  {
    std::cerr << "building AAL upsampled " << UpsampleFactor << "x ..." << std::endl;
    run({ UpsampledName, "aal.nii.gz, nearest-neighbour resampled in memory",
      UpsampleNearest(aal, UpsampleFactor) });
  }
  aal = nullptr;
  for (const CellVolume& cells : CellVolumes)
  {
    if (!options.Selects(cells.Name))
    {
      continue;
    }
    std::cerr << "building " << cells.Name << " ..." << std::endl;
    const int dims[3] = { cells.Size, cells.Size, cells.Size };
    std::ostringstream source;
    source << "MakeWarpedCells, " << cells.Size << "^3 points, cells of " << cells.CellSize
           << " voxels, labels 1.." << cells.Labels << ", seed " << cells.Seed;
    run({ cells.Name, source.str(),
      MakeWarpedCells(dims, cells.CellSize, cells.Labels, cells.Seed) });
  }
  PrintSummary(summaries);
  return allGood ? EXIT_SUCCESS : EXIT_FAILURE;
}
