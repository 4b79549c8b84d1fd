// m3c: mesh a label image with vtkMultiMaterialMarchingCubes from the command line.
//
// Reads a segmented image, extracts the shared multi-material surface, writes it, and
// reports per-material figures. Failures end with one "m3c: error: ..." line on stderr and
// never leave a partial output file: everything is written to a temporary file next to
// the target and renamed over it only when complete.

#include "KeepFreedMemory.h"
#include "Screenshot.h"
#include "VtkMessageText.h"
#include "vtkMultiMaterialDecimate.h"
#include "vtkMultiMaterialImageReader.h"
#include "vtkMultiMaterialMarchingCubes.h"
#include "vtkMultiMaterialSmooth.h"

#include "MaterialClosure.h"
#include "MeshMeasures.h"
#include "VolumeMeshExport.h"

#include <vtkArrayDispatch.h>
#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkDataArrayRange.h>
#include <vtkErrorCode.h>
#include <vtkImageData.h>
#include <vtkLogger.h>
#include <vtkMatrix3x3.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataWriter.h>
#include <vtkSMPTools.h>
#include <vtkSTLWriter.h>
#include <vtkSmartPointer.h>
#include <vtkTypeInt64Array.h>
#include <vtkVersion.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <sys/stat.h>
#include <thread>
#include <type_traits>
#include <unistd.h>
#include <utility>
#include <vector>

#ifndef M3C_VERSION
#define M3C_VERSION "unknown"
#endif

namespace
{
constexpr int ExitFailure = 1;
constexpr int ExitUsage = 2;

const char* const UsageText =
  "usage: m3c INPUT -o OUTPUT [options]\n"
  "\n"
  "Mesh every material of a label image as one shared, closed surface with\n"
  "multi-material marching cubes (Wu & Sullivan 2003). Each triangle separates two\n"
  "materials; cell data BoundaryLabels names them. A 2D image (one dimension of size 1)\n"
  "gives line segments instead of triangles.\n"
  "\n"
  "  INPUT                  label image: .nii .nii.gz .mha .mhd .nrrd .vti\n"
  "  -o, --output OUTPUT    surface: .vtp (recommended) or .vtk keep BoundaryLabels\n"
  "                         and NodeType; .ply .stl .obj keep geometry only\n"
  "                         (.ply and .stl need a 3D image)\n"
  "  --background L         label of the surrounding material (default 0)\n"
  "  --priority a,b,...     labels that win ambiguous faces, first listed first\n"
  "                         (default: smaller label wins)\n"
  "  --labels a,b,...       mesh only these labels; the others count as background\n"
  "  --threads N            number of threads (0 or absent: all cores; at most the\n"
  "                         number of cores)\n"
  "  --smooth-iterations N  smooth the surface with N iterations (default 0: off;\n"
  "                         40 is the filter's default)\n"
  "  --smooth-method M      windowed-sinc (default, keeps volumes) or laplacian\n"
  "  --relaxation L         laplacian: step factor lambda in (0, 1] (default 0.5)\n"
  "  --pass-band K          windowed-sinc: pass band in (0, 2) (default 0.15)\n"
  "  --smooth-constraint D  how far a node may move: a distance, 'auto' (default:\n"
  "                         half the smallest voxel spacing) or 'none'\n"
  "  --decimate R           remove the fraction R (0 to 1) of the triangles with\n"
  "                         vtkMultiMaterialDecimate (default 0: off); materials stay\n"
  "                         closed, junction curves and corners stay\n"
  "  --max-error D          with --decimate: keep the surface within distance D of the\n"
  "                         undecimated one (world units; default no bound)\n"
  "  --decimate-method M    with --decimate: edge-collapse (default, quadric error) or\n"
  "                         vertex-removal (M3C's criteria; points never move)\n"
  "  --stats FILE.json      write per-material figures (triangles, area, enclosed\n"
  "                         volume, voxel count and volume, closed) as JSON\n"
  "  --export-tetgen F.smesh\n"
  "                         also write a TetGen piecewise-linear complex: a facet\n"
  "                         marker per material pair, a seed per material region\n"
  "                         (attribute = label), a hole per enclosed background\n"
  "                         region; mesh it with: tetgen -pA F.smesh\n"
  "  --export-medit F.mesh  the same triangles for medit/MMG (reference = marker)\n"
  "  --export-gmsh F.msh    the same triangles for Gmsh 2.2 (physical tag = marker)\n"
  "  --screenshot FILE.png  render the surface offscreen (1200 x 900, one colour per\n"
  "                         material; needs an X display, e.g. xvfb-run)\n"
  "  --cut-away             with --screenshot: leave out the half beyond the middle\n"
  "                         along x, showing the interfaces inside\n"
  "  -q, --quiet            print nothing but errors\n"
  "  -h, --help             show this help and exit\n"
  "  --version              show the version and exit\n"
  "\n"
  "Options take their value as the next argument or after '=' (--threads=4).\n"
  "Exit status: 0 success, 1 failure (unreadable input, meshing or writing error),\n"
  "2 usage error (bad option, option value or file extension).\n";

// ---- Errors ----------------------------------------------------------------------------

struct ToolError : std::runtime_error
{
  ToolError(int exitCode, const std::string& message)
    : std::runtime_error(message)
    , ExitCode(exitCode)
  {
  }
  int ExitCode;
};

[[noreturn]] void Fail(const std::string& message)
{
  throw ToolError(ExitFailure, message);
}

[[noreturn]] void UsageFail(const std::string& message)
{
  throw ToolError(ExitUsage, message + " (see m3c --help)");
}

std::string Quoted(const std::string& text)
{
  return "'" + text + "'";
}

std::string SystemError()
{
  return std::strerror(errno);
}

// Collects the error messages of one VTK object. Observing an event keeps VTK from
// printing it; warnings are observed only to silence them (e.g. the NIfTI reader's
// "SFormMatrix is flipped compared to QFormMatrix" on the mricron atlases).
class MessageCollector : public vtkCommand
{
public:
  static MessageCollector* New() { return new MessageCollector; }

  void Execute(vtkObject*, unsigned long eventId, void* callData) override
  {
    if (eventId == vtkCommand::ErrorEvent)
    {
      const std::string text =
        callData ? m3c::PlainMessage(static_cast<const char*>(callData)) : std::string();
      this->Errors.push_back(text.empty() ? std::string("unknown error") : text);
    }
  }

  void Watch(vtkObject* object)
  {
    object->AddObserver(vtkCommand::ErrorEvent, this);
    object->AddObserver(vtkCommand::WarningEvent, this);
  }

  std::vector<std::string> Errors;
};

// Replaces VTK's global output window: messages of objects without observers (executives,
// helpers inside readers) are kept for the error line instead of spamming the terminal.
class CapturingOutputWindow : public vtkOutputWindow
{
public:
  static CapturingOutputWindow* New();
  vtkTypeMacro(CapturingOutputWindow, vtkOutputWindow);

  void DisplayText(const char*) override {}
  void DisplayErrorText(const char* text) override
  {
    this->Errors.push_back(m3c::PlainMessage(text ? text : ""));
  }
  void DisplayWarningText(const char*) override {}
  void DisplayGenericWarningText(const char*) override {}
  void DisplayDebugText(const char*) override {}

  std::vector<std::string> Errors;

protected:
  CapturingOutputWindow() = default;
};
vtkStandardNewMacro(CapturingOutputWindow);

CapturingOutputWindow* GlobalOutputWindow = nullptr;

// The most specific message available: the object's own first error, else the first one
// that reached the global window (e.g. from an executive or a reader's helper).
std::string FirstError(const MessageCollector& collector, std::size_t globalErrorsBefore)
{
  if (!collector.Errors.empty())
  {
    return collector.Errors.front();
  }
  if (GlobalOutputWindow && GlobalOutputWindow->Errors.size() > globalErrorsBefore)
  {
    return GlobalOutputWindow->Errors[globalErrorsBefore];
  }
  return std::string();
}

// The executive's "Algorithm vtkX(0x...) returned failure for request: vtkInformation..."
// names no cause; a better message is used instead when it is all there is.
bool IsExecutiveFailure(const std::string& message)
{
  return message.rfind("Algorithm ", 0) == 0 &&
    message.find("returned failure for request") != std::string::npos;
}

// Some readers (MetaIO) print straight to std::cerr. While alive, this sends file
// descriptor 2 into a temporary file; FirstLine() ends the capture and tells what was
// printed.
class StderrCapture
{
public:
  StderrCapture()
  {
    std::fflush(stderr);
    std::cerr.flush();
    this->Capture = std::tmpfile();
    this->SavedDescriptor = this->Capture ? dup(STDERR_FILENO) : -1;
    if (this->SavedDescriptor < 0 || dup2(fileno(this->Capture), STDERR_FILENO) < 0)
    {
      this->Restore();
    }
  }
  ~StderrCapture() { this->Restore(); }
  StderrCapture(const StderrCapture&) = delete;
  StderrCapture& operator=(const StderrCapture&) = delete;

  // First non-empty printed line, for when VTK itself reported nothing.
  std::string FirstLine()
  {
    this->Restore();
    return this->FirstLineText;
  }

private:
  void Restore()
  {
    if (this->SavedDescriptor >= 0)
    {
      std::fflush(stderr);
      std::cerr.flush();
      dup2(this->SavedDescriptor, STDERR_FILENO);
      close(this->SavedDescriptor);
      this->SavedDescriptor = -1;
    }
    if (this->Capture)
    {
      std::rewind(this->Capture);
      char line[1024];
      while (this->FirstLineText.empty() && std::fgets(line, sizeof(line), this->Capture))
      {
        this->FirstLineText = m3c::PlainMessage(line);
      }
      std::fclose(this->Capture);
      this->Capture = nullptr;
    }
  }

  std::FILE* Capture = nullptr;
  int SavedDescriptor = -1;
  std::string FirstLineText;
};

// ---- Temporary output files ----------------------------------------------------------------

// Temporary files in flight, removed by the signal handler on Ctrl-C; fixed buffers
// because only async-signal-safe calls are allowed there.
constexpr int MaxTemporaryFiles = 8;
constexpr std::size_t MaxTemporaryPath = 4096;
char TemporaryPaths[MaxTemporaryFiles][MaxTemporaryPath];
volatile std::sig_atomic_t TemporaryInUse[MaxTemporaryFiles];

extern "C" void RemoveTemporariesAndExit(int signalNumber)
{
  for (int i = 0; i < MaxTemporaryFiles; ++i)
  {
    if (TemporaryInUse[i])
    {
      unlink(TemporaryPaths[i]);
    }
  }
  _exit(128 + signalNumber);
}

std::string DirectoryOf(const std::string& path)
{
  const std::size_t slash = path.find_last_of('/');
  if (slash == std::string::npos)
  {
    return ".";
  }
  return slash == 0 ? "/" : path.substr(0, slash);
}

std::string BaseNameOf(const std::string& path)
{
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// A file written under a temporary name in the target's directory (so rename() is atomic)
// and moved over the target by Commit(); removed if never committed.
class AtomicOutput
{
public:
  AtomicOutput(const std::string& target, const std::string& role)
    : Target(target)
    , Role(role)
  {
    struct stat info;
    if (stat(target.c_str(), &info) == 0 && S_ISDIR(info.st_mode))
    {
      Fail("cannot write " + role + " " + Quoted(target) + ": it is a directory");
    }
    // Ends in the target's extension too: some VTK writers (vtkPLYWriter) append their
    // extension to a name that lacks it, and would write a different file.
    const std::string name = BaseNameOf(target);
    const std::size_t dot = name.find_last_of('.');
    this->Temporary = DirectoryOf(target) + "/." + name + ".m3c-tmp-" +
      std::to_string(static_cast<long>(getpid())) +
      (dot == std::string::npos || dot == 0 ? std::string() : name.substr(dot));
    if (this->Temporary.size() >= MaxTemporaryPath)
    {
      Fail("cannot write " + role + " " + Quoted(target) + ": path too long");
    }
    // Creating it now finds an unwritable place before any expensive work. O_EXCL so a
    // planted symlink is not followed; a stale file of a dead run with our pid goes.
    int descriptor = open(this->Temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0666);
    if (descriptor < 0 && errno == EEXIST && unlink(this->Temporary.c_str()) == 0)
    {
      descriptor = open(this->Temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0666);
    }
    if (descriptor < 0)
    {
      Fail("cannot write " + role + " " + Quoted(target) + ": " + SystemError());
    }
    close(descriptor);
    for (int i = 0; i < MaxTemporaryFiles; ++i)
    {
      if (!TemporaryInUse[i])
      {
        std::strcpy(TemporaryPaths[i], this->Temporary.c_str());
        TemporaryInUse[i] = 1;
        this->Slot = i;
        break;
      }
    }
  }

  ~AtomicOutput()
  {
    if (!this->Committed)
    {
      unlink(this->Temporary.c_str());
    }
    if (this->Slot >= 0)
    {
      TemporaryInUse[this->Slot] = 0;
    }
  }

  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;

  const std::string& TemporaryPath() const { return this->Temporary; }

  void Commit()
  {
    if (std::rename(this->Temporary.c_str(), this->Target.c_str()) != 0)
    {
      Fail("cannot write " + this->Role + " " + Quoted(this->Target) + ": " + SystemError());
    }
    this->Committed = true;
  }

private:
  std::string Target;
  std::string Role;
  std::string Temporary;
  bool Committed = false;
  int Slot = -1;
};

// ---- Command line ------------------------------------------------------------------------

enum class OutputFormat
{
  XMLPolyData,
  LegacyVTK,
  PLY,
  STL,
  OBJ
};

// Volume-mesher inputs: the option that asks for each, and the extension it needs.
enum class VolumeMeshFormat
{
  TetGen,
  Medit,
  Gmsh
};

struct VolumeMeshOption
{
  const char* Name;
  const char* Extension;
  VolumeMeshFormat Format;
};

const VolumeMeshOption VolumeMeshOptions[] = {
  { "--export-tetgen", ".smesh", VolumeMeshFormat::TetGen },
  { "--export-medit", ".mesh", VolumeMeshFormat::Medit },
  { "--export-gmsh", ".msh", VolumeMeshFormat::Gmsh },
};

const VolumeMeshOption* FindVolumeMeshOption(const std::string& name)
{
  for (const VolumeMeshOption& option : VolumeMeshOptions)
  {
    if (name == option.Name)
    {
      return &option;
    }
  }
  return nullptr;
}

struct VolumeMeshExport
{
  std::string Option;
  std::string Path;
  VolumeMeshFormat Format;
};

struct Options
{
  std::string Input;
  std::string Output;
  std::string StatsPath;
  std::string ScreenshotPath;
  m3c::ScreenshotOptions Screenshot;
  long long Background = 0;
  std::vector<long long> Priority;
  std::vector<long long> Labels;
  std::vector<VolumeMeshExport> VolumeMeshExports;
  int Threads = 0;
  int SmoothIterations = 0;
  int SmoothMethod = vtkMultiMaterialSmooth::WINDOWED_SINC;
  double Relaxation = 0.5;
  double PassBand = 0.15;
  double SmoothConstraint = 0.0; // 0: automatic, < 0: none
  double Decimate = 0.0;         // fraction of the triangles to remove; 0: no decimation
  double MaxError = -1.0;        // negative: no bound
  int DecimateMethod = vtkMultiMaterialDecimate::EDGE_COLLAPSE;
  bool DecimateOptionsGiven = false; // --max-error or --decimate-method
  bool Quiet = false;
  OutputFormat Writer = OutputFormat::XMLPolyData;
};

std::string LowerCase(std::string text)
{
  std::transform(text.begin(), text.end(), text.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

bool EndsWith(const std::string& text, const std::string& suffix)
{
  return text.size() > suffix.size() &&
    text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

OutputFormat OutputFormatOf(const std::string& path)
{
  const std::string name = LowerCase(BaseNameOf(path));
  if (EndsWith(name, ".vtp"))
  {
    return OutputFormat::XMLPolyData;
  }
  if (EndsWith(name, ".vtk"))
  {
    return OutputFormat::LegacyVTK;
  }
  if (EndsWith(name, ".ply"))
  {
    return OutputFormat::PLY;
  }
  if (EndsWith(name, ".stl"))
  {
    return OutputFormat::STL;
  }
  if (EndsWith(name, ".obj"))
  {
    return OutputFormat::OBJ;
  }
  UsageFail(
    "unknown output extension of " + Quoted(path) + "; expected .vtp, .vtk, .ply, .stl or .obj");
}

long long ParseInteger(const std::string& text, const std::string& option)
{
  if (text.empty())
  {
    UsageFail("empty value for " + option);
  }
  errno = 0;
  char* end = nullptr;
  const long long value = std::strtoll(text.c_str(), &end, 10);
  if (end == text.c_str() || *end != '\0' || std::isspace(static_cast<unsigned char>(text[0])))
  {
    UsageFail(Quoted(text) + " is not an integer (" + option + ")");
  }
  if (errno == ERANGE)
  {
    UsageFail(Quoted(text) + " is out of range (" + option + ")");
  }
  return value;
}

// "a,b,c" -> labels; duplicates are dropped, keeping the first (it decides priority).
// A finite number in (low, high), or (low, high] when the top is allowed; `range` says
// which in the error message.
// A `low` for ParseReal that lets 0 in (ParseReal's low bound is exclusive).
const double ZeroAllowed = std::nextafter(0.0, -1.0);

double ParseReal(const std::string& text, const std::string& option, double low, double high,
  bool highAllowed, const std::string& range)
{
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  const bool inside = value > low && (value < high || (highAllowed && value == high));
  if (text.empty() || *end != '\0' || !std::isfinite(value) || !inside)
  {
    UsageFail(option + " must be " + range + ", not " + Quoted(text));
  }
  return value;
}

std::vector<long long> ParseLabelList(const std::string& text, const std::string& option)
{
  std::vector<long long> labels;
  std::set<long long> seen;
  std::size_t begin = 0;
  while (true)
  {
    const std::size_t comma = text.find(',', begin);
    const std::string item =
      text.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin);
    if (item.empty())
    {
      UsageFail("empty item in the label list " + Quoted(text) + " (" + option + ")");
    }
    const long long label = ParseInteger(item, option);
    if (seen.insert(label).second)
    {
      labels.push_back(label);
    }
    if (comma == std::string::npos)
    {
      break;
    }
    begin = comma + 1;
  }
  return labels;
}

std::string JoinLabels(const std::vector<long long>& labels)
{
  std::string text;
  for (std::size_t i = 0; i < labels.size(); ++i)
  {
    text += (i ? ", " : "") + std::to_string(labels[i]);
  }
  return text;
}

// Returns false when --help or --version was handled (exit 0).
bool ParseCommandLine(int argc, char* argv[], Options& options)
{
  bool optionsEnded = false;
  bool haveOutput = false;
  bool haveInput = false;
  for (int i = 1; i < argc; ++i)
  {
    std::string argument = argv[i];
    if (optionsEnded || argument.empty() || argument[0] != '-' || argument == "-")
    {
      if (haveInput)
      {
        UsageFail(
          "more than one input given (" + Quoted(options.Input) + " and " + Quoted(argument) + ")");
      }
      options.Input = argument;
      haveInput = true;
      continue;
    }
    if (argument == "--")
    {
      optionsEnded = true;
      continue;
    }

    // "--name=value" or "--name value".
    std::string name = argument;
    std::string value;
    bool inlineValue = false;
    const std::size_t equals = argument.find('=');
    if (argument.compare(0, 2, "--") == 0 && equals != std::string::npos)
    {
      name = argument.substr(0, equals);
      value = argument.substr(equals + 1);
      inlineValue = true;
    }
    auto takeValue = [&]() -> std::string
    {
      if (inlineValue)
      {
        return value;
      }
      if (i + 1 >= argc)
      {
        UsageFail("option " + name + " needs a value");
      }
      return argv[++i];
    };
    auto refuseValue = [&]()
    {
      if (inlineValue)
      {
        UsageFail("option " + name + " takes no value");
      }
    };

    if (name == "-h" || name == "--help")
    {
      refuseValue();
      std::cout << UsageText;
      return false;
    }
    if (name == "--version")
    {
      refuseValue();
      std::cout << "m3c " << M3C_VERSION << " (VTK " << vtkVersion::GetVTKVersion() << ")\n";
      return false;
    }
    if (name == "-q" || name == "--quiet")
    {
      refuseValue();
      options.Quiet = true;
    }
    else if (name == "-o" || name == "--output")
    {
      options.Output = takeValue();
      if (options.Output.empty())
      {
        UsageFail("empty output file name");
      }
      haveOutput = true;
    }
    else if (name == "--background")
    {
      options.Background = ParseInteger(takeValue(), name);
    }
    else if (name == "--priority")
    {
      options.Priority = ParseLabelList(takeValue(), name);
    }
    else if (name == "--labels")
    {
      options.Labels = ParseLabelList(takeValue(), name);
    }
    else if (name == "--threads")
    {
      const long long threads = ParseInteger(takeValue(), name);
      if (threads < 0 || threads > 65536)
      {
        UsageFail("--threads must be between 0 and 65536, not " + std::to_string(threads));
      }
      options.Threads = static_cast<int>(threads);
    }
    else if (name == "--smooth-iterations")
    {
      const long long iterations = ParseInteger(takeValue(), name);
      if (iterations < 0 || iterations > 100000)
      {
        UsageFail(
          "--smooth-iterations must be between 0 and 100000, not " + std::to_string(iterations));
      }
      options.SmoothIterations = static_cast<int>(iterations);
    }
    else if (name == "--smooth-method")
    {
      const std::string method = takeValue();
      if (method != "windowed-sinc" && method != "laplacian")
      {
        UsageFail("--smooth-method must be windowed-sinc or laplacian, not " + Quoted(method));
      }
      options.SmoothMethod = method == "laplacian" ? vtkMultiMaterialSmooth::LAPLACIAN
                                                   : vtkMultiMaterialSmooth::WINDOWED_SINC;
    }
    else if (name == "--relaxation")
    {
      options.Relaxation = ParseReal(takeValue(), name, 0.0, 1.0, true, "a number in (0, 1]");
    }
    else if (name == "--pass-band")
    {
      options.PassBand = ParseReal(takeValue(), name, 0.0, 2.0, false, "a number in (0, 2)");
    }
    else if (name == "--smooth-constraint")
    {
      const std::string value = takeValue();
      options.SmoothConstraint = value == "auto" ? 0.0
        : value == "none"
        ? -1.0
        : ParseReal(value, name, 0.0, HUGE_VAL, false, "a positive distance, auto or none");
    }
    else if (name == "--decimate")
    {
      options.Decimate = ParseReal(takeValue(), name, ZeroAllowed, 1.0, true, "a number in [0, 1]");
    }
    else if (name == "--max-error")
    {
      options.MaxError =
        ParseReal(takeValue(), name, ZeroAllowed, HUGE_VAL, false, "a distance >= 0");
      options.DecimateOptionsGiven = true;
    }
    else if (name == "--decimate-method")
    {
      const std::string method = takeValue();
      options.DecimateOptionsGiven = true;
      if (method == "edge-collapse")
      {
        options.DecimateMethod = vtkMultiMaterialDecimate::EDGE_COLLAPSE;
      }
      else if (method == "vertex-removal")
      {
        options.DecimateMethod = vtkMultiMaterialDecimate::VERTEX_REMOVAL;
      }
      else
      {
        UsageFail(
          "--decimate-method must be edge-collapse or vertex-removal, not " + Quoted(method));
      }
    }
    else if (name == "--stats")
    {
      options.StatsPath = takeValue();
      if (options.StatsPath.empty())
      {
        UsageFail("empty --stats file name");
      }
    }
    else if (const VolumeMeshOption* volumeMesh = FindVolumeMeshOption(name))
    {
      const std::string path = takeValue();
      if (!EndsWith(LowerCase(BaseNameOf(path)), volumeMesh->Extension))
      {
        UsageFail(
          name + " needs a file name ending in " + volumeMesh->Extension + ", not " + Quoted(path));
      }
      options.VolumeMeshExports.push_back({ name, path, volumeMesh->Format });
    }
    else if (name == "--screenshot")
    {
      options.ScreenshotPath = takeValue();
      if (!EndsWith(LowerCase(BaseNameOf(options.ScreenshotPath)), ".png"))
      {
        UsageFail("--screenshot writes .png files, not " + Quoted(options.ScreenshotPath));
      }
    }
    else if (name == "--cut-away")
    {
      refuseValue();
      options.Screenshot.CutAway = true;
    }
    else
    {
      UsageFail("unknown option " + Quoted(name));
    }
  }

  if (!haveInput)
  {
    UsageFail("no input image given");
  }
  if (!haveOutput)
  {
    UsageFail("no output file given (-o OUTPUT)");
  }
  if (std::find(options.Labels.begin(), options.Labels.end(), options.Background) !=
    options.Labels.end())
  {
    UsageFail("--labels lists the background label " + std::to_string(options.Background));
  }
  if (!options.StatsPath.empty() && options.StatsPath == options.Output)
  {
    UsageFail("--stats and -o name the same file " + Quoted(options.Output));
  }
  if (options.DecimateOptionsGiven && options.Decimate == 0.0)
  {
    UsageFail("--max-error and --decimate-method need --decimate R with R > 0");
  }
  std::set<std::string> targets = { options.Output, options.StatsPath, options.ScreenshotPath };
  for (const VolumeMeshExport& volumeExport : options.VolumeMeshExports)
  {
    if (!targets.insert(volumeExport.Path).second)
    {
      UsageFail(
        volumeExport.Option + " names a file written already: " + Quoted(volumeExport.Path));
    }
  }
  if (options.Screenshot.CutAway && options.ScreenshotPath.empty())
  {
    UsageFail("--cut-away needs --screenshot");
  }
  if (!options.ScreenshotPath.empty() &&
    (options.ScreenshotPath == options.Output || options.ScreenshotPath == options.StatsPath))
  {
    UsageFail("--screenshot names the same file as -o or --stats");
  }
  if (!vtkMultiMaterialImageReader::GetFormatName(options.Input.c_str()))
  {
    UsageFail("unknown input extension of " + Quoted(options.Input) + "; expected " +
      vtkMultiMaterialImageReader::GetExtensionList());
  }
  options.Writer = OutputFormatOf(options.Output);
  return true;
}

// ---- Progress ------------------------------------------------------------------------------

// A bar on stderr redrawn in place; only when stderr is a terminal.
class ProgressBar
{
public:
  void Update(double fraction)
  {
    const int percent = static_cast<int>(std::clamp(fraction, 0.0, 1.0) * 100.0);
    if (percent == this->LastPercent)
    {
      return;
    }
    this->LastPercent = percent;
    constexpr int width = 40;
    const int filled = percent * width / 100;
    std::fprintf(stderr, "\rmeshing [%s%s] %3d%%", std::string(filled, '#').c_str(),
      std::string(width - filled, '.').c_str(), percent);
    std::fflush(stderr);
    this->Drawn = true;
  }

  void Finish()
  {
    if (this->Drawn)
    {
      this->Update(1.0);
      std::fputc('\n', stderr);
      this->Drawn = false;
    }
  }

  // Wipes an unfinished bar so an error line starts clean.
  void Abandon()
  {
    if (this->Drawn)
    {
      std::fputs("\r\033[K", stderr);
      this->Drawn = false;
    }
  }

private:
  int LastPercent = -1;
  bool Drawn = false;
};

// Global so the error handler in main() can still wipe it after Run() unwound.
ProgressBar TheProgressBar;
ProgressBar* ActiveProgressBar = nullptr;

// One pipeline step's part of the progress bar: [From, From + Share).
struct ProgressSpan
{
  ProgressBar* Bar;
  double From;
  double Share;
};

void OnProgress(vtkObject*, unsigned long, void* clientData, void* callData)
{
  const auto* span = static_cast<const ProgressSpan*>(clientData);
  if (callData && span->Bar)
  {
    span->Bar->Update(span->From + span->Share * *static_cast<double*>(callData));
  }
}

// ---- Array access --------------------------------------------------------------------------

// Copies any numeric array into a flat vector of T (components interleaved).
template <typename T>
struct FlattenWorker
{
  std::vector<T>* Values;

  template <typename ArrayT>
  void operator()(ArrayT* array)
  {
    const auto range = vtk::DataArrayValueRange(array);
    this->Values->resize(range.size());
    std::transform(range.cbegin(), range.cend(), this->Values->begin(),
      [](auto value) { return static_cast<T>(value); });
  }
};

template <typename T>
std::vector<T> Flatten(vtkDataArray* array)
{
  std::vector<T> values;
  FlattenWorker<T> worker{ &values };
  if (!vtkArrayDispatch::Dispatch::Execute(array, worker))
  {
    worker(array);
  }
  return values;
}

// Counts grid points per label in one pass; runs of equal labels touch the map once.
struct LabelCountWorker
{
  std::map<long long, std::size_t>* Counts;

  template <typename ArrayT>
  void operator()(ArrayT* array)
  {
    const auto range = vtk::DataArrayValueRange<1>(array);
    auto it = range.cbegin();
    while (it != range.cend())
    {
      const long long label = static_cast<long long>(*it);
      std::size_t run = 0;
      while (it != range.cend() && static_cast<long long>(*it) == label)
      {
        ++run;
        ++it;
      }
      (*this->Counts)[label] += run;
    }
  }
};

std::map<long long, std::size_t> CountLabels(vtkDataArray* scalars)
{
  std::map<long long, std::size_t> counts;
  LabelCountWorker worker{ &counts };
  if (!vtkArrayDispatch::Dispatch::Execute(scalars, worker))
  {
    worker(scalars);
  }
  return counts;
}

// Point ids of cells that must all have cellSize points; empty when one does not.
std::vector<long long> CellPointIds(vtkCellArray* cells, int cellSize)
{
  const vtkIdType numCells = cells->GetNumberOfCells();
  for (vtkIdType c = 0; c < numCells; ++c)
  {
    if (cells->GetCellSize(c) != cellSize)
    {
      return {};
    }
  }
  static_assert(std::is_same<vtkTypeInt64, long long>::value, "vtkTypeInt64 is long long");
  if (cells->IsStorage64Bit())
  {
    const vtkTypeInt64* ids = cells->GetConnectivityArray64()->GetPointer(0);
    return std::vector<long long>(ids, ids + cells->GetNumberOfConnectivityIds());
  }
  return Flatten<long long>(cells->GetConnectivityArray());
}

// ---- JSON ----------------------------------------------------------------------------------

// Escapes for a JSON string; bytes that are not valid UTF-8 become U+FFFD so the file
// always parses.
std::string JsonString(const std::string& text)
{
  std::string out = "\"";
  const std::size_t size = text.size();
  for (std::size_t i = 0; i < size;)
  {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c == '"' || c == '\\')
    {
      out += '\\';
      out += static_cast<char>(c);
      ++i;
    }
    else if (c < 0x20)
    {
      char escaped[8];
      std::snprintf(escaped, sizeof(escaped), "\\u%04x", c);
      out += escaped;
      ++i;
    }
    else if (c < 0x80)
    {
      out += static_cast<char>(c);
      ++i;
    }
    else
    {
      const std::size_t length = c >= 0xf0 ? 4 : c >= 0xe0 ? 3 : c >= 0xc2 ? 2 : 0;
      bool valid = length > 0 && c < 0xf5 && i + length <= size;
      for (std::size_t k = 1; valid && k < length; ++k)
      {
        valid = (static_cast<unsigned char>(text[i + k]) & 0xc0) == 0x80;
      }
      if (valid)
      {
        out.append(text, i, length);
        i += length;
      }
      else
      {
        out += "\\ufffd";
        ++i;
      }
    }
  }
  return out + "\"";
}

std::string JsonNumber(double value)
{
  if (!std::isfinite(value))
  {
    return "null";
  }
  char text[32];
  std::snprintf(text, sizeof(text), "%.12g", value);
  return text;
}

template <typename T>
std::string JsonArray(const T* values, int count)
{
  std::string text = "[";
  for (int i = 0; i < count; ++i)
  {
    if (i)
    {
      text += ", ";
    }
    if constexpr (std::is_floating_point<T>::value)
    {
      text += JsonNumber(values[i]);
    }
    else
    {
      text += std::to_string(values[i]);
    }
  }
  return text + "]";
}

// ---- Pipeline stages -------------------------------------------------------------------------

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// vtkMultiMaterialImageReader checks the headers VTK 9.1's readers crash or hang on.
vtkSmartPointer<vtkImageData> ReadImage(const Options& options)
{
  vtkNew<vtkMultiMaterialImageReader> reader;
  reader->SetFileName(options.Input.c_str());
  vtkNew<MessageCollector> messages;
  messages->Watch(reader);
  const std::size_t globalErrorsBefore = GlobalOutputWindow->Errors.size();
  std::string printed;
  {
    StderrCapture capture;
    reader->Update();
    printed = capture.FirstLine();
  }
  vtkSmartPointer<vtkImageData> image = reader->GetOutput();
  std::string problem = FirstError(*messages, globalErrorsBefore);
  if (IsExecutiveFailure(problem))
  {
    problem.clear(); // says only that the reader failed, and dumps a vtkInformation
  }
  if (!problem.empty())
  {
    Fail(problem);
  }
  // MetaIO reports some failures only by printing, and still returns an image; treat
  // anything a reader prints as a failure rather than mesh garbage.
  if (!printed.empty() || reader->GetErrorCode() != 0 || !image ||
    image->GetNumberOfPoints() == 0)
  {
    const std::string reason = !printed.empty()
      ? printed
      : std::string("not a valid ") +
        vtkMultiMaterialImageReader::GetFormatName(options.Input.c_str()) + " file";
    Fail("cannot read input " + Quoted(options.Input) + ": " + reason);
  }
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  if (!scalars)
  {
    Fail("input " + Quoted(options.Input) + " has no scalar values");
  }
  if (scalars->GetNumberOfComponents() != 1)
  {
    Fail("input " + Quoted(options.Input) + " has " +
      std::to_string(scalars->GetNumberOfComponents()) +
      " components per voxel; a label image has 1");
  }
  return image;
}

struct MeshResult
{
  vtkSmartPointer<vtkPolyData> Surface;
  int CellSize = 3; // 3 triangles, 2 segments
  std::vector<long long> CellPoints;
  std::vector<long long> BoundaryLabels;
  double AchievedReduction = -1.0; // after --decimate
};

MeshResult Mesh(vtkImageData* image, const Options& options)
{
  vtkNew<vtkMultiMaterialMarchingCubes> filter;
  filter->SetInputData(image);
  filter->SetBackgroundLabel(options.Background);
  filter->SetNumberOfPriorityLabels(static_cast<int>(options.Priority.size()));
  for (std::size_t i = 0; i < options.Priority.size(); ++i)
  {
    filter->SetPriorityLabel(static_cast<int>(i), options.Priority[i]);
  }
  filter->SetNumberOfSelectedLabels(static_cast<int>(options.Labels.size()));
  for (std::size_t i = 0; i < options.Labels.size(); ++i)
  {
    filter->SetSelectedLabel(static_cast<int>(i), options.Labels[i]);
  }

  vtkNew<vtkMultiMaterialSmooth> smooth;
  smooth->SetInputConnection(filter->GetOutputPort());
  smooth->SetNumberOfIterations(options.SmoothIterations);
  smooth->SetSmoothingMethod(options.SmoothMethod);
  smooth->SetRelaxationFactor(options.Relaxation);
  smooth->SetPassBand(options.PassBand);
  smooth->SetConstrainMotion(options.SmoothConstraint >= 0.0);
  smooth->SetConstraintDistance(std::max(options.SmoothConstraint, 0.0));
  // The steps of the pipeline, each with its share of the progress bar.
  std::vector<std::pair<vtkPolyDataAlgorithm*, double>> steps{ { filter, 1.0 } };
  if (options.SmoothIterations > 0)
  {
    steps = { { filter, 0.4 }, { smooth, 0.6 } };
  }
  vtkNew<vtkMultiMaterialDecimate> decimate;
  if (options.Decimate > 0.0)
  {
    decimate->SetInputConnection(steps.back().first->GetOutputPort());
    decimate->SetDecimationMethod(options.DecimateMethod);
    decimate->SetTargetReduction(options.Decimate);
    if (options.MaxError >= 0.0)
    {
      decimate->SetMaximumError(options.MaxError);
    }
    for (auto& step : steps)
    {
      step.second *= 0.5;
    }
    steps.push_back({ decimate, 0.5 });
  }

  vtkNew<MessageCollector> messages;
  const std::size_t globalErrorsBefore = GlobalOutputWindow->Errors.size();
  std::vector<ProgressSpan> spans;
  spans.reserve(steps.size());
  std::vector<vtkSmartPointer<vtkCallbackCommand>> progress;
  double done = 0.0;
  for (const auto& [step, share] : steps)
  {
    messages->Watch(step);
    spans.push_back({ ActiveProgressBar, done, share });
    done += share;
    if (ActiveProgressBar)
    {
      progress.push_back(vtkSmartPointer<vtkCallbackCommand>::New());
      progress.back()->SetCallback(OnProgress);
      progress.back()->SetClientData(&spans.back());
      step->AddObserver(vtkCommand::ProgressEvent, progress.back());
    }
  }

  vtkPolyDataAlgorithm* last = steps.back().first;
  last->Update();

  std::string problem = FirstError(*messages, globalErrorsBefore);
  bool failed = !problem.empty();
  for (const auto& step : steps)
  {
    failed = failed || step.first->GetErrorCode() != 0;
  }
  if (IsExecutiveFailure(problem))
  {
    problem.clear();
  }
  if (ActiveProgressBar)
  {
    if (failed)
    {
      ActiveProgressBar->Abandon();
    }
    else
    {
      ActiveProgressBar->Finish();
    }
  }
  if (failed)
  {
    Fail("cannot mesh " + Quoted(options.Input) + ": " +
      (problem.empty() ? std::string("the filter failed") : problem));
  }

  MeshResult result;
  result.Surface = last->GetOutput();
  vtkPolyData* surface = result.Surface;
  if (surface->GetNumberOfPolys() > 0)
  {
    result.CellSize = 3;
  }
  else if (surface->GetNumberOfLines() > 0)
  {
    result.CellSize = 2;
  }
  else
  {
    const auto counts = CountLabels(image->GetPointData()->GetScalars());
    const bool onlyBackground = counts.size() == 1 && counts.begin()->first == options.Background;
    if (!options.Labels.empty())
    {
      Fail("no surface: none of the labels " + JoinLabels(options.Labels) +
        " given with --labels occurs in " + Quoted(options.Input));
    }
    Fail(std::string("no surface: ") +
      (onlyBackground ? "every voxel of " + Quoted(options.Input) + " is background (label " +
            std::to_string(options.Background) + ")"
                      : "the image has no boundary between materials"));
  }

  vtkCellArray* cells = result.CellSize == 3 ? surface->GetPolys() : surface->GetLines();
  result.CellPoints = CellPointIds(cells, result.CellSize);
  vtkDataArray* labels = surface->GetCellData()->GetArray("BoundaryLabels");
  if (result.CellPoints.empty() || !labels || labels->GetNumberOfComponents() != 2 ||
    labels->GetNumberOfTuples() != cells->GetNumberOfCells() ||
    surface->GetNumberOfCells() != cells->GetNumberOfCells())
  {
    Fail(std::string("the filter's output breaks its contract (") +
      (result.CellPoints.empty()
          ? "cells other than " + std::string(result.CellSize == 3 ? "triangles" : "segments")
          : "no 2-component BoundaryLabels per cell") +
      ")");
  }
  result.BoundaryLabels = Flatten<long long>(labels);
  if (options.Decimate > 0.0)
  {
    result.AchievedReduction = decimate->GetAchievedReduction();
  }
  return result;
}

struct MaterialFigures
{
  m3c::MaterialMeasure Measure{};
  std::size_t UnmatchedEdges = 0;
  std::size_t Voxels = 0;
};

struct Analysis
{
  std::vector<MaterialFigures> Materials;
  std::size_t ClosedCount = 0;
  std::vector<long long> OpenLabels;
  std::vector<long long> MissingSelectedLabels;
  double VoxelVolume = 0.0;
  double Seconds = 0.0;
};

// Flat axis of a 2D image (the first of size 1), or -1 for 3D.
int FlatAxisOf(vtkImageData* image)
{
  int dims[3];
  image->GetDimensions(dims);
  for (int axis = 0; axis < 3; ++axis)
  {
    if (dims[axis] == 1)
    {
      return axis;
    }
  }
  return -1;
}

Analysis Analyse(vtkImageData* image, const MeshResult& mesh, const Options& options, bool measure)
{
  const auto start = Clock::now();
  Analysis analysis;
  const std::size_t numCells = mesh.CellPoints.size() / mesh.CellSize;
  const auto unmatched = m3c::CountUnmatchedEdges(mesh.CellPoints.data(), mesh.CellSize, numCells,
    mesh.BoundaryLabels.data(), options.Background);

  std::vector<m3c::MaterialMeasure> measures;
  std::map<long long, std::size_t> voxelCounts;
  double spacing[3];
  image->GetSpacing(spacing);
  const int flatAxis = FlatAxisOf(image);
  analysis.VoxelVolume = 1.0;
  for (int axis = 0; axis < 3; ++axis)
  {
    if (axis != flatAxis)
    {
      analysis.VoxelVolume *= std::fabs(spacing[axis]);
    }
  }
  if (measure)
  {
    vtkPoints* points = mesh.Surface->GetPoints();
    const std::vector<double> coordinates = Flatten<double>(points->GetData());
    double planeNormal[3] = { 0.0, 0.0, 1.0 };
    if (flatAxis >= 0)
    {
      // The flat axis' positive direction in world coordinates: a column of the direction.
      vtkMatrix3x3* direction = image->GetDirectionMatrix();
      for (int row = 0; row < 3; ++row)
      {
        planeNormal[row] = direction->GetElement(row, flatAxis);
      }
    }
    try
    {
      measures = m3c::MeasureMaterials(coordinates.data(),
        static_cast<std::size_t>(points->GetNumberOfPoints()), mesh.CellPoints.data(),
        mesh.CellSize, numCells, mesh.BoundaryLabels.data(), options.Background, planeNormal);
    }
    catch (const std::exception& exception)
    {
      Fail(std::string("cannot measure the surface: ") + exception.what());
    }
    voxelCounts = CountLabels(image->GetPointData()->GetScalars());
  }

  for (const auto& labelAndCount : unmatched)
  {
    MaterialFigures figures;
    figures.Measure.label = labelAndCount.first;
    figures.UnmatchedEdges = labelAndCount.second;
    const auto measured = std::find_if(measures.begin(), measures.end(),
      [&](const m3c::MaterialMeasure& m) { return m.label == labelAndCount.first; });
    if (measured != measures.end())
    {
      figures.Measure = *measured;
    }
    const auto voxels = voxelCounts.find(labelAndCount.first);
    figures.Voxels = voxels == voxelCounts.end() ? 0 : voxels->second;
    if (figures.UnmatchedEdges == 0)
    {
      ++analysis.ClosedCount;
    }
    else
    {
      analysis.OpenLabels.push_back(figures.Measure.label);
    }
    analysis.Materials.push_back(figures);
  }
  for (const long long label : options.Labels)
  {
    if (std::none_of(unmatched.begin(), unmatched.end(),
          [&](const std::pair<long long, std::size_t>& entry) { return entry.first == label; }))
    {
      analysis.MissingSelectedLabels.push_back(label);
    }
  }
  analysis.Seconds = SecondsSince(start);
  return analysis;
}

// Writes bytes to path, reporting every failure, including the "disk full" that only
// fclose() may see.
void SaveBytes(const std::string& path, const std::string& bytes, const std::string& what)
{
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (!file)
  {
    Fail("cannot write " + what + ": " + SystemError());
  }
  errno = 0;
  bool ok = std::fwrite(bytes.data(), 1, bytes.size(), file) == bytes.size();
  ok = std::fflush(file) == 0 && ok;
  const int writeErrno = errno;
  ok = std::fclose(file) == 0 && ok;
  if (!ok)
  {
    errno = writeErrno ? writeErrno : errno;
    Fail("cannot write " + what + ": " + (errno ? SystemError() : std::string("write failed")));
  }
}

// Wavefront OBJ text, written here rather than by vtkOBJWriter, which does not notice a
// failed write (a full disk gives a truncated file and success).
std::string ObjText(vtkPolyData* surface, const MeshResult& mesh)
{
  const std::vector<double> xyz = Flatten<double>(surface->GetPoints()->GetData());
  std::string text = "# m3c " M3C_VERSION " multi-material surface\n";
  text.reserve(xyz.size() * 12 + mesh.CellPoints.size() * 8);
  char line[160];
  for (std::size_t i = 0; i + 2 < xyz.size(); i += 3)
  {
    // %.9g keeps a float exactly.
    const int length =
      std::snprintf(line, sizeof(line), "v %.9g %.9g %.9g\n", xyz[i], xyz[i + 1], xyz[i + 2]);
    text.append(line, static_cast<std::size_t>(length));
  }
  const char keyword = mesh.CellSize == 3 ? 'f' : 'l';
  for (std::size_t i = 0; i < mesh.CellPoints.size(); i += mesh.CellSize)
  {
    text += keyword;
    for (int k = 0; k < mesh.CellSize; ++k)
    {
      text += ' ';
      text += std::to_string(mesh.CellPoints[i + k] + 1); // OBJ counts from 1
    }
    text += '\n';
  }
  return text;
}

// Appends value as little-endian bytes, whatever the host order.
template <typename T>
void AppendLittleEndian(std::string& bytes, T value)
{
  unsigned char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  const std::uint16_t probe = 1;
  if (*reinterpret_cast<const unsigned char*>(&probe) != 1)
  {
    std::reverse(raw, raw + sizeof(T));
  }
  bytes.append(reinterpret_cast<const char*>(raw), sizeof(T));
}

// Binary little-endian PLY of the triangles, written here for the same reason as ObjText:
// vtkPLYWriter does not notice a failed write either.
std::string PlyBytes(const MeshResult& mesh)
{
  vtkPoints* points = mesh.Surface->GetPoints();
  const bool doublePoints = points->GetDataType() == VTK_DOUBLE;
  const std::vector<double> xyz = Flatten<double>(points->GetData());
  const std::size_t numCells = mesh.CellPoints.size() / 3;
  if (xyz.size() / 3 > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
  {
    Fail("too many points for a PLY file; use .vtp");
  }
  const char* coordinateType = doublePoints ? "double" : "float";
  std::string bytes = std::string("ply\nformat binary_little_endian 1.0\n") +
    "comment m3c " M3C_VERSION " multi-material surface\n" + "element vertex " +
    std::to_string(xyz.size() / 3) + "\n" + "property " + coordinateType + " x\nproperty " +
    coordinateType + " y\nproperty " + coordinateType + " z\n" + "element face " +
    std::to_string(numCells) + "\n" + "property list uchar int vertex_indices\nend_header\n";
  bytes.reserve(bytes.size() + xyz.size() * (doublePoints ? 8 : 4) + numCells * 13);
  for (const double coordinate : xyz)
  {
    if (doublePoints)
    {
      AppendLittleEndian(bytes, coordinate);
    }
    else
    {
      AppendLittleEndian(bytes, static_cast<float>(coordinate));
    }
  }
  for (std::size_t i = 0; i < mesh.CellPoints.size(); i += 3)
  {
    bytes += static_cast<char>(3);
    for (int k = 0; k < 3; ++k)
    {
      AppendLittleEndian(bytes, static_cast<std::int32_t>(mesh.CellPoints[i + k]));
    }
  }
  return bytes;
}

void WriteSurface(const MeshResult& mesh, const Options& options, const std::string& path)
{
  const std::string what = Quoted(options.Output);
  // vtkXMLWriter is no vtkWriter; both have Write(), so keep the algorithm and a call.
  vtkSmartPointer<vtkAlgorithm> writer;
  std::function<int()> write;
  switch (options.Writer)
  {
    case OutputFormat::XMLPolyData:
    {
      auto xml = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
      xml->SetDataModeToAppended();
      xml->EncodeAppendedDataOff();
      xml->SetCompressorTypeToZLib();
      xml->SetHeaderTypeToUInt64();
      xml->SetFileName(path.c_str());
      writer = xml;
      write = [xml]() { return xml->Write(); };
      break;
    }
    case OutputFormat::LegacyVTK:
    {
      auto legacy = vtkSmartPointer<vtkPolyDataWriter>::New();
      legacy->SetFileTypeToBinary();
      // 4.2 is still read by every VTK-based tool; 5.1 only by VTK >= 9.
      legacy->SetFileVersion(vtkPolyDataWriter::VTK_LEGACY_READER_VERSION_4_2);
      legacy->SetFileName(path.c_str());
      writer = legacy;
      write = [legacy]() { return legacy->Write(); };
      break;
    }
    case OutputFormat::PLY:
      SaveBytes(path, PlyBytes(mesh), what);
      return;
    case OutputFormat::OBJ:
      SaveBytes(path, ObjText(mesh.Surface, mesh), what);
      return;
    case OutputFormat::STL:
    {
      auto stl = vtkSmartPointer<vtkSTLWriter>::New();
      stl->SetFileTypeToBinary();
      stl->SetFileName(path.c_str());
      writer = stl;
      write = [stl]() { return stl->Write(); };
      break;
    }
  }
  writer->SetInputDataObject(0, mesh.Surface);

  vtkNew<MessageCollector> messages;
  messages->Watch(writer);
  const std::size_t globalErrorsBefore = GlobalOutputWindow->Errors.size();
  int written = 0;
  std::string printed;
  {
    StderrCapture capture;
    written = write();
    printed = capture.FirstLine();
  }
  std::string problem = FirstError(*messages, globalErrorsBefore);
  if (IsExecutiveFailure(problem))
  {
    problem.clear();
  }
  const unsigned long errorCode = writer->GetErrorCode();
  if (written != 1 || errorCode != 0 || !problem.empty())
  {
    std::string reason;
    if (errorCode > 0 && errorCode < vtkErrorCode::FirstVTKErrorCode)
    {
      // The XML writer stores errno and may still return 1.
      reason = std::strerror(static_cast<int>(errorCode));
    }
    else if (errorCode == vtkErrorCode::OutOfDiskSpaceError)
    {
      // Legacy and STL writers use this code for any failed write; their own text names
      // our temporary file and says it deletes it.
      reason = "write failed (out of disk space?)";
    }
    else if (!problem.empty() || !printed.empty())
    {
      reason = !problem.empty() ? problem : printed;
      for (std::size_t at = reason.find(path); at != std::string::npos;
           at = reason.find(path, at + options.Output.size()))
      {
        reason.replace(at, path.size(), options.Output);
      }
    }
    else
    {
      reason = errorCode == vtkErrorCode::CannotOpenFileError ? "cannot open the file"
                                                              : "the writer failed";
    }
    Fail("cannot write " + what + ": " + reason);
  }
}

// Writes the surface as the input of a tetrahedral mesher in every format asked for; one
// piecewise-linear complex (seeds found once) serves all of them.
void WriteVolumeMeshInputs(const MeshResult& mesh, const Options& options,
  const std::vector<std::unique_ptr<AtomicOutput>>& outputs, m3c::PiecewiseLinearComplex& complex)
{
  const std::vector<double> xyz = Flatten<double>(mesh.Surface->GetPoints()->GetData());
  try
  {
    complex = m3c::BuildPiecewiseLinearComplex(xyz.data(), xyz.size() / 3, mesh.CellPoints.data(),
      mesh.CellPoints.size() / 3, mesh.BoundaryLabels.data(), options.Background);
  }
  catch (const std::bad_alloc&)
  {
    throw;
  }
  catch (const std::exception& error)
  {
    Fail("cannot export a volume mesh input: " + std::string(error.what()));
  }
  for (std::size_t i = 0; i < outputs.size(); ++i)
  {
    const VolumeMeshExport& volumeExport = options.VolumeMeshExports[i];
    std::ostringstream text;
    switch (volumeExport.Format)
    {
      case VolumeMeshFormat::TetGen:
        m3c::WriteTetGenSmesh(complex, text);
        break;
      case VolumeMeshFormat::Medit:
        m3c::WriteMedit(complex, text);
        break;
      case VolumeMeshFormat::Gmsh:
        m3c::WriteGmsh(complex, text);
        break;
    }
    SaveBytes(outputs[i]->TemporaryPath(), text.str(), Quoted(volumeExport.Path));
  }
}

struct Timings
{
  double Read = 0.0;
  double Mesh = 0.0;
  double Check = 0.0; // closure and measures
  double Write = 0.0;
};

void WriteStats(const std::string& path, vtkImageData* image, const MeshResult& mesh,
  const Analysis& analysis, const Options& options, const Timings& timings)
{
  int dims[3];
  double spacing[3];
  double origin[3];
  image->GetDimensions(dims);
  image->GetSpacing(spacing);
  image->GetOrigin(origin);
  const bool is2D = mesh.CellSize == 2;
  const char* cellName = is2D ? "segments" : "triangles";
  const std::size_t numCells = mesh.CellPoints.size() / mesh.CellSize;

  std::ostringstream json;
  json << "{\n";
  json << "  \"tool\": \"m3c\",\n";
  json << "  \"version\": " << JsonString(M3C_VERSION) << ",\n";
  json << "  \"input\": " << JsonString(options.Input) << ",\n";
  json << "  \"output\": " << JsonString(options.Output) << ",\n";
  json << "  \"dimensions\": " << JsonArray(dims, 3) << ",\n";
  json << "  \"spacing\": " << JsonArray(spacing, 3) << ",\n";
  json << "  \"origin\": " << JsonArray(origin, 3) << ",\n";
  json << "  \"image_dimension\": " << (is2D ? 2 : 3) << ",\n";
  json << "  \"background\": " << options.Background << ",\n";
  json << "  \"priority\": "
       << JsonArray(options.Priority.data(), static_cast<int>(options.Priority.size())) << ",\n";
  json << "  \"selected_labels\": "
       << JsonArray(options.Labels.data(), static_cast<int>(options.Labels.size())) << ",\n";
  json << "  \"points\": " << mesh.Surface->GetNumberOfPoints() << ",\n";
  json << "  \"" << cellName << "\": " << numCells << ",\n";
  json << "  \"material_count\": " << analysis.Materials.size() << ",\n";
  json << "  \"closed_materials\": " << analysis.ClosedCount << ",\n";
  json << "  \"voxel_" << (is2D ? "area" : "volume") << "\": " << JsonNumber(analysis.VoxelVolume)
       << ",\n";
  json << "  \"materials\": [";
  for (std::size_t i = 0; i < analysis.Materials.size(); ++i)
  {
    const MaterialFigures& material = analysis.Materials[i];
    const m3c::MaterialMeasure& measure = material.Measure;
    json << (i ? ",\n" : "\n") << "    {\"label\": " << measure.label << ", \"" << cellName
         << "\": " << measure.cells;
    if (is2D)
    {
      json << ", \"length\": " << JsonNumber(measure.area)
           << ", \"area\": " << JsonNumber(measure.volume) << ", \"voxels\": " << material.Voxels
           << ", \"voxel_area\": " << JsonNumber(material.Voxels * analysis.VoxelVolume);
    }
    else
    {
      json << ", \"area\": " << JsonNumber(measure.area)
           << ", \"volume\": " << JsonNumber(measure.volume) << ", \"voxels\": " << material.Voxels
           << ", \"voxel_volume\": " << JsonNumber(material.Voxels * analysis.VoxelVolume);
    }
    json << ", \"closed\": " << (material.UnmatchedEdges == 0 ? "true" : "false")
         << ", \"unmatched_edges\": " << material.UnmatchedEdges << "}";
  }
  json << (analysis.Materials.empty() ? "],\n" : "\n  ],\n");
  json << "  \"seconds\": {\"read\": " << JsonNumber(timings.Read)
       << ", \"mesh\": " << JsonNumber(timings.Mesh) << ", \"check\": " << JsonNumber(timings.Check)
       << ", \"write\": " << JsonNumber(timings.Write) << "}\n";
  json << "}\n";

  SaveBytes(path, json.str(), "stats " + Quoted(options.StatsPath));
}

std::string WithThousands(long long value)
{
  std::string digits = std::to_string(value < 0 ? -value : value);
  for (int i = static_cast<int>(digits.size()) - 3; i > 0; i -= 3)
  {
    digits.insert(static_cast<std::size_t>(i), ",");
  }
  return (value < 0 ? "-" : "") + digits;
}

void PrintSummary(vtkImageData* image, const MeshResult& mesh, const Analysis& analysis,
  const Options& options, const Timings& timings)
{
  int dims[3];
  double spacing[3];
  image->GetDimensions(dims);
  image->GetSpacing(spacing);
  const std::size_t numCells = mesh.CellPoints.size() / mesh.CellSize;

  std::printf("m3c: %s -> %s\n", options.Input.c_str(), options.Output.c_str());
  std::printf("  input      %d x %d x %d grid points, spacing %g x %g x %g\n", dims[0], dims[1],
    dims[2], spacing[0], spacing[1], spacing[2]);
  std::printf(
    "  materials  %zu (background %lld)\n", analysis.Materials.size(), options.Background);
  if (!analysis.MissingSelectedLabels.empty())
  {
    std::printf("  missing    selected labels without surface: %s\n",
      JoinLabels(analysis.MissingSelectedLabels).c_str());
  }
  std::printf("  points     %s\n", WithThousands(mesh.Surface->GetNumberOfPoints()).c_str());
  std::printf("  %-10s %s\n", mesh.CellSize == 3 ? "triangles" : "segments",
    WithThousands(static_cast<long long>(numCells)).c_str());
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

void SaveScreenshotOf(const MeshResult& mesh, const Options& options, const std::string& path)
{
  try
  {
    m3c::SaveScreenshot(mesh.Surface, options.Screenshot, path);
  }
  catch (const std::runtime_error& error)
  {
    Fail("cannot render the screenshot " + Quoted(options.ScreenshotPath) + ": " + error.what());
  }
}

int Run(int argc, char* argv[])
{
  Options options;
  if (!ParseCommandLine(argc, argv, options))
  {
    return 0;
  }
  // TBB cannot run more threads than cores and prints a warning when asked to.
  const int cores = static_cast<int>(std::thread::hardware_concurrency());
  vtkSMPTools::Initialize(cores > 0 ? std::min(options.Threads, cores) : options.Threads);

  if (!options.Quiet && isatty(STDERR_FILENO))
  {
    ActiveProgressBar = &TheProgressBar;
  }

  Timings timings;
  auto start = Clock::now();
  vtkSmartPointer<vtkImageData> image = ReadImage(options);
  timings.Read = SecondsSince(start);

  // Known from the image already; saves meshing for nothing.
  if (FlatAxisOf(image) >= 0 &&
    (options.Writer == OutputFormat::PLY || options.Writer == OutputFormat::STL))
  {
    Fail("cannot write " + Quoted(options.Output) +
      ": a 2D image gives line segments, which .ply and .stl cannot hold; use .vtp, .vtk or .obj");
  }

  if (FlatAxisOf(image) >= 0 && !options.VolumeMeshExports.empty())
  {
    Fail(options.VolumeMeshExports.front().Option +
      ": a 2D image gives line segments, not the closed surfaces a volume mesh needs");
  }

  // Reserved before meshing so an unwritable destination fails fast.
  AtomicOutput output(options.Output, "output");
  std::unique_ptr<AtomicOutput> stats;
  if (!options.StatsPath.empty())
  {
    stats = std::make_unique<AtomicOutput>(options.StatsPath, "stats");
  }
  std::vector<std::unique_ptr<AtomicOutput>> volumeMeshOutputs;
  for (const VolumeMeshExport& volumeExport : options.VolumeMeshExports)
  {
    volumeMeshOutputs.push_back(std::make_unique<AtomicOutput>(volumeExport.Path, "export"));
  }
  std::unique_ptr<AtomicOutput> screenshot;
  if (!options.ScreenshotPath.empty())
  {
    screenshot = std::make_unique<AtomicOutput>(options.ScreenshotPath, "screenshot");
  }

  start = Clock::now();
  const MeshResult mesh = Mesh(image, options);
  timings.Mesh = SecondsSince(start);

  const bool needAnalysis = !options.Quiet || stats;
  Analysis analysis;
  if (needAnalysis)
  {
    analysis = Analyse(image, mesh, options, static_cast<bool>(stats));
    timings.Check = analysis.Seconds;
  }

  start = Clock::now();
  WriteSurface(mesh, options, output.TemporaryPath());
  timings.Write = SecondsSince(start);
  if (stats)
  {
    WriteStats(stats->TemporaryPath(), image, mesh, analysis, options, timings);
  }
  m3c::PiecewiseLinearComplex complex;
  start = Clock::now();
  if (!volumeMeshOutputs.empty())
  {
    WriteVolumeMeshInputs(mesh, options, volumeMeshOutputs, complex);
  }
  const double exportSeconds = SecondsSince(start);
  if (screenshot)
  {
    SaveScreenshotOf(mesh, options, screenshot->TemporaryPath());
  }
  output.Commit();
  if (stats)
  {
    stats->Commit();
  }
  for (const auto& volumeMeshOutput : volumeMeshOutputs)
  {
    volumeMeshOutput->Commit();
  }
  if (screenshot)
  {
    screenshot->Commit();
  }

  if (!options.Quiet)
  {
    PrintSummary(image, mesh, analysis, options, timings);
    if (!volumeMeshOutputs.empty())
    {
      std::printf("  export     %zu material regions, %zu holes, %zu interfaces (%.2f s)\n",
        complex.regions.size(), complex.holes.size(), complex.interfaces.size(), exportSeconds);
    }
  }
  return 0;
}
}

int main(int argc, char* argv[])
{
  // One job per process: freed arrays are better kept than faulted in again.
  m3c::KeepFreedMemory();

  // Our own window, not GlobalWarningDisplayOff(): that would also mute the observers
  // whose messages make the error line.
  vtkNew<CapturingOutputWindow> outputWindow;
  vtkOutputWindow::SetInstance(outputWindow);
  GlobalOutputWindow = outputWindow;
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);

  for (const int signalNumber : { SIGINT, SIGTERM, SIGHUP })
  {
    std::signal(signalNumber, RemoveTemporariesAndExit);
  }

  int exitCode = 0;
  try
  {
    exitCode = Run(argc, argv);
  }
  catch (const ToolError& error)
  {
    if (ActiveProgressBar)
    {
      ActiveProgressBar->Abandon();
    }
    std::fprintf(stderr, "m3c: error: %s\n", error.what());
    exitCode = error.ExitCode;
  }
  catch (const std::bad_alloc&)
  {
    std::fprintf(stderr, "m3c: error: out of memory\n");
    exitCode = ExitFailure;
  }
  catch (const std::exception& error)
  {
    std::fprintf(stderr, "m3c: error: %s\n", error.what());
    exitCode = ExitFailure;
  }
  vtkOutputWindow::SetInstance(nullptr);
  return exitCode;
}
