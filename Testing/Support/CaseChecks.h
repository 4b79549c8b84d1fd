// Checks of M3S square and M3C cube cases, shared by the exhaustive tests and the core
// fuzzer.
#ifndef mmtest_CaseChecks_h
#define mmtest_CaseChecks_h

#include "CubeCases.h"
#include "MeshChecks.h"

#include <array>
#include <cstdint>
#include <map>
#include <set>
#include <string>

namespace mmtest
{
// Twice the signed area of each material's region of an M3S square, in doubled
// coordinates, from Green's theorem over the square's boundary pieces and the segments.
inline std::map<int, long long> TwiceRegionAreas(
  const m3c::SquareCase& square, const std::uint8_t r[4])
{
  std::map<int, long long> twiceArea;
  auto add = [&](int material, std::array<int, 2> p, std::array<int, 2> q)
  {
    twiceArea[material] +=
      static_cast<long long>(p[0]) * q[1] - static_cast<long long>(p[1]) * q[0];
  };
  const std::array<std::array<int, 2>, 4> corners = { { { 0, 0 }, { 2, 0 }, { 2, 2 }, { 0, 2 } } };
  for (int k = 0; k < 4; ++k)
  {
    const int next = (k + 1) % 4;
    if (r[k] == r[next])
    {
      add(r[k], corners[k], corners[next]);
    }
    else
    {
      const auto mid = m3c::SquareNodePosition(k);
      add(r[k], corners[k], mid);
      add(r[next], mid, corners[next]);
    }
  }
  for (int s = 0; s < square.NumberOfSegments; ++s)
  {
    const auto& seg = square.Segments[s];
    const auto a = m3c::SquareNodePosition(seg.From), b = m3c::SquareNodePosition(seg.To);
    add(seg.Left, a, b);
    add(seg.Right, b, a);
  }
  return twiceArea;
}

// The M3C checks of one cube: each material's triangles and face pieces close exactly,
// volumes are positive and sum to the cube, triangle edges on a face are its M3S segments,
// never exactly one face centre, no two triangles cross. Returns the first problem, or "";
// faceCentres gets the number of face-centre nodes.
inline std::string CubeCaseProblem(
  const std::uint8_t r[8], const m3c::CubeCase& cube, int& faceCentres)
{
  std::set<int> materials(r, r + 8);

  // Directed edges of each material's closed boundary: its triangles oriented outward
  // plus the boundaries of its pieces of the cube faces.
  std::map<int, std::map<std::pair<int, int>, int>> directed;
  std::map<std::pair<int, int>, int> faceOfSegment; // undirected node pair -> face
  faceCentres = 0;
  std::map<int, long long> sixVolume; // 6 x volume in doubled units, per material
  for (int face = 0; face < 6; ++face)
  {
    const auto segments = m3c::CubeFaceSegments(r, face);
    faceCentres += !segments.empty() && segments.front().From == m3c::FirstFaceNode + face;
    for (const m3c::CubeFaceSegment& s : segments)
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
  std::uint32_t usedNodes = 0;
  for (const auto& t : cube.Triangles)
  {
    usedNodes |= (1u << t.Node[0]) | (1u << t.Node[1]) | (1u << t.Node[2]);
  }
  if (usedNodes != cube.NodeMask)
  {
    return "NodeMask differs from the nodes of the triangles";
  }
  // The extractor sums a face centre's holder counts over the two cubes of its face: that
  // needs its materials to be its face's, whichever cube's triangles are looked at.
  for (int face = 0; face < 6; ++face)
  {
    const int node = m3c::FirstFaceNode + face;
    if (!((cube.NodeMask >> node) & 1))
    {
      continue;
    }
    // Sets of the ranks 0 to 7 as bit masks: this runs for every one of the 545,835 cubes.
    unsigned atNode = 0, onFace = 0;
    for (const auto& t : cube.Triangles)
    {
      if (t.Node[0] == node || t.Node[1] == node || t.Node[2] == node)
      {
        atNode |= (1u << t.From) | (1u << t.To);
      }
    }
    for (const int corner : m3c::CubeFaceCorners(face))
    {
      onFace |= 1u << r[corner];
    }
    if (atNode != onFace)
    {
      return "face centre " + std::to_string(face) + " has materials other than its face's";
    }
    if (cube.Holders[face] == m3c::NoJunction)
    {
      return "face centre " + std::to_string(face) + " is not a junction candidate";
    }
  }
  return "";
}
}

#endif
