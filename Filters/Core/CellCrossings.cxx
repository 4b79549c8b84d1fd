#include "CellCrossings.h"

#include "Vector3.h"

#include <vtkSMPThreadLocal.h>
#include <vtkSMPTools.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace m3c
{
namespace
{
using Vector = Vector3;

Vector Load(const double* p)
{
  return { p[0], p[1], p[2] };
}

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

class CrossingSearch
{
public:
  CrossingSearch(const double* points, const long long* cellPoints, int cellSize,
    std::size_t numberOfCells, double tolerance, const std::vector<char>* candidates)
    : Points(points)
    , CellPoints(cellPoints)
    , CellSize(cellSize)
    , NumberOfCells(numberOfCells)
    , Tolerance(tolerance)
    , Candidates(candidates)
  {
  }

  std::vector<std::size_t> Run()
  {
    this->BuildCellGeometry();
    this->BuildIncidence();
    this->BuildGrid();
    vtkSMPThreadLocal<std::vector<std::size_t>> found;
    // Pairs sharing points, around each point; pairs sharing none, within each bin.
    vtkSMPTools::For(0, static_cast<long long>(this->AroundStart.size() - 1),
      [&](long long first, long long past)
      {
        std::vector<std::size_t>& local = found.Local();
        for (long long point = first; point < past; ++point)
        {
          this->SearchAround(point, local);
        }
      });
    vtkSMPTools::For(0, static_cast<long long>(this->BinStart.size() - 1),
      [&](long long first, long long past)
      {
        std::vector<std::size_t>& local = found.Local();
        for (long long bin = first; bin < past; ++bin)
        {
          this->SearchBin(bin, local);
        }
      });
    std::vector<std::size_t> crossing;
    for (const auto& local : found)
    {
      crossing.insert(crossing.end(), local.begin(), local.end());
    }
    std::sort(crossing.begin(), crossing.end());
    crossing.erase(std::unique(crossing.begin(), crossing.end()), crossing.end());
    return crossing;
  }

private:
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

  static double LongestSide(const double* box)
  {
    return std::max({ box[3] - box[0], box[4] - box[1], box[5] - box[2] });
  }

  // How far near-contacts reach from a cell's box.
  double Slack(const double* box) const { return this->Tolerance * LongestSide(box); }

  // Bounding boxes and (triangles) unit normals.
  void BuildCellGeometry()
  {
    this->Boxes.resize(6 * this->NumberOfCells);
    this->Sides.resize(this->NumberOfCells);
    this->Normals.resize(this->CellSize == 3 ? this->NumberOfCells : 0);
    vtkSMPTools::For(0, this->NumberOfCells,
      [&](std::size_t first, std::size_t past)
      {
        for (std::size_t c = first; c < past; ++c)
        {
          double* box = this->Boxes.data() + 6 * c;
          for (int k = 0; k < 3; ++k)
          {
            box[k] = std::numeric_limits<double>::infinity();
            box[k + 3] = -box[k];
          }
          const long long* ids = this->Cell(c);
          for (int v = 0; v < this->CellSize; ++v)
          {
            const double* p = this->Point(ids[v]);
            for (int k = 0; k < 3; ++k)
            {
              box[k] = std::min(box[k], p[k]);
              box[k + 3] = std::max(box[k + 3], p[k]);
            }
          }
          this->Sides[c] = LongestSide(box);
          if (this->CellSize == 3)
          {
            const Vector a = Load(this->Point(ids[0]));
            this->Normals[c] =
              Unit(Cross(Load(this->Point(ids[1])) - a, Load(this->Point(ids[2])) - a));
          }
        }
      });
  }

  // The cells around each point (a counting sort, so each list is in increasing order).
  void BuildIncidence()
  {
    long long points = 0;
    for (std::size_t i = 0; i < this->NumberOfCells * this->CellSize; ++i)
    {
      points = std::max(points, this->CellPoints[i] + 1);
    }
    this->AroundStart.assign(points + 1, 0);
    for (std::size_t c = 0; c < this->NumberOfCells; ++c)
    {
      if (!this->Degenerate(c))
      {
        for (int v = 0; v < this->CellSize; ++v)
        {
          ++this->AroundStart[this->Cell(c)[v] + 1];
        }
      }
    }
    for (long long p = 0; p < points; ++p)
    {
      this->AroundStart[p + 1] += this->AroundStart[p];
    }
    this->AroundCells.resize(this->AroundStart.back());
    std::vector<std::size_t> fill(this->AroundStart.begin(), this->AroundStart.end() - 1);
    for (std::size_t c = 0; c < this->NumberOfCells; ++c)
    {
      if (!this->Degenerate(c))
      {
        for (int v = 0; v < this->CellSize; ++v)
        {
          this->AroundCells[fill[this->Cell(c)[v]]++] = c;
        }
      }
    }
  }

  void BuildGrid()
  {
    double sumSize = 0;
    for (int k = 0; k < 3; ++k)
    {
      this->Low[k] = std::numeric_limits<double>::infinity();
      this->High[k] = -this->Low[k];
    }
    for (std::size_t c = 0; c < this->NumberOfCells; ++c)
    {
      const double* box = this->Boxes.data() + 6 * c;
      for (int k = 0; k < 3; ++k)
      {
        this->Low[k] = std::min(this->Low[k], box[k]);
        this->High[k] = std::max(this->High[k], box[k + 3]);
      }
      sumSize += LongestSide(box);
    }
    // Bins of about the mean cell size, at most a few per cell.
    const double cells = static_cast<double>(std::max<std::size_t>(this->NumberOfCells, 1));
    double binSize = std::max(sumSize / cells, 1e-300);
    double binCount = 0;
    for (;;)
    {
      binCount = 1;
      for (int k = 0; k < 3; ++k)
      {
        binCount *= std::max(1.0, std::ceil((this->High[k] - this->Low[k]) / binSize));
      }
      if (binCount <= 4 * cells + 1)
      {
        break;
      }
      binSize *= 1.5;
    }
    this->BinSize = binSize;
    for (int k = 0; k < 3; ++k)
    {
      const double extent = this->NumberOfCells ? this->High[k] - this->Low[k] : 0.0;
      this->Dims[k] = std::max(1LL, static_cast<long long>(std::ceil(extent / binSize)));
    }
    this->LowBin.resize(3 * this->NumberOfCells);
    vtkSMPTools::For(0, this->NumberOfCells,
      [&](std::size_t first, std::size_t past)
      {
        for (std::size_t c = first; c < past; ++c)
        {
          long long range[6];
          this->BinRange(this->Boxes.data() + 6 * c, range);
          std::copy(range, range + 3, &this->LowBin[3 * c]);
        }
      });
    // Counting sort of (bin, cell) entries: each bin lists its cells in increasing order.
    this->BinStart.assign(static_cast<std::size_t>(binCount) + 1, 0);
    auto forEachBin = [&](std::size_t c, auto&& visit)
    {
      long long range[6];
      this->BinRange(this->Boxes.data() + 6 * c, range);
      for (long long z = range[2]; z <= range[5]; ++z)
      {
        for (long long y = range[1]; y <= range[4]; ++y)
        {
          for (long long x = range[0]; x <= range[3]; ++x)
          {
            visit(static_cast<std::size_t>(x + this->Dims[0] * (y + this->Dims[1] * z)));
          }
        }
      }
    };
    for (std::size_t c = 0; c < this->NumberOfCells; ++c)
    {
      if (!this->Degenerate(c))
      {
        forEachBin(c, [&](std::size_t bin) { ++this->BinStart[bin + 1]; });
      }
    }
    for (std::size_t b = 1; b < this->BinStart.size(); ++b)
    {
      this->BinStart[b] += this->BinStart[b - 1];
    }
    this->BinCells.resize(this->BinStart.back());
    std::vector<std::size_t> fill(this->BinStart.begin(), this->BinStart.end() - 1);
    for (std::size_t c = 0; c < this->NumberOfCells; ++c)
    {
      if (!this->Degenerate(c))
      {
        forEachBin(c, [&](std::size_t bin) { this->BinCells[fill[bin]++] = c; });
      }
    }
  }

  long long BinOf(int axis, double coordinate) const
  {
    const long long bin =
      static_cast<long long>(std::floor((coordinate - this->Low[axis]) / this->BinSize));
    return std::clamp(bin, 0LL, this->Dims[axis] - 1);
  }

  void BinRange(const double* box, long long range[6]) const
  {
    for (int k = 0; k < 3; ++k)
    {
      range[k] = this->BinOf(k, box[k] - this->Slack(box));
      range[k + 3] = this->BinOf(k, box[k + 3] + this->Slack(box));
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

  double PairTolerance(std::size_t a, std::size_t b) const
  {
    return this->Tolerance * std::max(this->Sides[a], this->Sides[b]);
  }

  // Pairs around `point` that share points, each judged at its smallest shared point.
  void SearchAround(long long point, std::vector<std::size_t>& found) const
  {
    for (std::size_t i = this->AroundStart[point]; i < this->AroundStart[point + 1]; ++i)
    {
      for (std::size_t j = i + 1; j < this->AroundStart[point + 1]; ++j)
      {
        const std::size_t a = this->AroundCells[i], b = this->AroundCells[j];
        if (!this->Wanted(a, b))
        {
          continue;
        }
        long long smallest;
        const int shared = this->Shared(a, b, smallest);
        if (smallest == point && this->Touch(a, b, shared, this->PairTolerance(a, b)))
        {
          found.push_back(a);
          found.push_back(b);
        }
      }
    }
  }

  // Pairs in `bin` that share no point, each judged once: in the first bin both cover.
  void SearchBin(long long bin, std::vector<std::size_t>& found) const
  {
    const long long binX = bin % this->Dims[0];
    const long long binY = (bin / this->Dims[0]) % this->Dims[1];
    const long long binZ = bin / (this->Dims[0] * this->Dims[1]);
    for (std::size_t i = this->BinStart[bin]; i < this->BinStart[bin + 1]; ++i)
    {
      const std::size_t a = this->BinCells[i];
      const double* boxA = this->Boxes.data() + 6 * a;
      const long long* lowA = this->LowBin.data() + 3 * a;
      for (std::size_t j = i + 1; j < this->BinStart[bin + 1]; ++j)
      {
        const std::size_t b = this->BinCells[j];
        if (!this->Wanted(a, b))
        {
          continue;
        }
        const double* boxB = this->Boxes.data() + 6 * b;
        const double slack = this->PairTolerance(a, b);
        bool overlap = true;
        for (int k = 0; k < 3 && overlap; ++k)
        {
          overlap = boxA[k] <= boxB[k + 3] + slack && boxB[k] <= boxA[k + 3] + slack;
        }
        const long long* lowB = this->LowBin.data() + 3 * b;
        long long smallest;
        if (overlap && std::max(lowA[0], lowB[0]) == binX && std::max(lowA[1], lowB[1]) == binY &&
          std::max(lowA[2], lowB[2]) == binZ && this->Shared(a, b, smallest) == 0 &&
          this->Touch(a, b, 0, slack))
        {
          found.push_back(a);
          found.push_back(b);
        }
      }
    }
  }

  // Triangles a and b share exactly one point: do they meet beyond it?
  bool WedgesMeetAt(std::size_t a, std::size_t b) const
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
      Load(this->Point(idsA[(i + 2) % 3])), this->Normals[a], Load(this->Point(idsB[(j + 1) % 3])),
      Load(this->Point(idsB[(j + 2) % 3])), this->Normals[b], this->Tolerance);
  }

  // Whether cells a and b, sharing `shared` point ids, touch anywhere else (within tol).
  bool Touch(std::size_t a, std::size_t b, int shared, double tol) const
  {
    if (shared == this->CellSize)
    {
      return true; // the same cell twice
    }
    if (this->CellSize == 3 && shared == 1)
    {
      return this->WedgesMeetAt(a, b);
    }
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
    const Triangle ta{ { pa[0], pa[1], pa[2] }, this->Normals[a] };
    const Triangle tb{ { pb[0], pb[1], pb[2] }, this->Normals[b] };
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
  const std::vector<char>* Candidates; // null: every cell
  std::vector<double> Boxes;           // per cell: min xyz, max xyz
  std::vector<double> Sides;           // per cell: its box's longest side
  std::vector<Vector> Normals;         // per triangle, unit
  std::vector<std::size_t> AroundStart, AroundCells;
  double Low[3], High[3], BinSize = 1;
  long long Dims[3] = { 1, 1, 1 };
  std::vector<std::size_t> BinStart, BinCells;
  std::vector<long long> LowBin; // per cell: the first bin of its range along each axis
};
}

std::vector<std::size_t> FindCrossingCells(const double* points, const long long* cellPoints,
  int cellSize, std::size_t numberOfCells, double tolerance, const std::vector<char>* candidates)
{
  if (numberOfCells == 0 || (cellSize != 2 && cellSize != 3))
  {
    return {};
  }
  return CrossingSearch(points, cellPoints, cellSize, numberOfCells, tolerance, candidates).Run();
}
}
