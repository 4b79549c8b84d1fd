#include "DecimationCosts.h"

#include "TriangleContact.h"

#include <vtkSMPTools.h>

#include <algorithm>
#include <cmath>

namespace m3c
{
namespace decimation
{
void DecimationCosts::Start()
{
  this->Best.resize(this->Mesh.X.size());
  this->TriError.assign(this->Mesh.Tri.size(), 0.0f);
}

void DecimationCosts::MeasureQuadrics()
{
  if (this->Settings.Method != DecimationMethod::EdgeCollapse)
  {
    return;
  }
  const DecimationMesh& mesh = this->Mesh;
  const std::size_t numberOfPoints = mesh.X.size();
  this->Quadrics.assign(numberOfPoints, {});
  vtkSMPTools::For(0, static_cast<Id>(numberOfPoints),
    [&](Id first, Id past)
    {
      for (Id p = first; p < past; ++p)
      {
        for (const Id t : mesh.Around[p])
        {
          const V3 a = mesh.X[mesh.Tri[t][0]], b = mesh.X[mesh.Tri[t][1]],
                   c = mesh.X[mesh.Tri[t][2]];
          const V3 n = Cross(b - a, c - a);
          const double area = Norm(n);
          if (area > 0)
          {
            const V3 unit = (1.0 / area) * n;
            this->Quadrics[p].AddPlane(unit, -Dot(unit, a), 0.5 * area);
          }
        }
      }
    });
}

// u may move onto v only when their edge carries every pair around u: simple nodes
// move anywhere in their sheet, junction nodes along their curve only.
void DecimationCosts::AllowedTargets(Id u, Scratch& s) const
{
  const DecimationMesh& mesh = this->Mesh;
  mesh.NeighboursOf(u, s.Neighbours);
  if (mesh.MaterialsOf(u).Size() == 2)
  {
    s.Pairs.assign(1, mesh.PairOf(mesh.Around[u].front())); // a simple node: one pair
    return;
  }
  mesh.PairsAround(u, -1, s.Pairs);
  std::size_t kept = 0;
  for (const Id v : s.Neighbours)
  {
    mesh.PairsAround(u, v, s.EdgePairs);
    if (s.EdgePairs == s.Pairs)
    {
      s.Neighbours[kept++] = v;
    }
  }
  s.Neighbours.resize(kept);
}

// Each coordinate goes through a float in memory: GCC 12 at -O2 and -O3 vectorized a
// plain round trip in OptionsOf and dropped it for two of the three coordinates
// (DecimationCore.MovedPointsOfASinglePrecisionRunAreFloats).
V3 DecimationCosts::Rounded(V3 p) const
{
  if (!this->Settings.SinglePrecision)
  {
    return p;
  }
  V3 rounded;
  for (int k = 0; k < 3; ++k)
  {
    const volatile float stored = static_cast<float>(p[k]);
    rounded[k] = stored;
  }
  return rounded;
}

void DecimationCosts::OptionsOf(Id u, Scratch& s) const
{
  const DecimationMesh& mesh = this->Mesh;
  s.Options.clear();
  if (mesh.Corner[u])
  {
    return;
  }
  this->AllowedTargets(u, s);
  const bool quadrics = this->Settings.Method == DecimationMethod::EdgeCollapse;
  for (const Id v : s.Neighbours)
  {
    Option option{ v, false, mesh.X[v], 0.0 };
    if (quadrics)
    {
      Quadric q = this->Quadrics[u];
      q += this->Quadrics[v];
      // Both may move when v could also move onto u: v carries u's pairs only.
      bool mergeable = !mesh.Corner[v];
      if (mergeable && s.Pairs.size() == 1)
      {
        const MaterialSet mine = mesh.MaterialsOf(u), theirs = mesh.MaterialsOf(v);
        mergeable = theirs.Size() == 2 && std::equal(mine.First, mine.Last, theirs.First);
      }
      else if (mergeable)
      {
        mesh.PairsAround(v, -1, s.EdgePairs);
        mergeable = s.EdgePairs == s.Pairs;
      }
      if (mergeable)
      {
        option.Merge = true;
        const V3 a = mesh.X[u], b = mesh.X[v];
        V3 best;
        const bool free =
          s.Pairs.size() == 1 && q.Minimum(best) && Norm(best - 0.5 * (a + b)) <= Norm(b - a);
        option.Position = this->Rounded(free ? best : q.SegmentMinimum(a, b));
      }
      option.Cost = q.Value(option.Position);
    }
    else
    {
      double worst = 1.0;
      for (const Id t : mesh.Around[u])
      {
        if (!mesh.Contains(t, v))
        {
          V3 c[3];
          for (int k = 0; k < 3; ++k)
          {
            c[k] = mesh.X[mesh.Tri[t][k] == u ? v : mesh.Tri[t][k]];
          }
          worst = std::min(worst, Quality(c[0], c[1], c[2]));
        }
      }
      option.Cost = -worst;
    }
    s.Options.push_back(option);
  }
  std::sort(s.Options.begin(), s.Options.end(),
    [](const Option& a, const Option& b)
    { return a.Cost < b.Cost || (a.Cost == b.Cost && a.Keep < b.Keep); });
}

double DecimationCosts::NodeCost(Id u, Scratch& s)
{
  const DecimationMesh& mesh = this->Mesh;
  if (mesh.Corner[u] || mesh.Around[u].empty())
  {
    return Infinity;
  }
  if (this->Settings.Method == DecimationMethod::EdgeCollapse)
  {
    this->OptionsOf(u, s);
    if (s.Options.empty())
    {
      return Infinity;
    }
    this->Best[u] = s.Options.front();
    return s.Options.front().Cost;
  }
  this->AllowedTargets(u, s);
  const V3 x = mesh.X[u];
  if (s.Pairs.size() == 1)
  {
    // Distance to the area-weighted average plane of the triangles around u.
    V3 normal{ 0, 0, 0 }, centre{ 0, 0, 0 };
    double weight = 0;
    for (const Id t : mesh.Around[u])
    {
      const V3 a = mesh.X[mesh.Tri[t][0]], b = mesh.X[mesh.Tri[t][1]], c = mesh.X[mesh.Tri[t][2]];
      const V3 n = Cross(b - a, c - a);
      const double area = Norm(n);
      normal = normal + n;
      centre = centre + (area / 3.0) * (a + b + c);
      weight += area;
    }
    const double length = Norm(normal);
    if (!(length > 0) || !(weight > 0))
    {
      return Infinity;
    }
    return std::fabs(Dot(normal, x - (1.0 / weight) * centre)) / length;
  }
  if (s.Neighbours.size() != 2)
  {
    return Infinity;
  }
  return PointSegmentDistance(x, mesh.X[s.Neighbours[0]], mesh.X[s.Neighbours[1]]);
}

double DecimationCosts::PatchError(Id u, const Option& option, const Scratch& s) const
{
  const DecimationMesh& mesh = this->Mesh;
  auto forOld = [&](auto&& visit)
  {
    for (const Id t : mesh.Around[u])
    {
      visit(t);
    }
    if (option.Merge)
    {
      for (const Id t : mesh.Around[option.Keep])
      {
        if (!mesh.Contains(t, u))
        {
          visit(t);
        }
      }
    }
  };
  double previous = 0;
  forOld([&](Id t) { previous = std::max(previous, double(this->TriError[t])); });
  auto toNew = [&](V3 p)
  {
    double d = Infinity;
    for (const PlacedTriangle& n : s.Fresh)
    {
      d = std::min(d, TriangleDistance(p, n.Corners[0], n.Corners[1], n.Corners[2]));
    }
    return d;
  };
  auto toOld = [&](V3 p)
  {
    double d = Infinity;
    forOld(
      [&](Id t)
      {
        d = std::min(d,
          TriangleDistance(
            p, mesh.X[mesh.Tri[t][0]], mesh.X[mesh.Tri[t][1]], mesh.X[mesh.Tri[t][2]]));
      });
    return d;
  };
  auto samples = [](const V3 c[3], auto&& measure)
  {
    // The points of a triangle at barycentric coordinates in sixths, corners excluded
    // (coarser samples were seen to miss the largest distance by up to 25%).
    double d = 0;
    constexpr int N = 6;
    for (int i = 0; i <= N; ++i)
    {
      for (int j = 0; i + j <= N; ++j)
      {
        if (i < N && j < N && i + j > 0)
        {
          const double a = i / double(N), b = j / double(N);
          d = std::max(d, measure(a * c[0] + b * c[1] + (1.0 - a - b) * c[2]));
        }
      }
    }
    return d;
  };
  if (s.Fresh.empty())
  {
    // Only triangles go (an ear of an open surface): no new triangle carries their
    // distance to what stays, so no bound holds for it.
    return Infinity;
  }
  double distance = toNew(mesh.X[u]);
  if (option.Merge)
  {
    distance = std::max({ distance, toNew(mesh.X[option.Keep]), toOld(option.Position) });
  }
  forOld(
    [&](Id t)
    {
      const V3 c[3] = { mesh.X[mesh.Tri[t][0]], mesh.X[mesh.Tri[t][1]], mesh.X[mesh.Tri[t][2]] };
      distance = std::max(distance, samples(c, toNew));
    });
  for (const PlacedTriangle& n : s.Fresh)
  {
    distance = std::max(distance, samples(n.Corners, toOld));
  }
  return previous + distance;
}

void DecimationCosts::Apply(const Outcome& outcome)
{
  if (outcome.Chosen.Merge)
  {
    this->Quadrics[outcome.Chosen.Keep] += this->Quadrics[outcome.Node];
  }
  for (const PlacedTriangle& n : outcome.Fresh)
  {
    this->TriError[n.Triangle] = outcome.Error;
  }
}
}
}
