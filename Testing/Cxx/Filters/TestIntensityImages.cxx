// vtkMultiMaterialMarchingCubes' guard against intensity images on the real images of
// Debian's mricron-data: its T1 templates are refused after the first pass with the
// figures that betray them (and meshed when allowed), every one of its atlases is meshed
// (Documentation/MultiMaterialMarchingCubes.md, "Intensity images").
#include "MeshChecks.h"
#include "TestImages.h"
#include "vtkMultiMaterialMarchingCubes.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>
#include <vtksys/Directory.hxx>

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <set>
#include <string>
#include <vector>

namespace
{
using mmtest::AtlasDirectory;
using mmtest::ReadAtlas;

const std::vector<std::string> Atlases = { "AICHAmc.nii.gz",
  "HarvardOxford-cort-maxprob-thr0-1mm.nii.gz", "JHU-WhiteMatter-labels-1mm.nii.gz",
  "JHU-WhiteMatter-labels-2mm.nii.gz", "aal.nii.gz", "brodmann.nii.gz", "inia19-NeuroMaps.nii.gz",
  "jhu189.nii.gz", "natbrainlab.nii.gz" };
// T1 images with integral values; inia19-t1-brain.nii.gz, the package's other intensity
// image, is fractional and refused as not integral before the guard.
const std::vector<std::string> IntensityTemplates = { "ch2.nii.gz", "ch2bet.nii.gz",
  "ch2better.nii.gz" };
const std::string FractionalTemplate = "inia19-t1-brain.nii.gz";

// What a run of the filter reported: its errors and the furthest progress it reached
// before the end (the executive reports 1 after every request, failed or not).
struct MeshRun
{
  std::vector<std::string> Errors;
  double Progress = 0.0;
  vtkIdType Triangles = 0;
  int Materials = 0;
};

MeshRun Mesh(vtkImageData* image, bool allowFragmented)
{
  vtkNew<vtkMultiMaterialMarchingCubes> m3c;
  m3c->SetInputData(image);
  m3c->SetAllowFragmentedLabels(allowFragmented);
  // Should the guard fail, the memory check stops the full templates (which need 1.2 to
  // 7 GiB) instead of this test meshing them.
  m3c->SetMaximumOutputMemory(500);
  MeshRun run;
  vtkNew<vtkCallbackCommand> onError;
  onError->SetClientData(&run);
  onError->SetCallback(
    [](vtkObject*, unsigned long, void* clientData, void* callData)
    {
      static_cast<MeshRun*>(clientData)
        ->Errors.emplace_back(callData ? static_cast<const char*>(callData) : "");
    });
  m3c->AddObserver(vtkCommand::ErrorEvent, onError);
  vtkNew<vtkCallbackCommand> onProgress;
  onProgress->SetClientData(&run);
  onProgress->SetCallback(
    [](vtkObject*, unsigned long, void* clientData, void* callData)
    {
      auto* seen = static_cast<MeshRun*>(clientData);
      const double progress = *static_cast<double*>(callData);
      if (progress < 1.0)
      {
        seen->Progress = std::max(seen->Progress, progress);
      }
    });
  m3c->AddObserver(vtkCommand::ProgressEvent, onProgress);
  m3c->Update();
  run.Triangles = m3c->GetOutput()->GetNumberOfPolys();
  run.Materials = m3c->GetNumberOfMaterials();
  return run;
}

std::set<double> DistinctValues(vtkImageData* image)
{
  vtkDataArray* values = image->GetPointData()->GetScalars();
  std::set<double> distinct;
  for (vtkIdType i = 0; i < values->GetNumberOfTuples(); ++i)
  {
    distinct.insert(values->GetTuple1(i));
  }
  return distinct;
}

// The block of `image` of `dims` points from index `low`, as unsigned char labels.
vtkSmartPointer<vtkImageData> Crop(vtkImageData* image, const int low[3], const int dims[3])
{
  int whole[3];
  image->GetDimensions(whole);
  vtkDataArray* values = image->GetPointData()->GetScalars();
  std::vector<long long> labels;
  for (int k = low[2]; k < low[2] + dims[2]; ++k)
  {
    for (int j = low[1]; j < low[1] + dims[1]; ++j)
    {
      for (int i = low[0]; i < low[0] + dims[0]; ++i)
      {
        labels.push_back(
          static_cast<long long>(values->GetTuple1((vtkIdType(k) * whole[1] + j) * whole[0] + i)));
      }
    }
  }
  return mmtest::MakeImage<vtkUnsignedCharArray>(dims, labels);
}

// Cubes of the image with its closing layer of background 0 whose corners differ.
std::size_t SurfaceCubes(vtkImageData* image)
{
  int dims[3];
  image->GetDimensions(dims);
  vtkDataArray* values = image->GetPointData()->GetScalars();
  auto at = [&](int i, int j, int k)
  {
    const bool inside = i >= 0 && j >= 0 && k >= 0 && i < dims[0] && j < dims[1] && k < dims[2];
    return inside ? values->GetTuple1((vtkIdType(k) * dims[1] + j) * dims[0] + i) : 0.0;
  };
  std::size_t cubes = 0;
  for (int k = -1; k < dims[2]; ++k)
  {
    for (int j = -1; j < dims[1]; ++j)
    {
      for (int i = -1; i < dims[0]; ++i)
      {
        const double first = at(i, j, k);
        bool differs = false;
        for (int corner = 1; corner < 8 && !differs; ++corner)
        {
          differs = at(i + (corner & 1), j + (corner >> 1 & 1), k + (corner >> 2)) != first;
        }
        cubes += differs;
      }
    }
  }
  return cubes;
}

// The one error of a refused run, checked for what it must tell the user.
std::string ExpectRefusedAsFragmented(const MeshRun& run, std::size_t distinct)
{
  EXPECT_EQ(run.Errors.size(), 1u);
  EXPECT_EQ(run.Triangles, 0);
  // Stopped in the first pass, before the output was allocated.
  EXPECT_LE(run.Progress, 0.5);
  const std::string message = run.Errors.empty() ? "" : run.Errors.front();
  EXPECT_NE(message.find("intensities of an MRI or CT"), std::string::npos) << message;
  EXPECT_NE(message.find(" " + std::to_string(distinct) + " distinct labels"), std::string::npos)
    << message;
  EXPECT_NE(message.find("per cube the surface crosses"), std::string::npos) << message;
  EXPECT_NE(message.find("AllowFragmentedLabels"), std::string::npos) << message;
  EXPECT_NE(message.find("--allow-fragmented-labels"), std::string::npos) << message;
  return message;
}

// The figure before " triangles, " and the one before " per cube" in the message.
void ReadFigures(const std::string& message, long long& triangles, double& perCube)
{
  const std::size_t at = message.find(" distinct labels would give ");
  ASSERT_NE(at, std::string::npos) << message;
  ASSERT_EQ(std::sscanf(message.c_str() + at, " distinct labels would give %lld triangles, %lf",
              &triangles, &perCube),
    2)
    << message;
}

TEST(MricronData, EveryImageIsAnAtlasOrAnIntensityTemplate)
{
  vtksys::Directory directory;
  ASSERT_TRUE(directory.Load(AtlasDirectory))
    << AtlasDirectory << " is missing: install Debian's mricron-data";
  std::set<std::string> images, known(Atlases.begin(), Atlases.end());
  known.insert(IntensityTemplates.begin(), IntensityTemplates.end());
  known.insert(FractionalTemplate);
  for (unsigned long i = 0; i < directory.GetNumberOfFiles(); ++i)
  {
    const std::string name = directory.GetFile(i);
    if (name.size() > 7 && name.compare(name.size() - 7, 7, ".nii.gz") == 0)
    {
      images.insert(name);
    }
  }
  EXPECT_EQ(images, known);
}

class EveryAtlas : public ::testing::TestWithParam<std::string>
{
};

TEST_P(EveryAtlas, IsMeshedWithEveryLabel)
{
  auto image = ReadAtlas(GetParam());
  ASSERT_TRUE(image) << AtlasDirectory << "/" << GetParam() << " is missing";
  const MeshRun run = Mesh(image, false);
  EXPECT_TRUE(run.Errors.empty()) << run.Errors.front();
  EXPECT_GT(run.Triangles, 50000);
  EXPECT_EQ(static_cast<std::size_t>(run.Materials), DistinctValues(image).size());
  EXPECT_GE(run.Progress, 0.85); // through the second pass
}

INSTANTIATE_TEST_SUITE_P(MricronData, EveryAtlas, ::testing::ValuesIn(Atlases),
  [](const ::testing::TestParamInfo<std::string>& info)
  {
    std::string name = info.param.substr(0, info.param.find('.'));
    name.erase(std::remove_if(name.begin(), name.end(), [](char c) { return !std::isalnum(c); }),
      name.end());
    return name;
  });

class IntensityTemplate : public ::testing::TestWithParam<std::string>
{
};

TEST_P(IntensityTemplate, IsRefusedAfterTheFirstPass)
{
  auto image = ReadAtlas(GetParam());
  ASSERT_TRUE(image) << AtlasDirectory << "/" << GetParam() << " is missing";
  const std::string message =
    ExpectRefusedAsFragmented(Mesh(image, false), DistinctValues(image).size());
  long long triangles = 0;
  double perCube = 0.0;
  ReadFigures(message, triangles, perCube);
  EXPECT_GT(triangles, 30000000); // 33 to 188 million
  EXPECT_GT(perCube, 10.0);
}

INSTANTIATE_TEST_SUITE_P(MricronData, IntensityTemplate, ::testing::ValuesIn(IntensityTemplates),
  [](const ::testing::TestParamInfo<std::string>& info)
  { return info.param.substr(0, info.param.find('.')); });

TEST(IntensityTemplates, FractionalOneIsRefusedAsNotIntegral)
{
  auto image = ReadAtlas(FractionalTemplate);
  ASSERT_TRUE(image) << AtlasDirectory << "/" << FractionalTemplate << " is missing";
  const MeshRun run = Mesh(image, false);
  ASSERT_EQ(run.Errors.size(), 1u);
  EXPECT_NE(run.Errors.front().find("not integer labels"), std::string::npos) << run.Errors.front();
}

// A 32^3 block from the middle of ch2: refused with figures that are the mesh's own, and
// meshed, closed and shared, when allowed.
TEST(IntensityTemplates, BlockIsMeshedWhenAllowed)
{
  auto whole = ReadAtlas("ch2.nii.gz");
  ASSERT_TRUE(whole) << AtlasDirectory << "/ch2.nii.gz is missing";
  const int low[3] = { 74, 92, 74 }, dims[3] = { 32, 32, 32 };
  auto block = Crop(whole, low, dims);
  std::set<double> materials = DistinctValues(block);

  const std::string message = ExpectRefusedAsFragmented(Mesh(block, false), materials.size());
  long long triangles = 0;
  double perCube = 0.0;
  ReadFigures(message, triangles, perCube);

  vtkNew<vtkMultiMaterialMarchingCubes> m3c;
  m3c->SetInputData(block);
  m3c->AllowFragmentedLabelsOn();
  m3c->Update();
  vtkPolyData* mesh = m3c->GetOutput();
  EXPECT_EQ(mesh->GetNumberOfPolys(), triangles);
  materials.insert(0.0); // the background of the closing layer
  EXPECT_EQ(static_cast<std::size_t>(m3c->GetNumberOfMaterials()), materials.size());
  EXPECT_NEAR(perCube, double(triangles) / SurfaceCubes(block), 0.05 + 1e-9);
  const auto report = mmtest::CheckInvariants(mesh, 0);
  EXPECT_TRUE(report.ok()) << mmtest::Describe(report);
}
}
