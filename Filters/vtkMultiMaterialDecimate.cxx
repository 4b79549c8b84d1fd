#include "vtkMultiMaterialDecimate.h"

#include "Decimation.h"
#include "NodeClassification.h"
#include "PieceGhosts.h"
#include "SurfaceInput.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

vtkStandardNewMacro(vtkMultiMaterialDecimate);

int vtkMultiMaterialDecimate::RequestUpdateExtent(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->Superclass::RequestUpdateExtent(request, inputVector, outputVector);
  // The first piece takes the whole surface (the class description says why).
  m3c::RequestWholeSurfaceOnFirstPiece(
    outputVector->GetInformationObject(0), inputVector[0]->GetInformationObject(0));
  return 1;
}

vtkMultiMaterialDecimate::vtkMultiMaterialDecimate() = default;
vtkMultiMaterialDecimate::~vtkMultiMaterialDecimate() = default;

namespace
{
// NodeType of a triangle or segment mesh from its BoundaryLabels (sorted per cell so that
// the same two materials read alike).
void Classify(vtkPolyData* mesh, vtkCellArray* cells, int cellSize, vtkDataArray* labels)
{
  const vtkIdType count = cells->GetNumberOfCells();
  std::vector<long long> connectivity(static_cast<std::size_t>(count) * cellSize);
  std::vector<long long> pairs(2 * static_cast<std::size_t>(count));
  vtkSMPTools::For(0, count,
    [&](vtkIdType first, vtkIdType past)
    {
      for (vtkIdType c = first; c < past; ++c)
      {
        for (int k = 0; k < cellSize; ++k)
        {
          connectivity[c * cellSize + k] =
            cells->GetConnectivityArray()->GetComponent(c * cellSize + k, 0);
        }
        const long long a = static_cast<long long>(labels->GetComponent(c, 0));
        const long long b = static_cast<long long>(labels->GetComponent(c, 1));
        pairs[2 * c] = std::min(a, b);
        pairs[2 * c + 1] = std::max(a, b);
      }
    });
  auto types = vtkSmartPointer<vtkUnsignedCharArray>::New();
  types->SetName("NodeType");
  m3c::ResizeInHugePages(types, mesh->GetNumberOfPoints());
  m3c::ClassifyNodes<long long>(static_cast<std::size_t>(mesh->GetNumberOfPoints()),
    connectivity.data(), cellSize, static_cast<std::size_t>(count), pairs.data(),
    types->GetPointer(0));
  mesh->GetPointData()->AddArray(types);
}
}

int vtkMultiMaterialDecimate::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->AchievedReduction = 0.0;
  this->NumberOfRounds = 0;
  std::fill(this->PartTimes, this->PartTimes + 7, 0.0);
  if (!input || !output)
  {
    vtkErrorMacro("Needs a vtkPolyData input.");
    return 0;
  }
  if (m3c::RequestedPiece(outputVector->GetInformationObject(0)).Piece > 0)
  {
    return 1; // the first piece holds the whole surface
  }
  const vtkIdType numberOfPoints = input->GetNumberOfPoints();
  const vtkIdType triangles = input->GetNumberOfPolys();
  if (numberOfPoints == 0 && input->GetNumberOfCells() == 0)
  {
    return 1; // an empty surface (for example a failed filter upstream) stays empty
  }
  m3c::SurfaceArrays read;
  const std::string problem = m3c::ReadSurface(input, read);
  if (!problem.empty())
  {
    vtkErrorMacro("Cannot decimate this input: " << problem << ".");
    return 0;
  }
  vtkDataArray* labels = input->GetCellData()->GetArray("BoundaryLabels");
  if (read.CellSize == 2)
  {
    // 2D contours are passed through: the filter's rules are those of surfaces.
    output->ShallowCopy(input);
    Classify(output, output->GetLines(), 2, labels);
    return 1;
  }

  m3c::DecimationSettings settings;
  settings.Method = this->DecimationMethod == VERTEX_REMOVAL ? m3c::DecimationMethod::VertexRemoval
                                                             : m3c::DecimationMethod::EdgeCollapse;
  settings.TargetReduction = this->TargetReduction;
  settings.MaximumError = this->MaximumError >= VTK_DOUBLE_MAX
    ? std::numeric_limits<double>::infinity()
    : this->MaximumError;
  settings.PreventCrossings = this->PreventIntersections;
  settings.SinglePrecision = input->GetPoints()->GetDataType() == VTK_FLOAT;
  settings.Progress = [this](double done) { this->UpdateProgress(0.05 + 0.9 * done); };
  settings.AbortRequested = [this]() { return this->GetAbortExecute() != 0; };

  this->UpdateProgress(0.05);

  m3c::DecimatedSurface surface;
  try
  {
    surface = m3c::DecimateSurface(read.Points.data(), static_cast<std::size_t>(numberOfPoints),
      read.CellPoints.data(), static_cast<std::size_t>(triangles), read.Pairs.data(), settings);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("Cannot decimate: " << e.what() << ".");
    return 0;
  }
  if (surface.Aborted)
  {
    return 1;
  }
  this->NumberOfRounds = surface.Rounds;
  const double parts[7] = { surface.SetUpSeconds, surface.GridSeconds, surface.CostingSeconds,
    surface.SelectionSeconds, surface.CheckSeconds, surface.ConflictSeconds, surface.ApplySeconds };
  std::copy(parts, parts + 7, this->PartTimes);

  const vtkIdType keptPoints = static_cast<vtkIdType>(surface.KeptPoints.size());
  const vtkIdType keptTriangles = static_cast<vtkIdType>(surface.KeptTriangles.size());
  auto outPoints = vtkSmartPointer<vtkPoints>::New();
  outPoints->SetDataType(input->GetPoints()->GetDataType());
  m3c::ResizeInHugePages(outPoints->GetData(), keptPoints);
  for (vtkIdType p = 0; p < keptPoints; ++p)
  {
    outPoints->SetPoint(p, &surface.Points[3 * p]);
  }
  auto offsets = vtkSmartPointer<vtkIdTypeArray>::New();
  m3c::ResizeInHugePages(offsets, keptTriangles + 1);
  auto outIds = vtkSmartPointer<vtkIdTypeArray>::New();
  m3c::ResizeInHugePages(outIds, 3 * keptTriangles);
  for (vtkIdType c = 0; c <= keptTriangles; ++c)
  {
    offsets->SetValue(c, 3 * c);
  }
  std::copy(surface.Triangles.begin(), surface.Triangles.end(), outIds->GetPointer(0));
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  polys->SetData(offsets, outIds);
  output->SetPoints(outPoints);
  output->SetPolys(polys);

  vtkPointData* inPointData = input->GetPointData();
  vtkPointData* outPointData = output->GetPointData();
  outPointData->CopyAllocate(inPointData, keptPoints);
  for (vtkIdType p = 0; p < keptPoints; ++p)
  {
    outPointData->CopyData(inPointData, surface.KeptPoints[p], p);
  }
  vtkCellData* inCellData = input->GetCellData();
  vtkCellData* outCellData = output->GetCellData();
  outCellData->CopyAllocate(inCellData, keptTriangles);
  for (vtkIdType c = 0; c < keptTriangles; ++c)
  {
    outCellData->CopyData(inCellData, surface.KeptTriangles[c], c);
  }
  output->GetFieldData()->PassData(input->GetFieldData());
  Classify(output, polys, 3, outCellData->GetArray("BoundaryLabels"));

  this->AchievedReduction =
    triangles > 0 ? 1.0 - static_cast<double>(keptTriangles) / static_cast<double>(triangles) : 0.0;
  this->UpdateProgress(1.0);
  return 1;
}

void vtkMultiMaterialDecimate::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DecimationMethod: "
     << (this->DecimationMethod == VERTEX_REMOVAL ? "VertexRemoval" : "EdgeCollapse") << "\n";
  os << indent << "TargetReduction: " << this->TargetReduction << "\n";
  os << indent << "MaximumError: " << this->MaximumError << "\n";
  os << indent << "PreventIntersections: " << (this->PreventIntersections ? "On" : "Off") << "\n";
  os << indent << "AchievedReduction: " << this->AchievedReduction << "\n";
  os << indent << "NumberOfRounds: " << this->NumberOfRounds << "\n";
  os << indent << "PartTimes:";
  for (const double seconds : this->PartTimes)
  {
    os << " " << seconds;
  }
  os << "\n";
}
