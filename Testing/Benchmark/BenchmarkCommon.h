// What the benchmark programs share: the machine description they print, reading a
// label image, and warm median timing.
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

/// Runs `work` warmup + repeats times and returns the repeats' wall times in seconds.
std::vector<double> TimeRepeats(const std::function<void()>& work, int repeats, int warmup);

/// The median of `values` (not empty).
double Median(std::vector<double> values);

#endif
