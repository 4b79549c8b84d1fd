#include "SurfaceArrays.h"

#include <vtkArrayDispatch.h>
#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkDataArrayRange.h>
#include <vtkPolyData.h>
#include <vtkTypeInt64Array.h>

#include <algorithm>
#include <type_traits>

namespace m3c::tool
{
namespace
{
template <typename T>
struct FlattenWorker
{
  std::vector<T>* Values;

  template <typename ArrayT>
  void operator()(ArrayT* array)
  {
    const auto range = vtk::DataArrayValueRange(array);
    this->Values->resize(range.size());
    std::transform(range.cbegin(), range.cend(), this->Values->begin(),
      [](auto value) { return static_cast<T>(value); });
  }
};
}

template <typename T>
std::vector<T> Flatten(vtkDataArray* array)
{
  std::vector<T> values;
  FlattenWorker<T> worker{ &values };
  if (!vtkArrayDispatch::Dispatch::Execute(array, worker))
  {
    worker(array);
  }
  return values;
}

template std::vector<double> Flatten<double>(vtkDataArray*);
template std::vector<long long> Flatten<long long>(vtkDataArray*);

std::vector<long long> CellPointIds(vtkPolyData* surface, int cellSize)
{
  vtkCellArray* cells = cellSize == 3 ? surface->GetPolys() : surface->GetLines();
  static_assert(std::is_same<vtkTypeInt64, long long>::value, "vtkTypeInt64 is long long");
  if (cells->IsStorage64Bit())
  {
    const vtkTypeInt64* ids = cells->GetConnectivityArray64()->GetPointer(0);
    return std::vector<long long>(ids, ids + cells->GetNumberOfConnectivityIds());
  }
  return Flatten<long long>(cells->GetConnectivityArray());
}
}
