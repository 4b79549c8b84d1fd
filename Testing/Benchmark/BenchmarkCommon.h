// What the benchmark programs share: the machine description they print, reading a
// label image, the synthetic images of the benchmark set, and warm median timing.
#ifndef mmbench_BenchmarkCommon_h
#define mmbench_BenchmarkCommon_h

#include "KeepFreedMemory.h" // m3c::KeepFreedMemory, called by every benchmark
#include "vtkImageData.h"
#include "vtkSmartPointer.h"

#include <functional>
#include <string>
#include <vector>

struct MachineInfo
{
  int ProcessorCount = 0;
  std::string CpuModel;
  std::string VTKVersion;
  std::string SMPBackend;
  int SMPThreads = 0;
};

MachineInfo GetMachineInfo();

bool EndsWith(const std::string& text, const std::string& suffix);
std::string BaseName(const std::string& path);

/// NIfTI (.nii, .nii.gz, .hdr/.img), MetaImage (.mha, .mhd) or VTK XML (.vti); null
/// (with a message on stderr) when it cannot be read.
vtkSmartPointer<vtkImageData> ReadLabelImage(const std::string& path);

/// `source` upsampled by `factor` per axis, nearest neighbour (the 110 M voxel image of
/// the benchmark set is AAL upsampled 2.5x); null for a scalar type VTK does not list.
vtkSmartPointer<vtkImageData> UpsampleNearest(vtkImageData* source, double factor);

/// A junction-dense label volume of dims points (unsigned short labels): the Voronoi
/// cells of seeds jittered in a grid of `cellSize` voxels, under a smooth random warp,
/// each cell given one of the labels 1..labels at random, as segmentations of cells and
/// grains look. The same for a given `seed` on every machine and thread count; threaded.
vtkSmartPointer<vtkImageData> MakeWarpedCells(
  const int dims[3], double cellSize, int labels, unsigned seed);

/// Runs `work` warmup + repeats times and returns the repeats' wall times in seconds.
std::vector<double> TimeRepeats(const std::function<void()>& work, int repeats, int warmup);

/// The median of `values` (not empty).
double Median(std::vector<double> values);

#endif
