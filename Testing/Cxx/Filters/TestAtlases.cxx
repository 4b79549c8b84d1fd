// vtkMultiMaterialMarchingCubes and vtkMultiMaterialSmooth on real brain atlases from
// Debian's mricron-data: the AAL atlas (116 labels) and the Harvard-Oxford cortical atlas
// (48 labels).
#include "BaselineCompare.h"
#include "MeshChecks.h"
#include "TestImages.h"
#include "vtkMultiMaterialMarchingCubes.h"
#include "vtkMultiMaterialSmooth.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkNIFTIImageReader.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>
#include <vtkSmartPointer.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

namespace
{
using mmtest::AtlasDirectory;
using mmtest::ReadAtlas;
const std::string CountsFile = std::string(MULTIMATERIAL_DATA_DIR) + "/Baseline/atlas-counts.txt";

// Stored expectations: "<atlas> <triangles> <points>" per line.
std::map<std::string, std::pair<long long, long long>> ReadCounts()
{
  std::map<std::string, std::pair<long long, long long>> counts;
  std::ifstream in(CountsFile);
  std::string name;
  long long triangles, points;
  while (in >> name >> triangles >> points)
  {
    counts[name] = { triangles, points };
  }
  return counts;
}

class Atlas : public ::testing::TestWithParam<std::string>
{
};

TEST_P(Atlas, EveryLabelIsClosedAndKeepsItsVolume)
{
  const std::string name = GetParam();
  auto image = ReadAtlas(name);
  ASSERT_TRUE(image) << AtlasDirectory << "/" << name
                     << " is missing: install Debian's mricron-data (the README's test "
                        "command does)";
  vtkNew<vtkMultiMaterialMarchingCubes> m3c;
  m3c->SetInputData(image);
  m3c->Update();
  vtkPolyData* mesh = m3c->GetOutput();

  const auto report = mmtest::CheckInvariants(mesh, 0);
  EXPECT_TRUE(report.ok()) << mmtest::Describe(report);

  // Voxel counts per label.
  std::map<long long, long long> voxels;
  vtkDataArray* labels = image->GetPointData()->GetScalars();
  for (vtkIdType i = 0; i < labels->GetNumberOfTuples(); ++i)
  {
    ++voxels[static_cast<long long>(labels->GetTuple1(i))];
  }
  voxels.erase(0);
  const double* spacing = image->GetSpacing();
  const double voxelVolume = spacing[0] * spacing[1] * spacing[2];
  std::map<long long, double> enclosed;
  for (const auto& material : report.materials)
  {
    enclosed[material.label] = material.volume;
  }
  int compared = 0;
  for (const auto& [label, count] : voxels)
  {
    ASSERT_TRUE(enclosed.count(label)) << "label " << label << " has no surface";
    if (count >= 1000)
    {
      const double expected = count * voxelVolume;
      EXPECT_NEAR(enclosed[label], expected, 0.1 * expected) << "label " << label;
      ++compared;
    }
  }
  EXPECT_EQ(enclosed.size(), voxels.size());
  EXPECT_GT(compared, 0);

  const auto counts = ReadCounts();
  if (std::getenv("MULTIMATERIAL_UPDATE_BASELINES"))
  {
    auto updated = counts;
    updated[name] = { mesh->GetNumberOfCells(), mesh->GetNumberOfPoints() };
    std::ofstream out(CountsFile);
    for (const auto& [atlas, numbers] : updated)
    {
      out << atlas << " " << numbers.first << " " << numbers.second << "\n";
    }
    std::cout << "updated " << CountsFile << " for " << name << "\n";
    return;
  }
  ASSERT_TRUE(counts.count(name)) << "no stored counts for " << name << " in " << CountsFile;
  EXPECT_EQ(mesh->GetNumberOfCells(), counts.at(name).first);
  EXPECT_EQ(mesh->GetNumberOfPoints(), counts.at(name).second);
}

// The smoothed surface keeps the contract (closed, shared, no crossings) and every
// material keeps its volume: median change under 1%, worst under 3%.
TEST_P(Atlas, SmoothedSurfaceKeepsTheContractAndTheVolumes)
{
  auto image = ReadAtlas(GetParam());
  ASSERT_TRUE(image);
  vtkNew<vtkMultiMaterialMarchingCubes> m3c;
  m3c->SetInputData(image);
  vtkNew<vtkMultiMaterialSmooth> smooth;
  smooth->SetInputConnection(m3c->GetOutputPort());
  smooth->Update();
  const auto before = mmtest::CheckInvariants(m3c->GetOutput(), 0, { false });
  const auto after = mmtest::CheckInvariants(smooth->GetOutput(), 0);
  EXPECT_TRUE(after.ok()) << mmtest::Describe(after);
  ASSERT_EQ(after.materials.size(), before.materials.size());
  std::vector<double> changes;
  long long worstLabel = 0;
  double worstVolume = 0;
  for (std::size_t i = 0; i < before.materials.size(); ++i)
  {
    changes.push_back(std::fabs(after.materials[i].volume / before.materials[i].volume - 1.0));
    if (changes.back() >= *std::max_element(changes.begin(), changes.end()))
    {
      worstLabel = before.materials[i].label;
      worstVolume = before.materials[i].volume;
    }
  }
  std::sort(changes.begin(), changes.end());
  EXPECT_LT(changes[changes.size() / 2], 0.01);
  EXPECT_LT(changes.back(), 0.03);
  std::cout << GetParam() << ": volume change median " << 100 * changes[changes.size() / 2]
            << "%, worst " << 100 * changes.back() << "% (label " << worstLabel << ", "
            << worstVolume << " before); " << smooth->GetNumberOfFoldsPrevented()
            << " folds refused, " << smooth->GetNumberOfPointsRestored() << " points restored\n";
}

INSTANTIATE_TEST_SUITE_P(MricronData, Atlas,
  ::testing::Values("aal.nii.gz", "HarvardOxford-cort-maxprob-thr0-1mm.nii.gz"),
  [](const ::testing::TestParamInfo<std::string>& info)
  { return info.param.substr(0, 3) == "aal" ? std::string("AAL") : std::string("HarvardOxford"); });

TEST(AtlasThreads, SameOutputForOneAndTwoThreads)
{
  auto image = ReadAtlas("aal.nii.gz");
  ASSERT_TRUE(image);
  auto run = [&](int threads)
  {
    vtkSMPTools::Initialize(threads);
    vtkNew<vtkMultiMaterialMarchingCubes> m3c;
    m3c->SetInputData(image);
    m3c->Update();
    auto mesh = vtkSmartPointer<vtkPolyData>::New();
    mesh->DeepCopy(m3c->GetOutput());
    return mesh;
  };
  const auto one = run(1);
  const auto two = run(2);
  vtkSMPTools::Initialize(0);
  EXPECT_EQ(mmtest::CompareMeshes(two, one, 0.0, { "BoundaryLabels" }, { "NodeType" }), "");
}
}
