// Label tables (Filters/Core/LabelTable.h, Filters/LabelTableFiles.h): every table of
// Debian's mricron-data and hand-made tables of the other formats give their names and
// colours; malformed tables are refused with a message naming the file and line; the
// extractor carries the table as field data, which smoothing and decimation keep.
#include "LabelTable.h"
#include "LabelTableFiles.h"
#include "TestImages.h"
#include "vtkMultiMaterialDecimate.h"
#include "vtkMultiMaterialMarchingCubes.h"
#include "vtkMultiMaterialSmooth.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkShortArray.h>
#include <vtkStringArray.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace
{
namespace fs = std::filesystem;
using m3c::LabelTable;
using m3c::LabelTableFormat;
using Rgba = std::array<unsigned char, 4>;

LabelTable Parse(const std::string& text, const std::string& fileName, LabelTableFormat& format)
{
  LabelTable table;
  std::string error;
  EXPECT_TRUE(m3c::ParseLabelTable(text, fileName, table, format, error)) << error;
  return table;
}

// The message a malformed table gives.
std::string Refusal(const std::string& bytes, const std::string& fileName = "bad.txt")
{
  LabelTable table;
  LabelTableFormat format;
  std::string error;
  EXPECT_FALSE(m3c::ParseLabelTable(bytes, fileName, table, format, error)) << bytes;
  return error;
}

// The table in `path` (empty, with a failure, when it does not read).
LabelTable Read(const std::string& path)
{
  LabelTable table;
  std::string error;
  EXPECT_TRUE(m3c::ReadLabelTable(path, table, error)) << error;
  return table;
}

std::vector<fs::path> AtlasTables(const std::string& extension)
{
  std::vector<fs::path> tables;
  if (fs::is_directory(mmtest::AtlasDirectory))
  {
    for (const auto& file : fs::directory_iterator(mmtest::AtlasDirectory))
    {
      if (file.path().extension() == extension)
      {
        tables.push_back(file.path());
      }
    }
  }
  return tables;
}

// A fresh directory under the system's temporary one.
fs::path ScratchDirectory(const std::string& name)
{
  const fs::path directory = fs::temp_directory_path() / ("m3c-label-table-" + name);
  fs::remove_all(directory);
  fs::create_directories(directory);
  return directory;
}

void Write(const fs::path& path, const std::string& bytes)
{
  std::ofstream(path, std::ios::binary) << bytes;
}

TEST(LabelTable, EveryMricronNamesFileReadsWithItsPalette)
{
  const std::vector<fs::path> tables = AtlasTables(".txt");
  ASSERT_GE(tables.size(), 4u) << "install Debian's mricron-data";
  for (const fs::path& path : tables)
  {
    const LabelTable table = Read(path.string());
    EXPECT_FALSE(table.empty()) << path;
    const bool hasPalette = fs::exists(fs::path(path).replace_extension(".lut"));
    for (const auto& [label, entry] : table)
    {
      EXPECT_FALSE(entry.Name.empty()) << path << " label " << label;
      EXPECT_EQ(entry.Name.find_first_of(" \t\r"), std::string::npos) << path << " " << entry.Name;
      EXPECT_EQ(entry.HasColour, hasPalette) << path << " label " << label;
      EXPECT_EQ(entry.Colour[3], 255);
    }
  }
}

TEST(LabelTable, AalNamesAndColours)
{
  LabelTable table = Read(mmtest::AtlasDirectory + "/aal.nii.txt");
  ASSERT_EQ(table.size(), 116u);
  EXPECT_EQ(table.begin()->first, 1);
  EXPECT_EQ(table.rbegin()->first, 116);
  EXPECT_EQ(table[1].Name, "Precentral_L");
  EXPECT_EQ(table[3].Name, "Frontal_Sup_L"); // the third column (2101) is AAL's code
  EXPECT_EQ(table[116].Name, "Vermis_10");
  // Planar palette: byte i red, 256 + i green, 512 + i blue.
  EXPECT_EQ(table[1].Colour, (Rgba{ 204, 204, 204, 255 }));
  EXPECT_EQ(table[3].Colour, (Rgba{ 203, 149, 149, 255 }));
  EXPECT_EQ(table[5].Colour, (Rgba{ 61, 61, 203, 255 }));
}

TEST(LabelTable, JhuAndAichaTables)
{
  LabelTable jhu = Read(mmtest::AtlasDirectory + "/JHU-WhiteMatter-labels-1mm.nii.txt");
  ASSERT_EQ(jhu.size(), 49u); // tab-separated, with label 0
  EXPECT_EQ(jhu[0].Name, "Unclassified");
  EXPECT_EQ(jhu[48].Name, "Tapetum_L");
  LabelTable aicha = Read(mmtest::AtlasDirectory + "/AICHAmc.nii.txt");
  ASSERT_EQ(aicha.size(), 192u);
  EXPECT_EQ(aicha[192].Name, "N_Thalamus-9");
}

TEST(LabelTable, EveryMricronPaletteHas256Colours)
{
  const std::vector<fs::path> palettes = AtlasTables(".lut");
  ASSERT_GE(palettes.size(), 5u) << "install Debian's mricron-data";
  for (const fs::path& path : palettes)
  {
    const LabelTable table = Read(path.string());
    ASSERT_EQ(table.size(), 256u) << path;
    EXPECT_EQ(table.begin()->first, 0);
    for (const auto& [label, entry] : table)
    {
      EXPECT_TRUE(entry.HasColour && entry.Name.empty()) << path << " label " << label;
    }
  }
}

TEST(LabelTable, ItkSnapLabelDescription)
{
  LabelTableFormat format;
  LabelTable table = Parse("################################################\n"
                           "# ITK-SnAP Label Description File\n"
                           "#  IDX   -R-  -G-  -B-  -A--  VIS MSH  LABEL\n"
                           "    0     0    0    0        0  0  0    \"Clear Label\"\n"
                           "    1   255    0    0        1  1  1    \"Left #1\"\n"
                           "   12     0  128   64      0.5  1  0    \"White matter\"\r\n",
    "seg.label", format);
  EXPECT_EQ(format, LabelTableFormat::ItkSnap);
  ASSERT_EQ(table.size(), 3u);
  EXPECT_EQ(table[0].Name, "Clear Label");
  EXPECT_EQ(table[1].Name, "Left #1");
  EXPECT_EQ(table[0].Colour, (Rgba{ 0, 0, 0, 0 }));
  EXPECT_EQ(table[12].Name, "White matter");
  EXPECT_EQ(table[12].Colour, (Rgba{ 0, 128, 64, 128 }));
  EXPECT_TRUE(table[12].HasColour);
}

TEST(LabelTable, FreeSurferAndSlicerColourTables)
{
  LabelTableFormat format;
  // FreeSurfer gives every label A = 0 and means it opaque.
  LabelTable freeSurfer = Parse("#$Id: FreeSurferColorLUT.txt\n\n"
                                "#No. Label Name:                            R   G   B   A\n"
                                "0   Unknown                                 0   0   0   0\n"
                                "2   Left-Cerebral-White-Matter            245 245 245   0\n"
                                "17  Left-Hippocampus                      220 216  20   0\n",
    "FreeSurferColorLUT.txt", format);
  EXPECT_EQ(format, LabelTableFormat::ColourTable);
  ASSERT_EQ(freeSurfer.size(), 3u);
  EXPECT_EQ(freeSurfer[17].Name, "Left-Hippocampus");
  EXPECT_EQ(freeSurfer[17].Colour, (Rgba{ 220, 216, 20, 255 }));
  // 3D Slicer writes its alpha as 0-255.
  LabelTable slicer = Parse("# Color table file /tmp/seg.ctbl\n# 2 values\n"
                            "0 Background 0 0 0 0\n5 tumor 230 220 70 255\n",
    "seg.ctbl", format);
  EXPECT_EQ(format, LabelTableFormat::ColourTable);
  EXPECT_EQ(slicer[0].Colour, (Rgba{ 0, 0, 0, 0 }));
  EXPECT_EQ(slicer[5].Colour, (Rgba{ 230, 220, 70, 255 }));
}

TEST(LabelTable, NamesWithSpacesAreKeptWhole)
{
  LabelTableFormat format;
  LabelTable table = Parse("1 Left Amygdala\n2 Right  Amygdala  \n3 area 4a\n", "x.txt", format);
  EXPECT_EQ(format, LabelTableFormat::MricronNames);
  EXPECT_EQ(table[1].Name, "Left Amygdala");
  EXPECT_EQ(table[2].Name, "Right  Amygdala");
  EXPECT_EQ(table[3].Name, "area 4a");
  EXPECT_FALSE(table[1].HasColour);
}

TEST(LabelTable, MalformedTablesAreRefusedWithTheLine)
{
  EXPECT_EQ(Refusal("1 Precentral_L\n2 Precentral_R\n1 Again\n"),
    "'bad.txt', line 3: label 1 is listed again (first on line 1)");
  EXPECT_EQ(Refusal("1 a\nnot a label line\n"),
    "'bad.txt', line 2: expected a label and a name, not \"not a label line\"");
  EXPECT_EQ(Refusal("1 a\n2\n"), "'bad.txt', line 2: expected a label and a name, not \"2\"");
  EXPECT_EQ(Refusal("0 Unknown 0 0 0 0\n7 red 300 0 0 0\n"),
    "'bad.txt', line 2: the colour value \"300\" is not an integer from 0 to 255, not \"7 red 300 "
    "0 "
    "0 0\"");
  EXPECT_EQ(Refusal("0 Unknown 0 0 0 0\n7 red 1 2 3\n"),
    "'bad.txt', line 2: expected \"index name R G B A\", not \"7 red 1 2 3\"");
  EXPECT_NE(Refusal("1 0 0 0 2.5 1 1 \"too opaque\"\n").find("opacity \"2.5\""), std::string::npos);
  EXPECT_NE(Refusal("1 0 0 0 1 1 1 \"a\"\n2 0 0 0 1 1 \"b\"\n").find("line 2: expected IDX"),
    std::string::npos);
  EXPECT_NE(Refusal("1 0 0 0 1 1 1 \"unclosed\n").find("line 1"), std::string::npos);
  EXPECT_EQ(Refusal("# only comments\n\n"), "'bad.txt': no label entries");
  EXPECT_EQ(Refusal(""), "'bad.txt': no label entries");
  EXPECT_EQ(
    Refusal(std::string("1 a\n\0\x01\x02 junk", 12)), "'bad.txt': binary data, not a label table");
  EXPECT_EQ(Refusal(std::string(767, '\x10'), "atlas.lut"),
    "'atlas.lut': binary data, not a label table (a mricron .lut palette has exactly 768 bytes, "
    "this one has 767)");
  // A 768-byte file is a palette only under the name .lut.
  EXPECT_EQ(
    Refusal(std::string(768, '\x10'), "atlas.txt"), "'atlas.txt': binary data, not a label table");
}

TEST(LabelTable, FilesAreFoundBesideTheImage)
{
  ASSERT_EQ(m3c::FindLabelTable(mmtest::AtlasDirectory + "/aal.nii.gz"),
    mmtest::AtlasDirectory + "/aal.nii.txt");
  EXPECT_EQ(m3c::FindLabelTable(mmtest::AtlasDirectory + "/brodmann.nii.gz"),
    mmtest::AtlasDirectory + "/brodmann.nii.lut");
  EXPECT_EQ(m3c::FindLabelTable(mmtest::AtlasDirectory + "/ch2.nii.gz"), "");

  const fs::path directory = ScratchDirectory("find");
  Write(directory / "seg.lut", std::string(768, '\0'));
  EXPECT_EQ(
    m3c::FindLabelTable((directory / "seg.nrrd").string()), (directory / "seg.lut").string());
  Write(directory / "seg.label", "1 0 0 0 1 1 1 \"a\"\n");
  EXPECT_EQ(
    m3c::FindLabelTable((directory / "seg.nrrd").string()), (directory / "seg.label").string());
  Write(directory / "seg.nrrd.ctbl", "1 a 1 2 3 255\n");
  EXPECT_EQ(
    m3c::FindLabelTable((directory / "seg.nrrd").string()), (directory / "seg.nrrd.ctbl").string());
  fs::create_directory(directory / "seg.nrrd.txt"); // a directory is no table
  EXPECT_EQ(
    m3c::FindLabelTable((directory / "seg.nrrd").string()), (directory / "seg.nrrd.ctbl").string());
  fs::remove_all(directory);
}

TEST(LabelTable, UnreadableFilesAndBadPalettesAreRefused)
{
  const fs::path directory = ScratchDirectory("read");
  LabelTable table;
  std::string error;
  EXPECT_FALSE(m3c::ReadLabelTable((directory / "none.txt").string(), table, error));
  EXPECT_EQ(
    error, "cannot read the label table '" + (directory / "none.txt").string() + "': no such file");
  // The palette beside a names file must be a palette.
  Write(directory / "seg.txt", "1 a\n");
  Write(directory / "seg.lut", "junk\x01");
  EXPECT_FALSE(m3c::ReadLabelTable((directory / "seg.txt").string(), table, error));
  EXPECT_NE(error.find("seg.lut': binary data"), std::string::npos) << error;
  fs::remove_all(directory);
}

// Two boxes, labels 1 and 2 (as int16), in background 0.
vtkSmartPointer<vtkImageData> TwoBoxes(short second)
{
  const int dims[3] = { 6, 5, 5 };
  std::vector<long long> labels(6 * 5 * 5, 0);
  for (int z = 1; z < 4; ++z)
  {
    for (int y = 1; y < 4; ++y)
    {
      for (int x = 1; x < 5; ++x)
      {
        labels[x + 6 * (y + 5 * z)] = x < 3 ? 1 : second;
      }
    }
  }
  return mmtest::MakeImage<vtkShortArray>(dims, labels);
}

// The texts of one kind of event (warnings or errors) that an object sends.
struct Messages
{
  Messages(vtkObject* object, unsigned long event)
  {
    vtkNew<vtkCallbackCommand> command;
    command->SetCallback(Collect);
    command->SetClientData(this);
    object->AddObserver(event, command);
  }

  static void Collect(vtkObject*, unsigned long, void* clientData, void* callData)
  {
    static_cast<Messages*>(clientData)->Texts.push_back(static_cast<const char*>(callData));
  }

  std::vector<std::string> Texts;
};

// Updates `filter`; the one message of kind `event` it sent, or what went wrong.
std::string OnlyMessage(vtkAlgorithm* filter, unsigned long event)
{
  Messages messages(filter, event);
  filter->Update();
  return messages.Texts.size() == 1
    ? messages.Texts[0]
    : std::to_string(messages.Texts.size()) + " messages instead of one";
}

// The extractor on TwoBoxes(second) with `text` as its label table file `name`.
vtkSmartPointer<vtkMultiMaterialMarchingCubes> BoxesWithTable(
  const fs::path& directory, const std::string& name, const std::string& text, short second)
{
  Write(directory / name, text);
  auto extract = vtkSmartPointer<vtkMultiMaterialMarchingCubes>::New();
  extract->SetInputData(TwoBoxes(second));
  extract->SetLabelTableFileName((directory / name).string().c_str());
  return extract;
}

TEST(LabelTableFilters, ExtractorCarriesTheTableThroughSmoothAndDecimate)
{
  const fs::path directory = ScratchDirectory("filters");
  auto extract = BoxesWithTable(
    directory, "boxes.ctbl", "0 Background 0 0 0 0\n1 left 255 0 0 255\n2 right 0 0 255 128\n", 2);
  Messages warnings(extract, vtkCommand::WarningEvent);
  vtkNew<vtkMultiMaterialSmooth> smooth;
  smooth->SetInputConnection(extract->GetOutputPort());
  vtkNew<vtkMultiMaterialDecimate> decimate;
  decimate->SetInputConnection(smooth->GetOutputPort());
  decimate->SetTargetReduction(0.5);
  decimate->Update();
  EXPECT_TRUE(warnings.Texts.empty());
  for (vtkPolyData* surface : { extract->GetOutput(), smooth->GetOutput(), decimate->GetOutput() })
  {
    ASSERT_GT(surface->GetNumberOfCells(), 0);
    const LabelTable table = m3c::LabelTableArrays(surface->GetFieldData());
    ASSERT_EQ(table.size(), 3u);
    EXPECT_EQ(table.at(1).Name, "left");
    EXPECT_EQ(table.at(2).Name, "right");
    EXPECT_EQ(table.at(2).Colour, (Rgba{ 0, 0, 255, 128 }));
    EXPECT_EQ(table.at(0).Name, "Background");
  }
  fs::remove_all(directory);
}

TEST(LabelTableFilters, UnlistedLabelsAreNamedInAWarning)
{
  const fs::path directory = ScratchDirectory("unlisted");
  auto extract = BoxesWithTable(directory, "boxes.txt", "1 left\n", 7);
  const std::string warning = OnlyMessage(extract, vtkCommand::WarningEvent);
  EXPECT_NE(warning.find("has no entry for the labels 7 of the image"), std::string::npos)
    << warning;
  const LabelTable table = m3c::LabelTableArrays(extract->GetOutput()->GetFieldData());
  ASSERT_EQ(table.size(), 1u); // label 7 has no name rather than a wrong one
  EXPECT_EQ(table.at(1).Colour, (Rgba{ 128, 128, 128, 255 })); // no colour in a names file
  fs::remove_all(directory);
}

TEST(LabelTableFilters, BadTableIsAnErrorWithEmptyOutput)
{
  const fs::path directory = ScratchDirectory("bad");
  auto extract = BoxesWithTable(directory, "boxes.txt", "1 left\n1 again\n", 2);
  const std::string error = OnlyMessage(extract, vtkCommand::ErrorEvent);
  EXPECT_NE(error.find("boxes.txt', line 2: label 1 is listed again"), std::string::npos) << error;
  EXPECT_EQ(extract->GetOutput()->GetNumberOfCells(), 0);
  fs::remove_all(directory);
}

TEST(LabelTableFilters, AalSurfaceCarriesTheAtlasNames)
{
  auto image = mmtest::ReadAtlas("aal.nii.gz");
  ASSERT_TRUE(image) << "install Debian's mricron-data";
  vtkNew<vtkMultiMaterialMarchingCubes> extract;
  extract->SetInputData(image);
  extract->SetLabelTableFileName((mmtest::AtlasDirectory + "/aal.nii.txt").c_str());
  Messages warnings(extract, vtkCommand::WarningEvent);
  extract->Update();
  EXPECT_TRUE(warnings.Texts.empty()); // every label of the atlas has a name
  vtkFieldData* fieldData = extract->GetOutput()->GetFieldData();
  auto* names = vtkStringArray::SafeDownCast(fieldData->GetAbstractArray("LabelNames"));
  ASSERT_TRUE(names);
  ASSERT_EQ(names->GetNumberOfValues(), 116);
  EXPECT_EQ(names->GetValue(0), "Precentral_L");
  EXPECT_EQ(names->GetValue(115), "Vermis_10");
  const LabelTable table = m3c::LabelTableArrays(fieldData);
  ASSERT_EQ(table.size(), 116u);
  EXPECT_EQ(table.at(37).Name, "Hippocampus_L");
  EXPECT_EQ(table.at(5).Colour, (Rgba{ 61, 61, 203, 255 }));
}
}
