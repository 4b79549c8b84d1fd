// The installed module, used from a downstream project: reads a phantom of Data/ with
// vtkMultiMaterialImageReader, meshes it with vtkMultiMaterialMarchingCubes and checks
// the surface against the counts of the phantom's baseline (those of the build tree's
// regression test) and against the contract (triangles only, every material closed).
//
// Usage: downstream PHANTOM.vti POINTS TRIANGLES   (prints a line, returns 0 when all holds)
//
// SPDX-License-Identifier: BSD-3-Clause
#include <vtkMultiMaterialImageReader.h>
#include <vtkMultiMaterialMarchingCubes.h>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <cstdlib>
#include <iostream>
#include <map>
#include <set>
#include <utility>

namespace
{
using Interface = std::pair<long long, long long>;
using DirectedEdge = std::pair<vtkIdType, vtkIdType>;

Interface InterfaceOf(vtkPolyData* surface, vtkIdType cell)
{
  vtkDataArray* labels = surface->GetCellData()->GetArray("BoundaryLabels");
  return { static_cast<long long>(labels->GetComponent(cell, 0)),
    static_cast<long long>(labels->GetComponent(cell, 1)) };
}

// Materials (other than the background) whose triangles, each turned outward of the
// material, leave a directed edge more often than its opposite: the open ones.
std::set<long long> OpenMaterials(vtkPolyData* surface, long long background)
{
  std::map<long long, std::map<DirectedEdge, int>> edgesByMaterial;
  vtkCellArray* triangles = surface->GetPolys();
  for (vtkIdType cell = 0; cell < triangles->GetNumberOfCells(); ++cell)
  {
    vtkIdType count;
    const vtkIdType* ids;
    triangles->GetCellAtId(cell, count, ids);
    const Interface sides = InterfaceOf(surface, cell);
    // The normal points out of component 0, so its edges run the triangle's way round;
    // component 1 sees them the other way round.
    for (int k = 0; k < 3; ++k)
    {
      const vtkIdType a = ids[k], b = ids[(k + 1) % 3];
      ++edgesByMaterial[sides.first][{ a, b }];
      ++edgesByMaterial[sides.second][{ b, a }];
    }
  }
  std::set<long long> open;
  for (const auto& [material, edges] : edgesByMaterial)
  {
    for (const auto& [edge, count] : edges)
    {
      const auto opposite = edges.find({ edge.second, edge.first });
      if (material != background && (opposite == edges.end() || opposite->second != count))
      {
        open.insert(material);
      }
    }
  }
  return open;
}

bool Check(bool holds, const char* what)
{
  if (!holds)
  {
    std::cerr << "downstream: " << what << '\n';
  }
  return holds;
}
}

int main(int argc, char* argv[])
{
  if (argc != 4)
  {
    std::cerr << "usage: downstream PHANTOM.vti POINTS TRIANGLES\n";
    return 2;
  }
  const vtkIdType points = std::atoll(argv[2]), triangles = std::atoll(argv[3]);
  vtkNew<vtkMultiMaterialImageReader> phantom;
  phantom->SetFileName(argv[1]);
  vtkNew<vtkMultiMaterialMarchingCubes> extractor;
  extractor->SetInputConnection(phantom->GetOutputPort());
  extractor->Update();
  vtkPolyData* surface = extractor->GetOutput();

  const bool ok = Check(triangles > 0, "no triangles expected") &&
    Check(
      surface->GetNumberOfPolys() == surface->GetNumberOfCells(), "cells other than triangles") &&
    Check(surface->GetNumberOfPolys() == triangles, "triangle count differs") &&
    Check(surface->GetNumberOfPoints() == points, "point count differs") &&
    Check(OpenMaterials(surface, extractor->GetBackgroundLabel()).empty(), "a material is open");
  if (ok)
  {
    std::cout << "downstream: " << extractor->GetNumberOfMaterials() << " materials, "
              << surface->GetNumberOfPolys() << " triangles, every material closed\n";
  }
  return ok ? 0 : 1;
}
