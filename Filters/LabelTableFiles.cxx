#include "LabelTableFiles.h"

#include "vtkFieldData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTypeInt64Array.h"
#include "vtkUnsignedCharArray.h"

#include <vtksys/SystemTools.hxx>

#include <fstream>
#include <iterator>

namespace m3c
{
namespace
{
// Real tables are at most a few hundred kilobytes (FreeSurfer's: about 1 MB).
const unsigned long MaximumTableBytes = 64ul << 20;

bool ReadTableFile(
  const std::string& path, LabelTable& table, LabelTableFormat& format, std::string& error)
{
  const std::string quoted = "'" + path + "'";
  if (!vtksys::SystemTools::FileExists(path, true))
  {
    error = "cannot read the label table " + quoted + ": no such file";
    return false;
  }
  if (vtksys::SystemTools::FileLength(path) > MaximumTableBytes)
  {
    error = "the label table " + quoted + " is too large to be a label table";
    return false;
  }
  std::ifstream stream(path, std::ios::binary);
  const std::string bytes(
    (std::istreambuf_iterator<char>(stream)), std::istreambuf_iterator<char>());
  if (!stream.good() && !stream.eof())
  {
    error = "cannot read the label table " + quoted;
    return false;
  }
  return ParseLabelTable(bytes, path, table, format, error);
}
}

bool ReadLabelTable(const std::string& path, LabelTable& table, std::string& error)
{
  LabelTableFormat format;
  if (!ReadTableFile(path, table, format, error))
  {
    return false;
  }
  const std::string palettePath =
    path.substr(0, path.size() - vtksys::SystemTools::GetFilenameLastExtension(path).size()) +
    ".lut";
  if (format != LabelTableFormat::MricronNames ||
    !vtksys::SystemTools::FileExists(palettePath, true))
  {
    return true;
  }
  LabelTable palette;
  if (!ReadTableFile(palettePath, palette, format, error))
  {
    return false;
  }
  AddPaletteColours(palette, table);
  return true;
}

std::string FindLabelTable(const std::string& imagePath)
{
  std::string stem = imagePath;
  if (vtksys::SystemTools::LowerCase(vtksys::SystemTools::GetFilenameLastExtension(stem)) == ".gz")
  {
    stem.resize(stem.size() - 3);
  }
  const std::string stems[] = { stem,
    stem.substr(0, stem.size() - vtksys::SystemTools::GetFilenameLastExtension(stem).size()) };
  for (const std::string& candidate : stems)
  {
    for (const char* extension : { ".txt", ".ctbl", ".label", ".lut" })
    {
      if (vtksys::SystemTools::FileExists(candidate + extension, true))
      {
        return candidate + extension;
      }
    }
  }
  return "";
}

void AddLabelTableArrays(const LabelTable& table, vtkFieldData* fieldData)
{
  auto values = vtkSmartPointer<vtkTypeInt64Array>::New();
  values->SetName("LabelValues");
  auto names = vtkSmartPointer<vtkStringArray>::New();
  names->SetName("LabelNames");
  auto colours = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colours->SetName("LabelColours");
  colours->SetNumberOfComponents(4);
  for (const auto& labelEntry : table)
  {
    values->InsertNextValue(labelEntry.first);
    names->InsertNextValue(labelEntry.second.Name);
    const std::array<unsigned char, 4> grey{ { 128, 128, 128, 255 } };
    const std::array<unsigned char, 4>& colour =
      labelEntry.second.HasColour ? labelEntry.second.Colour : grey;
    colours->InsertNextTypedTuple(colour.data());
  }
  fieldData->AddArray(values);
  fieldData->AddArray(names);
  fieldData->AddArray(colours);
}

LabelTable LabelTableArrays(vtkFieldData* fieldData)
{
  LabelTable table;
  auto* values = vtkTypeInt64Array::SafeDownCast(fieldData->GetAbstractArray("LabelValues"));
  auto* names = vtkStringArray::SafeDownCast(fieldData->GetAbstractArray("LabelNames"));
  auto* colours = vtkUnsignedCharArray::SafeDownCast(fieldData->GetAbstractArray("LabelColours"));
  if (!values || !names || !colours || colours->GetNumberOfComponents() != 4 ||
    names->GetNumberOfValues() != values->GetNumberOfValues() ||
    colours->GetNumberOfTuples() != values->GetNumberOfValues())
  {
    return table;
  }
  for (vtkIdType i = 0; i < values->GetNumberOfValues(); ++i)
  {
    LabelEntry& entry = table[values->GetValue(i)];
    entry.Name = names->GetValue(i);
    colours->GetTypedTuple(i, entry.Colour.data());
    entry.HasColour = true;
  }
  return table;
}
}
