// vtkMultiMaterialDecimate and its core (Decimation.h): the output contract of
// Documentation/Conventions.md after decimation, what decimation must keep (material pairs, each
// material's components and Euler characteristic, corner nodes, distance to the input),
// thread independence, the atlases, the phantoms' baselines and bad input.
#include "BaselineCompare.h"
#include "Decimation.h"
#include "DecimationChecks.h"
#include "MeshChecks.h"
#include "NodeClassification.h"
#include "TestImages.h"
#include "TriangleContact.h"
#include "vtkMultiMaterialDecimate.h"
#include "vtkMultiMaterialMarchingCubes.h"
#include "vtkMultiMaterialSmooth.h"

#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkNIFTIImageReader.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>
#include <vtkSmartPointer.h>
#include <vtkTypeInt32Array.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <random>
#include <set>
#include <string>
#include <tuple>

namespace
{
// Labels 1..count in random overlapping balls (later balls win) in a background of 0,
// with a share of voxels set to random labels so that small components and every kind of
// junction turn up.
vtkSmartPointer<vtkImageData> BallVolume(
  int size, int count, double noise, unsigned seed, int depth = -1)
{
  depth = depth < 0 ? size : depth;
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(size, size, depth);
  auto labels = vtkSmartPointer<vtkTypeInt32Array>::New();
  labels->SetName("labels");
  labels->SetNumberOfValues(static_cast<vtkIdType>(size) * size * depth);
  labels->FillValue(0);
  for (int ball = 0; ball < 3 * count; ++ball)
  {
    const double centre[3] = { size * unit(random), size * unit(random), size * unit(random) };
    const double radius = size * (0.12 + 0.2 * unit(random));
    const int label = 1 + ball % count;
    for (int z = 0; z < depth; ++z)
      for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x)
        {
          const double d[3] = { x - centre[0], y - centre[1], z - centre[2] };
          if (d[0] * d[0] + d[1] * d[1] + d[2] * d[2] < radius * radius)
          {
            labels->SetValue((static_cast<vtkIdType>(z) * size + y) * size + x, label);
          }
        }
  }
  for (vtkIdType i = 0; i < labels->GetNumberOfValues(); ++i)
  {
    if (unit(random) < noise)
    {
      labels->SetValue(i, static_cast<int>(unit(random) * (count + 1)) % (count + 1));
    }
  }
  image->GetPointData()->SetScalars(labels);
  return image;
}

vtkSmartPointer<vtkPolyData> Extract(vtkImageData* image)
{
  vtkNew<vtkMultiMaterialMarchingCubes> m3c;
  m3c->SetInputData(image);
  m3c->Update();
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->DeepCopy(m3c->GetOutput());
  return mesh;
}

struct Run
{
  int method = vtkMultiMaterialDecimate::EDGE_COLLAPSE;
  double target = 0.9;
  double maximumError = VTK_DOUBLE_MAX;
  bool preventIntersections = true;
};

vtkSmartPointer<vtkPolyData> Decimate(
  vtkPolyData* input, const Run& run, double* achieved = nullptr)
{
  vtkNew<vtkMultiMaterialDecimate> decimate;
  decimate->SetInputData(input);
  decimate->SetDecimationMethod(run.method);
  decimate->SetTargetReduction(run.target);
  decimate->SetMaximumError(run.maximumError);
  decimate->SetPreventIntersections(run.preventIntersections);
  decimate->Update();
  if (achieved)
  {
    *achieved = decimate->GetAchievedReduction();
  }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->DeepCopy(decimate->GetOutput());
  return mesh;
}

using Reference = mmtest::DecimationReference;

// Everything decimation promises, for an input and its decimated output (the absence of
// intersections only when `intersections` asks for it).
void ExpectKept(
  const Reference& reference, vtkPolyData* output, double achieved, bool intersections = true)
{
  EXPECT_EQ(mmtest::DecimationProblems(reference, output, intersections), "");
  EXPECT_NEAR(achieved,
    1.0 - double(output->GetNumberOfCells()) / double(reference.Mesh->GetNumberOfCells()), 1e-12);
}

const char* MethodName(int method)
{
  return method == vtkMultiMaterialDecimate::VERTEX_REMOVAL ? "VertexRemoval" : "EdgeCollapse";
}

class RandomVolume : public ::testing::TestWithParam<std::tuple<int, double>>
{
};

TEST_P(RandomVolume, KeepsTheContractAndTheTopology)
{
  const auto [method, target] = GetParam();
  for (unsigned seed = 1; seed <= 3; ++seed)
  {
    for (const double noise : { 0.0, 0.01 })
    {
      SCOPED_TRACE("seed " + std::to_string(seed) + " noise " + std::to_string(noise));
      const auto input = Extract(BallVolume(28, 5, noise, seed));
      double achieved = 0;
      const auto output = Decimate(input, { method, target }, &achieved);
      ExpectKept(Reference(input), output, achieved);
      EXPECT_LE(achieved, target + 0.002);
      if (noise == 0.0)
      {
        // Smooth shapes: the constraints leave room for the whole target up to 90%.
        EXPECT_GE(achieved, std::min(target, 0.9) - 0.01);
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Decimate, RandomVolume,
  ::testing::Combine(::testing::Values(vtkMultiMaterialDecimate::VERTEX_REMOVAL,
                       vtkMultiMaterialDecimate::EDGE_COLLAPSE),
    ::testing::Values(0.5, 0.9, 0.95)),
  [](const ::testing::TestParamInfo<std::tuple<int, double>>& info)
  {
    return std::string(MethodName(std::get<0>(info.param))) + "_" +
      std::to_string(static_cast<int>(std::lround(100 * std::get<1>(info.param))));
  });

TEST(Decimate, MaximumErrorBoundsTheDistanceToTheInput)
{
  const auto input = Extract(BallVolume(28, 5, 0.0, 7));
  for (const int method :
    { vtkMultiMaterialDecimate::VERTEX_REMOVAL, vtkMultiMaterialDecimate::EDGE_COLLAPSE })
  {
    SCOPED_TRACE(MethodName(method));
    for (const double bound : { 0.1, 0.4 })
    {
      double achieved = 0;
      const auto output = Decimate(input, { method, 0.99, bound }, &achieved);
      ExpectKept(Reference(input), output, achieved);
      EXPECT_LE(mmtest::SampledHausdorff(input, output), bound);
      EXPECT_GT(achieved, 0.3) << "bound " << bound; // flat parts still go
      EXPECT_LT(achieved, 0.98) << "bound " << bound;
    }
  }
}

// The smallest enclosed volume among the regions (the outside excluded).
double SmallestRegion(vtkPolyData* mesh)
{
  double smallest = INFINITY;
  for (const double volume : mmtest::RegionVolumes(mesh))
  {
    smallest = volume > 0 ? std::min(smallest, volume) : smallest;
  }
  return smallest;
}

TEST(Decimate, NoRegionCollapses)
{
  // A noisy Voronoi volume (the volume-mesh export tests' random volume 6) with one-voxel
  // regions and background cavities, as extracted and as smoothed.
  const int dims[3] = { 13, 8, 9 };
  const mmtest::Geometry geometry{ { 0.8, 1.3, 2.1 }, { -4.5, 3.25, 10.0 },
    { 1, 0, 0, 0, -1, 0, 0, 0, 1 } };
  const auto image =
    mmtest::MakeImage<vtkTypeInt32Array>(dims, mmtest::RandomLabels(dims, 2, 0.08, 6), geometry);
  vtkNew<vtkMultiMaterialSmooth> smooth;
  smooth->SetInputData(Extract(image));
  smooth->Update();
  for (vtkPolyData* input : { vtkPolyData::SafeDownCast(smooth->GetInput()), smooth->GetOutput() })
  {
    const double smallest = SmallestRegion(input);
    for (const int method :
      { vtkMultiMaterialDecimate::VERTEX_REMOVAL, vtkMultiMaterialDecimate::EDGE_COLLAPSE })
    {
      SCOPED_TRACE(MethodName(method));
      for (const double target : { 0.9, 0.95 })
      {
        double achieved = 0;
        const auto output = Decimate(input, { method, target }, &achieved);
        ExpectKept(Reference(input), output, achieved);
        // Each region keeps a tenth of its volume, so the smallest keeps at least that.
        EXPECT_GE(SmallestRegion(output), 0.1 * smallest) << "target " << target;
      }
    }
  }
}

// A smoothed noisy Voronoi volume, found by a search over random volumes, on which a 95%
// edge collapse without the round-conflict check (MeetsEarlierStep) leaves crossing pairs.
vtkSmartPointer<vtkPolyData> CrossingProneSurface()
{
  const int dims[3] = { 24, 25, 26 };
  const auto image =
    mmtest::MakeImage<vtkTypeInt32Array>(dims, mmtest::RandomLabels(dims, 3, 0.08, 207), {});
  vtkNew<vtkMultiMaterialSmooth> smooth;
  smooth->SetInputData(Extract(image));
  smooth->Update();
  return smooth->GetOutput();
}

TEST(Decimate, StepsOfOneRoundDoNotCross)
{
  // Steps of a round are checked against the mesh before the round, so two of them may
  // pass while their new triangles cross each other (their points differ).
  const auto input = CrossingProneSurface();
  double achieved = 0;
  const auto output = Decimate(input, { vtkMultiMaterialDecimate::EDGE_COLLAPSE, 0.95 }, &achieved);
  ExpectKept(Reference(input), output, achieved);
  EXPECT_GT(achieved, 0.8); // the constraints stop it short of 95% here
}

TEST(Decimate, WithoutTheIntersectionGuardEveryOtherRuleHolds)
{
  // The same surface with PreventIntersections off: every other promise holds, and
  // crossings appear, so the switch does turn the guard off.
  const auto input = CrossingProneSurface();
  ::Run run{ vtkMultiMaterialDecimate::EDGE_COLLAPSE, 0.95 };
  run.preventIntersections = false;
  double achieved = 0;
  const auto output = Decimate(input, run, &achieved);
  ExpectKept(Reference(input), output, achieved, false);
  EXPECT_FALSE(mmtest::FindIntersectingTriangles(output, 1).empty());
}

TEST(Decimate, SameOutputForOneAndTwoThreads)
{
  const auto input = Extract(BallVolume(32, 6, 0.005, 11));
  for (const int method :
    { vtkMultiMaterialDecimate::VERTEX_REMOVAL, vtkMultiMaterialDecimate::EDGE_COLLAPSE })
  {
    vtkSMPTools::Initialize(1);
    const auto one = Decimate(input, { method, 0.9 });
    vtkSMPTools::Initialize(2);
    const auto two = Decimate(input, { method, 0.9 });
    vtkSMPTools::Initialize(0);
    EXPECT_EQ(mmtest::CompareMeshes(two, one, 0.0, { "BoundaryLabels" }, { "NodeType" }), "")
      << MethodName(method);
  }
}

TEST(Decimate, ZeroTargetKeepsTheMeshAndBoundsAreClamped)
{
  const auto input = Extract(BallVolume(20, 4, 0.0, 3));
  double achieved = 1;
  const auto same = Decimate(input, { vtkMultiMaterialDecimate::EDGE_COLLAPSE, 0.0 }, &achieved);
  EXPECT_EQ(achieved, 0.0);
  EXPECT_EQ(mmtest::CompareMeshes(same, input, 0.0, { "BoundaryLabels" }, { "NodeType" }), "");

  vtkNew<vtkMultiMaterialDecimate> decimate;
  decimate->SetTargetReduction(1.5);
  EXPECT_EQ(decimate->GetTargetReduction(), 1.0);
  decimate->SetTargetReduction(-0.5);
  EXPECT_EQ(decimate->GetTargetReduction(), 0.0);
  decimate->SetMaximumError(-1);
  EXPECT_EQ(decimate->GetMaximumError(), 0.0);
  decimate->SetDecimationMethod(7);
  EXPECT_EQ(decimate->GetDecimationMethod(), vtkMultiMaterialDecimate::EDGE_COLLAPSE);
  decimate->SetDecimationMethodToVertexRemoval();
  EXPECT_EQ(decimate->GetDecimationMethod(), vtkMultiMaterialDecimate::VERTEX_REMOVAL);
  EXPECT_EQ(vtkNew<vtkMultiMaterialDecimate>()->GetDecimationMethod(),
    vtkMultiMaterialDecimate::EDGE_COLLAPSE);
  EXPECT_EQ(vtkNew<vtkMultiMaterialDecimate>()->GetTargetReduction(), 0.9);
  EXPECT_EQ(vtkNew<vtkMultiMaterialDecimate>()->GetMaximumError(), VTK_DOUBLE_MAX);

  // A zero error bound allows no step that moves the surface.
  const auto bounded =
    Decimate(input, { vtkMultiMaterialDecimate::EDGE_COLLAPSE, 0.9, 0.0 }, &achieved);
  ExpectKept(Reference(input), bounded, achieved);
  EXPECT_LT(mmtest::SampledHausdorff(input, bounded), 1e-9);
}

TEST(Decimate, VertexRemovalKeepsPointsInPlace)
{
  const auto input = Extract(BallVolume(24, 4, 0.0, 5));
  const auto output = Decimate(input, { vtkMultiMaterialDecimate::VERTEX_REMOVAL, 0.9 });
  std::set<std::array<double, 3>> original;
  for (vtkIdType p = 0; p < input->GetNumberOfPoints(); ++p)
  {
    std::array<double, 3> x;
    input->GetPoint(p, x.data());
    original.insert(x);
  }
  for (vtkIdType p = 0; p < output->GetNumberOfPoints(); ++p)
  {
    std::array<double, 3> x;
    output->GetPoint(p, x.data());
    ASSERT_TRUE(original.count(x)) << "point " << p;
  }
}

TEST(Decimate, PlanesPassThroughUnchanged)
{
  const auto input = Extract(BallVolume(30, 4, 0.0, 2, 1));
  ASSERT_GT(input->GetNumberOfLines(), 0);
  double achieved = 1;
  const auto output = Decimate(input, {}, &achieved);
  EXPECT_EQ(achieved, 0.0);
  EXPECT_EQ(mmtest::CompareMeshes(output, input, 0.0, { "BoundaryLabels" }, { "NodeType" }), "");
}

TEST(Decimate, ReportsProgressAndHonoursAbort)
{
  const auto input = Extract(BallVolume(24, 4, 0.0, 9));
  vtkNew<vtkMultiMaterialDecimate> decimate;
  decimate->SetInputData(input);
  std::vector<double> progress;
  vtkNew<vtkCallbackCommand> observer;
  observer->SetClientData(&progress);
  observer->SetCallback(
    [](vtkObject* caller, unsigned long, void* data, void*)
    {
      static_cast<std::vector<double>*>(data)->push_back(
        static_cast<vtkAlgorithm*>(caller)->GetProgress());
    });
  decimate->AddObserver(vtkCommand::ProgressEvent, observer);
  decimate->Update();
  ASSERT_GE(progress.size(), 3u);
  EXPECT_TRUE(std::is_sorted(progress.begin(), progress.end()));
  EXPECT_EQ(progress.back(), 1.0);

  vtkNew<vtkCallbackCommand> aborter;
  aborter->SetCallback([](vtkObject* caller, unsigned long, void*, void*)
    { static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1); });
  decimate->AddObserver(vtkCommand::ProgressEvent, aborter);
  decimate->Modified();
  decimate->Update();
  EXPECT_EQ(decimate->GetOutput()->GetNumberOfCells(), 0);
}

// The part times of a run add up to no more than the run took; every part of a run with
// rounds takes some time.
TEST(Decimate, ReportsItsRoundsAndPartTimes)
{
  vtkNew<vtkMultiMaterialDecimate> decimate;
  decimate->SetInputData(Extract(BallVolume(24, 4, 0.0, 9)));
  const auto start = std::chrono::steady_clock::now();
  decimate->Update();
  const double wall =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_GT(decimate->GetNumberOfRounds(), 2);
  double sum = 0;
  for (int k = 0; k < 7; ++k)
  {
    EXPECT_GT(decimate->GetPartTimes()[k], 0.0) << "part " << k;
    sum += decimate->GetPartTimes()[k];
  }
  EXPECT_LE(sum, wall);
  // A smaller target takes fewer rounds.
  const int rounds = decimate->GetNumberOfRounds();
  decimate->SetTargetReduction(0.5);
  decimate->Update();
  EXPECT_GT(decimate->GetNumberOfRounds(), 0);
  EXPECT_LT(decimate->GetNumberOfRounds(), rounds);
  decimate->SetTargetReduction(0.0); // nothing to do: no rounds
  decimate->Update();
  EXPECT_EQ(decimate->GetNumberOfRounds(), 0);
}

TEST(Decimate, BadInputGivesAnErrorAndEmptyOutput)
{
  vtkNew<mmtest::SilentOutputWindow> window;
  vtkOutputWindow::SetInstance(window);
  const auto good = Extract(BallVolume(16, 3, 0.0, 4));
  auto expectRefused = [&](vtkPolyData* input, const std::string& what)
  {
    const int errors = window->Errors;
    vtkNew<vtkMultiMaterialDecimate> decimate;
    decimate->SetInputData(input);
    decimate->Update();
    EXPECT_GT(window->Errors, errors) << what;
    EXPECT_EQ(decimate->GetOutput()->GetNumberOfPoints(), 0) << what;
    EXPECT_EQ(decimate->GetOutput()->GetNumberOfCells(), 0) << what;
  };

  vtkNew<vtkPolyData> noLabels;
  noLabels->DeepCopy(good);
  noLabels->GetCellData()->RemoveArray("BoundaryLabels");
  expectRefused(noLabels, "no BoundaryLabels");

  vtkNew<vtkPolyData> oneComponent;
  oneComponent->DeepCopy(good);
  vtkNew<vtkTypeInt32Array> single;
  single->SetName("BoundaryLabels");
  single->SetNumberOfValues(good->GetNumberOfCells());
  single->FillValue(1);
  oneComponent->GetCellData()->AddArray(single);
  expectRefused(oneComponent, "one-component BoundaryLabels");

  vtkNew<vtkPolyData> quads;
  quads->DeepCopy(good);
  vtkNew<vtkCellArray> quadCells;
  const vtkIdType quad[4] = { 0, 1, 2, 3 };
  quadCells->InsertNextCell(4, quad);
  quads->SetPolys(quadCells);
  quads->GetCellData()->GetArray("BoundaryLabels")->SetNumberOfTuples(1);
  expectRefused(quads, "a quad");

  vtkNew<vtkPolyData> mixed;
  mixed->DeepCopy(good);
  vtkNew<vtkCellArray> vertices;
  const vtkIdType vertex = 0;
  vertices->InsertNextCell(1, &vertex);
  mixed->SetVerts(vertices);
  expectRefused(mixed, "a vertex cell");

  vtkNew<vtkPolyData> notANumber;
  notANumber->DeepCopy(good);
  notANumber->GetPoints()->SetPoint(3, std::nan(""), 0, 0);
  expectRefused(notANumber, "NaN point");

  // An empty input (the output of a failed filter) is valid and stays empty, silently.
  vtkNew<vtkPolyData> empty;
  const int errors = window->Errors;
  const auto none = Decimate(empty, {});
  EXPECT_EQ(window->Errors, errors);
  EXPECT_EQ(none->GetNumberOfCells(), 0);
  vtkOutputWindow::SetInstance(nullptr);
}

// The predicate behind "no new intersections".
TEST(DecimationCore, TrianglesTouchExceptAtSharedPoints)
{
  const double base[3][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } };
  const int baseIds[3] = { 0, 1, 2 };
  auto touches = [&](const double other[3][3], const int ids[3])
  { return m3c::TrianglesTouch(base, baseIds, other, ids, 1e-9); };
  const int fresh[3] = { 10, 11, 12 };
  const double crossing[3][3] = { { 0.2, 0.2, -1 }, { 0.2, 0.2, 1 }, { 2, 2, 0 } };
  EXPECT_TRUE(touches(crossing, fresh));
  const double above[3][3] = { { 0, 0, 0.1 }, { 1, 0, 0.1 }, { 0, 1, 0.1 } };
  EXPECT_FALSE(touches(above, fresh));
  const double coplanarOverlap[3][3] = { { 0.2, 0.2, 0 }, { 2, 0.2, 0 }, { 0.2, 2, 0 } };
  EXPECT_TRUE(touches(coplanarOverlap, fresh));
  const double touchingVertex[3][3] = { { 0.3, 0.3, 0 }, { 1, 1, 1 }, { 1, 1, -1 } };
  EXPECT_TRUE(touches(touchingVertex, fresh));
  // Sharing edge 1-2: flat neighbour on the other side is fine, folded onto it is not.
  const int edgeIds[3] = { 1, 2, 13 };
  const double flat[3][3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 1, 1, 0 } };
  EXPECT_FALSE(touches(flat, edgeIds));
  const double bent[3][3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 1, 1, 0.5 } };
  EXPECT_FALSE(touches(bent, edgeIds));
  const double folded[3][3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0.1, 0.1, 0 } };
  EXPECT_TRUE(touches(folded, edgeIds));
  // Sharing vertex 0: apart is fine, an edge through the other triangle is not.
  const int vertexIds[3] = { 0, 14, 15 };
  const double apart[3][3] = { { 0, 0, 0 }, { -1, 0, 0.5 }, { 0, -1, 0.5 } };
  EXPECT_FALSE(touches(apart, vertexIds));
  const double through[3][3] = { { 0, 0, 0 }, { 0.3, 0.3, 1 }, { 0.3, 0.3, -1 } };
  EXPECT_TRUE(touches(through, vertexIds));
  const double inPlaneInside[3][3] = { { 0, 0, 0 }, { 0.5, 0.2, 0 }, { 0.3, 0.3, 1 } };
  EXPECT_TRUE(touches(inPlaneInside, vertexIds));
  const double inPlaneOutside[3][3] = { { 0, 0, 0 }, { -0.5, -0.2, 0 }, { 0.3, 0.3, 1 } };
  EXPECT_FALSE(touches(inPlaneOutside, vertexIds));
  // The same triangle, and a degenerate one.
  EXPECT_TRUE(touches(base, baseIds));
  const double line[3][3] = { { 5, 5, 5 }, { 6, 6, 6 }, { 7, 7, 7 } };
  EXPECT_TRUE(touches(line, fresh));
}

TEST(DecimationCore, CoreRejectsBadArrays)
{
  const double points[9] = { 0, 0, 0, 1, 0, 0, 0, 1, 0 };
  const long long triangle[3] = { 0, 1, 5 };
  const long long materials[2] = { 1, 0 };
  EXPECT_THROW(m3c::DecimateSurface(points, 3, triangle, 1, materials, {}), std::invalid_argument);
  const double infinite[9] = { 0, 0, 0, 1, 0, 0, 0, INFINITY, 0 };
  const long long good[3] = { 0, 1, 2 };
  EXPECT_THROW(m3c::DecimateSurface(infinite, 3, good, 1, materials, {}), std::invalid_argument);
}

// Pieces lock their seams: a locked point stays where it is and stays in the output, so an
// edge between two locked points stays too, while the rest of the surface decimates.
TEST(DecimationCore, LockedPointsStayInPlace)
{
  const mmtest::CoreArrays arrays = mmtest::CoreArraysOf(Extract(BallVolume(20, 4, 0.0, 6)));
  const std::size_t numberOfPoints = arrays.Points.size() / 3;
  double low = INFINITY, high = -INFINITY;
  for (std::size_t p = 0; p < numberOfPoints; ++p)
  {
    low = std::min(low, arrays.Points[3 * p]);
    high = std::max(high, arrays.Points[3 * p]);
  }
  // A slab across the middle, as a seam band is.
  const double middle = 0.5 * (low + high), halfWidth = 0.05 * (high - low);
  m3c::DecimationSettings settings;
  settings.LockedPoints.resize(numberOfPoints);
  std::size_t locked = 0;
  for (std::size_t p = 0; p < numberOfPoints; ++p)
  {
    settings.LockedPoints[p] = std::fabs(arrays.Points[3 * p] - middle) <= halfWidth;
    locked += settings.LockedPoints[p];
  }
  ASSERT_GT(locked, 50u);
  for (const auto method :
    { m3c::DecimationMethod::EdgeCollapse, m3c::DecimationMethod::VertexRemoval })
  {
    settings.Method = method;
    const auto result = m3c::DecimateSurface(arrays.Points.data(), numberOfPoints,
      arrays.Triangles.data(), arrays.Triangles.size() / 3, arrays.Labels.data(), settings);
    EXPECT_LT(result.Triangles.size(), arrays.Triangles.size() / 3);
    std::size_t kept = 0;
    for (std::size_t i = 0; i < result.KeptPoints.size(); ++i)
    {
      const long long input = result.KeptPoints[i];
      if (settings.LockedPoints[input])
      {
        ++kept;
        for (int k = 0; k < 3; ++k)
        {
          EXPECT_EQ(result.Points[3 * i + k], arrays.Points[3 * input + k]) << "point " << input;
        }
      }
    }
    EXPECT_EQ(kept, locked);
  }
  settings.LockedPoints.pop_back();
  EXPECT_THROW(m3c::DecimateSurface(arrays.Points.data(), numberOfPoints, arrays.Triangles.data(),
                 arrays.Triangles.size() / 3, arrays.Labels.data(), settings),
    std::invalid_argument);
}

// New triangles keep their corners inside the bounds: every output triangle with a corner
// outside is an input triangle, unchanged.
TEST(DecimationCore, NewTrianglesStayInsideTheBounds)
{
  const mmtest::CoreArrays arrays = mmtest::CoreArraysOf(Extract(BallVolume(20, 4, 0.0, 6)));
  const std::size_t numberOfPoints = arrays.Points.size() / 3;
  m3c::DecimationSettings settings;
  settings.Bounds = { -INFINITY, 9.7, 3.2, INFINITY, -INFINITY, INFINITY };
  const auto result = m3c::DecimateSurface(arrays.Points.data(), numberOfPoints,
    arrays.Triangles.data(), arrays.Triangles.size() / 3, arrays.Labels.data(), settings);
  std::size_t inside = 0, outside = 0;
  for (std::size_t t = 0; t < result.KeptTriangles.size(); ++t)
  {
    bool out = false;
    for (int k = 0; k < 3; ++k)
    {
      const double* p = &result.Points[3 * result.Triangles[3 * t + k]];
      out = out || !(p[0] < 9.7 && p[1] > 3.2);
    }
    if (!out)
    {
      ++inside;
      continue;
    }
    ++outside;
    const long long input = result.KeptTriangles[t];
    for (int k = 0; k < 3; ++k)
    {
      const long long output = result.Triangles[3 * t + k];
      ASSERT_EQ(result.KeptPoints[output], arrays.Triangles[3 * input + k]) << "triangle " << input;
      for (int c = 0; c < 3; ++c)
      {
        EXPECT_EQ(result.Points[3 * output + c], arrays.Points[3 * result.KeptPoints[output] + c]);
      }
    }
  }
  // Most of the surface lies outside and stays; inside, decimation went on.
  EXPECT_GT(outside, arrays.Triangles.size() / 3 / 2);
  EXPECT_GT(inside, 0u);
  EXPECT_GT(result.KeptTriangles.size(), outside);
  EXPECT_LT(result.KeptTriangles.size(), arrays.Triangles.size() / 3 - 1000);
}

// A surface from the core's arrays, points renumbered to those the triangles use, with
// BoundaryLabels and NodeType as the filters write them.
vtkSmartPointer<vtkPolyData> SurfaceOf(const std::vector<double>& points,
  const std::vector<long long>& triangles, const std::vector<long long>& labels)
{
  std::map<long long, vtkIdType> renumbered;
  for (const long long p : triangles)
  {
    renumbered.emplace(p, 0);
  }
  vtkNew<vtkPoints> kept;
  kept->SetDataTypeToDouble();
  for (auto& [input, output] : renumbered)
  {
    output = kept->InsertNextPoint(&points[3 * input]);
  }
  vtkNew<vtkCellArray> cells;
  vtkNew<vtkTypeInt32Array> boundaryLabels;
  boundaryLabels->SetName("BoundaryLabels");
  boundaryLabels->SetNumberOfComponents(2);
  std::vector<long long> connectivity, pairs;
  for (std::size_t t = 0; t < triangles.size() / 3; ++t)
  {
    const vtkIdType ids[3] = { renumbered[triangles[3 * t]], renumbered[triangles[3 * t + 1]],
      renumbered[triangles[3 * t + 2]] };
    cells->InsertNextCell(3, ids);
    connectivity.insert(connectivity.end(), ids, ids + 3);
    boundaryLabels->InsertNextTuple2(labels[2 * t], labels[2 * t + 1]);
    pairs.push_back(std::min(labels[2 * t], labels[2 * t + 1]));
    pairs.push_back(std::max(labels[2 * t], labels[2 * t + 1]));
  }
  vtkNew<vtkUnsignedCharArray> types;
  types->SetName("NodeType");
  types->SetNumberOfValues(kept->GetNumberOfPoints());
  m3c::ClassifyNodes<long long>(static_cast<std::size_t>(kept->GetNumberOfPoints()),
    connectivity.data(), 3, triangles.size() / 3, pairs.data(), types->GetPointer(0));
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  surface->SetPoints(kept);
  surface->SetPolys(cells);
  surface->GetCellData()->AddArray(boundaryLabels);
  surface->GetPointData()->AddArray(types);
  return surface;
}

// The plan for pieces (Documentation/Pieces.md): each piece decimates its own triangles
// with the points it shares with the other locked and its new triangles kept inside its
// half, shrunk by more than the other piece's triangles reach into it; the two results
// then form one surface that keeps the contract, and a second run over it releases the
// seam.
TEST(DecimationCore, TwoPiecesWithLockedSeamsFormOneSurface)
{
  vtkNew<vtkMultiMaterialSmooth> smooth;
  smooth->SetInputData(Extract(BallVolume(28, 5, 0.0, 7)));
  smooth->Update();
  vtkPolyData* input = smooth->GetOutput();
  const mmtest::CoreArrays arrays = mmtest::CoreArraysOf(input);
  const std::size_t numberOfPoints = arrays.Points.size() / 3;
  const std::size_t numberOfTriangles = arrays.Triangles.size() / 3;
  // Two pieces split at x = cut by triangle centroid, as the extractor's blocks split by
  // cube; smoothing moved points across the cut.
  const double cut = 13.3;
  std::vector<long long> triangles[2], labels[2];
  std::vector<int> pieceOf(numberOfPoints, -1);
  std::vector<bool> seam(numberOfPoints, false);
  double reach = 0; // how far a piece's points lie beyond its side of the cut
  for (std::size_t t = 0; t < numberOfTriangles; ++t)
  {
    const long long* ids = &arrays.Triangles[3 * t];
    const double centroid =
      (arrays.Points[3 * ids[0]] + arrays.Points[3 * ids[1]] + arrays.Points[3 * ids[2]]) / 3;
    const int piece = centroid < cut ? 0 : 1;
    triangles[piece].insert(triangles[piece].end(), ids, ids + 3);
    labels[piece].insert(labels[piece].end(), &arrays.Labels[2 * t], &arrays.Labels[2 * t + 2]);
    for (int k = 0; k < 3; ++k)
    {
      const double x = arrays.Points[3 * ids[k]];
      reach = std::max(reach, piece == 0 ? x - cut : cut - x);
      seam[ids[k]] = seam[ids[k]] || (pieceOf[ids[k]] >= 0 && pieceOf[ids[k]] != piece);
      pieceOf[ids[k]] = piece;
    }
  }
  ASSERT_GT(std::count(seam.begin(), seam.end(), true), 20);
  ASSERT_GT(reach, 0.0);
  const double margin = 1.01 * reach + 1e-9;
  std::vector<double> points = arrays.Points;
  std::vector<long long> joined, joinedLabels;
  for (int piece = 0; piece < 2; ++piece)
  {
    m3c::DecimationSettings settings;
    settings.LockedPoints = seam;
    settings.Bounds[piece == 0 ? 1 : 0] = piece == 0 ? cut - margin : cut + margin;
    const auto result = m3c::DecimateSurface(arrays.Points.data(), numberOfPoints,
      triangles[piece].data(), triangles[piece].size() / 3, labels[piece].data(), settings);
    EXPECT_LT(result.Triangles.size(), triangles[piece].size() / 3);
    for (std::size_t i = 0; i < result.KeptPoints.size(); ++i)
    {
      std::copy_n(&result.Points[3 * i], 3, &points[3 * result.KeptPoints[i]]);
    }
    for (const long long p : result.Triangles)
    {
      joined.push_back(result.KeptPoints[p]);
    }
    for (const long long t : result.KeptTriangles)
    {
      joinedLabels.insert(joinedLabels.end(), &labels[piece][2 * t], &labels[piece][2 * t + 2]);
    }
  }
  const auto pieces = SurfaceOf(points, joined, joinedLabels);
  const double firstPhase = 1.0 - double(joined.size() / 3) / double(numberOfTriangles);
  {
    SCOPED_TRACE("both pieces decimated, seam locked");
    EXPECT_GT(firstPhase, 0.6);
    ExpectKept(Reference(input), pieces, firstPhase);
  }
  // The second run starts from the joined pieces and removes what is left to reach 90%.
  const mmtest::CoreArrays again = mmtest::CoreArraysOf(pieces);
  m3c::DecimationSettings release;
  release.TargetReduction = 1.0 - 0.1 * double(numberOfTriangles) / double(joined.size() / 3);
  const auto released = m3c::DecimateSurface(again.Points.data(), again.Points.size() / 3,
    again.Triangles.data(), again.Triangles.size() / 3, again.Labels.data(), release);
  std::vector<long long> releasedTriangles, releasedLabels;
  for (const long long p : released.Triangles)
  {
    releasedTriangles.push_back(released.KeptPoints[p]);
  }
  for (const long long t : released.KeptTriangles)
  {
    releasedLabels.insert(releasedLabels.end(), &again.Labels[2 * t], &again.Labels[2 * t + 2]);
  }
  std::vector<double> releasedPoints = again.Points;
  for (std::size_t i = 0; i < released.KeptPoints.size(); ++i)
  {
    std::copy_n(&released.Points[3 * i], 3, &releasedPoints[3 * released.KeptPoints[i]]);
  }
  const double overall = 1.0 - double(released.Triangles.size() / 3) / double(numberOfTriangles);
  SCOPED_TRACE("seam released");
  EXPECT_NEAR(overall, 0.9, 0.02);
  ExpectKept(
    Reference(input), SurfaceOf(releasedPoints, releasedTriangles, releasedLabels), overall);
}

TEST(DecimationCore, EarOfAnOpenSurfaceGoesOnlyWithoutABound)
{
  // An open square of two triangles: removing corner 1 or 3 deletes its triangle and makes
  // no new one (the step once ran the intersection search over an infinite box, and with
  // a bound took the old estimate, 0, for a surface that moved 0.7 away).
  const double points[12] = { 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0 };
  const long long triangles[6] = { 0, 1, 2, 0, 2, 3 };
  const long long materials[4] = { 1, 0, 1, 0 };
  for (const auto method :
    { m3c::DecimationMethod::VertexRemoval, m3c::DecimationMethod::EdgeCollapse })
  {
    m3c::DecimationSettings settings;
    settings.Method = method;
    settings.TargetReduction = 0.5;
    EXPECT_EQ(
      m3c::DecimateSurface(points, 4, triangles, 2, materials, settings).Triangles.size(), 3u);
    settings.MaximumError = 0.1;
    EXPECT_EQ(
      m3c::DecimateSurface(points, 4, triangles, 2, materials, settings).Triangles.size(), 6u);
  }
}

// Materials are numbered by rank: labels far apart, negative or near the ends of their
// type, in the same order, give the same output, and so does a reversed order.
TEST(DecimationCore, OnlyTheOrderOfTheLabelsMatters)
{
  const mmtest::CoreArrays arrays = mmtest::CoreArraysOf(Extract(BallVolume(16, 4, 0.2, 6)));
  auto decimate = [&](const std::vector<long long>& labels)
  {
    const auto result = m3c::DecimateSurface(arrays.Points.data(), arrays.Points.size() / 3,
      arrays.Triangles.data(), arrays.Triangles.size() / 3, labels.data(), {});
    return std::make_pair(result.Points, result.Triangles);
  };
  const auto plain = decimate(arrays.Labels);
  ASSERT_LT(plain.second.size(), arrays.Triangles.size() / 2);
  std::vector<long long> spread = arrays.Labels, reversed = arrays.Labels;
  for (long long& label : spread)
  {
    label = label * 1000000000000LL - 4000000000000000000LL;
  }
  for (long long& label : reversed)
  {
    label = -label;
  }
  EXPECT_EQ(decimate(spread), plain);
  EXPECT_EQ(decimate(reversed), plain);
}

TEST(DecimationCore, MovedPointsOfASinglePrecisionRunAreFloats)
{
  // The checks must see the points the filter writes. GCC 12's vectorizer once dropped
  // the rounding of two of a merged point's three coordinates, so that float output
  // differed from what had been checked.
  const auto mesh = Extract(BallVolume(20, 4, 0.0, 3));
  ASSERT_EQ(mesh->GetPoints()->GetDataType(), VTK_FLOAT);
  const mmtest::CoreArrays arrays = mmtest::CoreArraysOf(mesh);
  const std::vector<double>& points = arrays.Points;
  const std::vector<long long>& triangles = arrays.Triangles;
  m3c::DecimationSettings settings;
  settings.SinglePrecision = true;
  const auto result = m3c::DecimateSurface(points.data(), points.size() / 3, triangles.data(),
    triangles.size() / 3, arrays.Labels.data(), settings);
  ASSERT_LT(result.Triangles.size(), triangles.size() / 5);
  std::size_t moved = 0;
  for (std::size_t i = 0; i < result.Points.size(); ++i)
  {
    const double x = result.Points[i];
    EXPECT_EQ(x, static_cast<double>(static_cast<float>(x))) << "coordinate " << i;
    moved += x != points[3 * result.KeptPoints[i / 3] + i % 3];
  }
  EXPECT_GT(moved, 0u);
}

// ---- Regression baselines of the phantoms (Data/make_phantoms.py) ------------------------

class DecimationBaseline : public ::testing::TestWithParam<std::tuple<std::string, int>>
{
};

TEST_P(DecimationBaseline, MatchesBaseline)
{
  const auto [phantom, method] = GetParam();
  const std::string imagePath = std::string(MULTIMATERIAL_DATA_DIR) + "/" + phantom + ".vti";
  ASSERT_TRUE(std::filesystem::exists(imagePath)) << imagePath;
  vtkNew<vtkXMLImageDataReader> reader;
  reader->SetFileName(imagePath.c_str());
  reader->Update();
  const auto input = Extract(reader->GetOutput());
  double achieved = 0;
  const auto output = Decimate(input, { method, 0.8 }, &achieved);
  const std::string path = std::string(MULTIMATERIAL_DATA_DIR) + "/Baseline/" + phantom +
    "_decimated_" + (method == vtkMultiMaterialDecimate::VERTEX_REMOVAL ? "vr" : "ec") + ".vtp";
  if (mmtest::UpdatingBaselines())
  {
    ExpectKept(Reference(input), output, achieved); // never store a broken mesh
    ASSERT_FALSE(HasFailure());
    ASSERT_TRUE(mmtest::WriteBaseline(output, path)) << path;
    GTEST_SKIP() << "wrote " << path;
  }
  const auto baseline = mmtest::ReadBaseline(path);
  ASSERT_GT(baseline->GetNumberOfCells(), 0) << "missing baseline " << path;
#if defined(__SANITIZE_ADDRESS__)
  // The sanitizer build (RelWithDebInfo) makes other edge-collapse choices than the Release
  // build the baselines come from (four_junction: 575 points against 577; valgrind finds
  // no uninitialised reads): near-tied costs decided by last-bit differences. There the
  // output is held to the contract only, until the costs break ties exactly.
  if (method == vtkMultiMaterialDecimate::EDGE_COLLAPSE)
  {
    ExpectKept(Reference(input), output, achieved);
    return;
  }
#endif
  EXPECT_EQ(
    mmtest::CompareMeshes(output, baseline, 1e-6, { "BoundaryLabels" }, { "NodeType" }), "");
}

INSTANTIATE_TEST_SUITE_P(Phantoms, DecimationBaseline,
  ::testing::Combine(::testing::Values("four_junction", "nested_spheres", "thin_sheet"),
    ::testing::Values(
      vtkMultiMaterialDecimate::VERTEX_REMOVAL, vtkMultiMaterialDecimate::EDGE_COLLAPSE)),
  [](const ::testing::TestParamInfo<std::tuple<std::string, int>>& info)
  { return std::get<0>(info.param) + "_" + MethodName(std::get<1>(info.param)); });

// ---- The atlases ---------------------------------------------------------------------

// Under AddressSanitizer (5-10x slower) one atlas case stands for all of them.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool Sanitized = true;
#else
constexpr bool Sanitized = false;
#endif

// An atlas's surface with its reference figures, computed once per test program.
struct AtlasReference : Reference
{
  explicit AtlasReference(vtkPolyData* input)
    : Reference(input)
    , Materials(mmtest::CheckInvariants(input, 0, { false }).materials)
  {
  }
  std::vector<m3c::MaterialMeasure> Materials;
};

const AtlasReference* Atlas(const std::string& name)
{
  static std::map<std::string, std::unique_ptr<AtlasReference>> cache;
  if (!cache.count(name))
  {
    const std::string path = std::string(MULTIMATERIAL_ATLAS_DIR) + "/" + name;
    if (!std::filesystem::exists(path))
    {
      return nullptr;
    }
    vtkNew<vtkNIFTIImageReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    cache[name] = std::make_unique<AtlasReference>(Extract(reader->GetOutput()));
  }
  return cache[name].get();
}

class AtlasDecimation : public ::testing::TestWithParam<std::tuple<std::string, double>>
{
};

TEST_P(AtlasDecimation, KeepsEveryInvariant)
{
  const auto [name, target] = GetParam();
  if (Sanitized && !(name == "aal.nii.gz" && target == 0.5))
  {
    GTEST_SKIP() << "sanitizer build: AAL at 50% stands for the atlas cases";
  }
  const AtlasReference* atlas = Atlas(name);
  ASSERT_TRUE(atlas) << name << " is missing: install Debian's mricron-data";
  vtkPolyData* input = atlas->Mesh;
  double achieved = 0;
  const auto output =
    Decimate(input, { vtkMultiMaterialDecimate::EDGE_COLLAPSE, target }, &achieved);
  ExpectKept(*atlas, output, achieved);
  EXPECT_NEAR(achieved, target, 0.005);
  // Close to the input everywhere, and each material's volume kept. The extractor's
  // stair steps are the input here. Measured on 2026-12-13 (after merged points were
  // rounded to floats in all three coordinates): AAL 0.86, 1.54 and 2.76 voxels at 50, 90
  // and 95%, Harvard-Oxford's thin cortical parcels 0.61, 2.59 and 2.95. A sampled
  // maximum moves by half a voxel when the steps change slightly (before the rounding
  // fix: HO 2.08 and 3.77 at 90 and 95%). MaximumError bounds it when it matters
  // (Decimate.MaximumErrorBoundsTheDistanceToTheInput).
  EXPECT_LT(mmtest::SampledHausdorff(input, output, 50000), target < 0.92 ? 3.0 : 4.0);
  const auto& before = atlas->Materials;
  const auto after = mmtest::CheckInvariants(output, 0, { false }).materials;
  ASSERT_EQ(before.size(), after.size());
  std::vector<double> changes;
  for (std::size_t m = 0; m < before.size(); ++m)
  {
    changes.push_back(std::fabs(after[m].volume - before[m].volume) / before[m].volume);
  }
  std::nth_element(changes.begin(), changes.begin() + changes.size() / 2, changes.end());
  EXPECT_LT(changes[changes.size() / 2], 0.01);
}

INSTANTIATE_TEST_SUITE_P(MricronData, AtlasDecimation,
  ::testing::Combine(::testing::Values("aal.nii.gz", "HarvardOxford-cort-maxprob-thr0-1mm.nii.gz"),
    ::testing::Values(0.5, 0.9, 0.95)),
  [](const ::testing::TestParamInfo<std::tuple<std::string, double>>& info)
  {
    return std::string(std::get<0>(info.param).substr(0, 3) == "aal" ? "AAL" : "HarvardOxford") +
      "_" + std::to_string(static_cast<int>(std::lround(100 * std::get<1>(info.param))));
  });

TEST(AtlasDecimation, VertexRemovalOnAAL)
{
  if (Sanitized)
  {
    GTEST_SKIP() << "sanitizer build: AAL at 50% stands for the atlas cases";
  }
  const AtlasReference* atlas = Atlas("aal.nii.gz");
  ASSERT_TRUE(atlas);
  double achieved = 0;
  const auto output =
    Decimate(atlas->Mesh, { vtkMultiMaterialDecimate::VERTEX_REMOVAL, 0.9 }, &achieved);
  ExpectKept(*atlas, output, achieved);
  EXPECT_NEAR(achieved, 0.9, 0.005);
}
}
