#include "MeshMeasures.h"

#include "Vector3.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <unordered_map>
#include <utility>

namespace m3c
{
namespace
{
using Vec3 = Vector3;

struct Accumulator
{
  std::size_t Cells = 0;
  double Area = 0.0;
  // Kept unscaled (6 x volume in 3D, 2 x area in 2D) so that integer meshes sum exactly.
  double ScaledVolume = 0.0;
};
}

std::vector<MaterialMeasure> MeasureMaterials(const double* points, std::size_t numPoints,
  const long long* cellPoints, int cellSize, std::size_t numCells, const long long* boundaryLabels,
  long long background, const double planeNormal[3])
{
  if (cellSize != 2 && cellSize != 3)
  {
    throw std::invalid_argument("MeasureMaterials: cellSize must be 2 or 3");
  }
  Vec3 unitNormal = { 0.0, 0.0, 0.0 };
  if (cellSize == 2)
  {
    const Vec3 normal =
      planeNormal ? Vec3{ planeNormal[0], planeNormal[1], planeNormal[2] } : Vec3{ 0.0, 0.0, 0.0 };
    const double length = Norm(normal);
    if (!(length > 0.0))
    {
      throw std::invalid_argument("MeasureMaterials: planeNormal must be non-zero in 2D");
    }
    unitNormal = { normal[0] / length, normal[1] / length, normal[2] / length };
  }

  auto pointAt = [&](long long id) -> Vec3
  {
    if (id < 0 || static_cast<std::size_t>(id) >= numPoints)
    {
      throw std::out_of_range("MeasureMaterials: point id out of range");
    }
    return Load(points + 3 * static_cast<std::size_t>(id));
  };

  // Volumes relative to the bounding-box centre: the divergence-theorem terms then stay
  // small and cancel less, even when the mesh lies far from the origin.
  Vec3 centre = { 0.0, 0.0, 0.0 };
  if (numPoints > 0)
  {
    Vec3 lo = { points[0], points[1], points[2] };
    Vec3 hi = lo;
    for (std::size_t i = 1; i < numPoints; ++i)
    {
      for (int k = 0; k < 3; ++k)
      {
        lo[k] = std::min(lo[k], points[3 * i + k]);
        hi[k] = std::max(hi[k], points[3 * i + k]);
      }
    }
    for (int k = 0; k < 3; ++k)
    {
      centre[k] = 0.5 * (lo[k] + hi[k]);
    }
  }

  std::unordered_map<long long, Accumulator> byLabel;
  // Neighbouring cells mostly bound the same materials: the accumulators of the previous
  // cell's labels are at hand without a lookup (map nodes do not move).
  std::array<std::pair<long long, Accumulator*>, 2> recent = { { { background, nullptr },
    { background, nullptr } } };
  auto accumulatorOf = [&](long long label) -> Accumulator&
  {
    for (auto& entry : recent)
    {
      if (entry.second && entry.first == label)
      {
        return *entry.second;
      }
    }
    Accumulator& acc = byLabel[label];
    recent[1] = recent[0];
    recent[0] = { label, &acc };
    return acc;
  };
  for (std::size_t cell = 0; cell < numCells; ++cell)
  {
    const long long* ids = cellPoints + static_cast<std::size_t>(cellSize) * cell;
    double size = 0.0;
    double scaledVolume = 0.0; // outward of comp0
    if (cellSize == 3)
    {
      const Vec3 a = pointAt(ids[0]) - centre;
      const Vec3 b = pointAt(ids[1]) - centre;
      const Vec3 c = pointAt(ids[2]) - centre;
      size = 0.5 * Norm(Cross(b - a, c - a));
      scaledVolume = Dot(a, Cross(b, c));
    }
    else
    {
      const Vec3 a = pointAt(ids[0]) - centre;
      const Vec3 b = pointAt(ids[1]) - centre;
      size = Norm(b - a);
      // Outward of comp0 means comp0's boundary runs counter-clockwise seen from the
      // normal, which is where the shoelace term is positive.
      scaledVolume = Dot(Cross(a, b), unitNormal);
    }

    const long long comp0 = boundaryLabels[2 * cell];
    const long long comp1 = boundaryLabels[2 * cell + 1];
    if (comp0 != background)
    {
      Accumulator& acc = accumulatorOf(comp0);
      ++acc.Cells;
      acc.Area += size;
      // A cell with the same label on both sides encloses nothing for it.
      acc.ScaledVolume += comp1 == comp0 ? 0.0 : scaledVolume;
    }
    if (comp1 != background && comp1 != comp0)
    {
      Accumulator& acc = accumulatorOf(comp1);
      ++acc.Cells;
      acc.Area += size;
      acc.ScaledVolume -= scaledVolume;
    }
  }

  const double volumeScale = cellSize == 3 ? 1.0 / 6.0 : 0.5;
  std::vector<MaterialMeasure> result;
  result.reserve(byLabel.size());
  for (const auto& entry : byLabel)
  {
    result.push_back({ entry.first, entry.second.Cells, entry.second.Area,
      entry.second.ScaledVolume * volumeScale });
  }
  std::sort(result.begin(), result.end(),
    [](const MaterialMeasure& x, const MaterialMeasure& y) { return x.label < y.label; });
  return result;
}
}
