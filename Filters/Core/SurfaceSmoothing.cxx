#include "SurfaceSmoothing.h"

#include "CellCrossings.h"
#include "CompressedLists.h"
#include "LargeArrays.h"
#include "MaterialRegions.h"
#include "NodeClassification.h"
#include "WallClock.h"

#include <vtkSMPThreadLocal.h>
#include <vtkSMPTools.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>

namespace m3c
{
namespace
{
using Lists = CompressedLists;

// Point ids as narrow as the mesh allows: the sweeps read the stencils every time.
template <typename Index>
struct StencilLists
{
  LargeArray<std::size_t> Start;
  LargeArray<Index> Items;
};

// The points each point averages over: simple nodes their neighbours, edge nodes their
// two curve neighbours, everything else none (it stays).
template <typename Index>
StencilLists<Index> Stencils(std::size_t numberOfPoints, const long long* cellPoints, int cellSize,
  const Lists& around, const LargeArray<std::uint8_t>& types,
  const LargeArray<long long>& curveNeighbours, const std::vector<bool>& pinned)
{
  StencilLists<Index> stencil;
  stencil.Start.assign(numberOfPoints + 1, 0);
  auto upperBound = [&](std::size_t p) -> std::size_t
  {
    if (pinned[p] || types[p] == CornerNode)
    {
      return 0;
    }
    return types[p] == EdgeNode ? 2 : (cellSize - 1) * (around.Start[p + 1] - around.Start[p]);
  };
  for (std::size_t p = 0; p < numberOfPoints; ++p)
  {
    stencil.Start[p + 1] = stencil.Start[p] + upperBound(p);
  }
  stencil.Items.resize(stencil.Start.back());
  LargeArray<std::size_t> size(numberOfPoints, 0);
  vtkSMPTools::For(0, numberOfPoints,
    [&](std::size_t first, std::size_t past)
    {
      for (std::size_t p = first; p < past; ++p)
      {
        Index* out = stencil.Items.data() + stencil.Start[p];
        Index* end = out;
        if (upperBound(p) == 0)
        {
          continue;
        }
        if (types[p] == EdgeNode)
        {
          *end++ = static_cast<Index>(curveNeighbours[2 * p]);
          *end++ = static_cast<Index>(curveNeighbours[2 * p + 1]);
        }
        else
        {
          for (std::size_t i = around.Start[p]; i < around.Start[p + 1]; ++i)
          {
            const long long* cell = cellPoints + around.Items[i] * cellSize;
            for (int k = 0; k < cellSize; ++k)
            {
              if (cell[k] != static_cast<long long>(p))
              {
                *end++ = static_cast<Index>(cell[k]);
              }
            }
          }
          std::sort(out, end);
          end = std::unique(out, end);
        }
        size[p] = static_cast<std::size_t>(end - out);
      }
    });
  // Compact the lists.
  std::size_t next = 0;
  for (std::size_t p = 0; p < numberOfPoints; ++p)
  {
    const std::size_t from = stencil.Start[p];
    stencil.Start[p] = next;
    std::copy(stencil.Items.begin() + from, stencil.Items.begin() + from + size[p],
      stencil.Items.begin() + next);
    next += size[p];
  }
  stencil.Start[numberOfPoints] = next;
  stencil.Items.resize(next);
  return stencil;
}

template <typename Index>
class Smoother
{
public:
  Smoother(double* points, std::size_t numberOfPoints, const long long* cellPoints, int cellSize,
    std::size_t numberOfCells, const long long* pairs, const SmoothingSettings& settings)
    : Points(points)
    , NumberOfPoints(numberOfPoints)
    , CellPoints(cellPoints)
    , CellSize(cellSize)
    , NumberOfCells(numberOfCells)
    , Pairs(pairs)
    , Settings(settings)
  {
    this->Start.assign(points, points + 3 * numberOfPoints);
    this->Around = CellsAroundPoints(
      numberOfPoints, cellPoints, cellSize, numberOfCells, [](std::size_t) { return false; });
    LargeArray<std::uint8_t> types(numberOfPoints);
    LargeArray<long long> curveNeighbours(2 * numberOfPoints);
    ClassifyNodes<long long>(numberOfPoints, cellPoints, cellSize, numberOfCells, pairs,
      types.data(), curveNeighbours.data(), &this->Around);
    this->FindPlanes();
    this->Stencil = Stencils<Index>(
      numberOfPoints, cellPoints, cellSize, this->Around, types, curveNeighbours, this->Pinned);
    this->StartOrientation.resize(3 * numberOfCells);
    vtkSMPTools::For(0, numberOfCells,
      [&](std::size_t first, std::size_t past)
      {
        for (std::size_t c = first; c < past; ++c)
        {
          this->Orientation(this->Start.data(), c, this->StartOrientation.data() + 3 * c);
        }
      });
  }

  SmoothingReport Run()
  {
    SmoothingReport report;
    const int iterations = std::max(0, this->Settings.Iterations);
    if (iterations == 0)
    {
      return report;
    }
    auto start = std::chrono::steady_clock::now();
    const bool finished = this->Settings.Method == SmoothingMethod::WindowedSinc
      ? this->WindowedSinc(iterations, report)
      : this->Laplacian(iterations, report);
    report.PassesSeconds = SecondsSince(start);
    if (!finished)
    {
      report.Aborted = true;
      std::copy(this->Start.begin(), this->Start.end(), this->Points);
      return report;
    }
    start = std::chrono::steady_clock::now();
    report.PointsRestored += this->KeepRegions();
    report.RegionGuardSeconds = SecondsSince(start);
    if (this->Settings.PreventCrossings)
    {
      start = std::chrono::steady_clock::now();
      report.PointsRestored += this->UndoCrossings();
      report.CrossingGuardSeconds = SecondsSince(start);
    }
    return report;
  }

private:
  void Orientation(const double* x, std::size_t c, double out[3]) const
  {
    const long long* cell = this->CellPoints + c * this->CellSize;
    const double* a = x + 3 * cell[0];
    const double* b = x + 3 * cell[1];
    if (this->CellSize == 2)
    {
      for (int k = 0; k < 3; ++k)
      {
        out[k] = b[k] - a[k];
      }
      return;
    }
    const double* d = x + 3 * cell[2];
    const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    const double v[3] = { d[0] - a[0], d[1] - a[1], d[2] - a[2] };
    out[0] = u[1] * v[2] - u[2] * v[1];
    out[1] = u[2] * v[0] - u[0] * v[2];
    out[2] = u[0] * v[1] - u[1] * v[0];
  }

  // A cell keeps its orientation while its normal (2D: direction) keeps a positive
  // share of the original one: a flip or a collapse fails.
  bool Flipped(const double* x, std::size_t c) const
  {
    double now[3];
    this->Orientation(x, c, now);
    const double* then = this->StartOrientation.data() + 3 * c;
    const double dot = now[0] * then[0] + now[1] * then[1] + now[2] * then[2];
    const double original = then[0] * then[0] + then[1] * then[1] + then[2] * then[2];
    return dot <= 1e-3 * original;
  }

  void FindPlanes()
  {
    this->Pinned.assign(this->NumberOfPoints, false);
    this->PlaneCount.assign(this->NumberOfPoints, 0);
    this->PlaneNormals.assign(6 * this->NumberOfPoints, 0.0);
    const auto& planes = this->Settings.FixedPlanes;
    if (planes.empty())
    {
      return;
    }
    vtkSMPTools::For(0, this->NumberOfPoints,
      [&](std::size_t first, std::size_t past)
      {
        for (std::size_t p = first; p < past; ++p)
        {
          const double* x = this->Start.data() + 3 * p;
          int on = 0;
          for (const auto& plane : planes)
          {
            const double distance = plane[0] * x[0] + plane[1] * x[1] + plane[2] * x[2] - plane[3];
            if (std::fabs(distance) <= this->Settings.PlaneTolerance)
            {
              if (on < 2)
              {
                std::copy(plane.begin(), plane.begin() + 3, &this->PlaneNormals[6 * p + 3 * on]);
              }
              ++on;
            }
          }
          this->PlaneCount[p] = static_cast<std::uint8_t>(std::min(on, 2));
          this->Pinned[p] = on >= 3;
        }
      });
  }

  // Keeps vector v at point p along p's planes: in one plane, or along two planes' line.
  void AlongPlanes(std::size_t p, double v[3]) const
  {
    const double* n = &this->PlaneNormals[6 * p];
    if (this->PlaneCount[p] == 1)
    {
      const double across = v[0] * n[0] + v[1] * n[1] + v[2] * n[2];
      for (int k = 0; k < 3; ++k)
      {
        v[k] -= across * n[k];
      }
    }
    else if (this->PlaneCount[p] == 2)
    {
      const double* m = n + 3;
      const double line[3] = { n[1] * m[2] - n[2] * m[1], n[2] * m[0] - n[0] * m[2],
        n[0] * m[1] - n[1] * m[0] };
      const double length2 = line[0] * line[0] + line[1] * line[1] + line[2] * line[2];
      const double along =
        length2 > 0 ? (v[0] * line[0] + v[1] * line[1] + v[2] * line[2]) / length2 : 0.0;
      for (int k = 0; k < 3; ++k)
      {
        v[k] = along * line[k];
      }
    }
  }

  // Applies W, the constrained averaging operator, to y and hands each point's (W y)_p to
  // emit(p, value): every point with a stencil moves to its stencil's mean, as far as its
  // planes allow; the others keep their value. W is linear, so polynomials in it (the
  // windowed sinc filter) keep every constraint: fixed points stay and plane points keep
  // their offset across their planes.
  template <typename Real, typename Emit>
  void Average(const Real* y, Emit&& emit) const
  {
    vtkSMPTools::For(0, this->NumberOfPoints,
      [&](std::size_t first, std::size_t past)
      {
        for (std::size_t p = first; p < past; ++p)
        {
          const std::size_t begin = this->Stencil.Start[p], end = this->Stencil.Start[p + 1];
          const double own[3] = { y[3 * p], y[3 * p + 1], y[3 * p + 2] };
          if (begin == end)
          {
            emit(p, own);
            continue;
          }
          double mean[3] = { 0, 0, 0 };
          for (std::size_t i = begin; i < end; ++i)
          {
            const Real* q = y + 3 * this->Stencil.Items[i];
            mean[0] += q[0];
            mean[1] += q[1];
            mean[2] += q[2];
          }
          const double weight = 1.0 / static_cast<double>(end - begin);
          double move[3];
          for (int k = 0; k < 3; ++k)
          {
            move[k] = mean[k] * weight - own[k];
          }
          if (this->PlaneCount[p] != 0)
          {
            this->AlongPlanes(p, move);
          }
          const double value[3] = { own[0] + move[0], own[1] + move[1], own[2] + move[2] };
          emit(p, value);
        }
      });
  }

  // Bounds the distance of every point of x from its start and rounds x as it will be
  // stored.
  void Settle(double* x) const
  {
    const double limit = this->Settings.MaximumDisplacement;
    const bool round = this->Settings.RoundToFloat;
    vtkSMPTools::For(0, this->NumberOfPoints,
      [&](std::size_t first, std::size_t past)
      {
        for (std::size_t p = first; p < past; ++p)
        {
          const double* start = &this->Start[3 * p];
          double move[3] = { x[3 * p] - start[0], x[3 * p + 1] - start[1],
            x[3 * p + 2] - start[2] };
          const double length =
            std::sqrt(move[0] * move[0] + move[1] * move[1] + move[2] * move[2]);
          // Rounding to float moves a point by less than one unit in the last place of
          // its largest coordinate: keep that margin so the bound holds after rounding.
          const double margin = round
            ? 2.4e-7 * std::max({ std::fabs(start[0]), std::fabs(start[1]), std::fabs(start[2]) })
            : 0.0;
          const double bound = std::max(limit - margin, 0.0);
          const double scale = length > bound ? bound / length : 1.0;
          for (int k = 0; k < 3; ++k)
          {
            const double value = start[k] + scale * move[k];
            x[3 * p + k] = round ? static_cast<double>(static_cast<float>(value)) : value;
          }
        }
      });
  }

  bool Progress(int done, int total) const
  {
    if (this->Settings.Progress)
    {
      this->Settings.Progress(0.9 * done / total);
    }
    return !(this->Settings.AbortRequested && this->Settings.AbortRequested());
  }

  // The paper's passes x <- x + lambda (W x - x); a point whose move would flip a cell
  // keeps its previous position.
  bool Laplacian(int passes, SmoothingReport& report)
  {
    const double lambda = this->Settings.Relaxation;
    LargeArray<double> averaged(3 * this->NumberOfPoints);
    for (int pass = 0; pass < passes; ++pass)
    {
      this->Average(this->Points,
        [&](std::size_t p, const double* mean)
        {
          for (int k = 0; k < 3; ++k)
          {
            const double x = this->Points[3 * p + k];
            averaged[3 * p + k] = x + lambda * (mean[k] - x);
          }
        });
      this->Settle(averaged.data());
      report.FoldsPrevented += this->Refuse(averaged.data(), this->Points);
      std::copy(averaged.begin(), averaged.end(), this->Points);
      if (!this->Progress(pass + 1, passes))
      {
        return false;
      }
    }
    return true;
  }

  // Taubin's windowed sinc low-pass filter (as in VTK's vtkWindowedSincPolyDataFilter,
  // here over the constrained operator W): x = sum_j w_j c_j T_j(W) x0 / sum_j w_j c_j,
  // with T_j the Chebyshev polynomials (T_j+1 = 2 W T_j - T_j-1), c_j the Chebyshev
  // coefficients of the ideal low pass with cut-off k_PB on the spectrum of I - W, and w_j
  // a Nuttall window that damps the ripple of the truncated series. Points whose final
  // position flips a cell go back to their start.
  bool WindowedSinc(int degree, SmoothingReport& report)
  {
    const double theta = std::acos(1.0 - this->Settings.PassBand);
    const double pi = 3.14159265358979323846;
    std::vector<double> coefficient(degree + 1);
    double sum = 0;
    for (int j = 0; j <= degree; ++j)
    {
      const double c = j == 0 ? theta / pi : 2.0 * std::sin(j * theta) / (j * pi);
      const double a = j * pi / (degree + 1);
      const double window = 0.3635819 + 0.4891775 * std::cos(a) + 0.1365995 * std::cos(2 * a) +
        0.0106411 * std::cos(3 * a);
      coefficient[j] = c * window;
      sum += coefficient[j];
    }
    // The recurrence runs on displacements from the start, D_j = T_j x0 - x0. They are a
    // fraction of a voxel, so single precision holds them closer than the float output
    // is rounded, and a sweep moves less memory than one on positions in double. W is
    // linear and W x0 = x0 + g, so D_0 = 0, D_1 = g and D_j+1 = 2 W D_j - D_j-1 + 2 g;
    // the filtered position is x0 + sum_j c_j D_j / sum_j c_j. A point's D_j-1 is read
    // by that point only, so D_j+1 takes its place.
    const std::size_t size = 3 * this->NumberOfPoints;
    LargeArray<float> firstStep(size), previous(size, 0.0f), current(size), sumOfTerms(size);
    this->Average(this->Start.data(),
      [&](std::size_t p, const double* value)
      {
        for (std::size_t i = 3 * p; i < 3 * p + 3; ++i)
        {
          firstStep[i] = static_cast<float>(value[i - 3 * p] - this->Start[i]);
          current[i] = firstStep[i];
          sumOfTerms[i] = static_cast<float>(coefficient[1]) * firstStep[i];
        }
      });
    if (!this->Progress(1, degree))
    {
      return false;
    }
    for (int j = 2; j <= degree; ++j)
    {
      const float cj = static_cast<float>(coefficient[j]);
      this->Average(current.data(),
        [&](std::size_t p, const double* value)
        {
          for (std::size_t i = 3 * p; i < 3 * p + 3; ++i)
          {
            previous[i] = static_cast<float>(
              2.0 * (value[i - 3 * p] + firstStep[i]) - static_cast<double>(previous[i]));
            sumOfTerms[i] += cj * previous[i];
          }
        });
      std::swap(previous, current);
      if (!this->Progress(j, degree))
      {
        return false;
      }
    }
    // Points without a stencil keep a displacement of exactly zero, so they stay exactly.
    LargeArray<double> result(size);
    vtkSMPTools::For(0, size,
      [&](std::size_t first, std::size_t past)
      {
        for (std::size_t i = first; i < past; ++i)
        {
          result[i] = this->Start[i] + sumOfTerms[i] / sum;
        }
      });
    this->Settle(result.data());
    report.FoldsPrevented += this->Refuse(result.data(), this->Start.data());
    std::copy(result.begin(), result.end(), this->Points);
    return true;
  }

  // Cells among `cells` that are flipped in x, sorted.
  std::vector<long long> FlippedAmong(const double* x, const std::vector<long long>* cells) const
  {
    vtkSMPThreadLocal<std::vector<long long>> found;
    const std::size_t count = cells ? cells->size() : this->NumberOfCells;
    vtkSMPTools::For(0, count,
      [&](std::size_t first, std::size_t past)
      {
        std::vector<long long>& local = found.Local();
        for (std::size_t i = first; i < past; ++i)
        {
          const long long c = cells ? (*cells)[i] : static_cast<long long>(i);
          if (this->Flipped(x, c))
          {
            local.push_back(c);
          }
        }
      });
    std::vector<long long> flipped;
    for (const auto& local : found)
    {
      flipped.insert(flipped.end(), local.begin(), local.end());
    }
    std::sort(flipped.begin(), flipped.end());
    return flipped;
  }

  // Sets the points of `cells` in `x` back to `to`; returns the cells around the points
  // that changed (sorted, unique) and counts them in `changed`.
  std::vector<long long> Reset(
    double* x, const double* to, const std::vector<long long>& cells, std::size_t& changed) const
  {
    std::vector<long long> touched;
    for (const long long c : cells)
    {
      for (int k = 0; k < this->CellSize; ++k)
      {
        const long long p = this->CellPoints[c * this->CellSize + k];
        if (std::equal(x + 3 * p, x + 3 * p + 3, to + 3 * p))
        {
          continue;
        }
        std::copy(to + 3 * p, to + 3 * p + 3, x + 3 * p);
        ++changed;
        touched.insert(touched.end(), this->Around.Items.begin() + this->Around.Start[p],
          this->Around.Items.begin() + this->Around.Start[p + 1]);
      }
    }
    std::sort(touched.begin(), touched.end());
    touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
    return touched;
  }

  // Points of cells flipped in x take their `fallback` positions, until no cell is
  // flipped (the fallback state has none, so this ends). Returns the points reset.
  // (Stepping back only part of the way, tried too, leaves nearly touching cells that
  // volume meshers such as TetGen, with their own tolerances, take for contacts.)
  std::size_t Refuse(double* x, const double* fallback) const
  {
    std::size_t refused = 0;
    std::vector<long long> flipped = this->FlippedAmong(x, nullptr);
    while (!flipped.empty())
    {
      const std::vector<long long> touched = this->Reset(x, fallback, flipped, refused);
      flipped = this->FlippedAmong(x, &touched);
    }
    return refused;
  }

  // The points of `cells` go back to their start, then those of cells that this flips,
  // until none is flipped. Counts the points in `restored`; returns the cells around them.
  std::vector<long long> Restore(std::vector<long long> cells, std::size_t& restored)
  {
    std::vector<long long> around;
    while (!cells.empty())
    {
      const std::vector<long long> touched =
        this->Reset(this->Points, this->Start.data(), cells, restored);
      around.insert(around.end(), touched.begin(), touched.end());
      cells = this->FlippedAmong(this->Points, &touched);
    }
    return around;
  }

  // Closed regions (connected pieces of a material's surface) that kept less than half
  // their volume (2D: area) go back to their start: a region of a voxel or two is all
  // stair steps, and the low-pass filter would flatten it to nothing.
  std::size_t KeepRegions()
  {
    const MaterialRegions regions = NumberRegions(this->NumberOfPoints, this->CellPoints,
      this->CellSize, this->NumberOfCells, this->Pairs, &this->Around);
    const std::vector<bool> collapsed =
      this->CellSize == 3 ? this->LostHalfTheirVolume(regions) : this->LostHalfTheirArea(regions);
    std::vector<long long> cells;
    for (std::size_t side = 0; side < regions.OfSide.size(); ++side)
    {
      const long long r = regions.OfSide[side];
      if (!regions.Open[r] && collapsed[r])
      {
        cells.push_back(static_cast<long long>(side / 2));
      }
    }
    std::size_t restored = 0;
    this->Restore(cells, restored);
    return restored;
  }

  std::vector<bool> LostHalfTheirVolume(const MaterialRegions& regions) const
  {
    const std::vector<double> before =
      RegionVolumes(regions, this->Start.data(), this->CellPoints, this->NumberOfCells);
    const std::vector<double> after =
      RegionVolumes(regions, this->Points, this->CellPoints, this->NumberOfCells);
    std::vector<bool> lost(before.size());
    for (std::size_t r = 0; r < before.size(); ++r)
    {
      // The outside of the outermost region encloses a negative volume; it cannot collapse.
      lost[r] = before[r] > 0 && !(after[r] >= 0.5 * before[r]);
    }
    return lost;
  }

  // Regions are judged by their vector areas: with no plane normal to say which way round
  // a curve encloses its material, both sides of every curve are guarded.
  std::vector<bool> LostHalfTheirArea(const MaterialRegions& regions) const
  {
    const std::vector<double> before =
      RegionAreas(regions, this->Start.data(), this->CellPoints, this->NumberOfCells);
    const std::vector<double> after =
      RegionAreas(regions, this->Points, this->CellPoints, this->NumberOfCells);
    std::vector<bool> lost(before.size() / 3);
    for (std::size_t r = 0; r < lost.size(); ++r)
    {
      const double* b = &before[3 * r];
      const double* a = &after[3 * r];
      const double kept = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
      const double was = b[0] * b[0] + b[1] * b[1] + b[2] * b[2];
      lost[r] = was > 0 && !(kept >= 0.5 * was);
    }
    return lost;
  }

  // Points of crossing (or flipped) cells go back to their start until none is left.
  std::size_t UndoCrossings()
  {
    std::size_t restored = 0;
    // The first search covers the whole surface; later ones only the cells around the
    // points just restored, as nothing else changed.
    CrossingSearch search(this->Points, this->CellPoints, this->CellSize, this->NumberOfCells,
      DefaultCrossingTolerance, &this->Around);
    std::vector<char> changed;
    for (std::vector<std::size_t> found = search.FindAll(); !found.empty();
         found = search.FindAmong(changed))
    {
      changed.assign(this->NumberOfCells, 0);
      for (const long long c : this->Restore({ found.begin(), found.end() }, restored))
      {
        changed[c] = 1;
      }
    }
    return restored;
  }

  double* Points;
  std::size_t NumberOfPoints;
  const long long* CellPoints;
  int CellSize;
  std::size_t NumberOfCells;
  const long long* Pairs;
  const SmoothingSettings& Settings;
  LargeArray<double> Start;
  LargeArray<double> StartOrientation;  // per cell: normal (triangles) or direction
  Lists Around;                         // cells around each point
  StencilLists<Index> Stencil;          // points each point averages over
  std::vector<bool> Pinned;             // on three fixed planes
  std::vector<std::uint8_t> PlaneCount; // fixed planes through each point (at most 2 kept)
  LargeArray<double> PlaneNormals;      // 2 normals per point
};

template <typename Index>
SmoothingReport SmoothWith(double* points, std::size_t numberOfPoints, const long long* cellPoints,
  int cellSize, std::size_t numberOfCells, const long long* pairs,
  const SmoothingSettings& settings)
{
  const auto start = std::chrono::steady_clock::now();
  Smoother<Index> smoother(
    points, numberOfPoints, cellPoints, cellSize, numberOfCells, pairs, settings);
  const double setUp = SecondsSince(start);
  SmoothingReport report = smoother.Run();
  report.SetUpSeconds = setUp;
  return report;
}
}

SmoothingReport SmoothSurface(double* points, std::size_t numberOfPoints,
  const long long* cellPoints, int cellSize, std::size_t numberOfCells, const long long* pairs,
  const SmoothingSettings& settings)
{
  if (numberOfCells == 0 || (cellSize != 2 && cellSize != 3))
  {
    return {};
  }
  return numberOfPoints <= std::numeric_limits<std::uint32_t>::max()
    ? SmoothWith<std::uint32_t>(
        points, numberOfPoints, cellPoints, cellSize, numberOfCells, pairs, settings)
    : SmoothWith<std::uint64_t>(
        points, numberOfPoints, cellPoints, cellSize, numberOfCells, pairs, settings);
}
}
