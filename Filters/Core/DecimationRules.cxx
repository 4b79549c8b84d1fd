#include "DecimationRules.h"

#include "TriangleContact.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <utility>
#include <vector>

namespace m3c
{
namespace decimation
{
namespace
{
// (key, neighbour) entries: for each key of the triangles around u, the neighbours
// reached through them, an entry per triangle on that edge. With `keys` 1, only each
// triangle's first key (see KeepsTopology).
void LinkOf(const DecimationMesh& mesh, Id u, int keys, std::vector<std::pair<Id, Id>>& link)
{
  link.clear();
  for (const Id t : mesh.Around[u])
  {
    for (int k = 0; k < keys; ++k)
    {
      const Id key = mesh.Keys[t][k];
      for (const Id p : mesh.Tri[t])
      {
        if (p != u)
        {
          link.emplace_back(key, p);
        }
      }
    }
  }
  std::sort(link.begin(), link.end());
}

std::size_t Count(const std::vector<std::pair<Id, Id>>& link, std::pair<Id, Id> entry)
{
  const auto range = std::equal_range(link.begin(), link.end(), entry);
  return static_cast<std::size_t>(range.second - range.first);
}

// Neighbours of junction node w whose materials include all of w's (Documentation/Method.md:
// an edge node has exactly two), among `neighbours` without `skip`.
int Holding(
  const DecimationMesh& mesh, MaterialSet wMaterials, const std::vector<Id>& neighbours, Id skip)
{
  int holding = 0;
  for (const Id x : neighbours)
  {
    holding += x != skip && mesh.MaterialsOf(x).Includes(wMaterials);
  }
  return holding;
}
}

bool KeepsTopology(const DecimationMesh& mesh, Id u, const Option& option, Scratch& s)
{
  const Id v = option.Keep;
  // Where all triangles around u and v carry the same keys (inside one sheet), the
  // entries of the three keys are alike: one key decides for all.
  const auto& keys = mesh.Keys[mesh.Around[u].front()];
  auto sameKeys = [&](Id t) { return mesh.Keys[t] == keys; };
  const int keyCount = std::all_of(mesh.Around[u].begin(), mesh.Around[u].end(), sameKeys) &&
      std::all_of(mesh.Around[v].begin(), mesh.Around[v].end(), sameKeys)
    ? 1
    : 3;
  LinkOf(mesh, u, keyCount, s.LinkU);
  LinkOf(mesh, v, keyCount, s.LinkV);
  s.Apexes.clear();
  for (const Id t : mesh.Around[u])
  {
    if (mesh.Contains(t, v))
    {
      for (int k = 0; k < keyCount; ++k)
      {
        const Id key = mesh.Keys[t][k];
        for (const Id p : mesh.Tri[t])
        {
          if (p != u && p != v)
          {
            s.Apexes.emplace_back(key, p);
          }
        }
      }
    }
  }
  std::sort(s.Apexes.begin(), s.Apexes.end());
  auto checkSide = [&](const std::vector<std::pair<Id, Id>>& mine,
                     const std::vector<std::pair<Id, Id>>& theirs, Id self, Id other)
  {
    // Per key: the edge to the other node exists; common neighbours are apexes; the
    // sheet boundaries (edges with one triangle) meet only along the edge.
    for (std::size_t i = 0; i < mine.size();)
    {
      const Id key = mine[i].first;
      const std::size_t edgeCount = Count(mine, { key, other });
      if (edgeCount == 0)
      {
        return false;
      }
      bool selfOnBoundary = false;
      std::size_t j = i;
      for (; j < mine.size() && mine[j].first == key;)
      {
        const Id w = mine[j].second;
        std::size_t k = j;
        while (k < mine.size() && mine[k] == mine[j])
        {
          ++k;
        }
        const std::size_t count = k - j;
        selfOnBoundary = selfOnBoundary || count == 1;
        if (w != other && w != self)
        {
          const std::size_t theirCount = Count(theirs, { key, w });
          if (theirCount > 0 && !std::binary_search(s.Apexes.begin(), s.Apexes.end(), mine[j]))
          {
            return false;
          }
          if (count == 1 && theirCount == 1)
          {
            return false; // the virtual vertex's edge to w is in both links
          }
        }
        j = k;
      }
      if (selfOnBoundary && edgeCount != 1)
      {
        // Is the other node on this key's boundary too?
        bool otherOnBoundary = false;
        for (auto it = std::lower_bound(theirs.begin(), theirs.end(), std::make_pair(key, Id(0)));
             it != theirs.end() && it->first == key;)
        {
          auto end = std::upper_bound(it, theirs.end(), *it);
          otherOnBoundary = otherOnBoundary || end - it == 1;
          it = end;
        }
        if (otherOnBoundary)
        {
          return false;
        }
      }
      i = j;
    }
    return true;
  };
  if (!checkSide(s.LinkU, s.LinkV, u, v) || (option.Merge && !checkSide(s.LinkV, s.LinkU, v, u)))
  {
    return false;
  }
  // No new triangle may repeat one that stays around v.
  for (const PlacedTriangle& n : s.Fresh)
  {
    std::array<int, 3> mine{ n.Ids[0], n.Ids[1], n.Ids[2] };
    std::sort(mine.begin(), mine.end());
    for (const Id t : mesh.Around[v])
    {
      if (t == n.Triangle || mesh.Contains(t, u))
      {
        continue;
      }
      std::array<int, 3> theirs{ mesh.Tri[t][0], mesh.Tri[t][1], mesh.Tri[t][2] };
      std::sort(theirs.begin(), theirs.end());
      if (mine == theirs)
      {
        return false;
      }
    }
    for (const PlacedTriangle& m : s.Fresh)
    {
      std::array<int, 3> other{ m.Ids[0], m.Ids[1], m.Ids[2] };
      std::sort(other.begin(), other.end());
      if (&m != &n && other == mine)
      {
        return false;
      }
    }
  }
  return true;
}

bool KeepsNodeTypes(const DecimationMesh& mesh, Id u, Id v, Scratch& s)
{
  mesh.NeighboursOf(u, s.RingU);
  auto sameType = [](int before, int after) { return (before == 2) == (after == 2); };
  for (const Id w : s.RingU)
  {
    const MaterialSet own = mesh.MaterialsOf(w);
    if (own.Size() < 3)
    {
      continue;
    }
    mesh.NeighboursOf(w, s.RingW);
    const int before = Holding(mesh, own, s.RingW, -1);
    int after;
    if (w == v)
    {
      // v's neighbours: its own and u's, without u.
      const std::size_t ownCount = s.RingW.size();
      for (const Id x : s.RingU)
      {
        if (x != v && !std::binary_search(s.RingW.begin(), s.RingW.begin() + ownCount, x))
        {
          s.RingW.push_back(x);
        }
      }
      after = Holding(mesh, own, s.RingW, u);
    }
    else
    {
      const bool gainsV = !std::binary_search(s.RingW.begin(), s.RingW.end(), v);
      const bool uHolds = mesh.MaterialsOf(u).Includes(own);
      const bool vHolds = mesh.MaterialsOf(v).Includes(own);
      after = before - uHolds + (gainsV && vHolds);
    }
    if (!sameType(before, after))
    {
      return false;
    }
  }
  return true;
}

bool KeepsShape(const DecimationMesh& mesh, const Scratch& s)
{
  for (const PlacedTriangle& n : s.Fresh)
  {
    const auto& ids = mesh.Tri[n.Triangle];
    const V3 a = mesh.X[ids[0]], b = mesh.X[ids[1]], c = mesh.X[ids[2]];
    const V3 before = Cross(b - a, c - a);
    const V3 after = Cross(n.Corners[1] - n.Corners[0], n.Corners[2] - n.Corners[0]);
    // No flip, no strong turn, no sliver (unless the triangle was one already).
    if (!(Dot(before, after) > 0.1 * Norm(before) * Norm(after)) ||
      Quality(n.Corners[0], n.Corners[1], n.Corners[2]) < std::min(0.1, Quality(a, b, c)))
    {
      return false;
    }
  }
  return true;
}

bool StaysInBounds(const DecimationSettings& settings, const Scratch& s)
{
  const std::array<double, 6>& bounds = settings.Bounds;
  for (const PlacedTriangle& n : s.Fresh)
  {
    for (const V3& corner : n.Corners)
    {
      for (int k = 0; k < 3; ++k)
      {
        const double* axis = &settings.BoundsAxes[3 * k];
        const double along = axis[0] * corner[0] + axis[1] * corner[1] + axis[2] * corner[2];
        if (!(bounds[2 * k] < along && along < bounds[2 * k + 1]))
        {
          return false;
        }
      }
    }
  }
  return true;
}
}
}
