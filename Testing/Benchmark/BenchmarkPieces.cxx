// BenchmarkPieces: the surface in pieces at scale (Documentation/Pieces.md, "Figures").
// A plain timing program, not a test. Two parts:
// - memory: AAL upsampled 2.5x (110 M voxels) meshed in one piece and 5.6x (1.25 G
//   voxels) with --memory-limit 8192, both smoothed 20 times and decimated by 90%, each
//   by m3c in a process of its own (peak resident memory from wait4); the outputs
//   checked against the contract (closure, BoundaryLabels, crossings);
// - ranks: the three filters on the 110 M voxel image (a .vti file each rank reads its
//   extent of) on 1 and on 2 MPI ranks of one thread each (mpiexec running this program
//   with --rank-run), the wall time of the pipeline and each rank's peak memory.
// Every figure is a first run of its process (page faults included), printed with its
// time per output triangle.
//
// Usage: BenchmarkPieces M3C [--skip-memory] [--skip-ranks] [--work DIR]
//        (mpiexec -np R BenchmarkPieces --rank-run IMAGE.vti, started by the ranks part)

#include "BenchmarkCommon.h"
#include "MeshChecks.h"
#include "vtkMultiMaterialDecimate.h"
#include "vtkMultiMaterialMarchingCubes.h"
#include "vtkMultiMaterialSmooth.h"

#include "vtkCommunicator.h"
#include "vtkMPIController.h"
#include "vtkMetaImageWriter.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkXMLImageDataReader.h"
#include "vtkXMLImageDataWriter.h"
#include "vtkXMLPolyDataReader.h"

#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace
{
using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

struct ChildRun
{
  bool Ok = false;
  double Seconds = 0.0;
  double PeakMiB = 0.0;
  std::string Output; // its stdout
};

// Runs `arguments` in a child process; its stdout, wall time and peak resident memory.
ChildRun RunChild(const std::vector<std::string>& arguments)
{
  int pipeEnds[2];
  if (pipe(pipeEnds) != 0)
  {
    return {};
  }
  const auto start = Clock::now();
  const pid_t pid = fork();
  if (pid == 0)
  {
    dup2(pipeEnds[1], STDOUT_FILENO);
    close(pipeEnds[0]);
    std::vector<char*> argv;
    for (const std::string& argument : arguments)
    {
      argv.push_back(const_cast<char*>(argument.c_str()));
    }
    argv.push_back(nullptr);
    execvp(argv[0], argv.data());
    _exit(127);
  }
  close(pipeEnds[1]);
  ChildRun run;
  char buffer[4096];
  ssize_t count;
  while ((count = read(pipeEnds[0], buffer, sizeof(buffer))) > 0)
  {
    run.Output.append(buffer, static_cast<std::size_t>(count));
  }
  close(pipeEnds[0]);
  int status = 0;
  struct rusage usage = {};
  wait4(pid, &status, 0, &usage);
  run.Seconds = SecondsSince(start);
  run.PeakMiB = usage.ru_maxrss / 1024.0;
  run.Ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  return run;
}

std::string LineWith(const std::string& text, const std::string& key)
{
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line))
  {
    if (line.find(key) != std::string::npos)
    {
      return line;
    }
  }
  return "";
}

// The contract of a written surface: closure, labels, no crossings.
std::string ContractOf(const std::string& path, vtkIdType& triangles)
{
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  triangles = reader->GetOutput()->GetNumberOfPolys();
  const auto report = mmtest::CheckInvariants(reader->GetOutput(), 0);
  return report.ok() ? "every invariant holds" : mmtest::Describe(report);
}

void RunMemoryPart(const std::string& m3c, const std::string& work, vtkImageData* aal)
{
  struct Case
  {
    const char* Name;
    double Factor;
    std::vector<std::string> Extra;
  };
  const Case cases[] = { { "AAL 2.5x (110 M voxels), in one piece", 2.5, {} },
    { "AAL 5.6x (1.25 G voxels), --memory-limit 8192", 5.6, { "--memory-limit", "8192" } } };
  for (const Case& c : cases)
  {
    const std::string image = work + "/aal-" + std::to_string(c.Factor) + ".mha";
    {
      auto upsampled = UpsampleNearest(aal, c.Factor);
      vtkNew<vtkMetaImageWriter> writer;
      writer->SetCompression(false);
      writer->SetFileName(image.c_str());
      writer->SetInputData(upsampled);
      writer->Write();
    }
    const std::string surface = work + "/surface.vtp";
    std::vector<std::string> arguments = { m3c, image, "-o", surface, "--smooth-iterations", "20",
      "--decimate", "0.9", "--check-closure" };
    arguments.insert(arguments.end(), c.Extra.begin(), c.Extra.end());
    const ChildRun run = RunChild(arguments);
    vtkIdType triangles = 0;
    const std::string contract = run.Ok ? ContractOf(surface, triangles) : "m3c failed";
    std::cout << c.Name << ": " << (run.Ok ? "ok" : "FAILED") << ", " << run.Seconds << " s, peak "
              << run.PeakMiB << " MiB, " << triangles << " triangles ("
              << 1e6 * run.Seconds / std::max<vtkIdType>(triangles, 1)
              << " us per output triangle); " << contract << "\n"
              << "  " << LineWith(run.Output, "decimated") << "\n"
              << "  " << LineWith(run.Output, "pieces") << "\n"
              << "  " << LineWith(run.Output, "closed") << "\n"
              << "  " << LineWith(run.Output, "time") << std::endl;
    std::remove(image.c_str());
    std::remove(surface.c_str());
  }
}

// One rank of the ranks part: the pipeline on its piece, one thread; rank 0 prints the
// slowest rank's wall time and the largest peak memory.
int RankRun(int argc, char* argv[])
{
  vtkNew<vtkMPIController> controller;
  controller->Initialize(&argc, &argv);
  vtkMultiProcessController::SetGlobalController(controller);
  vtkSMPTools::Initialize(1);
  // Each rank reads the extent its piece asks for, as ParaView's XML reader does.
  vtkNew<vtkXMLImageDataReader> reader;
  reader->SetFileName(argv[2]);
  vtkNew<vtkMultiMaterialMarchingCubes> extract;
  extract->SetInputConnection(reader->GetOutputPort());
  vtkNew<vtkMultiMaterialSmooth> smooth;
  smooth->SetInputConnection(extract->GetOutputPort());
  smooth->SetNumberOfIterations(20);
  vtkNew<vtkMultiMaterialDecimate> decimate;
  decimate->SetInputConnection(smooth->GetOutputPort());
  decimate->SetTargetReduction(0.9);
  // As m3c does in pieces: the extractor's and the smoother's outputs go once read.
  extract->SetReleaseDataFlag(true);
  smooth->SetReleaseDataFlag(true);
  controller->Barrier();
  const auto start = Clock::now();
  decimate->UpdatePiece(controller->GetLocalProcessId(), controller->GetNumberOfProcesses(), 0);
  const double local[2] = { SecondsSince(start), 0.0 };
  struct rusage usage = {};
  getrusage(RUSAGE_SELF, &usage);
  const double mine[2] = { local[0], usage.ru_maxrss / 1024.0 };
  double slowest[2];
  controller->Reduce(mine, slowest, 2, vtkCommunicator::MAX_OP, 0);

  const vtkIdType triangles = decimate->GetOutput()->GetNumberOfPolys();
  if (controller->GetLocalProcessId() == 0)
  {
    std::printf("ranks %d: %.2f s, peak %.0f MiB per rank, %lld triangles, reduction %.4f\n",
      controller->GetNumberOfProcesses(), slowest[0], slowest[1], static_cast<long long>(triangles),
      decimate->GetAchievedReduction());
  }
  controller->Finalize();
  return 0;
}

void RunRanksPart(const std::string& self, const std::string& work, vtkImageData* aal)
{
  const std::string image = work + "/aal-2.5.vti";
  {
    vtkNew<vtkXMLImageDataWriter> writer; // raw appended data: a rank reads its extent only
    writer->SetFileName(image.c_str());
    writer->SetInputData(UpsampleNearest(aal, 2.5));
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
    writer->SetCompressorTypeToNone();
    writer->Write();
  }
  double seconds[2] = {}, peak[2] = {};
  for (int ranks = 1; ranks <= 2; ++ranks)
  {
    const ChildRun run = RunChild({ "mpiexec", "--allow-run-as-root", "--oversubscribe", "-np",
      std::to_string(ranks), self, "--rank-run", image });
    const std::string line = LineWith(run.Output, "ranks ");
    std::cout << (run.Ok ? line : "ranks " + std::to_string(ranks) + ": FAILED") << std::endl;
    std::sscanf(line.c_str(), "ranks %*d: %lf s, peak %lf", &seconds[ranks - 1], &peak[ranks - 1]);
  }
  std::printf("2 ranks against 1, one thread each: %.2fx the wall time (target 0.6x), %.2fx "
              "the peak memory per rank (target 0.6x)\n",
    seconds[1] / seconds[0], peak[1] / peak[0]);
  std::remove(image.c_str());
}
}

int main(int argc, char* argv[])
{
  if (argc > 1 && std::strcmp(argv[1], "--rank-run") == 0)
  {
    return RankRun(argc, argv);
  }
  if (argc < 2)
  {
    std::cerr << "usage: BenchmarkPieces M3C [--skip-memory] [--skip-ranks] [--work DIR]\n";
    return 2;
  }
  m3c::KeepFreedMemory();
  const std::string m3c = argv[1];
  bool memory = true, ranks = true;
  std::string work = "/tmp";
  for (int i = 2; i < argc; ++i)
  {
    const std::string argument = argv[i];
    memory = memory && argument != "--skip-memory";
    ranks = ranks && argument != "--skip-ranks";
    if (argument == "--work" && i + 1 < argc)
    {
      work = argv[++i];
    }
  }
  const MachineInfo machine = GetMachineInfo();
  std::cout << "BenchmarkPieces: " << machine.CpuModel << ", " << machine.ProcessorCount
            << " cores, VTK " << machine.VTKVersion << std::endl;
  const auto aal = ReadLabelImage("/usr/share/mricron/templates/aal.nii.gz");
  if (memory)
  {
    RunMemoryPart(m3c, work, aal);
  }
  if (ranks)
  {
    char self[4096] = {};
    const ssize_t length = readlink("/proc/self/exe", self, sizeof(self) - 1);
    RunRanksPart(
      length > 0 ? std::string(self, static_cast<std::size_t>(length)) : argv[0], work, aal);
  }
  return 0;
}
