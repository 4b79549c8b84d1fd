#include "BaselineCompare.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace mmtest
{
namespace
{
std::string FormatPoint(const double x[3])
{
  std::ostringstream text;
  text.precision(9);
  text << "(" << x[0] << ", " << x[1] << ", " << x[2] << ")";
  return text.str();
}

std::string FormatIds(vtkIdList* ids)
{
  std::ostringstream text;
  text << "[";
  for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i)
  {
    text << (i ? " " : "") << ids->GetId(i);
  }
  text << "]";
  return text.str();
}

// `kind` ("cell" or "point") names the array's attribute in messages.
std::string CompareArray(
  vtkFieldData* actualData, vtkFieldData* baselineData, const std::string& name, const char* kind)
{
  vtkDataArray* actual = actualData->GetArray(name.c_str());
  vtkDataArray* baseline = baselineData->GetArray(name.c_str());
  std::ostringstream message;
  if (!baseline)
  {
    message << kind << " array '" << name << "' is missing from the baseline";
    return message.str();
  }
  if (!actual)
  {
    message << kind << " array '" << name << "' is missing from the mesh";
    return message.str();
  }
  // The type is part of the output contract (BoundaryLabels has the input's label type).
  if (actual->GetDataType() != baseline->GetDataType())
  {
    message << kind << " array '" << name << "' has type " << actual->GetDataTypeAsString()
            << ", baseline " << baseline->GetDataTypeAsString();
    return message.str();
  }
  if (actual->GetNumberOfComponents() != baseline->GetNumberOfComponents())
  {
    message << kind << " array '" << name << "' has " << actual->GetNumberOfComponents()
            << " components, baseline " << baseline->GetNumberOfComponents();
    return message.str();
  }
  if (actual->GetNumberOfTuples() != baseline->GetNumberOfTuples())
  {
    message << kind << " array '" << name << "' has " << actual->GetNumberOfTuples()
            << " tuples, baseline " << baseline->GetNumberOfTuples();
    return message.str();
  }
  const int components = actual->GetNumberOfComponents();
  for (vtkIdType tuple = 0; tuple < actual->GetNumberOfTuples(); ++tuple)
  {
    for (int c = 0; c < components; ++c)
    {
      const double actualValue = actual->GetComponent(tuple, c);
      const double baselineValue = baseline->GetComponent(tuple, c);
      // Exact: these arrays hold labels and node classes; NaN never equals anything.
      if (!(actualValue == baselineValue))
      {
        message.precision(17);
        message << kind << " array '" << name << "' differs at " << kind << " " << tuple
                << " component " << c << ": " << actualValue << ", baseline " << baselineValue;
        return message.str();
      }
    }
  }
  return std::string();
}
} // namespace

std::string CompareMeshes(vtkPolyData* actual, vtkPolyData* baseline, double tolerance,
  const std::vector<std::string>& cellArrays, const std::vector<std::string>& pointArrays)
{
  std::ostringstream message;
  if (!actual || !baseline)
  {
    return !actual ? "the mesh is null" : "the baseline is null";
  }

  const vtkIdType pointCount = actual->GetNumberOfPoints();
  if (pointCount != baseline->GetNumberOfPoints())
  {
    message << "point count " << pointCount << ", baseline " << baseline->GetNumberOfPoints();
    return message.str();
  }
  const vtkIdType cellCount = actual->GetNumberOfCells();
  if (cellCount != baseline->GetNumberOfCells())
  {
    message << "cell count " << cellCount << " (" << actual->GetNumberOfPolys() << " polys, "
            << actual->GetNumberOfLines() << " lines), baseline " << baseline->GetNumberOfCells()
            << " (" << baseline->GetNumberOfPolys() << " polys, " << baseline->GetNumberOfLines()
            << " lines)";
    return message.str();
  }

  for (vtkIdType pointId = 0; pointId < pointCount; ++pointId)
  {
    double actualPoint[3];
    double baselinePoint[3];
    actual->GetPoint(pointId, actualPoint);
    baseline->GetPoint(pointId, baselinePoint);
    for (int axis = 0; axis < 3; ++axis)
    {
      // Written so that a NaN coordinate counts as a difference.
      if (!(std::abs(actualPoint[axis] - baselinePoint[axis]) <= tolerance))
      {
        message << "point " << pointId << " is " << FormatPoint(actualPoint) << ", baseline "
                << FormatPoint(baselinePoint) << " (tolerance " << tolerance << ")";
        return message.str();
      }
    }
  }

  vtkNew<vtkIdList> actualIds;
  vtkNew<vtkIdList> baselineIds;
  for (vtkIdType cellId = 0; cellId < cellCount; ++cellId)
  {
    const int actualType = actual->GetCellType(cellId);
    const int baselineType = baseline->GetCellType(cellId);
    if (actualType != baselineType)
    {
      message << "cell " << cellId << " has type " << actualType << ", baseline " << baselineType;
      return message.str();
    }
    actual->GetCellPoints(cellId, actualIds);
    baseline->GetCellPoints(cellId, baselineIds);
    bool same = actualIds->GetNumberOfIds() == baselineIds->GetNumberOfIds();
    for (vtkIdType i = 0; same && i < actualIds->GetNumberOfIds(); ++i)
    {
      same = actualIds->GetId(i) == baselineIds->GetId(i);
    }
    if (!same)
    {
      message << "cell " << cellId << " has points " << FormatIds(actualIds) << ", baseline "
              << FormatIds(baselineIds);
      return message.str();
    }
  }

  for (const std::string& name : cellArrays)
  {
    const std::string difference =
      CompareArray(actual->GetCellData(), baseline->GetCellData(), name, "cell");
    if (!difference.empty())
    {
      return difference;
    }
  }
  for (const std::string& name : pointArrays)
  {
    const std::string difference =
      CompareArray(actual->GetPointData(), baseline->GetPointData(), name, "point");
    if (!difference.empty())
    {
      return difference;
    }
  }
  return std::string();
}

vtkSmartPointer<vtkPolyData> ReadBaseline(const std::string& path)
{
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->ShallowCopy(reader->GetOutput());
  return mesh;
}

bool WriteBaseline(vtkPolyData* mesh, const std::string& path)
{
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(mesh);
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  writer->SetCompressorTypeToZLib();
  return writer->Write() == 1;
}

bool UpdatingBaselines()
{
  const char* value = std::getenv("MULTIMATERIAL_UPDATE_BASELINES");
  return value && std::string(value) == "1";
}
} // namespace mmtest
