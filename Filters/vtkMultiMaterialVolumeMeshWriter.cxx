#include "vtkMultiMaterialVolumeMeshWriter.h"

#include "VolumeMeshExport.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkErrorCode.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkVariant.h"

#include <cstdio>
#include <exception>
#include <fstream>
#include <vector>

vtkStandardNewMacro(vtkMultiMaterialVolumeMeshWriter);

vtkMultiMaterialVolumeMeshWriter::vtkMultiMaterialVolumeMeshWriter() = default;

vtkMultiMaterialVolumeMeshWriter::~vtkMultiMaterialVolumeMeshWriter()
{
  this->SetFileName(nullptr);
}

vtkPolyData* vtkMultiMaterialVolumeMeshWriter::GetInput()
{
  return vtkPolyData::SafeDownCast(this->Superclass::GetInput());
}

int vtkMultiMaterialVolumeMeshWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

void vtkMultiMaterialVolumeMeshWriter::WriteData()
{
  this->NumberOfRegions = this->NumberOfHoles = this->NumberOfInterfaces = 0;
  vtkPolyData* surface = this->GetInput();
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("No FileName given.");
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
    return;
  }
  vtkDataArray* labels = surface ? surface->GetCellData()->GetArray("BoundaryLabels") : nullptr;
  vtkCellArray* polys = surface ? surface->GetPolys() : nullptr;
  if (!labels || labels->GetNumberOfComponents() != 2 || !surface->GetPoints() ||
    surface->GetNumberOfCells() != polys->GetNumberOfCells() ||
    labels->GetNumberOfTuples() != polys->GetNumberOfCells())
  {
    vtkErrorMacro("The input must be triangles only with 2-component cell data BoundaryLabels.");
    this->SetErrorCode(vtkErrorCode::UnknownError);
    return;
  }

  long long background = this->BackgroundLabel;
  if (vtkDataArray* stored = surface->GetFieldData()->GetArray("BackgroundLabel"))
  {
    if (stored->GetNumberOfTuples() == 1 && stored->GetNumberOfComponents() == 1)
    {
      background = static_cast<long long>(stored->GetComponent(0, 0));
    }
  }

  const vtkIdType numPoints = surface->GetNumberOfPoints();
  std::vector<double> points(3 * static_cast<std::size_t>(numPoints));
  for (vtkIdType i = 0; i < numPoints; ++i)
  {
    surface->GetPoints()->GetPoint(i, points.data() + 3 * i);
  }
  std::vector<long long> triangles;
  triangles.reserve(3 * static_cast<std::size_t>(polys->GetNumberOfCells()));
  std::vector<long long> pairs;
  pairs.reserve(2 * static_cast<std::size_t>(polys->GetNumberOfCells()));
  vtkIdType cellSize = 0;
  const vtkIdType* cellPoints = nullptr;
  vtkIdType cell = 0;
  for (polys->InitTraversal(); polys->GetNextCell(cellSize, cellPoints); ++cell)
  {
    if (cellSize != 3)
    {
      vtkErrorMacro("Cell " << cell << " is not a triangle.");
      this->SetErrorCode(vtkErrorCode::UnknownError);
      return;
    }
    triangles.insert(triangles.end(), cellPoints, cellPoints + 3);
    // Variants keep 64-bit labels exact, where GetComponent() would round them to double.
    pairs.push_back(labels->GetVariantValue(2 * cell).ToLongLong());
    pairs.push_back(labels->GetVariantValue(2 * cell + 1).ToLongLong());
  }

  m3c::PiecewiseLinearComplex complex;
  try
  {
    complex = m3c::BuildPiecewiseLinearComplex(points.data(), points.size() / 3, triangles.data(),
      triangles.size() / 3, pairs.data(), background);
  }
  catch (const std::exception& error)
  {
    vtkErrorMacro("Cannot make a volume mesh input: " << error.what());
    this->SetErrorCode(vtkErrorCode::UnknownError);
    return;
  }

  std::ofstream file(this->FileName, std::ios::binary);
  if (!file)
  {
    vtkErrorMacro("Cannot open " << this->FileName << " for writing.");
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
    return;
  }
  switch (this->FileFormat)
  {
    case GMSH_MSH:
      m3c::WriteGmsh(complex, file);
      break;
    case MEDIT_MESH:
      m3c::WriteMedit(complex, file);
      break;
    default:
      m3c::WriteTetGenSmesh(complex, file);
      break;
  }
  file.close();
  if (!file)
  {
    vtkErrorMacro("Writing " << this->FileName << " failed.");
    this->SetErrorCode(vtkErrorCode::OutOfDiskSpaceError);
    std::remove(this->FileName); // no partial file
    return;
  }
  this->NumberOfRegions = static_cast<int>(complex.regions.size());
  this->NumberOfHoles = static_cast<int>(complex.holes.size());
  this->NumberOfInterfaces = static_cast<int>(complex.interfaces.size());
}

void vtkMultiMaterialVolumeMeshWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "FileFormat: " << this->FileFormat << "\n";
  os << indent << "BackgroundLabel: " << this->BackgroundLabel << "\n";
  os << indent << "NumberOfRegions: " << this->NumberOfRegions << "\n";
  os << indent << "NumberOfHoles: " << this->NumberOfHoles << "\n";
  os << indent << "NumberOfInterfaces: " << this->NumberOfInterfaces << "\n";
}
