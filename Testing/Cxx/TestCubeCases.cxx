// Exhaustive checks of the M3S square cases and the M3C cube cases: every configuration
// up to relabelling by rank (75 weak orderings of 4 corners, 545,835 of 8 corners).
#include "CubeCases.h"
#include "MeshChecks.h"
#include "SquareRegions.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <sstream>

namespace
{
using m3c::CubeCase;
using m3c::CubeFaceSegment;
using m3c::SquareCase;

// Calls visit(ranks) for every weak ordering of n corners: every map onto {0, ..., k-1}.
template <int N, typename Visit>
void ForEachWeakOrdering(Visit visit)
{
  std::uint8_t ranks[N] = {};
  long long total = 1;
  for (int i = 0; i < N; ++i)
  {
    total *= N;
  }
  for (long long code = 0; code < total; ++code)
  {
    long long rest = code;
    int used = 0;
    for (int i = 0; i < N; ++i)
    {
      ranks[i] = static_cast<std::uint8_t>(rest % N);
      rest /= N;
      used |= 1 << ranks[i];
    }
    if ((used & (used + 1)) == 0) // the ranks used are 0 .. k-1
    {
      visit(ranks);
    }
  }
}

std::string Describe(const std::uint8_t* ranks, int n)
{
  std::ostringstream s;
  for (int i = 0; i < n; ++i)
  {
    s << int(ranks[i]) << (i + 1 < n ? "," : "");
  }
  return s.str();
}

TEST(SquareCases, AllWeakOrderingsFollowTheM3SRules)
{
  int configurations = 0;
  ForEachWeakOrdering<4>(
    [&](const std::uint8_t r[4])
    {
      ++configurations;
      const SquareCase square = m3c::ComputeSquareCase(r);
      const std::string name = Describe(r, 4);
      std::set<int> distinct(r, r + 4);
      int cuts = 0;
      for (int k = 0; k < 4; ++k)
      {
        cuts += r[k] != r[(k + 1) % 4];
      }
      const bool diagonal = r[0] == r[2] || r[1] == r[3];
      const bool centreExpected = distinct.size() == 4 || (distinct.size() == 3 && !diagonal);
      EXPECT_EQ(square.HasCentre, centreExpected) << name;
      if (centreExpected)
      {
        EXPECT_EQ(square.NumberOfSegments, cuts) << name;
      }
      else
      {
        EXPECT_EQ(square.NumberOfSegments, cuts / 2) << name;
      }

      // Every mid-edge node of a cut edge is used exactly once; segments separate the two
      // materials of the edges they end on.
      std::map<int, int> uses;
      for (int s = 0; s < square.NumberOfSegments; ++s)
      {
        const auto& seg = square.Segments[s];
        EXPECT_NE(seg.Left, seg.Right) << name;
        for (int node : { int(seg.From), int(seg.To) })
        {
          ++uses[node];
          if (node < m3c::SquareCentreNode)
          {
            const std::set<int> edgeMaterials{ r[node], r[(node + 1) % 4] };
            EXPECT_EQ(edgeMaterials, (std::set<int>{ seg.Left, seg.Right })) << name;
          }
        }
      }
      for (int k = 0; k < 4; ++k)
      {
        EXPECT_EQ(uses[k], r[k] != r[(k + 1) % 4] ? 1 : 0) << name << " edge " << k;
      }

      // The regions partition the square (area 4 in doubled units, so twice-area 8) and
      // each material present owns a region of positive area.
      long long total = 0;
      for (const auto& [material, twiceArea] : mmtest::TwiceRegionAreas(square, r))
      {
        EXPECT_GT(twiceArea, 0) << name << " material " << material;
        total += twiceArea;
      }
      EXPECT_EQ(total, 8) << name;

      // Priority: a material on both ends of a diagonal stays connected across the square
      // (its two corners share one region) unless the other diagonal's material also
      // qualifies and has the higher priority (smaller rank).
      if (!square.HasCentre && cuts == 4)
      {
        const int winner =
          (r[0] == r[2] && r[1] == r[3]) ? std::min(r[0], r[1]) : (r[0] == r[2] ? r[0] : r[1]);
        for (int s = 0; s < square.NumberOfSegments; ++s)
        {
          // Each segment cuts off a corner of a losing material.
          const int cornerCut = (square.Segments[s].From + 1) % 4 == square.Segments[s].To
            ? square.Segments[s].To
            : square.Segments[s].From;
          EXPECT_NE(r[cornerCut], winner) << name;
        }
      }
    });
  EXPECT_EQ(configurations, 75);
}

struct CubeCheckTotals
{
  long long Configurations = 0;
  long long Triangles = 0;
  long long WithCubeCentre = 0;
  long long WithTwoFaceCentres = 0;
};

// The checks for one cube; returns the first problem found, or "".
std::string CheckCube(const std::uint8_t r[8], CubeCheckTotals& totals)
{
  const CubeCase cube = m3c::ComputeCubeCase(r);
  totals.Triangles += static_cast<long long>(cube.Triangles.size());
  std::set<int> materials(r, r + 8);

  // Directed edges of each material's closed boundary: its triangles oriented outward
  // plus the boundaries of its pieces of the cube faces.
  std::map<int, std::map<std::pair<int, int>, int>> directed;
  std::map<std::pair<int, int>, int> faceOfSegment; // undirected node pair -> face
  int faceCentres = 0;
  std::map<int, long long> sixVolume; // 6 x volume in doubled units, per material
  for (int face = 0; face < 6; ++face)
  {
    const auto segments = m3c::CubeFaceSegments(r, face);
    faceCentres += !segments.empty() && segments.front().From == m3c::FirstFaceNode + face;
    for (const CubeFaceSegment& s : segments)
    {
      ++directed[s.Left][{ s.From, s.To }];
      ++directed[s.Right][{ s.To, s.From }];
      faceOfSegment[{ std::min(s.From, s.To), std::max(s.From, s.To) }] = face;
    }
    // Face pieces of side-1 faces contribute x.n = 2 times their area to 3 x volume.
    if (face % 2 == 1)
    {
      const auto corners = m3c::CubeFaceCorners(face);
      std::uint8_t faceRanks[4];
      for (int k = 0; k < 4; ++k)
      {
        faceRanks[k] = r[corners[k]];
      }
      for (const auto& [material, twiceArea] :
        mmtest::TwiceRegionAreas(m3c::ComputeSquareCase(faceRanks), faceRanks))
      {
        sixVolume[material] += 2 * twiceArea; // 6V = 2 x (x_axis = 2) x area
      }
    }
  }
  if (faceCentres == 1)
  {
    return "exactly one face centre";
  }
  totals.WithTwoFaceCentres += faceCentres == 2;
  totals.WithCubeCentre += (cube.NodeMask >> m3c::CubeCentreNode) & 1;

  std::set<std::set<int>> seenTriangles;
  for (const auto& t : cube.Triangles)
  {
    if (t.From == t.To || !materials.count(t.From) || !materials.count(t.To))
    {
      return "triangle with a bad material pair";
    }
    if (t.Node[0] == t.Node[1] || t.Node[1] == t.Node[2] || t.Node[0] == t.Node[2])
    {
      return "triangle with a repeated node";
    }
    if (!seenTriangles.insert({ t.Node[0], t.Node[1], t.Node[2] }).second)
    {
      return "duplicate triangle";
    }
    std::array<std::array<int, 3>, 3> p;
    for (int k = 0; k < 3; ++k)
    {
      p[k] = m3c::CubeNodePosition(t.Node[k]);
    }
    const long long det =
      static_cast<long long>(p[0][0]) * (p[1][1] * p[2][2] - p[1][2] * p[2][1]) -
      static_cast<long long>(p[0][1]) * (p[1][0] * p[2][2] - p[1][2] * p[2][0]) +
      static_cast<long long>(p[0][2]) * (p[1][0] * p[2][1] - p[1][1] * p[2][0]);
    // 6V = sum over the closed boundary of det(p0, p1, p2) (triangles; face pieces above).
    sixVolume[t.From] += det;
    sixVolume[t.To] -= det;
    for (int k = 0; k < 3; ++k)
    {
      const int a = t.Node[k], b = t.Node[(k + 1) % 3];
      ++directed[t.From][{ a, b }];
      ++directed[t.To][{ b, a }];
      // An edge between two nodes of one face must be that face's M3S segment.
      const auto pa = m3c::CubeNodePosition(a), pb = m3c::CubeNodePosition(b);
      for (int axis = 0; axis < 3; ++axis)
      {
        if (pa[axis] == pb[axis] && pa[axis] != 1 &&
          !faceOfSegment.count({ std::min(a, b), std::max(a, b) }))
        {
          return "triangle edge across a face";
        }
      }
    }
  }
  for (const auto& [material, edges] : directed)
  {
    for (const auto& [edge, count] : edges)
    {
      const auto reverse = edges.find({ edge.second, edge.first });
      if (reverse == edges.end() || reverse->second != count)
      {
        return "material " + std::to_string(material) + " not closed at edge " +
          std::to_string(edge.first) + "-" + std::to_string(edge.second);
      }
    }
  }
  long long total = 0;
  for (const int material : materials)
  {
    if (sixVolume[material] <= 0)
    {
      return "material " + std::to_string(material) + " has no positive volume";
    }
    total += sixVolume[material];
  }
  if (total != 6 * 8)
  {
    return "volumes do not sum to the cube";
  }
  // No two triangles meet except in shared nodes and edges (exact integer test).
  for (std::size_t i = 0; i < cube.Triangles.size(); ++i)
  {
    for (std::size_t j = i + 1; j < cube.Triangles.size(); ++j)
    {
      long long a[3][3], b[3][3], aIds[3], bIds[3];
      for (int k = 0; k < 3; ++k)
      {
        const auto pa = m3c::CubeNodePosition(cube.Triangles[i].Node[k]);
        const auto pb = m3c::CubeNodePosition(cube.Triangles[j].Node[k]);
        for (int c = 0; c < 3; ++c)
        {
          a[k][c] = pa[c];
          b[k][c] = pb[c];
        }
        aIds[k] = cube.Triangles[i].Node[k];
        bIds[k] = cube.Triangles[j].Node[k];
      }
      if (mmtest::TrianglesIntersectImproperly(a, aIds, b, bIds))
      {
        return "triangles " + std::to_string(i) + " and " + std::to_string(j) + " cross";
      }
    }
  }
  return "";
}

TEST(CubeCases, AllWeakOrderingsCloseEveryMaterial)
{
  CubeCheckTotals totals;
  long long failures = 0;
  ForEachWeakOrdering<8>(
    [&](const std::uint8_t r[8])
    {
      ++totals.Configurations;
      const std::string problem = CheckCube(r, totals);
      if (!problem.empty() && ++failures <= 20)
      {
        ADD_FAILURE() << "ranks " << Describe(r, 8) << ": " << problem;
      }
    });
  EXPECT_EQ(totals.Configurations, 545835);
  EXPECT_EQ(failures, 0);
  // Both paths of the paper's step 2 with face centres are exercised.
  EXPECT_GT(totals.WithTwoFaceCentres, 0);
  EXPECT_GT(totals.WithCubeCentre, 0);
  std::cout << "cube configurations " << totals.Configurations << ", triangles " << totals.Triangles
            << ", with two face centres " << totals.WithTwoFaceCentres << ", with a cube centre "
            << totals.WithCubeCentre << "\n";
}
}
