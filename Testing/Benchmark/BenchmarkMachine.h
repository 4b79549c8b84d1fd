// The machine a benchmark runs on (CPU, VTK, SMP backend and threads), shared by the
// benchmark programs.
#ifndef mmbench_BenchmarkMachine_h
#define mmbench_BenchmarkMachine_h

#include "vtkSMPTools.h"
#include "vtkVersion.h"

#include <unistd.h>

#include <fstream>
#include <string>

struct MachineInfo
{
  int ProcessorCount = 0;
  std::string CpuModel;
  std::string VTKVersion;
  std::string SMPBackend;
  int SMPThreads = 0;
};

inline MachineInfo GetMachineInfo()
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

#endif
