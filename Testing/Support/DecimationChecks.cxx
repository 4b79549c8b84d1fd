#include "DecimationChecks.h"

#include "MeshChecks.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellLocator.h>
#include <vtkDataArray.h>
#include <vtkGenericCell.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>
#include <vector>

namespace mmtest
{
namespace
{
vtkIdType Root(std::vector<vtkIdType>& parent, vtkIdType i)
{
  while (parent[i] != i)
  {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}
}

std::map<long long, SurfaceTopology> MaterialTopology(vtkPolyData* mesh, long long background)
{
  vtkDataArray* labels = mesh->GetCellData()->GetArray("BoundaryLabels");
  std::map<long long, std::vector<vtkIdType>> cellsOf;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    for (int k = 0; k < 2; ++k)
    {
      const long long label = static_cast<long long>(labels->GetComponent(c, k));
      if (label != background)
      {
        cellsOf[label].push_back(c);
      }
    }
  }
  std::map<long long, SurfaceTopology> result;
  std::vector<vtkIdType> parent(mesh->GetNumberOfPoints());
  vtkNew<vtkIdList> ids;
  for (const auto& [label, cells] : cellsOf)
  {
    std::vector<vtkIdType> points;
    std::vector<std::pair<vtkIdType, vtkIdType>> edges;
    for (const vtkIdType c : cells)
    {
      mesh->GetCellPoints(c, ids);
      for (vtkIdType k = 0; k < 3; ++k)
      {
        const vtkIdType a = ids->GetId(k), b = ids->GetId((k + 1) % 3);
        points.push_back(a);
        edges.emplace_back(std::min(a, b), std::max(a, b));
      }
    }
    std::sort(points.begin(), points.end());
    points.erase(std::unique(points.begin(), points.end()), points.end());
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    for (const vtkIdType p : points)
    {
      parent[p] = p;
    }
    long long components = static_cast<long long>(points.size());
    for (const auto& [a, b] : edges)
    {
      const vtkIdType ra = Root(parent, a), rb = Root(parent, b);
      if (ra != rb)
      {
        parent[ra] = rb;
        --components;
      }
    }
    result[label] = { components,
      static_cast<long long>(points.size()) - static_cast<long long>(edges.size()) +
        static_cast<long long>(cells.size()) };
  }
  return result;
}

namespace
{
// Per region (each connected piece, through shared points, of each label's cells): the
// sum of measure(cell corners) over its cells, with the sign of the side it lies on.
template <typename Measure>
std::vector<double> RegionSums(vtkPolyData* mesh, Measure&& measure)
{
  vtkDataArray* labels = mesh->GetCellData()->GetArray("BoundaryLabels");
  std::map<long long, std::vector<std::pair<vtkIdType, double>>> cellsOf; // (cell, sign)
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    cellsOf[static_cast<long long>(labels->GetComponent(c, 0))].emplace_back(c, 1.0);
    cellsOf[static_cast<long long>(labels->GetComponent(c, 1))].emplace_back(c, -1.0);
  }
  std::vector<double> sums;
  std::vector<vtkIdType> parent(mesh->GetNumberOfPoints());
  vtkNew<vtkIdList> ids;
  for (const auto& [label, cells] : cellsOf)
  {
    for (const auto& [c, sign] : cells)
    {
      mesh->GetCellPoints(c, ids);
      for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
      {
        parent[ids->GetId(k)] = ids->GetId(k);
      }
    }
    for (const auto& [c, sign] : cells)
    {
      mesh->GetCellPoints(c, ids);
      for (vtkIdType k = 1; k < ids->GetNumberOfIds(); ++k)
      {
        parent[Root(parent, ids->GetId(k))] = Root(parent, ids->GetId(0));
      }
    }
    std::map<vtkIdType, double> sumOf; // by root point
    for (const auto& [c, sign] : cells)
    {
      mesh->GetCellPoints(c, ids);
      double x[3][3] = {};
      for (vtkIdType k = 0; k < ids->GetNumberOfIds() && k < 3; ++k)
      {
        mesh->GetPoint(ids->GetId(k), x[k]);
      }
      sumOf[Root(parent, ids->GetId(0))] += sign * measure(x);
    }
    for (const auto& [root, sum] : sumOf)
    {
      sums.push_back(sum);
    }
  }
  return sums;
}
}

std::vector<double> RegionVolumes(vtkPolyData* mesh)
{
  return RegionSums(mesh,
    [](const double x[3][3])
    {
      return (x[0][0] * (x[1][1] * x[2][2] - x[1][2] * x[2][1]) -
               x[0][1] * (x[1][0] * x[2][2] - x[1][2] * x[2][0]) +
               x[0][2] * (x[1][0] * x[2][1] - x[1][1] * x[2][0])) /
        6.0;
    });
}

std::vector<double> RegionAreas(vtkPolyData* mesh, const double planeNormal[3])
{
  // Segment a -> b leaves its first material on the left, seen against the plane normal:
  // a closed curve around a material runs counter-clockwise.
  return RegionSums(mesh,
    [planeNormal](const double x[3][3])
    {
      const double cross[3] = { x[0][1] * x[1][2] - x[0][2] * x[1][1],
        x[0][2] * x[1][0] - x[0][0] * x[1][2], x[0][0] * x[1][1] - x[0][1] * x[1][0] };
      return 0.5 *
        (cross[0] * planeNormal[0] + cross[1] * planeNormal[1] + cross[2] * planeNormal[2]);
    });
}

std::set<std::pair<long long, long long>> MaterialPairs(vtkPolyData* mesh)
{
  std::set<std::pair<long long, long long>> pairs;
  vtkDataArray* labels = mesh->GetCellData()->GetArray("BoundaryLabels");
  for (vtkIdType c = 0; labels && c < labels->GetNumberOfTuples(); ++c)
  {
    pairs.insert(std::minmax(static_cast<long long>(labels->GetComponent(c, 0)),
      static_cast<long long>(labels->GetComponent(c, 1))));
  }
  return pairs;
}

vtkIdType MissingCorners(vtkPolyData* before, vtkPolyData* after)
{
  auto corners = [](vtkPolyData* mesh)
  {
    std::set<std::array<double, 3>> found;
    vtkDataArray* types = mesh->GetPointData()->GetArray("NodeType");
    for (vtkIdType p = 0; types && p < mesh->GetNumberOfPoints(); ++p)
    {
      if (types->GetComponent(p, 0) == 2)
      {
        std::array<double, 3> x;
        mesh->GetPoint(p, x.data());
        found.insert(x);
      }
    }
    return found;
  };
  const auto was = corners(before), is = corners(after);
  vtkIdType missing = 0;
  for (const auto& x : was)
  {
    missing += is.count(x) == 0;
  }
  return missing;
}

namespace
{
// Largest distance from the sample points of `from` to the triangles of `to`.
double OneSided(vtkPolyData* from, vtkPolyData* to, vtkIdType maxSamples)
{
  vtkNew<vtkCellLocator> locator;
  locator->SetDataSet(to);
  locator->BuildLocator();
  const vtkIdType cells = from->GetNumberOfCells();
  const vtkIdType step = std::max<vtkIdType>(1, cells / std::max<vtkIdType>(1, maxSamples));
  // Serial: VTK 9.1 does not promise thread-safe closest-point queries.
  vtkNew<vtkGenericCell> cell;
  vtkNew<vtkIdList> ids;
  double worst = 0.0;
  for (vtkIdType c = 0; c < cells; c += step)
  {
    from->GetCellPoints(c, ids);
    double x[3][3];
    for (int k = 0; k < 3; ++k)
    {
      from->GetPoint(ids->GetId(k), x[k]);
    }
    double samples[7][3];
    for (int d = 0; d < 3; ++d)
    {
      for (int k = 0; k < 3; ++k)
      {
        samples[k][d] = x[k][d];
        samples[3 + k][d] = 0.5 * (x[k][d] + x[(k + 1) % 3][d]);
      }
      samples[6][d] = (x[0][d] + x[1][d] + x[2][d]) / 3.0;
    }
    for (auto& sample : samples)
    {
      double closest[3], distance2;
      vtkIdType found;
      int subId;
      locator->FindClosestPoint(sample, closest, cell, found, subId, distance2);
      worst = std::max(worst, std::sqrt(distance2));
    }
  }
  return worst;
}
}

double SampledHausdorff(vtkPolyData* a, vtkPolyData* b, vtkIdType maxSamples)
{
  return std::max(OneSided(a, b, maxSamples), OneSided(b, a, maxSamples));
}
DecimationReference::DecimationReference(vtkPolyData* input)
  : Mesh(input)
  , Pairs(MaterialPairs(input))
  , Topology(MaterialTopology(input, 0))
{
}

std::string DecimationProblems(
  const DecimationReference& reference, vtkPolyData* output, bool intersections)
{
  std::string problems;
  const auto report = CheckInvariants(output, 0, { intersections });
  if (!report.ok())
  {
    problems += Describe(report) + "\n";
  }
  if (MaterialPairs(output) != reference.Pairs)
  {
    problems += "the set of material pairs changed\n";
  }
  const auto after = MaterialTopology(output, 0);
  for (const auto& [label, topology] : reference.Topology)
  {
    const auto found = after.find(label);
    if (found == after.end())
    {
      problems += "label " + std::to_string(label) + " vanished\n";
    }
    else if (!(found->second == topology))
    {
      problems += "label " + std::to_string(label) + ": " + std::to_string(topology.components) +
        " components of Euler characteristic " + std::to_string(topology.euler) + " became " +
        std::to_string(found->second.components) + " of " + std::to_string(found->second.euler) +
        "\n";
    }
  }
  if (after.size() != reference.Topology.size())
  {
    problems += "labels appeared\n";
  }
  if (const vtkIdType missing = MissingCorners(reference.Mesh, output))
  {
    problems += std::to_string(missing) + " corners missing\n";
  }
  return problems;
}
}
