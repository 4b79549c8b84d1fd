#include "BenchmarkCommon.h"

#include "vtkAlgorithm.h"
#include "vtkMetaImageReader.h"
#include "vtkNIFTIImageReader.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkVersion.h"
#include "vtkXMLImageDataReader.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <fstream>
#include <iostream>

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
