#include "DecimationRegions.h"

#include "CompressedLists.h"
#include "MaterialRegions.h"

#include <algorithm>

namespace m3c
{
namespace decimation
{
void DecimationRegions::NumberRegions(
  const long long* triangles, const long long* materials, const CompressedLists& around)
{
  const DecimationMesh& mesh = this->Mesh;
  const MaterialRegions regions =
    m3c::NumberRegions(mesh.X.size(), triangles, 3, mesh.Tri.size(), materials, &around);
  this->Regions.resize(mesh.Tri.size());
  for (std::size_t t = 0; t < mesh.Tri.size(); ++t)
  {
    const std::size_t first = 2 * t + (mesh.OutOfFirst[t] ? 0 : 1);
    const std::size_t second = 2 * t + (mesh.OutOfFirst[t] ? 1 : 0);
    this->Regions[t] = { static_cast<Id>(regions.OfSide[first]),
      static_cast<Id>(regions.OfSide[second]) };
  }
  this->RegionOpen = regions.Open;
}

// Measured from VolumeOrigin, the mean of the points.
void DecimationRegions::MeasureRegions()
{
  const DecimationMesh& mesh = this->Mesh;
  for (const V3& x : mesh.X)
  {
    this->VolumeOrigin = this->VolumeOrigin + x;
  }
  this->VolumeOrigin = (1.0 / static_cast<double>(mesh.X.size())) * this->VolumeOrigin;
  this->RegionVolume.assign(this->RegionOpen.size(), 0.0);
  for (std::size_t t = 0; t < mesh.Tri.size(); ++t)
  {
    const V3 corners[3] = { mesh.X[mesh.Tri[t][0]], mesh.X[mesh.Tri[t][1]],
      mesh.X[mesh.Tri[t][2]] };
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
double DecimationRegions::VolumeUnder(Id t, const V3 corners[3]) const
{
  const V3 a = corners[0] - this->VolumeOrigin, b = corners[1] - this->VolumeOrigin,
           c = corners[2] - this->VolumeOrigin;
  const double volume = Dot(a, Cross(b, c)) / 6.0;
  return this->Mesh.OutOfFirst[t] ? volume : -volume;
}

// The change of the enclosed volume of each region the step touches, in s.VolumeChanges
// (sorted by region).
void DecimationRegions::RegionChanges(Id u, const Option& option, Scratch& s) const
{
  const DecimationMesh& mesh = this->Mesh;
  s.VolumeChanges.clear();
  auto add = [&](Id t, const V3 corners[3], double sign)
  {
    const double volume = sign * this->VolumeUnder(t, corners);
    s.VolumeChanges.emplace_back(this->Regions[t][0], volume);
    s.VolumeChanges.emplace_back(this->Regions[t][1], -volume);
  };
  auto addOld = [&](Id t)
  {
    const V3 corners[3] = { mesh.X[mesh.Tri[t][0]], mesh.X[mesh.Tri[t][1]],
      mesh.X[mesh.Tri[t][2]] };
    add(t, corners, -1.0);
  };
  for (const Id t : mesh.Around[u])
  {
    if (mesh.Contains(t, option.Keep))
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

bool DecimationRegions::KeepsRegions(Id u, const Option& option, Scratch& s) const
{
  this->RegionChanges(u, option, s);
  return this->KeepVolume(s.VolumeChanges);
}

bool DecimationRegions::KeepVolume(const std::vector<std::pair<Id, double>>& changes) const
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

void DecimationRegions::Apply(const std::vector<std::pair<Id, double>>& changes)
{
  for (const auto& [region, change] : changes)
  {
    this->RegionVolume[region] += change;
  }
}
}
}
