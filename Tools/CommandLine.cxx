#include "CommandLine.h"

#include "LabelTableFiles.h"
#include "Messages.h"

#include "vtkMultiMaterialDecimate.h"
#include "vtkMultiMaterialImageReader.h"
#include "vtkMultiMaterialMarchingCubes.h"
#include "vtkMultiMaterialSmooth.h"

#include <CLI/CLI.hpp>
#include <vtkNew.h>
#include <vtkVersion.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <set>

#ifndef M3C_VERSION
#define M3C_VERSION "unknown"
#endif

namespace m3c::tool
{
namespace
{
// ---- Values ------------------------------------------------------------------------------
// Each parser throws CLI::ValidationError with what is wrong; CLI11 puts the option's name
// in front ("--threads: ...").

long long ParseInteger(const std::string& text)
{
  if (text.empty())
  {
    throw CLI::ValidationError("empty value");
  }
  errno = 0;
  char* end = nullptr;
  const long long value = std::strtoll(text.c_str(), &end, 10);
  if (end == text.c_str() || *end != '\0' || std::isspace(static_cast<unsigned char>(text[0])))
  {
    throw CLI::ValidationError(Quoted(text) + " is not an integer");
  }
  if (errno == ERANGE)
  {
    throw CLI::ValidationError(Quoted(text) + " is out of range");
  }
  return value;
}

int ParseCount(const std::string& text, long long high)
{
  const long long value = ParseInteger(text);
  if (value < 0 || value > high)
  {
    throw CLI::ValidationError(
      "must be between 0 and " + std::to_string(high) + ", not " + std::to_string(value));
  }
  return static_cast<int>(value);
}

// A finite number in (low, high), or (low, high] when highAllowed; `range` says which.
double ParseReal(
  const std::string& text, double low, double high, bool highAllowed, const std::string& range)
{
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  const bool inside = value > low && (value < high || (highAllowed && value == high));
  if (text.empty() || *end != '\0' || !std::isfinite(value) || !inside)
  {
    throw CLI::ValidationError("must be " + range + ", not " + Quoted(text));
  }
  return value;
}

// A `low` for ParseReal that lets 0 in (its low bound is exclusive).
const double ZeroAllowed = std::nextafter(0.0, -1.0);

// "a,b,c" -> labels; duplicates are dropped, keeping the first (it decides priority).
std::vector<long long> ParseLabelList(const std::string& text)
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
      throw CLI::ValidationError("empty item in the label list " + Quoted(text));
    }
    const long long label = ParseInteger(item);
    if (seen.insert(label).second)
    {
      labels.push_back(label);
    }
    if (comma == std::string::npos)
    {
      return labels;
    }
    begin = comma + 1;
  }
}

// The filters' enumerations by the names the command line uses.
struct Name
{
  int Value;
  const char* Text;
};
const Name SmoothMethods[] = { { vtkMultiMaterialSmooth::WINDOWED_SINC, "windowed-sinc" },
  { vtkMultiMaterialSmooth::LAPLACIAN, "laplacian" } };
const Name DecimateMethods[] = { { vtkMultiMaterialDecimate::EDGE_COLLAPSE, "edge-collapse" },
  { vtkMultiMaterialDecimate::VERTEX_REMOVAL, "vertex-removal" } };

template <std::size_t N>
int ParseName(const std::string& text, const Name (&names)[N])
{
  for (const Name& name : names)
  {
    if (text == name.Text)
    {
      return name.Value;
    }
  }
  throw CLI::ValidationError(
    std::string("must be ") + names[0].Text + " or " + names[1].Text + ", not " + Quoted(text));
}

template <std::size_t N>
std::string NameOf(int value, const Name (&names)[N])
{
  for (const Name& name : names)
  {
    if (value == name.Value)
    {
      return name.Text;
    }
  }
  return std::to_string(value);
}

// ---- Files -------------------------------------------------------------------------------

bool HasExtension(const std::string& path, const std::string& extension)
{
  const std::string name = LowerCase(path.substr(path.find_last_of('/') + 1));
  return name.size() > extension.size() &&
    name.compare(name.size() - extension.size(), extension.size(), extension) == 0;
}

// The surface formats by their extensions, for -o and --split-format.
const struct
{
  const char* Extension;
  OutputFormat Format;
} SurfaceFormats[] = { { ".vtp", OutputFormat::XMLPolyData }, { ".vtk", OutputFormat::LegacyVTK },
  { ".ply", OutputFormat::PLY }, { ".stl", OutputFormat::STL }, { ".obj", OutputFormat::OBJ } };

OutputFormat OutputFormatOf(const std::string& path)
{
  for (const auto& format : SurfaceFormats)
  {
    if (HasExtension(path, format.Extension))
    {
      return format.Format;
    }
  }
  UsageFail(
    "unknown output extension of " + Quoted(path) + "; expected .vtp, .vtk, .ply, .stl or .obj");
}

OutputFormat ParseSplitFormat(const std::string& text)
{
  for (const auto& format : SurfaceFormats)
  {
    if (text == format.Extension + 1)
    {
      return format.Format;
    }
  }
  throw CLI::ValidationError("must be stl, obj, ply, vtp or vtk, not " + Quoted(text));
}

// The parser of an option naming a file of one format: the path, kept in `target`, must
// end in `extension`.
std::function<void(const std::string&)> FileEndingIn(const char* extension, std::string& target)
{
  return [extension, &target](const std::string& path)
  {
    if (!HasExtension(path, extension))
    {
      throw CLI::ValidationError(
        std::string("writes ") + extension + " files, not " + Quoted(path));
    }
    target = path;
  };
}

std::string NonEmpty(const std::string& path, const std::string& what)
{
  if (path.empty())
  {
    throw CLI::ValidationError("empty " + what + " file name");
  }
  return path;
}

// ---- Help ----------------------------------------------------------------------------------

std::string Number(double value)
{
  char text[32];
  std::snprintf(text, sizeof(text), "%g", value);
  return text;
}

// The help of vtkMultiMaterialSmooth's ConstrainMotion and ConstraintDistance as one value.
std::string ConstraintText(const Options& options)
{
  return !options.ConstrainMotion       ? "none"
    : options.ConstraintDistance == 0.0 ? "auto"
                                        : Number(options.ConstraintDistance);
}

// Usage line first, then what m3c does, the options and the exit statuses.
class HelpFormatter : public CLI::Formatter
{
public:
  HelpFormatter()
  {
    this->column_width(25);
    this->label("Positionals", "Arguments");
  }

  std::string make_help(const CLI::App* app, std::string, CLI::AppFormatMode mode) const override
  {
    return "usage: m3c INPUT -o OUTPUT [options]\n\n" + this->make_description(app) +
      this->make_positionals(app) + this->make_groups(app, mode) + "\n" + this->make_footer(app);
  }
};

const char* const Description =
  "Mesh every material of a label image as one shared, closed surface with\n"
  "multi-material marching cubes (Wu & Sullivan 2003). Each triangle separates two\n"
  "materials; cell data BoundaryLabels names them. A 2D image (one dimension of size 1)\n"
  "gives line segments instead of triangles.";

const char* const Footer =
  "Options take their value as the next argument or after '=' (--threads=4).\n"
  "Exit status: 0 success, 1 failure (unreadable input, meshing or writing error),\n"
  "2 usage error (bad option, option value or file extension).";

std::string VersionText()
{
  return std::string("m3c ") + M3C_VERSION + " (VTK " + vtkVersion::GetVTKVersion() + ")";
}

// ---- Options ------------------------------------------------------------------------------
// Each group adds its options to the parser; their help gives the defaults of `options`,
// which are the filters' own (DefaultOptions).

std::string ByDefault(const std::string& value)
{
  return "(default " + value + ")";
}

// An option whose value `parse` checks and stores.
CLI::Option* AddValue(CLI::App& app, const std::string& names, const std::string& valueName,
  const std::string& help, std::function<void(const std::string&)> parse)
{
  return app.add_option(names, help)
    ->type_name(valueName)
    ->option_text(valueName)
    ->each(std::move(parse));
}

CLI::Option* AddFlag(CLI::App& app, const std::string& names, const std::string& help, bool& target)
{
  return app.add_flag(names, target, help)->disable_flag_override();
}

void AddInputAndOutput(CLI::App& app, Options& options)
{
  app
    .add_option("INPUT", options.Input,
      std::string("label image: ") + vtkMultiMaterialImageReader::GetExtensionList())
    ->required()
    ->option_text(" ");
  AddValue(app, "-o,--output", "OUTPUT",
    "surface: .vtp (recommended) or .vtk keep BoundaryLabels\n"
    "and NodeType; .ply .stl .obj keep geometry only\n"
    "(.ply and .stl need a 3D image); may be left out when\n"
    "another output is asked for (--split, --gltf, --stats,\n"
    "--screenshot, an export)",
    [&](const std::string& path) { options.Output = NonEmpty(path, "output"); });
  AddValue(app, "--layer", "K",
    "the layer of INPUT to mesh, from 0: one of a 3D Slicer\n"
    "segmentation's layers (segments that overlap), or a\n"
    "component of a multi-component image (default: all)",
    [&](const std::string& text) { options.Layer = ParseCount(text, 65535); });
}

void AddExtractionOptions(CLI::App& app, Options& options)
{
  AddValue(app, "--background", "L",
    "label of the surrounding material " + ByDefault(std::to_string(options.Background)),
    [&](const std::string& text) { options.Background = ParseInteger(text); });
  AddValue(app, "--priority", "a,b,...",
    "labels that win ambiguous faces, first listed first\n(default: smaller label wins)",
    [&](const std::string& text) { options.Priority = ParseLabelList(text); });
  AddValue(app, "--labels", "a,b,...", "mesh only these labels; the others count as background",
    [&](const std::string& text) { options.Labels = ParseLabelList(text); });
  AddValue(app, "--label-table", "FILE",
    "names and colours of the labels: mricron .txt/.lut,\n"
    "ITK-SNAP label description, FreeSurfer or Slicer colour\n"
    "table (default: a .seg.nrrd's segments, else found\n"
    "beside INPUT, e.g. aal.nii.txt)",
    [&](const std::string& path) { options.LabelTable = NonEmpty(path, "--label-table"); });
  app.add_flag("--no-label-table", "do not look for a label table beside INPUT")
    ->disable_flag_override();
  AddFlag(app, "--allow-fragmented-labels",
    "mesh labels that look like the intensities of an MRI\n"
    "or CT (refused by default: more than 10 triangles per\n"
    "surface cube, where segmentations give at most about 6)",
    options.AllowFragmentedLabels);
}

void AddSmoothingOptions(CLI::App& app, Options& options)
{
  vtkNew<vtkMultiMaterialSmooth> smooth;
  AddValue(app, "--smooth-iterations", "N",
    "smooth the surface with N iterations\n" +
      ByDefault(std::to_string(options.SmoothIterations) + ": off; filter default " +
        std::to_string(smooth->GetNumberOfIterations())),
    [&](const std::string& text) { options.SmoothIterations = ParseCount(text, 100000); });
  AddValue(app, "--smooth-method", "M",
    "windowed-sinc (keeps volumes) or laplacian\n" +
      ByDefault(NameOf(options.SmoothMethod, SmoothMethods)),
    [&](const std::string& text) { options.SmoothMethod = ParseName(text, SmoothMethods); });
  AddValue(app, "--relaxation", "L",
    "laplacian: step factor lambda in (0, 1] " + ByDefault(Number(options.Relaxation)),
    [&](const std::string& text)
    { options.Relaxation = ParseReal(text, 0.0, 1.0, true, "a number in (0, 1]"); });
  AddValue(app, "--pass-band", "K",
    "windowed-sinc: pass band in (0, 2) " + ByDefault(Number(options.PassBand)),
    [&](const std::string& text)
    { options.PassBand = ParseReal(text, 0.0, 2.0, false, "a number in (0, 2)"); });
  AddValue(app, "--smooth-constraint", "D",
    "how far a node may move: a distance, 'auto' (half the\n"
    "smallest voxel spacing) or 'none' " +
      ByDefault(ConstraintText(options)),
    [&](const std::string& text)
    {
      options.ConstrainMotion = text != "none";
      options.ConstraintDistance = text == "auto" || text == "none"
        ? 0.0
        : ParseReal(text, 0.0, HUGE_VAL, false, "a positive distance, auto or none");
    });
}

void AddDecimationOptions(CLI::App& app, Options& options)
{
  vtkNew<vtkMultiMaterialDecimate> decimate;
  AddValue(app, "--decimate", "R",
    "remove the fraction R (0 to 1) of the triangles with\n"
    "vtkMultiMaterialDecimate; materials stay closed, junction\n"
    "curves and corners stay\n" +
      ByDefault(Number(options.Decimate) + ": off; filter default " +
        Number(decimate->GetTargetReduction())),
    [&](const std::string& text)
    { options.Decimate = ParseReal(text, ZeroAllowed, 1.0, true, "a number in [0, 1]"); });
  AddValue(app, "--max-error", "D",
    "with --decimate: keep the surface within distance D of the\n"
    "undecimated one, in world units " +
      ByDefault(options.MaxError >= VTK_DOUBLE_MAX ? "no bound" : Number(options.MaxError)),
    [&](const std::string& text)
    { options.MaxError = ParseReal(text, ZeroAllowed, HUGE_VAL, false, "a distance >= 0"); });
  AddValue(app, "--decimate-method", "M",
    "with --decimate: edge-collapse (quadric error) or\n"
    "vertex-removal (M3C's criteria; points never move)\n" +
      ByDefault(NameOf(options.DecimateMethod, DecimateMethods)),
    [&](const std::string& text) { options.DecimateMethod = ParseName(text, DecimateMethods); });
}

void AddReportOptions(CLI::App& app, Options& options)
{
  AddValue(app, "--stats", "FILE.json",
    "write per-material figures (triangles, area, enclosed\n"
    "volume, voxel count and volume, closed) as JSON",
    [&](const std::string& path) { options.StatsPath = NonEmpty(path, "--stats"); });
  AddFlag(app, "--check-closure",
    "check that every material is closed by matching its\n"
    "oriented edges, instead of reporting the filters' guarantee",
    options.CheckClosure);
}

void AddExportOptions(CLI::App& app, Options& options)
{
  const struct
  {
    const char* Name;
    const char* ValueName;
    const char* Extension;
    VolumeMeshFormat Format;
    const char* Help;
  } volumeMeshOptions[] = {
    { "--export-tetgen", "F.smesh", ".smesh", VolumeMeshFormat::TetGen,
      "also write a TetGen piecewise-linear complex: a facet\n"
      "marker per material pair, a seed per material region\n"
      "(attribute = label), a hole per enclosed background\n"
      "region; mesh it with: tetgen -pA F.smesh" },
    { "--export-medit", "F.mesh", ".mesh", VolumeMeshFormat::Medit,
      "the same triangles for medit/MMG (reference = marker)" },
    { "--export-gmsh", "F.msh", ".msh", VolumeMeshFormat::Gmsh,
      "the same triangles for Gmsh 2.2 (physical tag = marker)" },
  };
  for (const auto& volumeMesh : volumeMeshOptions)
  {
    AddValue(app, volumeMesh.Name, volumeMesh.ValueName, volumeMesh.Help,
      [&options, volumeMesh](const std::string& path)
      {
        if (!HasExtension(path, volumeMesh.Extension))
        {
          throw CLI::ValidationError(std::string("needs a file name ending in ") +
            volumeMesh.Extension + ", not " + Quoted(path));
        }
        options.VolumeMeshExports.push_back({ volumeMesh.Name, path, volumeMesh.Format });
      })
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  }
  AddValue(app, "--split", "DIR",
    "also write each material's closed, outward surface to\n"
    "a file of its own in DIR (created if missing), named\n"
    "from the label table (else label_N)",
    [&](const std::string& path) { options.SplitDirectory = NonEmpty(path, "--split"); });
  AddValue(app, "--split-format", "F",
    "with --split: stl (binary), obj, ply (in the table's\n"
    "colours), vtp or vtk " +
      ByDefault(ExtensionOf(options.SplitFormat).substr(1)),
    [&](const std::string& text) { options.SplitFormat = ParseSplitFormat(text); });
  AddValue(app, "--gltf", "FILE.gltf",
    "also write every material's closed, outward surface to\n"
    "one glTF 2.0 file (buffers inline) for web and 3D\n"
    "viewers: a mesh per material, named and coloured from\n"
    "the label table (else label_N, white)",
    FileEndingIn(".gltf", options.GltfPath));
  AddValue(app, "--screenshot", "FILE.png",
    "render the surface offscreen (1200 x 900, one colour per\n"
    "material; needs an X display, e.g. xvfb-run)",
    FileEndingIn(".png", options.ScreenshotPath));
  AddFlag(app, "--cut-away",
    "with --screenshot: leave out the half beyond the middle\n"
    "along x, showing the interfaces inside",
    options.Screenshot.CutAway);
}

void AddRunOptions(CLI::App& app, Options& options)
{
  AddValue(app, "--pieces", "N",
    "mesh, smooth and decimate the image in N blocks, one\n"
    "after another, so that memory follows a block; the blocks\n"
    "join into the same one surface " +
      ByDefault(std::to_string(options.Pieces) + ": one piece"),
    [&](const std::string& text)
    {
      options.Pieces = ParseCount(text, 65536);
      if (options.Pieces == 0)
      {
        throw CLI::ValidationError("must be at least 1, not 0");
      }
    });
  AddValue(app, "--memory-limit", "MiB",
    "choose --pieces so that the run's estimated peak memory\n"
    "stays under MiB mebibytes (an estimate from the image:\n"
    "faces between labels, bytes per triangle measured)",
    [&](const std::string& text)
    { options.MemoryLimit = ParseReal(text, 0.0, HUGE_VAL, false, "a size in MiB > 0"); });
  AddValue(app, "--threads", "N",
    "number of threads (0 or absent: all cores; at most the\nnumber of cores)",
    [&](const std::string& text) { options.Threads = ParseCount(text, 65536); });
  AddFlag(app, "-q,--quiet", "print nothing but errors", options.Quiet);
}

// ---- Checks across options -----------------------------------------------------------------

void CheckCombinations(const CLI::App& app, const Options& options)
{
  if (std::find(options.Labels.begin(), options.Labels.end(), options.Background) !=
    options.Labels.end())
  {
    UsageFail("--labels lists the background label " + std::to_string(options.Background));
  }
  if (options.Output.empty() && options.SplitDirectory.empty() && options.GltfPath.empty() &&
    options.StatsPath.empty() && options.ScreenshotPath.empty() &&
    options.VolumeMeshExports.empty())
  {
    UsageFail("nothing to write: give -o OUTPUT, or --split, --gltf, --stats, --screenshot "
              "or an export");
  }
  if (!options.StatsPath.empty() && options.StatsPath == options.Output)
  {
    UsageFail("--stats and -o name the same file " + Quoted(options.Output));
  }
  if (app.count("--pieces") > 0 && app.count("--memory-limit") > 0)
  {
    UsageFail("give --pieces or --memory-limit, not both");
  }
  if ((app.count("--max-error") > 0 || app.count("--decimate-method") > 0) &&
    options.Decimate == 0.0)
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
  if (!options.GltfPath.empty() && options.GltfPath == options.StatsPath)
  {
    UsageFail("--gltf and --stats name the same file " + Quoted(options.GltfPath));
  }
  if (app.count("--split-format") > 0 && options.SplitDirectory.empty())
  {
    UsageFail("--split-format needs --split");
  }
  if (app.count("--label-table") > 0 && app.count("--no-label-table") > 0)
  {
    UsageFail("--label-table and --no-label-table exclude each other");
  }
  if (!vtkMultiMaterialImageReader::GetFormatName(options.Input.c_str()))
  {
    UsageFail("unknown input extension of " + Quoted(options.Input) + "; expected " +
      vtkMultiMaterialImageReader::GetExtensionList());
  }
}
}

std::string ExtensionOf(OutputFormat format)
{
  for (const auto& known : SurfaceFormats)
  {
    if (known.Format == format)
    {
      return known.Extension;
    }
  }
  return "";
}

Options DefaultOptions()
{
  Options options;
  vtkNew<vtkMultiMaterialMarchingCubes> extract;
  options.Background = extract->GetBackgroundLabel();
  options.AllowFragmentedLabels = extract->GetAllowFragmentedLabels();
  vtkNew<vtkMultiMaterialSmooth> smooth;
  options.SmoothMethod = smooth->GetSmoothingMethod();
  options.Relaxation = smooth->GetRelaxationFactor();
  options.PassBand = smooth->GetPassBand();
  options.ConstrainMotion = smooth->GetConstrainMotion();
  options.ConstraintDistance = smooth->GetConstraintDistance();
  vtkNew<vtkMultiMaterialDecimate> decimate;
  options.DecimateMethod = decimate->GetDecimationMethod();
  options.MaxError = decimate->GetMaximumError();
  options.Pieces = decimate->GetNumberOfStreamDivisions();
  return options;
}

bool ParseCommandLine(int argc, char* argv[], Options& options)
{
  options = DefaultOptions();
  CLI::App app(Description, "m3c");
  app.formatter(std::make_shared<HelpFormatter>());
  app.footer(Footer);
  // A repeated option: the last one counts.
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  app.set_help_flag("-h,--help", "show this help and exit");
  app.set_version_flag("--version", VersionText(), "show the version and exit");
  AddInputAndOutput(app, options);
  AddExtractionOptions(app, options);
  AddSmoothingOptions(app, options);
  AddDecimationOptions(app, options);
  AddReportOptions(app, options);
  AddExportOptions(app, options);
  AddRunOptions(app, options);
  try
  {
    app.parse(argc, argv);
  }
  catch (const CLI::CallForHelp&)
  {
    std::cout << app.help();
    return false;
  }
  catch (const CLI::CallForVersion& version)
  {
    std::cout << version.what() << "\n";
    return false;
  }
  catch (const CLI::ParseError& error)
  {
    UsageFail(error.what());
  }
  CheckCombinations(app, options);
  if (options.LabelTable.empty() && app.count("--no-label-table") == 0)
  {
    options.LabelTable = m3c::FindLabelTable(options.Input);
    options.LabelTableFound = !options.LabelTable.empty();
  }
  if (!options.Output.empty())
  {
    options.Writer = OutputFormatOf(options.Output);
  }
  return true;
}
}
