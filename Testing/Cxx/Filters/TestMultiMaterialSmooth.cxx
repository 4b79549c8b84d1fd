// vtkMultiMaterialSmooth: node classes on hand-made meshes, the output contract after
// smoothing random volumes and planes, the motion constraints (corners fixed, edge nodes
// along their curve, border nodes on their plane, the distance bound), fidelity to
// analytic surfaces, thread-count independence and progress.
#include "BaselineCompare.h"
#include "CompressedLists.h"
#include "DecimationChecks.h"
#include "MeshChecks.h"
#include "NodeClassification.h"
#include "SurfaceSmoothing.h"
#include "TestImages.h"
#include "vtkMultiMaterialMarchingCubes.h"
#include "vtkMultiMaterialSmooth.h"

#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>
#include <vtkTypeInt32Array.h>
#include <vtkTypeUInt8Array.h>
#include <vtkUnsignedCharArray.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <vector>

namespace
{
using Configure = std::function<void(vtkMultiMaterialSmooth*)>;

vtkSmartPointer<vtkPolyData> Extract(vtkImageData* image)
{
  vtkNew<vtkMultiMaterialMarchingCubes> m3c;
  m3c->SetInputData(image);
  m3c->Update();
  auto output = vtkSmartPointer<vtkPolyData>::New();
  output->DeepCopy(m3c->GetOutput());
  return output;
}

vtkSmartPointer<vtkPolyData> Smooth(vtkPolyData* surface, const Configure& configure = {})
{
  vtkNew<vtkMultiMaterialSmooth> smooth;
  smooth->SetInputData(surface);
  if (configure)
  {
    configure(smooth);
  }
  smooth->Update();
  auto output = vtkSmartPointer<vtkPolyData>::New();
  output->DeepCopy(smooth->GetOutput());
  return output;
}

// The filter after a run with the default settings and the given method (its counters
// are read after the run).
vtkSmartPointer<vtkMultiMaterialSmooth> SmoothWithMethod(vtkPolyData* surface, bool sinc)
{
  auto smooth = vtkSmartPointer<vtkMultiMaterialSmooth>::New();
  smooth->SetInputData(surface);
  smooth->SetSmoothingMethod(
    sinc ? vtkMultiMaterialSmooth::WINDOWED_SINC : vtkMultiMaterialSmooth::LAPLACIAN);
  smooth->Update();
  return smooth;
}

std::array<double, 3> PointOf(vtkPolyData* mesh, vtkIdType id)
{
  std::array<double, 3> p;
  mesh->GetPoint(id, p.data());
  return p;
}

double Distance(const std::array<double, 3>& a, const std::array<double, 3>& b)
{
  return std::sqrt(
    (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

double SegmentDistance(
  const std::array<double, 3>& p, const std::array<double, 3>& a, const std::array<double, 3>& b)
{
  double ab[3], ap[3], length2 = 0, along = 0;
  for (int k = 0; k < 3; ++k)
  {
    ab[k] = b[k] - a[k];
    ap[k] = p[k] - a[k];
    length2 += ab[k] * ab[k];
    along += ab[k] * ap[k];
  }
  const double t = length2 > 0 ? std::clamp(along / length2, 0.0, 1.0) : 0.0;
  return Distance(p, { a[0] + t * ab[0], a[1] + t * ab[1], a[2] + t * ab[2] });
}

std::vector<long long> Connectivity(vtkPolyData* mesh, int& cellSize)
{
  vtkCellArray* cells = mesh->GetNumberOfLines() > 0 ? mesh->GetLines() : mesh->GetPolys();
  cellSize = mesh->GetNumberOfLines() > 0 ? 2 : 3;
  std::vector<long long> ids;
  vtkDataArray* connectivity = cells->GetConnectivityArray();
  for (vtkIdType i = 0; i < connectivity->GetNumberOfTuples(); ++i)
  {
    ids.push_back(static_cast<long long>(connectivity->GetComponent(i, 0)));
  }
  return ids;
}

std::vector<long long> Pairs(vtkPolyData* mesh)
{
  std::vector<long long> pairs;
  vtkDataArray* labels = mesh->GetCellData()->GetArray("BoundaryLabels");
  for (vtkIdType c = 0; c < labels->GetNumberOfTuples(); ++c)
  {
    pairs.push_back(static_cast<long long>(labels->GetComponent(c, 0)));
    pairs.push_back(static_cast<long long>(labels->GetComponent(c, 1)));
  }
  return pairs;
}

// Every constraint of the smoothing between the extractor's `before` and `after`:
// same cells and labels, no point farther than `bound`, corners fixed, edge nodes
// within `bound` of their original curve, border nodes on their plane.
void ExpectConstrainedMotion(vtkPolyData* before, vtkPolyData* after, double bound)
{
  ASSERT_EQ(after->GetNumberOfPoints(), before->GetNumberOfPoints());
  ASSERT_EQ(after->GetNumberOfCells(), before->GetNumberOfCells());
  int cellSize = 0;
  const std::vector<long long> cells = Connectivity(before, cellSize);
  const std::vector<long long> pairs = Pairs(before);
  EXPECT_EQ(Connectivity(after, cellSize), cells);
  EXPECT_EQ(Pairs(after), pairs);

  const std::size_t n = static_cast<std::size_t>(before->GetNumberOfPoints());
  std::vector<std::uint8_t> types(n);
  std::vector<long long> along(2 * n);
  m3c::ClassifyNodes<long long>(
    n, cells.data(), cellSize, pairs.size() / 2, pairs.data(), types.data(), along.data());
  vtkDataArray* planes = before->GetFieldData()->GetArray("BorderPlanes");
  ASSERT_NE(planes, nullptr);
  int moved = 0;
  for (std::size_t p = 0; p < n; ++p)
  {
    const auto start = PointOf(before, p), end = PointOf(after, p);
    const double distance = Distance(start, end);
    moved += distance > 1e-6;
    ASSERT_LE(distance, bound * (1 + 1e-6) + 1e-6) << "point " << p;
    if (types[p] == m3c::CornerNode)
    {
      ASSERT_EQ(distance, 0.0) << "corner node " << p << " moved";
    }
    if (types[p] == m3c::EdgeNode)
    {
      const double off = std::min(SegmentDistance(end, start, PointOf(before, along[2 * p])),
        SegmentDistance(end, start, PointOf(before, along[2 * p + 1])));
      ASSERT_LE(off, bound * (1 + 1e-6) + 1e-6) << "edge node " << p << " left its curve";
    }
    for (vtkIdType i = 0; i < planes->GetNumberOfTuples(); ++i)
    {
      double plane[4];
      planes->GetTuple(i, plane);
      auto offset = [&](const std::array<double, 3>& x)
      { return plane[0] * x[0] + plane[1] * x[1] + plane[2] * x[2] - plane[3]; };
      if (std::fabs(offset(start)) < 1e-4)
      {
        ASSERT_LT(std::fabs(offset(end)), 1e-4) << "border node " << p << " left plane " << i;
      }
    }
  }
  EXPECT_GT(moved, 0);
}

std::map<long long, double> VolumesOf(const mmtest::InvariantReport& report)
{
  std::map<long long, double> volumes;
  for (const auto& material : report.materials)
  {
    volumes[material.label] = material.volume;
  }
  return volumes;
}

// ---- Node classes on a hand-made mesh ------------------------------------------------

// Three fins around a spine along z (points 0..3 at z = 0..3): fin 0 separates materials
// 1|2, fin 1 2|3, fin 2 1|3. The inner spine points are edge nodes (their curve
// neighbours are the spine points beside them), the spine's ends corner nodes, the fin
// points simple nodes.
vtkSmartPointer<vtkPolyData> ThreeFins(bool bentSpine)
{
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  for (int z = 0; z < 4; ++z)
  {
    points->InsertNextPoint(bentSpine && z == 2 ? 0.3 : 0.0, 0.0, z);
  }
  const double angles[3] = { 0.0, 2.1, 4.2 };
  for (const double angle : angles)
  {
    for (int z = 0; z < 4; ++z)
    {
      points->InsertNextPoint(std::cos(angle), std::sin(angle) + 0.2 * (z % 2), z);
    }
  }
  mesh->SetPoints(points);
  vtkNew<vtkCellArray> triangles;
  vtkNew<vtkTypeInt32Array> labels;
  labels->SetName("BoundaryLabels");
  labels->SetNumberOfComponents(2);
  const int finPairs[3][2] = { { 1, 2 }, { 2, 3 }, { 1, 3 } };
  for (int fin = 0; fin < 3; ++fin)
  {
    const vtkIdType outer = 4 + 4 * fin;
    for (vtkIdType z = 0; z < 3; ++z)
    {
      const vtkIdType first[3] = { z, z + 1, outer + z + 1 };
      const vtkIdType second[3] = { z, outer + z + 1, outer + z };
      triangles->InsertNextCell(3, first);
      triangles->InsertNextCell(3, second);
      for (int twice = 0; twice < 2; ++twice)
      {
        labels->InsertNextTuple2(finPairs[fin][0], finPairs[fin][1]);
      }
    }
  }
  mesh->SetPolys(triangles);
  mesh->GetCellData()->AddArray(labels);
  return mesh;
}

TEST(SmoothingNodes, SpineOfThreeFinsHasEdgeAndCornerNodes)
{
  auto mesh = ThreeFins(false);
  int cellSize = 0;
  const auto cells = Connectivity(mesh, cellSize);
  const auto pairs = Pairs(mesh);
  std::vector<std::uint8_t> types(16);
  std::vector<long long> along(32);
  m3c::ClassifyNodes<long long>(
    16, cells.data(), 3, pairs.size() / 2, pairs.data(), types.data(), along.data());
  const std::vector<std::uint8_t> expected{ 2, 1, 1, 2, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0 };
  EXPECT_EQ(types, expected);
  EXPECT_EQ(along[2], 0);
  EXPECT_EQ(along[3], 2);
  EXPECT_EQ(along[4], 1);
  EXPECT_EQ(along[5], 3);
  for (const int p : { 0, 3, 4, 9 })
  {
    EXPECT_EQ(along[2 * p], -1);
    EXPECT_EQ(along[2 * p + 1], -1);
  }

  // The filter computes NodeType for an input that has none.
  auto smoothed = Smooth(mesh, [](vtkMultiMaterialSmooth* s) { s->SetConstraintDistance(0.25); });
  auto* nodeTypes =
    vtkUnsignedCharArray::SafeDownCast(smoothed->GetPointData()->GetArray("NodeType"));
  ASSERT_NE(nodeTypes, nullptr);
  for (vtkIdType p = 0; p < 16; ++p)
  {
    EXPECT_EQ(nodeTypes->GetValue(p), expected[p]) << "point " << p;
  }
}

// The classes straight from their definition (NodeClassification.h), point by point,
// against the threaded classification with and without the caller's cells-around lists.
TEST(SmoothingNodes, ClassesFollowTheDefinitionForAnyThreadsAndLists)
{
  const int dims[3] = { 30, 26, 22 };
  auto surface =
    Extract(mmtest::MakeImage<vtkTypeInt32Array>(dims, mmtest::RandomLabels(dims, 7, 0.1, 5)));
  int cellSize = 0;
  const auto cells = Connectivity(surface, cellSize);
  const auto pairs = Pairs(surface);
  const std::size_t n = static_cast<std::size_t>(surface->GetNumberOfPoints());
  const std::size_t numberOfCells = pairs.size() / 2;
  std::vector<std::set<long long>> materials(n), neighbours(n);
  for (std::size_t c = 0; c < numberOfCells; ++c)
  {
    for (int k = 0; k < cellSize; ++k)
    {
      const long long p = cells[c * cellSize + k];
      materials[p].insert({ pairs[2 * c], pairs[2 * c + 1] });
      for (int l = 0; l < cellSize; ++l)
      {
        if (l != k)
        {
          neighbours[p].insert(cells[c * cellSize + l]);
        }
      }
    }
  }
  std::vector<std::uint8_t> expectedTypes(n, m3c::SimpleNode);
  std::vector<long long> expectedAlong(2 * n, -1);
  for (std::size_t p = 0; p < n; ++p)
  {
    if (materials[p].size() < 3)
    {
      continue;
    }
    std::vector<long long> holdingAll;
    for (const long long q : neighbours[p])
    {
      if (std::includes(
            materials[q].begin(), materials[q].end(), materials[p].begin(), materials[p].end()))
      {
        holdingAll.push_back(q);
      }
    }
    expectedTypes[p] = holdingAll.size() == 2 ? m3c::EdgeNode : m3c::CornerNode;
    if (holdingAll.size() == 2)
    {
      std::copy(holdingAll.begin(), holdingAll.end(), expectedAlong.begin() + 2 * p);
    }
  }
  EXPECT_GT(std::count(expectedTypes.begin(), expectedTypes.end(), m3c::EdgeNode), 100);
  EXPECT_GT(std::count(expectedTypes.begin(), expectedTypes.end(), m3c::CornerNode), 10);

  const m3c::CompressedLists around = m3c::CellsAroundPoints(
    n, cells.data(), cellSize, numberOfCells, [](std::size_t) { return false; });
  for (const int threads : { 1, 2 })
  {
    for (const m3c::CompressedLists* lists :
      { static_cast<const m3c::CompressedLists*>(nullptr), &around })
    {
      vtkSMPTools::Initialize(threads);
      std::vector<std::uint8_t> types(n);
      std::vector<long long> along(2 * n);
      m3c::ClassifyNodes<long long>(
        n, cells.data(), cellSize, numberOfCells, pairs.data(), types.data(), along.data(), lists);
      EXPECT_EQ(types, expectedTypes) << threads << " threads, lists given: " << !!lists;
      EXPECT_EQ(along, expectedAlong) << threads << " threads, lists given: " << !!lists;
    }
  }
  vtkSMPTools::Initialize(0);
}

TEST(SmoothingNodes, EdgeNodesMoveAlongTheirCurveAndCornersStay)
{
  // A straight spine: its edge nodes may only slide along it.
  auto straight = ThreeFins(false);
  auto smoothed = Smooth(straight, [](vtkMultiMaterialSmooth* s) { s->ConstrainMotionOff(); });
  for (vtkIdType p = 0; p < 4; ++p)
  {
    const auto x = PointOf(smoothed, p);
    EXPECT_EQ(x[0], 0.0) << "spine point " << p;
    EXPECT_EQ(x[1], 0.0) << "spine point " << p;
  }
  EXPECT_EQ(PointOf(smoothed, 0), PointOf(straight, 0));
  EXPECT_EQ(PointOf(smoothed, 3), PointOf(straight, 3));

  // A bent spine straightens: edge node 2 moves towards the line of its curve neighbours,
  // whatever the fins do; the fin points move too.
  auto bent = ThreeFins(true);
  auto straightened = Smooth(bent,
    [](vtkMultiMaterialSmooth* s)
    {
      s->ConstrainMotionOff();
      s->SetSmoothingMethodToLaplacian();
      s->SetNumberOfIterations(1);
    });
  EXPECT_NEAR(PointOf(straightened, 2)[0], 0.15, 1e-6); // halfway to the mean of its neighbours
  EXPECT_NEAR(PointOf(straightened, 2)[1], 0.0, 1e-6);
  EXPECT_NE(PointOf(straightened, 5), PointOf(bent, 5));
}

// ---- The contract after smoothing ------------------------------------------------------

TEST(Smoothing, RandomVolumesKeepTheContract)
{
  for (unsigned seed = 1; seed <= 12; ++seed)
  {
    const int dims[3] = { 6 + int(seed % 5) * 3, 5 + int(seed % 4) * 3, 4 + int(seed % 3) * 4 };
    const auto labels = mmtest::RandomLabels(dims, 2 + int(seed % 6), (seed % 3) * 0.1, seed);
    mmtest::Geometry geometry;
    geometry.Spacing[2] = seed % 2 ? 1.0 : 1.7; // anisotropic voxels too
    auto surface = Extract(mmtest::MakeImage<vtkTypeInt32Array>(dims, labels, geometry));
    for (const bool sinc : { true, false })
    {
      const auto smooth = SmoothWithMethod(surface, sinc);
      vtkPolyData* smoothed = smooth->GetOutput();
      const auto report = mmtest::CheckInvariants(smoothed, 0);
      EXPECT_TRUE(report.ok()) << "seed " << seed << (sinc ? " windowed sinc: " : " Laplacian: ")
                               << mmtest::Describe(report);
      ExpectConstrainedMotion(surface, smoothed, 0.5);
      EXPECT_EQ(smoothed->GetFieldData()->GetArray("VoxelSpacing") != nullptr, true);
    }
  }
}

// Smooths `surface` with both methods and expects every region that `measure` finds
// enclosing a positive amount to keep at least half of it, with at least `smallest`
// regions under 1 (one voxel or pixel) to guard, and the contract kept.
void ExpectRegionsKeepHalf(vtkPolyData* surface,
  const std::function<std::vector<double>(vtkPolyData*)>& measure, int smallest,
  const mmtest::InvariantOptions& options = {})
{
  const std::vector<double> before = measure(surface);
  for (const bool sinc : { true, false })
  {
    const auto smooth = SmoothWithMethod(surface, sinc);
    vtkPolyData* smoothed = smooth->GetOutput();
    const std::vector<double> after = measure(smoothed);
    ASSERT_EQ(after.size(), before.size());
    int small = 0;
    for (std::size_t r = 0; r < before.size(); ++r)
    {
      if (before[r] > 0)
      {
        EXPECT_GE(after[r], 0.5 * before[r]) << "region " << r << (sinc ? ", windowed sinc" : "");
        small += before[r] < 1.0;
      }
    }
    EXPECT_GT(small, smallest); // small regions are there to be guarded
    EXPECT_GT(smooth->GetNumberOfPointsRestored(), 0);
    const auto report = mmtest::CheckInvariants(smoothed, 0, options);
    EXPECT_TRUE(report.ok()) << mmtest::Describe(report);
  }
}

// Each closed region (a connected piece of one material's boundary) keeps at least half
// its volume: the low-pass filter would flatten the one-voxel regions of a noisy volume
// (the volume-mesh export tests' random volume 6) to about a millionth of their volume.
TEST(Smoothing, RegionsKeepHalfTheirVolume)
{
  const int dims[3] = { 13, 8, 9 };
  const mmtest::Geometry geometry{ { 0.8, 1.3, 2.1 }, { -4.5, 3.25, 10.0 },
    { 1, 0, 0, 0, -1, 0, 0, 0, 1 } };
  auto surface = Extract(
    mmtest::MakeImage<vtkTypeInt32Array>(dims, mmtest::RandomLabels(dims, 2, 0.08, 6), geometry));
  ExpectRegionsKeepHalf(surface, mmtest::RegionVolumes, 10);
}

// The same in 2D, by area: one-pixel regions of a noisy slice fell to a quarter.
TEST(Smoothing, RegionsKeepHalfTheirArea)
{
  const int dims[3] = { 31, 1, 27 };
  auto surface =
    Extract(mmtest::MakeImage<vtkTypeInt32Array>(dims, mmtest::RandomLabels(dims, 3, 0.1, 4)));
  mmtest::InvariantOptions options;
  std::fill(options.planeNormal, options.planeNormal + 3, 0.0);
  options.planeNormal[1] = 1.0;
  ExpectRegionsKeepHalf(
    surface, [&](vtkPolyData* mesh) { return mmtest::RegionAreas(mesh, options.planeNormal); }, 5,
    options);
}

TEST(Smoothing, RotatedImageKeepsTheContract)
{
  const int dims[3] = { 14, 12, 10 };
  const auto labels = mmtest::RandomLabels(dims, 5, 0.15, 31);
  mmtest::Geometry geometry;
  const double c = std::cos(0.6), s = std::sin(0.6);
  const double direction[9] = { c, -s, 0, s * 0.8, c * 0.8, -0.6, s * 0.6, c * 0.6, 0.8 };
  std::copy(direction, direction + 9, geometry.Direction);
  geometry.Spacing[0] = 0.7;
  geometry.Spacing[1] = 1.1;
  geometry.Spacing[2] = 1.9;
  auto surface = Extract(mmtest::MakeImage<vtkTypeUInt8Array>(dims, labels, geometry));
  auto smoothed = Smooth(surface);
  const auto report = mmtest::CheckInvariants(smoothed, 0);
  EXPECT_TRUE(report.ok()) << mmtest::Describe(report);
  ExpectConstrainedMotion(surface, smoothed, 0.35);
}

TEST(Smoothing, PlanesKeepTheContract)
{
  for (int axis = 0; axis < 3; ++axis)
  {
    int dims[3] = { 23, 19, 17 };
    dims[axis] = 1;
    const auto labels = mmtest::RandomLabels(dims, 5, 0.1, 11 + axis);
    auto surface = Extract(mmtest::MakeImage<vtkTypeInt32Array>(dims, labels));
    auto smoothed = Smooth(surface);
    mmtest::InvariantOptions options;
    std::fill(options.planeNormal, options.planeNormal + 3, 0.0);
    options.planeNormal[axis] = 1.0;
    const auto report = mmtest::CheckInvariants(smoothed, 0, options);
    EXPECT_TRUE(report.ok()) << "axis " << axis << ": " << mmtest::Describe(report);
    ExpectConstrainedMotion(surface, smoothed, 0.5);
    for (vtkIdType p = 0; p < smoothed->GetNumberOfPoints(); ++p)
    {
      ASSERT_EQ(PointOf(smoothed, p)[axis], PointOf(surface, p)[axis]) << "left the plane";
    }
  }
}

TEST(Smoothing, OutputDoesNotDependOnThreads)
{
  const int dims[3] = { 36, 31, 27 };
  auto surface =
    Extract(mmtest::MakeImage<vtkTypeInt32Array>(dims, mmtest::RandomLabels(dims, 7, 0.1, 9)));
  vtkSMPTools::Initialize(1);
  const auto one = Smooth(surface);
  vtkSMPTools::Initialize(2);
  const auto two = Smooth(surface);
  vtkSMPTools::Initialize(0);
  EXPECT_GT(one->GetNumberOfCells(), 1000);
  EXPECT_EQ(mmtest::CompareMeshes(two, one, 0.0, { "BoundaryLabels" }, { "NodeType" }), "");
}

TEST(SmoothingCore, PointsOfAFloatRunAreFloatsWithinTheBound)
{
  // The guards must judge the points the filter writes: with RoundToFloat every
  // coordinate the core hands back is a float already, and rounding keeps the distance
  // bound (GCC's vectorizer once dropped such a round trip in the decimation core).
  const int dims[3] = { 20, 18, 16 };
  const auto mesh =
    Extract(mmtest::MakeImage<vtkTypeInt32Array>(dims, mmtest::RandomLabels(dims, 5, 0.1, 11)));
  ASSERT_EQ(mesh->GetPoints()->GetDataType(), VTK_FLOAT);
  mmtest::CoreArrays arrays = mmtest::CoreArraysOf(mesh);
  std::vector<double>& points = arrays.Points;
  const std::vector<double> start = points;
  m3c::SmoothingSettings settings;
  settings.RoundToFloat = true;
  settings.MaximumDisplacement = 0.25;
  m3c::SmoothSurface(points.data(), points.size() / 3, arrays.Triangles.data(), 3,
    arrays.Triangles.size() / 3, arrays.Labels.data(), settings);
  std::size_t moved = 0, atTheBound = 0;
  for (std::size_t p = 0; p < points.size() / 3; ++p)
  {
    double squared = 0;
    for (int k = 0; k < 3; ++k)
    {
      const double x = points[3 * p + k];
      EXPECT_EQ(x, static_cast<double>(static_cast<float>(x))) << "point " << p;
      squared += (x - start[3 * p + k]) * (x - start[3 * p + k]);
    }
    EXPECT_LE(std::sqrt(squared), settings.MaximumDisplacement) << "point " << p;
    moved += squared > 0;
    atTheBound += std::sqrt(squared) > 0.99 * settings.MaximumDisplacement;
  }
  EXPECT_GT(moved, points.size() / 6);
  EXPECT_GT(atTheBound, 0u); // the bound was reached, so its margin was needed
}

TEST(Smoothing, ZeroIterationsPassTheInputThrough)
{
  const int dims[3] = { 9, 8, 7 };
  auto surface =
    Extract(mmtest::MakeImage<vtkTypeInt32Array>(dims, mmtest::RandomLabels(dims, 4, 0.1, 3)));
  auto same = Smooth(surface, [](vtkMultiMaterialSmooth* s) { s->SetNumberOfIterations(0); });
  EXPECT_EQ(mmtest::CompareMeshes(same, surface, 0.0, { "BoundaryLabels" }, { "NodeType" }), "");
}

// The surface of a small random volume of four materials.
vtkSmartPointer<vtkPolyData> SmallRandomSurface()
{
  const int dims[3] = { 12, 11, 10 };
  return Extract(mmtest::MakeImage<vtkTypeInt32Array>(dims, mmtest::RandomLabels(dims, 4, 0.1, 5)));
}

// The part times add up to no more than the run took, the crossing guard's only when it
// is on, and a failed run reports none.
TEST(Smoothing, ReportsItsPartTimes)
{
  vtkNew<vtkMultiMaterialSmooth> smooth;
  smooth->SetInputData(SmallRandomSurface());
  for (const bool guard : { true, false })
  {
    smooth->SetPreventIntersections(guard);
    const auto start = std::chrono::steady_clock::now();
    smooth->Update();
    const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double* parts = smooth->GetPartTimes();
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_GT(parts[k], 0.0) << "part " << k;
    }
    EXPECT_EQ(parts[3] > 0.0, guard);
    EXPECT_LE(parts[0] + parts[1] + parts[2] + parts[3], wall);
  }
  smooth->SetNumberOfIterations(-1);
  int errors = 0;
  vtkNew<vtkCallbackCommand> onError;
  onError->SetClientData(&errors);
  onError->SetCallback(
    [](vtkObject*, unsigned long, void* clientData, void*) { ++*static_cast<int*>(clientData); });
  smooth->AddObserver(vtkCommand::ErrorEvent, onError);
  smooth->Update();
  EXPECT_EQ(errors, 1);
  for (int k = 0; k < 4; ++k)
  {
    EXPECT_EQ(smooth->GetPartTimes()[k], 0.0);
  }
}

TEST(Smoothing, ReportsProgress)
{
  vtkNew<vtkMultiMaterialSmooth> smooth;
  smooth->SetInputData(SmallRandomSurface());
  std::vector<double> progress;
  vtkNew<vtkCallbackCommand> onProgress;
  onProgress->SetClientData(&progress);
  onProgress->SetCallback([](vtkObject*, unsigned long, void* clientData, void* callData)
    { static_cast<std::vector<double>*>(clientData)->push_back(*static_cast<double*>(callData)); });
  smooth->AddObserver(vtkCommand::ProgressEvent, onProgress);
  smooth->Update();
  ASSERT_GE(progress.size(), 10u);
  EXPECT_TRUE(std::is_sorted(progress.begin(), progress.end()));
  EXPECT_EQ(progress.back(), 1.0);
}

// ---- Fidelity to analytic surfaces -----------------------------------------------------

// Mean over the nodes between exactly two materials of |distance to the true surface of
// that pair|; `truth` returns a negative value for places it does not score.
double MeanDistance(vtkPolyData* mesh,
  const std::function<double(long long, long long, const std::array<double, 3>&)>& truth)
{
  vtkDataArray* labels = mesh->GetCellData()->GetArray("BoundaryLabels");
  const vtkIdType n = mesh->GetNumberOfPoints();
  std::vector<std::array<long long, 2>> pairOf(n, { -1, -1 });
  std::vector<bool> junction(n, false);
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    mesh->GetCellPoints(c, ids);
    const std::array<long long, 2> pair{ static_cast<long long>(labels->GetComponent(c, 0)),
      static_cast<long long>(labels->GetComponent(c, 1)) };
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      const vtkIdType p = ids->GetId(k);
      junction[p] = junction[p] || (pairOf[p][0] >= 0 && pairOf[p] != pair);
      pairOf[p] = pair;
    }
  }
  double sum = 0;
  int scored = 0;
  for (vtkIdType p = 0; p < n; ++p)
  {
    const double distance =
      junction[p] ? -1.0 : truth(pairOf[p][0], pairOf[p][1], PointOf(mesh, p));
    if (distance >= 0)
    {
      sum += distance;
      ++scored;
    }
  }
  return sum / scored;
}

void ExpectFaithfulSmoothing(vtkImageData* image,
  const std::function<double(long long, long long, const std::array<double, 3>&)>& truth)
{
  auto surface = Extract(image);
  auto smoothed = Smooth(surface);
  const auto report = mmtest::CheckInvariants(smoothed, 0);
  EXPECT_TRUE(report.ok()) << mmtest::Describe(report);
  const double before = MeanDistance(surface, truth), after = MeanDistance(smoothed, truth);
  EXPECT_LE(after, 0.5 * before) << "mean distance to the true surface " << before << " -> "
                                 << after;
  const auto volumesBefore = VolumesOf(mmtest::CheckInvariants(surface, 0));
  const auto volumesAfter = VolumesOf(report);
  for (const auto& [label, volume] : volumesBefore)
  {
    EXPECT_NEAR(volumesAfter.at(label), volume, 0.01 * volume) << "material " << label;
  }
  // Laplacian passes shrink every material; the low-pass filter does not.
  auto laplacian =
    Smooth(surface, [](vtkMultiMaterialSmooth* s) { s->SetSmoothingMethodToLaplacian(); });
  const auto volumesLaplacian = VolumesOf(mmtest::CheckInvariants(laplacian, 0));
  double sincChange = 0, laplacianChange = 0;
  for (const auto& [label, volume] : volumesBefore)
  {
    sincChange += std::fabs(volumesAfter.at(label) - volume) / volume;
    laplacianChange += std::fabs(volumesLaplacian.at(label) - volume) / volume;
  }
  EXPECT_LT(sincChange, laplacianChange);
  std::cout << "mean distance " << before << " -> " << after << "; volume change summed over "
            << volumesBefore.size() << " materials: windowed sinc " << 100 * sincChange
            << "%, Laplacian " << 100 * laplacianChange << "%\n";
}

TEST(SmoothingFidelity, NestedSpheres)
{
  const int dims[3] = { 44, 44, 44 };
  const double centre[3] = { 21.3, 21.6, 21.45 };
  const double inner = 8.6, outer = 16.3;
  std::vector<long long> labels;
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i)
      {
        const double r = std::sqrt((i - centre[0]) * (i - centre[0]) +
          (j - centre[1]) * (j - centre[1]) + (k - centre[2]) * (k - centre[2]));
        labels.push_back(r < inner ? 1 : r < outer ? 2 : 0);
      }
  auto image = mmtest::MakeImage<vtkTypeUInt8Array>(dims, labels);
  ExpectFaithfulSmoothing(image,
    [&](long long a, long long, const std::array<double, 3>& x)
    {
      const double r = std::sqrt((x[0] - centre[0]) * (x[0] - centre[0]) +
        (x[1] - centre[1]) * (x[1] - centre[1]) + (x[2] - centre[2]) * (x[2] - centre[2]));
      return std::fabs(r - (a == 1 ? inner : outer));
    });
}

TEST(SmoothingFidelity, ThreeMaterialYJunction)
{
  // Three half-spaces bounded by half-planes at angles that are not grid-aligned, meeting
  // in a junction line (edge nodes) off the grid, filling the whole image (the border
  // patches against the background are exact planes and not scored).
  const int dims[3] = { 36, 36, 20 };
  const double axis[2] = { 17.7, 18.2 };
  const double cuts[3] = { 0.35, 0.35 + 2.0944, 0.35 + 4.1888 };
  std::vector<long long> labels;
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i)
      {
        double angle = std::atan2(j - axis[1], i - axis[0]) - cuts[0];
        angle = angle < 0 ? angle + 2 * M_PI : angle;
        labels.push_back(std::min(1 + static_cast<int>(angle / 2.0944), 3));
      }
  auto image = mmtest::MakeImage<vtkTypeUInt8Array>(dims, labels);
  ExpectFaithfulSmoothing(image,
    [&](long long a, long long b, const std::array<double, 3>& x)
    {
      if (b == 0)
      {
        return -1.0;
      }
      const int cut = (a == 1 && b == 2) ? 1 : (a == 2 && b == 3) ? 2 : 0;
      return std::fabs(
        -std::sin(cuts[cut]) * (x[0] - axis[0]) + std::cos(cuts[cut]) * (x[1] - axis[1]));
    });
}
}
