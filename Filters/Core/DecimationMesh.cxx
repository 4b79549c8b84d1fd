#include "DecimationMesh.h"

#include "CompressedLists.h"
#include "NodeClassification.h"

#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <unordered_map>
#include <utility>

namespace m3c
{
namespace decimation
{
DecimationMesh::DecimationMesh(const double* points, std::size_t numberOfPoints,
  const long long* triangles, std::size_t numberOfTriangles, const long long* materials,
  const std::vector<bool>& lockedPoints)
{
  if (numberOfPoints > static_cast<std::size_t>(std::numeric_limits<Id>::max()) ||
    numberOfTriangles > static_cast<std::size_t>(std::numeric_limits<Id>::max()))
  {
    throw std::invalid_argument("more than 2^31 - 1 points or triangles");
  }
  if (!lockedPoints.empty() && lockedPoints.size() != numberOfPoints)
  {
    throw std::invalid_argument("LockedPoints holds " + std::to_string(lockedPoints.size()) +
      " flags for " + std::to_string(numberOfPoints) + " points");
  }
  this->X.resize(numberOfPoints);
  for (std::size_t p = 0; p < numberOfPoints; ++p)
  {
    this->X[p] = Load(points + 3 * p);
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
}

// Keys of a triangle: its two materials and its pair, numbered densely so that the link
// condition can treat material surfaces and pair sheets alike: materials by their rank
// among the labels, pairs after them by their rank among the pairs. An atlas has a few
// hundred of each, so they are gathered in hash tables and only those are sorted.
void DecimationMesh::NumberKeys(const long long* materials)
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

void DecimationMesh::ClassifyCorners(const long long* triangles, const long long* materials,
  const CompressedLists& around, const std::vector<bool>& lockedPoints)
{
  LargeArray<std::uint8_t> types(this->X.size());
  LargeArray<long long> ordered(2 * this->Tri.size());
  for (std::size_t t = 0; t < this->Tri.size(); ++t)
  {
    // ClassifyNodes needs the same order for the same two materials.
    ordered[2 * t] = std::min(materials[2 * t], materials[2 * t + 1]);
    ordered[2 * t + 1] = std::max(materials[2 * t], materials[2 * t + 1]);
  }
  ClassifyNodes<long long>(
    this->X.size(), triangles, 3, this->Tri.size(), ordered.data(), types.data(), nullptr, &around);
  this->Corner.resize(this->X.size());
  for (std::size_t p = 0; p < types.size(); ++p)
  {
    this->Corner[p] = types[p] == CornerNode || (!lockedPoints.empty() && lockedPoints[p]);
  }
}

void DecimationMesh::ListTrianglesAround()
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
}

void DecimationMesh::NumberNodeMaterials()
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

void DecimationMesh::PairsAround(Id u, Id through, std::vector<Id>& pairs) const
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

void DecimationMesh::NeighboursOf(Id u, std::vector<Id>& neighbours) const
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
}
}
