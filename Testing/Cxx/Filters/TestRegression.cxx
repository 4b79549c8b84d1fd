// Regression tests: vtkMultiMaterialMarchingCubes on the phantoms in Data/, alone and
// followed by vtkMultiMaterialSmooth, must reproduce the stored meshes in Data/Baseline/
// point for point and cell for cell.
//
// MULTIMATERIAL_UPDATE_BASELINES=1 writes the baselines from the current filter instead of
// comparing (those tests then report SKIPPED with the file they wrote). Regenerate only
// after checking that a change of output is intended.

#include "BaselineCompare.h"
#include "MeshChecks.h"

#include "vtkMultiMaterialMarchingCubes.h"
#include "vtkMultiMaterialSmooth.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkXMLImageDataReader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#ifndef MULTIMATERIAL_DATA_DIR
#error "MULTIMATERIAL_DATA_DIR must be defined as the path of the project's Data folder"
#endif

namespace
{
const std::vector<std::string> ComparedCellArrays{ "BoundaryLabels" };
const std::vector<std::string> ComparedPointArrays{ "NodeType" };
constexpr double CoordinateTolerance = 1e-6;
// Default order is 0, 1, 2, 3, 4 (smaller label first); this is its reverse.
const std::vector<long long> ReversedPriority{ 4, 3, 2, 1, 0 };

std::string DataPath(const std::string& relative)
{
  return std::string(MULTIMATERIAL_DATA_DIR) + "/" + relative;
}

std::string BaselinePath(const std::string& baselineName)
{
  return DataPath("Baseline/" + baselineName + ".vtp");
}

vtkSmartPointer<vtkImageData> ReadPhantom(const std::string& name)
{
  const std::string path = DataPath(name + ".vti");
  if (!std::filesystem::exists(path))
  {
    return nullptr;
  }
  vtkNew<vtkXMLImageDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->ShallowCopy(reader->GetOutput());
  return image->GetNumberOfPoints() > 0 ? image : nullptr;
}

vtkSmartPointer<vtkPolyData> Extract(vtkImageData* image, const std::vector<long long>& priority)
{
  vtkNew<vtkMultiMaterialMarchingCubes> m3c;
  m3c->SetInputData(image);
  m3c->SetNumberOfPriorityLabels(static_cast<int>(priority.size()));
  for (size_t i = 0; i < priority.size(); ++i)
  {
    m3c->SetPriorityLabel(static_cast<int>(i), priority[i]);
  }
  m3c->Update();
  return m3c->GetOutput();
}

std::set<long long> MaterialsInImage(vtkImageData* image)
{
  std::set<long long> labels;
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  for (vtkIdType i = 0; i < scalars->GetNumberOfTuples(); ++i)
  {
    labels.insert(static_cast<long long>(scalars->GetComponent(i, 0)));
  }
  return labels;
}

// Guards against (re)writing a baseline from a broken filter: a non-empty mesh of the
// right cell kind in which every material of the image has a boundary.
void ExpectPlausibleMesh(vtkImageData* image, vtkPolyData* mesh)
{
  ASSERT_GT(mesh->GetNumberOfPoints(), 0);
  ASSERT_GT(mesh->GetNumberOfCells(), 0);
  int dims[3];
  image->GetDimensions(dims);
  const bool flat = dims[0] == 1 || dims[1] == 1 || dims[2] == 1;
  if (flat)
  {
    EXPECT_EQ(mesh->GetNumberOfLines(), mesh->GetNumberOfCells())
      << "a 2D image gives segments only";
  }
  else
  {
    EXPECT_EQ(mesh->GetNumberOfPolys(), mesh->GetNumberOfCells())
      << "a 3D image gives triangles only";
  }
  ASSERT_NE(mesh->GetCellData()->GetArray("BoundaryLabels"), nullptr);
  ASSERT_NE(mesh->GetPointData()->GetArray("NodeType"), nullptr);
  EXPECT_EQ(mmtest::MaterialsOf(mesh), MaterialsInImage(image))
    << "every material of the image should bound some cell";
  mmtest::InvariantOptions options;
  if (flat)
  {
    options.planeNormal[0] = dims[0] == 1 ? 1.0 : 0.0;
    options.planeNormal[1] = dims[1] == 1 ? 1.0 : 0.0;
    options.planeNormal[2] = dims[2] == 1 ? 1.0 : 0.0;
  }
  const auto report = mmtest::CheckInvariants(mesh, 0, options);
  EXPECT_TRUE(report.ok()) << mmtest::Describe(report);
}

// Number of edge-connected pieces of the surface of `material` (its triangles joined
// across shared edges; a shared point alone does not join them).
int CountSurfacePieces(vtkPolyData* mesh, long long material)
{
  vtkDataArray* boundaryLabels = mesh->GetCellData()->GetArray("BoundaryLabels");
  std::vector<vtkIdType> parent(static_cast<size_t>(mesh->GetNumberOfCells()));
  for (size_t i = 0; i < parent.size(); ++i)
  {
    parent[i] = static_cast<vtkIdType>(i);
  }
  auto root = [&parent](vtkIdType cell)
  {
    while (parent[cell] != cell)
    {
      cell = parent[cell] = parent[parent[cell]];
    }
    return cell;
  };
  std::map<std::pair<vtkIdType, vtkIdType>, vtkIdType> firstCellOfEdge;
  std::vector<vtkIdType> materialCells;
  vtkNew<vtkIdList> ids;
  for (vtkIdType cell = 0; cell < mesh->GetNumberOfCells(); ++cell)
  {
    if (boundaryLabels->GetComponent(cell, 0) != material &&
      boundaryLabels->GetComponent(cell, 1) != material)
    {
      continue;
    }
    materialCells.push_back(cell);
    mesh->GetCellPoints(cell, ids);
    for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i)
    {
      const vtkIdType a = ids->GetId(i);
      const vtkIdType b = ids->GetId((i + 1) % ids->GetNumberOfIds());
      const auto inserted = firstCellOfEdge.emplace(std::minmax(a, b), cell);
      if (!inserted.second)
      {
        parent[root(cell)] = root(inserted.first->second);
      }
    }
  }
  std::set<vtkIdType> pieces;
  for (vtkIdType cell : materialCells)
  {
    pieces.insert(root(cell));
  }
  return static_cast<int>(pieces.size());
}

// Compares `mesh` with the named baseline, or writes it in update mode.
void CheckAgainstBaseline(vtkPolyData* mesh, const std::string& baselineName)
{
  const std::string path = BaselinePath(baselineName);
  if (mmtest::UpdatingBaselines())
  {
    ASSERT_TRUE(mmtest::WriteBaseline(mesh, path)) << "could not write " << path;
    // Skipped rather than passed: nothing was compared.
    GTEST_SKIP() << "MULTIMATERIAL_UPDATE_BASELINES=1: wrote baseline " << path << " ("
                 << mesh->GetNumberOfPoints() << " points, " << mesh->GetNumberOfCells()
                 << " cells)";
  }
  ASSERT_TRUE(std::filesystem::exists(path))
    << "baseline " << path
    << " is missing; create it with MULTIMATERIAL_UPDATE_BASELINES=1 after checking the output";
  vtkSmartPointer<vtkPolyData> baseline = mmtest::ReadBaseline(path);
  ASSERT_GT(baseline->GetNumberOfCells(), 0) << "cannot read baseline " << path;
  const std::string difference = mmtest::CompareMeshes(
    mesh, baseline, CoordinateTolerance, ComparedCellArrays, ComparedPointArrays);
  EXPECT_EQ(difference, "") << "output differs from " << path;
}

class RegressionTest : public ::testing::TestWithParam<std::string>
{
};

TEST_P(RegressionTest, MatchesBaseline)
{
  const std::string name = GetParam();
  vtkSmartPointer<vtkImageData> image = ReadPhantom(name);
  ASSERT_NE(image, nullptr) << "cannot read " << DataPath(name + ".vti")
                            << " (made by Data/make_phantoms.py)";
  vtkSmartPointer<vtkPolyData> mesh = Extract(image, {});
  ExpectPlausibleMesh(image, mesh);
  CheckAgainstBaseline(mesh, name);
}

TEST_P(RegressionTest, SmoothedMatchesBaseline)
{
  const std::string name = GetParam();
  vtkSmartPointer<vtkImageData> image = ReadPhantom(name);
  ASSERT_NE(image, nullptr);
  vtkNew<vtkMultiMaterialSmooth> smooth;
  smooth->SetInputData(Extract(image, {}));
  smooth->Update();
  ExpectPlausibleMesh(image, smooth->GetOutput());
  CheckAgainstBaseline(smooth->GetOutput(), name + "_smoothed");
}

INSTANTIATE_TEST_SUITE_P(Phantoms, RegressionTest,
  ::testing::Values("nested_spheres", "four_junction", "thin_sheet", "slice_2d"),
  [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

TEST(RegressionPriority, ReversedPriorityMatchesItsBaseline)
{
  vtkSmartPointer<vtkImageData> image = ReadPhantom("four_junction");
  ASSERT_NE(image, nullptr);
  vtkSmartPointer<vtkPolyData> mesh = Extract(image, ReversedPriority);
  ExpectPlausibleMesh(image, mesh);
  CheckAgainstBaseline(mesh, "four_junction_priority");
}

// four_junction has squares with 1 and 2 on both diagonals, so which of them stays
// connected must depend on the priority; identical baselines would prove nothing.
TEST(RegressionPriority, ReversedPriorityChangesTheResult)
{
  vtkSmartPointer<vtkImageData> image = ReadPhantom("four_junction");
  ASSERT_NE(image, nullptr);
  vtkSmartPointer<vtkPolyData> defaultMesh = Extract(image, {});
  vtkSmartPointer<vtkPolyData> reversedMesh = Extract(image, ReversedPriority);
  EXPECT_NE(mmtest::CompareMeshes(reversedMesh, defaultMesh, CoordinateTolerance,
              ComparedCellArrays, ComparedPointArrays),
    "")
    << "reversing the priority list did not change the output";
  // The lower half's ambiguous squares decide whether 1 or 2 stays connected across the
  // axis; the octant of the loser that touches only the other's quadrants is cut off.
  EXPECT_EQ(CountSurfacePieces(defaultMesh, 1), 1);
  EXPECT_EQ(CountSurfacePieces(defaultMesh, 2), 2);
  EXPECT_EQ(CountSurfacePieces(reversedMesh, 1), 2);
  EXPECT_EQ(CountSurfacePieces(reversedMesh, 2), 1);

  if (mmtest::UpdatingBaselines())
  {
    return; // The baselines may not be written yet; the meshes above are what they hold.
  }
  const std::string defaultPath = BaselinePath("four_junction");
  const std::string reversedPath = BaselinePath("four_junction_priority");
  ASSERT_TRUE(std::filesystem::exists(defaultPath)) << defaultPath << " is missing";
  ASSERT_TRUE(std::filesystem::exists(reversedPath)) << reversedPath << " is missing";
  EXPECT_NE(
    mmtest::CompareMeshes(mmtest::ReadBaseline(reversedPath), mmtest::ReadBaseline(defaultPath),
      CoordinateTolerance, ComparedCellArrays, ComparedPointArrays),
    "")
    << "the two four_junction baselines are identical";
}
} // namespace
