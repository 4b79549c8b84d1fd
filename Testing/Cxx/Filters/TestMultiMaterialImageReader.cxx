// vtkMultiMaterialImageReader: every format it reads gives the written image back, and
// every malformed file the m3c tool's tests cover (Testing/Tool/test_m3c_bad_input.py)
// is refused by the class itself with one error naming the file and the problem, an empty
// output and an error code, before VTK 9.1's reader can crash or hang on it. A 3D Slicer
// segmentation gives its segments' label table, and one layer at a time of a multi-layer
// one, read whole where VTK 9.1's NRRD reader would not.
#include "vtkMultiMaterialImageReader.h"
#include "vtkMultiMaterialMarchingCubes.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkErrorCode.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkMetaImageWriter.h>
#include <vtkNIFTIImageWriter.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkShortArray.h>
#include <vtkStringArray.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLImageDataWriter.h>
#include <vtk_zlib.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

namespace
{
namespace fs = std::filesystem;

// 11 x 8 x 9 points of int16: two touching boxes (1, 2) and one voxel (3) in background 0;
// more than 9 along x, or VTK's NRRD reader takes the x axis for vector components.
vtkSmartPointer<vtkImageData> ThreeBoxes()
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(11, 8, 9);
  image->SetSpacing(0.5, 0.75, 1.25);
  image->SetOrigin(10.0, -3.0, 2.0);
  vtkNew<vtkShortArray> labels;
  labels->SetName("labels");
  labels->SetNumberOfValues(11 * 8 * 9);
  for (int z = 0; z < 9; ++z)
  {
    for (int y = 0; y < 8; ++y)
    {
      for (int x = 0; x < 11; ++x)
      {
        const bool box = z >= 1 && z < 4 && y >= 1 && y < 4;
        const short label = box && x >= 1 && x < 4 ? 1
          : box && x >= 4                          ? 2
          : (z == 6 && y == 6 && x == 5)           ? 3
                                                   : 0;
        labels->SetValue(x + 11 * (y + 8 * z), label);
      }
    }
  }
  image->GetPointData()->SetScalars(labels);
  return image;
}

std::string ReadBytes(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return { std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>() };
}

void WriteBytes(const std::string& path, const std::string& bytes)
{
  std::ofstream(path, std::ios::binary) << bytes;
}

void WriteGzip(const std::string& path, const std::string& bytes)
{
  gzFile file = gzopen(path.c_str(), "wb");
  ASSERT_TRUE(file);
  ASSERT_EQ(gzwrite(file, bytes.data(), static_cast<unsigned>(bytes.size())),
    static_cast<int>(bytes.size()));
  gzclose(file);
}

// What a read gave: the executive's result, the reader's errors and warnings, its output.
struct Read
{
  bool Succeeded = false;
  std::vector<std::string> Errors;
  std::vector<std::string> Warnings;
  unsigned long ErrorCode = 0;
  vtkSmartPointer<vtkImageData> Image;
};

Read ReadWith(vtkMultiMaterialImageReader* reader, const std::string& path)
{
  Read read;
  vtkNew<vtkCallbackCommand> onMessage;
  onMessage->SetClientData(&read);
  onMessage->SetCallback(
    [](vtkObject*, unsigned long event, void* clientData, void* callData)
    {
      auto* seen = static_cast<Read*>(clientData);
      if (event == vtkCommand::WarningEvent)
      {
        seen->Warnings.emplace_back(callData ? static_cast<const char*>(callData) : "");
      }
      else
      {
        seen->Errors.emplace_back(callData ? static_cast<const char*>(callData) : "");
      }
    });
  const unsigned long errorTag = reader->AddObserver(vtkCommand::ErrorEvent, onMessage);
  const unsigned long warningTag = reader->AddObserver(vtkCommand::WarningEvent, onMessage);
  reader->SetFileName(path.c_str());
  read.Succeeded = reader->GetExecutive()->Update() != 0;
  read.ErrorCode = reader->GetErrorCode();
  read.Image = reader->GetOutput();
  reader->RemoveObserver(errorTag);
  reader->RemoveObserver(warningTag);
  return read;
}

Read ReadFile(const std::string& path)
{
  vtkNew<vtkMultiMaterialImageReader> reader;
  return ReadWith(reader, path);
}

// One error that names the file and `mentions`, a failed update, no image, an error code.
void ExpectRefused(const Read& read, const std::string& path, const std::string& mentions = "")
{
  ASSERT_EQ(read.Errors.size(), 1u) << path;
  EXPECT_NE(read.Errors[0].find(path), std::string::npos) << read.Errors[0];
  EXPECT_NE(read.Errors[0].find(mentions), std::string::npos) << read.Errors[0];
  EXPECT_FALSE(read.Succeeded) << path;
  EXPECT_NE(read.ErrorCode, static_cast<unsigned long>(vtkErrorCode::NoError)) << path;
  ASSERT_TRUE(read.Image);
  EXPECT_EQ(read.Image->GetNumberOfPoints(), 0) << path;
}

// What a format keeps of the image's geometry besides its extent.
enum class Kept
{
  SpacingAndOrigin,
  Spacing, // NIfTI: the origin goes to the q-form, which vtkNIFTIImageReader leaves aside
  Nothing  // NRRD without "space"
};

// The image as written: extent, every label and the geometry the format keeps.
void ExpectThreeBoxes(
  const Read& read, const std::string& path, Kept geometry = Kept::SpacingAndOrigin)
{
  ASSERT_TRUE(read.Succeeded) << path << ": " << (read.Errors.empty() ? "" : read.Errors[0]);
  EXPECT_TRUE(read.Errors.empty()) << path;
  EXPECT_EQ(read.ErrorCode, static_cast<unsigned long>(vtkErrorCode::NoError));
  const vtkSmartPointer<vtkImageData> expected = ThreeBoxes();
  int dims[3];
  read.Image->GetDimensions(dims);
  EXPECT_EQ(dims[0], 11) << path;
  EXPECT_EQ(dims[1], 8) << path;
  EXPECT_EQ(dims[2], 9) << path;
  for (int axis = 0; axis < 3 && geometry != Kept::Nothing; ++axis)
  {
    EXPECT_NEAR(read.Image->GetSpacing()[axis], expected->GetSpacing()[axis], 1e-6) << path;
    if (geometry == Kept::SpacingAndOrigin)
    {
      EXPECT_NEAR(read.Image->GetOrigin()[axis], expected->GetOrigin()[axis], 1e-6) << path;
    }
  }
  vtkDataArray* labels = read.Image->GetPointData()->GetScalars();
  ASSERT_TRUE(labels) << path;
  ASSERT_EQ(labels->GetNumberOfTuples(), 11 * 8 * 9) << path;
  vtkDataArray* written = expected->GetPointData()->GetScalars();
  for (vtkIdType i = 0; i < labels->GetNumberOfTuples(); ++i)
  {
    ASSERT_EQ(labels->GetComponent(i, 0), written->GetComponent(i, 0)) << path << " at " << i;
  }
}

class ImageReader : public ::testing::Test
{
protected:
  void SetUp() override
  {
    char pattern[] = "/tmp/m3c-reader-test-XXXXXX";
    ASSERT_TRUE(mkdtemp(pattern));
    this->Directory = pattern;
  }
  void TearDown() override { fs::remove_all(this->Directory); }

  std::string Path(const std::string& name) const { return this->Directory + "/" + name; }

  std::string WriteNifti(const std::string& name, int version = 1) const
  {
    vtkNew<vtkNIFTIImageWriter> writer;
    writer->SetNIFTIVersion(version);
    writer->SetInputData(ThreeBoxes());
    writer->SetFileName(this->Path(name).c_str());
    writer->Write();
    return this->Path(name);
  }

  std::string WriteMetaImage(const std::string& name, bool compressed) const
  {
    vtkNew<vtkMetaImageWriter> writer;
    writer->SetCompression(compressed);
    writer->SetInputData(ThreeBoxes());
    writer->SetFileName(this->Path(name).c_str());
    writer->Write();
    return this->Path(name);
  }

  // A NRRD header (fields after the common ones) and the raw labels (VTK 9.1 writes no
  // NRRD).
  std::string WriteNrrd(const std::string& name, const std::string& fields) const
  {
    const vtkSmartPointer<vtkImageData> image = ThreeBoxes();
    vtkDataArray* labels = image->GetPointData()->GetScalars();
    const std::string data(static_cast<const char*>(labels->GetVoidPointer(0)),
      static_cast<std::size_t>(labels->GetNumberOfValues()) * sizeof(short));
    WriteBytes(this->Path(name),
      "NRRD0004\ntype: int16\nencoding: raw\nendian: little\n" + fields + "\n" + data);
    return this->Path(name);
  }

  std::string Directory;
};

const std::string NrrdShape = "dimension: 3\nsizes: 11 8 9\nspacings: 0.5 0.75 1.25\n";

TEST_F(ImageReader, ReadsEveryFormatBack)
{
  ExpectThreeBoxes(ReadFile(this->WriteNifti("boxes.nii")), "boxes.nii", Kept::Spacing);
  ExpectThreeBoxes(ReadFile(this->WriteNifti("boxes.nii.gz")), "boxes.nii.gz", Kept::Spacing);
  ExpectThreeBoxes(ReadFile(this->WriteNifti("boxes-2.nii", 2)), "boxes-2.nii", Kept::Spacing);
  ExpectThreeBoxes(ReadFile(this->WriteMetaImage("boxes.mha", false)), "boxes.mha");
  ExpectThreeBoxes(ReadFile(this->WriteMetaImage("packed.mha", true)), "packed.mha");
  ExpectThreeBoxes(ReadFile(this->WriteMetaImage("boxes.mhd", false)), "boxes.mhd");
  ExpectThreeBoxes(ReadFile(this->WriteNrrd("boxes.nrrd", NrrdShape)), "boxes.nrrd", Kept::Spacing);
  vtkNew<vtkXMLImageDataWriter> vti;
  vti->SetInputData(ThreeBoxes());
  vti->SetFileName(this->Path("boxes.vti").c_str());
  vti->Write();
  ExpectThreeBoxes(ReadFile(this->Path("boxes.vti")), "boxes.vti");
}

TEST_F(ImageReader, PicksTheReaderByExtensionInAnyCase)
{
  EXPECT_STREQ(vtkMultiMaterialImageReader::GetFormatName("a/b.NII.GZ"), "NIfTI");
  EXPECT_STREQ(vtkMultiMaterialImageReader::GetFormatName("b.Mhd"), "MetaImage");
  EXPECT_STREQ(vtkMultiMaterialImageReader::GetFormatName("b.nrrd"), "NRRD");
  EXPECT_STREQ(vtkMultiMaterialImageReader::GetFormatName("b.vti"), "VTK XML image");
  EXPECT_EQ(vtkMultiMaterialImageReader::GetFormatName("b.png"), nullptr);
  EXPECT_EQ(vtkMultiMaterialImageReader::GetFormatName(".nii"), nullptr); // a name, no extension
  fs::copy_file(this->WriteNifti("boxes.nii.gz"), this->Path("BOXES.NII.GZ"));
  ExpectThreeBoxes(ReadFile(this->Path("BOXES.NII.GZ")), "BOXES.NII.GZ", Kept::Spacing);
}

TEST_F(ImageReader, ReadsTheRequestedExtent)
{
  vtkNew<vtkMultiMaterialImageReader> reader;
  reader->SetFileName(this->WriteNifti("boxes.nii").c_str());
  const int extent[6] = { 1, 4, 0, 3, 2, 5 };
  ASSERT_EQ(reader->UpdateExtent(extent), 1);
  int got[6];
  reader->GetOutput()->GetExtent(got);
  for (int k = 0; k < 6; ++k)
  {
    EXPECT_EQ(got[k], extent[k]);
  }
  const vtkSmartPointer<vtkImageData> whole = ThreeBoxes();
  for (int z = extent[4]; z <= extent[5]; ++z)
  {
    for (int x = extent[0]; x <= extent[1]; ++x)
    {
      EXPECT_EQ(reader->GetOutput()->GetScalarComponentAsDouble(x, 2, z, 0),
        whole->GetScalarComponentAsDouble(x, 2, z, 0));
    }
  }
}

TEST_F(ImageReader, RefusesWhatItCannotOpen)
{
  const Read unnamed = ReadFile("");
  ExpectRefused(unnamed, "", "FileName");
  EXPECT_EQ(unnamed.ErrorCode, static_cast<unsigned long>(vtkErrorCode::NoFileNameError));

  WriteBytes(this->Path("picture.png"), "not an image");
  ExpectRefused(ReadFile(this->Path("picture.png")), this->Path("picture.png"), "extension");
  const Read missing = ReadFile(this->Path("missing.nii.gz"));
  ExpectRefused(missing, this->Path("missing.nii.gz"), "No such file");
  EXPECT_EQ(missing.ErrorCode, static_cast<unsigned long>(vtkErrorCode::CannotOpenFileError));
  for (const char* name : { "looks-like.vti", "looks-like.nii.gz" })
  {
    fs::create_directory(this->Path(name));
    ExpectRefused(ReadFile(this->Path(name)), this->Path(name), "directory");
  }
}

TEST_F(ImageReader, RefusesEmptyFiles)
{
  for (const char* name :
    { "empty.nii", "empty.nii.gz", "empty.vti", "empty.mha", "empty.mhd", "empty.nrrd" })
  {
    WriteBytes(this->Path(name), "");
    ExpectRefused(ReadFile(this->Path(name)), this->Path(name));
  }
}

TEST_F(ImageReader, RefusesNiftiHeadersTheReaderCrashesOn)
{
  const std::map<int, std::string> originals = { { 1, ReadBytes(this->WriteNifti("one.nii", 1)) },
    { 2, ReadBytes(this->WriteNifti("two.nii", 2)) } };
  struct Patch
  {
    const char* Name;
    int Version;
    std::size_t Offset;
    std::vector<std::int16_t> Shorts; // little-endian int16 values from Offset, or
    double Value;                     // one value of Kind at Offset
    char Kind;                        // 'f' float, 'i' int32, 'q' int64, 'c' char
    const char* Mentions;
  };
  const double nan = std::nan("");
  const Patch patches[] = {
    { "unknown-datatype", 1, 70, { 10280 }, 0, 0, "datatype 10280" },
    { "float128", 1, 70, { 1536, 128 }, 0, 0, "datatype 1536" },
    { "bitpix", 1, 72, { 8 }, 0, 0, "bitpix" },
    { "no-dimensions", 1, 40, { 0 }, 0, 0, "dimensions" },
    { "zero-size", 1, 44, { 0 }, 0, 0, "dimension 2" },
    { "negative-size", 1, 42, { -5 }, 0, 0, "dimension 1" },
    { "huge-size", 1, 42, { 32767, 32767, 32767 }, 0, 0, "shorter" },
    { "negative-vox-offset", 1, 108, {}, -16.0, 'f', "vox_offset" },
    { "nan-vox-offset", 1, 108, {}, nan, 'f', "vox_offset" },
    { "far-vox-offset", 1, 108, {}, 1e9, 'f', "shorter" },
    { "sizeof-hdr", 1, 0, {}, 349, 'i', "sizeof_hdr" },
    { "nifti2-unknown-datatype", 2, 12, { 10280 }, 0, 0, "datatype 10280" },
    { "nifti2-int64-size", 2, 24, {}, std::ldexp(1.0, 40), 'q', "dimension 1" },
    { "nifti3-signature", 2, 6, {}, '3', 'c', "signature" },
  };
  for (const Patch& patch : patches)
  {
    std::string bytes = originals.at(patch.Version);
    for (std::size_t i = 0; i < patch.Shorts.size(); ++i)
    {
      std::memcpy(&bytes[patch.Offset + 2 * i], &patch.Shorts[i], 2);
    }
    const float asFloat = static_cast<float>(patch.Value);
    const std::int32_t asInt = static_cast<std::int32_t>(patch.Value);
    const std::int64_t asLong = static_cast<std::int64_t>(patch.Value);
    const char asChar = static_cast<char>(patch.Value);
    switch (patch.Kind)
    {
      case 'f':
        std::memcpy(&bytes[patch.Offset], &asFloat, 4);
        break;
      case 'i':
        std::memcpy(&bytes[patch.Offset], &asInt, 4);
        break;
      case 'q':
        std::memcpy(&bytes[patch.Offset], &asLong, 8);
        break;
      case 'c':
        bytes[patch.Offset] = asChar;
        break;
    }
    const std::string path = this->Path(std::string(patch.Name) + ".nii");
    WriteBytes(path, bytes);
    ExpectRefused(ReadFile(path), path, patch.Mentions);
    if (patch.Version == 1 && std::string(patch.Name) == "unknown-datatype")
    {
      WriteGzip(path + ".gz", bytes);
      ExpectRefused(ReadFile(path + ".gz"), path + ".gz", patch.Mentions);
    }
  }
  // The fuzzer's find (its first byte picks the format).
  const std::string fuzzed =
    ReadBytes(MULTIMATERIAL_FUZZ_DIR "/regressions/FuzzImageReaders/nifti-unknown-datatype-sigbus");
  ASSERT_GT(fuzzed.size(), 1u);
  WriteBytes(this->Path("fuzzed.nii"), fuzzed.substr(1));
  ExpectRefused(ReadFile(this->Path("fuzzed.nii")), this->Path("fuzzed.nii"), "datatype 10280");
}

TEST_F(ImageReader, RefusesTruncatedNifti)
{
  const std::string whole = ReadBytes(this->WriteNifti("whole.nii"));
  const std::map<std::string, std::string> plain = { { "half-data.nii",
                                                       whole.substr(0, whole.size() / 2) },
    { "header-only.nii", whole.substr(0, 352) } };
  for (const auto& [name, bytes] : plain)
  {
    WriteBytes(this->Path(name), bytes);
    ExpectRefused(ReadFile(this->Path(name)), this->Path(name), "shorter");
  }
  const std::map<std::string, std::string> packed = { { "half-data.nii.gz",
                                                        whole.substr(0, whole.size() / 2) },
    { "header-only.nii.gz", whole.substr(0, 352) }, { "cut-header.nii.gz", whole.substr(0, 100) } };
  for (const auto& [name, bytes] : packed)
  {
    WriteGzip(this->Path(name), bytes);
    ExpectRefused(ReadFile(this->Path(name)), this->Path(name));
  }
  // A deflate stream cut short.
  WriteGzip(this->Path("deflated.nii.gz"), whole);
  const std::string deflated = ReadBytes(this->Path("deflated.nii.gz"));
  WriteBytes(this->Path("cut.nii.gz"), deflated.substr(0, deflated.size() / 2));
  ExpectRefused(ReadFile(this->Path("cut.nii.gz")), this->Path("cut.nii.gz"));
}

TEST_F(ImageReader, RefusesNrrdHeadersTheReaderCrashesOrHangsOn)
{
  const std::pair<const char*, const char*> cases[] = {
    { "", "without sizes" },
    { "dimension: 1\nsizes: 1000\n", "1 axes" },
    // A first size of at most 9 is taken for vector components.
    { "dimension: 2\nsizes: 4 250\n", "1 axes" },
    { "dimension: 3\nsizes: 10 0 10\n", "size below 1" },
    { "sizes: 10 10 10\ndimension: 3\n", "dimension" },
    { "dimension: 3\nsizes: 10 10 10\ndata file: \n", "empty data file" },
    { "dimension: 3\nsizes: 10 10 10\ndata file: %s%s 1 9 1\n", "several files" },
  };
  int number = 0;
  for (const auto& [fields, mentions] : cases)
  {
    const std::string path = this->WriteNrrd("case-" + std::to_string(number++) + ".nrrd", fields);
    ExpectRefused(ReadFile(path), path, mentions);
  }
  WriteBytes(this->Path("no-magic.nrrd"), "type: int16\n" + NrrdShape + "\n");
  ExpectRefused(ReadFile(this->Path("no-magic.nrrd")), this->Path("no-magic.nrrd"), "magic");
}

TEST_F(ImageReader, RefusesMetaImageHeadersMetaIOOverflowsOn)
{
  const std::string data(10 * 10 * 10, '\0');
  auto header = [](const std::string& fields, const std::string& dataFile)
  {
    return "ObjectType = Image\n" + fields +
      "DimSize = 10 10 10\nElementType = MET_UCHAR\nElementDataFile = " + dataFile + "\n";
  };
  const struct
  {
    const char* Name;
    std::string Bytes;
    const char* Mentions;
  } cases[] = {
    { "long-name.mha", header(std::string(300, 'X') + " = 1\nNDims = 3\n", "LOCAL") + data,
      "254 characters" },
    { "many-dimensions.mha", header("NDims = 300\n", "LOCAL") + data, "NDims" },
    { "data-file-pattern.mha", header("NDims = 3\n", "slice%\x01.raw 1 10 1") + data, "pattern" },
    { "packed-without-size.mha",
      header("NDims = 3\nCompressedData = True\n", "LOCAL") + data.substr(0, 50),
      "CompressedDataSize" },
    // MetaIO only prints that the data is short, and returns an image.
    { "truncated.mha", header("NDims = 3\n", "LOCAL") + data.substr(0, 17), "shorter" },
    { "truncated.mhd", header("NDims = 3\n", "truncated.raw"), "shorter" },
    { "no-data.mhd", header("NDims = 3\n", "absent.raw"), "absent.raw" },
  };
  WriteBytes(this->Path("truncated.raw"), data.substr(0, 999));
  for (const auto& entry : cases)
  {
    const std::string path = this->Path(entry.Name);
    WriteBytes(path, entry.Bytes);
    ExpectRefused(ReadFile(path), path, entry.Mentions);
  }
  // Exactly as long as announced: read.
  WriteBytes(this->Path("exact.mha"), header("NDims = 3\n", "LOCAL") + data);
  const Read exact = ReadFile(this->Path("exact.mha"));
  EXPECT_TRUE(exact.Succeeded);
  EXPECT_EQ(exact.Image->GetNumberOfPoints(), 1000);
}

TEST_F(ImageReader, PassesTheInnerReadersErrorOn)
{
  WriteBytes(this->Path("broken.vti"), "<VTKFile type='ImageData'><broken");
  const Read read = ReadFile(this->Path("broken.vti"));
  ExpectRefused(read, this->Path("broken.vti"));
  // The inner reader's own words, without VTK's decoration.
  EXPECT_EQ(read.Errors[0].find("vtkXMLImageDataReader ("), std::string::npos) << read.Errors[0];
}

TEST_F(ImageReader, ReadsAgainAfterARefusal)
{
  vtkNew<vtkMultiMaterialImageReader> reader;
  WriteBytes(this->Path("empty.nii"), "");
  ExpectRefused(ReadWith(reader, this->Path("empty.nii")), this->Path("empty.nii"));
  ExpectThreeBoxes(ReadWith(reader, this->WriteNifti("boxes.nii")), "boxes.nii", Kept::Spacing);
  WriteBytes(this->Path("empty.vti"), "");
  ExpectRefused(ReadWith(reader, this->Path("empty.vti")), this->Path("empty.vti"));
  ExpectThreeBoxes(ReadWith(reader, this->WriteMetaImage("boxes.mha", false)), "boxes.mha");
}

TEST(ImageReaderAtlas, PassesWarningsOnAsWarnings)
{
  const std::string atlas = "/usr/share/mricron/templates/JHU-WhiteMatter-labels-2mm.nii.gz";
  if (!fs::exists(atlas))
  {
    GTEST_SKIP() << "mricron-data not installed";
  }
  // VTK's NIfTI reader warns that this atlas' s-form is flipped against its q-form.
  const Read read = ReadFile(atlas);
  EXPECT_TRUE(read.Succeeded);
  EXPECT_TRUE(read.Errors.empty());
  EXPECT_GE(read.Warnings.size(), 1u);
  int dims[3];
  read.Image->GetDimensions(dims);
  EXPECT_EQ(dims[0] * dims[1] * dims[2], 91 * 109 * 91);
}

// A second layer that overlaps both boxes of ThreeBoxes: label 1 in a box across them.
short OverlapLabel(int x, int y, int z)
{
  return x >= 2 && x < 7 && y >= 2 && y < 6 && z >= 2 && z < 7 ? 1 : 0;
}

// Segment<index>_ fields as 3D Slicer writes them.
std::string SegmentFields(int index, const std::string& name, int label, int layer,
  const std::string& colour = "0.5 0.25 1")
{
  const std::string key = "Segment" + std::to_string(index) + "_";
  return key + "Color:=" + colour + "\n" + key + "ColorAutoGenerated:=0\n" + key +
    "Extent:=0 10 0 7 0 8\n" + key + "ID:=Segment_" + std::to_string(index + 1) + "\n" + key +
    "LabelValue:=" + std::to_string(label) + "\n" + key + "Layer:=" + std::to_string(layer) + "\n" +
    key + "Name:=" + name + "\n" + key + "NameAutoGenerated:=0\n" + key +
    "Tags:=TerminologyEntry:Segmentation category and type - 3D Slicer General Anatomy "
    "list~^^~^^|\n";
}

// A .seg.nrrd as 3D Slicer writes it: "space" before "sizes" (which makes VTK 9.1's reader
// drop the last axis of a 4D file), the segments' fields, then the int16 labels of
// ThreeBoxes (one layer: a 3D file) or of ThreeBoxes and the overlap, interleaved (two
// layers: a 4D file whose first axis, of kind "list", holds the layers); with `truncated`,
// only the first half of the values.
void WriteSegmentation(const std::string& path, int layers, const std::string& segments, bool gzip,
  bool truncated = false)
{
  const vtkSmartPointer<vtkImageData> image = ThreeBoxes();
  vtkDataArray* labels = image->GetPointData()->GetScalars();
  std::vector<short> values;
  for (int z = 0; z < 9; ++z)
  {
    for (int y = 0; y < 8; ++y)
    {
      for (int x = 0; x < 11; ++x)
      {
        values.push_back(static_cast<short>(labels->GetComponent(x + 11 * (y + 8 * z), 0)));
        if (layers == 2)
        {
          values.push_back(OverlapLabel(x, y, z));
        }
      }
    }
  }
  const std::string list = layers == 2 ? "list " : "";
  const std::string header = "NRRD0004\n# Complete NRRD file format specification at:\n"
                             "type: short\ndimension: " +
    std::to_string(layers == 2 ? 4 : 3) +
    "\nspace: left-posterior-superior\nsizes: " + (layers == 2 ? "2 " : "") +
    "11 8 9\nspace directions: " + (layers == 2 ? "none " : "") +
    "(0.5,0,0) (0,0.75,0) (0,0,1.25)\nkinds: " + list + "domain domain domain\n" +
    "endian: little\nencoding: " + (gzip ? "gzip" : "raw") + "\nspace origin: (10,-3,2)\n" +
    segments + "Segmentation_MasterRepresentation:=Binary labelmap\n" +
    "Segmentation_ReferenceImageExtentOffset:=0 0 0\n\n";
  const std::string data(reinterpret_cast<const char*>(values.data()),
    values.size() * sizeof(short) / (truncated ? 2 : 1));
  if (!gzip)
  {
    WriteBytes(path, header + data);
    return;
  }
  const std::string deflated = path + ".data.gz";
  WriteGzip(deflated, data);
  WriteBytes(path, header + ReadBytes(deflated));
  fs::remove(deflated);
}

const std::string BoxSegments = SegmentFields(0, "Left box", 1, 0, "1 0 0") +
  SegmentFields(1, "Right box", 2, 0, "0 0.5 1") + SegmentFields(2, "Dot", 3, 0, "0 1 0");

// The label table the image's field data carries (LabelValues, LabelNames, LabelColours).
std::vector<std::string> TableOf(vtkDataObject* data)
{
  std::vector<std::string> rows;
  auto* values =
    vtkTypeInt64Array::SafeDownCast(data->GetFieldData()->GetAbstractArray("LabelValues"));
  auto* names = vtkStringArray::SafeDownCast(data->GetFieldData()->GetAbstractArray("LabelNames"));
  auto* colours =
    vtkUnsignedCharArray::SafeDownCast(data->GetFieldData()->GetAbstractArray("LabelColours"));
  if (!values || !names || !colours)
  {
    return rows;
  }
  for (vtkIdType i = 0; i < values->GetNumberOfValues(); ++i)
  {
    std::string row = std::to_string(values->GetValue(i)) + " " + names->GetValue(i);
    for (int c = 0; c < 4; ++c)
    {
      row += " " + std::to_string(colours->GetTypedComponent(i, c));
    }
    rows.push_back(row);
  }
  return rows;
}

TEST_F(ImageReader, ReadsASlicerSegmentationWithItsSegments)
{
  for (const bool gzip : { true, false })
  {
    const std::string path = this->Path(gzip ? "boxes.seg.nrrd" : "raw.seg.nrrd");
    WriteSegmentation(path, 1, BoxSegments, gzip);
    const Read read = ReadFile(path);
    ExpectThreeBoxes(read, path);
    EXPECT_TRUE(read.Warnings.empty()) << read.Warnings.front();
    const std::vector<std::string> table{ "1 Left box 255 0 0 255", "2 Right box 0 128 255 255",
      "3 Dot 0 255 0 255" };
    EXPECT_EQ(TableOf(read.Image), table) << path;
    // The extractor carries the segments on; a table file given to it would win.
    vtkNew<vtkMultiMaterialMarchingCubes> extract;
    extract->SetInputData(read.Image);
    extract->Update();
    EXPECT_GT(extract->GetOutput()->GetNumberOfCells(), 0);
    EXPECT_EQ(TableOf(extract->GetOutput()), table) << path;
  }
  // A label no segment names is named in the extractor's warning.
  const std::string path = this->Path("two-named.seg.nrrd");
  WriteSegmentation(path, 1,
    SegmentFields(0, "Left box", 1, 0, "1 0 0") + SegmentFields(1, "Right box", 2, 0), true);
  vtkNew<vtkMultiMaterialImageReader> reader;
  reader->SetFileName(path.c_str());
  vtkNew<vtkMultiMaterialMarchingCubes> extract;
  extract->SetInputConnection(reader->GetOutputPort());
  std::vector<std::string> warnings;
  vtkNew<vtkCallbackCommand> onWarning;
  onWarning->SetClientData(&warnings);
  onWarning->SetCallback(
    [](vtkObject*, unsigned long, void* clientData, void* callData)
    {
      static_cast<std::vector<std::string>*>(clientData)
        ->emplace_back(static_cast<const char*>(callData));
    });
  extract->AddObserver(vtkCommand::WarningEvent, onWarning);
  extract->Update();
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("The input's label table has no entry for the labels 3 of the image"),
    std::string::npos)
    << warnings[0];
  EXPECT_EQ(TableOf(extract->GetOutput()).size(), 2u);
}

TEST_F(ImageReader, ReadsOneLayerOfAMultiLayerSegmentation)
{
  const std::string segments = BoxSegments + SegmentFields(3, "Overlap", 1, 1, "0.2 0.4 0.6");
  for (const bool gzip : { true, false })
  {
    const std::string path = this->Path(gzip ? "layers.seg.nrrd" : "raw-layers.seg.nrrd");
    WriteSegmentation(path, 2, segments, gzip);
    // One surface cannot hold overlapping materials: refused, with the layers' segments.
    ExpectRefused(ReadFile(path), path,
      "segmentation of 2 layers, whose segments may overlap (layer 0: 'Left box' (1), "
      "'Right box' (2), 'Dot' (3); layer 1: 'Overlap' (1)); mesh one layer at a time (the "
      "reader's Layer property");

    vtkNew<vtkMultiMaterialImageReader> reader;
    reader->SetLayer(0);
    const Read first = ReadWith(reader, path);
    ExpectThreeBoxes(first, path);
    EXPECT_EQ(first.Image->GetPointData()->GetScalars()->GetNumberOfComponents(), 1);
    EXPECT_EQ(TableOf(first.Image).size(), 3u);

    reader->SetLayer(1);
    const Read second = ReadWith(reader, path);
    ASSERT_TRUE(second.Succeeded) << (second.Errors.empty() ? "" : second.Errors[0]);
    EXPECT_EQ(TableOf(second.Image), std::vector<std::string>{ "1 Overlap 51 102 153 255" });
    vtkDataArray* overlap = second.Image->GetPointData()->GetScalars();
    ASSERT_EQ(overlap->GetNumberOfTuples(), 11 * 8 * 9);
    for (int z = 0; z < 9; ++z)
    {
      for (int y = 0; y < 8; ++y)
      {
        for (int x = 0; x < 11; ++x)
        {
          ASSERT_EQ(overlap->GetComponent(x + 11 * (y + 8 * z), 0), OverlapLabel(x, y, z))
            << path << " at " << x << " " << y << " " << z;
        }
      }
    }

    reader->SetLayer(2);
    ExpectRefused(ReadWith(reader, path), path, "cannot read layer 2 of");
  }
  // Every value is inflated: VTK 9.1's reader inflated one per voxel, so it took a file
  // with half the data for whole and left the other half of the image uninitialised.
  const std::string half = this->Path("half.seg.nrrd");
  WriteSegmentation(half, 2, segments, true, true);
  vtkNew<vtkMultiMaterialImageReader> reader;
  reader->SetLayer(0);
  ExpectRefused(ReadWith(reader, half), half, "ends after 1584 of 3168 bytes");
}

TEST_F(ImageReader, WarnsAboutSegmentsItCannotUse)
{
  std::string segments = SegmentFields(0, "Left box", 1, 0, "1 0 0") +
    SegmentFields(1, "Right box", 2, 0, "red") + SegmentFields(2, "Twin", 1, 0) +
    SegmentFields(3, "Ghost", 9, 0) + "Segment4_Name:=Unlabelled\n";
  const std::string path = this->Path("bad.seg.nrrd");
  WriteSegmentation(path, 1, segments, true);
  vtkNew<vtkMultiMaterialImageReader> reader;
  const Read read = ReadWith(reader, path);
  ExpectThreeBoxes(read, path);
  const std::vector<std::string> mentions{
    "Segment1 ('Right box') has no colour: its Color \"red\" is not three numbers from 0 to 1",
    "Segment2 ('Twin') is left out: its label value 1 is that of Segment0 ('Left box')",
    "Segment4 ('Unlabelled') is left out: it has no LabelValue",
    "has segments that no voxel holds: 'Ghost' (9)"
  };
  ASSERT_EQ(read.Warnings.size(), mentions.size());
  for (std::size_t w = 0; w < mentions.size(); ++w)
  {
    EXPECT_NE(read.Warnings[w].find(path), std::string::npos) << read.Warnings[w];
    EXPECT_NE(read.Warnings[w].find(mentions[w]), std::string::npos) << read.Warnings[w];
  }
  EXPECT_EQ(TableOf(read.Image),
    (std::vector<std::string>{
      "1 Left box 255 0 0 255", "2 Right box 128 128 128 255", "9 Ghost 128 64 255 255" }));
  // Read again, as ParaView does after a change of a property: no warning repeats.
  reader->Modified();
  const Read again = ReadWith(reader, path);
  ExpectThreeBoxes(again, path);
  EXPECT_TRUE(again.Warnings.empty()) << again.Warnings.front();
}

TEST_F(ImageReader, TakesTheShapeTheNrrdKindsDeclare)
{
  // Four samples along x: VTK 9.1's reader takes them for vector components unless told.
  std::string data;
  for (int i = 0; i < 4 * 5 * 6; ++i)
  {
    data.push_back(static_cast<char>(i % 3));
  }
  const std::string path = this->Path("narrow.nrrd");
  WriteBytes(path,
    "NRRD0004\ntype: uchar\ndimension: 3\nspace: left-posterior-superior\nsizes: 4 5 6\n"
    "space directions: (2,0,0) (0,3,0) (0,0,4)\nkinds: domain domain domain\n"
    "encoding: raw\n\n" +
      data);
  const Read read = ReadFile(path);
  ASSERT_TRUE(read.Succeeded) << (read.Errors.empty() ? "" : read.Errors[0]);
  int dims[3];
  read.Image->GetDimensions(dims);
  EXPECT_EQ(dims[0], 4);
  EXPECT_EQ(dims[1], 5);
  EXPECT_EQ(dims[2], 6);
  EXPECT_EQ(read.Image->GetSpacing()[0], 2.0);
  EXPECT_EQ(read.Image->GetSpacing()[2], 4.0);
  vtkDataArray* labels = read.Image->GetPointData()->GetScalars();
  ASSERT_EQ(labels->GetNumberOfComponents(), 1);
  EXPECT_EQ(labels->GetComponent(7, 0), 1.0);
}
}
