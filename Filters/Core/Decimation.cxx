#include "Decimation.h"

#include "CompressedLists.h"
#include "DecimationCosts.h"
#include "DecimationGuard.h"
#include "DecimationMesh.h"
#include "DecimationRegions.h"
#include "DecimationRules.h"
#include "DecimationSteps.h"
#include "LargeArrays.h"
#include "TriangleContact.h"
#include "WallClock.h"

#include <vtkSMPThreadLocal.h>
#include <vtkSMPTools.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

namespace m3c
{
namespace decimation
{
namespace
{
// The rounds over the mesh (DecimationMesh.h), with the costs (DecimationCosts.h), the
// rules (DecimationRules.h) and the guards of the regions' volumes (DecimationRegions.h)
// and of intersections (DecimationGuard.h).
class Decimator
{
public:
  Decimator(const double* points, std::size_t numberOfPoints, const long long* triangles,
    std::size_t numberOfTriangles, const long long* materials, const DecimationSettings& settings)
    : Settings(settings)
    , Mesh(points, numberOfPoints, triangles, numberOfTriangles, materials, settings.LockedPoints)
    , Regions(this->Mesh)
    , Guard(this->Mesh, settings.PreventCrossings)
    , Costs(this->Mesh, this->Settings)
  {
    // Both the node classes and the regions are found from the cells around each point.
    const CompressedLists around = CellsAroundPoints(
      numberOfPoints, triangles, 3, numberOfTriangles, [](std::size_t) { return false; });
    this->Mesh.ClassifyCorners(triangles, materials, around, settings.LockedPoints);
    this->Regions.NumberRegions(triangles, materials, around);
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

  // The triangles that change when u goes by `option`, with their new corners.
  void Changed(Id u, const Option& option, std::vector<PlacedTriangle>& fresh) const
  {
    const DecimationMesh& mesh = this->Mesh;
    fresh.clear();
    const Id v = option.Keep;
    auto add = [&](Id t)
    {
      PlacedTriangle n;
      n.Triangle = t;
      for (int k = 0; k < 3; ++k)
      {
        const Id p = mesh.Tri[t][k] == u ? v : mesh.Tri[t][k];
        n.Ids[k] = p;
        n.Corners[k] = p == v ? option.Position : mesh.X[p];
      }
      n.Plane = FacetOf(n.Corners);
      fresh.push_back(n);
    };
    for (const Id t : mesh.Around[u])
    {
      if (!mesh.Contains(t, v))
      {
        add(t);
      }
    }
    if (option.Merge)
    {
      for (const Id t : mesh.Around[v])
      {
        if (!mesh.Contains(t, u))
        {
          add(t);
        }
      }
    }
  }

  // True when some point of the triangles around p was marked in this round.
  bool Near(const LargeArray<int>& marks, Id p) const
  {
    for (const Id t : this->Mesh.Around[p])
    {
      for (const Id q : this->Mesh.Tri[t])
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
    if (noted && this->Passes(u, this->Costs.BestOf(u), s, outcome))
    {
      return;
    }
    this->Costs.OptionsOf(u, s);
    for (const Option& option : s.Options)
    {
      if ((!noted || option.Keep != this->Costs.BestOf(u).Keep) &&
        this->Passes(u, option, s, outcome))
      {
        return;
      }
    }
  }

  // Runs every check of removing u by `option`; on success, fills the outcome with it.
  bool Passes(Id u, const Option& option, Scratch& s, Outcome& outcome) const
  {
    this->Changed(u, option, s.Fresh);
    if (!KeepsTopology(this->Mesh, u, option, s) ||
      !KeepsNodeTypes(this->Mesh, u, option.Keep, s) || !KeepsShape(this->Mesh, s) ||
      !StaysInBounds(this->Settings, s) || !this->Regions.KeepsRegions(u, option, s))
    {
      return false;
    }
    double error = 0;
    if (this->Settings.MaximumError < Infinity)
    {
      error = this->Costs.PatchError(u, option, s);
      if (!(error <= this->Settings.MaximumError))
      {
        return false;
      }
    }
    if (this->Settings.PreventCrossings && !this->Guard.StaysApart(u, option, s))
    {
      return false;
    }
    outcome.Valid = true;
    outcome.Chosen = option;
    outcome.Error = static_cast<float>(error);
    outcome.Removed = static_cast<std::size_t>(std::count_if(this->Mesh.Around[u].begin(),
      this->Mesh.Around[u].end(), [&](Id t) { return this->Mesh.Contains(t, option.Keep); }));
    std::swap(outcome.Fresh, s.Fresh);
    std::swap(outcome.VolumeChanges, s.VolumeChanges);
    return true;
  }

  // Removes outcome.Node by the chosen option. It changes only the step's locked points
  // and their triangles (boxes included: the next round's grid reads them), so steps of
  // a round may be applied in parallel. The nodes whose cost may change are appended to
  // `touched`.
  void Apply(const Outcome& outcome, std::vector<Id>& touched)
  {
    DecimationMesh& mesh = this->Mesh;
    const Id u = outcome.Node;
    const Option& option = outcome.Chosen;
    const Id v = option.Keep;
    TriangleList& aroundV = mesh.Around[v];
    for (const Id t : mesh.Around[u])
    {
      if (mesh.Contains(t, v))
      {
        mesh.TriAlive[t] = 0;
        this->Guard.UpdateBox(t);
        for (const Id p : mesh.Tri[t])
        {
          if (p != u)
          {
            auto& list = mesh.Around[p];
            list.erase(std::find(list.begin(), list.end(), t));
          }
        }
      }
      else
      {
        std::replace(mesh.Tri[t].begin(), mesh.Tri[t].end(), u, v);
        aroundV.push_back(t);
      }
    }
    mesh.Around[u].clear();
    mesh.Alive[u] = 0;
    this->Costs.Apply(outcome);
    mesh.X[v] = option.Position;
    for (const PlacedTriangle& n : outcome.Fresh)
    {
      this->Guard.UpdateBox(n.Triangle);
    }
    touched.push_back(v);
    for (const Id t : aroundV)
    {
      for (const Id p : mesh.Tri[t])
      {
        touched.push_back(p);
      }
    }
  }

  const DecimationSettings Settings;
  DecimationMesh Mesh;
  DecimationRegions Regions;
  DecimationGuard Guard;
  DecimationCosts Costs;
  LargeArray<std::uint8_t> Stuck;
  int Round = 0;
  LargeArray<int> LockRound;  // the last round in which a step locked the point (see Run)
  LargeArray<int> MovedRound; // the last round in which a merge moved the point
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
  const std::size_t numberOfPoints = this->Mesh.X.size();
  this->Mesh.ListTrianglesAround();
  this->Costs.Start();
  this->Stuck.assign(numberOfPoints, 0);
  this->LockRound.assign(numberOfPoints, -1);
  this->MovedRound.assign(numberOfPoints, -1);
}

// The target, and every node that may move marked for costing.
void Decimator::StartRounds()
{
  const std::size_t numberOfPoints = this->Mesh.X.size();
  const std::size_t numberOfTriangles = this->Mesh.Tri.size();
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
    if (this->Mesh.Alive[p] && !this->Mesh.Corner[p])
    {
      loop.Dirty.push_back(static_cast<Id>(p));
    }
  }
}

// What the checks and costs measure against: the regions' volumes, the contact tolerance,
// the triangles' boxes and grid, the points' quadrics.
void Decimator::PrepareMeasures()
{
  this->Regions.MeasureRegions();
  this->Guard.Start();
  this->Costs.MeasureQuadrics();
}

// The live triangles in the grid by their boxes now (reshaped when half are gone).
void Decimator::RefillGrid()
{
  this->Guard.RefillGrid(this->Loop.Alive);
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
        const double c = this->Costs.NodeCost(loop.Dirty[i], s);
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
  for (std::size_t p = 0; p < this->Mesh.X.size(); ++p)
  {
    if (this->Mesh.Alive[p] && !this->Stuck[p] && loop.Cost[p] < Infinity)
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
      for (const Id t : this->Mesh.Around[u])
      {
        for (const Id p : this->Mesh.Tri[t])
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
  this->Guard.PlaceSteps(outcomes);
  vtkSMPTools::For(0, outcomes.size(),
    [&](std::size_t first, std::size_t past)
    {
      Scratch& s = loop.Scratches.Local();
      for (std::size_t i = first; i < past; ++i)
      {
        outcomes[i].Conflict = outcomes[i].Valid && this->Guard.MeetsEarlierStep(i, outcomes, s);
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
      !this->Regions.KeepVolume(outcome.VolumeChanges))
    {
      continue;
    }
    if (merge)
    {
      this->MovedRound[outcome.Chosen.Keep] = this->Round;
    }
    this->Regions.Apply(outcome.VolumeChanges);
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
      if (this->Mesh.Alive[p])
      {
        this->Stuck[p] = 0;
        if (!loop.IsDirty[p] && !this->Mesh.Corner[p])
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
      static_cast<double>(this->Mesh.Tri.size() - loop.Alive) / static_cast<double>(loop.ToRemove));
  }
}

// The surviving points and triangles, in input order.
void Decimator::Output(DecimatedSurface& result) const
{
  const DecimationMesh& mesh = this->Mesh;
  LargeArray<long long> newId(mesh.X.size(), -1);
  for (std::size_t p = 0; p < mesh.X.size(); ++p)
  {
    if (mesh.Alive[p])
    {
      newId[p] = static_cast<long long>(result.KeptPoints.size());
      result.KeptPoints.push_back(static_cast<long long>(p));
      result.Points.insert(result.Points.end(), { mesh.X[p][0], mesh.X[p][1], mesh.X[p][2] });
    }
  }
  for (std::size_t t = 0; t < mesh.Tri.size(); ++t)
  {
    if (mesh.TriAlive[t])
    {
      result.KeptTriangles.push_back(static_cast<long long>(t));
      for (const Id p : mesh.Tri[t])
      {
        result.Triangles.push_back(newId[p]);
      }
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
  decimation::Decimator decimator(
    points, numberOfPoints, triangles, numberOfTriangles, materials, settings);
  const double prepared = SecondsSince(start);
  DecimatedSurface result = decimator.Run();
  result.SetUpSeconds += prepared;
  return result;
}
}
