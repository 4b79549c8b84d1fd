#include "BenchmarkCommon.h"

#include "vtkAlgorithm.h"
#include "vtkDataArray.h"
#include "vtkMetaImageReader.h"
#include "vtkNIFTIImageReader.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkTypeUInt16Array.h"
#include "vtkVersion.h"
#include "vtkXMLImageDataReader.h"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iostream>
#include <limits>

MachineInfo GetMachineInfo()
{
  MachineInfo info;
  info.ProcessorCount = static_cast<int>(sysconf(_SC_NPROCESSORS_ONLN));
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line;
  while (std::getline(cpuinfo, line))
  {
    if (line.compare(0, 10, "model name") == 0)
    {
      const size_t colon = line.find(':');
      if (colon != std::string::npos)
      {
        info.CpuModel = line.substr(line.find_first_not_of(" \t", colon + 1));
      }
      break;
    }
  }
  if (info.CpuModel.empty())
  {
    info.CpuModel = "unknown";
  }
  // Distribution builds may leave the full (git) version empty.
  const char* fullVersion = vtkVersion::GetVTKVersionFull();
  info.VTKVersion = fullVersion && *fullVersion ? fullVersion : vtkVersion::GetVTKVersion();
  info.SMPBackend = vtkSMPTools::GetBackend();
  info.SMPThreads = vtkSMPTools::GetEstimatedNumberOfThreads();
  return info;
}

bool EndsWith(const std::string& text, const std::string& suffix)
{
  return text.size() >= suffix.size() &&
    std::equal(suffix.rbegin(), suffix.rend(), text.rbegin(),
      [](char a, char b) { return std::tolower(a) == std::tolower(b); });
}

std::string BaseName(const std::string& path)
{
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

vtkSmartPointer<vtkImageData> ReadLabelImage(const std::string& path)
{
  vtkSmartPointer<vtkAlgorithm> reader;
  if (EndsWith(path, ".nii") || EndsWith(path, ".nii.gz") || EndsWith(path, ".hdr") ||
    EndsWith(path, ".img") || EndsWith(path, ".img.gz"))
  {
    auto nifti = vtkSmartPointer<vtkNIFTIImageReader>::New();
    nifti->SetFileName(path.c_str());
    reader = nifti;
  }
  else if (EndsWith(path, ".mha") || EndsWith(path, ".mhd"))
  {
    auto meta = vtkSmartPointer<vtkMetaImageReader>::New();
    meta->SetFileName(path.c_str());
    reader = meta;
  }
  else if (EndsWith(path, ".vti"))
  {
    auto xml = vtkSmartPointer<vtkXMLImageDataReader>::New();
    xml->SetFileName(path.c_str());
    reader = xml;
  }
  else
  {
    std::cerr << "error: unknown image format: " << path << "\n";
    return nullptr;
  }
  reader->Update();
  vtkImageData* output = vtkImageData::SafeDownCast(reader->GetOutputDataObject(0));
  if (!output || !output->GetPointData()->GetScalars() || output->GetNumberOfPoints() == 0)
  {
    std::cerr << "error: cannot read a label image from " << path << "\n";
    return nullptr;
  }
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->ShallowCopy(output);
  return image;
}

namespace
{
template <typename T>
void ResampleNearest(
  const T* source, const int sourceDims[3], double factor, T* target, const int targetDims[3])
{
  // Target sample i sits at i / factor source steps; its nearest source sample is the
  // rounded position, clamped to the grid.
  std::array<std::vector<vtkIdType>, 3> nearest;
  for (int axis = 0; axis < 3; ++axis)
  {
    nearest[axis].resize(targetDims[axis]);
    for (int i = 0; i < targetDims[axis]; ++i)
    {
      const long index = std::lround(i / factor);
      nearest[axis][i] = std::min<long>(index, sourceDims[axis] - 1);
    }
  }
  const vtkIdType sourceRow = sourceDims[0];
  const vtkIdType sourceSlice = sourceRow * sourceDims[1];
  const vtkIdType targetRow = targetDims[0];
  const vtkIdType targetSlice = targetRow * targetDims[1];
  vtkSMPTools::For(0, targetDims[2],
    [&](int firstLayer, int pastLayer)
    {
      for (int k = firstLayer; k < pastLayer; ++k)
      {
        for (int j = 0; j < targetDims[1]; ++j)
        {
          const T* row = source + nearest[2][k] * sourceSlice + nearest[1][j] * sourceRow;
          T* out = target + k * targetSlice + j * targetRow;
          for (int i = 0; i < targetDims[0]; ++i)
          {
            out[i] = row[nearest[0][i]];
          }
        }
      }
    });
}

// A stateless generator (splitmix64's finaliser): the random numbers of the synthetic
// volume depend on what they are for, not on the order they are drawn in, so any
// number of threads gives the same volume.
std::uint64_t Mix(std::uint64_t x)
{
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

double UnitRandom(std::uint64_t key)
{
  return static_cast<double>(Mix(key) >> 11) * 0x1.0p-53;
}
}

vtkSmartPointer<vtkImageData> UpsampleNearest(vtkImageData* source, double factor)
{
  vtkDataArray* sourceLabels = source->GetPointData()->GetScalars();
  int sourceDims[3];
  source->GetDimensions(sourceDims);
  int targetDims[3];
  double spacing[3];
  for (int axis = 0; axis < 3; ++axis)
  {
    targetDims[axis] = static_cast<int>(std::floor(sourceDims[axis] * factor));
    spacing[axis] = source->GetSpacing()[axis] / factor;
  }

  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(targetDims);
  image->SetSpacing(spacing);
  image->SetOrigin(source->GetOrigin());
  image->SetDirectionMatrix(source->GetDirectionMatrix());

  vtkSmartPointer<vtkDataArray> labels;
  labels.TakeReference(vtkDataArray::CreateDataArray(sourceLabels->GetDataType()));
  labels->SetName(sourceLabels->GetName() ? sourceLabels->GetName() : "labels");
  labels->SetNumberOfComponents(1);
  labels->SetNumberOfTuples(static_cast<vtkIdType>(targetDims[0]) * targetDims[1] * targetDims[2]);
  switch (sourceLabels->GetDataType())
  {
    vtkTemplateMacro(ResampleNearest(static_cast<const VTK_TT*>(sourceLabels->GetVoidPointer(0)),
      sourceDims, factor, static_cast<VTK_TT*>(labels->GetVoidPointer(0)), targetDims));
    default:
      return nullptr;
  }
  image->GetPointData()->SetScalars(labels);
  return image;
}

vtkSmartPointer<vtkImageData> MakeWarpedCells(
  const int dims[3], double cellSize, int labels, unsigned seed)
{
  // Random numbers by purpose: key = (seed, what, index).
  auto random = [seed](std::uint64_t what, std::uint64_t index)
  { return UnitRandom((std::uint64_t(seed) << 40) ^ (what << 36) ^ index); };

  // The warp moves a voxel along axis a by the sum of two waves in each other
  // coordinate: smooth, a cell wide at most, and tabulated per axis (no trigonometry per
  // voxel).
  std::array<std::array<std::vector<double>, 3>, 3> shift; // [moved axis][coordinate axis]
  const double amplitude = 0.35 * cellSize;
  const double largestShift = 4 * amplitude; // two coordinates, two waves each
  for (int a = 0; a < 3; ++a)
  {
    for (int b = 0; b < 3; ++b)
    {
      if (a == b)
      {
        continue;
      }
      shift[a][b].assign(dims[b], 0.0);
      for (int wave = 0; wave < 2; ++wave)
      {
        const std::uint64_t key = 8 * (3 * a + b) + wave;
        const double length = cellSize * (3.0 + 9.0 * random(0, key));
        const double phase = 2.0 * M_PI * random(1, key);
        const double height = amplitude * (0.5 + 0.5 * random(2, key));
        for (int i = 0; i < dims[b]; ++i)
        {
          shift[a][b][i] += height * std::sin(2.0 * M_PI * i / length + phase);
        }
      }
    }
  }

  // One seed per cell of the seed grid, which covers the warped image with a margin of
  // one cell, so that every voxel finds its nearest seed among the 27 cells around it.
  std::array<int, 3> low, count;
  for (int a = 0; a < 3; ++a)
  {
    low[a] = static_cast<int>(std::floor(-largestShift / cellSize)) - 1;
    count[a] = static_cast<int>(std::ceil((dims[a] + largestShift) / cellSize)) + 1 - low[a];
  }
  struct Seed
  {
    float X[3];
    std::uint16_t Label;
  };
  std::vector<Seed> seeds(std::size_t(count[0]) * count[1] * count[2]);
  for (std::size_t s = 0; s < seeds.size(); ++s)
  {
    const int cell[3] = { int(s % count[0]), int(s / count[0] % count[1]),
      int(s / count[0] / count[1]) };
    for (int a = 0; a < 3; ++a)
    {
      seeds[s].X[a] = static_cast<float>((cell[a] + low[a] + random(3 + a, s)) * cellSize);
    }
    seeds[s].Label =
      static_cast<std::uint16_t>(1 + std::min(labels - 1, int(random(6, s) * labels)));
  }

  auto values = vtkSmartPointer<vtkTypeUInt16Array>::New();
  values->SetName("labels");
  values->SetNumberOfValues(static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2]);
  std::uint16_t* out = values->GetPointer(0);
  vtkSMPTools::For(0, dims[2],
    [&](int firstLayer, int pastLayer)
    {
      for (int k = firstLayer; k < pastLayer; ++k)
      {
        for (int j = 0; j < dims[1]; ++j)
        {
          std::uint16_t* row = out + (std::size_t(k) * dims[1] + j) * dims[0];
          for (int i = 0; i < dims[0]; ++i)
          {
            const double p[3] = { i + shift[0][1][j] + shift[0][2][k],
              j + shift[1][2][k] + shift[1][0][i], k + shift[2][0][i] + shift[2][1][j] };
            int cell[3];
            for (int a = 0; a < 3; ++a)
            {
              cell[a] = static_cast<int>(std::floor(p[a] / cellSize)) - low[a];
            }
            float nearest = std::numeric_limits<float>::max();
            std::uint16_t label = 0;
            for (int dz = -1; dz <= 1; ++dz)
            {
              for (int dy = -1; dy <= 1; ++dy)
              {
                const Seed* line = seeds.data() +
                  (std::size_t(cell[2] + dz) * count[1] + (cell[1] + dy)) * count[0] + cell[0];
                for (int dx = -1; dx <= 1; ++dx)
                {
                  const Seed& s = line[dx];
                  const float x = s.X[0] - float(p[0]), y = s.X[1] - float(p[1]),
                              z = s.X[2] - float(p[2]);
                  const float distance = x * x + y * y + z * z;
                  if (distance < nearest)
                  {
                    nearest = distance;
                    label = s.Label;
                  }
                }
              }
            }
            row[i] = label;
          }
        }
      }
    });
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(dims[0], dims[1], dims[2]);
  image->GetPointData()->SetScalars(values);
  return image;
}

std::vector<double> TimeRepeats(const std::function<void()>& work, int repeats, int warmup)
{
  std::vector<double> seconds;
  for (int run = 0; run < warmup + repeats; ++run)
  {
    const auto start = std::chrono::steady_clock::now();
    work();
    const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
    if (run >= warmup)
    {
      seconds.push_back(elapsed.count());
    }
  }
  return seconds;
}

double Median(std::vector<double> values)
{
  std::sort(values.begin(), values.end());
  const std::size_t middle = values.size() / 2;
  return values.size() % 2 ? values[middle] : 0.5 * (values[middle - 1] + values[middle]);
}
