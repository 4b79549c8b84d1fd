#include "CellCrossings.h"

#include "CompressedLists.h"
#include "LargeArrays.h"
#include "Vector3.h"

#include <vtkSMPThreadLocal.h>
#include <vtkSMPTools.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

namespace m3c
{
namespace
{
using Vector = Vector3;

struct Triangle
{
  Vector corner[3];
  Vector normal; // unit
};

// p in the triangle's plane lies in the closed triangle, up to tol. The corners may run
// either way round the normal: p is inside when it lies on the same side of all edges.
bool InsideInPlane(const Vector& p, const Triangle& t, double tol)
{
  bool left = true, right = true;
  for (int i = 0; i < 3; ++i)
  {
    const Vector side = Unit(Cross(t.normal, t.corner[(i + 1) % 3] - t.corner[i]));
    const double distance = Dot(side, p - t.corner[i]);
    left = left && distance >= -tol;
    right = right && distance <= tol;
  }
  return left || right;
}

bool SegmentTouchesTriangle(const Vector& a, const Vector& b, const Triangle& t, double tol)
{
  const double da = Dot(t.normal, a - t.corner[0]);
  const double db = Dot(t.normal, b - t.corner[0]);
  if ((da > tol && db > tol) || (da < -tol && db < -tol))
  {
    return false;
  }
  const bool aOn = std::fabs(da) <= tol, bOn = std::fabs(db) <= tol;
  if (aOn && bOn)
  {
    if (InsideInPlane(a, t, tol) || InsideInPlane(b, t, tol))
    {
      return true;
    }
    for (int i = 0; i < 3; ++i)
    {
      if (SegmentDistance(a, b, t.corner[i], t.corner[(i + 1) % 3]) <= tol)
      {
        return true;
      }
    }
    return false;
  }
  const Vector hit = aOn ? a : bOn ? b : a + (da / (da - db)) * (b - a);
  return InsideInPlane(hit, t, tol);
}

// Direction d, in the plane of a wedge with unit normal n spanned by u1 then u2 (less than
// half a turn), lies inside the closed wedge, up to an angle of about tol.
bool InWedge(const Vector& d, const Vector& u1, const Vector& u2, const Vector& n, double tol)
{
  // Inside a side's half-plane, or within tol of it (the square roots only when needed).
  auto within = [&](double side, const Vector& u)
  { return side >= 0 || side * side <= tol * tol * Dot(d, d) * Dot(u, u); };
  return within(Dot(Cross(u1, d), n), u1) && within(Dot(Cross(d, u2), n), u2);
}

// Triangles (p, a1, a2) and (p, b1, b2), each in its own orientation with unit normals
// na and nb, sharing only p, meet beyond p: their intersection is a segment from p along
// the planes' common line, so some direction from p lies in both wedges. Nearly
// coplanar triangles meet when a wedge's side lies in the other wedge.
bool WedgesMeet(const Vector& p, const Vector& a1, const Vector& a2, const Vector& na,
  const Vector& b1, const Vector& b2, const Vector& nb, double angleTol)
{
  const Vector u1 = a1 - p, u2 = a2 - p, w1 = b1 - p, w2 = b2 - p;
  const Vector line = Cross(na, nb);
  if (Dot(line, line) > 1e-14)
  {
    for (const double sign : { 1.0, -1.0 })
    {
      const Vector d = sign * line;
      if (InWedge(d, u1, u2, na, angleTol) && InWedge(d, w1, w2, nb, angleTol))
      {
        return true;
      }
    }
    return false;
  }
  // Coplanar: orient B's wedge against A's normal.
  const bool sameSide = Dot(na, nb) > 0;
  const Vector& v1 = sameSide ? w1 : w2;
  const Vector& v2 = sameSide ? w2 : w1;
  return InWedge(v1, u1, u2, na, angleTol) || InWedge(v2, u1, u2, na, angleTol) ||
    InWedge(u1, v1, v2, na, angleTol) || InWedge(u2, v1, v2, na, angleTol);
}

// A cell's bounding box in single precision, rounded outwards and widened by its reach
// for near-contacts, with its first grid bin along each axis: what the pair loops read.
struct BoxEntry
{
  float Low[3], High[3];
  std::int32_t FirstBin[3];
};

// Evaluated without branches: in the pair loops the outcome is hard to predict.
bool Overlap(const BoxEntry& a, const BoxEntry& b)
{
  return (a.Low[0] <= b.High[0]) & (b.Low[0] <= a.High[0]) & (a.Low[1] <= b.High[1]) &
    (b.Low[1] <= a.High[1]) & (a.Low[2] <= b.High[2]) & (b.Low[2] <= a.High[2]);
}

// What the exact pair tests need of a cell besides its corners: its unit normal
// (triangles) and the longest side of its box (near-contacts reach this times the
// tolerance). Around a junction point each cell meets many others: computed once there.
struct CellShape
{
  Vector Normal;
  double Side;
};

// The cells of one bin as its pair loop reads them, one array per field, so that one
// cell's tests against all later ones run in vector lanes. Index: point ids, as narrow
// as the mesh allows (32-bit lanes match the boxes' floats).
template <typename Index>
struct BinMembers
{
  std::vector<float> Low[3], High[3];
  std::vector<std::int32_t> FirstBin[3];
  std::vector<Index> Ids[3]; // a segment's third id repeats its first
  std::vector<std::size_t> Cells;
  std::vector<std::int32_t> Judge; // per later cell: the pair is to be judged

  void Resize(std::size_t size)
  {
    for (int k = 0; k < 3; ++k)
    {
      this->Low[k].resize(size);
      this->High[k].resize(size);
      this->FirstBin[k].resize(size);
      this->Ids[k].resize(size);
    }
    this->Cells.resize(size);
    this->Judge.resize(size);
  }

  // Marks in Judge the cells j > i whose boxes overlap i's with `position` the first bin
  // both cover, and that share no point with i; returns whether it marked any (most
  // cells have no partner at all). No branches, so that it vectorizes.
  bool MarkPartners(std::size_t i, const std::array<std::int32_t, 3>& position)
  {
    const std::size_t size = this->Cells.size();
    const float lowX = this->Low[0][i], lowY = this->Low[1][i], lowZ = this->Low[2][i];
    const float highX = this->High[0][i], highY = this->High[1][i], highZ = this->High[2][i];
    const std::int32_t binX = this->FirstBin[0][i], binY = this->FirstBin[1][i];
    const std::int32_t binZ = this->FirstBin[2][i];
    const Index a0 = this->Ids[0][i], a1 = this->Ids[1][i], a2 = this->Ids[2][i];
    const float* __restrict lx = this->Low[0].data();
    const float* __restrict ly = this->Low[1].data();
    const float* __restrict lz = this->Low[2].data();
    const float* __restrict hx = this->High[0].data();
    const float* __restrict hy = this->High[1].data();
    const float* __restrict hz = this->High[2].data();
    const std::int32_t* __restrict bx = this->FirstBin[0].data();
    const std::int32_t* __restrict by = this->FirstBin[1].data();
    const std::int32_t* __restrict bz = this->FirstBin[2].data();
    const Index* __restrict b0 = this->Ids[0].data();
    const Index* __restrict b1 = this->Ids[1].data();
    const Index* __restrict b2 = this->Ids[2].data();
    std::int32_t* __restrict judge = this->Judge.data();
    std::int32_t any = 0;
    for (std::size_t j = i + 1; j < size; ++j)
    {
      // 32-bit integers throughout, the lanes of the floats.
      const std::int32_t overlap = std::int32_t(lowX <= hx[j]) & std::int32_t(lx[j] <= highX) &
        std::int32_t(lowY <= hy[j]) & std::int32_t(ly[j] <= highY) & std::int32_t(lowZ <= hz[j]) &
        std::int32_t(lz[j] <= highZ);
      const std::int32_t first = std::int32_t(std::max(binX, bx[j]) == position[0]) &
        std::int32_t(std::max(binY, by[j]) == position[1]) &
        std::int32_t(std::max(binZ, bz[j]) == position[2]);
      const std::int32_t shared = std::int32_t(a0 == b0[j]) | std::int32_t(a0 == b1[j]) |
        std::int32_t(a0 == b2[j]) | std::int32_t(a1 == b0[j]) | std::int32_t(a1 == b1[j]) |
        std::int32_t(a1 == b2[j]) | std::int32_t(a2 == b0[j]) | std::int32_t(a2 == b1[j]) |
        std::int32_t(a2 == b2[j]);
      judge[j] = overlap & first & (shared ^ 1);
      any |= judge[j];
    }
    return any != 0;
  }
};

}

class CrossingSearch::Internals
{
public:
  Internals(const double* points, const long long* cellPoints, int cellSize,
    std::size_t numberOfCells, double tolerance, const CompressedLists* cellsAround)
    : Points(points)
    , CellPoints(cellPoints)
    , CellSize(cellSize)
    , NumberOfCells(numberOfCells)
    , Tolerance(tolerance)
    , GivenAround(cellsAround)
  {
  }

  std::vector<std::size_t> FindAll()
  {
    this->Candidates = nullptr;
    this->Build();
    vtkSMPThreadLocal<std::vector<std::size_t>> found;
    // Pairs sharing points, around each point; pairs sharing none, in each bin.
    vtkSMPThreadLocal<std::vector<CellShape>> shapes;
    vtkSMPTools::For(0, static_cast<long long>(this->Around->Start.size() - 1),
      [&](long long first, long long past)
      {
        std::vector<std::size_t>& local = found.Local();
        for (long long point = first; point < past; ++point)
        {
          this->SearchAround(point, shapes.Local(), local);
        }
      });
    if (this->NarrowIds)
    {
      this->SearchBins<std::uint32_t>(found);
    }
    else
    {
      this->SearchBins<std::uint64_t>(found);
    }
    return Gather(found);
  }

  std::vector<std::size_t> FindAmong(const std::vector<char>& flagged)
  {
    if (!this->Around) // not built yet
    {
      this->Build();
    }
    this->Candidates = &flagged;
    // The flagged cells' boxes move; the grid still lists them where they were, so the
    // grid answers only for the cells never flagged, and the flagged ones, now or before,
    // meet each other in a sweep.
    std::vector<long long> points;
    std::vector<std::size_t> flaggedCells;
    for (std::size_t c = 0; c < this->NumberOfCells; ++c)
    {
      if (flagged[c] && !this->Degenerate(c))
      {
        flaggedCells.push_back(c);
        points.insert(points.end(), this->Cell(c), this->Cell(c) + this->CellSize);
        this->Boxes[c] = this->Box(c);
        this->SetFirstBin(this->Boxes[c]);
        if (!this->Moved[c])
        {
          this->Moved[c] = 1;
          this->MovedCells.push_back(c);
        }
      }
    }
    std::sort(points.begin(), points.end());
    points.erase(std::unique(points.begin(), points.end()), points.end());
    vtkSMPThreadLocal<std::vector<std::size_t>> found;
    vtkSMPThreadLocal<std::vector<CellShape>> shapes;
    vtkSMPTools::For(0, points.size(),
      [&](std::size_t first, std::size_t past)
      {
        std::vector<std::size_t>& local = found.Local();
        for (std::size_t i = first; i < past; ++i)
        {
          this->SearchAround(points[i], shapes.Local(), local);
        }
      });
    vtkSMPTools::For(0, flaggedCells.size(),
      [&](std::size_t first, std::size_t past)
      {
        std::vector<std::size_t>& local = found.Local();
        for (std::size_t i = first; i < past; ++i)
        {
          this->LookUpInGrid(flaggedCells[i], local);
        }
      });
    this->SweepMoved(found.Local());
    return Gather(found);
  }

private:
  static std::vector<std::size_t> Gather(vtkSMPThreadLocal<std::vector<std::size_t>>& found)
  {
    std::vector<std::size_t> crossing;
    for (const auto& local : found)
    {
      crossing.insert(crossing.end(), local.begin(), local.end());
    }
    std::sort(crossing.begin(), crossing.end());
    crossing.erase(std::unique(crossing.begin(), crossing.end()), crossing.end());
    return crossing;
  }

  void Build()
  {
    const bool degenerateCells = this->BuildBoxes();
    this->BuildIncidence(degenerateCells);
    this->BuildGrid();
    this->Moved.assign(this->NumberOfCells, 0);
    this->MovedCells.clear();
  }

  const double* Point(long long id) const { return this->Points + 3 * id; }

  // Whether the pair of cells a and b is to be judged at all.
  bool Wanted(std::size_t a, std::size_t b) const
  {
    return !this->Candidates || (*this->Candidates)[a] || (*this->Candidates)[b];
  }
  const long long* Cell(std::size_t c) const { return this->CellPoints + c * this->CellSize; }

  bool Degenerate(std::size_t c) const
  {
    const long long* ids = this->Cell(c);
    return ids[0] == ids[1] || (this->CellSize == 3 && (ids[1] == ids[2] || ids[0] == ids[2]));
  }

  // The corners' lowest and highest coordinates.
  void Extent(std::size_t c, double low[3], double high[3]) const
  {
    const long long* ids = this->Cell(c);
    std::copy(this->Point(ids[0]), this->Point(ids[0]) + 3, low);
    std::copy(low, low + 3, high);
    for (int v = 1; v < this->CellSize; ++v)
    {
      const double* p = this->Point(ids[v]);
      for (int k = 0; k < 3; ++k)
      {
        low[k] = std::min(low[k], p[k]);
        high[k] = std::max(high[k], p[k]);
      }
    }
  }

  // The longest side of the cell's bounding box: near-contacts reach this times the
  // tolerance.
  double Side(std::size_t c) const
  {
    double low[3], high[3];
    this->Extent(c, low, high);
    return std::max({ high[0] - low[0], high[1] - low[1], high[2] - low[2] });
  }

  // The cell's box, widened by its reach: the pair tolerance is the larger cell's, and
  // widening each box by its own reach covers it. FirstBin is left unset.
  BoxEntry Box(std::size_t c) const
  {
    double low[3], high[3];
    this->Extent(c, low, high);
    const double reach =
      this->Tolerance * std::max({ high[0] - low[0], high[1] - low[1], high[2] - low[2] });
    BoxEntry box;
    for (int k = 0; k < 3; ++k)
    {
      box.Low[k] = FloatBelow(low[k] - reach);
      box.High[k] = FloatAbove(high[k] + reach);
    }
    return box;
  }

  Vector Normal(std::size_t c) const
  {
    const long long* ids = this->Cell(c);
    const Vector a = Load(this->Point(ids[0]));
    return Unit(Cross(Load(this->Point(ids[1])) - a, Load(this->Point(ids[2])) - a));
  }

  // The boxes of the cells (degenerate ones stay out of the grid); true when some cell is
  // degenerate.
  bool BuildBoxes()
  {
    this->Boxes.resize(this->NumberOfCells);
    std::atomic<bool> degenerate{ false };
    vtkSMPTools::For(0, this->NumberOfCells,
      [&](std::size_t first, std::size_t past)
      {
        for (std::size_t c = first; c < past; ++c)
        {
          if (this->Degenerate(c))
          {
            degenerate.store(true, std::memory_order_relaxed);
          }
          else
          {
            this->Boxes[c] = this->Box(c);
          }
        }
      });
    return degenerate.load();
  }

  // The non-degenerate cells around each point: the caller's lists when no cell is
  // degenerate, else the search's own.
  void BuildIncidence(bool degenerateCells)
  {
    std::size_t points = 0;
    if (this->GivenAround && !degenerateCells)
    {
      this->Around = this->GivenAround;
      points = this->Around->Start.size() - 1;
    }
    else
    {
      for (std::size_t i = 0; i < this->NumberOfCells * this->CellSize; ++i)
      {
        points = std::max(points, static_cast<std::size_t>(this->CellPoints[i]) + 1);
      }
      this->OwnAround = CellsAroundPoints(points, this->CellPoints, this->CellSize,
        this->NumberOfCells, [this](std::size_t c) { return this->Degenerate(c); });
      this->Around = &this->OwnAround;
    }
    this->NarrowIds = points <= std::numeric_limits<std::uint32_t>::max();
  }

  // A uniform grid over the cells' boxes, bins of about their mean size, at most a few
  // bins per cell.
  void BuildGrid()
  {
    double sumSize = 0;
    std::size_t gridded = 0;
    for (int k = 0; k < 3; ++k)
    {
      this->Low[k] = std::numeric_limits<double>::infinity();
      this->High[k] = -this->Low[k];
    }
    for (std::size_t c = 0; c < this->NumberOfCells; ++c)
    {
      if (!!this->Degenerate(c))
      {
        continue;
      }
      const BoxEntry& box = this->Boxes[c];
      for (int k = 0; k < 3; ++k)
      {
        this->Low[k] = std::min(this->Low[k], static_cast<double>(box.Low[k]));
        this->High[k] = std::max(this->High[k], static_cast<double>(box.High[k]));
      }
      sumSize +=
        std::max({ box.High[0] - box.Low[0], box.High[1] - box.Low[1], box.High[2] - box.Low[2] });
      ++gridded;
    }
    if (gridded == 0)
    {
      this->Bins.Build(0, 0, [](std::size_t, auto&&) {});
      return;
    }
    const double cells = static_cast<double>(gridded);
    const double binLimit = 4 * cells;
    double binSize = std::max(sumSize / cells, 1e-300);
    double binCount = 0;
    for (;;)
    {
      binCount = 1;
      for (int k = 0; k < 3; ++k)
      {
        binCount *= std::floor((this->High[k] - this->Low[k]) / binSize) + 1;
      }
      if (binCount <= binLimit + 1)
      {
        break;
      }
      binSize *= 1.5;
    }
    this->BinSize = binSize;
    for (int k = 0; k < 3; ++k)
    {
      this->Dims[k] =
        static_cast<long long>(std::floor((this->High[k] - this->Low[k]) / binSize)) + 1;
    }
    vtkSMPTools::For(0, this->NumberOfCells,
      [&](std::size_t first, std::size_t past)
      {
        for (std::size_t c = first; c < past; ++c)
        {
          if (!this->Degenerate(c))
          {
            this->SetFirstBin(this->Boxes[c]);
          }
        }
      });
    // A bin lists its cells in an order that depends on the threads: nothing read from
    // it may depend on that order (see SearchBin).
    this->Bins.Build(static_cast<std::size_t>(binCount), this->NumberOfCells,
      [&](std::size_t c, auto&& visit)
      {
        if (!this->Degenerate(c))
        {
          this->ForEachBin(this->Boxes[c], visit);
        }
      });
  }

  void SetFirstBin(BoxEntry& box) const
  {
    for (int k = 0; k < 3; ++k)
    {
      box.FirstBin[k] = static_cast<std::int32_t>(this->BinOf(k, box.Low[k]));
    }
  }

  long long BinOf(int axis, double coordinate) const
  {
    const long long bin =
      static_cast<long long>(std::floor((coordinate - this->Low[axis]) / this->BinSize));
    return std::clamp(bin, 0LL, this->Dims[axis] - 1);
  }

  // Calls visit(bin) for every bin the box covers.
  template <typename Visit>
  void ForEachBin(const BoxEntry& box, Visit&& visit) const
  {
    long long high[3];
    for (int k = 0; k < 3; ++k)
    {
      high[k] = this->BinOf(k, box.High[k]);
    }
    for (long long z = box.FirstBin[2]; z <= high[2]; ++z)
    {
      for (long long y = box.FirstBin[1]; y <= high[1]; ++y)
      {
        for (long long x = box.FirstBin[0]; x <= high[0]; ++x)
        {
          visit(static_cast<std::size_t>(x + this->Dims[0] * (y + this->Dims[1] * z)));
        }
      }
    }
  }

  // The number of point ids cells a and b share, and the smallest of them.
  int Shared(std::size_t a, std::size_t b, long long& smallest) const
  {
    const long long* idsA = this->Cell(a);
    const long long* idsB = this->Cell(b);
    int shared = 0;
    smallest = std::numeric_limits<long long>::max();
    for (int i = 0; i < this->CellSize; ++i)
    {
      for (int j = 0; j < this->CellSize; ++j)
      {
        if (idsA[i] == idsB[j])
        {
          ++shared;
          smallest = std::min(smallest, idsA[i]);
        }
      }
    }
    return shared;
  }

  CellShape Shape(std::size_t c) const
  {
    return { this->CellSize == 3 ? this->Normal(c) : Vector{ 0, 0, 0 }, this->Side(c) };
  }

  // Pairs around `point` that share points, each judged at its smallest shared point.
  void SearchAround(
    long long point, std::vector<CellShape>& shapes, std::vector<std::size_t>& found) const
  {
    const std::size_t first = this->Around->Start[point], past = this->Around->Start[point + 1];
    if (this->Candidates &&
      std::none_of(this->Around->Items.begin() + first, this->Around->Items.begin() + past,
        [this](std::size_t c) { return (*this->Candidates)[c] != 0; }))
    {
      return;
    }
    if (this->EmbeddedFan(point))
    {
      return;
    }
    shapes.resize(past - first);
    for (std::size_t i = first; i < past; ++i)
    {
      shapes[i - first] = this->Shape(this->Around->Items[i]);
    }
    for (std::size_t i = first; i < past; ++i)
    {
      for (std::size_t j = i + 1; j < past; ++j)
      {
        const std::size_t a = this->Around->Items[i], b = this->Around->Items[j];
        if (!this->Wanted(a, b))
        {
          continue;
        }
        long long smallest;
        const int shared = this->Shared(a, b, smallest);
        if (smallest == point && this->Touch(a, b, shared, shapes[i - first], shapes[j - first]))
        {
          found.push_back(a);
          found.push_back(b);
        }
      }
    }
  }

  // A certificate that spares the pair tests around `point`: its triangles form one
  // consistently oriented fan, each triangle is positively oriented, with some margin,
  // seen along the fan's summed normal n, and their corners at `point`, seen along n,
  // turn once around it. The fan is then the graph of a function over the plane normal
  // to n, so no two of its triangles meet beyond the points and edges they share.
  bool EmbeddedFan(long long point) const
  {
    constexpr std::size_t largestFan = 24;
    const std::size_t first = this->Around->Start[point];
    const std::size_t count = this->Around->Start[point + 1] - first;
    if (this->CellSize != 3 || count < 3 || count > largestFan)
    {
      return false;
    }
    // Each triangle's corner at `point` spans from one rim point to the next.
    long long from[largestFan], to[largestFan];
    for (std::size_t i = 0; i < count; ++i)
    {
      const long long* ids = this->Cell(this->Around->Items[first + i]);
      const int at = ids[0] == point ? 0 : ids[1] == point ? 1 : 2;
      from[i] = ids[(at + 1) % 3];
      to[i] = ids[(at + 2) % 3];
    }
    // One cycle through all of them, each rim point starting exactly one corner.
    std::size_t order[largestFan];
    order[0] = 0;
    for (std::size_t step = 1; step <= count; ++step)
    {
      const long long next = to[order[step - 1]];
      std::size_t match = count;
      for (std::size_t i = 0; i < count; ++i)
      {
        if (from[i] == next)
        {
          if (match != count)
          {
            return false;
          }
          match = i;
        }
      }
      if (match == count || (step < count && match == 0) || (step == count && match != 0))
      {
        return false;
      }
      if (step < count)
      {
        order[step] = match;
      }
    }
    // Corner i spans from rim vector i to rim vector i + 1 (the last back to the first).
    const Vector p = Load(this->Point(point));
    Vector rim[largestFan], corner[largestFan], n{ 0, 0, 0 };
    for (std::size_t i = 0; i < count; ++i)
    {
      rim[i] = Load(this->Point(from[order[i]])) - p;
    }
    for (std::size_t i = 0; i < count; ++i)
    {
      corner[i] = Cross(rim[i], rim[(i + 1) % count]);
      n = n + corner[i];
    }
    // Every corner's sine, seen along n, is above the margin, which keeps every wedge well
    // away from the tolerance of the pair tests.
    constexpr double margin = 1e-3;
    const double scale = margin * margin * Dot(n, n);
    for (std::size_t i = 0; i < count; ++i)
    {
      const Vector& next = rim[(i + 1) % count];
      const double along = Dot(n, corner[i]);
      if (!(along > 0 && along * along > scale * Dot(rim[i], rim[i]) * Dot(next, next)))
      {
        return false;
      }
    }
    // The wedges turn k times around the point; the bisector of the first lies in k of
    // them. It must lie in no other (nor on its border).
    const Vector ray = Unit(rim[0]) + Unit(rim[1]);
    for (std::size_t i = 1; i < count; ++i)
    {
      if (Dot(n, Cross(rim[i], ray)) >= 0 && Dot(n, Cross(ray, rim[(i + 1) % count])) >= 0)
      {
        return false;
      }
    }
    return true;
  }

  template <typename Index>
  void SearchBins(vtkSMPThreadLocal<std::vector<std::size_t>>& found) const
  {
    vtkSMPThreadLocal<BinMembers<Index>> scratch;
    vtkSMPTools::For(0, static_cast<long long>(this->Bins.NumberOfKeys()),
      [&](long long first, long long past)
      {
        std::vector<std::size_t>& local = found.Local();
        BinMembers<Index>& members = scratch.Local();
        for (long long bin = first; bin < past; ++bin)
        {
          this->SearchBin(bin, members, local);
        }
      });
  }

  // Pairs in `bin` that share no point, each judged once: in the first bin both cover.
  // The bin's cells are gathered first so that the pair loop reads them in order.
  template <typename Index>
  void SearchBin(long long bin, BinMembers<Index>& members, std::vector<std::size_t>& found) const
  {
    const std::size_t begin = this->Bins.Begin(bin), end = this->Bins.Begin(bin + 1);
    if (end - begin < 2)
    {
      return;
    }
    const std::array<std::int32_t, 3> position = this->BinPosition(bin);
    members.Resize(end - begin);
    for (std::size_t i = begin; i < end; ++i)
    {
      const std::size_t m = i - begin, cell = this->Bins.Item(i);
      const BoxEntry& box = this->Boxes[cell];
      const long long* ids = this->Cell(cell);
      for (int k = 0; k < 3; ++k)
      {
        members.Low[k][m] = box.Low[k];
        members.High[k][m] = box.High[k];
        members.FirstBin[k][m] = box.FirstBin[k];
        members.Ids[k][m] = static_cast<Index>(ids[k < this->CellSize ? k : 0]);
      }
      members.Cells[m] = cell;
    }
    for (std::size_t i = 0; i + 1 < members.Cells.size(); ++i)
    {
      if (!members.MarkPartners(i, position))
      {
        continue;
      }
      for (std::size_t j = i + 1; j < members.Cells.size(); ++j)
      {
        // In id order: the bin lists its cells in the order the threads filled it.
        const std::size_t a = std::min(members.Cells[i], members.Cells[j]);
        const std::size_t b = std::max(members.Cells[i], members.Cells[j]);
        if (members.Judge[j] && this->Touch(a, b, 0, this->Shape(a), this->Shape(b)))
        {
          found.push_back(a);
          found.push_back(b);
        }
      }
    }
  }

  // Flagged cell c against the never moved cells whose boxes overlap its own, each pair
  // judged in their first common bin.
  void LookUpInGrid(std::size_t c, std::vector<std::size_t>& found) const
  {
    const BoxEntry& box = this->Boxes[c];
    this->ForEachBin(box,
      [&](std::size_t bin)
      {
        const std::array<std::int32_t, 3> position = this->BinPosition(bin);
        for (std::size_t i = this->Bins.Begin(bin), past = this->Bins.Begin(bin + 1); i < past; ++i)
        {
          const std::size_t other = this->Bins.Item(i);
          if (!this->Moved[other] && FirstCommonBin(box, this->Boxes[other], position))
          {
            this->JudgeUnshared(c, other, found);
          }
        }
      });
  }

  // The moved cells among themselves, pairs with a flagged cell: a sweep along x.
  void SweepMoved(std::vector<std::size_t>& found)
  {
    std::vector<std::size_t>& moved = this->MovedCells;
    std::sort(moved.begin(), moved.end(),
      [this](std::size_t a, std::size_t b)
      {
        return this->Boxes[a].Low[0] < this->Boxes[b].Low[0] ||
          (this->Boxes[a].Low[0] == this->Boxes[b].Low[0] && a < b);
      });
    for (std::size_t i = 0; i < moved.size(); ++i)
    {
      const BoxEntry& a = this->Boxes[moved[i]];
      for (std::size_t j = i + 1; j < moved.size() && this->Boxes[moved[j]].Low[0] <= a.High[0];
           ++j)
      {
        if (this->Wanted(moved[i], moved[j]) && Overlap(a, this->Boxes[moved[j]]))
        {
          this->JudgeUnshared(moved[i], moved[j], found);
        }
      }
    }
  }

  // A bin's position along each axis.
  std::array<std::int32_t, 3> BinPosition(std::size_t bin) const
  {
    const long long b = static_cast<long long>(bin);
    return { static_cast<std::int32_t>(b % this->Dims[0]),
      static_cast<std::int32_t>((b / this->Dims[0]) % this->Dims[1]),
      static_cast<std::int32_t>(b / (this->Dims[0] * this->Dims[1])) };
  }

  // Whether two boxes overlap and the bin at `position` is the first bin both cover
  // (each pair of cells is judged in that bin only).
  static bool FirstCommonBin(
    const BoxEntry& a, const BoxEntry& b, const std::array<std::int32_t, 3>& position)
  {
    return Overlap(a, b) & (std::max(a.FirstBin[0], b.FirstBin[0]) == position[0]) &
      (std::max(a.FirstBin[1], b.FirstBin[1]) == position[1]) &
      (std::max(a.FirstBin[2], b.FirstBin[2]) == position[2]);
  }

  // Cells a and b, whose boxes overlap, if they share no point.
  void JudgeUnshared(std::size_t a, std::size_t b, std::vector<std::size_t>& found) const
  {
    long long smallest;
    if (this->Shared(a, b, smallest) == 0 && this->Touch(a, b, 0, this->Shape(a), this->Shape(b)))
    {
      found.push_back(a);
      found.push_back(b);
    }
  }

  // Triangles a and b share exactly one point: do they meet beyond it?
  bool WedgesMeetAt(std::size_t a, std::size_t b, const Vector& na, const Vector& nb) const
  {
    const long long* idsA = this->Cell(a);
    const long long* idsB = this->Cell(b);
    int i = 0, j = 0;
    while (std::find(idsB, idsB + 3, idsA[i]) == idsB + 3)
    {
      ++i;
    }
    while (idsB[j] != idsA[i])
    {
      ++j;
    }
    // Turned, not reflected, so that the shared point comes first.
    return WedgesMeet(Load(this->Point(idsA[i])), Load(this->Point(idsA[(i + 1) % 3])),
      Load(this->Point(idsA[(i + 2) % 3])), na, Load(this->Point(idsB[(j + 1) % 3])),
      Load(this->Point(idsB[(j + 2) % 3])), nb, this->Tolerance);
  }

  // Whether cells a and b, sharing `shared` point ids, touch anywhere else (within the
  // tolerance times the larger side).
  bool Touch(
    std::size_t a, std::size_t b, int shared, const CellShape& sa, const CellShape& sb) const
  {
    if (shared == this->CellSize)
    {
      return true; // the same cell twice
    }
    if (this->CellSize == 3 && shared == 1)
    {
      return this->WedgesMeetAt(a, b, sa.Normal, sb.Normal);
    }
    const double tol = this->Tolerance * std::max(sa.Side, sb.Side);
    // The corners, shared ones first and in the same order in both cells.
    const long long* idsA = this->Cell(a);
    const long long* idsB = this->Cell(b);
    Vector pa[3], pb[3];
    int placedA = shared, placedB = shared, common = 0;
    for (int i = 0; i < this->CellSize; ++i)
    {
      const long long* match = std::find(idsB, idsB + this->CellSize, idsA[i]);
      if (match != idsB + this->CellSize)
      {
        pa[common] = pb[common] = Load(this->Point(idsA[i]));
        ++common;
      }
      else
      {
        pa[placedA++] = Load(this->Point(idsA[i]));
      }
      if (std::find(idsA, idsA + this->CellSize, idsB[i]) == idsA + this->CellSize)
      {
        pb[placedB++] = Load(this->Point(idsB[i]));
      }
    }
    if (this->CellSize == 2)
    {
      if (shared == 1) // collinear overlap beyond the shared end
      {
        return SegmentDistance(pa[0], pa[1], pb[1], pb[1]) <= tol ||
          SegmentDistance(pb[0], pb[1], pa[1], pa[1]) <= tol;
      }
      return SegmentDistance(pa[0], pa[1], pb[0], pb[1]) <= tol;
    }
    const Triangle ta{ { pa[0], pa[1], pa[2] }, sa.Normal };
    const Triangle tb{ { pb[0], pb[1], pb[2] }, sb.Normal };
    if (shared == 2) // folded onto each other across the shared edge
    {
      const Vector edge = pa[1] - pa[0];
      return std::fabs(Dot(ta.normal, pb[2] - pa[0])) <= tol &&
        Dot(Cross(edge, pa[2] - pa[0]), Cross(edge, pb[2] - pa[0])) > 0;
    }
    for (const Triangle* t : { &ta, &tb })
    {
      const Triangle& other = t == &ta ? tb : ta;
      int above = 0, below = 0;
      for (const Vector& p : other.corner)
      {
        const double d = Dot(t->normal, p - t->corner[0]);
        above += d > tol;
        below += d < -tol;
      }
      if (above == 3 || below == 3)
      {
        return false;
      }
    }
    for (int i = 0; i < 3; ++i)
    {
      if (SegmentTouchesTriangle(pa[i], pa[(i + 1) % 3], tb, tol) ||
        SegmentTouchesTriangle(pb[i], pb[(i + 1) % 3], ta, tol))
      {
        return true;
      }
    }
    return false;
  }

  const double* Points;
  const long long* CellPoints;
  int CellSize;
  std::size_t NumberOfCells;
  double Tolerance;
  const std::vector<char>* Candidates = nullptr; // FindAmong's flags
  LargeArray<BoxEntry> Boxes;                    // per cell
  LargeArray<char> Moved;                        // per cell: flagged since the grid was built
  std::vector<std::size_t> MovedCells;
  const CompressedLists* GivenAround;      // the caller's cells around each point, or null
  const CompressedLists* Around = nullptr; // the non-degenerate cells around each point
  CompressedLists OwnAround;               // built when the caller's lists will not do
  double Low[3], High[3], BinSize = 1;
  long long Dims[3] = { 1, 1, 1 };
  KeyedLists Bins;       // the cells of each bin of the grid
  bool NarrowIds = true; // point ids fit in 32 bits
};

CrossingSearch::CrossingSearch(const double* points, const long long* cellPoints, int cellSize,
  std::size_t numberOfCells, double tolerance, const CompressedLists* cellsAround)
  : Impl(numberOfCells > 0 && (cellSize == 2 || cellSize == 3)
        ? new Internals(points, cellPoints, cellSize, numberOfCells, tolerance, cellsAround)
        : nullptr)
{
}

CrossingSearch::~CrossingSearch() = default;

std::vector<std::size_t> CrossingSearch::FindAll()
{
  return this->Impl ? this->Impl->FindAll() : std::vector<std::size_t>{};
}

std::vector<std::size_t> CrossingSearch::FindAmong(const std::vector<char>& flagged)
{
  return this->Impl ? this->Impl->FindAmong(flagged) : std::vector<std::size_t>{};
}

std::vector<std::size_t> FindCrossingCells(const double* points, const long long* cellPoints,
  int cellSize, std::size_t numberOfCells, double tolerance, const std::vector<char>* candidates)
{
  CrossingSearch search(points, cellPoints, cellSize, numberOfCells, tolerance);
  return candidates ? search.FindAmong(*candidates) : search.FindAll();
}
}
