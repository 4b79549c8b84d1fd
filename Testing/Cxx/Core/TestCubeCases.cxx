// Exhaustive checks of the M3S square cases and the M3C cube cases: every configuration
// up to relabelling by rank (75 weak orderings of 4 corners, 545,835 of 8 corners).
#include "CaseChecks.h"
#include "CubeCases.h"
#include "MeshChecks.h"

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

std::string CheckCube(const std::uint8_t r[8], CubeCheckTotals& totals)
{
  const CubeCase cube = m3c::ComputeCubeCase(r);
  int faceCentres;
  const std::string problem = mmtest::CubeCaseProblem(r, cube, faceCentres);
  totals.Triangles += static_cast<long long>(cube.Triangles.size());
  totals.WithTwoFaceCentres += faceCentres == 2;
  totals.WithCubeCentre += (cube.NodeMask >> m3c::CubeCentreNode) & 1;
  return problem;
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
