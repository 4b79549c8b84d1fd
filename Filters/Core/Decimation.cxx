#include "Decimation.h"

#include "BoxGrid.h"
#include "CompressedLists.h"
#include "LargeArrays.h"
#include "MaterialRegions.h"
#include "NodeClassification.h"
#include "Quadric.h"
#include "TriangleContact.h"
#include "Vector3.h"
#include "WallClock.h"

#include <vtkSMPThreadLocal.h>
#include <vtkSMPTools.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <type_traits>
#include <unordered_map>
#include <utility>

namespace m3c
{
namespace
{
using Id = std::int32_t;
constexpr double Infinity = std::numeric_limits<double>::infinity();

using V3 = Vector3;

// The triangles around a point, in the order they were added. A point has few (about
// six, rarely more than twelve), so they are kept in the list's own cache line and go to
// the heap only beyond that: the checks read the lists of a dozen points per step.
class alignas(64) TriangleList
{
public:
  static constexpr std::uint32_t InlineCapacity = 12;

  const Id* begin() const { return this->Data(); }
  const Id* end() const { return this->Data() + this->Count; }
  Id* begin() { return this->Data(); }
  Id* end() { return this->Data() + this->Count; }
  std::size_t size() const { return this->Count; }
  bool empty() const { return this->Count == 0; }
  Id front() const { return this->Data()[0]; }

  void push_back(Id t)
  {
    if (this->Count == this->Capacity)
    {
      std::unique_ptr<Id[]> larger(new Id[2 * this->Capacity]);
      std::copy(this->begin(), this->end(), larger.get());
      this->Heap = std::move(larger);
      this->Capacity *= 2;
    }
    this->Data()[this->Count++] = t;
  }

  // Removes the entry at `at`; the others keep their order.
  void erase(Id* at)
  {
    std::copy(at + 1, this->end(), at);
    --this->Count;
  }

  // Empties the list and gives back its heap memory.
  void clear()
  {
    this->Count = 0;
    this->Capacity = InlineCapacity;
    this->Heap.reset();
  }

private:
  const Id* Data() const
  {
    return this->Capacity > InlineCapacity ? this->Heap.get() : this->Local;
  }
  Id* Data() { return this->Capacity > InlineCapacity ? this->Heap.get() : this->Local; }

  std::uint32_t Count = 0;
  std::uint32_t Capacity = InlineCapacity;
  std::unique_ptr<Id[]> Heap;
  Id Local[InlineCapacity];
};

// One way to remove node Remove: move it onto Keep (a half-edge collapse) or, with Merge,
// move both to Position.
struct Option
{
  Id Keep;
  bool Merge;
  V3 Position;
  double Cost;
};

// A triangle as the checks read it: its ids, corners and facet, either after a step (a
// new triangle) or as it is (a triangle near the step).
struct PlacedTriangle
{
  Id Triangle;
  int Ids[3];
  V3 Corners[3];
  Facet Plane;
};

struct Scratch
{
  std::vector<Id> Neighbours, Pairs, EdgePairs;
  std::vector<Id> Nearby;           // see MeetsEarlierStep
  std::vector<PlacedTriangle> Near; // see StaysApart
  std::vector<Id> RingU, RingW;
  std::vector<std::pair<Id, Id>> LinkU, LinkV, Apexes;
  std::vector<Option> Options;
  std::vector<PlacedTriangle> Fresh;
  std::vector<std::array<double, 6>> FreshBoxes;    // see MeetsEarlierStep
  std::vector<std::pair<Id, double>> VolumeChanges; // (region, change), see RegionChanges
};

// A step chosen in a round: its node, the option that passed the checks against the mesh
// before the round (with what it changes), and what became of it.
struct Outcome
{
  Id Node = 0;
  bool Valid = false;    // an option passed the checks
  bool Conflict = false; // a new triangle touches one of an earlier valid step of the round
  bool Accepted = false; // to be applied
  Option Chosen{};
  float Error = 0;
  std::size_t Removed = 0;                          // triangles the step removes
  std::vector<PlacedTriangle> Fresh;                // see Changed
  std::vector<std::pair<Id, double>> VolumeChanges; // see RegionChanges
};

class Decimator
{
public:
  Decimator(const double* points, std::size_t numberOfPoints, const long long* triangles,
    std::size_t numberOfTriangles, const long long* materials, const DecimationSettings& settings)
    : Settings(settings)
  {
    if (numberOfPoints > static_cast<std::size_t>(std::numeric_limits<Id>::max()) ||
      numberOfTriangles > static_cast<std::size_t>(std::numeric_limits<Id>::max()))
    {
      throw std::invalid_argument("more than 2^31 - 1 points or triangles");
    }
    if (!settings.LockedPoints.empty() && settings.LockedPoints.size() != numberOfPoints)
    {
      throw std::invalid_argument("LockedPoints holds " +
        std::to_string(settings.LockedPoints.size()) + " flags for " +
        std::to_string(numberOfPoints) + " points");
    }
    this->X.resize(numberOfPoints);
    for (std::size_t p = 0; p < numberOfPoints; ++p)
    {
      this->X[p] = { points[3 * p], points[3 * p + 1], points[3 * p + 2] };
      if (!std::isfinite(this->X[p][0]) || !std::isfinite(this->X[p][1]) ||
        !std::isfinite(this->X[p][2]))
      {
        throw std::invalid_argument("point " + std::to_string(p) + " is not finite");
      }
    }
    this->Tri.resize(numberOfTriangles);
    for (std::size_t t = 0; t < numberOfTriangles; ++t)
    {
      for (int k = 0; k < 3; ++k)
      {
        const long long p = triangles[3 * t + k];
        if (p < 0 || static_cast<std::size_t>(p) >= numberOfPoints)
        {
          throw std::invalid_argument(
            "triangle " + std::to_string(t) + " has a point id out of range");
        }
        this->Tri[t][k] = static_cast<Id>(p);
      }
    }
    this->NumberKeys(materials);
    // Both the node classes and the regions are found from the cells around each point.
    const CompressedLists around = CellsAroundPoints(
      numberOfPoints, triangles, 3, numberOfTriangles, [](std::size_t) { return false; });
    this->ClassifyCorners(triangles, materials, around);
    this->NumberRegions(triangles, materials, around);
  }

  /// Decimates by rounds (the phases below, in the order Run calls them).
  DecimatedSurface Run();

private:
  // What the round loop carries from one round to the next.
  struct RoundLoop
  {
    std::size_t Target = 0;   // triangles to keep
    std::size_t Alive = 0;    // live triangles
    std::size_t ToRemove = 0; // triangles to remove in all
    LargeArray<double> Cost;  // per point: its best option's, Infinity when it has none
    LargeArray<Id> Dirty;     // points to cost again, each once (IsDirty)
    LargeArray<std::uint8_t> IsDirty;
    LargeArray<std::pair<double, Id>> Candidates; // (cost, node)
    std::vector<Id> Chosen;                       // the round's steps, by their nodes
    std::vector<Outcome> Outcomes;                // per step
    std::vector<std::pair<Id, Id>> ByNode;        // (node, step), checked in that order
    std::vector<FloatBox> StepRegions;            // of the steps' new triangles
    int Resets = 0;                               // see FreeStuckNodes
    bool AppliedSinceReset = false;
    vtkSMPThreadLocal<Scratch> Scratches;
    vtkSMPThreadLocal<std::vector<Id>> Touched; // nodes the applied steps changed
  };

  void ListTrianglesAround();
  void StartRounds();
  void PrepareMeasures();
  void RefillGrid();
  void CostChangedNodes();
  bool ChooseSteps();
  bool FreeStuckNodes();
  void CheckSteps();
  void FindConflicts();
  void AcceptSteps();
  void ApplySteps();
  void ReportProgress() const;
  void Output(DecimatedSurface& result) const;

  // Keys of a triangle: its two materials and its pair, numbered densely so that the link
  // condition can treat material surfaces and pair sheets alike: materials by their rank
  // among the labels, pairs after them by their rank among the pairs. An atlas has a few
  // hundred of each, so they are gathered in hash tables and only those are sorted.
  void NumberKeys(const long long* materials)
  {
    const std::size_t n = this->Tri.size();
    using Pair = std::pair<long long, long long>;
    struct PairHash
    {
      std::size_t operator()(const Pair& p) const
      {
        return std::hash<long long>()(p.first) * 0x9E3779B97F4A7C15ULL ^
          std::hash<long long>()(p.second);
      }
    };
    auto pairOf = [materials](std::size_t t) -> Pair
    { return std::minmax(materials[2 * t], materials[2 * t + 1]); };
    std::unordered_map<Pair, Id, PairHash> pairRank;
    for (std::size_t t = 0; t < n; ++t)
    {
      // Neighbouring triangles mostly share their pair: look up only a change.
      if (t == 0 || pairOf(t) != pairOf(t - 1))
      {
        pairRank.emplace(pairOf(t), 0);
      }
    }
    std::unordered_map<long long, Id> labelRank;
    for (const auto& entry : pairRank)
    {
      labelRank.emplace(entry.first.first, 0);
      labelRank.emplace(entry.first.second, 0);
    }
    auto rank = [](auto& table)
    {
      std::vector<typename std::decay_t<decltype(table)>::key_type> sorted;
      for (const auto& entry : table)
      {
        sorted.push_back(entry.first);
      }
      std::sort(sorted.begin(), sorted.end());
      for (std::size_t i = 0; i < sorted.size(); ++i)
      {
        table[sorted[i]] = static_cast<Id>(i);
      }
    };
    rank(labelRank);
    rank(pairRank);
    const Id materialCount = static_cast<Id>(labelRank.size());
    this->Keys.resize(n);
    this->OutOfFirst.resize(n);
    std::array<Id, 3> lastKeys{};
    for (std::size_t t = 0; t < n; ++t)
    {
      this->OutOfFirst[t] = materials[2 * t] <= materials[2 * t + 1];
      const Pair pair = pairOf(t);
      if (t == 0 || pair != pairOf(t - 1))
      {
        lastKeys = { labelRank.at(pair.first), labelRank.at(pair.second),
          materialCount + pairRank.at(pair) };
      }
      this->Keys[t] = lastKeys;
    }
  }

  // Corner nodes, and the locked points with them.
  void ClassifyCorners(
    const long long* triangles, const long long* materials, const CompressedLists& around)
  {
    LargeArray<std::uint8_t> types(this->X.size());
    LargeArray<long long> ordered(2 * this->Tri.size());
    for (std::size_t t = 0; t < this->Tri.size(); ++t)
    {
      // ClassifyNodes needs the same order for the same two materials.
      ordered[2 * t] = std::min(materials[2 * t], materials[2 * t + 1]);
      ordered[2 * t + 1] = std::max(materials[2 * t], materials[2 * t + 1]);
    }
    ClassifyNodes<long long>(this->X.size(), triangles, 3, this->Tri.size(), ordered.data(),
      types.data(), nullptr, &around);
    this->Corner.resize(this->X.size());
    for (std::size_t p = 0; p < types.size(); ++p)
    {
      this->Corner[p] = types[p] == CornerNode ||
        (!this->Settings.LockedPoints.empty() && this->Settings.LockedPoints[p]);
    }
  }

  Id PairOf(Id t) const { return this->Keys[t][2]; }

  bool Contains(Id t, Id p) const
  {
    return this->Tri[t][0] == p || this->Tri[t][1] == p || this->Tri[t][2] == p;
  }

  // Keeps Boxes[t] the bounding box of t's current corners, or a left-out one when t is
  // dead. Only the intersection checks read the boxes: without them there are none.
  void UpdateBox(Id t)
  {
    if (!this->Settings.PreventCrossings)
    {
      return;
    }
    const V3& a = this->X[this->Tri[t][0]];
    const V3& b = this->X[this->Tri[t][1]];
    const V3& c = this->X[this->Tri[t][2]];
    const double box[6] = { std::min({ a[0], b[0], c[0] }), std::max({ a[0], b[0], c[0] }),
      std::min({ a[1], b[1], c[1] }), std::max({ a[1], b[1], c[1] }),
      std::min({ a[2], b[2], c[2] }), std::max({ a[2], b[2], c[2] }) };
    this->Boxes[t] = BoxGrid::Rounded(box, this->TriAlive[t] != 0);
  }

  // The grid's cells: about twice the mean edge of the live triangles, so that a triangle
  // overlaps a few (reshaped as the triangles grow). The round's grid has the same cells
  // or coarser ones, as many as it needs.
  void ShapeGrid(std::size_t liveTriangles)
  {
    double bounds[6] = { Infinity, -Infinity, Infinity, -Infinity, Infinity, -Infinity };
    for (std::size_t p = 0; p < this->X.size(); ++p)
    {
      if (this->Alive[p])
      {
        for (int k = 0; k < 3; ++k)
        {
          bounds[2 * k] = std::min(bounds[2 * k], this->X[p][k]);
          bounds[2 * k + 1] = std::max(bounds[2 * k + 1], this->X[p][k]);
        }
      }
    }
    double edges = 0;
    for (std::size_t t = 0; t < this->Tri.size(); ++t)
    {
      if (this->TriAlive[t])
      {
        edges += Norm(this->X[this->Tri[t][1]] - this->X[this->Tri[t][0]]);
      }
    }
    const double cellSize = 2.0 * edges / static_cast<double>(liveTriangles);
    this->Grid.Shape(bounds, cellSize, 2 * liveTriangles + 1);
    std::copy(bounds, bounds + 6, this->GridBounds);
    this->GridCellSize = cellSize;
    this->GridTriangles = liveTriangles;
  }

  // The sorted distinct pairs of the triangles around u (all of them, or with `through`
  // >= 0, those also containing `through`).
  void PairsAround(Id u, Id through, std::vector<Id>& pairs) const
  {
    pairs.clear();
    for (const Id t : this->Around[u])
    {
      if (through < 0 || this->Contains(t, through))
      {
        pairs.push_back(this->PairOf(t));
      }
    }
    std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  }

  void NeighboursOf(Id u, std::vector<Id>& neighbours) const
  {
    neighbours.clear();
    for (const Id t : this->Around[u])
    {
      for (const Id p : this->Tri[t])
      {
        if (p != u)
        {
          neighbours.push_back(p);
        }
      }
    }
    std::sort(neighbours.begin(), neighbours.end());
    neighbours.erase(std::unique(neighbours.begin(), neighbours.end()), neighbours.end());
  }

  // u may move onto v only when their edge carries every pair around u: simple nodes
  // move anywhere in their sheet, junction nodes along their curve only.
  void AllowedTargets(Id u, Scratch& s) const
  {
    this->NeighboursOf(u, s.Neighbours);
    if (this->MaterialsOf(u).Size() == 2)
    {
      s.Pairs.assign(1, this->PairOf(this->Around[u].front())); // a simple node: one pair
      return;
    }
    this->PairsAround(u, -1, s.Pairs);
    std::size_t kept = 0;
    for (const Id v : s.Neighbours)
    {
      this->PairsAround(u, v, s.EdgePairs);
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
  V3 Rounded(V3 p) const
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

  // The ways to remove u, best first (ties by target id).
  void OptionsOf(Id u, Scratch& s) const
  {
    s.Options.clear();
    if (this->Corner[u])
    {
      return;
    }
    this->AllowedTargets(u, s);
    const bool quadrics = this->Settings.Method == DecimationMethod::EdgeCollapse;
    for (const Id v : s.Neighbours)
    {
      Option option{ v, false, this->X[v], 0.0 };
      if (quadrics)
      {
        Quadric q = this->Quadrics[u];
        q += this->Quadrics[v];
        // Both may move when v could also move onto u: v carries u's pairs only.
        bool mergeable = !this->Corner[v];
        if (mergeable && s.Pairs.size() == 1)
        {
          const MaterialSet mine = this->MaterialsOf(u), theirs = this->MaterialsOf(v);
          mergeable = theirs.Size() == 2 && std::equal(mine.First, mine.Last, theirs.First);
        }
        else if (mergeable)
        {
          this->PairsAround(v, -1, s.EdgePairs);
          mergeable = s.EdgePairs == s.Pairs;
        }
        if (mergeable)
        {
          option.Merge = true;
          const V3 a = this->X[u], b = this->X[v];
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
        for (const Id t : this->Around[u])
        {
          if (!this->Contains(t, v))
          {
            V3 c[3];
            for (int k = 0; k < 3; ++k)
            {
              c[k] = this->X[this->Tri[t][k] == u ? v : this->Tri[t][k]];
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

  // Priority of removing u (smaller first), infinity when u cannot go. For the quadric
  // method, notes u's best option: it stays the best until u is touched and costed again.
  double NodeCost(Id u, Scratch& s)
  {
    if (this->Corner[u] || this->Around[u].empty())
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
    const V3 x = this->X[u];
    if (s.Pairs.size() == 1)
    {
      // Distance to the area-weighted average plane of the triangles around u.
      V3 normal{ 0, 0, 0 }, centre{ 0, 0, 0 };
      double weight = 0;
      for (const Id t : this->Around[u])
      {
        const V3 a = this->X[this->Tri[t][0]], b = this->X[this->Tri[t][1]],
                 c = this->X[this->Tri[t][2]];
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
    return PointSegmentDistance(x, this->X[s.Neighbours[0]], this->X[s.Neighbours[1]]);
  }

  // The triangles that change when u goes by `option`, with their new corners.
  void Changed(Id u, const Option& option, std::vector<PlacedTriangle>& fresh) const
  {
    fresh.clear();
    const Id v = option.Keep;
    auto add = [&](Id t)
    {
      PlacedTriangle n;
      n.Triangle = t;
      for (int k = 0; k < 3; ++k)
      {
        const Id p = this->Tri[t][k] == u ? v : this->Tri[t][k];
        n.Ids[k] = p;
        n.Corners[k] = p == v ? option.Position : this->X[p];
      }
      n.Plane = FacetOf(n.Corners);
      fresh.push_back(n);
    };
    for (const Id t : this->Around[u])
    {
      if (!this->Contains(t, v))
      {
        add(t);
      }
    }
    if (option.Merge)
    {
      for (const Id t : this->Around[v])
      {
        if (!this->Contains(t, u))
        {
          add(t);
        }
      }
    }
  }

  // (key, neighbour) entries: for each key of the triangles around u, the neighbours
  // reached through them, an entry per triangle on that edge. With `keys` 1, only each
  // triangle's first key (see KeepsTopology).
  void LinkOf(Id u, int keys, std::vector<std::pair<Id, Id>>& link) const
  {
    link.clear();
    for (const Id t : this->Around[u])
    {
      for (int k = 0; k < keys; ++k)
      {
        const Id key = this->Keys[t][k];
        for (const Id p : this->Tri[t])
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

  static std::size_t Count(const std::vector<std::pair<Id, Id>>& link, std::pair<Id, Id> entry)
  {
    const auto range = std::equal_range(link.begin(), link.end(), entry);
    return static_cast<std::size_t>(range.second - range.first);
  }

  // The link condition for every material surface and pair sheet around u and v, each
  // sheet with a virtual vertex joined to its boundary (the junction curves), and no
  // duplicate triangles. Holds when collapsing edge uv keeps each of them homeomorphic.
  bool KeepsTopology(Id u, const Option& option, Scratch& s) const
  {
    const Id v = option.Keep;
    // Where all triangles around u and v carry the same keys (inside one sheet), the
    // entries of the three keys are alike: one key decides for all.
    const auto& keys = this->Keys[this->Around[u].front()];
    auto sameKeys = [&](Id t) { return this->Keys[t] == keys; };
    const int keyCount = std::all_of(this->Around[u].begin(), this->Around[u].end(), sameKeys) &&
        std::all_of(this->Around[v].begin(), this->Around[v].end(), sameKeys)
      ? 1
      : 3;
    this->LinkOf(u, keyCount, s.LinkU);
    this->LinkOf(v, keyCount, s.LinkV);
    s.Apexes.clear();
    for (const Id t : this->Around[u])
    {
      if (this->Contains(t, v))
      {
        for (int k = 0; k < keyCount; ++k)
        {
          const Id key = this->Keys[t][k];
          for (const Id p : this->Tri[t])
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
      for (const Id t : this->Around[v])
      {
        if (t == n.Triangle || this->Contains(t, u))
        {
          continue;
        }
        std::array<int, 3> theirs{ this->Tri[t][0], this->Tri[t][1], this->Tri[t][2] };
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

  // The sorted materials around p, fixed for the run: a node moves only onto a neighbour
  // holding all of its materials, and every material keeps a fan around each of its
  // nodes, so no node gains or loses one.
  struct MaterialSet
  {
    const Id* First;
    const Id* Last;
    std::size_t Size() const { return static_cast<std::size_t>(this->Last - this->First); }
    bool Includes(MaterialSet o) const
    {
      return std::includes(this->First, this->Last, o.First, o.Last);
    }
  };
  MaterialSet MaterialsOf(Id p) const
  {
    const Id* base = this->NodeMaterials.data();
    return { base + this->NodeMaterialStart[p], base + this->NodeMaterialStart[p + 1] };
  }

  void NumberNodeMaterials()
  {
    const std::size_t n = this->X.size();
    this->NodeMaterialStart.assign(n + 1, 0);
    this->NodeMaterials.clear();
    std::vector<Id> materials;
    for (std::size_t p = 0; p < n; ++p)
    {
      materials.clear();
      for (const Id t : this->Around[p])
      {
        materials.push_back(this->Keys[t][0]);
        materials.push_back(this->Keys[t][1]);
      }
      std::sort(materials.begin(), materials.end());
      materials.erase(std::unique(materials.begin(), materials.end()), materials.end());
      this->NodeMaterials.insert(this->NodeMaterials.end(), materials.begin(), materials.end());
      this->NodeMaterialStart[p + 1] = static_cast<Id>(this->NodeMaterials.size());
    }
  }

  // Neighbours of junction node w whose materials include all of w's (Documentation/Method.md:
  // an edge node has exactly two), among `neighbours` without `skip`.
  int Holding(MaterialSet wMaterials, const std::vector<Id>& neighbours, Id skip) const
  {
    int holding = 0;
    for (const Id x : neighbours)
    {
      holding += x != skip && this->MaterialsOf(x).Includes(wMaterials);
    }
    return holding;
  }

  // Material sets never change, but adjacency does: refuse a step that would turn an
  // edge node of the neighbourhood into a corner or back, so junction curves keep their
  // ends and corners stay corners.
  bool KeepsNodeTypes(Id u, Id v, Scratch& s) const
  {
    this->NeighboursOf(u, s.RingU);
    auto sameType = [](int before, int after) { return (before == 2) == (after == 2); };
    for (const Id w : s.RingU)
    {
      const MaterialSet own = this->MaterialsOf(w);
      if (own.Size() < 3)
      {
        continue;
      }
      this->NeighboursOf(w, s.RingW);
      const int before = this->Holding(own, s.RingW, -1);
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
        after = this->Holding(own, s.RingW, u);
      }
      else
      {
        const bool gainsV = !std::binary_search(s.RingW.begin(), s.RingW.end(), v);
        const bool uHolds = this->MaterialsOf(u).Includes(own);
        const bool vHolds = this->MaterialsOf(v).Includes(own);
        after = before - uHolds + (gainsV && vHolds);
      }
      if (!sameType(before, after))
      {
        return false;
      }
    }
    return true;
  }

  bool KeepsShape(Scratch& s) const
  {
    for (const PlacedTriangle& n : s.Fresh)
    {
      const auto& ids = this->Tri[n.Triangle];
      const V3 a = this->X[ids[0]], b = this->X[ids[1]], c = this->X[ids[2]];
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

  // Every corner of the new triangles strictly inside the settings' bounds.
  bool StaysInBounds(const Scratch& s) const
  {
    const std::array<double, 6>& bounds = this->Settings.Bounds;
    for (const PlacedTriangle& n : s.Fresh)
    {
      for (const V3& corner : n.Corners)
      {
        for (int k = 0; k < 3; ++k)
        {
          const double* axis = &this->Settings.BoundsAxes[3 * k];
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

  static void BoxOf(const PlacedTriangle& n, double margin, double box[6])
  {
    box[0] = std::min({ n.Corners[0][0], n.Corners[1][0], n.Corners[2][0] }) - margin;
    box[1] = std::max({ n.Corners[0][0], n.Corners[1][0], n.Corners[2][0] }) + margin;
    box[2] = std::min({ n.Corners[0][1], n.Corners[1][1], n.Corners[2][1] }) - margin;
    box[3] = std::max({ n.Corners[0][1], n.Corners[1][1], n.Corners[2][1] }) + margin;
    box[4] = std::min({ n.Corners[0][2], n.Corners[1][2], n.Corners[2][2] }) - margin;
    box[5] = std::max({ n.Corners[0][2], n.Corners[1][2], n.Corners[2][2] }) + margin;
  }

  // The union of the triangles' boxes, widened by margin.
  static void RegionOf(
    const std::vector<PlacedTriangle>& triangles, double margin, double region[6])
  {
    std::fill(region, region + 6, Infinity);
    for (int k = 1; k < 6; k += 2)
    {
      region[k] = -Infinity;
    }
    for (const PlacedTriangle& n : triangles)
    {
      double box[6];
      BoxOf(n, margin, box);
      for (int k = 0; k < 3; ++k)
      {
        region[2 * k] = std::min(region[2 * k], box[2 * k]);
        region[2 * k + 1] = std::max(region[2 * k + 1], box[2 * k + 1]);
      }
    }
  }

  // True when no new triangle touches another new one or a current triangle near it
  // (other than those the step replaces). The triangles near the step are gathered once,
  // with their corners and facets, for all the new ones.
  bool StaysApart(Id u, const Option& option, Scratch& s) const
  {
    double region[6]; // empty when only triangles go: then nothing is near
    RegionOf(s.Fresh, this->Tolerance, region);
    s.Near.clear();
    this->Grid.Find(region,
      [&](Id t)
      {
        if (this->Contains(t, u) || (option.Merge && this->Contains(t, option.Keep)))
        {
          return;
        }
        PlacedTriangle near;
        near.Triangle = t;
        for (int k = 0; k < 3; ++k)
        {
          near.Ids[k] = this->Tri[t][k];
          near.Corners[k] = this->X[near.Ids[k]];
        }
        near.Plane = FacetOf(near.Corners);
        s.Near.push_back(near);
      });
    for (std::size_t i = 0; i < s.Fresh.size(); ++i)
    {
      const PlacedTriangle& n = s.Fresh[i];
      double box[6];
      BoxOf(n, this->Tolerance, box);
      for (const PlacedTriangle& near : s.Near)
      {
        if (this->Grid.Overlaps(near.Triangle, box) &&
          FacetsTouch(
            n.Corners, n.Ids, n.Plane, near.Corners, near.Ids, near.Plane, this->Tolerance))
        {
          return false;
        }
      }
      for (std::size_t j = i + 1; j < s.Fresh.size(); ++j)
      {
        if (FacetsTouch(n.Corners, n.Ids, n.Plane, s.Fresh[j].Corners, s.Fresh[j].Ids,
              s.Fresh[j].Plane, this->Tolerance))
        {
          return false;
        }
      }
    }
    return true;
  }

  // Accumulated distance bound of the new triangles: the old bound of the patch plus the
  // distance between the old and new patches, sampled both ways at the moved nodes and at
  // points a sixth of an edge apart on their triangles.
  double PatchError(Id u, const Option& option, const Scratch& s) const
  {
    auto forOld = [&](auto&& visit)
    {
      for (const Id t : this->Around[u])
      {
        visit(t);
      }
      if (option.Merge)
      {
        for (const Id t : this->Around[option.Keep])
        {
          if (!this->Contains(t, u))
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
              p, this->X[this->Tri[t][0]], this->X[this->Tri[t][1]], this->X[this->Tri[t][2]]));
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
    double distance = toNew(this->X[u]);
    if (option.Merge)
    {
      distance = std::max({ distance, toNew(this->X[option.Keep]), toOld(option.Position) });
    }
    forOld(
      [&](Id t)
      {
        const V3 c[3] = { this->X[this->Tri[t][0]], this->X[this->Tri[t][1]],
          this->X[this->Tri[t][2]] };
        distance = std::max(distance, samples(c, toNew));
      });
    for (const PlacedTriangle& n : s.Fresh)
    {
      distance = std::max(distance, samples(n.Corners, toOld));
    }
    return previous + distance;
  }

  // Regions: the connected pieces of each material's surface (MaterialRegions.h); a
  // triangle has one on each side, here in Keys order.
  void NumberRegions(
    const long long* triangles, const long long* materials, const CompressedLists& around)
  {
    const MaterialRegions regions =
      m3c::NumberRegions(this->X.size(), triangles, 3, this->Tri.size(), materials, &around);
    this->Regions.resize(this->Tri.size());
    for (std::size_t t = 0; t < this->Tri.size(); ++t)
    {
      const std::size_t first = 2 * t + (this->OutOfFirst[t] ? 0 : 1);
      const std::size_t second = 2 * t + (this->OutOfFirst[t] ? 1 : 0);
      this->Regions[t] = { static_cast<Id>(regions.OfSide[first]),
        static_cast<Id>(regions.OfSide[second]) };
    }
    this->RegionOpen = regions.Open;
  }

  // The regions' enclosed volumes. Only closed regions are guarded; the volume of an open
  // one means nothing.
  void MeasureRegions()
  {
    this->RegionVolume.assign(this->RegionOpen.size(), 0.0);
    for (std::size_t t = 0; t < this->Tri.size(); ++t)
    {
      const V3 corners[3] = { this->X[this->Tri[t][0]], this->X[this->Tri[t][1]],
        this->X[this->Tri[t][2]] };
      const double volume = this->VolumeUnder(static_cast<Id>(t), corners);
      this->RegionVolume[this->Regions[t][0]] += volume;
      this->RegionVolume[this->Regions[t][1]] -= volume;
    }
    this->RegionInitialVolume = this->RegionVolume;
    for (std::size_t r = 0; r < this->RegionOpen.size(); ++r)
    {
      if (this->RegionOpen[r])
      {
        this->RegionInitialVolume[r] = 0;
      }
    }
  }

  // The signed volume of the cone from VolumeOrigin to triangle t with these corners,
  // counted for the material on t's first side (Keys order): the regions' volumes are
  // sums of these.
  double VolumeUnder(Id t, const V3 corners[3]) const
  {
    const V3 a = corners[0] - this->VolumeOrigin, b = corners[1] - this->VolumeOrigin,
             c = corners[2] - this->VolumeOrigin;
    const double volume = Dot(a, Cross(b, c)) / 6.0;
    return this->OutOfFirst[t] ? volume : -volume;
  }

  // The change of the enclosed volume of each region the step touches, in s.VolumeChanges
  // (sorted by region).
  void RegionChanges(Id u, const Option& option, Scratch& s) const
  {
    s.VolumeChanges.clear();
    auto add = [&](Id t, const V3 corners[3], double sign)
    {
      const double volume = sign * this->VolumeUnder(t, corners);
      s.VolumeChanges.emplace_back(this->Regions[t][0], volume);
      s.VolumeChanges.emplace_back(this->Regions[t][1], -volume);
    };
    auto addOld = [&](Id t)
    {
      const V3 corners[3] = { this->X[this->Tri[t][0]], this->X[this->Tri[t][1]],
        this->X[this->Tri[t][2]] };
      add(t, corners, -1.0);
    };
    for (const Id t : this->Around[u])
    {
      if (this->Contains(t, option.Keep))
      {
        addOld(t);
      }
    }
    for (const PlacedTriangle& n : s.Fresh)
    {
      addOld(n.Triangle);
      add(n.Triangle, n.Corners, 1.0);
    }
    std::sort(s.VolumeChanges.begin(), s.VolumeChanges.end(),
      [](const auto& a, const auto& b) { return a.first < b.first; });
    std::size_t kept = 0;
    for (std::size_t i = 0; i < s.VolumeChanges.size(); ++i)
    {
      if (kept > 0 && s.VolumeChanges[kept - 1].first == s.VolumeChanges[i].first)
      {
        s.VolumeChanges[kept - 1].second += s.VolumeChanges[i].second;
      }
      else
      {
        s.VolumeChanges[kept++] = s.VolumeChanges[i];
      }
    }
    s.VolumeChanges.resize(kept);
  }

  // No closed region may shrink below a tenth of its volume in the input, so that no step
  // flattens a small cavity or piece to nothing (an octahedron that becomes a
  // tetrahedron keeps about a fifth).
  bool KeepsRegions(Id u, const Option& option, Scratch& s) const
  {
    this->RegionChanges(u, option, s);
    return this->KeepVolume(s.VolumeChanges);
  }

  // The regions keep a tenth of their input volume after these changes (see RegionChanges).
  bool KeepVolume(const std::vector<std::pair<Id, double>>& changes) const
  {
    for (const auto& [region, change] : changes)
    {
      const double initial = this->RegionInitialVolume[region];
      if (initial != 0 && (this->RegionVolume[region] + change) / initial < 0.1)
      {
        return false;
      }
    }
    return true;
  }

  // True when some point of the triangles around p was marked in this round.
  bool Near(const LargeArray<int>& marks, Id p) const
  {
    for (const Id t : this->Around[p])
    {
      for (const Id q : this->Tri[t])
      {
        if (marks[q] == this->Round)
        {
          return true;
        }
      }
    }
    return false;
  }

  // The best option of outcome.Node that passes every check against the mesh as it is.
  void Check(Scratch& s, Outcome& outcome) const
  {
    const Id u = outcome.Node;
    outcome.Valid = outcome.Conflict = outcome.Accepted = false;
    // The best option noted when u was costed usually passes; the others are listed only
    // when it does not.
    const bool noted = this->Settings.Method == DecimationMethod::EdgeCollapse;
    if (noted && this->Passes(u, this->Best[u], s, outcome))
    {
      return;
    }
    this->OptionsOf(u, s);
    for (const Option& option : s.Options)
    {
      if ((!noted || option.Keep != this->Best[u].Keep) && this->Passes(u, option, s, outcome))
      {
        return;
      }
    }
  }

  // Runs every check of removing u by `option`; on success, fills the outcome with it.
  bool Passes(Id u, const Option& option, Scratch& s, Outcome& outcome) const
  {
    this->Changed(u, option, s.Fresh);
    if (!this->KeepsTopology(u, option, s) || !this->KeepsNodeTypes(u, option.Keep, s) ||
      !this->KeepsShape(s) || !this->StaysInBounds(s) || !this->KeepsRegions(u, option, s))
    {
      return false;
    }
    double error = 0;
    if (this->Settings.MaximumError < Infinity)
    {
      error = this->PatchError(u, option, s);
      if (!(error <= this->Settings.MaximumError))
      {
        return false;
      }
    }
    if (this->Settings.PreventCrossings && !this->StaysApart(u, option, s))
    {
      return false;
    }
    outcome.Valid = true;
    outcome.Chosen = option;
    outcome.Error = static_cast<float>(error);
    outcome.Removed = static_cast<std::size_t>(std::count_if(this->Around[u].begin(),
      this->Around[u].end(), [&](Id t) { return this->Contains(t, option.Keep); }));
    std::swap(outcome.Fresh, s.Fresh);
    std::swap(outcome.VolumeChanges, s.VolumeChanges);
    return true;
  }

  // Steps of a round are checked against the mesh before the round: a new triangle of a
  // valid step may still touch a new triangle of an earlier one (their points differ).
  bool MeetsEarlierStep(std::size_t step, const std::vector<Outcome>& outcomes, Scratch& s) const
  {
    const std::vector<PlacedTriangle>& mine = outcomes[step].Fresh;
    double region[6]; // empty when only triangles go: then no step is near
    RegionOf(mine, this->Tolerance, region);
    s.Nearby.clear();
    this->RoundGrid.Find(region,
      [&](Id other)
      {
        if (static_cast<std::size_t>(other) < step)
        {
          s.Nearby.push_back(other);
        }
      });
    s.FreshBoxes.resize(mine.size());
    for (std::size_t i = 0; i < mine.size(); ++i)
    {
      BoxOf(mine[i], this->Tolerance, s.FreshBoxes[i].data());
    }
    for (const Id other : s.Nearby)
    {
      for (const PlacedTriangle& m : outcomes[other].Fresh)
      {
        double theirs[6];
        BoxOf(m, 0.0, theirs);
        for (std::size_t i = 0; i < mine.size(); ++i)
        {
          const double* box = s.FreshBoxes[i].data();
          const bool overlap = box[0] <= theirs[1] && theirs[0] <= box[1] && box[2] <= theirs[3] &&
            theirs[2] <= box[3] && box[4] <= theirs[5] && theirs[4] <= box[5];
          if (overlap &&
            FacetsTouch(mine[i].Corners, mine[i].Ids, mine[i].Plane, m.Corners, m.Ids, m.Plane,
              this->Tolerance))
          {
            return true;
          }
        }
      }
    }
    return false;
  }

  // Removes outcome.Node by the chosen option. It changes only the step's locked points
  // and their triangles (boxes included: the next round's grid reads them), so steps of
  // a round may be applied in parallel. The nodes whose cost may change are appended to
  // `touched`.
  void Apply(const Outcome& outcome, std::vector<Id>& touched)
  {
    const Id u = outcome.Node;
    const Option& option = outcome.Chosen;
    const Id v = option.Keep;
    TriangleList& aroundV = this->Around[v];
    for (const Id t : this->Around[u])
    {
      if (this->Contains(t, v))
      {
        this->TriAlive[t] = 0;
        this->UpdateBox(t);
        for (const Id p : this->Tri[t])
        {
          if (p != u)
          {
            auto& list = this->Around[p];
            list.erase(std::find(list.begin(), list.end(), t));
          }
        }
      }
      else
      {
        std::replace(this->Tri[t].begin(), this->Tri[t].end(), u, v);
        aroundV.push_back(t);
      }
    }
    this->Around[u].clear();
    this->Alive[u] = 0;
    if (option.Merge)
    {
      this->Quadrics[v] += this->Quadrics[u];
    }
    this->X[v] = option.Position;
    for (const PlacedTriangle& n : outcome.Fresh)
    {
      this->UpdateBox(n.Triangle);
      this->TriError[n.Triangle] = outcome.Error;
    }
    touched.push_back(v);
    for (const Id t : aroundV)
    {
      for (const Id p : this->Tri[t])
      {
        touched.push_back(p);
      }
    }
  }

  const DecimationSettings Settings;
  LargeArray<V3> X;
  LargeArray<std::array<Id, 3>> Tri;
  LargeArray<std::array<Id, 3>> Keys;
  LargeArray<std::uint8_t> Corner; // corner nodes and locked points: never move
  LargeArray<std::uint8_t> TriAlive, Alive, Stuck;
  int Round = 0;
  LargeArray<int> LockRound;  // the last round in which a step locked the point (see Run)
  LargeArray<int> MovedRound; // the last round in which a merge moved the point
  LargeArray<Option> Best;    // see NodeCost
  LargeArray<float> TriError;
  LargeArray<TriangleList> Around;
  LargeArray<Id> NodeMaterialStart, NodeMaterials; // see MaterialsOf
  LargeArray<Quadric> Quadrics;
  LargeArray<std::uint8_t> OutOfFirst;     // t's normal points out of material Keys[t][0]
  LargeArray<std::array<Id, 2>> Regions;   // see NumberRegions
  std::vector<char> RegionOpen;            // has a border, see NumberRegions
  std::vector<double> RegionVolume;        // enclosed, as now
  std::vector<double> RegionInitialVolume; // as in the input; 0 for open regions
  V3 VolumeOrigin{ 0, 0, 0 };              // near the surface, for fewer cancellations
  LargeArray<FloatBox> Boxes;              // see UpdateBox
  BoxGrid Grid;                            // the live triangles, filled each round
  BoxGrid RoundGrid;             // the valid steps of the round, by their new triangles' region
  std::size_t GridTriangles = 0; // live triangles when the grids were shaped
  double GridBounds[6] = {};     // the points' bounds then
  double GridCellSize = 1;       // and the cell size
  double Tolerance = 0;
  RoundLoop Loop;
};

// The round loop as its phases (see Run): each takes what the ones before it left in
// this->Loop.
DecimatedSurface Decimator::Run()
{
  const auto runStart = std::chrono::steady_clock::now();
  DecimatedSurface result;
  this->ListTrianglesAround();
  this->StartRounds();
  if (this->Loop.Alive > this->Loop.Target)
  {
    this->PrepareMeasures();
  }
  // Adds the time since the last call (or since here) to `part`.
  auto clock = std::chrono::steady_clock::now();
  auto lap = [&clock](double& part)
  {
    part += SecondsSince(clock);
    clock = std::chrono::steady_clock::now();
  };
  result.SetUpSeconds = SecondsSince(runStart);
  for (this->Round = 0; this->Loop.Alive > this->Loop.Target; ++this->Round)
  {
    if (this->Settings.AbortRequested && this->Settings.AbortRequested())
    {
      result.Aborted = true;
      return result;
    }
    result.Rounds = this->Round + 1;
    this->RefillGrid();
    lap(result.GridSeconds);
    this->CostChangedNodes();
    lap(result.CostingSeconds);
    const bool chosen = this->ChooseSteps();
    lap(result.SelectionSeconds);
    if (!chosen)
    {
      if (!this->FreeStuckNodes())
      {
        break;
      }
      continue;
    }
    this->CheckSteps();
    lap(result.CheckSeconds);
    this->FindConflicts();
    lap(result.ConflictSeconds);
    this->AcceptSteps();
    this->ApplySteps();
    this->ReportProgress();
    lap(result.ApplySeconds);
  }
  this->Output(result);
  return result;
}

// Triangles around each point (in increasing triangle order), and the per-point and
// per-triangle flags the rounds keep.
void Decimator::ListTrianglesAround()
{
  const std::size_t numberOfPoints = this->X.size();
  const std::size_t numberOfTriangles = this->Tri.size();
  this->Around = LargeArray<TriangleList>(numberOfPoints);
  for (std::size_t t = 0; t < numberOfTriangles; ++t)
  {
    for (const Id p : this->Tri[t])
    {
      this->Around[p].push_back(static_cast<Id>(t));
    }
  }
  this->NumberNodeMaterials();
  this->Alive.assign(numberOfPoints, 0);
  for (std::size_t p = 0; p < numberOfPoints; ++p)
  {
    this->Alive[p] = !this->Around[p].empty();
  }
  this->TriAlive.assign(numberOfTriangles, 1);
  this->TriError.assign(numberOfTriangles, 0.0f);
  this->Stuck.assign(numberOfPoints, 0);
  this->LockRound.assign(numberOfPoints, -1);
  this->MovedRound.assign(numberOfPoints, -1);
  this->Best.resize(numberOfPoints);
}

// The target, and every node that may move marked for costing.
void Decimator::StartRounds()
{
  const std::size_t numberOfPoints = this->X.size();
  const std::size_t numberOfTriangles = this->Tri.size();
  RoundLoop& loop = this->Loop;
  const double reduction = std::clamp(this->Settings.TargetReduction, 0.0, 1.0);
  loop.Target = static_cast<std::size_t>(
    std::llround((1.0 - reduction) * static_cast<double>(numberOfTriangles)));
  loop.Alive = numberOfTriangles;
  loop.ToRemove = numberOfTriangles - std::min(loop.Target, numberOfTriangles);
  loop.Cost.assign(numberOfPoints, Infinity);
  loop.IsDirty.assign(numberOfPoints, 0);
  for (std::size_t p = 0; p < numberOfPoints; ++p)
  {
    if (this->Alive[p] && !this->Corner[p])
    {
      loop.Dirty.push_back(static_cast<Id>(p));
    }
  }
}

// What the checks and costs measure against: the contact tolerance, the regions' volumes,
// the triangles' boxes and grid, the points' quadrics.
void Decimator::PrepareMeasures()
{
  const std::size_t numberOfPoints = this->X.size();
  const std::size_t numberOfTriangles = this->Tri.size();
  double edges = 0;
  for (const auto& t : this->Tri)
  {
    edges += Norm(this->X[t[1]] - this->X[t[0]]);
  }
  this->Tolerance = 1e-5 * edges / static_cast<double>(numberOfTriangles);
  for (const V3& x : this->X)
  {
    this->VolumeOrigin = this->VolumeOrigin + x;
  }
  this->VolumeOrigin = (1.0 / static_cast<double>(numberOfPoints)) * this->VolumeOrigin;
  this->MeasureRegions();
  if (this->Settings.PreventCrossings)
  {
    this->Boxes.resize(numberOfTriangles);
    for (std::size_t t = 0; t < numberOfTriangles; ++t)
    {
      this->UpdateBox(static_cast<Id>(t));
    }
    this->ShapeGrid(numberOfTriangles);
  }
  if (this->Settings.Method == DecimationMethod::EdgeCollapse)
  {
    this->Quadrics.assign(numberOfPoints, {});
    vtkSMPTools::For(0, static_cast<Id>(numberOfPoints),
      [&](Id first, Id past)
      {
        for (Id p = first; p < past; ++p)
        {
          for (const Id t : this->Around[p])
          {
            const V3 a = this->X[this->Tri[t][0]], b = this->X[this->Tri[t][1]],
                     c = this->X[this->Tri[t][2]];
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
}

// The live triangles in the grid by their boxes now (reshaped when half are gone).
void Decimator::RefillGrid()
{
  if (this->Settings.PreventCrossings)
  {
    if (2 * this->Loop.Alive <= this->GridTriangles)
    {
      this->ShapeGrid(this->Loop.Alive);
    }
    this->Grid.Fill(this->Tri.size(), this->Boxes.data());
  }
}

// The nodes the last round changed (at first, all) costed again.
void Decimator::CostChangedNodes()
{
  RoundLoop& loop = this->Loop;
  // Nodes in id order, which keeps the memory they read close together.
  vtkSMPTools::Sort(loop.Dirty.begin(), loop.Dirty.end());
  vtkSMPTools::For(0, loop.Dirty.size(),
    [&](std::size_t first, std::size_t past)
    {
      Scratch& s = loop.Scratches.Local();
      for (std::size_t i = first; i < past; ++i)
      {
        const double c = this->NodeCost(loop.Dirty[i], s);
        loop.Cost[loop.Dirty[i]] = std::isnan(c) ? Infinity : c;
      }
    });
  for (const Id p : loop.Dirty)
  {
    loop.IsDirty[p] = 0;
  }
  loop.Dirty.clear();
}

// The round's steps: from the cheapest quarter of the nodes, in (cost, id) order, each
// locking the points of the triangles around its node, which no other step may lock.
// Then no two steps change the same triangle or point, and no step moves a point of
// another's new triangles, except for merges whose targets are neighbours (see
// AcceptSteps). False when no node has a step left.
bool Decimator::ChooseSteps()
{
  RoundLoop& loop = this->Loop;
  loop.Candidates.clear();
  for (std::size_t p = 0; p < this->X.size(); ++p)
  {
    if (this->Alive[p] && !this->Stuck[p] && loop.Cost[p] < Infinity)
    {
      loop.Candidates.emplace_back(loop.Cost[p], static_cast<Id>(p));
    }
  }
  if (loop.Candidates.empty())
  {
    return false;
  }
  const std::size_t considered =
    std::min(loop.Candidates.size(), std::max<std::size_t>(1024, loop.Candidates.size() / 4));
  std::nth_element(
    loop.Candidates.begin(), loop.Candidates.begin() + (considered - 1), loop.Candidates.end());
  vtkSMPTools::Sort(loop.Candidates.begin(), loop.Candidates.begin() + considered);
  const std::size_t budget = (loop.Alive - loop.Target + 1) / 2;
  loop.Chosen.clear();
  for (std::size_t i = 0; i < considered && loop.Chosen.size() < budget; ++i)
  {
    const Id u = loop.Candidates[i].second;
    if (!this->Near(this->LockRound, u))
    {
      for (const Id t : this->Around[u])
      {
        for (const Id p : this->Tri[t])
        {
          this->LockRound[p] = this->Round;
        }
      }
      loop.Chosen.push_back(u);
    }
  }
  return true;
}

// With no step left: steps refused earlier may have become possible through changes
// farther away, so the stuck nodes are tried again, at most four times and only after a
// round that applied something. False when the rounds are over.
bool Decimator::FreeStuckNodes()
{
  RoundLoop& loop = this->Loop;
  if (!loop.AppliedSinceReset || loop.Resets == 4)
  {
    return false;
  }
  ++loop.Resets;
  loop.AppliedSinceReset = false;
  std::fill(this->Stuck.begin(), this->Stuck.end(), 0);
  return true;
}

// Each step's best option that passes every check against the mesh before the round, in
// parallel (the steps are checked in node order).
void Decimator::CheckSteps()
{
  RoundLoop& loop = this->Loop;
  loop.Outcomes.resize(loop.Chosen.size());
  loop.ByNode.resize(loop.Chosen.size());
  for (std::size_t i = 0; i < loop.Chosen.size(); ++i)
  {
    loop.Outcomes[i].Node = loop.Chosen[i];
    loop.ByNode[i] = { loop.Chosen[i], static_cast<Id>(i) };
  }
  vtkSMPTools::Sort(loop.ByNode.begin(), loop.ByNode.end());
  vtkSMPTools::For(0, loop.ByNode.size(),
    [&](std::size_t first, std::size_t past)
    {
      Scratch& s = loop.Scratches.Local();
      for (std::size_t i = first; i < past; ++i)
      {
        this->Check(s, loop.Outcomes[loop.ByNode[i].second]);
      }
    });
}

// With the intersection guard: the valid steps whose new triangles touch those of an
// earlier valid step, found through a grid of the steps' regions.
void Decimator::FindConflicts()
{
  if (!this->Settings.PreventCrossings)
  {
    return;
  }
  RoundLoop& loop = this->Loop;
  std::vector<Outcome>& outcomes = loop.Outcomes;
  this->RoundGrid.Shape(this->GridBounds, this->GridCellSize, 2 * outcomes.size() + 1);
  loop.StepRegions.resize(outcomes.size());
  vtkSMPTools::For(0, outcomes.size(),
    [&](std::size_t first, std::size_t past)
    {
      for (std::size_t i = first; i < past; ++i)
      {
        double region[6];
        RegionOf(outcomes[i].Fresh, 0.0, region);
        loop.StepRegions[i] = BoxGrid::Rounded(region, outcomes[i].Valid);
      }
    });
  this->RoundGrid.Fill(outcomes.size(), loop.StepRegions.data());
  vtkSMPTools::For(0, outcomes.size(),
    [&](std::size_t first, std::size_t past)
    {
      Scratch& s = loop.Scratches.Local();
      for (std::size_t i = first; i < past; ++i)
      {
        outcomes[i].Conflict = outcomes[i].Valid && this->MeetsEarlierStep(i, outcomes, s);
      }
    });
}

// In order: a merge is refused next to the target of an earlier one (both change the
// triangles between them), and steps of the round may share a region, whose volume is
// checked as it is after the earlier ones. Steps refused here try again next round; the
// first valid step always passes, so rounds make progress.
void Decimator::AcceptSteps()
{
  RoundLoop& loop = this->Loop;
  for (std::size_t i = 0; i < loop.Outcomes.size() && loop.Alive > loop.Target; ++i)
  {
    Outcome& outcome = loop.Outcomes[i];
    if (!outcome.Valid)
    {
      this->Stuck[outcome.Node] = 1;
      continue;
    }
    const bool merge = outcome.Chosen.Merge;
    if (outcome.Conflict || (merge && this->Near(this->MovedRound, outcome.Chosen.Keep)) ||
      !this->KeepVolume(outcome.VolumeChanges))
    {
      continue;
    }
    if (merge)
    {
      this->MovedRound[outcome.Chosen.Keep] = this->Round;
    }
    for (const auto& [region, change] : outcome.VolumeChanges)
    {
      this->RegionVolume[region] += change;
    }
    loop.Alive -= outcome.Removed;
    outcome.Accepted = true;
    loop.AppliedSinceReset = true;
  }
}

// The accepted steps, in parallel (they change disjoint points and triangles), and the
// nodes they changed marked for costing and freed.
void Decimator::ApplySteps()
{
  RoundLoop& loop = this->Loop;
  vtkSMPTools::For(0, loop.Outcomes.size(),
    [&](std::size_t first, std::size_t past)
    {
      std::vector<Id>& mine = loop.Touched.Local();
      for (std::size_t i = first; i < past; ++i)
      {
        if (loop.Outcomes[i].Accepted)
        {
          this->Apply(loop.Outcomes[i], mine);
        }
      }
    });
  for (std::vector<Id>& list : loop.Touched)
  {
    for (const Id p : list)
    {
      if (this->Alive[p])
      {
        this->Stuck[p] = 0;
        if (!loop.IsDirty[p] && !this->Corner[p])
        {
          loop.IsDirty[p] = 1;
          loop.Dirty.push_back(p);
        }
      }
    }
    list.clear();
  }
}

void Decimator::ReportProgress() const
{
  const RoundLoop& loop = this->Loop;
  if (this->Settings.Progress && loop.ToRemove > 0)
  {
    this->Settings.Progress(
      static_cast<double>(this->Tri.size() - loop.Alive) / static_cast<double>(loop.ToRemove));
  }
}

// The surviving points and triangles, in input order.
void Decimator::Output(DecimatedSurface& result) const
{
  LargeArray<long long> newId(this->X.size(), -1);
  for (std::size_t p = 0; p < this->X.size(); ++p)
  {
    if (this->Alive[p])
    {
      newId[p] = static_cast<long long>(result.KeptPoints.size());
      result.KeptPoints.push_back(static_cast<long long>(p));
      result.Points.insert(result.Points.end(), { this->X[p][0], this->X[p][1], this->X[p][2] });
    }
  }
  for (std::size_t t = 0; t < this->Tri.size(); ++t)
  {
    if (this->TriAlive[t])
    {
      result.KeptTriangles.push_back(static_cast<long long>(t));
      for (const Id p : this->Tri[t])
      {
        result.Triangles.push_back(newId[p]);
      }
    }
  }
}
}

DecimatedSurface DecimateSurface(const double* points, std::size_t numberOfPoints,
  const long long* triangles, std::size_t numberOfTriangles, const long long* materials,
  const DecimationSettings& settings)
{
  const auto start = std::chrono::steady_clock::now();
  Decimator decimator(points, numberOfPoints, triangles, numberOfTriangles, materials, settings);
  const double prepared = SecondsSince(start);
  DecimatedSurface result = decimator.Run();
  result.SetUpSeconds += prepared;
  return result;
}
}
