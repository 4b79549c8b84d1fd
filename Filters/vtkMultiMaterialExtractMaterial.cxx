#include "vtkMultiMaterialExtractMaterial.h"

#include "LabelList.h"
#include "LabelTableFiles.h"
#include "MaterialSurface.h"
#include "PieceGhosts.h"
#include "PieceSeams.h"
#include "SurfaceInput.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTypeInt64Array.h"

#include <algorithm>
#include <iterator>
#include <set>
#include <string>

vtkStandardNewMacro(vtkMultiMaterialExtractMaterial);

void vtkMultiMaterialExtractMaterial::SetNumberOfSelectedLabels(int count)
{
  if (m3c::ResizeLabelList(this->SelectedLabels, count))
  {
    this->Modified();
  }
}

void vtkMultiMaterialExtractMaterial::SetSelectedLabel(int index, long long label)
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

long long vtkMultiMaterialExtractMaterial::GetSelectedLabel(int index) const
{
  return m3c::LabelListEntry(this->SelectedLabels, index);
}

int vtkMultiMaterialExtractMaterial::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkMultiMaterialExtractMaterial::RequestUpdateExtent(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->Superclass::RequestUpdateExtent(request, inputVector, outputVector);
  // The first piece takes the whole surface (the class description says why): over MPI
  // ranks by gathering the pieces, so that every rank's pipeline runs alike; else asked of
  // the input on the first piece.
  if (!m3c::RanksOf(m3c::RequestedPiece(outputVector->GetInformationObject(0))))
  {
    m3c::RequestWholeSurfaceOnFirstPiece(
      outputVector->GetInformationObject(0), inputVector[0]->GetInformationObject(0));
  }
  return 1;
}

namespace
{
// The materials to extract: the selection without repeats, or every label of the cells
// but the background; "" or what is wrong with the selection.
std::string MaterialsToExtract(const std::vector<long long>& selected,
  const m3c::LargeArray<long long>& pairs, long long background, std::vector<long long>& labels)
{
  const std::set<long long> present(pairs.begin(), pairs.end());
  labels.clear();
  if (selected.empty())
  {
    std::copy_if(present.begin(), present.end(), std::back_inserter(labels),
      [background](long long label) { return label != background; });
    return "";
  }
  std::set<long long> seen;
  for (const long long label : selected)
  {
    if (label == background)
    {
      return "label " + std::to_string(label) +
        " is the background (field data \"BackgroundLabel\"), which has no closed surface";
    }
    if (present.count(label) == 0)
    {
      return "label " + std::to_string(label) + " is not a material of the input";
    }
    if (seen.insert(label).second)
    {
      labels.push_back(label);
    }
  }
  return "";
}

// The block's name: the label table's name of the material, else label_<value>.
std::string BlockName(long long label, const m3c::LabelTable& table)
{
  const auto entry = table.find(label);
  return entry != table.end() && !entry->second.Name.empty() ? entry->second.Name
                                                             : "label_" + std::to_string(label);
}

vtkSmartPointer<vtkIdTypeArray> IdArray(const char* name, vtkIdType size)
{
  auto ids = vtkSmartPointer<vtkIdTypeArray>::New();
  ids->SetName(name);
  ids->SetNumberOfValues(size);
  return ids;
}

// One material's block: its cells and points out of the input, with the arrays the class
// description lists.
vtkSmartPointer<vtkPolyData> MaterialBlock(
  vtkPolyData* input, const m3c::MaterialSurface& surface, int cellSize)
{
  const auto numberOfPoints = static_cast<vtkIdType>(surface.SharedPointIds.size());
  const auto numberOfCells = static_cast<vtkIdType>(surface.SharedCellIds.size());
  auto block = vtkSmartPointer<vtkPolyData>::New();

  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataType(input->GetPoints()->GetDataType());
  points->SetNumberOfPoints(numberOfPoints);
  auto sharedPoints = IdArray("SharedPointIds", numberOfPoints);
  vtkPointData* pointData = block->GetPointData();
  pointData->CopyAllocate(input->GetPointData(), numberOfPoints);
  for (vtkIdType p = 0; p < numberOfPoints; ++p)
  {
    const vtkIdType shared = surface.SharedPointIds[p];
    points->GetData()->SetTuple(p, shared, input->GetPoints()->GetData());
    pointData->CopyData(input->GetPointData(), shared, p);
    sharedPoints->SetValue(p, shared);
  }
  block->SetPoints(points);
  pointData->AddArray(sharedPoints);

  auto offsets = vtkSmartPointer<vtkIdTypeArray>::New();
  offsets->SetNumberOfValues(numberOfCells + 1);
  for (vtkIdType c = 0; c <= numberOfCells; ++c)
  {
    offsets->SetValue(c, c * cellSize);
  }
  auto connectivity = vtkSmartPointer<vtkIdTypeArray>::New();
  connectivity->SetNumberOfValues(numberOfCells * cellSize);
  std::copy(surface.CellPoints.begin(), surface.CellPoints.end(), connectivity->GetPointer(0));
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->SetData(offsets, connectivity);
  if (cellSize == 3)
  {
    block->SetPolys(cells);
  }
  else
  {
    block->SetLines(cells);
  }

  auto sharedCells = IdArray("SharedCellIds", numberOfCells);
  std::copy(surface.SharedCellIds.begin(), surface.SharedCellIds.end(), sharedCells->GetPointer(0));
  auto neighbours = vtkSmartPointer<vtkTypeInt64Array>::New();
  neighbours->SetName("NeighbourLabel");
  neighbours->SetNumberOfValues(numberOfCells);
  std::copy(surface.Neighbours.begin(), surface.Neighbours.end(), neighbours->GetPointer(0));
  block->GetCellData()->AddArray(sharedCells);
  block->GetCellData()->AddArray(neighbours);

  block->GetFieldData()->PassData(input->GetFieldData());
  auto label = vtkSmartPointer<vtkTypeInt64Array>::New();
  label->SetName("MaterialLabel");
  label->InsertNextValue(surface.Label);
  block->GetFieldData()->AddArray(label);
  return block;
}
}

int vtkMultiMaterialExtractMaterial::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkMultiBlockDataSet* output = vtkMultiBlockDataSet::GetData(outputVector);
  output->Initialize();
  const m3c::PieceRequest piece = m3c::RequestedPiece(outputVector->GetInformationObject(0));
  vtkSmartPointer<vtkPolyData> gathered;
  if (vtkMultiProcessController* controller = m3c::RanksOf(piece))
  {
    gathered = m3c::GatherOnFirstRank(controller, input);
    input = gathered;
  }
  if (piece.Piece > 0)
  {
    return 1; // the first piece holds every material
  }
  if (input->GetNumberOfPoints() == 0 && input->GetNumberOfCells() == 0)
  {
    return 1; // an empty surface (for example a failed filter upstream) has no materials
  }
  m3c::SurfaceArrays surface;
  std::string problem = m3c::ReadSurface(input, surface);
  long long background = 0;
  if (vtkDataArray* stored = m3c::FieldArray(input, "BackgroundLabel", 1))
  {
    background = static_cast<long long>(stored->GetComponent(0, 0));
  }
  std::vector<long long> labels;
  if (problem.empty())
  {
    problem = MaterialsToExtract(this->SelectedLabels, surface.Pairs, background, labels);
  }
  if (!problem.empty())
  {
    vtkErrorMacro("Cannot extract materials from this input: " << problem << ".");
    return 0;
  }

  this->UpdateProgress(0.0);
  const std::vector<m3c::MaterialSurface> materials =
    m3c::ExtractMaterialSurfaces(surface.CellPoints.data(), surface.CellSize,
      surface.Pairs.size() / 2, surface.Points.size() / 3, surface.Pairs.data(), labels);
  this->UpdateProgress(0.5);

  const m3c::LabelTable table = m3c::LabelTableArrays(input->GetFieldData());
  output->SetNumberOfBlocks(static_cast<unsigned int>(materials.size()));
  for (unsigned int b = 0; b < materials.size(); ++b)
  {
    if (this->GetAbortExecute())
    {
      output->Initialize();
      return 1;
    }
    output->SetBlock(b, MaterialBlock(input, materials[b], surface.CellSize));
    output->GetMetaData(b)->Set(vtkCompositeDataSet::NAME(), BlockName(materials[b].Label, table));
    this->UpdateProgress(0.5 + 0.5 * (b + 1) / materials.size());
  }
  return 1;
}

void vtkMultiMaterialExtractMaterial::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SelectedLabels:";
  for (const long long label : this->SelectedLabels)
  {
    os << " " << label;
  }
  os << "\n";
}
