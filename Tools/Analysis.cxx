#include "Analysis.h"

#include "Input.h"
#include "Messages.h"
#include "SurfaceArrays.h"

#include "MaterialClosure.h"
#include "WallClock.h"

#include <vtkArrayDispatch.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDataArrayRange.h>
#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>

namespace m3c::tool
{
namespace
{
// Counts grid points per label; runs of equal labels touch the map once.
struct LabelCountWorker
{
  std::map<long long, std::size_t>* Counts;

  template <typename ArrayT>
  void operator()(ArrayT* array)
  {
    const auto range = vtk::DataArrayValueRange<1>(array);
    auto it = range.cbegin();
    while (it != range.cend())
    {
      const long long label = static_cast<long long>(*it);
      std::size_t run = 0;
      while (it != range.cend() && static_cast<long long>(*it) == label)
      {
        ++run;
        ++it;
      }
      (*this->Counts)[label] += run;
    }
  }
};

double VoxelVolumeOf(vtkImageData* image)
{
  double spacing[3];
  image->GetSpacing(spacing);
  const int flatAxis = FlatAxisOf(image);
  double volume = 1.0;
  for (int axis = 0; axis < 3; ++axis)
  {
    if (axis != flatAxis)
    {
      volume *= std::fabs(spacing[axis]);
    }
  }
  return volume;
}

// The flat axis' positive direction in world coordinates (a column of the direction
// matrix), the plane normal of a 2D image's segments.
void PlaneNormalOf(vtkImageData* image, double normal[3])
{
  const int flatAxis = FlatAxisOf(image);
  for (int row = 0; row < 3; ++row)
  {
    normal[row] = flatAxis < 0 ? (row == 2 ? 1.0 : 0.0)
                               : image->GetDirectionMatrix()->GetElement(row, flatAxis);
  }
}
}

std::map<long long, std::size_t> CountLabels(vtkDataArray* scalars)
{
  std::map<long long, std::size_t> counts;
  LabelCountWorker worker{ &counts };
  if (!vtkArrayDispatch::Dispatch::Execute(scalars, worker))
  {
    worker(scalars);
  }
  return counts;
}

Analysis Analyse(vtkImageData* image, const MeshResult& mesh, const Options& options, bool measure)
{
  const auto start = std::chrono::steady_clock::now();
  Analysis analysis;
  analysis.VoxelVolume = VoxelVolumeOf(image);
  vtkPolyData* surface = mesh.Surface;
  const std::vector<long long> cellPoints = CellPointIds(surface, mesh.CellSize);
  const std::vector<long long> pairs =
    Flatten<long long>(surface->GetCellData()->GetArray("BoundaryLabels"));
  const std::size_t numCells = pairs.size() / 2;
  // Every non-background label of the surface, sorted, with its unmatched edges.
  const std::vector<std::pair<long long, std::size_t>> unmatched = m3c::CountUnmatchedEdges(
    cellPoints.data(), mesh.CellSize, numCells, pairs.data(), options.Background);
  std::vector<m3c::MaterialMeasure> measures;
  std::map<long long, std::size_t> voxelCounts;
  if (measure)
  {
    const std::vector<double> coordinates = Flatten<double>(surface->GetPoints()->GetData());
    double planeNormal[3];
    PlaneNormalOf(image, planeNormal);
    try
    {
      measures = m3c::MeasureMaterials(coordinates.data(), coordinates.size() / 3,
        cellPoints.data(), mesh.CellSize, numCells, pairs.data(), options.Background, planeNormal);
    }
    catch (const std::exception& exception)
    {
      Fail(std::string("cannot measure the surface: ") + exception.what());
    }
    voxelCounts = CountLabels(image->GetPointData()->GetScalars());
  }

  // unmatched and measures are both sorted by label and list the same labels.
  std::vector<long long> labels;
  for (std::size_t i = 0; i < unmatched.size(); ++i)
  {
    const long long label = unmatched[i].first;
    labels.push_back(label);
    MaterialFigures figures;
    figures.Measure.label = label;
    if (i < measures.size() && measures[i].label == label)
    {
      figures.Measure = measures[i];
    }
    figures.UnmatchedEdges = unmatched[i].second;
    const auto voxels = voxelCounts.find(label);
    figures.Voxels = voxels == voxelCounts.end() ? 0 : voxels->second;
    if (figures.UnmatchedEdges == 0)
    {
      ++analysis.ClosedCount;
    }
    else
    {
      analysis.OpenLabels.push_back(label);
    }
    analysis.Materials.push_back(figures);
  }
  for (const long long label : options.Labels)
  {
    if (!std::binary_search(labels.begin(), labels.end(), label))
    {
      analysis.MissingSelectedLabels.push_back(label);
    }
  }
  analysis.Seconds = m3c::SecondsSince(start);
  return analysis;
}
}
