// Volume mesh export (Filters/Core/VolumeMeshExport, vtkMultiMaterialVolumeMeshWriter):
// the piecewise-linear complex of phantoms, random volumes and the JHU atlas, with its
// seeds checked by an independent point-in-material test, and meshed by Debian's TetGen
// (`tetgen`, when installed): no intersecting facets, every material a region, and each
// region's tetrahedra filling the material's enclosed surface volume.
#include "MeshChecks.h"
#include "TestImages.h"
#include "VolumeMeshExport.h"
#include "vtkMultiMaterialDecimate.h"
#include "vtkMultiMaterialMarchingCubes.h"
#include "vtkMultiMaterialSmooth.h"
#include "vtkMultiMaterialVolumeMeshWriter.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTypeInt32Array.h>
#include <vtkTypeUInt8Array.h>
#include <vtkXMLImageDataReader.h>

#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace
{
using Vec3 = std::array<double, 3>;

// ---- Surfaces --------------------------------------------------------------------------

vtkSmartPointer<vtkPolyData> Extract(vtkImageData* image)
{
  vtkNew<vtkMultiMaterialMarchingCubes> m3c;
  m3c->SetInputData(image);
  m3c->Update();
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  surface->DeepCopy(m3c->GetOutput());
  return surface;
}

vtkSmartPointer<vtkPolyData> ExtractAndSmooth(vtkImageData* image)
{
  vtkNew<vtkMultiMaterialSmooth> smooth;
  smooth->SetInputData(Extract(image));
  smooth->Update();
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  surface->DeepCopy(smooth->GetOutput());
  return surface;
}

vtkSmartPointer<vtkPolyData> ExtractSmoothAndDecimate(vtkImageData* image)
{
  vtkNew<vtkMultiMaterialDecimate> decimate;
  decimate->SetInputData(ExtractAndSmooth(image));
  decimate->SetTargetReduction(0.5);
  decimate->Update();
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  surface->DeepCopy(decimate->GetOutput());
  return surface;
}

// The surfaces exported: the extractor's, the smoothed one (default settings) and that
// one decimated by half (at 90% the decimation flattens a one-voxel background cavity of
// random volume 6 to 6e-7 of volume, which the export then refuses: issue 4's note). Each may add
// TetGen switches: -Y keeps the smoothed boundary as given, where TetGen 1.5's boundary refinement
// under -q does not end at the small angles smoothing makes along junction curves.
struct Pipeline
{
  std::string Name;
  std::function<vtkSmartPointer<vtkPolyData>(vtkImageData*)> Surface;
  std::string TetGenSwitches;
};

const std::vector<Pipeline>& Pipelines()
{
  static const std::vector<Pipeline> pipelines = {
    { "raw", Extract, "" },
    { "smoothed", ExtractAndSmooth, "Y" },
    { "decimated", ExtractSmoothAndDecimate, "Y" },
  };
  return pipelines;
}

vtkSmartPointer<vtkImageData> ReadVti(const std::string& name)
{
  vtkNew<vtkXMLImageDataReader> reader;
  reader->SetFileName((std::string(MULTIMATERIAL_DATA_DIR) + "/" + name).c_str());
  reader->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->ShallowCopy(reader->GetOutput());
  return image;
}

const std::string JhuAtlas = "JHU-WhiteMatter-labels-2mm.nii.gz";

// Noisy Voronoi labels: many small regions, regions of one label inside another, and
// background cavities. Seeds 6 and 7: anisotropic spacing, an offset origin and a mirror
// (points off the half-integer grid); seeds 8 and 9 also rotated (double points, no
// axis-aligned triangle).
vtkSmartPointer<vtkImageData> RandomVolume(unsigned seed)
{
  const int dims[3] = { 9 + int(seed % 4) * 2, 8 + int(seed % 3) * 3, 7 + int(seed % 5) * 2 };
  mmtest::Geometry geometry;
  if (seed >= 8)
  {
    geometry = mmtest::Rotated(seed % 2 == 1);
  }
  else if (seed >= 6)
  {
    geometry = { { 0.8, 1.3, 2.1 }, { -4.5, 3.25, 10.0 }, { 1, 0, 0, 0, -1, 0, 0, 0, 1 } };
  }
  return mmtest::MakeImage<vtkTypeInt32Array>(
    dims, mmtest::RandomLabels(dims, 2 + int(seed % 6), 0.08 + 0.04 * (seed % 3), seed), geometry);
}

struct ImageCase
{
  std::string Name;
  std::function<vtkSmartPointer<vtkImageData>()> Image; // nullptr: data not installed
  std::string TetGenSwitches;
};

std::vector<ImageCase> ImageCases()
{
  std::vector<ImageCase> cases = {
    { "nested_spheres", [] { return ReadVti("nested_spheres.vti"); }, "-pAq" },
    { "four_junction", [] { return ReadVti("four_junction.vti"); }, "-pAq" },
    { "thin_sheet", [] { return ReadVti("thin_sheet.vti"); }, "-pAq" },
    // About 2 s for -pAq1.4 on the project's 2-core machines.
    { "jhu_2mm", [] { return mmtest::ReadAtlas(JhuAtlas); }, "-pAq1.4" },
  };
  for (unsigned seed = 1; seed <= 9; ++seed)
  {
    cases.push_back(
      { "random_" + std::to_string(seed), [seed] { return RandomVolume(seed); }, "-pAq" });
  }
  return cases;
}

// ---- The surface as arrays --------------------------------------------------------------

struct SurfaceArrays
{
  std::vector<double> Points;
  std::vector<long long> Triangles;
  std::vector<long long> Labels;
  std::size_t NumTriangles() const { return this->Labels.size() / 2; }
};

SurfaceArrays ArraysOf(vtkPolyData* surface)
{
  SurfaceArrays arrays;
  for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
  {
    double p[3];
    surface->GetPoint(i, p);
    arrays.Points.insert(arrays.Points.end(), p, p + 3);
  }
  vtkDataArray* labels = surface->GetCellData()->GetArray("BoundaryLabels");
  vtkCellArray* polys = surface->GetPolys();
  vtkIdType size = 0;
  const vtkIdType* ids = nullptr;
  vtkIdType cell = 0;
  for (polys->InitTraversal(); polys->GetNextCell(size, ids); ++cell)
  {
    arrays.Triangles.insert(arrays.Triangles.end(), ids, ids + 3);
    arrays.Labels.push_back(static_cast<long long>(labels->GetComponent(cell, 0)));
    arrays.Labels.push_back(static_cast<long long>(labels->GetComponent(cell, 1)));
  }
  return arrays;
}

m3c::PiecewiseLinearComplex Build(const SurfaceArrays& s, long long background = 0)
{
  return m3c::BuildPiecewiseLinearComplex(s.Points.data(), s.Points.size() / 3, s.Triangles.data(),
    s.NumTriangles(), s.Labels.data(), background);
}

// ---- An independent point-in-material test: ray parity ------------------------------------

// Crossings of the ray p + t d (t > 0) with the triangles bounding `label`; -1 when the
// ray passes too near an edge or a vertex to count reliably.
int Crossings(const SurfaceArrays& s, long long label, const Vec3& p, const Vec3& d)
{
  int crossings = 0;
  for (std::size_t t = 0; t < s.NumTriangles(); ++t)
  {
    if (s.Labels[2 * t] != label && s.Labels[2 * t + 1] != label)
    {
      continue;
    }
    Vec3 c[3];
    for (int k = 0; k < 3; ++k)
    {
      for (int axis = 0; axis < 3; ++axis)
      {
        c[k][axis] = s.Points[3 * s.Triangles[3 * t + k] + axis] - p[axis];
      }
    }
    // Signed volumes of the ray's direction with each edge: all of one sign = the line
    // passes through the triangle.
    double side[3];
    for (int k = 0; k < 3; ++k)
    {
      const Vec3& a = c[k];
      const Vec3& b = c[(k + 1) % 3];
      side[k] = d[0] * (a[1] * b[2] - a[2] * b[1]) + d[1] * (a[2] * b[0] - a[0] * b[2]) +
        d[2] * (a[0] * b[1] - a[1] * b[0]);
    }
    const double tolerance = 1e-9 * (std::fabs(side[0]) + std::fabs(side[1]) + std::fabs(side[2]));
    bool positive = false;
    bool negative = false;
    bool zero = false;
    for (const double value : side)
    {
      positive = positive || value > tolerance;
      negative = negative || value < -tolerance;
      zero = zero || std::fabs(value) <= tolerance;
    }
    if (positive && negative)
    {
      continue; // the line misses the triangle
    }
    if (zero)
    {
      return -1; // through an edge or a corner, or in the triangle's plane
    }
    // Where along the ray: the plane's distance.
    const Vec3 e1 = { c[1][0] - c[0][0], c[1][1] - c[0][1], c[1][2] - c[0][2] };
    const Vec3 e2 = { c[2][0] - c[0][0], c[2][1] - c[0][1], c[2][2] - c[0][2] };
    const Vec3 n = { e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
      e1[0] * e2[1] - e1[1] * e2[0] };
    const double along = (n[0] * c[0][0] + n[1] * c[0][1] + n[2] * c[0][2]) /
      (n[0] * d[0] + n[1] * d[1] + n[2] * d[2]);
    crossings += along > 0 ? 1 : 0;
  }
  return crossings;
}

// Inside when an odd number of crossings, along the first of a few skew directions whose
// count is reliable.
bool InsideMaterial(const SurfaceArrays& s, long long label, const double point[3])
{
  const Vec3 p = { point[0], point[1], point[2] };
  // Not the core's directions, so that a ray both would graze is not shared.
  const Vec3 directions[] = { { 0.2673, 0.5345, 0.8018 }, { 0.8729, -0.2182, 0.4364 },
    { -0.4082, -0.8165, 0.4082 }, { 0.1826, -0.3651, -0.9129 } };
  for (const Vec3& d : directions)
  {
    const int count = Crossings(s, label, p, d);
    if (count >= 0)
    {
      return count % 2 == 1;
    }
  }
  throw std::runtime_error("every test ray grazes an edge");
}

// ---- TetGen --------------------------------------------------------------------------------

bool HaveTetGen()
{
  return std::system("command -v tetgen > /dev/null 2>&1") == 0;
}

std::string ReadText(const std::filesystem::path& path)
{
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Runs `tetgen switches file` in the file's folder; returns its standard output.
std::string RunTetGen(const std::string& switches, const std::filesystem::path& file)
{
  const std::filesystem::path log = file.string() + ".log";
  const std::string command =
    "tetgen " + switches + " '" + file.string() + "' > '" + log.string() + "' 2>&1";
  EXPECT_EQ(std::system(command.c_str()), 0) << command << "\n" << ReadText(log);
  return ReadText(log);
}

// Lines of a TetGen output file without comments and blank lines, as numbers.
std::vector<std::vector<double>> ReadTetGenTable(const std::filesystem::path& path)
{
  std::ifstream in(path);
  std::vector<std::vector<double>> rows;
  std::string line;
  while (std::getline(in, line))
  {
    std::istringstream fields(line.substr(0, line.find('#')));
    std::vector<double> row;
    double value;
    while (fields >> value)
    {
      row.push_back(value);
    }
    if (!row.empty())
    {
      rows.push_back(row);
    }
  }
  return rows;
}

struct TetGenMesh
{
  std::size_t Tetrahedra = 0;
  std::map<long long, double> VolumeOfAttribute;
};

// The .1.node and .1.ele TetGen wrote for `file` (-pA): tetrahedra volumes by attribute.
TetGenMesh ReadTetGenMesh(const std::filesystem::path& file)
{
  const std::string stem = (file.parent_path() / file.stem()).string() + ".1";
  const auto nodes = ReadTetGenTable(stem + ".node");
  const auto elements = ReadTetGenTable(stem + ".ele");
  TetGenMesh mesh;
  if (nodes.empty() || elements.empty() || elements[0].size() < 3 || elements[0][2] != 1)
  {
    ADD_FAILURE() << "no tetrahedra with one attribute in " << stem << ".ele";
    return mesh;
  }
  const int firstNode = static_cast<int>(nodes[1][0]);
  for (std::size_t i = 1; i < elements.size(); ++i)
  {
    const std::vector<double>& tet = elements[i];
    Vec3 corner[4];
    for (int k = 0; k < 4; ++k)
    {
      const std::vector<double>& node = nodes[1 + static_cast<std::size_t>(tet[1 + k]) - firstNode];
      corner[k] = { node[1], node[2], node[3] };
    }
    Vec3 e[3];
    for (int k = 0; k < 3; ++k)
    {
      for (int axis = 0; axis < 3; ++axis)
      {
        e[k][axis] = corner[k + 1][axis] - corner[0][axis];
      }
    }
    const double volume = std::fabs(e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
                            e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
                            e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0])) /
      6.0;
    mesh.VolumeOfAttribute[static_cast<long long>(tet[5])] += volume;
    ++mesh.Tetrahedra;
  }
  return mesh;
}

// Number of intersecting facet pairs `tetgen -d` reports.
long long IntersectingPairs(const std::string& output)
{
  if (output.find("No faces are intersecting.") != std::string::npos)
  {
    return 0;
  }
  const std::size_t found = output.find("Found ");
  if (found == std::string::npos)
  {
    ADD_FAILURE() << "tetgen -d said neither: " << output.substr(0, 500);
    return -1;
  }
  return std::atoll(output.c_str() + found + 6);
}

std::filesystem::path FreshDirectory(const std::string& name)
{
  const std::filesystem::path dir =
    std::filesystem::path(::testing::TempDir()) / ("m3c-volume-" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

double SecondsOf(const std::function<void()>& work)
{
  const auto start = std::chrono::steady_clock::now();
  work();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// ---- The parameterised export test --------------------------------------------------------

struct ExportCase
{
  Pipeline Surface;
  ImageCase Image;
};

std::vector<ExportCase> ExportCases()
{
  std::vector<ExportCase> cases;
  for (const Pipeline& pipeline : Pipelines())
  {
    for (const ImageCase& image : ImageCases())
    {
      cases.push_back({ pipeline, image });
    }
  }
  return cases;
}

// Names the case in test listings (ctest shows it) instead of dumping its bytes.
void PrintTo(const ExportCase& exportCase, std::ostream* out)
{
  *out << exportCase.Surface.Name << "/" << exportCase.Image.Name;
}

class VolumeMeshExport : public ::testing::TestWithParam<ExportCase>
{
};

TEST_P(VolumeMeshExport, ComplexSeedsAndTetGen)
{
  const ExportCase& param = GetParam();
  vtkSmartPointer<vtkImageData> image = param.Image.Image();
  if (!image)
  {
    GTEST_SKIP() << "not installed: " << mmtest::AtlasDirectory << "/" << JhuAtlas;
  }
  vtkSmartPointer<vtkPolyData> surface = param.Surface.Surface(image);
  const SurfaceArrays arrays = ArraysOf(surface);
  ASSERT_GT(arrays.NumTriangles(), 0u);
  const m3c::PiecewiseLinearComplex complex = Build(arrays);

  // Every triangle once, in order, with the marker of its own pair; points kept exactly.
  ASSERT_EQ(complex.facetMarkers.size(), arrays.NumTriangles());
  for (std::size_t t = 0; t < arrays.NumTriangles(); ++t)
  {
    const m3c::InterfaceMarker* pair = complex.InterfaceOf(complex.facetMarkers[t]);
    ASSERT_NE(pair, nullptr) << "triangle " << t;
    EXPECT_EQ(pair->label0, arrays.Labels[2 * t]) << "triangle " << t;
    EXPECT_EQ(pair->label1, arrays.Labels[2 * t + 1]) << "triangle " << t;
    for (int k = 0; k < 3; ++k)
    {
      for (int axis = 0; axis < 3; ++axis)
      {
        ASSERT_EQ(complex.points[3 * complex.triangles[3 * t + k] + axis],
          arrays.Points[3 * arrays.Triangles[3 * t + k] + axis]);
      }
    }
  }

  // Seeds in their material, holes in no material, as the parity test sees it.
  std::set<long long> materials = mmtest::MaterialsOf(surface);
  materials.erase(0);
  std::set<long long> seeded;
  for (const m3c::RegionSeed& seed : complex.regions)
  {
    seeded.insert(seed.label);
    EXPECT_GT(seed.clearance, 0.0);
    EXPECT_TRUE(InsideMaterial(arrays, seed.label, seed.point))
      << "seed of material " << seed.label << " at " << seed.point[0] << " " << seed.point[1] << " "
      << seed.point[2];
  }
  EXPECT_EQ(seeded, materials);
  for (const m3c::RegionSeed& hole : complex.holes)
  {
    for (const long long material : materials)
    {
      EXPECT_FALSE(InsideMaterial(arrays, material, hole.point)) << "hole in " << material;
    }
  }

  if (!HaveTetGen())
  {
    GTEST_SKIP() << "tetgen is not installed (apt-get install tetgen)";
  }
  const std::filesystem::path dir = FreshDirectory(param.Surface.Name + "-" + param.Image.Name);
  const std::filesystem::path smesh = dir / "surface.smesh";
  {
    std::ofstream out(smesh);
    m3c::WriteTetGenSmesh(complex, out);
  }
  std::string detect;
  const double detectSeconds = SecondsOf([&] { detect = RunTetGen("-d", smesh); });
  EXPECT_EQ(IntersectingPairs(detect), 0) << detect.substr(0, 2000);
  const std::string switches = param.Image.TetGenSwitches + param.Surface.TetGenSwitches;
  const double meshSeconds = SecondsOf([&] { RunTetGen(switches + "Q", smesh); });
  const TetGenMesh mesh = ReadTetGenMesh(smesh);
  EXPECT_GT(mesh.Tetrahedra, 0u);

  // Each material one region attribute, whose tetrahedra fill its enclosed volume; no
  // tetrahedron outside the materials (an unseeded region or an uncarved cavity would
  // carry attribute 0).
  const auto measures = m3c::MeasureMaterials(arrays.Points.data(), arrays.Points.size() / 3,
    arrays.Triangles.data(), 3, arrays.NumTriangles(), arrays.Labels.data(), 0, nullptr);
  std::set<long long> attributes;
  for (const auto& entry : mesh.VolumeOfAttribute)
  {
    attributes.insert(entry.first);
  }
  EXPECT_EQ(attributes, materials);
  double worst = 0.0;
  for (const m3c::MaterialMeasure& material : measures)
  {
    const auto found = mesh.VolumeOfAttribute.find(material.label);
    const double tetVolume = found == mesh.VolumeOfAttribute.end() ? 0.0 : found->second;
    const double error = std::fabs(tetVolume - material.volume) / material.volume;
    worst = std::max(worst, error);
    EXPECT_LT(error, 0.005) << "material " << material.label << ": tetrahedra " << tetVolume
                            << ", surface " << material.volume;
  }
  std::printf("[ tetgen   ] %s/%s: %zu triangles, %zu regions, %zu holes; -d %.2f s; %s %.2f s, "
              "%zu tetrahedra, worst volume error %.2g\n",
    param.Surface.Name.c_str(), param.Image.Name.c_str(), arrays.NumTriangles(),
    complex.regions.size(), complex.holes.size(), detectSeconds, switches.c_str(), meshSeconds,
    mesh.Tetrahedra, worst);
  std::filesystem::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Surfaces, VolumeMeshExport, ::testing::ValuesIn(ExportCases()),
  [](const ::testing::TestParamInfo<ExportCase>& info)
  { return info.param.Surface.Name + "_" + info.param.Image.Name; });

// ---- Regions and holes, counted ---------------------------------------------------------------

// Labels on an n^3 grid from a function of the grid point.
vtkSmartPointer<vtkImageData> Image(int n, const std::function<long long(int, int, int)>& label)
{
  const int dims[3] = { n, n, n };
  std::vector<long long> labels;
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        labels.push_back(label(i, j, k));
      }
    }
  }
  return mmtest::MakeImage<vtkTypeUInt8Array>(dims, labels);
}

bool InBox(int i, int j, int k, int low, int high)
{
  return i >= low && i <= high && j >= low && j <= high && k >= low && k <= high;
}

TEST(VolumeMeshExportRegions, OneSeedPerRegionAndOneHolePerCavity)
{
  // Material 1: a hollow box whose background cavity holds an island of 2, and a second,
  // separate small box of 1. Material 3: a bar inside the wall of the hollow box, so a
  // region nested in 1 that touches nothing else.
  auto image = Image(20,
    [](int i, int j, int k) -> long long
    {
      if (InBox(i, j, k, 8, 9))
      {
        return 2;
      }
      if (InBox(i, j, k, 5, 12))
      {
        return 0; // the cavity
      }
      if (i == 3 && j >= 8 && j <= 9 && k >= 8 && k <= 9)
      {
        return 3; // in the wall
      }
      if (InBox(i, j, k, 2, 15))
      {
        return 1;
      }
      if (i >= 17 && i <= 18 && j >= 2 && j <= 4 && k >= 2 && k <= 4)
      {
        return 1;
      }
      return 0;
    });
  const SurfaceArrays arrays = ArraysOf(Extract(image));
  const m3c::PiecewiseLinearComplex complex = Build(arrays);
  std::map<long long, int> regions;
  for (const m3c::RegionSeed& seed : complex.regions)
  {
    ++regions[seed.label];
  }
  EXPECT_EQ(regions, (std::map<long long, int>{ { 1, 2 }, { 2, 1 }, { 3, 1 } }));
  ASSERT_EQ(complex.holes.size(), 1u);
  // The hole lies in the cavity: inside the outer box, outside the island and the wall.
  for (int axis = 0; axis < 3; ++axis)
  {
    EXPECT_GT(complex.holes[0].point[axis], 4.5);
    EXPECT_LT(complex.holes[0].point[axis], 12.5);
  }
  for (const long long material : { 1, 2, 3 })
  {
    EXPECT_FALSE(InsideMaterial(arrays, material, complex.holes[0].point));
  }
  // Pairs 1|0, 2|0, 1|3 (sorted: (1,0), (1,3), (2,0)), markers 1..3 in that order.
  ASSERT_EQ(complex.interfaces.size(), 3u);
  EXPECT_EQ(complex.interfaces[1].label0, 1);
  EXPECT_EQ(complex.interfaces[1].label1, 3);
  EXPECT_EQ(complex.interfaces[1].marker, 2);
}

TEST(VolumeMeshExportRegions, UnusedPointsAreLeftOut)
{
  SurfaceArrays arrays = ArraysOf(Extract(
    Image(6, [](int i, int j, int k) -> long long { return InBox(i, j, k, 2, 3) ? 7 : 0; })));
  const std::size_t used = arrays.Points.size() / 3;
  // An extra point in front, not used by any triangle: ids shift by one.
  arrays.Points.insert(arrays.Points.begin(), { 100.0, 100.0, 100.0 });
  for (long long& id : arrays.Triangles)
  {
    ++id;
  }
  const m3c::PiecewiseLinearComplex complex = Build(arrays);
  EXPECT_EQ(complex.points.size() / 3, used);
  EXPECT_EQ(complex.points[0], arrays.Points[3]);
}

// Unit cubes of label 1 in background 0, made by hand: M3C never makes two regions of
// one material meet along an edge, other surface sources may.
SurfaceArrays Cubes(const std::vector<Vec3>& corners)
{
  SurfaceArrays arrays;
  std::map<Vec3, long long> ids;
  auto id = [&](const Vec3& p)
  {
    const auto found = ids.find(p);
    if (found != ids.end())
    {
      return found->second;
    }
    const long long next = static_cast<long long>(ids.size());
    ids[p] = next;
    arrays.Points.insert(arrays.Points.end(), p.begin(), p.end());
    return next;
  };
  // Outward quads of the unit cube, corners as (dx, dy, dz) bits.
  const int quads[6][4][3] = { { { 0, 0, 0 }, { 0, 0, 1 }, { 0, 1, 1 }, { 0, 1, 0 } },
    { { 1, 0, 0 }, { 1, 1, 0 }, { 1, 1, 1 }, { 1, 0, 1 } },
    { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 0, 1 }, { 0, 0, 1 } },
    { { 0, 1, 0 }, { 0, 1, 1 }, { 1, 1, 1 }, { 1, 1, 0 } },
    { { 0, 0, 0 }, { 0, 1, 0 }, { 1, 1, 0 }, { 1, 0, 0 } },
    { { 0, 0, 1 }, { 1, 0, 1 }, { 1, 1, 1 }, { 0, 1, 1 } } };
  for (const Vec3& corner : corners)
  {
    for (const auto& quad : quads)
    {
      long long q[4];
      for (int k = 0; k < 4; ++k)
      {
        q[k] = id({ corner[0] + quad[k][0], corner[1] + quad[k][1], corner[2] + quad[k][2] });
      }
      arrays.Triangles.insert(arrays.Triangles.end(), { q[0], q[1], q[2], q[0], q[2], q[3] });
      arrays.Labels.insert(arrays.Labels.end(), { 1, 0, 1, 0 });
    }
  }
  return arrays;
}

TEST(VolumeMeshExportRegions, RegionsTouchingAlongAnEdgeOrAtAPointStayApart)
{
  // The second cube shares an edge with the first, the third a corner with the second.
  const SurfaceArrays arrays = Cubes({ { 0, 0, 0 }, { 1, 1, 0 }, { 2, 2, 1 } });
  const m3c::PiecewiseLinearComplex complex = Build(arrays);
  ASSERT_EQ(complex.regions.size(), 3u);
  EXPECT_TRUE(complex.holes.empty());
  std::set<std::array<int, 3>> cubesSeeded;
  for (const m3c::RegionSeed& seed : complex.regions)
  {
    cubesSeeded.insert({ static_cast<int>(std::floor(seed.point[0])),
      static_cast<int>(std::floor(seed.point[1])), static_cast<int>(std::floor(seed.point[2])) });
    EXPECT_NEAR(seed.clearance, 0.5, 1e-12); // halfway across a unit cube
  }
  EXPECT_EQ(cubesSeeded, (std::set<std::array<int, 3>>{ { 0, 0, 0 }, { 1, 1, 0 }, { 2, 2, 1 } }));

  if (!HaveTetGen())
  {
    GTEST_SKIP() << "tetgen is not installed (apt-get install tetgen)";
  }
  const std::filesystem::path dir = FreshDirectory("cubes");
  const std::filesystem::path smesh = dir / "cubes.smesh";
  {
    std::ofstream out(smesh);
    m3c::WriteTetGenSmesh(complex, out);
  }
  RunTetGen("-pAQ", smesh);
  const TetGenMesh mesh = ReadTetGenMesh(smesh);
  ASSERT_EQ(mesh.VolumeOfAttribute.size(), 1u) << "an unseeded cube would carry attribute 0";
  EXPECT_NEAR(mesh.VolumeOfAttribute.at(1), 3.0, 1e-12);
  std::filesystem::remove_all(dir);
}

// ---- Bad surfaces --------------------------------------------------------------------------

SurfaceArrays SmallBox()
{
  return ArraysOf(Extract(
    Image(6, [](int i, int j, int k) -> long long { return InBox(i, j, k, 2, 3) ? 4 : 0; })));
}

std::string BuildError(const SurfaceArrays& arrays, long long background = 0)
{
  try
  {
    Build(arrays, background);
  }
  catch (const std::invalid_argument& error)
  {
    return error.what();
  }
  return "";
}

TEST(VolumeMeshExportErrors, RefusesSurfacesThatMakeNoComplex)
{
  SurfaceArrays open = SmallBox();
  open.Triangles.resize(open.Triangles.size() - 3);
  open.Labels.resize(open.Labels.size() - 2);
  EXPECT_NE(BuildError(open).find("material 4 is not closed"), std::string::npos)
    << BuildError(open);

  SurfaceArrays twice = SmallBox();
  twice.Triangles.insert(
    twice.Triangles.end(), { twice.Triangles[2], twice.Triangles[0], twice.Triangles[1] });
  twice.Labels.insert(twice.Labels.end(), { 4, 0 });
  EXPECT_NE(BuildError(twice).find("listed twice"), std::string::npos) << BuildError(twice);

  SurfaceArrays sameLabel = SmallBox();
  sameLabel.Labels[1] = 4;
  EXPECT_NE(BuildError(sameLabel).find("both sides"), std::string::npos);

  SurfaceArrays badId = SmallBox();
  badId.Triangles[4] = static_cast<long long>(badId.Points.size());
  EXPECT_NE(BuildError(badId).find("outside"), std::string::npos);

  EXPECT_NE(BuildError(SurfaceArrays{}).find("no material"), std::string::npos);

  SurfaceArrays huge = SmallBox();
  for (std::size_t i = 0; i < huge.Labels.size(); i += 2)
  {
    huge.Labels[i] = (1LL << 53) + 1;
  }
  EXPECT_NE(BuildError(huge).find("2^53"), std::string::npos);
}

// ---- The files -----------------------------------------------------------------------------

std::vector<std::string> Lines(const std::string& text)
{
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
  {
    lines.push_back(line);
  }
  return lines;
}

TEST(VolumeMeshExportFiles, FormatsCarryTheSameFacetsAndMarkers)
{
  const SurfaceArrays arrays = ArraysOf(Extract(ReadVti("four_junction.vti")));
  const m3c::PiecewiseLinearComplex complex = Build(arrays);
  const std::size_t numPoints = complex.points.size() / 3;
  const std::size_t numFacets = complex.facetMarkers.size();

  std::ostringstream smesh;
  m3c::WriteTetGenSmesh(complex, smesh);
  std::vector<std::string> data;
  for (const std::string& line : Lines(smesh.str()))
  {
    if (!line.empty() && line[0] != '#')
    {
      data.push_back(line);
    }
  }
  ASSERT_EQ(data.size(),
    1 + numPoints + 1 + numFacets + 1 + complex.holes.size() + 1 + complex.regions.size());
  EXPECT_EQ(data[0], std::to_string(numPoints) + " 3 0 0");
  EXPECT_EQ(data[1 + numPoints], std::to_string(numFacets) + " 1");
  const std::vector<long long>& t = complex.triangles;
  EXPECT_EQ(data[2 + numPoints],
    "3 " + std::to_string(t[0] + 1) + " " + std::to_string(t[1] + 1) + " " +
      std::to_string(t[2] + 1) + " " + std::to_string(complex.facetMarkers[0]));
  const std::string& lastRegion = data.back();
  EXPECT_EQ(
    lastRegion.substr(lastRegion.rfind(' ') + 1), std::to_string(complex.regions.back().label));

  std::ostringstream medit;
  m3c::WriteMedit(complex, medit);
  const std::vector<std::string> meditLines = Lines(medit.str());
  EXPECT_EQ(meditLines.front(), "MeshVersionFormatted 2");
  EXPECT_EQ(meditLines.back(), "End");
  const auto triangles = std::find(meditLines.begin(), meditLines.end(), "Triangles");
  ASSERT_NE(triangles, meditLines.end());
  EXPECT_EQ(*(triangles + 1), std::to_string(numFacets));
  EXPECT_EQ(*(triangles + 2),
    std::to_string(t[0] + 1) + " " + std::to_string(t[1] + 1) + " " + std::to_string(t[2] + 1) +
      " " + std::to_string(complex.facetMarkers[0]));

  std::ostringstream gmsh;
  m3c::WriteGmsh(complex, gmsh);
  const std::vector<std::string> gmshLines = Lines(gmsh.str());
  const auto names = std::find(gmshLines.begin(), gmshLines.end(), "$PhysicalNames");
  ASSERT_NE(names, gmshLines.end());
  EXPECT_EQ(*(names + 1), std::to_string(complex.interfaces.size()));
  const m3c::InterfaceMarker& first = complex.interfaces.front();
  EXPECT_EQ(*(names + 2),
    "2 1 \"interface " + std::to_string(first.label0) + " " + std::to_string(first.label1) + "\"");
  const auto elements = std::find(gmshLines.begin(), gmshLines.end(), "$Elements");
  ASSERT_NE(elements, gmshLines.end());
  EXPECT_EQ(*(elements + 1), std::to_string(numFacets));
  const std::string marker = std::to_string(complex.facetMarkers[0]);
  EXPECT_EQ(*(elements + 2),
    "1 2 2 " + marker + " " + marker + " " + std::to_string(t[0] + 1) + " " +
      std::to_string(t[1] + 1) + " " + std::to_string(t[2] + 1));
}

TEST(VolumeMeshExportWriter, WritesThroughTheVtkPipeline)
{
  vtkNew<vtkMultiMaterialMarchingCubes> m3c;
  m3c->SetInputData(ReadVti("nested_spheres.vti"));
  m3c->Update();
  const SurfaceArrays arrays = ArraysOf(m3c->GetOutput());
  const m3c::PiecewiseLinearComplex complex = Build(arrays);
  std::ostringstream expected;
  m3c::WriteMedit(complex, expected);

  const std::filesystem::path dir = FreshDirectory("writer");
  const std::string path = (dir / "nested.mesh").string();
  vtkNew<vtkMultiMaterialVolumeMeshWriter> writer;
  writer->SetInputConnection(m3c->GetOutputPort());
  writer->SetFileName(path.c_str());
  writer->SetFileFormatToMedit();
  EXPECT_EQ(writer->Write(), 1);
  EXPECT_EQ(writer->GetErrorCode(), 0u);
  EXPECT_EQ(ReadText(path), expected.str());
  EXPECT_EQ(writer->GetNumberOfRegions(), static_cast<int>(complex.regions.size()));
  EXPECT_EQ(writer->GetNumberOfHoles(), static_cast<int>(complex.holes.size()));
  EXPECT_EQ(writer->GetNumberOfInterfaces(), static_cast<int>(complex.interfaces.size()));

  // An open surface (one triangle removed): an error, and no file.
  vtkNew<vtkPolyData> broken;
  broken->DeepCopy(m3c->GetOutput());
  broken->BuildLinks();
  broken->DeleteCell(broken->GetNumberOfCells() - 1);
  broken->RemoveDeletedCells();
  const std::string brokenPath = (dir / "broken.smesh").string();
  vtkNew<mmtest::SilentOutputWindow> quiet;
  vtkOutputWindow::SetInstance(quiet);
  writer->SetInputData(broken);
  writer->SetFileName(brokenPath.c_str());
  writer->SetFileFormatToTetGen();
  writer->Write();
  vtkOutputWindow::SetInstance(nullptr);
  EXPECT_NE(writer->GetErrorCode(), 0u);
  EXPECT_GE(quiet->Errors, 1);
  EXPECT_FALSE(std::filesystem::exists(brokenPath));
  std::filesystem::remove_all(dir);
}
}
