#include "vtkMultiMaterialMarchingCubes.h"

#include "LabelGrid.h"
#include "LabelList.h"
#include "LabelTableFiles.h"
#include "NodeClassification.h"
#include "PieceGhosts.h"
#include "PieceSeams.h"
#include "SurfaceExtraction.h"
#include "SurfaceInput.h"

#include "vtkAOSDataArrayTemplate.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkMatrix3x3.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTypeInt64Array.h"
#include "vtkUnsignedCharArray.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <type_traits>

vtkStandardNewMacro(vtkMultiMaterialMarchingCubes);

static_assert(std::is_same<vtkIdType, long long>::value,
  "the core writes cell connectivity as long long, which must be vtkIdType");

namespace
{
// What RequestData hands to the typed part of the work.
struct Job
{
  int Extent[6];      // the block to mesh (point extent)
  int PadLow[3] = {}; // closing layers of background per axis
  int PadHigh[3] = {};
  int FlatAxis = -1; // 2D images: the axis of size 1
  double Origin[3], Spacing[3];
  double Direction[3][3];
  std::vector<long long> Priority, Selected;
  long long Background;
  int PointsType;
  double MemoryLimit; // bytes the output may take
  bool AllowFragmented;
};

// The planes of the whole extent's border where nodes lie (half a voxel outside the image
// when the closing layer is on, on its last points otherwise), as unit normal and offset
// in world space, so that the smoothing filter can keep border nodes on them.
vtkSmartPointer<vtkDoubleArray> BorderPlanes(const Job& job, const int wholeExtent[6], bool closed)
{
  // World = Origin + Direction * diag(Spacing) * index; a plane of constant index along
  // axis a has the world normal row a of the inverse of Direction * diag(Spacing).
  double indexToWorld[3][3], worldToIndex[3][3];
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      indexToWorld[r][c] = job.Direction[r][c] * job.Spacing[c];
    }
  }
  vtkMath::Invert3x3(indexToWorld, worldToIndex);
  auto planes = vtkSmartPointer<vtkDoubleArray>::New();
  planes->SetName("BorderPlanes");
  planes->SetNumberOfComponents(4);
  for (int axis = 0; axis < 3; ++axis)
  {
    if (axis == job.FlatAxis)
    {
      continue;
    }
    const double* row = worldToIndex[axis];
    const double length = std::sqrt(row[0] * row[0] + row[1] * row[1] + row[2] * row[2]);
    const double atOrigin =
      (row[0] * job.Origin[0] + row[1] * job.Origin[1] + row[2] * job.Origin[2]);
    const double shift = closed ? 0.5 : 0.0;
    for (const double index : { wholeExtent[2 * axis] - shift, wholeExtent[2 * axis + 1] + shift })
    {
      const double plane[4] = { row[0] / length, row[1] / length, row[2] / length,
        (index + atOrigin) / length };
      planes->InsertNextTuple(plane);
    }
  }
  return planes;
}

vtkSmartPointer<vtkIdTypeArray> RegularOffsets(vtkIdType cells, vtkIdType cellSize)
{
  auto offsets = vtkSmartPointer<vtkIdTypeArray>::New();
  m3c::ResizeInHugePages(offsets, cells + 1);
  vtkIdType* out = offsets->GetPointer(0);
  vtkSMPTools::For(0, cells + 1,
    [&](vtkIdType first, vtkIdType past)
    {
      for (vtkIdType c = first; c < past; ++c)
      {
        out[c] = c * cellSize;
      }
    });
  return offsets;
}

// BoundaryLabels has the input's type, so the background must be a value of it.
template <typename Value>
bool Representable(long long label)
{
  const Value value = static_cast<Value>(label);
  if (std::is_floating_point<Value>::value)
  {
    return std::fabs(static_cast<double>(value)) < 9.2e18 && static_cast<long long>(value) == label;
  }
  return (label >= 0 || std::is_signed<Value>::value) && static_cast<long long>(value) == label;
}

class Extraction
{
public:
  Extraction(vtkMultiMaterialMarchingCubes* filter, const Job& job, vtkPolyData* output)
    : Filter(filter)
    , Work(job)
    , Output(output)
  {
  }

  // Meshes the block; false with Error set when the input cannot be meshed.
  template <typename Value>
  bool Run(vtkDataArray* scalars, const int dataExtent[6])
  {
    vtkSmartPointer<vtkAOSDataArrayTemplate<Value>> values =
      vtkAOSDataArrayTemplate<Value>::FastDownCast(scalars);
    if (!values)
    {
      values = vtkSmartPointer<vtkAOSDataArrayTemplate<Value>>::New();
      values->DeepCopy(scalars);
    }
    m3c::LabelBlock<Value> block;
    const long long rowStride = dataExtent[1] - dataExtent[0] + 1;
    const long long strides[3] = { 1, rowStride, rowStride * (dataExtent[3] - dataExtent[2] + 1) };
    block.Origin = values->GetPointer(0) + (this->Work.Extent[0] - dataExtent[0]) * strides[0] +
      (this->Work.Extent[2] - dataExtent[2]) * strides[1] +
      (this->Work.Extent[4] - dataExtent[4]) * strides[2];
    // The sweep sees a 2D image as a (u, v) plane with w = flat axis, (u, v, w) cyclic.
    for (int k = 0; k < 3; ++k)
    {
      const int axis = this->Axis(k);
      block.Dims[k] = this->Work.Extent[2 * axis + 1] - this->Work.Extent[2 * axis] + 1;
      block.Strides[k] = strides[axis];
    }
    std::vector<long long> present;
    if (!m3c::CollectLabels(block, present, this->Error))
    {
      return false;
    }
    if (!Representable<Value>(this->Work.Background))
    {
      this->Error = "BackgroundLabel " + std::to_string(this->Work.Background) +
        " cannot be stored in labels of this type";
      return false;
    }
    this->Table = m3c::MakeMaterialTable(
      present, this->Work.Background, this->Work.Priority, this->Work.Selected);
    this->Filter->UpdateProgress(0.05);
    const std::size_t materials = this->Table.Labels.size();
    if (materials <= 0x100)
    {
      return this->Mesh<Value, std::uint8_t>(block);
    }
    if (materials <= 0x10000)
    {
      return this->Mesh<Value, std::uint16_t>(block);
    }
    return this->Mesh<Value, std::uint32_t>(block);
  }

  const m3c::MaterialTable& GetTable() const { return this->Table; }
  const std::string& GetError() const { return this->Error; }
  bool WasAborted() const { return this->Aborted; }

private:
  int Axis(int k) const { return this->Work.FlatAxis < 0 ? k : (this->Work.FlatAxis + 1 + k) % 3; }

  // What the first pass found when the labels look like an image's intensities.
  template <typename Material>
  std::string FragmentedMessage(const m3c::VolumeSurface<Material>& surface) const
  {
    char perCube[32];
    std::snprintf(perCube, sizeof(perCube), "%.1f",
      double(surface.GetNumberOfTriangles()) / double(surface.GetNumberOfSurfaceCubes()));
    return "the labels look like the intensities of an MRI or CT, not a segmentation: " +
      std::to_string(this->Table.MaterialOfLabel.size()) + " distinct labels would give " +
      std::to_string(surface.GetNumberOfTriangles()) + " triangles, " + perCube +
      " per cube the surface crosses (segmentations give at most about 6, this filter "
      "refuses more than " +
      std::to_string(static_cast<int>(m3c::FragmentedTrianglesPerCube)) +
      "); turn AllowFragmentedLabels on (m3c: --allow-fragmented-labels) to mesh them anyway";
  }

  template <typename Value, typename Material>
  bool Mesh(const m3c::LabelBlock<Value>& block)
  {
    int padLow[3], padHigh[3], gridDims[3];
    std::size_t gridSize = 1;
    for (int k = 0; k < 3; ++k)
    {
      padLow[k] = this->Work.PadLow[this->Axis(k)];
      padHigh[k] = this->Work.PadHigh[this->Axis(k)];
      gridDims[k] = block.Dims[k] + padLow[k] + padHigh[k];
      gridSize *= gridDims[k];
    }
    if (double(gridSize) * sizeof(Material) > this->Work.MemoryLimit)
    {
      this->Error = "the material grid alone would need " +
        std::to_string(gridSize * sizeof(Material) >> 20) + " MiB, more than allowed";
      return false;
    }
    // Not value-initialised: FillMaterialGrid writes every element.
    std::unique_ptr<Material[]> grid(new Material[gridSize]);
    m3c::AdviseHugePages(grid.get(), gridSize * sizeof(Material));
    m3c::FillMaterialGrid(block, this->Table, padLow, padHigh, grid.get());
    this->Filter->UpdateProgress(0.15);

    m3c::ExtractionSettings settings;
    // Grid point g is image index Extent.min - PadLow + g; doubled coordinates halve.
    double determinant = 1.0;
    {
      double columns[3][3];
      for (int k = 0; k < 3; ++k)
      {
        const int axis = this->Axis(k);
        for (int r = 0; r < 3; ++r)
        {
          columns[k][r] = this->Work.Direction[r][axis] * this->Work.Spacing[axis];
        }
      }
      determinant = vtkMath::Determinant3x3(columns[0], columns[1], columns[2]);
      // Doubled index coordinates of the whole image (a block's start as an offset), so
      // that blocks compute shared points from the same numbers.
      for (int r = 0; r < 3; ++r)
      {
        for (int k = 0; k < 3; ++k)
        {
          settings.IndexToWorld[r][k] = 0.5 * columns[k][r];
        }
        settings.IndexToWorld[r][3] = this->Work.Origin[r];
      }
      for (int k = 0; k < 3; ++k)
      {
        settings.IndexOffset[k] = 2.0 * (this->Work.Extent[2 * this->Axis(k)] - padLow[k]);
      }
    }
    settings.Mirrored = determinant < 0.0;
    settings.OutputOrder = this->Table.OutputOrder;
    vtkMultiMaterialMarchingCubes* filter = this->Filter;
    settings.Progress = [filter](double done) { filter->UpdateProgress(0.15 + 0.7 * done); };
    settings.AbortRequested = [filter]() { return filter->GetAbortExecute() != 0; };

    m3c::LargeArray<Material> pairs;
    vtkIdType cellSize;
    auto nodeTypes = vtkSmartPointer<vtkUnsignedCharArray>::New();
    nodeTypes->SetName("NodeType");
    vtkSmartPointer<vtkIdTypeArray> connectivity = vtkSmartPointer<vtkIdTypeArray>::New();
    vtkSmartPointer<vtkPoints> points = vtkSmartPointer<vtkPoints>::New();
    points->SetDataType(this->Work.PointsType);
    if (this->Work.FlatAxis < 0)
    {
      cellSize = 3;
      m3c::VolumeSurface<Material> surface(grid.get(), gridDims, settings);
      if (!surface.Count())
      {
        this->Aborted = true;
        return true;
      }
      if (!this->Work.AllowFragmented &&
        m3c::LooksFragmented(surface.GetNumberOfTriangles(), surface.GetNumberOfSurfaceCubes()))
      {
        this->Error = this->FragmentedMessage(surface);
        return false;
      }
      const vtkIdType numberOfTriangles = static_cast<vtkIdType>(surface.GetNumberOfTriangles());
      // Fail before allocating rather than be killed: what the output and the write pass
      // need per point and per triangle.
      const double pointBytes = (this->Work.PointsType == VTK_DOUBLE ? 24.0 : 12.0) + 1.0;
      const double triangleBytes = 4 * sizeof(vtkIdType) + 2 * sizeof(Value) + 2 * sizeof(Material);
      const double needed =
        pointBytes * surface.GetNumberOfPoints() + triangleBytes * numberOfTriangles;
      if (needed > this->Work.MemoryLimit)
      {
        this->Error = "the surface (" + std::to_string(surface.GetNumberOfPoints()) + " points, " +
          std::to_string(numberOfTriangles) + " triangles) would need about " +
          std::to_string(static_cast<long long>(needed / (1 << 20))) + " MiB, more than the " +
          std::to_string(static_cast<long long>(this->Work.MemoryLimit / (1 << 20))) +
          " MiB allowed";
        return false;
      }
      m3c::ResizeInHugePages(
        points->GetData(), static_cast<vtkIdType>(surface.GetNumberOfPoints()));
      m3c::ResizeInHugePages(connectivity, 3 * numberOfTriangles);
      m3c::ResizeInHugePages(nodeTypes, points->GetNumberOfPoints());
      pairs.resize(2 * numberOfTriangles);
      bool written;
      if (this->Work.PointsType == VTK_DOUBLE)
      {
        written = surface.Write(static_cast<double*>(points->GetVoidPointer(0)),
          connectivity->GetPointer(0), pairs.data(), nodeTypes->GetPointer(0));
      }
      else
      {
        written = surface.Write(static_cast<float*>(points->GetVoidPointer(0)),
          connectivity->GetPointer(0), pairs.data(), nodeTypes->GetPointer(0));
      }
      if (!written)
      {
        this->Aborted = true;
        return true;
      }
    }
    else
    {
      cellSize = 2;
      const int planeDims[2] = { gridDims[0], gridDims[1] };
      m3c::PlaneContours<Material> contours =
        m3c::ExtractPlaneContours(grid.get(), planeDims, settings);
      const vtkIdType numberOfPoints = static_cast<vtkIdType>(contours.Points.size() / 3);
      m3c::ResizeInHugePages(points->GetData(), numberOfPoints);
      for (vtkIdType p = 0; p < numberOfPoints; ++p)
      {
        points->SetPoint(p, &contours.Points[3 * p]);
      }
      m3c::ResizeInHugePages(connectivity, static_cast<vtkIdType>(contours.Segments.size()));
      std::copy(contours.Segments.begin(), contours.Segments.end(), connectivity->GetPointer(0));
      pairs.assign(contours.BoundaryMaterials.begin(), contours.BoundaryMaterials.end());
      m3c::ResizeInHugePages(nodeTypes, numberOfPoints);
      m3c::ClassifyNodes(static_cast<std::size_t>(numberOfPoints), connectivity->GetPointer(0), 2,
        contours.Segments.size() / 2, pairs.data(), nodeTypes->GetPointer(0));
    }
    this->Filter->UpdateProgress(0.85);

    const vtkIdType numberOfCells = static_cast<vtkIdType>(pairs.size() / 2);
    auto cells = vtkSmartPointer<vtkCellArray>::New();
    cells->SetData(RegularOffsets(numberOfCells, cellSize), connectivity);

    auto boundaryLabels = vtkSmartPointer<vtkAOSDataArrayTemplate<Value>>::New();
    boundaryLabels->SetName("BoundaryLabels");
    boundaryLabels->SetNumberOfComponents(2);
    m3c::ResizeInHugePages(boundaryLabels, numberOfCells);
    Value* labelsOut = boundaryLabels->GetPointer(0);
    const std::vector<long long>& labelOf = this->Table.Labels;
    vtkSMPTools::For(0, 2 * numberOfCells,
      [&](vtkIdType first, vtkIdType past)
      {
        for (vtkIdType i = first; i < past; ++i)
        {
          labelsOut[i] = static_cast<Value>(labelOf[pairs[i]]);
        }
      });

    this->Output->SetPoints(points);
    if (cellSize == 3)
    {
      this->Output->SetPolys(cells);
    }
    else
    {
      this->Output->SetLines(cells);
    }
    // The active cell scalars, so that ParaView colours by material pair on Show.
    this->Output->GetCellData()->SetScalars(boundaryLabels);
    this->Output->GetPointData()->AddArray(nodeTypes);
    return true;
  }

  vtkMultiMaterialMarchingCubes* Filter;
  const Job& Work;
  vtkPolyData* Output;
  m3c::MaterialTable Table;
  std::string Error;
  bool Aborted = false;
};
}

vtkMultiMaterialMarchingCubes::vtkMultiMaterialMarchingCubes()
{
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

vtkMultiMaterialMarchingCubes::~vtkMultiMaterialMarchingCubes()
{
  this->SetLabelTableFileName(nullptr);
}

bool vtkMultiMaterialMarchingCubes::LabelArrayNamed()
{
  vtkInformation* chosen = this->GetInputArrayInformation(0);
  const char* name =
    chosen->Has(vtkDataObject::FIELD_NAME()) ? chosen->Get(vtkDataObject::FIELD_NAME()) : nullptr;
  return name && *name;
}

namespace
{
// The labels of the materials (background apart) that the table does not list.
std::vector<long long> UnlistedLabels(
  const m3c::LabelTable& table, const std::vector<long long>& labels, long long background)
{
  std::vector<long long> unlisted;
  for (const long long label : labels)
  {
    if (label != background && table.find(label) == table.end())
    {
      unlisted.push_back(label);
    }
  }
  std::sort(unlisted.begin(), unlisted.end());
  return unlisted;
}

std::string LabelList(const std::vector<long long>& labels)
{
  const std::size_t shown = std::min<std::size_t>(labels.size(), 10);
  std::string text;
  for (std::size_t i = 0; i < shown; ++i)
  {
    text += (i ? ", " : "") + std::to_string(labels[i]);
  }
  return labels.size() > shown ? text + " and " + std::to_string(labels.size() - shown) + " more"
                               : text;
}
}

void vtkMultiMaterialMarchingCubes::SetNumberOfPriorityLabels(int count)
{
  if (m3c::ResizeLabelList(this->PriorityLabels, count))
  {
    this->Modified();
  }
}

void vtkMultiMaterialMarchingCubes::SetPriorityLabel(int index, long long label)
{
  if (index < 0)
  {
    vtkErrorMacro("Negative priority index " << index);
  }
  else if (m3c::SetLabelListEntry(this->PriorityLabels, index, label))
  {
    this->Modified();
  }
}

long long vtkMultiMaterialMarchingCubes::GetPriorityLabel(int index) const
{
  return m3c::LabelListEntry(this->PriorityLabels, index);
}

void vtkMultiMaterialMarchingCubes::SetNumberOfSelectedLabels(int count)
{
  if (m3c::ResizeLabelList(this->SelectedLabels, count))
  {
    this->Modified();
  }
}

void vtkMultiMaterialMarchingCubes::SetSelectedLabel(int index, long long label)
{
  if (index < 0)
  {
    vtkErrorMacro("Negative label index " << index);
  }
  else if (m3c::SetLabelListEntry(this->SelectedLabels, index, label))
  {
    this->Modified();
  }
}

long long vtkMultiMaterialMarchingCubes::GetSelectedLabel(int index) const
{
  return m3c::LabelListEntry(this->SelectedLabels, index);
}

int vtkMultiMaterialMarchingCubes::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

int vtkMultiMaterialMarchingCubes::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // A requested piece is a block of the image, grown by the requested ghost levels (in
  // points); neighbouring blocks share the points of their seam, so every cube lies in
  // exactly one block of ghost level 0, and seam nodes are placed identically by both.
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  if (!inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    return 1;
  }
  const m3c::PieceRequest request = m3c::RequestedPiece(outputVector->GetInformationObject(0));
  int whole[6], extent[6];
  inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  if (!m3c::BlockOfPiece(request, request.GhostLevels, whole, extent))
  {
    extent[1] = extent[0] - 1; // more pieces than the image can be split into
  }
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent, 6);
  // Exactly this extent: a reader that splits its image into pieces itself (VTK's XML
  // readers) would otherwise cut its own piece, split along other axes, out of it.
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
  return 1;
}

int vtkMultiMaterialMarchingCubes::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  this->NumberOfMaterials = 0;
  if (!input || !output)
  {
    vtkErrorMacro("Needs a vtkImageData input.");
    return 0;
  }

  Job job;
  int dataExtent[6], wholeExtent[6];
  input->GetExtent(dataExtent);
  std::copy(dataExtent, dataExtent + 6, wholeExtent);
  std::copy(dataExtent, dataExtent + 6, job.Extent);
  if (inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), wholeExtent);
  }
  if (inInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT()))
  {
    inInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), job.Extent);
  }
  int flatAxes = 0;
  for (int a = 0; a < 3; ++a)
  {
    if (wholeExtent[2 * a + 1] < wholeExtent[2 * a] || dataExtent[2 * a + 1] < dataExtent[2 * a])
    {
      vtkErrorMacro("The input image is empty.");
      return 0;
    }
    job.Extent[2 * a] = std::max(job.Extent[2 * a], dataExtent[2 * a]);
    job.Extent[2 * a + 1] = std::min(job.Extent[2 * a + 1], dataExtent[2 * a + 1]);
    if (wholeExtent[2 * a] == wholeExtent[2 * a + 1])
    {
      ++flatAxes;
      job.FlatAxis = a;
    }
  }
  if (flatAxes > 1)
  {
    vtkErrorMacro(
      "Needs a 2D or 3D image; this one has " << 3 - flatAxes << " dimension(s) larger than 1.");
    return 0;
  }
  for (int a = 0; a < 3; ++a)
  {
    if (job.Extent[2 * a + 1] < job.Extent[2 * a])
    {
      return 1; // this piece of a streamed image holds no points
    }
  }

  vtkDataArray* scalars = this->GetInputArrayToProcess(0, inputVector);
  if (!scalars && !this->LabelArrayNamed())
  {
    // ParaView sets an empty name when the proxy is made before the input has arrays.
    scalars = input->GetPointData()->GetScalars();
  }
  if (!scalars)
  {
    vtkErrorMacro("No label array: the input has no point scalars, or the array chosen with "
                  "SetInputArrayToProcess is missing.");
    return 0;
  }
  if (scalars->GetNumberOfComponents() != 1)
  {
    vtkErrorMacro("The label array '" << (scalars->GetName() ? scalars->GetName() : "") << "' has "
                                      << scalars->GetNumberOfComponents()
                                      << " components; labels need exactly 1.");
    return 0;
  }
  if (scalars->GetNumberOfTuples() != input->GetNumberOfPoints())
  {
    vtkErrorMacro("The label array must hold one value per point of the image.");
    return 0;
  }

  for (int a = 0; a < 3; ++a)
  {
    const bool closes = this->CloseBoundary && a != job.FlatAxis;
    job.PadLow[a] = closes && job.Extent[2 * a] == wholeExtent[2 * a] ? 1 : 0;
    job.PadHigh[a] = closes && job.Extent[2 * a + 1] == wholeExtent[2 * a + 1] ? 1 : 0;
  }
  input->GetOrigin(job.Origin);
  input->GetSpacing(job.Spacing);
  const double* direction = input->GetDirectionMatrix()->GetData();
  double axes[3][3]; // world step per index step; a flat axis only orients
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      job.Direction[r][c] = direction[3 * r + c];
      axes[c][r] = direction[3 * r + c] * (c == job.FlatAxis ? 1.0 : job.Spacing[c]);
    }
  }
  const double volumeElement = vtkMath::Determinant3x3(axes[0], axes[1], axes[2]);
  if (!std::isfinite(volumeElement) || volumeElement == 0.0 || !std::isfinite(job.Origin[0]) ||
    !std::isfinite(job.Origin[1]) || !std::isfinite(job.Origin[2]))
  {
    vtkErrorMacro("The image geometry is degenerate: origin ("
      << job.Origin[0] << ", " << job.Origin[1] << ", " << job.Origin[2] << "), spacing ("
      << job.Spacing[0] << ", " << job.Spacing[1] << ", " << job.Spacing[2]
      << ") and the direction matrix must be finite and span space.");
    return 0;
  }
  job.Priority = this->PriorityLabels;
  job.Selected = this->SelectedLabels;
  job.Background = this->BackgroundLabel;
  job.AllowFragmented = this->AllowFragmentedLabels;
  job.MemoryLimit = this->MaximumOutputMemory > 0
    ? this->MaximumOutputMemory * double(1 << 20)
    : double(sysconf(_SC_AVPHYS_PAGES)) * double(sysconf(_SC_PAGESIZE));
  // Float keeps every plane of an axis-aligned grid exactly flat (points on it round
  // alike); under a rotation, rounding would tilt coplanar neighbours against each other.
  bool axisAligned = true;
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      const double entry = std::fabs(job.Direction[r][c]);
      axisAligned = axisAligned && (entry == 0.0 || entry == 1.0);
    }
  }
  const bool doublePoints = this->OutputPointsPrecision == DOUBLE_PRECISION ||
    (this->OutputPointsPrecision == DEFAULT_PRECISION && !axisAligned);
  job.PointsType = doublePoints ? VTK_DOUBLE : VTK_FLOAT;

  // Read first, so that a bad table fails before the work. Without a file, the table the
  // input carries (a Slicer segmentation's, from vtkMultiMaterialImageReader).
  const bool fromFile = this->LabelTableFileName && *this->LabelTableFileName;
  m3c::LabelTable labelTable;
  std::string tableError;
  if (fromFile && !m3c::ReadLabelTable(this->LabelTableFileName, labelTable, tableError))
  {
    vtkErrorMacro(<< tableError << ".");
    return 0;
  }
  const bool fromInput = !fromFile && input->GetFieldData()->GetAbstractArray("LabelValues");
  if (fromInput)
  {
    labelTable = m3c::LabelTableArrays(input->GetFieldData());
  }

  this->UpdateProgress(0.0);
  Extraction extraction(this, job, output);
  bool ok = false;
  switch (scalars->GetDataType())
  {
    vtkTemplateMacro(ok = extraction.Run<VTK_TT>(scalars, dataExtent));
    default:
      vtkErrorMacro("Labels of type " << scalars->GetDataTypeAsString() << " are not supported.");
      return 0;
  }
  if (!ok)
  {
    vtkErrorMacro("Cannot mesh the label array '" << (scalars->GetName() ? scalars->GetName() : "")
                                                  << "': " << extraction.GetError() << ".");
    output->Initialize();
    return 0;
  }
  if (extraction.WasAborted())
  {
    output->Initialize();
    return 1;
  }
  this->NumberOfMaterials = static_cast<int>(extraction.GetTable().Labels.size());

  auto background = vtkSmartPointer<vtkTypeInt64Array>::New();
  background->SetName("BackgroundLabel");
  background->InsertNextValue(this->BackgroundLabel);
  output->GetFieldData()->AddArray(background);
  auto spacing = vtkSmartPointer<vtkDoubleArray>::New();
  spacing->SetName("VoxelSpacing");
  spacing->SetNumberOfComponents(3);
  spacing->InsertNextTuple(job.Spacing);
  output->GetFieldData()->AddArray(spacing);
  output->GetFieldData()->AddArray(BorderPlanes(job, wholeExtent, this->CloseBoundary));
  if (fromFile || fromInput)
  {
    const std::vector<long long> unlisted =
      UnlistedLabels(labelTable, extraction.GetTable().Labels, this->BackgroundLabel);
    if (!unlisted.empty())
    {
      const std::string table = fromFile
        ? std::string("The label table '") + this->LabelTableFileName + "'"
        : std::string("The input's label table");
      vtkWarningMacro(<< table << " has no entry for the labels " << LabelList(unlisted)
                      << " of the image; they have no name.");
    }
    m3c::AddLabelTableArrays(labelTable, output->GetFieldData());
  }
  const m3c::PieceRequest request = m3c::RequestedPiece(outputVector->GetInformationObject(0));
  int block[6];
  if (request.Pieces > 1 && m3c::BlockOfPiece(request, 0, wholeExtent, block))
  {
    m3c::AddPieceBlock(output, input, block, wholeExtent, job.FlatAxis);
    if (request.GhostLevels > 0)
    {
      m3c::MarkGhostCells(output, input, block, wholeExtent, job.FlatAxis);
      output->GetInformation()->Set(
        vtkDataObject::DATA_NUMBER_OF_GHOST_LEVELS(), request.GhostLevels);
    }
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkMultiMaterialMarchingCubes::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "BackgroundLabel: " << this->BackgroundLabel << "\n";
  os << indent << "CloseBoundary: " << (this->CloseBoundary ? "On" : "Off") << "\n";
  os << indent << "OutputPointsPrecision: " << this->OutputPointsPrecision << "\n";
  os << indent << "MaximumOutputMemory: " << this->MaximumOutputMemory << " MiB\n";
  os << indent << "AllowFragmentedLabels: " << (this->AllowFragmentedLabels ? "On" : "Off") << "\n";
  os << indent
     << "LabelTableFileName: " << (this->LabelTableFileName ? this->LabelTableFileName : "(none)")
     << "\n";
  os << indent << "PriorityLabels:";
  for (const long long label : this->PriorityLabels)
  {
    os << " " << label;
  }
  os << "\n" << indent << "SelectedLabels:";
  for (const long long label : this->SelectedLabels)
  {
    os << " " << label;
  }
  os << "\n" << indent << "NumberOfMaterials: " << this->NumberOfMaterials << "\n";
}
