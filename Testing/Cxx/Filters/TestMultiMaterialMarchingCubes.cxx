// vtkMultiMaterialMarchingCubes on synthetic label images: the output contract of
// Documentation/Conventions.md on random volumes and planes, thread-count independence,
// streaming by blocks, properties, label types and errors.
#include "BaselineCompare.h"
#include "MeshChecks.h"
#include "NodeClassification.h"
#include "TestImages.h"
#include "vtkMultiMaterialMarchingCubes.h"

#include <vtkAppendPolyData.h>
#include <vtkCallbackCommand.h>
#include <vtkCellData.h>
#include <vtkCleanPolyData.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>
#include <vtkSmartPointer.h>
#include <vtkTrivialProducer.h>
#include <vtkTypeInt16Array.h>
#include <vtkTypeInt32Array.h>
#include <vtkTypeInt64Array.h>
#include <vtkTypeInt8Array.h>
#include <vtkTypeUInt16Array.h>
#include <vtkTypeUInt32Array.h>
#include <vtkTypeUInt64Array.h>
#include <vtkTypeUInt8Array.h>
#include <vtkUnsignedCharArray.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <random>
#include <set>

namespace
{
using mmtest::Geometry;
using mmtest::MakeImage;
using mmtest::RandomLabels;
using mmtest::Rotated;

vtkSmartPointer<vtkPolyData> Extract(
  vtkImageData* image, vtkMultiMaterialMarchingCubes* filter = nullptr)
{
  vtkNew<vtkMultiMaterialMarchingCubes> own;
  vtkMultiMaterialMarchingCubes* m3c = filter ? filter : own.Get();
  m3c->SetInputData(image);
  m3c->Update();
  auto output = vtkSmartPointer<vtkPolyData>::New();
  output->DeepCopy(m3c->GetOutput());
  return output;
}

// Silences the expected errors of a filter and counts them.
struct ErrorCounter
{
  int Errors = 0;
  void Watch(vtkObject* object)
  {
    auto callback = [](vtkObject*, unsigned long, void* clientData, void*)
    { ++static_cast<ErrorCounter*>(clientData)->Errors; };
    vtkNew<vtkCallbackCommand> command;
    command->SetCallback(callback);
    command->SetClientData(this);
    object->AddObserver(vtkCommand::ErrorEvent, command);
  }
};

TEST(Extraction, RandomVolumesKeepTheContract)
{
  int volumes = 0;
  for (unsigned seed = 1; seed <= 24; ++seed)
  {
    const int dims[3] = { 5 + int(seed % 7) * 2, 4 + int(seed % 5) * 3, 3 + int(seed % 4) * 4 };
    const int labelCount = 2 + int(seed % 7);
    const double noise = (seed % 3) * 0.15;
    const auto labels = RandomLabels(dims, labelCount, noise, seed);
    auto image = MakeImage<vtkTypeInt32Array>(dims, labels);
    auto mesh = Extract(image);
    const auto report = mmtest::CheckInvariants(mesh, 0);
    EXPECT_TRUE(report.ok()) << "seed " << seed << ": " << mmtest::Describe(report);

    // Every label present has a surface; the materials lie within the image box grown by
    // half a voxel on every side (the closing layer's mid-edges).
    std::set<long long> present(labels.begin(), labels.end());
    present.insert(0);
    EXPECT_EQ(mmtest::MaterialsOf(mesh), present) << "seed " << seed;
    double total = 0.0;
    for (const auto& material : report.materials)
    {
      total += material.volume;
    }
    EXPECT_LE(total, double(dims[0]) * dims[1] * dims[2] + 1e-6) << "seed " << seed;
    EXPECT_GT(total, 0.0);
    ++volumes;
  }
  EXPECT_EQ(volumes, 24);
}

TEST(Extraction, SpacingAndDirectionOnlyMovePoints)
{
  const int dims[3] = { 11, 9, 8 };
  const auto labels = RandomLabels(dims, 5, 0.2, 77);
  const auto plain = Extract(MakeImage<vtkTypeUInt8Array>(dims, labels));
  for (const bool mirrored : { false, true })
  {
    const Geometry g = Rotated(mirrored);
    const auto placed = Extract(MakeImage<vtkTypeUInt8Array>(dims, labels, g));
    ASSERT_EQ(placed->GetNumberOfPoints(), plain->GetNumberOfPoints());
    ASSERT_EQ(placed->GetNumberOfCells(), plain->GetNumberOfCells());
    double worst = 0.0;
    for (vtkIdType p = 0; p < plain->GetNumberOfPoints(); ++p)
    {
      double index[3], expected[3], actual[3];
      plain->GetPoint(p, index);
      placed->GetPoint(p, actual);
      for (int r = 0; r < 3; ++r)
      {
        expected[r] = g.Origin[r];
        for (int c = 0; c < 3; ++c)
        {
          expected[r] += g.Direction[3 * r + c] * g.Spacing[c] * index[c];
        }
        worst = std::max(worst, std::fabs(expected[r] - actual[r]));
      }
    }
    EXPECT_LT(worst, 1e-4);
    // Orientation is a world-space promise: a mirroring direction flips the triangles.
    // Rotated images get double-precision points by default, which keeps them disjoint.
    EXPECT_EQ(placed->GetPoints()->GetDataType(), VTK_DOUBLE);
    const auto report = mmtest::CheckInvariants(placed, 0);
    EXPECT_TRUE(report.ok()) << (mirrored ? "mirrored: " : "rotated: ") << mmtest::Describe(report);
  }
}

TEST(Extraction, OutputDoesNotDependOnThreads)
{
  const int dims[3] = { 40, 33, 29 };
  const auto labels = RandomLabels(dims, 8, 0.1, 5);
  auto image = MakeImage<vtkTypeInt16Array>(dims, labels);
  vtkSMPTools::Initialize(1);
  const auto one = Extract(image);
  vtkSMPTools::Initialize(2);
  const auto two = Extract(image);
  vtkSMPTools::Initialize(0);
  EXPECT_GT(one->GetNumberOfCells(), 1000);
  EXPECT_EQ(mmtest::CompareMeshes(two, one, 0.0, { "BoundaryLabels" }, { "NodeType" }), "");
}

TEST(Extraction, JunctionDenseVolumesKeepTheContractForAnyThreadCount)
{
  // Hundreds of labels (16-bit materials) in small cells with noise: most surface cubes
  // hold three or more materials, so most nodes are classed from the cube cases' holder
  // counts, at the grid's borders too when the boundary is left open. The noise makes the
  // labels as fragmented as an MRI's intensities, which the filter refuses by default.
  const int dims[3] = { 31, 26, 23 };
  const auto labels = RandomLabels(dims, 300, 0.3, 21);
  auto image = MakeImage<vtkTypeUInt16Array>(dims, labels);
  for (const bool closed : { true, false })
  {
    vtkNew<vtkMultiMaterialMarchingCubes> m3c;
    m3c->SetCloseBoundary(closed);
    m3c->AllowFragmentedLabelsOn();
    vtkSMPTools::Initialize(1);
    const auto one = Extract(image, m3c);
    vtkSMPTools::Initialize(2);
    const auto two = Extract(image, m3c);
    vtkSMPTools::Initialize(0);
    EXPECT_GT(one->GetNumberOfCells(), 50000);
    EXPECT_EQ(mmtest::CompareMeshes(two, one, 0.0, { "BoundaryLabels" }, { "NodeType" }), "")
      << (closed ? "closed" : "open");
    mmtest::InvariantOptions options;
    options.expectClosed = closed;
    const auto report = mmtest::CheckInvariants(one, 0, options);
    EXPECT_TRUE(report.ok()) << (closed ? "closed: " : "open: ") << mmtest::Describe(report);
    auto* types = vtkUnsignedCharArray::SafeDownCast(one->GetPointData()->GetArray("NodeType"));
    ASSERT_NE(types, nullptr);
    std::map<int, int> perType;
    for (vtkIdType p = 0; p < types->GetNumberOfTuples(); ++p)
    {
      ++perType[types->GetValue(p)];
    }
    EXPECT_GT(perType[1], 1000); // edge nodes
    EXPECT_GT(perType[2], 1000); // corner nodes
  }
}

// Each triangle as its sorted corner coordinates and its labels, to compare meshes whose
// points are numbered differently.
std::multiset<std::vector<double>> TriangleSet(vtkPolyData* mesh)
{
  std::multiset<std::vector<double>> triangles;
  vtkDataArray* labels = mesh->GetCellData()->GetArray("BoundaryLabels");
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    vtkIdType count;
    const vtkIdType* ids;
    mesh->GetCellPoints(c, count, ids);
    std::vector<std::vector<double>> corners;
    for (vtkIdType k = 0; k < count; ++k)
    {
      double x[3];
      mesh->GetPoint(ids[k], x);
      corners.push_back({ x[0], x[1], x[2] });
    }
    // Rotate so that the smallest corner comes first: keeps the orientation.
    std::rotate(corners.begin(), std::min_element(corners.begin(), corners.end()), corners.end());
    std::vector<double> key{ labels->GetComponent(c, 0), labels->GetComponent(c, 1) };
    for (const auto& corner : corners)
    {
      key.insert(key.end(), corner.begin(), corner.end());
    }
    triangles.insert(key);
  }
  return triangles;
}

void ReclassifyNodes(vtkPolyData* mesh)
{
  const vtkIdType cells = mesh->GetNumberOfCells();
  std::vector<long long> connectivity, pairs;
  vtkDataArray* labels = mesh->GetCellData()->GetArray("BoundaryLabels");
  for (vtkIdType c = 0; c < cells; ++c)
  {
    vtkIdType count;
    const vtkIdType* ids;
    mesh->GetCellPoints(c, count, ids);
    connectivity.insert(connectivity.end(), ids, ids + count);
    pairs.push_back(static_cast<long long>(labels->GetComponent(c, 0)));
    pairs.push_back(static_cast<long long>(labels->GetComponent(c, 1)));
  }
  auto* types = vtkUnsignedCharArray::SafeDownCast(mesh->GetPointData()->GetArray("NodeType"));
  m3c::ClassifyNodes(static_cast<std::size_t>(mesh->GetNumberOfPoints()), connectivity.data(), 3,
    static_cast<std::size_t>(cells), pairs.data(), types->GetPointer(0));
}

TEST(Extraction, BlocksAppendToTheWholeSurface)
{
  const int dims[3] = { 17, 14, 23 };
  const auto labels = RandomLabels(dims, 6, 0.1, 11);
  auto image = MakeImage<vtkTypeInt32Array>(dims, labels);
  const auto whole = Extract(image);
  for (const int pieces : { 2, 3, 5 })
  {
    vtkNew<vtkAppendPolyData> append;
    vtkIdType cells = 0;
    for (int piece = 0; piece < pieces; ++piece)
    {
      vtkNew<vtkMultiMaterialMarchingCubes> m3c;
      m3c->SetInputData(image);
      m3c->UpdatePiece(piece, pieces, 0);
      auto part = vtkSmartPointer<vtkPolyData>::New();
      part->DeepCopy(m3c->GetOutput());
      EXPECT_LT(part->GetNumberOfCells(), whole->GetNumberOfCells()) << pieces << " pieces";
      cells += part->GetNumberOfCells();
      append->AddInputData(part);
    }
    vtkNew<vtkCleanPolyData> merge; // merges the points that blocks share on their seams
    merge->SetInputConnection(append->GetOutputPort());
    merge->PointMergingOn();
    merge->SetTolerance(0.0);
    merge->Update();
    vtkPolyData* merged = merge->GetOutput();
    EXPECT_EQ(cells, whole->GetNumberOfCells()) << pieces << " pieces";
    EXPECT_EQ(merged->GetNumberOfCells(), whole->GetNumberOfCells()) << pieces << " pieces";
    EXPECT_EQ(merged->GetNumberOfPoints(), whole->GetNumberOfPoints()) << pieces << " pieces";
    EXPECT_EQ(mmtest::MaterialsOf(merged), mmtest::MaterialsOf(whole));
    EXPECT_EQ(TriangleSet(merged), TriangleSet(whole)) << pieces << " pieces";
    // A seam node's class depends on cells of both blocks: classify the merged mesh anew.
    ReclassifyNodes(merged);
    const auto report = mmtest::CheckInvariants(merged, 0);
    EXPECT_TRUE(report.ok()) << pieces << " pieces: " << mmtest::Describe(report);
  }
}

TEST(Extraction, PlanesGiveClosedOrientedContours)
{
  for (int flat = 0; flat < 3; ++flat)
  {
    for (unsigned seed = 1; seed <= 6; ++seed)
    {
      int dims[3] = { 13 + int(seed), 9 + 2 * int(seed), 7 + int(seed) };
      dims[flat] = 1;
      const auto labels = RandomLabels(dims, 2 + int(seed % 5), 0.2, 100 * flat + seed);
      const auto mesh = Extract(MakeImage<vtkTypeUInt16Array>(dims, labels));
      EXPECT_EQ(mesh->GetNumberOfPolys(), 0);
      EXPECT_GT(mesh->GetNumberOfLines(), 0);
      mmtest::InvariantOptions options;
      options.planeNormal[0] = options.planeNormal[1] = options.planeNormal[2] = 0.0;
      options.planeNormal[flat] = 1.0;
      const auto report = mmtest::CheckInvariants(mesh, 0, options);
      EXPECT_TRUE(report.ok()) << "flat axis " << flat << " seed " << seed << ": "
                               << mmtest::Describe(report);
      std::set<long long> present(labels.begin(), labels.end());
      present.insert(0);
      EXPECT_EQ(mmtest::MaterialsOf(mesh), present);
    }
  }
}

// The label of the grid point nearest to each cell's centroid: in a single checkerboard
// square or cube every cell cuts off one corner, of a material that lost the priority.
std::multiset<long long> CutCornerLabels(vtkPolyData* mesh, vtkImageData* image)
{
  std::multiset<long long> cut;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    vtkIdType count;
    const vtkIdType* ids;
    mesh->GetCellPoints(c, count, ids);
    double centroid[3] = { 0, 0, 0 };
    for (vtkIdType k = 0; k < count; ++k)
    {
      double x[3];
      mesh->GetPoint(ids[k], x);
      for (int a = 0; a < 3; ++a)
      {
        centroid[a] += x[a] / count;
      }
    }
    int ijk[3];
    for (int a = 0; a < 3; ++a)
    {
      ijk[a] = static_cast<int>(std::lround(centroid[a]));
    }
    cut.insert(
      static_cast<long long>(image->GetScalarComponentAsDouble(ijk[0], ijk[1], ijk[2], 0)));
  }
  return cut;
}

TEST(Extraction, PriorityDecidesWhichDiagonalStaysConnected)
{
  // Checkerboards of labels 1 and 2, where both diagonals of every face qualify.
  for (const int depth : { 1, 2 })
  {
    const int dims[3] = { 2, 2, depth };
    std::vector<long long> labels;
    for (int k = 0; k < depth; ++k)
      for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i)
          labels.push_back(1 + (i + j + k) % 2);
    auto image = MakeImage<vtkTypeUInt8Array>(dims, labels);
    const std::size_t cells = depth == 1 ? 2 : 4;
    for (const long long winner : { 1, 2 })
    {
      vtkNew<vtkMultiMaterialMarchingCubes> m3c;
      m3c->CloseBoundaryOff();
      if (winner == 2)
      {
        m3c->SetPriorityLabel(0, 2);
      }
      const auto mesh = Extract(image, m3c);
      const std::vector<long long> losers(cells, 3 - winner);
      EXPECT_EQ(
        CutCornerLabels(mesh, image), std::multiset<long long>(losers.begin(), losers.end()))
        << "depth " << depth << " winner " << winner;
    }
  }
  // A larger checkerboard, closed, keeps the contract either way.
  const int dims[3] = { 6, 5, 4 };
  std::vector<long long> labels;
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i)
        labels.push_back(1 + (i + j + k) % 2);
  vtkNew<vtkMultiMaterialMarchingCubes> m3c;
  m3c->SetPriorityLabel(0, 2);
  const auto reversed = Extract(MakeImage<vtkTypeUInt8Array>(dims, labels), m3c);
  const auto report = mmtest::CheckInvariants(reversed, 0);
  EXPECT_TRUE(report.ok()) << mmtest::Describe(report);
}

TEST(Extraction, SelectedLabelsAndBackground)
{
  const int dims[3] = { 12, 10, 9 };
  const auto labels = RandomLabels(dims, 6, 0.05, 3);
  auto image = MakeImage<vtkTypeInt32Array>(dims, labels);

  vtkNew<vtkMultiMaterialMarchingCubes> subset;
  subset->SetSelectedLabel(0, 2);
  subset->SetSelectedLabel(1, 4);
  const auto selected = Extract(image, subset);
  EXPECT_EQ(mmtest::MaterialsOf(selected), (std::set<long long>{ 0, 2, 4 }));
  EXPECT_TRUE(mmtest::CheckInvariants(selected, 0).ok());

  // Another background: label 3 surrounds everything and is component 1.
  vtkNew<vtkMultiMaterialMarchingCubes> other;
  other->SetBackgroundLabel(3);
  const auto mesh = Extract(image, other);
  const auto report = mmtest::CheckInvariants(mesh, 3);
  EXPECT_TRUE(report.ok()) << mmtest::Describe(report);
  auto* background =
    vtkTypeInt64Array::SafeDownCast(mesh->GetFieldData()->GetArray("BackgroundLabel"));
  ASSERT_NE(background, nullptr);
  EXPECT_EQ(background->GetValue(0), 3);
  EXPECT_NE(mesh->GetFieldData()->GetArray("VoxelSpacing"), nullptr);
}

TEST(Extraction, OpenBoundaryLeavesBorderMaterialsOpen)
{
  // A ball of label 2 inside a block of label 1 that fills the image.
  const int dims[3] = { 12, 12, 12 };
  std::vector<long long> labels;
  for (int k = 0; k < 12; ++k)
    for (int j = 0; j < 12; ++j)
      for (int i = 0; i < 12; ++i)
        labels.push_back(
          (i - 5.5) * (i - 5.5) + (j - 5.5) * (j - 5.5) + (k - 5.5) * (k - 5.5) < 12 ? 2 : 1);
  auto image = MakeImage<vtkTypeUInt8Array>(dims, labels);
  vtkNew<vtkMultiMaterialMarchingCubes> m3c;
  m3c->CloseBoundaryOff();
  const auto open = Extract(image, m3c);
  EXPECT_EQ(mmtest::MaterialsOf(open), (std::set<long long>{ 1, 2 }));
  mmtest::InvariantOptions options;
  options.expectClosed = false;
  EXPECT_TRUE(mmtest::CheckInvariants(open, 0, options).ok());
  const auto closed = Extract(image);
  EXPECT_EQ(mmtest::MaterialsOf(closed), (std::set<long long>{ 0, 1, 2 }));
  EXPECT_GT(closed->GetNumberOfCells(), open->GetNumberOfCells());
}

template <typename ArrayType>
void ExpectSameSurfaceForType(const std::vector<long long>& labels, const int dims[3],
  const vtkPolyData* reference, const std::map<long long, long long>& relabel)
{
  std::vector<long long> mapped;
  for (const long long l : labels)
  {
    mapped.push_back(relabel.at(l));
  }
  auto image = MakeImage<ArrayType>(dims, mapped);
  const std::string type = image->GetPointData()->GetScalars()->GetDataTypeAsString();
  auto mesh = Extract(image);
  EXPECT_EQ(mesh->GetNumberOfCells(), const_cast<vtkPolyData*>(reference)->GetNumberOfCells())
    << type;
  const auto report = mmtest::CheckInvariants(mesh, 0);
  EXPECT_TRUE(report.ok()) << type << ": " << mmtest::Describe(report);
}

TEST(Extraction, EveryLabelTypeGivesTheSameSurface)
{
  const int dims[3] = { 9, 8, 7 };
  const auto labels = RandomLabels(dims, 4, 0.2, 9);
  const auto reference = Extract(MakeImage<vtkTypeUInt8Array>(dims, labels));
  // Order-preserving relabellings keep the priority order, hence the surface.
  const std::map<long long, long long> same{ { 0, 0 }, { 1, 1 }, { 2, 2 }, { 3, 3 } };
  const std::map<long long, long long> wide{ { 0, 0 }, { 1, 70000 }, { 2, 5000000000LL },
    { 3, 9000000000000000000LL } };
  ExpectSameSurfaceForType<vtkTypeInt8Array>(labels, dims, reference, same);
  ExpectSameSurfaceForType<vtkTypeUInt16Array>(labels, dims, reference, same);
  ExpectSameSurfaceForType<vtkTypeInt16Array>(labels, dims, reference, same);
  ExpectSameSurfaceForType<vtkTypeUInt32Array>(labels, dims, reference, same);
  ExpectSameSurfaceForType<vtkTypeInt64Array>(labels, dims, reference, wide);
  ExpectSameSurfaceForType<vtkTypeUInt64Array>(labels, dims, reference, wide);
  ExpectSameSurfaceForType<vtkFloatArray>(labels, dims, reference, same);
  ExpectSameSurfaceForType<vtkDoubleArray>(labels, dims, reference, same);
  // Negative labels with the background 0 in the middle of the order.
  vtkNew<vtkMultiMaterialMarchingCubes> m3c;
  std::vector<long long> negative;
  for (const long long l : labels)
  {
    negative.push_back(l == 0 ? 0 : -l);
  }
  const auto mesh = Extract(MakeImage<vtkTypeInt32Array>(dims, negative), m3c);
  const auto report = mmtest::CheckInvariants(mesh, 0);
  EXPECT_TRUE(report.ok()) << mmtest::Describe(report);
}

TEST(Extraction, BadInputGivesAnErrorAndEmptyOutput)
{
  const int dims[3] = { 4, 4, 4 };
  std::vector<long long> labels(64, 1);
  auto fractional = MakeImage<vtkFloatArray>(dims, labels);
  vtkFloatArray::SafeDownCast(fractional->GetPointData()->GetScalars())->SetValue(5, 1.5f);
  auto noScalars = vtkSmartPointer<vtkImageData>::New();
  noScalars->SetDimensions(4, 4, 4);
  auto twoComponents = MakeImage<vtkFloatArray>(dims, labels);
  vtkNew<vtkFloatArray> pairs;
  pairs->SetNumberOfComponents(2);
  pairs->SetNumberOfTuples(64);
  pairs->Fill(1.0);
  twoComponents->GetPointData()->SetScalars(pairs);
  auto notANumber = MakeImage<vtkDoubleArray>(dims, labels);
  vtkDoubleArray::SafeDownCast(notANumber->GetPointData()->GetScalars())->SetValue(0, std::nan(""));
  const int line[3] = { 1, 1, 8 };
  auto oneDimensional = MakeImage<vtkTypeUInt8Array>(line, std::vector<long long>(8, 1));
  for (vtkImageData* bad : { fractional.Get(), noScalars.Get(), twoComponents.Get(),
         notANumber.Get(), oneDimensional.Get() })
  {
    vtkNew<vtkMultiMaterialMarchingCubes> m3c;
    ErrorCounter errors;
    errors.Watch(m3c);
    m3c->SetInputData(bad);
    m3c->Update();
    EXPECT_GE(errors.Errors, 1);
    EXPECT_EQ(m3c->GetOutput()->GetNumberOfPoints(), 0);
    EXPECT_EQ(m3c->GetOutput()->GetNumberOfCells(), 0);
  }
}

TEST(Extraction, ReportsProgressAndHonoursPrecision)
{
  const int dims[3] = { 20, 20, 20 };
  auto image = MakeImage<vtkTypeUInt8Array>(dims, RandomLabels(dims, 3, 0.0, 4));
  vtkNew<vtkMultiMaterialMarchingCubes> m3c;
  std::vector<double> progress;
  vtkNew<vtkCallbackCommand> command;
  command->SetClientData(&progress);
  command->SetCallback([](vtkObject*, unsigned long, void* clientData, void* callData)
    { static_cast<std::vector<double>*>(clientData)->push_back(*static_cast<double*>(callData)); });
  m3c->AddObserver(vtkCommand::ProgressEvent, command);
  m3c->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  const auto mesh = Extract(image, m3c);
  EXPECT_EQ(mesh->GetPoints()->GetDataType(), VTK_DOUBLE);
  ASSERT_GE(progress.size(), 10u);
  EXPECT_TRUE(std::is_sorted(progress.begin(), progress.end()));
  EXPECT_DOUBLE_EQ(progress.back(), 1.0);
}

TEST(Extraction, JunctionNodesAreClassified)
{
  // Three materials as wedges around the line x = y = 5.5: the junction line's nodes are
  // edge nodes; where it meets the background they are corner nodes.
  const int dims[3] = { 12, 12, 10 };
  std::vector<long long> labels;
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i)
      {
        const double angle = std::atan2(j - 5.5, i - 5.5);
        labels.push_back(angle < -1.0 ? 1 : (angle < 1.2 ? 2 : 3));
      }
  const auto mesh = Extract(MakeImage<vtkTypeUInt8Array>(dims, labels));
  auto* types = vtkUnsignedCharArray::SafeDownCast(mesh->GetPointData()->GetArray("NodeType"));
  ASSERT_NE(types, nullptr);
  int edgeOnAxis = 0, cornerCount = 0;
  for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p)
  {
    double x[3];
    mesh->GetPoint(p, x);
    if (types->GetValue(p) == 1 && std::fabs(x[0] - 5.5) <= 0.5 && std::fabs(x[1] - 5.5) <= 0.5)
    {
      ++edgeOnAxis;
    }
    cornerCount += types->GetValue(p) == 2;
  }
  EXPECT_GE(edgeOnAxis, dims[2] - 2); // one per layer of cubes along the junction line
  EXPECT_GE(cornerCount, 2);
  EXPECT_TRUE(mmtest::CheckInvariants(mesh, 0).ok());
}

TEST(Extraction, RefusesASurfaceLargerThanTheMemoryAllowed)
{
  const int dims[3] = { 24, 24, 24 };
  auto image = MakeImage<vtkTypeUInt8Array>(dims, RandomLabels(dims, 6, 0.3, 8));
  vtkNew<vtkMultiMaterialMarchingCubes> limited;
  limited->SetMaximumOutputMemory(0.25); // MiB; the surface needs several
  ErrorCounter errors;
  errors.Watch(limited);
  limited->SetInputData(image);
  limited->Update();
  EXPECT_EQ(errors.Errors, 1);
  EXPECT_EQ(limited->GetOutput()->GetNumberOfCells(), 0);
  // The default limit is the memory available, which this surface fits in.
  EXPECT_GT(Extract(image)->GetNumberOfCells(), 10000);
}
}
