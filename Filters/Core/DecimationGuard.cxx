#include "DecimationGuard.h"

#include <vtkSMPTools.h>

#include <algorithm>

namespace m3c
{
namespace decimation
{
namespace
{
void BoxOf(const PlacedTriangle& n, double margin, double box[6])
{
  box[0] = std::min({ n.Corners[0][0], n.Corners[1][0], n.Corners[2][0] }) - margin;
  box[1] = std::max({ n.Corners[0][0], n.Corners[1][0], n.Corners[2][0] }) + margin;
  box[2] = std::min({ n.Corners[0][1], n.Corners[1][1], n.Corners[2][1] }) - margin;
  box[3] = std::max({ n.Corners[0][1], n.Corners[1][1], n.Corners[2][1] }) + margin;
  box[4] = std::min({ n.Corners[0][2], n.Corners[1][2], n.Corners[2][2] }) - margin;
  box[5] = std::max({ n.Corners[0][2], n.Corners[1][2], n.Corners[2][2] }) + margin;
}

// The union of the triangles' boxes, widened by margin.
void RegionOf(const std::vector<PlacedTriangle>& triangles, double margin, double region[6])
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
}

void DecimationGuard::Start()
{
  if (!this->On)
  {
    return;
  }
  const DecimationMesh& mesh = this->Mesh;
  const std::size_t numberOfTriangles = mesh.Tri.size();
  double edges = 0;
  for (const auto& t : mesh.Tri)
  {
    edges += Norm(mesh.X[t[1]] - mesh.X[t[0]]);
  }
  this->Tolerance = 1e-5 * edges / static_cast<double>(numberOfTriangles);
  this->Boxes.resize(numberOfTriangles);
  for (std::size_t t = 0; t < numberOfTriangles; ++t)
  {
    this->UpdateBox(static_cast<Id>(t));
  }
  this->ShapeGrid(numberOfTriangles);
}

void DecimationGuard::UpdateBox(Id t)
{
  if (!this->On)
  {
    return;
  }
  const DecimationMesh& mesh = this->Mesh;
  const V3& a = mesh.X[mesh.Tri[t][0]];
  const V3& b = mesh.X[mesh.Tri[t][1]];
  const V3& c = mesh.X[mesh.Tri[t][2]];
  const double box[6] = { std::min({ a[0], b[0], c[0] }), std::max({ a[0], b[0], c[0] }),
    std::min({ a[1], b[1], c[1] }), std::max({ a[1], b[1], c[1] }), std::min({ a[2], b[2], c[2] }),
    std::max({ a[2], b[2], c[2] }) };
  this->Boxes[t] = BoxGrid::Rounded(box, mesh.TriAlive[t] != 0);
}

// The grid's cells: about twice the mean edge of the live triangles, so that a triangle
// overlaps a few (reshaped as the triangles grow). The round's grid has the same cells
// or coarser ones, as many as it needs.
void DecimationGuard::ShapeGrid(std::size_t liveTriangles)
{
  const DecimationMesh& mesh = this->Mesh;
  double bounds[6] = { Infinity, -Infinity, Infinity, -Infinity, Infinity, -Infinity };
  for (std::size_t p = 0; p < mesh.X.size(); ++p)
  {
    if (mesh.Alive[p])
    {
      for (int k = 0; k < 3; ++k)
      {
        bounds[2 * k] = std::min(bounds[2 * k], mesh.X[p][k]);
        bounds[2 * k + 1] = std::max(bounds[2 * k + 1], mesh.X[p][k]);
      }
    }
  }
  double edges = 0;
  for (std::size_t t = 0; t < mesh.Tri.size(); ++t)
  {
    if (mesh.TriAlive[t])
    {
      edges += Norm(mesh.X[mesh.Tri[t][1]] - mesh.X[mesh.Tri[t][0]]);
    }
  }
  const double cellSize = 2.0 * edges / static_cast<double>(liveTriangles);
  this->Grid.Shape(bounds, cellSize, 2 * liveTriangles + 1);
  std::copy(bounds, bounds + 6, this->GridBounds);
  this->GridCellSize = cellSize;
  this->GridTriangles = liveTriangles;
}

void DecimationGuard::RefillGrid(std::size_t liveTriangles)
{
  if (!this->On)
  {
    return;
  }
  if (2 * liveTriangles <= this->GridTriangles)
  {
    this->ShapeGrid(liveTriangles);
  }
  this->Grid.Fill(this->Mesh.Tri.size(), this->Boxes.data());
}

bool DecimationGuard::StaysApart(Id u, const Option& option, Scratch& s) const
{
  const DecimationMesh& mesh = this->Mesh;
  double region[6]; // empty when only triangles go: then nothing is near
  RegionOf(s.Fresh, this->Tolerance, region);
  s.Near.clear();
  this->Grid.Find(region,
    [&](Id t)
    {
      if (mesh.Contains(t, u) || (option.Merge && mesh.Contains(t, option.Keep)))
      {
        return;
      }
      PlacedTriangle near;
      near.Triangle = t;
      for (int k = 0; k < 3; ++k)
      {
        near.Ids[k] = mesh.Tri[t][k];
        near.Corners[k] = mesh.X[near.Ids[k]];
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
        FacetsTouch(n.Corners, n.Ids, n.Plane, near.Corners, near.Ids, near.Plane, this->Tolerance))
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

void DecimationGuard::PlaceSteps(const std::vector<Outcome>& outcomes)
{
  this->RoundGrid.Shape(this->GridBounds, this->GridCellSize, 2 * outcomes.size() + 1);
  this->StepRegions.resize(outcomes.size());
  vtkSMPTools::For(0, outcomes.size(),
    [&](std::size_t first, std::size_t past)
    {
      for (std::size_t i = first; i < past; ++i)
      {
        double region[6];
        RegionOf(outcomes[i].Fresh, 0.0, region);
        this->StepRegions[i] = BoxGrid::Rounded(region, outcomes[i].Valid);
      }
    });
  this->RoundGrid.Fill(outcomes.size(), this->StepRegions.data());
}

bool DecimationGuard::MeetsEarlierStep(
  std::size_t step, const std::vector<Outcome>& outcomes, Scratch& s) const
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
}
}
