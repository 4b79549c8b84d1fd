#include "vtkMultiMaterialSmooth.h"

#include "NodeClassification.h"
#include "PieceGhosts.h"
#include "PieceSeams.h"
#include "SurfaceInput.h"
#include "SurfaceSmoothing.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <array>
#include <cmath>

vtkStandardNewMacro(vtkMultiMaterialSmooth);

int vtkMultiMaterialSmooth::RequestUpdateExtent(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->Superclass::RequestUpdateExtent(request, inputVector, outputVector);
  const m3c::PieceRequest piece = m3c::RequestedPiece(outputVector->GetInformationObject(0));
  if (piece.Pieces > 1)
  {
    inputVector[0]->GetInformationObject(0)->Set(
      vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(),
      piece.GhostLevels + this->GetGhostLevelsNeeded());
  }
  return 1;
}

int vtkMultiMaterialSmooth::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->NumberOfFoldsPrevented = 0;
  this->NumberOfPointsRestored = 0;
  std::fill(this->PartTimes, this->PartTimes + 4, 0.0);
  output->Initialize();

  if (this->NumberOfIterations < 0)
  {
    vtkErrorMacro(
      "NumberOfIterations must not be negative, not " << this->NumberOfIterations << ".");
    return 0;
  }
  if (this->SmoothingMethod == LAPLACIAN &&
    !(this->RelaxationFactor > 0.0 && this->RelaxationFactor <= 1.0))
  {
    vtkErrorMacro("RelaxationFactor must lie in (0, 1], not " << this->RelaxationFactor << ".");
    return 0;
  }
  if (this->SmoothingMethod == WINDOWED_SINC && !(this->PassBand > 0.0 && this->PassBand < 2.0))
  {
    vtkErrorMacro("PassBand must lie in (0, 2), not " << this->PassBand << ".");
    return 0;
  }
  if (!(this->ConstraintDistance >= 0.0))
  {
    vtkErrorMacro(
      "ConstraintDistance must not be negative, not " << this->ConstraintDistance << ".");
    return 0;
  }
  if (input->GetNumberOfPoints() == 0 && input->GetNumberOfCells() == 0)
  {
    return 1; // nothing to smooth, for example an image with one material only
  }

  m3c::SurfaceArrays surface;
  const std::string problem = m3c::ReadSurface(input, surface);
  if (!problem.empty())
  {
    vtkErrorMacro("Cannot smooth this input: " << problem << ".");
    return 0;
  }

  m3c::SmoothingSettings settings;
  settings.Method = this->SmoothingMethod == WINDOWED_SINC ? m3c::SmoothingMethod::WindowedSinc
                                                           : m3c::SmoothingMethod::Laplacian;
  settings.Iterations = this->NumberOfIterations;
  settings.Relaxation = this->RelaxationFactor;
  settings.PassBand = this->PassBand;
  settings.PreventCrossings = this->PreventIntersections;
  settings.RoundToFloat = input->GetPoints()->GetDataType() == VTK_FLOAT;
  vtkDataArray* spacing = m3c::FieldArray(input, "VoxelSpacing", 3);
  double smallestSpacing = 0.0;
  if (spacing)
  {
    smallestSpacing = VTK_DOUBLE_MAX;
    for (int k = 0; k < 3; ++k)
    {
      smallestSpacing = std::min(smallestSpacing, std::fabs(spacing->GetComponent(0, k)));
    }
  }
  if (this->ConstrainMotion)
  {
    if (this->ConstraintDistance > 0.0)
    {
      settings.MaximumDisplacement = this->ConstraintDistance;
    }
    else if (smallestSpacing > 0.0 && std::isfinite(smallestSpacing))
    {
      settings.MaximumDisplacement = 0.5 * smallestSpacing;
    }
    else
    {
      vtkErrorMacro("ConstraintDistance is automatic (0) but the input has no field data "
                    "\"VoxelSpacing\": set ConstraintDistance, or turn ConstrainMotion off.");
      return 0;
    }
  }
  if (vtkDataArray* planes = m3c::FieldArray(input, "BorderPlanes", 4))
  {
    for (vtkIdType i = 0; i < planes->GetNumberOfTuples(); ++i)
    {
      std::array<double, 4> plane;
      planes->GetTuple(i, plane.data());
      settings.FixedPlanes.push_back(plane);
    }
    // Border nodes lie on their plane up to rounding; others are half a voxel off it.
    const double scale = smallestSpacing > 0.0 ? smallestSpacing : input->GetLength();
    settings.PlaneTolerance = 1e-3 * scale;
  }
  settings.Progress = [this](double done) { this->UpdateProgress(done); };
  settings.AbortRequested = [this]() { return this->GetAbortExecute() != 0; };

  this->UpdateProgress(0.0);
  const std::size_t numberOfPoints = surface.Points.size() / 3;
  const std::size_t numberOfCells = surface.Pairs.size() / 2;
  const m3c::SmoothingReport report = m3c::SmoothSurface(surface.Points.data(), numberOfPoints,
    surface.CellPoints.data(), surface.CellSize, numberOfCells, surface.Pairs.data(), settings);
  if (report.Aborted)
  {
    return 1;
  }
  this->NumberOfFoldsPrevented = static_cast<vtkIdType>(report.FoldsPrevented);
  this->NumberOfPointsRestored = static_cast<vtkIdType>(report.PointsRestored);
  this->PartTimes[0] = report.SetUpSeconds;
  this->PartTimes[1] = report.PassesSeconds;
  this->PartTimes[2] = report.RegionGuardSeconds;
  this->PartTimes[3] = report.CrossingGuardSeconds;

  output->ShallowCopy(input);
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataType(input->GetPoints()->GetDataType());
  vtkDataArray* coordinates = points->GetData();
  m3c::ResizeInHugePages(coordinates, static_cast<vtkIdType>(numberOfPoints));
  if (auto* floats = vtkFloatArray::SafeDownCast(coordinates))
  {
    std::copy(surface.Points.begin(), surface.Points.end(), floats->GetPointer(0));
  }
  else if (auto* doubles = vtkDoubleArray::SafeDownCast(coordinates))
  {
    std::copy(surface.Points.begin(), surface.Points.end(), doubles->GetPointer(0));
  }
  else
  {
    for (std::size_t p = 0; p < numberOfPoints; ++p)
    {
      points->SetPoint(static_cast<vtkIdType>(p), &surface.Points[3 * p]);
    }
  }
  output->SetPoints(points);

  vtkDataArray* types = output->GetPointData()->GetArray("NodeType");
  if (!types || types->GetDataType() != VTK_UNSIGNED_CHAR || types->GetNumberOfComponents() != 1 ||
    types->GetNumberOfTuples() != static_cast<vtkIdType>(numberOfPoints))
  {
    auto computed = vtkSmartPointer<vtkUnsignedCharArray>::New();
    computed->SetName("NodeType");
    m3c::ResizeInHugePages(computed, static_cast<vtkIdType>(numberOfPoints));
    m3c::ClassifyNodes<long long>(numberOfPoints, surface.CellPoints.data(), surface.CellSize,
      numberOfCells, surface.Pairs.data(), computed->GetPointer(0));
    output->GetPointData()->RemoveArray("NodeType");
    output->GetPointData()->AddArray(computed);
  }
  m3c::DropGhostCells(output);
  m3c::WidenPieceReach(output, settings.MaximumDisplacement);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkMultiMaterialSmooth::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SmoothingMethod: "
     << (this->SmoothingMethod == WINDOWED_SINC ? "WindowedSinc" : "Laplacian") << "\n";
  os << indent << "NumberOfIterations: " << this->NumberOfIterations << "\n";
  os << indent << "RelaxationFactor: " << this->RelaxationFactor << "\n";
  os << indent << "PassBand: " << this->PassBand << "\n";
  os << indent << "ConstrainMotion: " << (this->ConstrainMotion ? "On" : "Off") << "\n";
  os << indent << "ConstraintDistance: " << this->ConstraintDistance << "\n";
  os << indent << "PreventIntersections: " << (this->PreventIntersections ? "On" : "Off") << "\n";
  os << indent << "NumberOfFoldsPrevented: " << this->NumberOfFoldsPrevented << "\n";
  os << indent << "NumberOfPointsRestored: " << this->NumberOfPointsRestored << "\n";
  os << indent << "PartTimes:";
  for (const double seconds : this->PartTimes)
  {
    os << " " << seconds;
  }
  os << "\n";
}
