#include "Meshing.h"

#include "Analysis.h"
#include "Messages.h"
#include "PieceSeams.h"
#include "ProgressBar.h"
#include "VtkMessages.h"

#include "vtkMultiMaterialDecimate.h"
#include "vtkMultiMaterialMarchingCubes.h"
#include "vtkMultiMaterialSmooth.h"

#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataStreamer.h>

#include <cstdio>
#include <utility>
#include <vector>

namespace m3c::tool
{
namespace
{
// One pipeline step's part of the progress bar: [From, From + Share).
struct ProgressSpan
{
  double From;
  double Share;
};

void OnProgress(vtkObject*, unsigned long, void* clientData, void* callData)
{
  const auto* span = static_cast<const ProgressSpan*>(clientData);
  if (callData)
  {
    TheProgressBar().Update(span->From + span->Share * *static_cast<double*>(callData));
  }
}

// Why an image gave no surface.
std::string NoSurfaceReason(vtkImageData* image, const Options& options)
{
  if (!options.Labels.empty())
  {
    return "none of the labels " + JoinLabels(options.Labels) + " given with --labels occurs in " +
      Quoted(options.Input);
  }
  const auto counts = CountLabels(image->GetPointData()->GetScalars());
  const bool onlyBackground = counts.size() == 1 && counts.begin()->first == options.Background;
  return onlyBackground ? "every voxel of " + Quoted(options.Input) + " is background (label " +
      std::to_string(options.Background) + ")"
                        : "the image has no boundary between materials";
}

// What breaks the filters' output contract (cells of one size, a BoundaryLabels pair per
// cell), or "".
std::string ContractProblem(vtkPolyData* surface, int cellSize)
{
  vtkCellArray* cells = cellSize == 3 ? surface->GetPolys() : surface->GetLines();
  const vtkIdType numCells = cells->GetNumberOfCells();
  if (surface->GetNumberOfCells() != numCells || cells->GetMaxCellSize() != cellSize ||
    cells->GetNumberOfConnectivityIds() != cellSize * numCells)
  {
    return "cells other than " + std::string(cellSize == 3 ? "triangles" : "segments");
  }
  vtkDataArray* labels = surface->GetCellData()->GetArray("BoundaryLabels");
  if (!labels || labels->GetNumberOfComponents() != 2 || labels->GetNumberOfTuples() != numCells)
  {
    return "no 2-component BoundaryLabels per cell";
  }
  return "";
}
}

MeshResult Mesh(vtkImageData* image, const Options& options)
{
  vtkNew<vtkMultiMaterialMarchingCubes> extract;
  extract->SetInputData(image);
  extract->SetBackgroundLabel(options.Background);
  extract->SetAllowFragmentedLabels(options.AllowFragmentedLabels);
  extract->SetLabelTableFileName(options.LabelTable.c_str());
  extract->SetNumberOfPriorityLabels(static_cast<int>(options.Priority.size()));
  for (std::size_t i = 0; i < options.Priority.size(); ++i)
  {
    extract->SetPriorityLabel(static_cast<int>(i), options.Priority[i]);
  }
  extract->SetNumberOfSelectedLabels(static_cast<int>(options.Labels.size()));
  for (std::size_t i = 0; i < options.Labels.size(); ++i)
  {
    extract->SetSelectedLabel(static_cast<int>(i), options.Labels[i]);
  }

  // The steps of the pipeline, each with its share of the progress bar.
  std::vector<std::pair<vtkAlgorithm*, double>> steps{ { extract, 1.0 } };
  vtkNew<vtkMultiMaterialSmooth> smooth;
  if (options.SmoothIterations > 0)
  {
    smooth->SetInputConnection(extract->GetOutputPort());
    smooth->SetNumberOfIterations(options.SmoothIterations);
    smooth->SetSmoothingMethod(options.SmoothMethod);
    smooth->SetRelaxationFactor(options.Relaxation);
    smooth->SetPassBand(options.PassBand);
    smooth->SetConstrainMotion(options.ConstrainMotion);
    smooth->SetConstraintDistance(options.ConstraintDistance);
    steps = { { extract, 0.4 }, { smooth, 0.6 } };
  }
  vtkNew<vtkMultiMaterialDecimate> decimate;
  if (options.Decimate > 0.0)
  {
    decimate->SetInputConnection(steps.back().first->GetOutputPort());
    decimate->SetDecimationMethod(options.DecimateMethod);
    decimate->SetTargetReduction(options.Decimate);
    decimate->SetMaximumError(options.MaxError);
    for (auto& step : steps)
    {
      step.second *= 0.5;
    }
    steps.push_back({ decimate, 0.5 });
    // Each block is decimated with its seams locked, then the joined blocks released.
    decimate->SetNumberOfStreamDivisions(options.Pieces);
  }
  vtkNew<vtkPolyDataStreamer> stream;
  const bool streamed = options.Pieces > 1 && options.Decimate == 0.0;
  if (streamed)
  {
    stream->SetInputConnection(steps.back().first->GetOutputPort());
    stream->SetNumberOfStreamDivisions(options.Pieces);
    steps.push_back({ stream, 0.0 });
  }
  if (options.Pieces > 1)
  {
    // The steps before the last run once per block: only the last one's progress counts,
    // and their outputs go as soon as the next step has read them.
    for (auto& step : steps)
    {
      const bool last = step.first == steps.back().first;
      step.second = last ? 1.0 : 0.0;
      step.first->SetReleaseDataFlag(!last);
    }
  }

  std::vector<ProgressSpan> spans;
  spans.reserve(steps.size());
  std::vector<vtkObject*> watched;
  double done = 0.0;
  for (const auto& [step, share] : steps)
  {
    watched.push_back(step);
    spans.push_back({ done, share });
    done += share;
    if (TheProgressBar().IsEnabled())
    {
      vtkNew<vtkCallbackCommand> progress;
      progress->SetCallback(OnProgress);
      progress->SetClientData(&spans.back());
      step->AddObserver(vtkCommand::ProgressEvent, progress);
    }
  }
  vtkAlgorithm* last = steps.back().first;
  const StepMessages messages = RunWatched(watched, false, [last] { last->Update(); });
  bool failed = messages.Failed;
  for (const auto& step : steps)
  {
    failed = failed || step.first->GetErrorCode() != 0;
  }
  if (failed)
  {
    TheProgressBar().Abandon();
    Fail("cannot mesh " + Quoted(options.Input) + ": " +
      (messages.Reason.empty() ? std::string("the filter failed") : messages.Reason));
  }
  TheProgressBar().Finish();
  PrintWarnings(messages.Warnings, options.Quiet);

  MeshResult result;
  auto* output = vtkPolyData::SafeDownCast(last->GetOutputDataObject(0));
  result.Surface = streamed ? m3c::JoinPieces({ output }) : vtkSmartPointer<vtkPolyData>(output);
  vtkPolyData* surface = result.Surface;
  if (surface->GetNumberOfPolys() == 0 && surface->GetNumberOfLines() == 0)
  {
    Fail("no surface: " + NoSurfaceReason(image, options));
  }
  result.CellSize = surface->GetNumberOfPolys() > 0 ? 3 : 2;
  const std::string problem = ContractProblem(surface, result.CellSize);
  if (!problem.empty())
  {
    Fail("the filter's output breaks its contract (" + problem + ")");
  }
  result.ClosedByConstruction = extract->GetCloseBoundary();
  if (options.Decimate > 0.0)
  {
    result.AchievedReduction = decimate->GetAchievedReduction();
  }
  return result;
}
}
