#include "vtkMultiMaterialDecimate.h"

#include "Decimation.h"
#include "PieceGhosts.h"
#include "PieceSeams.h"
#include "SurfaceInput.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommunicator.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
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
  // Each piece asked of this filter is read as NumberOfStreamDivisions pieces of the input,
  // one per execution, without ghost cells (seams are locked, not overlapped).
  const m3c::PieceRequest piece = m3c::RequestedPiece(outputVector->GetInformationObject(0));
  const int divisions = this->NumberOfStreamDivisions;
  if (piece.Pieces * divisions > 1)
  {
    using Pipeline = vtkStreamingDemandDrivenPipeline;
    vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
    inInfo->Set(Pipeline::UPDATE_NUMBER_OF_PIECES(), piece.Pieces * divisions);
    inInfo->Set(Pipeline::UPDATE_PIECE_NUMBER(), piece.Piece * divisions + this->CurrentDivision);
    inInfo->Set(Pipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
  }
  return 1;
}

vtkMultiMaterialDecimate::vtkMultiMaterialDecimate() = default;
vtkMultiMaterialDecimate::~vtkMultiMaterialDecimate() = default;

struct vtkMultiMaterialDecimate::Run
{
  double TargetReduction;                 // of the input's triangles
  double MaximumError;                    // infinity for none
  const m3c::PieceBlock* Block = nullptr; // a piece's block, or null for a whole surface
  // The joined pieces: only the bands phase 1 left along the seams (point data SeamBand)
  // and two rings of points around them may move.
  bool Release = false;
};

namespace
{
// The block of a piece shrunk by more than any piece's points reach out of their own
// block (its reach, a thousandth of a voxel for rounding, and a millionth of the largest
// coordinate for float points): new triangles keep their corners strictly inside it, and
// the points outside it, among them every point the piece shares with another, are locked
// (Documentation/Pieces.md, "Decimation: seams locked, then released").
void ConfineToBlock(vtkPolyData* piece, const m3c::PieceBlock& block, const double* points,
  std::size_t numberOfPoints, m3c::DecimationSettings& settings)
{
  double spacing = 0.0;
  if (vtkDataArray* voxel = m3c::FieldArray(piece, "VoxelSpacing", 3))
  {
    spacing = std::min({ std::fabs(voxel->GetComponent(0, 0)), std::fabs(voxel->GetComponent(0, 1)),
      std::fabs(voxel->GetComponent(0, 2)) });
  }
  double largest = 0.0;
  for (std::size_t i = 0; i < 3 * numberOfPoints; ++i)
  {
    largest = std::max(largest, std::fabs(points[i]));
  }
  const double margin = block.Reach * (1.0 + 1e-6) + 1e-3 * spacing + 1e-6 * largest;
  settings.BoundsAxes = block.Axes;
  for (int a = 0; a < 3; ++a)
  {
    settings.Bounds[2 * a] = block.Low[a] + margin;
    settings.Bounds[2 * a + 1] = block.High[a] - margin;
  }
  settings.LockedPoints.assign(numberOfPoints, false);
  for (std::size_t p = 0; p < numberOfPoints; ++p)
  {
    for (int a = 0; a < 3; ++a)
    {
      const double* axis = &block.Axes[3 * a];
      const double* point = &points[3 * p];
      const double along = axis[0] * point[0] + axis[1] * point[1] + axis[2] * point[2];
      if (!(settings.Bounds[2 * a] < along && along < settings.Bounds[2 * a + 1]))
      {
        settings.LockedPoints[p] = true;
      }
    }
  }
}

// Locks every point but those of the seam bands (SeamBand set) and two rings around
// them, so that the release decimates the bands and leaves what phase 1 decimated. A
// surface without the array (a piece phase 1 left untouched) is all free.
void FreeSeamBands(vtkPolyData* joined, const long long* triangles, vtkIdType count,
  std::size_t numberOfPoints, m3c::DecimationSettings& settings)
{
  auto* band = vtkUnsignedCharArray::SafeDownCast(joined->GetPointData()->GetArray("SeamBand"));
  if (!band || band->GetNumberOfTuples() != static_cast<vtkIdType>(numberOfPoints))
  {
    return;
  }
  std::vector<bool> free(numberOfPoints);
  for (std::size_t p = 0; p < numberOfPoints; ++p)
  {
    free[p] = band->GetValue(static_cast<vtkIdType>(p)) != 0;
  }
  for (int ring = 0; ring < 2; ++ring)
  {
    std::vector<bool> grown = free;
    for (vtkIdType t = 0; t < count; ++t)
    {
      const long long* corners = triangles + 3 * t;
      if (free[corners[0]] || free[corners[1]] || free[corners[2]])
      {
        grown[corners[0]] = grown[corners[1]] = grown[corners[2]] = true;
      }
    }
    free.swap(grown);
  }
  settings.LockedPoints.assign(numberOfPoints, false);
  for (std::size_t p = 0; p < numberOfPoints; ++p)
  {
    settings.LockedPoints[p] = !free[p];
  }
}

// The share of the triangles with a locked corner.
double BandShare(
  const long long* triangles, vtkIdType count, const m3c::DecimationSettings& settings)
{
  vtkIdType band = 0;
  for (vtkIdType t = 0; t < count; ++t)
  {
    const long long* corners = triangles + 3 * t;
    band += settings.LockedPoints[corners[0]] || settings.LockedPoints[corners[1]] ||
        settings.LockedPoints[corners[2]]
      ? 1
      : 0;
  }
  return count > 0 ? static_cast<double>(band) / static_cast<double>(count) : 0.0;
}

vtkIdType Triangles(vtkPolyData* surface)
{
  return surface ? surface->GetNumberOfPolys() : 0;
}
}

bool vtkMultiMaterialDecimate::Decimate(vtkPolyData* input, vtkPolyData* output, const Run& run,
  double progressFrom, double progressShare)
{
  output->Initialize();
  const vtkIdType numberOfPoints = input->GetNumberOfPoints();
  const vtkIdType triangles = input->GetNumberOfPolys();
  if (numberOfPoints == 0 && input->GetNumberOfCells() == 0)
  {
    return true; // an empty surface (for example a failed filter upstream) stays empty
  }
  m3c::SurfaceArrays read;
  const std::string problem = m3c::ReadSurface(input, read);
  if (!problem.empty())
  {
    vtkErrorMacro("Cannot decimate this input: " << problem << ".");
    return false;
  }
  if (read.CellSize == 2)
  {
    // 2D contours are passed through: the filter's rules are those of surfaces.
    output->ShallowCopy(input);
    m3c::AddNodeTypes(output);
    return true;
  }

  m3c::DecimationSettings settings;
  settings.Method = this->DecimationMethod == VERTEX_REMOVAL ? m3c::DecimationMethod::VertexRemoval
                                                             : m3c::DecimationMethod::EdgeCollapse;
  settings.TargetReduction = run.TargetReduction;
  settings.MaximumError = run.MaximumError;
  settings.PreventCrossings = this->PreventIntersections;
  settings.SinglePrecision = input->GetPoints()->GetDataType() == VTK_FLOAT;
  settings.Progress = [this, progressFrom, progressShare](double done)
  { this->UpdateProgress(progressFrom + progressShare * done); };
  settings.AbortRequested = [this]() { return this->GetAbortExecute() != 0; };
  if (run.Block)
  {
    ConfineToBlock(
      input, *run.Block, read.Points.data(), static_cast<std::size_t>(numberOfPoints), settings);
    // The band along the seams waits for the release: the rest of the piece is taken to
    // the target and no further, so that the release decimates the band as much.
    settings.TargetReduction *= 1.0 - BandShare(read.CellPoints.data(), triangles, settings);
  }
  else if (run.Release)
  {
    FreeSeamBands(
      input, read.CellPoints.data(), triangles, static_cast<std::size_t>(numberOfPoints), settings);
  }

  m3c::DecimatedSurface surface;
  try
  {
    surface = m3c::DecimateSurface(read.Points.data(), static_cast<std::size_t>(numberOfPoints),
      read.CellPoints.data(), static_cast<std::size_t>(triangles), read.Pairs.data(), settings);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("Cannot decimate: " << e.what() << ".");
    return false;
  }
  if (surface.Aborted)
  {
    return true;
  }
  this->NumberOfRounds += surface.Rounds;
  const double parts[7] = { surface.SetUpSeconds, surface.GridSeconds, surface.CostingSeconds,
    surface.SelectionSeconds, surface.CheckSeconds, surface.ConflictSeconds, surface.ApplySeconds };
  for (int k = 0; k < 7; ++k)
  {
    this->PartTimes[k] += parts[k];
  }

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
  m3c::AddNodeTypes(output);
  if (run.Block)
  {
    // The points phase 1 had to leave in place, for the release.
    auto band = vtkSmartPointer<vtkUnsignedCharArray>::New();
    band->SetName("SeamBand");
    band->SetNumberOfTuples(keptPoints);
    for (vtkIdType p = 0; p < keptPoints; ++p)
    {
      band->SetValue(p, settings.LockedPoints[surface.KeptPoints[p]] ? 1 : 0);
    }
    outPointData->AddArray(band);
  }
  else
  {
    outPointData->RemoveArray("SeamBand");
  }
  return true;
}

int vtkMultiMaterialDecimate::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  if (this->CurrentDivision == 0)
  {
    this->AchievedReduction = 0.0;
    this->NumberOfRounds = 0;
    std::fill(this->PartTimes, this->PartTimes + 7, 0.0);
  }
  if (!input || !output)
  {
    vtkErrorMacro("Needs a vtkPolyData input.");
    return 0;
  }
  const double maximumError = this->MaximumError >= VTK_DOUBLE_MAX
    ? std::numeric_limits<double>::infinity()
    : this->MaximumError;
  const m3c::PieceRequest piece = m3c::RequestedPiece(outputVector->GetInformationObject(0));
  const int divisions = this->NumberOfStreamDivisions;
  if (piece.Pieces * divisions == 1)
  {
    const bool done = this->Decimate(input, output, { this->TargetReduction, maximumError }, 0, 1);
    this->AchievedReduction = Triangles(input) > 0
      ? 1.0 - static_cast<double>(Triangles(output)) / static_cast<double>(Triangles(input))
      : 0.0;
    this->UpdateProgress(1.0);
    return done ? 1 : 0;
  }

  // Phase 1, once per stream division: the input piece with its seams locked, inside its
  // block, with half the error bound (the release takes the other half).
  if (this->CurrentDivision == 0)
  {
    this->Divisions.clear();
    this->DivisionsFailed = false;
    this->InputTriangles = 0;
  }
  auto own = vtkSmartPointer<vtkPolyData>::New();
  own->ShallowCopy(input);
  m3c::DropGhostCells(own);
  this->InputTriangles += Triangles(own);
  m3c::PieceBlock block;
  auto decimated = vtkSmartPointer<vtkPolyData>::New();
  if (m3c::ReadPieceBlock(own, block))
  {
    const double share = 0.8 / divisions;
    this->DivisionsFailed = this->DivisionsFailed ||
      !this->Decimate(own, decimated, { this->TargetReduction, 0.5 * maximumError, &block },
        share * this->CurrentDivision, share);
  }
  else
  {
    // Not a block the extractor meshed, or smoothed without a motion bound: nothing tells
    // where the other pieces lie, so the whole piece waits for the release.
    decimated->ShallowCopy(own);
  }
  this->Divisions.push_back(decimated);
  if (++this->CurrentDivision < divisions)
  {
    request->Set(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING(), 1);
    return 1;
  }
  request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
  this->CurrentDivision = 0;

  // Phase 2, the release: the decimated divisions (and, over MPI ranks, every rank's)
  // joined on one owner and their seam bands decimated, towards the requested share of
  // the triangles they had before phase 1.
  std::vector<vtkPolyData*> parts;
  for (const auto& division : this->Divisions)
  {
    parts.push_back(division);
  }
  vtkSmartPointer<vtkPolyData> joined = m3c::JoinPieces(parts);
  this->Divisions.clear();
  double before = static_cast<double>(this->InputTriangles);
  bool failed = this->DivisionsFailed;
  bool owner = true;
  if (vtkMultiProcessController* controller = m3c::RanksOf(piece))
  {
    // Every rank takes part in the exchanges, also one whose phase 1 failed.
    const double local[2] = { before, failed ? 1.0 : 0.0 };
    double total[2];
    controller->AllReduce(local, total, 2, vtkCommunicator::SUM_OP);
    before = total[0];
    failed = total[1] > 0;
    owner = piece.Piece == 0;
    vtkSmartPointer<vtkPolyData> all = m3c::GatherOnFirstRank(controller, joined);
    if (owner)
    {
      joined = all;
    }
  }
  else if (piece.Pieces > 1)
  {
    // A piece of a pipeline that streams this filter's output: the other pieces are not
    // here, so the seams stay locked (Documentation/Pieces.md says how to release them).
    output->ShallowCopy(joined);
    output->GetPointData()->RemoveArray("SeamBand");
    this->AchievedReduction =
      before > 0 ? 1.0 - static_cast<double>(Triangles(output)) / before : 0.0;
    this->UpdateProgress(1.0);
    return failed ? 0 : 1;
  }
  if (failed || !owner)
  {
    // No cells, but the input's field data (the label table, the spacing) as every rank's
    // output has.
    output->Initialize();
    output->GetFieldData()->ShallowCopy(joined->GetFieldData());
    return failed ? 0 : 1;
  }
  const double kept = static_cast<double>(Triangles(joined));
  const double release =
    kept > 0 ? std::clamp(1.0 - (1.0 - this->TargetReduction) * before / kept, 0.0, 1.0) : 0.0;
  const bool done =
    this->Decimate(joined, output, { release, 0.5 * maximumError, nullptr, true }, 0.8, 0.2);
  this->AchievedReduction =
    before > 0 ? 1.0 - static_cast<double>(Triangles(output)) / before : 0.0;
  this->UpdateProgress(1.0);
  return done ? 1 : 0;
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
  os << indent << "NumberOfStreamDivisions: " << this->NumberOfStreamDivisions << "\n";
  os << indent << "NumberOfRounds: " << this->NumberOfRounds << "\n";
  os << indent << "PartTimes:";
  for (const double seconds : this->PartTimes)
  {
    os << " " << seconds;
  }
  os << "\n";
}
