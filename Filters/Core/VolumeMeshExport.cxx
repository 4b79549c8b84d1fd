#include "VolumeMeshExport.h"

#include "DisjointSets.h"
#include "MaterialClosure.h"
#include "Vector3.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <tuple>

namespace m3c
{
namespace
{
using Vec3 = Vector3;

constexpr double Infinity = std::numeric_limits<double>::infinity();
constexpr double Pi = 3.14159265358979323846;

// The triangles seen from their labels: side 2t + k is triangle t seen from its label
// BoundaryLabels[2t + k], with its corners ordered outward of that label (as stored for
// component 0, reversed for component 1).
struct Sides
{
  const double* Points;
  const long long* Triangles;
  const long long* Labels;

  long long LabelOf(std::size_t side) const { return this->Labels[side]; }

  std::array<long long, 3> OutwardIds(std::size_t side) const
  {
    const long long* ids = this->Triangles + 3 * (side / 2);
    return side % 2 == 0 ? std::array<long long, 3>{ ids[0], ids[1], ids[2] }
                         : std::array<long long, 3>{ ids[0], ids[2], ids[1] };
  }

  Vec3 Point(long long id) const { return Load(this->Points + 3 * id); }

  std::array<Vec3, 3> OutwardCorners(std::size_t side) const
  {
    const std::array<long long, 3> ids = this->OutwardIds(side);
    return { this->Point(ids[0]), this->Point(ids[1]), this->Point(ids[2]) };
  }

  // Twice the area, pointing out of the side's label.
  Vec3 OutwardAreaVector(std::size_t side) const
  {
    const std::array<Vec3, 3> c = this->OutwardCorners(side);
    return Cross(c[1] - c[0], c[2] - c[0]);
  }
};

// One side's use of an edge, for grouping the sides of a label around each edge.
struct EdgeUse
{
  long long Label;
  long long Low;
  long long High;
  std::size_t Side;

  bool operator<(const EdgeUse& other) const
  {
    return std::tie(this->Label, this->Low, this->High, this->Side) <
      std::tie(other.Label, other.Low, other.High, other.Side);
  }
};

// Joins the sides of one label around the edge (low, high) that bound the same region:
// sorted by angle about the edge, each side whose label lies counter-clockwise of it is
// joined with the next. The sides must alternate; when rounding makes them not (nearly
// coincident triangles), nothing is joined and the sides are marked unsure.
void PairAroundEdge(const Sides& sides, const EdgeUse* uses, std::size_t count,
  DisjointSets& shells, std::vector<char>& unsure)
{
  if (count == 2)
  {
    shells.Join(uses[0].Side, uses[1].Side);
    return;
  }
  const Vec3 low = sides.Point(uses[0].Low);
  Vec3 axis = sides.Point(uses[0].High) - low;
  const double length = Norm(axis);
  if (!(length > 0.0))
  {
    for (std::size_t i = 0; i < count; ++i)
    {
      unsure[uses[i].Side] = 1; // coincident points: no angle to sort by
    }
    return;
  }
  axis = (1.0 / length) * axis;
  struct Spoke
  {
    double Angle;
    bool LabelCounterClockwise;
    std::size_t Side;
  };
  std::vector<Spoke> spokes;
  Vec3 reference{};
  Vec3 referenceNormal{};
  for (std::size_t i = 0; i < count; ++i)
  {
    const std::size_t side = uses[i].Side;
    const std::array<long long, 3> ids = sides.OutwardIds(side);
    long long apex = ids[0];
    for (const long long id : ids)
    {
      if (id != uses[i].Low && id != uses[i].High)
      {
        apex = id;
      }
    }
    const Vec3 toApex = sides.Point(apex) - low;
    const Vec3 spoke = toApex - Dot(toApex, axis) * axis;
    if (i == 0)
    {
      reference = spoke;
      referenceNormal = Cross(axis, spoke);
    }
    // The label lies on the side opposite its outward normal.
    const bool counterClockwise = Dot(sides.OutwardAreaVector(side), Cross(axis, spoke)) < 0.0;
    spokes.push_back(
      { std::atan2(Dot(spoke, referenceNormal), Dot(spoke, reference)), counterClockwise, side });
  }
  std::sort(
    spokes.begin(), spokes.end(), [](const Spoke& a, const Spoke& b) { return a.Angle < b.Angle; });
  bool alternating = true;
  for (std::size_t i = 0; i < count; ++i)
  {
    alternating = alternating &&
      spokes[i].LabelCounterClockwise != spokes[(i + 1) % count].LabelCounterClockwise;
  }
  for (std::size_t i = 0; i < count; ++i)
  {
    if (!alternating)
    {
      unsure[spokes[i].Side] = 1;
    }
    else if (spokes[i].LabelCounterClockwise)
    {
      shells.Join(spokes[i].Side, spokes[(i + 1) % count].Side);
    }
  }
}

// A uniform grid over the triangles' bounding boxes, for the nearest hit along a ray.
class TriangleGrid
{
public:
  TriangleGrid(const Sides& sides, std::size_t numTriangles)
    : Surface(sides)
  {
    Vec3 low = { Infinity, Infinity, Infinity };
    Vec3 high = { -Infinity, -Infinity, -Infinity };
    for (std::size_t i = 0; i < 3 * numTriangles; ++i)
    {
      const Vec3 p = sides.Point(sides.Triangles[i]);
      for (int axis = 0; axis < 3; ++axis)
      {
        low[axis] = std::min(low[axis], p[axis]);
        high[axis] = std::max(high[axis], p[axis]);
      }
    }
    this->Diagonal = Norm(high - low);
    // Padding keeps points on the box faces inside the first and last cells.
    const double pad = 1e-9 * this->Diagonal + 1e-300;
    const double cells = static_cast<double>(std::max<std::size_t>(numTriangles, 1));
    Vec3 extent{};
    double volume = 1.0;
    for (int axis = 0; axis < 3; ++axis)
    {
      low[axis] -= pad;
      high[axis] += pad;
      extent[axis] = high[axis] - low[axis];
      volume *= extent[axis];
    }
    const double step = std::max(std::cbrt(volume / cells), this->Diagonal / (4.0 * cells));
    for (int axis = 0; axis < 3; ++axis)
    {
      this->Dims[axis] = static_cast<int>(std::clamp(std::ceil(extent[axis] / step), 1.0, 1024.0));
      this->CellSize[axis] = extent[axis] / this->Dims[axis];
    }
    this->Low = low;
    this->High = high;

    std::vector<std::array<int, 6>> ranges(numTriangles);
    std::vector<std::size_t> counts(this->CellCount() + 1, 0);
    for (std::size_t t = 0; t < numTriangles; ++t)
    {
      ranges[t] = this->CellRange(t, pad);
      this->ForCells(ranges[t], [&](std::size_t cell) { ++counts[cell + 1]; });
    }
    std::partial_sum(counts.begin(), counts.end(), counts.begin());
    this->CellStart = counts;
    this->CellTriangles.resize(counts.back());
    for (std::size_t t = 0; t < numTriangles; ++t)
    {
      this->ForCells(ranges[t], [&](std::size_t cell) { this->CellTriangles[counts[cell]++] = t; });
    }
  }

  double GetDiagonal() const { return this->Diagonal; }

  /// Distance from origin along the unit direction to the nearest triangle other than
  /// `skip`; +inf when there is none.
  double NearestHit(const Vec3& origin, const Vec3& direction, std::size_t skip) const
  {
    double nearest = Infinity;
    this->Walk(origin, direction,
      [&](const std::size_t* first, const std::size_t* last, double, double cellExit)
      {
        for (const std::size_t* t = first; t != last; ++t)
        {
          if (*t != skip)
          {
            nearest = std::min(nearest, this->HitDistance(origin, direction, *t));
          }
        }
        // Hits beyond this cell may still be beaten by triangles of the next cells.
        return nearest > cellExit;
      });
    return nearest;
  }

  /// Winding number of the label's surface around p, as exits minus entries of the ray
  /// from p along the unit direction through the triangles bounding the label. Sets
  /// `reliable` to false when the ray passes too near an edge, a corner or a triangle's
  /// plane (or p too near the surface) for the count to be trusted.
  int SignedCrossings(const Vec3& p, const Vec3& direction, long long label, bool& reliable) const
  {
    int winding = 0;
    reliable = true;
    this->Walk(p, direction,
      [&](const std::size_t* first, const std::size_t* last, double cellEnter, double cellExit)
      {
        for (const std::size_t* t = first; t != last && reliable; ++t)
        {
          const long long* pair = this->Surface.Labels + 2 * *t;
          if (pair[0] != label && pair[1] != label)
          {
            continue;
          }
          double along = 0.0;
          const int crossing = this->Crossing(p, direction, *t, along, reliable);
          // A triangle in several cells counts in the one that holds the crossing.
          if (crossing != 0 && along >= cellEnter && along < cellExit)
          {
            winding += pair[0] == label ? crossing : -crossing;
          }
        }
        return reliable;
      });
    return winding;
  }

private:
  // Visits the cells the ray from origin crosses, in order, with their triangles and the
  // ray parameters where it enters and leaves each, while visit() returns true.
  template <typename Visit>
  void Walk(const Vec3& origin, const Vec3& direction, Visit visit) const
  {
    double enter = 0.0;
    double leave = Infinity;
    if (!ClipToBox(origin, direction, this->Low, this->High, enter, leave))
    {
      return;
    }
    int cell[3];
    int step[3];
    double next[3];
    double delta[3];
    const Vec3 start = origin + enter * direction;
    for (int axis = 0; axis < 3; ++axis)
    {
      cell[axis] =
        std::clamp(static_cast<int>((start[axis] - this->Low[axis]) / this->CellSize[axis]), 0,
          this->Dims[axis] - 1);
      step[axis] = direction[axis] > 0.0 ? 1 : -1;
      if (direction[axis] == 0.0)
      {
        next[axis] = Infinity;
        delta[axis] = Infinity;
        continue;
      }
      const double boundary =
        this->Low[axis] + (cell[axis] + (direction[axis] > 0.0 ? 1 : 0)) * this->CellSize[axis];
      next[axis] = (boundary - origin[axis]) / direction[axis];
      delta[axis] = this->CellSize[axis] / std::fabs(direction[axis]);
    }
    double cellEnter = enter;
    while (true)
    {
      const int axis =
        next[0] <= next[1] ? (next[0] <= next[2] ? 0 : 2) : (next[1] <= next[2] ? 1 : 2);
      const bool last = next[axis] > leave || cell[axis] + step[axis] < 0 ||
        cell[axis] + step[axis] >= this->Dims[axis];
      // The last cell reaches to infinity, so nothing at its far end is lost to rounding.
      const double cellExit = last ? Infinity : next[axis];
      const std::size_t index = this->CellIndex(cell[0], cell[1], cell[2]);
      const std::size_t* triangles = this->CellTriangles.data();
      if (!visit(triangles + this->CellStart[index], triangles + this->CellStart[index + 1],
            cellEnter, cellExit) ||
        last)
      {
        return;
      }
      cellEnter = cellExit;
      cell[axis] += step[axis];
      next[axis] += delta[axis];
    }
  }

  // Where the ray meets triangle t's plane (Moeller-Trumbore): barycentric u, v and the
  // distance along the ray; Parallel when the ray runs (nearly) parallel to the plane.
  struct PlaneHit
  {
    bool Parallel;
    double Determinant; // negative when the ray runs along the stored normal
    double U;
    double V;
    double Along;
  };

  PlaneHit HitPlane(const Vec3& origin, const Vec3& direction, std::size_t t) const
  {
    const Vec3 a = this->Surface.Point(this->Surface.Triangles[3 * t]);
    const Vec3 edge1 = this->Surface.Point(this->Surface.Triangles[3 * t + 1]) - a;
    const Vec3 edge2 = this->Surface.Point(this->Surface.Triangles[3 * t + 2]) - a;
    const Vec3 q = Cross(direction, edge2);
    const double determinant = Dot(edge1, q);
    if (std::fabs(determinant) <= 1e-12 * Norm(edge1) * Norm(edge2))
    {
      return { true, determinant, 0.0, 0.0, 0.0 };
    }
    const double inverse = 1.0 / determinant;
    const Vec3 s = origin - a;
    const Vec3 r = Cross(s, edge1);
    return { false, determinant, Dot(s, q) * inverse, Dot(direction, r) * inverse,
      Dot(edge2, r) * inverse };
  }

  // Where the ray enters triangle t's bounding box grown by the tolerance; +inf if not.
  double BoxEntry(const Vec3& origin, const Vec3& direction, std::size_t t) const
  {
    Vec3 low = { Infinity, Infinity, Infinity };
    Vec3 high = { -Infinity, -Infinity, -Infinity };
    for (int k = 0; k < 3; ++k)
    {
      const Vec3 corner = this->Surface.Point(this->Surface.Triangles[3 * t + k]);
      for (int axis = 0; axis < 3; ++axis)
      {
        low[axis] = std::min(low[axis], corner[axis] - Tolerance * this->Diagonal);
        high[axis] = std::max(high[axis], corner[axis] + Tolerance * this->Diagonal);
      }
    }
    double enter = 0.0;
    double leave = Infinity;
    return ClipToBox(origin, direction, low, high, enter, leave) ? enter : Infinity;
  }

  // +1 when the ray from p leaves triangle t's component-0 side through it (along the
  // stored normal), -1 when it enters it, 0 when it misses; `along` is the distance.
  // Clears `reliable` for a hit within the tolerance of an edge, a corner or the plane,
  // or at p itself.
  int Crossing(
    const Vec3& p, const Vec3& direction, std::size_t t, double& along, bool& reliable) const
  {
    const PlaneHit hit = this->HitPlane(p, direction, t);
    if (hit.Parallel)
    {
      // Harmless unless the ray runs in the triangle's plane near it.
      reliable = !std::isfinite(this->BoxEntry(p, direction, t));
      return 0;
    }
    along = hit.Along;
    const double w = 1.0 - hit.U - hit.V;
    const double nearPlane = Tolerance * this->Diagonal;
    if (hit.U < -Tolerance || hit.V < -Tolerance || w < -Tolerance || along < -nearPlane)
    {
      return 0; // clearly beside the triangle, or behind p
    }
    if (hit.U <= Tolerance || hit.V <= Tolerance || w <= Tolerance || along <= nearPlane)
    {
      reliable = false;
      return 0;
    }
    return hit.Determinant < 0.0 ? 1 : -1;
  }

  static bool ClipToBox(const Vec3& origin, const Vec3& direction, const Vec3& low,
    const Vec3& high, double& enter, double& leave)
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      if (direction[axis] == 0.0)
      {
        if (origin[axis] < low[axis] || origin[axis] > high[axis])
        {
          return false;
        }
        continue;
      }
      double a = (low[axis] - origin[axis]) / direction[axis];
      double b = (high[axis] - origin[axis]) / direction[axis];
      if (a > b)
      {
        std::swap(a, b);
      }
      enter = std::max(enter, a);
      leave = std::min(leave, b);
    }
    return enter <= leave;
  }

  // Conservative: a ray through an edge or corner counts as a hit (tolerance on the
  // barycentric coordinates), and a triangle parallel to the ray counts as hit where the
  // ray enters its bounding box. A hit reported too near only shortens the free segment
  // the seed is taken from; a missed one could put the seed in another region.
  double HitDistance(const Vec3& origin, const Vec3& direction, std::size_t t) const
  {
    const PlaneHit hit = this->HitPlane(origin, direction, t);
    if (hit.Parallel)
    {
      return this->BoxEntry(origin, direction, t);
    }
    if (hit.U < -Tolerance || hit.V < -Tolerance || hit.U + hit.V > 1.0 + Tolerance ||
      hit.Along < -Tolerance * this->Diagonal)
    {
      return Infinity;
    }
    return std::max(hit.Along, 0.0);
  }

  std::array<int, 6> CellRange(std::size_t t, double pad) const
  {
    std::array<int, 6> range{};
    for (int axis = 0; axis < 3; ++axis)
    {
      double low = Infinity;
      double high = -Infinity;
      for (int k = 0; k < 3; ++k)
      {
        const double x = this->Surface.Points[3 * this->Surface.Triangles[3 * t + k] + axis];
        low = std::min(low, x);
        high = std::max(high, x);
      }
      auto cellOf = [&](double x)
      {
        return std::clamp(
          static_cast<int>((x - this->Low[axis]) / this->CellSize[axis]), 0, this->Dims[axis] - 1);
      };
      range[axis] = cellOf(low - pad);
      range[axis + 3] = cellOf(high + pad);
    }
    return range;
  }

  template <typename Visit>
  void ForCells(const std::array<int, 6>& range, Visit visit) const
  {
    for (int k = range[2]; k <= range[5]; ++k)
    {
      for (int j = range[1]; j <= range[4]; ++j)
      {
        for (int i = range[0]; i <= range[3]; ++i)
        {
          visit(this->CellIndex(i, j, k));
        }
      }
    }
  }

  std::size_t CellIndex(int i, int j, int k) const
  {
    return (static_cast<std::size_t>(k) * this->Dims[1] + j) * this->Dims[0] + i;
  }

  std::size_t CellCount() const
  {
    return static_cast<std::size_t>(this->Dims[0]) * this->Dims[1] * this->Dims[2];
  }

  // Relative: of barycentric coordinates, and (times Diagonal) of distances.
  static constexpr double Tolerance = 1e-9;

  const Sides& Surface;
  Vec3 Low{};
  Vec3 High{};
  Vec3 CellSize{};
  int Dims[3] = { 1, 1, 1 };
  double Diagonal = 0.0;
  std::vector<std::size_t> CellStart;
  std::vector<std::size_t> CellTriangles;
};

// Generalized winding number of the outward-oriented sides around p (solid angles of
// van Oosterom and Strackee): an integer for a closed set of sides, whatever p's
// distance to them, so 0.5 away from the expected value is a clear failure.
double WindingNumber(const Sides& sides, const std::vector<std::size_t>& of, const Vec3& p)
{
  double total = 0.0;
  for (const std::size_t side : of)
  {
    const std::array<Vec3, 3> c = sides.OutwardCorners(side);
    const Vec3 a = c[0] - p;
    const Vec3 b = c[1] - p;
    const Vec3 d = c[2] - p;
    const double la = Norm(a);
    const double lb = Norm(b);
    const double ld = Norm(d);
    const double numerator = Dot(a, Cross(b, d));
    const double denominator = la * lb * ld + Dot(a, b) * ld + Dot(a, d) * lb + Dot(b, d) * la;
    total += 2.0 * std::atan2(numerator, denominator);
  }
  return total / (4.0 * Pi);
}

// Winding number of a label's whole surface around p: from signed crossings of rays
// through the grid (local work, where solid angles would visit every side of the label
// for every seed), along the first of a few skew directions that counts reliably; from
// solid angles over all of the label's sides when none does.
double LabelWindingNumber(const Sides& sides, const TriangleGrid& grid, long long label,
  const std::vector<std::size_t>& labelSides, const Vec3& p)
{
  const Vec3 directions[] = { { 0.5773, 0.6011, 0.5529 }, { -0.3119, 0.8017, -0.5099 },
    { 0.7071, -0.1523, -0.6906 }, { -0.9129, -0.2887, 0.2887 } };
  for (const Vec3& direction : directions)
  {
    bool reliable = true;
    const int winding =
      grid.SignedCrossings(p, (1.0 / Norm(direction)) * direction, label, reliable);
    if (reliable)
    {
      return winding;
    }
  }
  return WindingNumber(sides, labelSides, p);
}

// The sides of one label that bound one region from one side: a shell.
struct Shell
{
  long long Label;
  std::vector<std::size_t> Sides; // ascending
  bool Unsure = false;            // joined without the angular pairing (see PairAroundEdge)
};

// Casts rays into the region from the shell's triangles, largest first, and returns the
// confirmed midpoint with the most clearance from the first batch that has one.
bool SeedShell(const Sides& sides, const TriangleGrid& grid, const Shell& shell,
  const std::vector<std::size_t>& labelSides, double expectedLabelWinding, RegionSeed& seed)
{
  std::vector<std::pair<double, std::size_t>> bySize;
  for (const std::size_t side : shell.Sides)
  {
    const double area = Norm(sides.OutwardAreaVector(side));
    if (area > 0.0)
    {
      bySize.emplace_back(-area, side);
    }
  }
  std::sort(bySize.begin(), bySize.end());
  constexpr std::size_t batchSize = 8;
  const double shortest = 1e-9 * grid.GetDiagonal();
  for (std::size_t first = 0; first < bySize.size(); first += batchSize)
  {
    std::vector<RegionSeed> candidates;
    for (std::size_t k = first; k < std::min(first + batchSize, bySize.size()); ++k)
    {
      const std::size_t side = bySize[k].second;
      const Vec3 areaVector = sides.OutwardAreaVector(side);
      const Vec3 inward = (-1.0 / Norm(areaVector)) * areaVector;
      const std::array<Vec3, 3> c = sides.OutwardCorners(side);
      const Vec3 centroid = (1.0 / 3.0) * (c[0] + c[1] + c[2]);
      const double hit = grid.NearestHit(centroid, inward, side / 2);
      if (std::isfinite(hit) && hit > shortest)
      {
        const Vec3 point = centroid + (0.5 * hit) * inward;
        candidates.push_back({ shell.Label, { point[0], point[1], point[2] }, 0.5 * hit });
      }
    }
    std::sort(candidates.begin(), candidates.end(),
      [](const RegionSeed& a, const RegionSeed& b) { return a.clearance > b.clearance; });
    for (const RegionSeed& candidate : candidates)
    {
      const Vec3 p = { candidate.point[0], candidate.point[1], candidate.point[2] };
      if (std::fabs(LabelWindingNumber(sides, grid, shell.Label, labelSides, p) -
            expectedLabelWinding) < 0.5 &&
        (shell.Unsure || std::fabs(WindingNumber(sides, shell.Sides, p) - 1.0) < 0.5))
      {
        seed = candidate;
        return true;
      }
    }
  }
  return false;
}

void CheckInput(const double* points, std::size_t numPoints, const long long* triangles,
  std::size_t numTriangles, const long long* boundaryLabels, long long background)
{
  if (numTriangles > 0 && (!points || !triangles || !boundaryLabels))
  {
    throw std::invalid_argument("null input array");
  }
  constexpr long long largestAttribute = 1LL << 53;
  std::vector<std::array<long long, 3>> sorted(numTriangles);
  bool haveMaterial = false;
  for (std::size_t t = 0; t < numTriangles; ++t)
  {
    const long long* ids = triangles + 3 * t;
    for (int k = 0; k < 3; ++k)
    {
      if (ids[k] < 0 || static_cast<std::size_t>(ids[k]) >= numPoints)
      {
        throw std::invalid_argument("triangle " + std::to_string(t) + " uses point " +
          std::to_string(ids[k]) + ", outside [0, " + std::to_string(numPoints) + ")");
      }
    }
    if (ids[0] == ids[1] || ids[1] == ids[2] || ids[0] == ids[2])
    {
      throw std::invalid_argument("triangle " + std::to_string(t) + " repeats a point");
    }
    const long long* pair = boundaryLabels + 2 * t;
    if (pair[0] == pair[1])
    {
      throw std::invalid_argument("triangle " + std::to_string(t) + " has label " +
        std::to_string(pair[0]) + " on both sides");
    }
    for (int k = 0; k < 2; ++k)
    {
      if (pair[k] != background && (pair[k] > largestAttribute || pair[k] < -largestAttribute))
      {
        throw std::invalid_argument("label " + std::to_string(pair[k]) +
          " cannot be a TetGen region attribute exactly (|label| > 2^53)");
      }
      haveMaterial = haveMaterial || pair[k] != background;
    }
    sorted[t] = { ids[0], ids[1], ids[2] };
    std::sort(sorted[t].begin(), sorted[t].end());
  }
  if (!haveMaterial)
  {
    throw std::invalid_argument("the surface bounds no material other than the background");
  }
  std::sort(sorted.begin(), sorted.end());
  const auto twice = std::adjacent_find(sorted.begin(), sorted.end());
  if (twice != sorted.end())
  {
    throw std::invalid_argument("the triangle of points " + std::to_string((*twice)[0]) + ", " +
      std::to_string((*twice)[1]) + ", " + std::to_string((*twice)[2]) + " is listed twice");
  }
  for (const auto& labelAndCount :
    CountUnmatchedEdges(triangles, 3, numTriangles, boundaryLabels, background))
  {
    if (labelAndCount.second != 0)
    {
      throw std::invalid_argument("the surface of material " + std::to_string(labelAndCount.first) +
        " is not closed (" + std::to_string(labelAndCount.second) +
        " unmatched edges); a volume mesh needs every material closed");
    }
  }
}

// The shells of every label, sorted by label and then by their first side.
std::vector<Shell> FindShells(const Sides& sides, std::size_t numTriangles)
{
  const std::size_t numSides = 2 * numTriangles;
  std::vector<EdgeUse> uses;
  uses.reserve(3 * numSides);
  for (std::size_t side = 0; side < numSides; ++side)
  {
    const std::array<long long, 3> ids = sides.OutwardIds(side);
    for (int k = 0; k < 3; ++k)
    {
      const long long a = ids[k];
      const long long b = ids[(k + 1) % 3];
      uses.push_back({ sides.LabelOf(side), std::min(a, b), std::max(a, b), side });
    }
  }
  std::sort(uses.begin(), uses.end());
  DisjointSets shells(numSides);
  std::vector<char> unsure(numSides, 0);
  for (std::size_t begin = 0; begin < uses.size();)
  {
    std::size_t end = begin + 1;
    while (end < uses.size() && uses[end].Label == uses[begin].Label &&
      uses[end].Low == uses[begin].Low && uses[end].High == uses[begin].High)
    {
      ++end;
    }
    PairAroundEdge(sides, uses.data() + begin, end - begin, shells, unsure);
    begin = end;
  }
  // Roots are the smallest side of each set, so shells come out in order of first side.
  std::vector<Shell> result;
  std::vector<std::size_t> shellOfRoot(numSides, std::numeric_limits<std::size_t>::max());
  for (std::size_t side = 0; side < numSides; ++side)
  {
    const std::size_t root = shells.Root(side);
    if (shellOfRoot[root] == std::numeric_limits<std::size_t>::max())
    {
      shellOfRoot[root] = result.size();
      result.push_back({ sides.LabelOf(side), {}, false });
    }
    Shell& shell = result[shellOfRoot[root]];
    shell.Sides.push_back(side);
    shell.Unsure = shell.Unsure || unsure[side];
  }
  std::stable_sort(
    result.begin(), result.end(), [](const Shell& a, const Shell& b) { return a.Label < b.Label; });
  return result;
}

// Volume enclosed by a shell, outward of its label; positive for the outer shell of a
// region, negative for the shell of a cavity in it.
double EnclosedVolume(const Sides& sides, const Shell& shell, const Vec3& centre)
{
  double sixTimesVolume = 0.0;
  for (const std::size_t side : shell.Sides)
  {
    const std::array<Vec3, 3> c = sides.OutwardCorners(side);
    sixTimesVolume += Dot(c[0] - centre, Cross(c[1] - centre, c[2] - centre));
  }
  return sixTimesVolume / 6.0;
}

std::string Number(double value)
{
  char text[32];
  std::snprintf(text, sizeof(text), "%.17g", value);
  return text;
}

// Points and seeds with every digit a double needs, so a reader gets them back exactly.
void WriteCoordinates(std::ostream& out, const double* p)
{
  out << Number(p[0]) << ' ' << Number(p[1]) << ' ' << Number(p[2]);
}

void WriteMarkerTable(const PiecewiseLinearComplex& complex, std::ostream& out)
{
  out << "# facet marker = material pair (BoundaryLabels component 0, component 1);"
         " background label "
      << complex.background << "\n";
  for (const InterfaceMarker& pair : complex.interfaces)
  {
    out << "#   marker " << pair.marker << ": " << pair.label0 << ' ' << pair.label1 << "\n";
  }
}
}

const InterfaceMarker* PiecewiseLinearComplex::InterfaceOf(int marker) const
{
  if (marker < 1 || static_cast<std::size_t>(marker) > this->interfaces.size())
  {
    return nullptr;
  }
  return &this->interfaces[static_cast<std::size_t>(marker) - 1];
}

PiecewiseLinearComplex BuildPiecewiseLinearComplex(const double* points, std::size_t numPoints,
  const long long* triangles, std::size_t numTriangles, const long long* boundaryLabels,
  long long background)
{
  CheckInput(points, numPoints, triangles, numTriangles, boundaryLabels, background);
  PiecewiseLinearComplex complex;
  complex.background = background;

  // Facets: the used points in their order, and one marker per distinct pair.
  std::vector<long long> newId(numPoints, -1);
  for (std::size_t i = 0; i < 3 * numTriangles; ++i)
  {
    newId[triangles[i]] = 0;
  }
  long long used = 0;
  for (std::size_t id = 0; id < numPoints; ++id)
  {
    if (newId[id] == 0)
    {
      newId[id] = used++;
      complex.points.insert(complex.points.end(), points + 3 * id, points + 3 * id + 3);
    }
  }
  complex.triangles.resize(3 * numTriangles);
  std::vector<std::pair<long long, long long>> pairs(numTriangles);
  for (std::size_t t = 0; t < numTriangles; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      complex.triangles[3 * t + k] = newId[triangles[3 * t + k]];
    }
    pairs[t] = { boundaryLabels[2 * t], boundaryLabels[2 * t + 1] };
  }
  std::vector<std::pair<long long, long long>> distinct = pairs;
  std::sort(distinct.begin(), distinct.end());
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  if (distinct.size() >= static_cast<std::size_t>(std::numeric_limits<int>::max()))
  {
    throw std::invalid_argument("too many material pairs for int facet markers");
  }
  for (std::size_t i = 0; i < distinct.size(); ++i)
  {
    complex.interfaces.push_back(
      { distinct[i].first, distinct[i].second, static_cast<int>(i + 1) });
  }
  complex.facetMarkers.resize(numTriangles);
  for (std::size_t t = 0; t < numTriangles; ++t)
  {
    complex.facetMarkers[t] = static_cast<int>(
      std::lower_bound(distinct.begin(), distinct.end(), pairs[t]) - distinct.begin() + 1);
  }

  // Seeds and holes, from the outer shells of the regions.
  const Sides sides{ complex.points.data(), complex.triangles.data(), boundaryLabels };
  const TriangleGrid grid(sides, numTriangles);
  Vec3 centre = { 0.0, 0.0, 0.0 };
  for (std::size_t i = 0; i < complex.points.size(); ++i)
  {
    centre[i % 3] += complex.points[i] / static_cast<double>(used);
  }
  const std::vector<Shell> shells = FindShells(sides, numTriangles);
  for (std::size_t first = 0; first < shells.size();)
  {
    const long long label = shells[first].Label;
    std::size_t end = first;
    std::vector<std::size_t> labelSides;
    for (; end < shells.size() && shells[end].Label == label; ++end)
    {
      labelSides.insert(labelSides.end(), shells[end].Sides.begin(), shells[end].Sides.end());
    }
    const bool isBackground = label == background;
    for (std::size_t s = first; s < end; ++s)
    {
      const Shell& shell = shells[s];
      if (!shell.Unsure && !(EnclosedVolume(sides, shell, centre) > 0.0))
      {
        continue; // the shell of a cavity, or (background) the outside of everything
      }
      RegionSeed seed{};
      // The background's sides wind -1 around the materials and 0 in the background.
      if (SeedShell(sides, grid, shell, labelSides, isBackground ? 0.0 : 1.0, seed))
      {
        (isBackground ? complex.holes : complex.regions).push_back(seed);
      }
      else if (!shell.Unsure)
      {
        const std::array<Vec3, 3> at = sides.OutwardCorners(shell.Sides.front());
        throw std::runtime_error("no interior point found for a region of " +
          (isBackground ? std::string("the background") : "material " + std::to_string(label)) +
          " at (" + Number(at[0][0]) + ", " + Number(at[0][1]) + ", " + Number(at[0][2]) +
          ") enclosing " + Number(EnclosedVolume(sides, shell, centre)) + " in " +
          std::to_string(shell.Sides.size()) +
          " triangles (flattened to nothing, or a surface that intersects itself)");
      }
    }
    first = end;
  }
  return complex;
}

void WriteTetGenSmesh(const PiecewiseLinearComplex& complex, std::ostream& out)
{
  out << "# TetGen piecewise-linear complex of a multi-material surface (m3c)\n";
  WriteMarkerTable(complex, out);
  out << "# region attribute = material label; mesh with: tetgen -pA FILE.smesh\n";
  out << "# part 1: nodes\n" << complex.points.size() / 3 << " 3 0 0\n";
  for (std::size_t i = 0; i < complex.points.size() / 3; ++i)
  {
    out << i + 1 << ' ';
    WriteCoordinates(out, complex.points.data() + 3 * i);
    out << '\n';
  }
  out << "# part 2: facets (corners, marker)\n" << complex.facetMarkers.size() << " 1\n";
  for (std::size_t t = 0; t < complex.facetMarkers.size(); ++t)
  {
    const long long* ids = complex.triangles.data() + 3 * t;
    out << "3 " << ids[0] + 1 << ' ' << ids[1] + 1 << ' ' << ids[2] + 1 << ' '
        << complex.facetMarkers[t] << '\n';
  }
  out << "# part 3: holes (background regions enclosed by materials)\n"
      << complex.holes.size() << '\n';
  for (std::size_t i = 0; i < complex.holes.size(); ++i)
  {
    out << i + 1 << ' ';
    WriteCoordinates(out, complex.holes[i].point);
    out << '\n';
  }
  out << "# part 4: regions (seed, attribute = material label)\n" << complex.regions.size() << '\n';
  for (std::size_t i = 0; i < complex.regions.size(); ++i)
  {
    out << i + 1 << ' ';
    WriteCoordinates(out, complex.regions[i].point);
    out << ' ' << complex.regions[i].label << '\n';
  }
}

void WriteMedit(const PiecewiseLinearComplex& complex, std::ostream& out)
{
  out << "MeshVersionFormatted 2\n";
  out << "# multi-material surface (m3c); triangle reference = facet marker\n";
  WriteMarkerTable(complex, out);
  for (const RegionSeed& seed : complex.regions)
  {
    out << "# region seed of material " << seed.label << ": ";
    WriteCoordinates(out, seed.point);
    out << '\n';
  }
  for (const RegionSeed& hole : complex.holes)
  {
    out << "# hole (enclosed background): ";
    WriteCoordinates(out, hole.point);
    out << '\n';
  }
  out << "Dimension 3\nVertices\n" << complex.points.size() / 3 << '\n';
  for (std::size_t i = 0; i < complex.points.size() / 3; ++i)
  {
    WriteCoordinates(out, complex.points.data() + 3 * i);
    out << " 0\n";
  }
  out << "Triangles\n" << complex.facetMarkers.size() << '\n';
  for (std::size_t t = 0; t < complex.facetMarkers.size(); ++t)
  {
    const long long* ids = complex.triangles.data() + 3 * t;
    out << ids[0] + 1 << ' ' << ids[1] + 1 << ' ' << ids[2] + 1 << ' ' << complex.facetMarkers[t]
        << '\n';
  }
  out << "End\n";
}

void WriteGmsh(const PiecewiseLinearComplex& complex, std::ostream& out)
{
  out << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n";
  out << "$PhysicalNames\n" << complex.interfaces.size() << '\n';
  for (const InterfaceMarker& pair : complex.interfaces)
  {
    out << "2 " << pair.marker << " \"interface " << pair.label0 << ' ' << pair.label1 << "\"\n";
  }
  out << "$EndPhysicalNames\n";
  out << "$Nodes\n" << complex.points.size() / 3 << '\n';
  for (std::size_t i = 0; i < complex.points.size() / 3; ++i)
  {
    out << i + 1 << ' ';
    WriteCoordinates(out, complex.points.data() + 3 * i);
    out << '\n';
  }
  out << "$EndNodes\n";
  out << "$Elements\n" << complex.facetMarkers.size() << '\n';
  for (std::size_t t = 0; t < complex.facetMarkers.size(); ++t)
  {
    const long long* ids = complex.triangles.data() + 3 * t;
    const int marker = complex.facetMarkers[t];
    // Element type 2 (3-node triangle), two tags: physical and elementary entity.
    out << t + 1 << " 2 2 " << marker << ' ' << marker << ' ' << ids[0] + 1 << ' ' << ids[1] + 1
        << ' ' << ids[2] + 1 << '\n';
  }
  out << "$EndElements\n";
}
}
