#include "SurfaceInput.h"

#include "NodeClassification.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataArrayRange.h"
#include "vtkFieldData.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <type_traits>

namespace m3c
{
namespace
{
// The connectivity of `cells` if every cell has `size` points, else an explanation.
std::string ReadCells(vtkCellArray* cells, int size, LargeArray<long long>& ids)
{
  const vtkIdType count = cells->GetNumberOfCells();
  for (vtkIdType c = 0; c < count; ++c)
  {
    if (cells->GetCellSize(c) != size)
    {
      return "cell " + std::to_string(c) + " has " + std::to_string(cells->GetCellSize(c)) +
        " points; the surface must hold triangles only or two-point segments only";
    }
  }
  ids.resize(static_cast<std::size_t>(count) * size);
  const auto connectivity = vtk::DataArrayValueRange<1>(cells->GetConnectivityArray());
  std::copy(connectivity.begin(), connectivity.end(), ids.begin());
  return {};
}

// Labels of any type as long long; floating-point ones must be integral.
template <typename Value>
std::string CopyLabels(const Value* values, LargeArray<long long>& labels)
{
  for (std::size_t i = 0; i < labels.size(); ++i)
  {
    const double value = static_cast<double>(values[i]);
    if (std::is_floating_point<Value>::value &&
      (!(std::fabs(value) < 9.2e18) || std::floor(value) != value))
    {
      return "\"BoundaryLabels\" holds " + std::to_string(value) + ", not an integral label";
    }
    labels[i] = static_cast<long long>(values[i]);
  }
  return {};
}
}

void ResizeInHugePages(vtkDataArray* array, vtkIdType tuples)
{
  array->SetNumberOfTuples(tuples);
  AdviseHugePages(array->GetVoidPointer(0),
    static_cast<std::size_t>(tuples) * array->GetNumberOfComponents() * array->GetDataTypeSize());
}

vtkDataArray* FieldArray(vtkPolyData* input, const char* name, int components)
{
  vtkDataArray* array = input->GetFieldData()->GetArray(name);
  return array && array->GetNumberOfComponents() == components && array->GetNumberOfTuples() > 0
    ? array
    : nullptr;
}

std::string ReadSurface(vtkPolyData* input, SurfaceArrays& surface)
{
  const vtkIdType polys = input->GetNumberOfPolys(), lines = input->GetNumberOfLines();
  if (input->GetNumberOfVerts() > 0 || input->GetNumberOfStrips() > 0 || (polys > 0 && lines > 0))
  {
    return "the surface must hold triangles only or line segments only, not vertices, strips "
           "or a mix";
  }
  surface.CellSize = lines > 0 ? 2 : 3;
  const std::string cellProblem = ReadCells(
    lines > 0 ? input->GetLines() : input->GetPolys(), surface.CellSize, surface.CellPoints);
  if (!cellProblem.empty())
  {
    return cellProblem;
  }
  const vtkIdType numberOfPoints = input->GetNumberOfPoints();
  for (const long long id : surface.CellPoints)
  {
    if (id < 0 || id >= numberOfPoints)
    {
      return "a cell refers to point " + std::to_string(id) + ", which does not exist";
    }
  }

  vtkDataArray* labels = input->GetCellData()->GetArray("BoundaryLabels");
  if (!labels)
  {
    return "no cell array \"BoundaryLabels\" (the material pair of each cell, as written by "
           "vtkMultiMaterialMarchingCubes)";
  }
  if (labels->GetNumberOfComponents() != 2 || labels->GetNumberOfTuples() != polys + lines)
  {
    return "\"BoundaryLabels\" must hold 2 components per cell";
  }
  surface.Pairs.resize(2 * static_cast<std::size_t>(polys + lines));
  std::string labelProblem;
  switch (labels->GetDataType())
  {
    vtkTemplateMacro(labelProblem = CopyLabels(
                       static_cast<const VTK_TT*>(labels->GetVoidPointer(0)), surface.Pairs));
    default:
      return "\"BoundaryLabels\" has the unsupported type " +
        std::string(labels->GetDataTypeAsString());
  }
  if (!labelProblem.empty())
  {
    return labelProblem;
  }

  surface.Points.resize(3 * static_cast<std::size_t>(numberOfPoints));
  std::size_t next = 0;
  if (numberOfPoints > 0)
  {
    for (const double value : vtk::DataArrayValueRange<3>(input->GetPoints()->GetData()))
    {
      if (!std::isfinite(value))
      {
        return "point " + std::to_string(next / 3) + " has a coordinate that is not finite";
      }
      surface.Points[next++] = value;
    }
  }
  return {};
}
void AddNodeTypes(vtkPolyData* mesh)
{
  const int cellSize = mesh->GetNumberOfPolys() > 0 ? 3 : 2;
  vtkCellArray* cells = cellSize == 3 ? mesh->GetPolys() : mesh->GetLines();
  vtkDataArray* labels = mesh->GetCellData()->GetArray("BoundaryLabels");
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
  ResizeInHugePages(types, mesh->GetNumberOfPoints());
  ClassifyNodes<long long>(static_cast<std::size_t>(mesh->GetNumberOfPoints()), connectivity.data(),
    cellSize, static_cast<std::size_t>(count), pairs.data(), types->GetPointer(0));
  mesh->GetPointData()->AddArray(types);
}
}
