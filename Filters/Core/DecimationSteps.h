// The decimation's steps (Decimation.h) as its costs, rules and guards pass them around:
// a way to remove a node, the triangles it makes, the scratch space of a thread's
// checks, and what became of a step chosen in a round. Plain C++, header only.
#ifndef m3c_DecimationSteps_h
#define m3c_DecimationSteps_h

#include "DecimationMesh.h"
#include "TriangleContact.h"

#include <array>
#include <cstddef>
#include <utility>
#include <vector>

namespace m3c
{
namespace decimation
{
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
}
}

#endif
