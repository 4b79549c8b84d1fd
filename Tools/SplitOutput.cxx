#include "SplitOutput.h"

#include "FileOutput.h"
#include "LabelTableFiles.h"
#include "Messages.h"
#include "SurfaceWriters.h"
#include "VtkMessages.h"

#include "vtkMultiMaterialExtractMaterial.h"

#include <vtkCompositeDataSet.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <iterator>
#include <set>
#include <sys/stat.h>
#include <unistd.h>

namespace m3c::tool
{
namespace
{
constexpr std::size_t MaxNameBytes = 200; // file systems take 255, leaving room for suffixes

bool ForbiddenInFileNames(unsigned char c)
{
  return c < 0x20 || c == 0x7f || std::strchr("/\\<>:\"|?*", c) != nullptr;
}

// Names Windows refuses for files whatever their extension.
bool ReservedOnWindows(const std::string& name)
{
  static const std::set<std::string> reserved = { "con", "prn", "aux", "nul", "com1", "com2",
    "com3", "com4", "com5", "com6", "com7", "com8", "com9", "lpt1", "lpt2", "lpt3", "lpt4", "lpt5",
    "lpt6", "lpt7", "lpt8", "lpt9" };
  return reserved.count(LowerCase(name)) > 0;
}

std::string SafeName(const std::string& name, long long label)
{
  std::string safe;
  std::transform(name.begin(), name.end(), std::back_inserter(safe),
    [](unsigned char c) { return ForbiddenInFileNames(c) ? '_' : static_cast<char>(c); });
  const std::size_t first = safe.find_first_not_of(". ");
  safe = first == std::string::npos ? std::string() : safe.substr(first);
  if (safe.size() > MaxNameBytes)
  {
    std::size_t cut = MaxNameBytes;
    while (cut > 0 && (static_cast<unsigned char>(safe[cut]) & 0xC0) == 0x80)
    {
      --cut; // not inside a UTF-8 character
    }
    safe.resize(cut);
  }
  safe.erase(safe.find_last_not_of(". ") + 1);
  if (safe.empty())
  {
    return "label_" + std::to_string(label);
  }
  return ReservedOnWindows(safe) ? safe + "_" : safe;
}

}

void PrepareSplitDirectory(const std::string& directory)
{
  const std::string what = "--split directory " + Quoted(directory);
  if (mkdir(directory.c_str(), 0777) != 0 && errno != EEXIST)
  {
    Fail("cannot create the " + what + ": " + SystemError());
  }
  struct stat info;
  if (stat(directory.c_str(), &info) != 0 || !S_ISDIR(info.st_mode))
  {
    Fail("cannot write the " + what + ": it is not a directory");
  }
  if (access(directory.c_str(), W_OK | X_OK) != 0)
  {
    Fail("cannot write the " + what + ": " + SystemError());
  }
}

std::vector<std::string> SplitFileNames(
  const std::vector<std::string>& names, const std::vector<long long>& labels)
{
  std::vector<std::string> files;
  std::set<std::string> taken; // lower case: some file systems ignore letter case
  for (std::size_t i = 0; i < names.size(); ++i)
  {
    std::string file = SafeName(names[i], labels[i]);
    if (taken.count(LowerCase(file)) > 0)
    {
      const std::string base = file + "_" + std::to_string(labels[i]);
      file = base;
      for (int n = 2; taken.count(LowerCase(file)) > 0; ++n)
      {
        file = base + "_" + std::to_string(n);
      }
    }
    taken.insert(LowerCase(file));
    files.push_back(file);
  }
  return files;
}

MaterialBlocks ExtractMaterials(const MeshResult& mesh)
{
  vtkNew<vtkMultiMaterialExtractMaterial> split;
  split->SetInputData(mesh.Surface);
  const StepMessages messages = RunWatched({ split }, false, [&] { split->Update(); });
  if (messages.Failed)
  {
    Fail("cannot split the surface into materials: " +
      (messages.Reason.empty() ? std::string("the filter failed") : messages.Reason));
  }
  MaterialBlocks materials;
  materials.Blocks = split->GetOutput();
  for (unsigned int b = 0; b < materials.Blocks->GetNumberOfBlocks(); ++b)
  {
    materials.Names.emplace_back(
      materials.Blocks->GetMetaData(b)->Get(vtkCompositeDataSet::NAME()));
    vtkDataArray* label = materials.Blocks->GetBlock(b)->GetFieldData()->GetArray("MaterialLabel");
    materials.Labels.push_back(static_cast<long long>(label->GetComponent(0, 0)));
  }
  materials.Table = m3c::LabelTableArrays(mesh.Surface->GetFieldData());
  return materials;
}

const std::array<unsigned char, 4>* MaterialBlocks::Colour(std::size_t b) const
{
  const auto entry = this->Table.find(this->Labels[b]);
  return entry != this->Table.end() && entry->second.HasColour ? &entry->second.Colour : nullptr;
}

std::size_t WriteSplitSurfaces(
  const MaterialBlocks& materials, int cellSize, const Options& options)
{
  const std::vector<std::string> files = SplitFileNames(materials.Names, materials.Labels);
  for (unsigned int b = 0; b < materials.Blocks->GetNumberOfBlocks(); ++b)
  {
    const std::string target =
      options.SplitDirectory + "/" + files[b] + ExtensionOf(options.SplitFormat);
    AtomicOutput output(target, "--split file");
    WriteSurface(vtkPolyData::SafeDownCast(materials.Blocks->GetBlock(b)), cellSize,
      { target, output.TemporaryPath(), options.SplitFormat, materials.Colour(b) });
    output.Commit();
  }
  return files.size();
}
}
