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
#include <unordered_set>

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

// The non-background labels of BoundaryLabels, sorted. Neighbouring cells mostly bound
// the same few materials, so a label seen lately is found in a small table by its low
// bits before the set is asked.
struct SurfaceLabelsWorker
{
  long long Background;
  std::vector<long long>* Labels;

  template <typename ArrayT>
  void operator()(ArrayT* array)
  {
    constexpr std::size_t recentSize = 4096; // a power of two
    std::vector<long long> recent(recentSize, this->Background);
    std::unordered_set<long long> seen;
    for (const auto value : vtk::DataArrayValueRange(array))
    {
      const long long label = static_cast<long long>(value);
      long long& slot = recent[static_cast<std::size_t>(label) & (recentSize - 1)];
      if (label != slot && label != this->Background)
      {
        slot = label;
        seen.insert(label);
      }
    }
    this->Labels->assign(seen.begin(), seen.end());
    std::sort(this->Labels->begin(), this->Labels->end());
  }
};

std::vector<long long> SurfaceLabels(vtkPolyData* surface, long long background)
{
  std::vector<long long> labels;
  SurfaceLabelsWorker worker{ background, &labels };
  vtkDataArray* pairs = surface->GetCellData()->GetArray("BoundaryLabels");
  if (!vtkArrayDispatch::Dispatch::Execute(pairs, worker))
  {
    worker(pairs);
  }
  return labels;
}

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
  analysis.ClosureChecked = options.CheckClosure || !mesh.ClosedByConstruction;
  vtkPolyData* surface = mesh.Surface;
  const std::vector<long long> labels = SurfaceLabels(surface, options.Background);

  std::vector<long long> cellPoints;
  std::vector<long long> pairs;
  if (measure || analysis.ClosureChecked)
  {
    cellPoints = CellPointIds(surface, mesh.CellSize);
    pairs = Flatten<long long>(surface->GetCellData()->GetArray("BoundaryLabels"));
  }
  const std::size_t numCells = pairs.size() / 2;
  std::vector<std::pair<long long, std::size_t>> unmatched;
  if (analysis.ClosureChecked)
  {
    unmatched = m3c::CountUnmatchedEdges(
      cellPoints.data(), mesh.CellSize, numCells, pairs.data(), options.Background);
  }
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

  // labels, unmatched and measures are all sorted by label and list the same labels.
  for (std::size_t i = 0; i < labels.size(); ++i)
  {
    MaterialFigures figures;
    figures.Measure.label = labels[i];
    if (i < measures.size() && measures[i].label == labels[i])
    {
      figures.Measure = measures[i];
    }
    if (i < unmatched.size() && unmatched[i].first == labels[i])
    {
      figures.UnmatchedEdges = unmatched[i].second;
    }
    const auto voxels = voxelCounts.find(labels[i]);
    figures.Voxels = voxels == voxelCounts.end() ? 0 : voxels->second;
    if (figures.UnmatchedEdges == 0)
    {
      ++analysis.ClosedCount;
    }
    else
    {
      analysis.OpenLabels.push_back(labels[i]);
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
