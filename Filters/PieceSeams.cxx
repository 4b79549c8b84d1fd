#include "PieceSeams.h"

#include "SurfaceInput.h"

#include "vtkAppendPolyData.h"
#include "vtkCleanPolyData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkMatrix3x3.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkPolyData.h"

#include <cmath>
#include <limits>

namespace m3c
{
void AddPieceBlock(
  vtkPolyData* surface, vtkImageData* image, const int block[6], const int whole[6], int flatAxis)
{
  // World = Origin + Direction * diag(Spacing) * index; the planes of constant index along
  // axis a have the world normal row a of the inverse of Direction * diag(Spacing).
  double indexToWorld[3][3], worldToIndex[3][3];
  const double* spacing = image->GetSpacing();
  const double* origin = image->GetOrigin();
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      indexToWorld[r][c] = image->GetDirectionMatrix()->GetElement(r, c) * spacing[c];
    }
  }
  vtkMath::Invert3x3(indexToWorld, worldToIndex);
  const double infinity = std::numeric_limits<double>::infinity();
  auto slabs = vtkSmartPointer<vtkDoubleArray>::New();
  slabs->SetName("PieceBlock");
  slabs->SetNumberOfComponents(5);
  for (int a = 0; a < 3; ++a)
  {
    const double* row = worldToIndex[a];
    const double length = std::sqrt(vtkMath::Dot(row, row));
    const double atOrigin = vtkMath::Dot(row, origin);
    const bool free = a == flatAxis;
    const double low =
      free || block[2 * a] == whole[2 * a] ? -infinity : (block[2 * a] + atOrigin) / length;
    const double high = free || block[2 * a + 1] == whole[2 * a + 1]
      ? infinity
      : (block[2 * a + 1] + atOrigin) / length;
    const double slab[5] = { row[0] / length, row[1] / length, row[2] / length, low, high };
    slabs->InsertNextTuple(slab);
  }
  surface->GetFieldData()->AddArray(slabs);
  auto reach = vtkSmartPointer<vtkDoubleArray>::New();
  reach->SetName("PieceReach");
  reach->InsertNextValue(0.0);
  surface->GetFieldData()->AddArray(reach);
}

bool ReadPieceBlock(vtkPolyData* surface, PieceBlock& block)
{
  vtkDataArray* slabs = FieldArray(surface, "PieceBlock", 5);
  vtkDataArray* reach = FieldArray(surface, "PieceReach", 1);
  if (!slabs || slabs->GetNumberOfTuples() != 3 || !reach || !(reach->GetComponent(0, 0) >= 0))
  {
    return false;
  }
  for (int a = 0; a < 3; ++a)
  {
    for (int k = 0; k < 3; ++k)
    {
      block.Axes[3 * a + k] = slabs->GetComponent(a, k);
    }
    block.Low[a] = slabs->GetComponent(a, 3);
    block.High[a] = slabs->GetComponent(a, 4);
  }
  block.Reach = reach->GetComponent(0, 0);
  return true;
}

void WidenPieceReach(vtkPolyData* surface, double distance)
{
  vtkDataArray* old = FieldArray(surface, "PieceReach", 1);
  if (!old)
  {
    return;
  }
  const double reach = old->GetComponent(0, 0) + distance;
  if (!std::isfinite(reach))
  {
    surface->GetFieldData()->RemoveArray("PieceReach");
    return;
  }
  auto widened = vtkSmartPointer<vtkDoubleArray>::New();
  widened->SetName("PieceReach");
  widened->InsertNextValue(reach);
  surface->GetFieldData()->AddArray(widened);
}

vtkSmartPointer<vtkPolyData> JoinPieces(const std::vector<vtkPolyData*>& pieces)
{
  vtkNew<vtkAppendPolyData> append;
  for (vtkPolyData* piece : pieces)
  {
    append->AddInputData(piece);
  }
  vtkNew<vtkCleanPolyData> merge; // keeps the types of point data, unlike the static one
  merge->SetInputConnection(append->GetOutputPort());
  merge->PointMergingOn();
  merge->ToleranceIsAbsoluteOn();
  merge->SetAbsoluteTolerance(0.0);
  merge->ConvertLinesToPointsOff();
  merge->ConvertPolysToLinesOff();
  merge->ConvertStripsToPolysOff();
  merge->Update();
  auto joined = vtkSmartPointer<vtkPolyData>::New();
  joined->ShallowCopy(merge->GetOutput());
  if (!pieces.empty())
  {
    joined->GetFieldData()->ShallowCopy(pieces.front()->GetFieldData());
    joined->GetFieldData()->RemoveArray("PieceBlock"); // the joined pieces are no block
    joined->GetFieldData()->RemoveArray("PieceReach");
  }
  if (joined->GetNumberOfCells() > 0)
  {
    AddNodeTypes(joined); // the seams' nodes see both sides now
  }
  return joined;
}
vtkMultiProcessController* RanksOf(const PieceRequest& request)
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  return request.Pieces > 1 && controller && controller->GetNumberOfProcesses() == request.Pieces &&
      controller->GetLocalProcessId() == request.Piece
    ? controller
    : nullptr;
}

vtkSmartPointer<vtkPolyData> GatherOnFirstRank(
  vtkMultiProcessController* controller, vtkPolyData* piece)
{
  std::vector<vtkSmartPointer<vtkDataObject>> gathered;
  controller->Gather(piece, gathered, 0);
  if (controller->GetLocalProcessId() != 0)
  {
    return vtkSmartPointer<vtkPolyData>::New();
  }
  std::vector<vtkPolyData*> pieces;
  for (const auto& rank : gathered)
  {
    if (auto* surface = vtkPolyData::SafeDownCast(rank))
    {
      pieces.push_back(surface);
    }
  }
  return JoinPieces(pieces);
}
}
