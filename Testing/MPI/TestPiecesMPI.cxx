// The three filters over MPI ranks with VTK's vtkMPIController, without ParaView
// (Documentation/Pieces.md). Run as mpiexec -np N TestPiecesMPI: every rank extracts,
// smooths and decimates its piece of a random many-material volume (rotated,
// anisotropic) and of the AAL atlas; the first rank gathers the pieces (VTK's Gather)
// and requires the extraction and the smoothing to be the serial ones, triangle for
// triangle and bit for bit, and the decimated surface, which the first rank holds whole,
// to keep everything decimation keeps (crossings included) and to reach the serial run's
// reduction within 2 points; the material extraction, which gathers on the first rank,
// gives the serial materials. Exit status 0 when every check holds on every rank.
#include "DecimationChecks.h"
#include "FilterChain.h"
#include "MeshChecks.h"
#include "PieceSeams.h"
#include "TestImages.h"
#include "vtkMultiMaterialExtractMaterial.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCommunicator.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkMPIController.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTypeInt32Array.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace
{
// A triangle by its points' coordinates (sorted) and its two labels: equal lists mean
// the same triangles whatever the point numbering and the cell order.
using TriangleKey = std::pair<std::array<std::array<double, 3>, 3>, std::array<double, 2>>;

std::vector<TriangleKey> TriangleKeys(vtkPolyData* mesh)
{
  std::vector<TriangleKey> keys;
  vtkDataArray* labels = mesh->GetCellData()->GetArray("BoundaryLabels");
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < mesh->GetNumberOfPolys(); ++c)
  {
    mesh->GetPolys()->GetCellAtId(c, ids);
    TriangleKey key;
    for (int k = 0; k < 3; ++k)
    {
      mesh->GetPoint(ids->GetId(k), key.first[k].data());
    }
    std::sort(key.first.begin(), key.first.end());
    key.second = { labels->GetComponent(c, 0), labels->GetComponent(c, 1) };
    keys.push_back(key);
  }
  std::sort(keys.begin(), keys.end());
  return keys;
}

class Checks
{
public:
  explicit Checks(vtkMultiProcessController* controller)
    : Controller(controller)
  {
  }

  void Expect(bool holds, const std::string& what)
  {
    std::printf("rank %d: %s: %s\n", this->Controller->GetLocalProcessId(), holds ? "ok" : "FAILED",
      what.c_str());
    std::fflush(stdout);
    this->Failures += holds ? 0 : 1;
  }

  // The pieces of every rank's `step`, joined on the first rank (empty elsewhere).
  vtkSmartPointer<vtkPolyData> Gathered(vtkAlgorithm* step)
  {
    const int rank = this->Controller->GetLocalProcessId();
    step->UpdatePiece(rank, this->Controller->GetNumberOfProcesses(), 0);
    auto piece = vtkSmartPointer<vtkPolyData>::New();
    piece->ShallowCopy(step->GetOutputDataObject(0));
    std::vector<vtkSmartPointer<vtkDataObject>> pieces;
    this->Controller->Gather(piece, pieces, 0);
    std::vector<vtkPolyData*> surfaces;
    for (const auto& object : pieces)
    {
      surfaces.push_back(vtkPolyData::SafeDownCast(object));
    }
    return rank == 0 ? m3c::JoinPieces(surfaces) : vtkSmartPointer<vtkPolyData>::New();
  }

  // Every rank's failures, on every rank.
  int AllFailures()
  {
    int all = 0;
    this->Controller->AllReduce(&this->Failures, &all, 1, vtkCommunicator::SUM_OP);
    return all;
  }

private:
  vtkMultiProcessController* Controller;
  int Failures = 0;
};

// The cells of each material block of the extraction filter's output.
std::vector<vtkIdType> BlockCells(vtkMultiMaterialExtractMaterial* split)
{
  std::vector<vtkIdType> cells;
  for (unsigned int b = 0; b < split->GetOutput()->GetNumberOfBlocks(); ++b)
  {
    cells.push_back(vtkPolyData::SafeDownCast(split->GetOutput()->GetBlock(b))->GetNumberOfCells());
  }
  return cells;
}

// The materials of `surface`'s output, this rank's piece of every rank.
std::vector<vtkIdType> MaterialCells(vtkAlgorithm* surface, vtkMultiProcessController* controller)
{
  vtkNew<vtkMultiMaterialExtractMaterial> split;
  split->SetInputConnection(surface->GetOutputPort());
  split->UpdatePiece(controller->GetLocalProcessId(), controller->GetNumberOfProcesses(), 0);
  return BlockCells(split);
}

// The materials of a surface in this process, in one piece.
std::vector<vtkIdType> MaterialCells(vtkPolyData* surface)
{
  vtkNew<vtkMultiMaterialExtractMaterial> split;
  split->SetInputData(surface);
  split->Update();
  return BlockCells(split);
}

void CheckImage(Checks& checks, vtkMultiProcessController* controller, vtkImageData* image,
  const std::string& name)
{
  const bool first = controller->GetLocalProcessId() == 0;
  mmtest::FilterChain pieces(image, 20, 0.9);
  const auto extracted = checks.Gathered(pieces.Extract);
  const auto smoothed = checks.Gathered(pieces.Smooth);
  const auto decimated = checks.Gathered(pieces.Decimate);
  // The extraction filter gathers the ranks' pieces on the first rank: every rank calls it.
  const auto smoothedMaterials = MaterialCells(pieces.Smooth, controller);
  const auto decimatedMaterials = MaterialCells(pieces.Decimate, controller);
  if (!first)
  {
    checks.Expect(pieces.Decimate->GetOutput()->GetNumberOfCells() == 0,
      name + ": decimation leaves this rank's output empty, the first holds it");
    checks.Expect(smoothedMaterials.empty() && decimatedMaterials.empty(),
      name + ": material extraction leaves this rank's output empty");
    return;
  }
  checks.Expect(!decimatedMaterials.empty() && decimatedMaterials == MaterialCells(decimated),
    name + ": the materials of the decimated ranks, on the first, are those of its surface");
  mmtest::FilterChain serial(image, 20, 0.9);
  serial.Decimate->Update();
  checks.Expect(TriangleKeys(extracted) == TriangleKeys(serial.Extract->GetOutput()),
    name + ": the gathered extraction is the serial one");
  checks.Expect(TriangleKeys(smoothed) == TriangleKeys(serial.Smooth->GetOutput()),
    name + ": the gathered smoothing is the serial one, bit for bit");
  checks.Expect(smoothedMaterials == MaterialCells(serial.Smooth->GetOutput()),
    name + ": the materials of the smoothed ranks, gathered, are the serial ones");
  const std::string problems =
    mmtest::DecimationProblems(mmtest::DecimationReference(serial.Smooth->GetOutput()), decimated);
  checks.Expect(problems.empty(), name + ": the decimated surface keeps the contract " + problems);
  const double triangles = static_cast<double>(serial.Smooth->GetOutput()->GetNumberOfPolys());
  const double reduction = 1.0 - decimated->GetNumberOfPolys() / triangles;
  const double serialReduction = serial.Decimate->GetAchievedReduction();
  checks.Expect(std::fabs(reduction - serialReduction) <= 0.02 && reduction <= 0.9 + 0.002,
    name + ": reduction " + std::to_string(reduction) + " against " +
      std::to_string(serialReduction) + " in one piece");
  checks.Expect(std::fabs(pieces.Decimate->GetAchievedReduction() - reduction) < 1e-12,
    name + ": AchievedReduction is the whole surface's");
}
}

int main(int argc, char* argv[])
{
  vtkNew<vtkMPIController> controller;
  controller->Initialize(&argc, &argv);
  vtkMultiProcessController::SetGlobalController(controller);
  Checks checks(controller);
  checks.Expect(controller->GetNumberOfProcesses() > 1, "runs on several ranks");

  const int dims[3] = { 37, 29, 41 };
  const auto random = mmtest::MakeImage<vtkTypeInt32Array>(
    dims, mmtest::RandomLabels(dims, 40, 0.02, 11), mmtest::Rotated(false));
  CheckImage(checks, controller, random, "random volume");
  if (auto atlas = mmtest::ReadAtlas("aal.nii.gz"))
  {
    CheckImage(checks, controller, atlas, "AAL");
  }
  else
  {
    checks.Expect(false, "the AAL atlas of mricron-data is installed");
  }
  const int failures = checks.AllFailures();
  controller->Finalize();
  return failures == 0 ? 0 : 1;
}
