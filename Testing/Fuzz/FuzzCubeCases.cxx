// libFuzzer harness of the algorithm core (no pipeline): bytes -> one cube, one square, a
// small volume or a small plane of material indices. Checks the case properties that
// TestCubeCases checks exhaustively (here also on raw, uncompressed ranks) and, for the
// sweep, the mesh invariants of Documentation/Conventions.md and the node classes of
// Documentation/Method.md. A violation prints what failed and aborts, so that libFuzzer
// keeps the input.
#include "ByteStream.h"
#include "CaseChecks.h"
#include "CubeCases.h"
#include "MeshChecks.h"
#include "NodeClassification.h"
#include "SurfaceExtraction.h"

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace
{
std::string RanksText(const std::uint8_t* r, int n)
{
  std::string s;
  for (int i = 0; i < n; ++i)
  {
    s += std::to_string(int(r[i])) + (i + 1 < n ? "," : "");
  }
  return s;
}

[[noreturn]] void Fail(const std::string& what, const std::string& where)
{
  std::fprintf(stderr, "FuzzCubeCases: %s (%s)\n", what.c_str(), where.c_str());
  std::fflush(stderr);
  std::abort();
}

// Ranks -> 0 .. k-1 keeping their order: the form the sweep passes to the case tables.
template <int N>
void CompressRanks(const std::uint8_t raw[N], std::uint8_t out[N], std::vector<int>& sorted)
{
  sorted.assign(raw, raw + N);
  std::sort(sorted.begin(), sorted.end());
  sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
  for (int i = 0; i < N; ++i)
  {
    out[i] = static_cast<std::uint8_t>(
      std::lower_bound(sorted.begin(), sorted.end(), raw[i]) - sorted.begin());
  }
}

void CheckSquare(mmtest::ByteStream& in)
{
  std::uint8_t raw[4], r[4];
  for (auto& v : raw)
  {
    v = in.Next() % 8;
  }
  std::vector<int> sorted;
  CompressRanks<4>(raw, r, sorted);
  const std::string name = "square " + RanksText(raw, 4);
  const m3c::SquareCase square = m3c::ComputeSquareCase(r);
  if (square.NumberOfSegments < 0 || square.NumberOfSegments > 4)
  {
    Fail("bad segment count", name);
  }
  std::map<int, int> uses;
  for (int s = 0; s < square.NumberOfSegments; ++s)
  {
    const auto& seg = square.Segments[s];
    if (seg.Left == seg.Right || seg.From > 4 || seg.To > 4 || seg.From == seg.To)
    {
      Fail("bad segment", name);
    }
    ++uses[seg.From];
    ++uses[seg.To];
  }
  for (int k = 0; k < 4; ++k)
  {
    if (uses[k] != (r[k] != r[(k + 1) % 4] ? 1 : 0))
    {
      Fail("mid-edge node " + std::to_string(k) + " used wrongly", name);
    }
  }
  long long total = 0;
  for (const auto& [material, twiceArea] : mmtest::TwiceRegionAreas(square, r))
  {
    if (twiceArea <= 0)
    {
      Fail("material " + std::to_string(material) + " has no positive area", name);
    }
    total += twiceArea;
  }
  if (total != 8)
  {
    Fail("areas do not sum to the square", name);
  }
  // The header promises that only the order of the ranks matters.
  const m3c::SquareCase rawSquare = m3c::ComputeSquareCase(raw);
  bool same = rawSquare.HasCentre == square.HasCentre &&
    rawSquare.NumberOfSegments == square.NumberOfSegments;
  for (int s = 0; same && s < square.NumberOfSegments; ++s)
  {
    const auto &a = square.Segments[s], &b = rawSquare.Segments[s];
    same =
      a.From == b.From && a.To == b.To && sorted[a.Left] == b.Left && sorted[a.Right] == b.Right;
  }
  if (!same)
  {
    Fail("raw ranks give another square case than their order", name);
  }
}

void CheckCube(mmtest::ByteStream& in)
{
  std::uint8_t raw[8], r[8];
  for (auto& v : raw)
  {
    v = in.Next() % 8;
  }
  std::vector<int> sorted;
  CompressRanks<8>(raw, r, sorted);
  const std::string name = "cube " + RanksText(raw, 8);
  const m3c::CubeCase cube = m3c::ComputeCubeCase(r);
  int faceCentres;
  const std::string problem = mmtest::CubeCaseProblem(r, cube, faceCentres);
  if (!problem.empty())
  {
    Fail(problem, name);
  }

  // Only the order of the ranks matters (CubeCases.h): raw ranks give the same case.
  const m3c::CubeCase rawCube = m3c::ComputeCubeCase(raw);
  bool same =
    rawCube.NodeMask == cube.NodeMask && rawCube.Triangles.size() == cube.Triangles.size();
  for (std::size_t i = 0; same && i < cube.Triangles.size(); ++i)
  {
    const auto &a = cube.Triangles[i], &b = rawCube.Triangles[i];
    same =
      std::equal(a.Node, a.Node + 3, b.Node) && sorted[a.From] == b.From && sorted[a.To] == b.To;
  }
  if (!same)
  {
    Fail("raw ranks give another cube case than their order", name);
  }
}

// A grid of material indices with its settings, from the bytes.
struct Grid
{
  int Dims[3] = { 1, 1, 1 };
  int Materials = 1;
  bool Padded = false;
  int Pad = 0; // the padding material
  std::vector<std::uint8_t> Values;
  std::vector<std::uint32_t> Order;

  std::uint8_t& At(int i, int j, int k)
  {
    return this->Values[i + this->Dims[0] * (j + this->Dims[1] * static_cast<std::size_t>(k))];
  }
  bool OnBorder(int i, int j, int k, int axes) const
  {
    const int idx[3] = { i, j, k };
    for (int a = 0; a < axes; ++a)
    {
      if (idx[a] == 0 || idx[a] == this->Dims[a] - 1)
      {
        return true;
      }
    }
    return false;
  }
};

Grid MakeGrid(mmtest::ByteStream& in, int axes)
{
  Grid g;
  g.Materials = 1 + in.Next() % 8;
  const std::uint8_t flags = in.Next();
  g.Padded = (flags & 3) != 0; // mostly padded, so that everything must close
  g.Pad = (flags >> 2) % g.Materials;
  int inner[3] = { 1, 1, 1 };
  for (int a = 0; a < axes; ++a)
  {
    inner[a] = 2 + in.Next() % 5; // 2..6 points
    g.Dims[a] = inner[a] + (g.Padded ? 2 : 0);
  }
  g.Values.assign(static_cast<std::size_t>(g.Dims[0]) * g.Dims[1] * g.Dims[2], g.Pad);
  const int off = g.Padded ? 1 : 0;
  const int mode = in.Next() % 3;
  for (int k = 0; k < inner[2]; ++k)
  {
    for (int j = 0; j < inner[1]; ++j)
    {
      for (int i = 0; i < inner[0]; ++i)
      {
        const std::uint8_t byte = in.Next();
        // Mode 1 and 2 favour few materials and blobs: more junction-rich patterns.
        const int value = mode == 0 ? byte % g.Materials
          : mode == 1               ? (byte < 128 ? 0 : byte % g.Materials)
                                    : ((i + j + k + byte / 64) % g.Materials);
        g.At(i + (axes > 0 ? off : 0), j + (axes > 1 ? off : 0), k + (axes > 2 ? off : 0)) =
          static_cast<std::uint8_t>(value);
      }
    }
  }
  // Random output order: a permutation of the material indices.
  g.Order.resize(g.Materials);
  for (int m = 0; m < g.Materials; ++m)
  {
    g.Order[m] = m;
  }
  for (int m = g.Materials - 1; m > 0; --m)
  {
    std::swap(g.Order[m], g.Order[in.Next() % (m + 1)]);
  }
  return g;
}

std::string GridText(const Grid& g)
{
  std::string s = "dims " + std::to_string(g.Dims[0]) + "x" + std::to_string(g.Dims[1]) + "x" +
    std::to_string(g.Dims[2]) + " materials " + std::to_string(g.Materials) +
    (g.Padded ? " padded with " + std::to_string(g.Pad) : " unpadded");
  return s;
}

void CheckVolume(mmtest::ByteStream& in)
{
  Grid g = MakeGrid(in, 3);
  const std::string name = GridText(g);
  m3c::ExtractionSettings settings;
  settings.OutputOrder = g.Order;
  m3c::VolumeSurface<std::uint8_t> surface(g.Values.data(), g.Dims, settings);
  if (!surface.Count())
  {
    Fail("Count() failed without an abort request", name);
  }
  const std::size_t nPoints = surface.GetNumberOfPoints();
  const std::size_t nTriangles = surface.GetNumberOfTriangles();
  std::vector<double> points(3 * nPoints);
  std::vector<long long> triangles(3 * nTriangles);
  std::vector<std::uint8_t> pairs(2 * nTriangles), nodeTypes(nPoints);
  if (!surface.Write(points.data(), triangles.data(), pairs.data(), nodeTypes.data()))
  {
    Fail("Write() failed without an abort request", name);
  }
  // The node classes the sweep takes from its cube cases are those of their definition.
  std::vector<std::uint8_t> classified(nPoints);
  m3c::ClassifyNodes(nPoints, triangles.data(), 3, nTriangles, pairs.data(), classified.data());
  const auto differs = std::mismatch(nodeTypes.begin(), nodeTypes.end(), classified.begin());
  if (differs.first != nodeTypes.end())
  {
    Fail("point " + std::to_string(differs.first - nodeTypes.begin()) + " has node type " +
        std::to_string(*differs.first) + ", by definition " + std::to_string(*differs.second),
      name);
  }

  // Points: on the half-voxel lattice inside the grid, pairwise distinct.
  std::vector<std::array<long long, 3>> doubled(nPoints);
  std::set<std::array<long long, 3>> distinct;
  for (std::size_t p = 0; p < nPoints; ++p)
  {
    for (int c = 0; c < 3; ++c)
    {
      const double x = 2 * points[3 * p + c];
      doubled[p][c] = static_cast<long long>(x);
      if (x != static_cast<double>(doubled[p][c]) || x < 0 || x > 2 * (g.Dims[c] - 1))
      {
        Fail("point " + std::to_string(p) + " off the half-voxel lattice", name);
      }
    }
    if (!distinct.insert(doubled[p]).second)
    {
      Fail("coincident points", name);
    }
  }

  std::vector<char> used(nPoints, 0);
  std::set<std::array<long long, 3>> seen;
  std::map<int, std::map<std::pair<long long, long long>, int>> directed;
  std::map<int, long long> sixVolume;
  for (std::size_t t = 0; t < nTriangles; ++t)
  {
    const long long* ids = &triangles[3 * t];
    const std::string where = name + " triangle " + std::to_string(t);
    for (int k = 0; k < 3; ++k)
    {
      if (ids[k] < 0 || static_cast<std::size_t>(ids[k]) >= nPoints)
      {
        Fail("point id out of range", where);
      }
      used[ids[k]] = 1;
    }
    if (ids[0] == ids[1] || ids[1] == ids[2] || ids[0] == ids[2])
    {
      Fail("degenerate triangle (repeated point)", where);
    }
    const auto &a = doubled[ids[0]], &b = doubled[ids[1]], &c = doubled[ids[2]];
    const long long u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    const long long v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
    const long long n[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
      u[0] * v[1] - u[1] * v[0] };
    if (n[0] == 0 && n[1] == 0 && n[2] == 0)
    {
      Fail("degenerate triangle (zero area)", where);
    }
    std::array<long long, 3> key = { ids[0], ids[1], ids[2] };
    std::sort(key.begin(), key.end());
    if (!seen.insert(key).second)
    {
      Fail("duplicate triangle", where);
    }
    const int m0 = pairs[2 * t], m1 = pairs[2 * t + 1];
    if (m0 == m1 || m0 >= g.Materials || m1 >= g.Materials)
    {
      Fail("bad material pair " + std::to_string(m0) + "," + std::to_string(m1), where);
    }
    if (g.Order[m0] >= g.Order[m1])
    {
      Fail("component 0 is not first in OutputOrder", where);
    }
    const long long det = a[0] * n[0] + a[1] * n[1] + a[2] * n[2];
    sixVolume[m0] += det;
    sixVolume[m1] -= det;
    for (int k = 0; k < 3; ++k)
    {
      const long long p = ids[k], q = ids[(k + 1) % 3];
      ++directed[m0][{ p, q }];
      ++directed[m1][{ q, p }];
    }
  }
  for (std::size_t p = 0; p < nPoints; ++p)
  {
    if (!used[p])
    {
      Fail("unused point " + std::to_string(p), name);
    }
  }

  // Which materials must close: all of them in a padded grid (the padding material's
  // outer side is the grid border, so only its directed edges, not its volume, count),
  // else those that do not touch the grid border.
  std::vector<char> present(g.Materials, 0), touchesBorder(g.Materials, 0);
  for (int k = 0; k < g.Dims[2]; ++k)
  {
    for (int j = 0; j < g.Dims[1]; ++j)
    {
      for (int i = 0; i < g.Dims[0]; ++i)
      {
        const int m = g.At(i, j, k);
        present[m] = 1;
        touchesBorder[m] |= g.OnBorder(i, j, k, 3);
      }
    }
  }
  int presentCount = 0;
  for (int m = 0; m < g.Materials; ++m)
  {
    presentCount += present[m];
  }
  for (int m = 0; m < g.Materials; ++m)
  {
    const bool mustClose = g.Padded || !touchesBorder[m];
    if (!present[m])
    {
      if (directed.count(m))
      {
        Fail("absent material " + std::to_string(m) + " has triangles", name);
      }
      continue;
    }
    if (!mustClose)
    {
      continue;
    }
    for (const auto& [edge, count] : directed[m])
    {
      const auto reverse = directed[m].find({ edge.second, edge.first });
      if (reverse == directed[m].end() || reverse->second != count)
      {
        Fail("material " + std::to_string(m) + " not closed at points " +
            std::to_string(edge.first) + "-" + std::to_string(edge.second),
          name);
      }
    }
    if (!touchesBorder[m] && presentCount > 1 && sixVolume[m] <= 0)
    {
      Fail("material " + std::to_string(m) + " encloses no positive volume", name);
    }
  }

  // No two triangles meet except along shared edges and points (the tests' grid search).
  if (nTriangles > 1)
  {
    vtkNew<vtkPoints> pts;
    pts->SetDataTypeToDouble();
    pts->SetNumberOfPoints(static_cast<vtkIdType>(nPoints));
    for (std::size_t p = 0; p < nPoints; ++p)
    {
      pts->SetPoint(static_cast<vtkIdType>(p), &points[3 * p]);
    }
    vtkNew<vtkCellArray> cells;
    for (std::size_t t = 0; t < nTriangles; ++t)
    {
      const vtkIdType ids[3] = { triangles[3 * t], triangles[3 * t + 1], triangles[3 * t + 2] };
      cells->InsertNextCell(3, ids);
    }
    vtkNew<vtkPolyData> mesh;
    mesh->SetPoints(pts);
    mesh->SetPolys(cells);
    const auto crossing = mmtest::FindIntersectingTriangles(mesh, 1);
    if (!crossing.empty())
    {
      Fail("triangles " + std::to_string(crossing[0].first) + " and " +
          std::to_string(crossing[0].second) + " intersect",
        name);
    }
  }
}

void CheckPlane(mmtest::ByteStream& in)
{
  Grid g = MakeGrid(in, 2);
  const std::string name = "plane " + GridText(g);
  m3c::ExtractionSettings settings;
  settings.OutputOrder = g.Order;
  const int dims[2] = { g.Dims[0], g.Dims[1] };
  const m3c::PlaneContours<std::uint8_t> out =
    m3c::ExtractPlaneContours(g.Values.data(), dims, settings);
  const std::size_t nPoints = out.Points.size() / 3;
  const std::size_t nSegments = out.Segments.size() / 2;
  if (out.Points.size() % 3 || out.Segments.size() % 2 ||
    out.BoundaryMaterials.size() != 2 * nSegments)
  {
    Fail("inconsistent array sizes", name);
  }
  std::vector<std::array<long long, 2>> doubled(nPoints);
  std::set<std::array<long long, 2>> distinct;
  for (std::size_t p = 0; p < nPoints; ++p)
  {
    for (int c = 0; c < 2; ++c)
    {
      const double x = 2 * out.Points[3 * p + c];
      doubled[p][c] = static_cast<long long>(x);
      if (x != static_cast<double>(doubled[p][c]) || x < 0 || x > 2 * (g.Dims[c] - 1))
      {
        Fail("point off the half-pixel lattice", name);
      }
    }
    if (out.Points[3 * p + 2] != 0 || !distinct.insert(doubled[p]).second)
    {
      Fail("point off the plane or coincident", name);
    }
  }
  // Per material: out-degree == in-degree at every point (closed, consistently oriented).
  std::map<int, std::map<long long, int>> balance;
  std::map<int, long long> twiceArea;
  std::set<std::pair<long long, long long>> seen;
  for (std::size_t s = 0; s < nSegments; ++s)
  {
    const long long a = out.Segments[2 * s], b = out.Segments[2 * s + 1];
    const std::string where = name + " segment " + std::to_string(s);
    if (a < 0 || b < 0 || static_cast<std::size_t>(a) >= nPoints ||
      static_cast<std::size_t>(b) >= nPoints || a == b)
    {
      Fail("bad segment points", where);
    }
    if (!seen.insert({ std::min(a, b), std::max(a, b) }).second)
    {
      Fail("duplicate segment", where);
    }
    const int m0 = out.BoundaryMaterials[2 * s], m1 = out.BoundaryMaterials[2 * s + 1];
    if (m0 == m1 || m0 >= g.Materials || m1 >= g.Materials || g.Order[m0] >= g.Order[m1])
    {
      Fail("bad material pair", where);
    }
    // (b - a) x n points from m0 into m1: m0 lies on the left, so a -> b runs
    // counter-clockwise around m0.
    --balance[m0][a];
    ++balance[m0][b];
    ++balance[m1][a];
    --balance[m1][b];
    const long long cross = doubled[a][0] * doubled[b][1] - doubled[a][1] * doubled[b][0];
    twiceArea[m0] += cross;
    twiceArea[m1] -= cross;
  }
  std::vector<char> present(g.Materials, 0), touchesBorder(g.Materials, 0);
  for (int j = 0; j < g.Dims[1]; ++j)
  {
    for (int i = 0; i < g.Dims[0]; ++i)
    {
      const int m = g.At(i, j, 0);
      present[m] = 1;
      touchesBorder[m] |= g.OnBorder(i, j, 0, 2);
    }
  }
  int presentCount = 0;
  for (int m = 0; m < g.Materials; ++m)
  {
    presentCount += present[m];
  }
  for (int m = 0; m < g.Materials; ++m)
  {
    if (!present[m] && balance.count(m))
    {
      Fail("absent material " + std::to_string(m) + " has segments", name);
    }
    if (!present[m] || !(g.Padded || !touchesBorder[m]))
    {
      continue;
    }
    for (const auto& [point, net] : balance[m])
    {
      if (net != 0)
      {
        Fail(
          "material " + std::to_string(m) + " not closed at point " + std::to_string(point), name);
      }
    }
    if (!touchesBorder[m] && presentCount > 1 && twiceArea[m] <= 0)
    {
      Fail("material " + std::to_string(m) + " encloses no positive area", name);
    }
  }
}
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  mmtest::ByteStream in{ data, size };
  switch (in.Next() % 4)
  {
    case 0:
      CheckCube(in);
      break;
    case 1:
      CheckSquare(in);
      break;
    case 2:
      CheckVolume(in);
      break;
    default:
      CheckPlane(in);
      break;
  }
  return 0;
}
