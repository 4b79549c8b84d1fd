#include "PieceGhosts.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataSetAttributes.h"
#include "vtkExtentTranslator.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <limits>
#include <numeric>
#include <vector>

namespace m3c
{
PieceRequest RequestedPiece(vtkInformation* outputInformation)
{
  using Pipeline = vtkStreamingDemandDrivenPipeline;
  PieceRequest request;
  if (outputInformation->Has(Pipeline::UPDATE_NUMBER_OF_PIECES()))
  {
    request.Piece = outputInformation->Get(Pipeline::UPDATE_PIECE_NUMBER());
    request.Pieces = outputInformation->Get(Pipeline::UPDATE_NUMBER_OF_PIECES());
  }
  if (outputInformation->Has(Pipeline::UPDATE_NUMBER_OF_GHOST_LEVELS()))
  {
    request.GhostLevels = outputInformation->Get(Pipeline::UPDATE_NUMBER_OF_GHOST_LEVELS());
  }
  return request;
}

void RequestWholeSurfaceOnFirstPiece(
  vtkInformation* outputInformation, vtkInformation* inputInformation)
{
  const PieceRequest piece = RequestedPiece(outputInformation);
  if (piece.Pieces > 1 && piece.Piece == 0)
  {
    using Pipeline = vtkStreamingDemandDrivenPipeline;
    inputInformation->Set(Pipeline::UPDATE_PIECE_NUMBER(), 0);
    inputInformation->Set(Pipeline::UPDATE_NUMBER_OF_PIECES(), 1);
    inputInformation->Set(Pipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
  }
}

bool BlockOfPiece(const PieceRequest& request, int ghostLevels, const int whole[6], int extent[6])
{
  std::copy(whole, whole + 6, extent);
  if (request.Pieces <= 1)
  {
    return true;
  }
  vtkNew<vtkExtentTranslator> translator;
  return translator->PieceToExtentThreadSafe(request.Piece, request.Pieces, ghostLevels,
           const_cast<int*>(whole), extent, vtkExtentTranslator::BLOCK_MODE, 0) != 0;
}

void MarkGhostCells(
  vtkPolyData* surface, vtkImageData* image, const int block[6], const int whole[6], int flatAxis)
{
  // The range of continuous index coordinates the block's cubes cover, open towards the
  // closing layer where the block reaches the whole extent's border.
  double low[3], high[3];
  for (int a = 0; a < 3; ++a)
  {
    const bool free = a == flatAxis;
    low[a] = free || block[2 * a] == whole[2 * a] ? -std::numeric_limits<double>::infinity()
                                                  : block[2 * a];
    high[a] = free || block[2 * a + 1] == whole[2 * a + 1] ? std::numeric_limits<double>::infinity()
                                                           : block[2 * a + 1];
  }
  // Index coordinates from world ones; a flat axis only orients, whatever its spacing.
  double spacing[3], toWorld[16], toIndex[16];
  image->GetSpacing(spacing);
  if (flatAxis >= 0)
  {
    spacing[flatAxis] = 1.0;
  }
  vtkImageData::ComputeIndexToPhysicalMatrix(
    image->GetOrigin(), spacing, image->GetDirectionMatrix()->GetData(), toWorld);
  vtkMatrix4x4::Invert(toWorld, toIndex);
  vtkCellArray* cells = surface->GetNumberOfPolys() > 0 ? surface->GetPolys() : surface->GetLines();
  vtkPoints* points = surface->GetPoints();
  const vtkIdType numberOfCells = cells->GetNumberOfCells();
  auto ghosts = vtkSmartPointer<vtkUnsignedCharArray>::New();
  ghosts->SetName(vtkDataSetAttributes::GhostArrayName());
  ghosts->SetNumberOfTuples(numberOfCells);
  unsigned char* ghost = ghosts->GetPointer(0);
  vtkSMPTools::For(0, numberOfCells,
    [&](vtkIdType first, vtkIdType past)
    {
      vtkNew<vtkIdList> ids;
      for (vtkIdType c = first; c < past; ++c)
      {
        cells->GetCellAtId(c, ids);
        double centroid[3] = { 0, 0, 0 };
        for (vtkIdType v = 0; v < ids->GetNumberOfIds(); ++v)
        {
          double p[3];
          points->GetPoint(ids->GetId(v), p);
          for (int k = 0; k < 3; ++k)
          {
            centroid[k] += p[k] / ids->GetNumberOfIds();
          }
        }
        bool inside = true;
        for (int a = 0; a < 3; ++a)
        {
          const double index = toIndex[4 * a] * centroid[0] + toIndex[4 * a + 1] * centroid[1] +
            toIndex[4 * a + 2] * centroid[2] + toIndex[4 * a + 3];
          inside = inside && index > low[a] && index < high[a];
        }
        ghost[c] = inside ? 0 : vtkDataSetAttributes::DUPLICATECELL;
      }
    });
  surface->GetCellData()->AddArray(ghosts);
}

void DropGhostCells(vtkPolyData* surface)
{
  vtkCellData* cellData = surface->GetCellData();
  auto* ghosts = vtkUnsignedCharArray::SafeDownCast(
    cellData->GetAbstractArray(vtkDataSetAttributes::GhostArrayName()));
  if (!ghosts)
  {
    return;
  }
  const bool lines = surface->GetNumberOfPolys() == 0;
  vtkCellArray* cells = lines ? surface->GetLines() : surface->GetPolys();
  const vtkIdType numberOfCells = cells->GetNumberOfCells();
  const vtkIdType numberOfPoints = surface->GetNumberOfPoints();
  // Kept cells in order; kept points numbered in order of their old ids.
  vtkNew<vtkIdList> keptCells, keptPoints;
  std::vector<vtkIdType> newId(numberOfPoints, -1);
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < numberOfCells; ++c)
  {
    if (!(ghosts->GetValue(c) & vtkDataSetAttributes::DUPLICATECELL))
    {
      keptCells->InsertNextId(c);
      cells->GetCellAtId(c, ids);
      for (vtkIdType v = 0; v < ids->GetNumberOfIds(); ++v)
      {
        newId[ids->GetId(v)] = 0;
      }
    }
  }
  for (vtkIdType p = 0; p < numberOfPoints; ++p)
  {
    if (newId[p] == 0)
    {
      newId[p] = keptPoints->GetNumberOfIds();
      keptPoints->InsertNextId(p);
    }
  }

  vtkNew<vtkPoints> points;
  points->SetDataType(surface->GetPoints()->GetDataType());
  points->SetNumberOfPoints(keptPoints->GetNumberOfIds());
  surface->GetPoints()->GetData()->GetTuples(keptPoints, points->GetData());
  vtkNew<vtkCellArray> kept;
  kept->AllocateExact(keptCells->GetNumberOfIds(), keptCells->GetNumberOfIds() * (lines ? 2 : 3));
  for (vtkIdType i = 0; i < keptCells->GetNumberOfIds(); ++i)
  {
    cells->GetCellAtId(keptCells->GetId(i), ids);
    for (vtkIdType v = 0; v < ids->GetNumberOfIds(); ++v)
    {
      ids->SetId(v, newId[ids->GetId(v)]);
    }
    kept->InsertNextCell(ids);
  }

  vtkNew<vtkPointData> pointData;
  pointData->CopyAllocate(surface->GetPointData(), keptPoints->GetNumberOfIds());
  vtkNew<vtkIdList> toPoints;
  toPoints->SetNumberOfIds(keptPoints->GetNumberOfIds());
  std::iota(toPoints->begin(), toPoints->end(), vtkIdType(0));
  pointData->CopyData(surface->GetPointData(), keptPoints, toPoints);
  cellData->RemoveArray(vtkDataSetAttributes::GhostArrayName());
  vtkNew<vtkCellData> keptCellData;
  keptCellData->CopyAllocate(cellData, keptCells->GetNumberOfIds());
  vtkNew<vtkIdList> toCells;
  toCells->SetNumberOfIds(keptCells->GetNumberOfIds());
  std::iota(toCells->begin(), toCells->end(), vtkIdType(0));
  keptCellData->CopyData(cellData, keptCells, toCells);

  surface->SetPoints(points);
  if (lines)
  {
    surface->SetLines(kept);
  }
  else
  {
    surface->SetPolys(kept);
  }
  surface->GetPointData()->ShallowCopy(pointData);
  surface->GetCellData()->ShallowCopy(keptCellData);
  surface->GetInformation()->Set(vtkDataObject::DATA_NUMBER_OF_GHOST_LEVELS(), 0);
}
}
