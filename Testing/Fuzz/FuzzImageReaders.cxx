// libFuzzer harness of the image input path: bytes -> an image file (.nii, .mha, .mhd +
// .raw, .nrrd, .vti) -> vtkMultiMaterialImageReader (its header checks, then VTK's reader)
// -> vtkMultiMaterialMarchingCubes. Nothing may crash or hang; errors are expected and
// silenced.
//
// Input layout: byte 0 picks the format; for .mhd the next two bytes give the header
// length (little endian), the header goes to in.mhd and the rest to in.raw (the seeds'
// headers say "ElementDataFile = in.raw"); for the others the rest is the file.
#include "MeshChecks.h"

#include "vtkMultiMaterialImageReader.h"
#include "vtkMultiMaterialMarchingCubes.h"

#include <vtkDataObject.h>
#include <vtkDataSetAttributes.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkOutputWindow.h>
#include <vtkStreamingDemandDrivenPipeline.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <unistd.h>

namespace
{
// One scratch directory per process: parallel fuzzing jobs must not share files.
const std::string& ScratchDir()
{
  static const std::string dir = []
  {
    char pattern[] = "/tmp/m3c-fuzz-XXXXXX";
    const char* made = mkdtemp(pattern);
    if (!made)
    {
      std::perror("mkdtemp");
      std::abort();
    }
    return std::string(made);
  }();
  return dir;
}

void WriteFile(const std::string& path, const std::uint8_t* data, std::size_t size)
{
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f)
  {
    std::perror(path.c_str());
    std::abort();
  }
  if (size > 0 && std::fwrite(data, 1, size, f) != size)
  {
    std::perror(path.c_str());
    std::abort();
  }
  std::fclose(f);
}

// Readers allocate what the header claims; past this the input is skipped so that the
// fuzzer explores parsing instead of out-of-memory reports.
constexpr double MaxImageBytes = 64.0 * 1024 * 1024;
// Past this the sweep is too slow for a fuzzing iteration.
constexpr double MaxFilterPoints = 1 << 20;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  static const bool silenced = []
  {
    vtkNew<mmtest::SilentOutputWindow> quiet;
    vtkOutputWindow::SetInstance(quiet);
    // VTK 9.1 also logs errors through loguru, past the output window.
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
    return true;
  }();
  (void)silenced;
  if (size < 1)
  {
    return 0;
  }
  const std::string dir = ScratchDir();
  const int format = data[0] % 5;
  ++data;
  --size;
  static const char* const names[] = { "in.nii", "in.mha", "in.mhd", "in.nrrd", "in.vti" };
  const std::string path = dir + "/" + names[format];
  if (format == 2)
  {
    std::size_t headerSize = 0;
    if (size >= 2)
    {
      headerSize = std::min<std::size_t>(data[0] | (data[1] << 8), size - 2);
      data += 2;
      size -= 2;
    }
    WriteFile(dir + "/in.raw", data + headerSize, size - headerSize);
    size = headerSize;
  }
  WriteFile(path, data, size);
  // VTK 9.1's readers hang or crash on some malformed headers
  // (regressions/FuzzImageReaders/, vtk-defects/README.md); the reader refuses them.
  vtkNew<vtkMultiMaterialImageReader> reader;
  reader->SetFileName(path.c_str());

  // The header first: skip images the reader would need too much memory for.
  reader->UpdateInformation();
  vtkInformation* info = reader->GetOutputInformation(0);
  int extent[6];
  if (reader->GetErrorCode() != 0 || !info ||
    !info->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    return 0;
  }
  info->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent);
  double points = 1;
  for (int a = 0; a < 3; ++a)
  {
    points *= std::max(0.0, static_cast<double>(extent[2 * a + 1]) - extent[2 * a] + 1);
  }
  // The scalar information the header announces (NIfTI vectors can have many
  // components); 8 bytes a component bounds any type.
  int components = 4;
  if (vtkInformation* scalars = vtkDataObject::GetActiveFieldInformation(
        info, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS))
  {
    if (scalars->Has(vtkDataObject::FIELD_NUMBER_OF_COMPONENTS()))
    {
      components = std::max(components, scalars->Get(vtkDataObject::FIELD_NUMBER_OF_COMPONENTS()));
    }
  }
  if (points * components * 8 > MaxImageBytes)
  {
    return 0;
  }
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  if (!image || image->GetNumberOfPoints() > MaxFilterPoints)
  {
    return 0;
  }

  vtkNew<vtkMultiMaterialMarchingCubes> filter;
  filter->SetInputData(image);
  // Fuzzed voxels are as fragmented as noise; mesh them rather than stop at the guard.
  filter->AllowFragmentedLabelsOn();
  filter->Update();
  filter->SetCloseBoundary(false);
  filter->SetSelectedLabel(0, 1);
  filter->Update();
  return 0;
}
