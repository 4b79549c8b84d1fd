// vtkMultiMaterialExtractMaterial: on the AAL atlas with its label table, one block per
// material named from the table, each closed and outward with the volume the shared
// surface gives it, every interface the same triangles (same shared point ids) in the two
// blocks with opposite orientations, the points those of the input; on a small image the
// selection, the names without a table, a 2D image, the same output on one thread or two,
// with double-precision points and on the first of two pieces, and the errors.
#include "MaterialClosure.h"
#include "MeshChecks.h"
#include "MeshMeasures.h"
#include "TestImages.h"
#include "vtkMultiMaterialExtractMaterial.h"
#include "vtkMultiMaterialMarchingCubes.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCompositeDataSet.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkIntArray.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace
{
vtkSmartPointer<vtkPolyData> Mesh(vtkImageData* image, const std::string& labelTable = "")
{
  vtkNew<vtkMultiMaterialMarchingCubes> extract;
  extract->SetInputData(image);
  if (!labelTable.empty())
  {
    extract->SetLabelTableFileName(labelTable.c_str());
  }
  extract->Update();
  return extract->GetOutput();
}

vtkSmartPointer<vtkMultiBlockDataSet> Split(
  vtkPolyData* surface, const std::vector<long long>& selected = {})
{
  vtkNew<vtkMultiMaterialExtractMaterial> split;
  split->SetInputData(surface);
  for (std::size_t i = 0; i < selected.size(); ++i)
  {
    split->SetSelectedLabel(static_cast<int>(i), selected[i]);
  }
  split->Update();
  return split->GetOutput();
}

vtkPolyData* Block(vtkMultiBlockDataSet* blocks, unsigned int b)
{
  return vtkPolyData::SafeDownCast(blocks->GetBlock(b));
}

std::string NameOf(vtkMultiBlockDataSet* blocks, unsigned int b)
{
  return blocks->GetMetaData(b)->Get(vtkCompositeDataSet::NAME());
}

long long LabelOf(vtkPolyData* block)
{
  return static_cast<long long>(
    block->GetFieldData()->GetArray("MaterialLabel")->GetComponent(0, 0));
}

// A block as a surface of its own for the core's measures: its material inside, each
// cell's neighbour outside.
struct BlockArrays
{
  std::vector<double> Points;
  std::vector<long long> Cells;
  std::vector<long long> Pairs;
  int CellSize = 3;
};

BlockArrays ArraysOf(vtkPolyData* block)
{
  BlockArrays arrays;
  const long long label = LabelOf(block);
  for (vtkIdType p = 0; p < block->GetNumberOfPoints(); ++p)
  {
    const double* x = block->GetPoint(p);
    arrays.Points.insert(arrays.Points.end(), x, x + 3);
  }
  vtkCellArray* cells = block->GetNumberOfPolys() > 0 ? block->GetPolys() : block->GetLines();
  arrays.CellSize = block->GetNumberOfPolys() > 0 ? 3 : 2;
  vtkDataArray* connectivity = cells->GetConnectivityArray();
  for (vtkIdType i = 0; i < connectivity->GetNumberOfValues(); ++i)
  {
    arrays.Cells.push_back(static_cast<long long>(connectivity->GetComponent(i, 0)));
  }
  vtkDataArray* neighbours = block->GetCellData()->GetArray("NeighbourLabel");
  for (vtkIdType c = 0; c < neighbours->GetNumberOfTuples(); ++c)
  {
    arrays.Pairs.push_back(label);
    arrays.Pairs.push_back(static_cast<long long>(neighbours->GetComponent(c, 0)));
  }
  return arrays;
}

// The material's unmatched directed edges and its enclosed volume in its own block.
std::pair<std::size_t, double> ClosureAndVolume(vtkPolyData* block)
{
  const long long label = LabelOf(block);
  const BlockArrays arrays = ArraysOf(block);
  const std::size_t cells = arrays.Pairs.size() / 2;
  std::size_t unmatched = static_cast<std::size_t>(-1);
  for (const auto& [material, count] : m3c::CountUnmatchedEdges(
         arrays.Cells.data(), arrays.CellSize, cells, arrays.Pairs.data(), label + 1))
  {
    unmatched = material == label ? count : unmatched;
  }
  const double normal[3] = { 0, 0, 1 };
  double volume = 0.0;
  for (const m3c::MaterialMeasure& measure :
    m3c::MeasureMaterials(arrays.Points.data(), arrays.Points.size() / 3, arrays.Cells.data(),
      arrays.CellSize, cells, arrays.Pairs.data(), label + 1, normal))
  {
    volume = measure.label == label ? measure.volume : volume;
  }
  return { unmatched, volume };
}

using Triangle = std::array<long long, 3>;

// The block's triangles towards `neighbour` as shared point ids, each rotated to start at
// its smallest id (keeping its orientation), optionally reversed, sorted.
std::vector<Triangle> Interface(vtkPolyData* block, long long neighbour, bool reversed)
{
  vtkDataArray* shared = block->GetPointData()->GetArray("SharedPointIds");
  vtkDataArray* neighbours = block->GetCellData()->GetArray("NeighbourLabel");
  std::vector<Triangle> triangles;
  vtkIdType size = 0;
  const vtkIdType* ids = nullptr;
  for (vtkIdType c = 0; c < block->GetNumberOfPolys(); ++c)
  {
    if (static_cast<long long>(neighbours->GetComponent(c, 0)) != neighbour)
    {
      continue;
    }
    block->GetCellPoints(c, size, ids);
    Triangle t;
    for (int k = 0; k < 3; ++k)
    {
      t[k] = static_cast<long long>(shared->GetComponent(ids[k], 0));
    }
    if (reversed)
    {
      std::swap(t[1], t[2]);
    }
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    triangles.push_back(t);
  }
  std::sort(triangles.begin(), triangles.end());
  return triangles;
}

class ExtractMaterial : public ::testing::Test
{
protected:
  mmtest::SilencedErrors Quiet;
};

// Two boxes side by side in a 6 x 4 x 4 image: label 3 at x 1..2, label 5 at x 3..4.
vtkSmartPointer<vtkImageData> TwoBoxes(int depth = 4)
{
  const int dims[3] = { 6, 4, depth };
  std::vector<long long> labels(dims[0] * dims[1] * dims[2], 0);
  for (int z = depth > 1 ? 1 : 0; z < (depth > 1 ? 3 : 1); ++z)
  {
    for (int y = 1; y < 3; ++y)
    {
      for (int x = 1; x < 5; ++x)
      {
        labels[(z * dims[1] + y) * dims[0] + x] = x < 3 ? 3 : 5;
      }
    }
  }
  return mmtest::MakeImage<vtkIntArray>(dims, labels);
}
}

TEST_F(ExtractMaterial, AtlasMaterialsAreClosedOutwardAndShareTheirInterfaces)
{
  auto image = mmtest::ReadAtlas("aal.nii.gz");
  ASSERT_TRUE(image) << mmtest::AtlasDirectory << "/aal.nii.gz is missing: install mricron-data";
  vtkSmartPointer<vtkPolyData> surface = Mesh(image, mmtest::AtlasDirectory + "/aal.nii.txt");
  vtkSmartPointer<vtkMultiBlockDataSet> blocks = Split(surface);
  ASSERT_EQ(blocks->GetNumberOfBlocks(), 116u);
  EXPECT_EQ(this->Quiet.Errors(), 0);

  const mmtest::CoreArrays shared = mmtest::CoreArraysOf(surface);
  std::map<long long, double> sharedVolumes;
  for (const m3c::MaterialMeasure& measure :
    m3c::MeasureMaterials(shared.Points.data(), shared.Points.size() / 3, shared.Triangles.data(),
      3, shared.Labels.size() / 2, shared.Labels.data(), 0, nullptr))
  {
    sharedVolumes[measure.label] = measure.volume;
  }
  vtkStringArray* names =
    vtkStringArray::SafeDownCast(surface->GetFieldData()->GetAbstractArray("LabelNames"));
  vtkDataArray* values = surface->GetFieldData()->GetArray("LabelValues");
  ASSERT_TRUE(names && values);

  std::map<long long, vtkPolyData*> byLabel;
  vtkIdType cells = 0;
  for (unsigned int b = 0; b < blocks->GetNumberOfBlocks(); ++b)
  {
    vtkPolyData* block = Block(blocks, b);
    ASSERT_TRUE(block);
    const long long label = LabelOf(block);
    SCOPED_TRACE(label);
    byLabel[label] = block;
    cells += block->GetNumberOfPolys();
    // AAL's labels are 1 to 116, listed in that order in its table.
    EXPECT_EQ(label, b + 1);
    EXPECT_EQ(static_cast<long long>(values->GetComponent(b, 0)), label);
    EXPECT_EQ(NameOf(blocks, b), names->GetValue(b));
    EXPECT_TRUE(block->GetFieldData()->GetAbstractArray("LabelNames"));
    const auto [unmatched, volume] = ClosureAndVolume(block);
    EXPECT_EQ(unmatched, 0u);
    EXPECT_GT(volume, 0.0);
    EXPECT_NEAR(volume, sharedVolumes.at(label), 1e-9 * sharedVolumes.at(label));
    // The block's points are the input's, bit for bit.
    vtkDataArray* sharedIds = block->GetPointData()->GetArray("SharedPointIds");
    for (vtkIdType p = 0; p < block->GetNumberOfPoints(); p += 97)
    {
      const vtkIdType id = static_cast<vtkIdType>(sharedIds->GetComponent(p, 0));
      for (int k = 0; k < 3; ++k)
      {
        ASSERT_EQ(block->GetPoint(p)[k], surface->GetPoint(id)[k]);
      }
    }
  }
  EXPECT_EQ(blocks->GetNumberOfBlocks(), byLabel.size());
  EXPECT_EQ(NameOf(blocks, 0), "Precentral_L");

  // Every triangle between two materials is in both blocks, once each way; the ones
  // facing the background in one block only: the blocks hold each material's triangles
  // once, and nothing else.
  vtkIdType between = 0;
  for (vtkIdType c = 0; c < surface->GetNumberOfPolys(); ++c)
  {
    between += shared.Labels[2 * c + 1] != 0;
  }
  EXPECT_EQ(cells, surface->GetNumberOfPolys() + between);
  std::set<std::pair<long long, long long>> interfaces;
  for (std::size_t c = 0; c < shared.Labels.size() / 2; ++c)
  {
    if (shared.Labels[2 * c + 1] != 0)
    {
      interfaces.insert({ shared.Labels[2 * c], shared.Labels[2 * c + 1] });
    }
  }
  EXPECT_GT(interfaces.size(), 116u);
  for (const auto& [a, b] : interfaces)
  {
    SCOPED_TRACE(std::to_string(a) + "|" + std::to_string(b));
    const std::vector<Triangle> fromA = Interface(byLabel.at(a), b, false);
    EXPECT_FALSE(fromA.empty());
    EXPECT_EQ(fromA, Interface(byLabel.at(b), a, true));
  }
}

TEST_F(ExtractMaterial, SelectionOrderAndNamesWithoutATable)
{
  vtkSmartPointer<vtkPolyData> surface = Mesh(TwoBoxes());
  vtkSmartPointer<vtkMultiBlockDataSet> all = Split(surface);
  ASSERT_EQ(all->GetNumberOfBlocks(), 2u);
  EXPECT_EQ(NameOf(all, 0), "label_3");
  EXPECT_EQ(NameOf(all, 1), "label_5");
  vtkSmartPointer<vtkMultiBlockDataSet> chosen = Split(surface, { 5, 3, 5 });
  ASSERT_EQ(chosen->GetNumberOfBlocks(), 2u);
  EXPECT_EQ(LabelOf(Block(chosen, 0)), 5);
  EXPECT_EQ(LabelOf(Block(chosen, 1)), 3);
  for (vtkPolyData* block : { Block(chosen, 0), Block(chosen, 1) })
  {
    // Each box: 2 x 2 x 2 grid points, 60 triangles, its corners cut.
    EXPECT_EQ(block->GetNumberOfPolys(), 60);
    EXPECT_TRUE(block->GetPointData()->GetArray("NodeType"));
    const auto [unmatched, volume] = ClosureAndVolume(block);
    EXPECT_EQ(unmatched, 0u);
    EXPECT_NEAR(volume, 19.0 / 3.0, 1e-12);
  }
  EXPECT_EQ(this->Quiet.Errors(), 0);
}

TEST_F(ExtractMaterial, SegmentsOfA2DImage)
{
  vtkSmartPointer<vtkMultiBlockDataSet> blocks = Split(Mesh(TwoBoxes(1)));
  ASSERT_EQ(blocks->GetNumberOfBlocks(), 2u);
  for (unsigned int b = 0; b < 2; ++b)
  {
    vtkPolyData* block = Block(blocks, b);
    EXPECT_EQ(block->GetNumberOfPolys(), 0);
    EXPECT_GT(block->GetNumberOfLines(), 0);
    const auto [unmatched, area] = ClosureAndVolume(block);
    EXPECT_EQ(unmatched, 0u);
    EXPECT_GT(area, 0.0);
  }
}

// Every block's points, cells and neighbours, for comparing whole outputs.
std::vector<std::vector<std::vector<double>>> ContentsOf(vtkMultiBlockDataSet* blocks)
{
  std::vector<std::vector<std::vector<double>>> contents;
  for (unsigned int b = 0; b < blocks->GetNumberOfBlocks(); ++b)
  {
    const BlockArrays arrays = ArraysOf(Block(blocks, b));
    contents.push_back({ arrays.Points, { arrays.Cells.begin(), arrays.Cells.end() },
      { arrays.Pairs.begin(), arrays.Pairs.end() } });
  }
  return contents;
}

// The output does not depend on the thread count, double-precision points stay double,
// and asked for pieces the first holds every material while the others are empty.
TEST_F(ExtractMaterial, SameBlocksOnAnyThreadsInDoublePrecisionAndOnTheFirstPiece)
{
  const int dims[3] = { 14, 11, 9 };
  vtkNew<vtkMultiMaterialMarchingCubes> extract;
  extract->SetInputData(mmtest::MakeImage<vtkIntArray>(
    dims, mmtest::RandomLabels(dims, 5, 0.05, 4), mmtest::Rotated(false)));
  extract->SetOutputPointsPrecision(vtkMultiMaterialMarchingCubes::DOUBLE_PRECISION);
  vtkNew<vtkMultiMaterialExtractMaterial> split;
  split->SetInputConnection(extract->GetOutputPort());
  vtkSMPTools::Initialize(1);
  split->Update();
  const auto oneThread = ContentsOf(split->GetOutput());
  ASSERT_EQ(oneThread.size(), 4u); // labels 1 to 4 around the background 0
  EXPECT_EQ(Block(split->GetOutput(), 0)->GetPoints()->GetDataType(), VTK_DOUBLE);
  vtkSMPTools::Initialize(2);
  split->Modified();
  split->Update();
  EXPECT_EQ(ContentsOf(split->GetOutput()), oneThread);
  vtkSMPTools::Initialize(0);
  split->UpdatePiece(0, 2, 0);
  EXPECT_EQ(ContentsOf(split->GetOutput()), oneThread);
  split->UpdatePiece(1, 2, 0);
  EXPECT_EQ(split->GetOutput()->GetNumberOfBlocks(), 0u);
  EXPECT_EQ(this->Quiet.Errors(), 0);
}

TEST_F(ExtractMaterial, RefusesBadInputAndSelections)
{
  vtkSmartPointer<vtkPolyData> surface = Mesh(TwoBoxes());
  for (const std::vector<long long>& selection :
    std::vector<std::vector<long long>>{ { 4 }, { 3, 0 } })
  {
    const int before = this->Quiet.Errors();
    EXPECT_EQ(Split(surface, selection)->GetNumberOfBlocks(), 0u);
    EXPECT_GT(this->Quiet.Errors(), before);
  }
  auto unlabelled = vtkSmartPointer<vtkPolyData>::New();
  unlabelled->ShallowCopy(surface);
  unlabelled->GetCellData()->RemoveArray("BoundaryLabels");
  const int before = this->Quiet.Errors();
  EXPECT_EQ(Split(unlabelled)->GetNumberOfBlocks(), 0u);
  EXPECT_GT(this->Quiet.Errors(), before);
}
