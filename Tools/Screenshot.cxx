#include "Screenshot.h"

#include "LabelTableFiles.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkIntArray.h>
#include <vtkLookupTable.h>
#include <vtkMath.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkWindowToImageFilter.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <stdexcept>

namespace
{
// One colour per material, of the given labels in increasing order: the label table's
// (opaque) where the surface carries one, else hues a golden angle apart, so that
// materials with nearby labels (often neighbours in an atlas) differ clearly.
vtkSmartPointer<vtkLookupTable> MaterialColours(
  const std::map<long long, int>& indexOf, const m3c::LabelTable& labelTable)
{
  const int count = static_cast<int>(indexOf.size());
  auto table = vtkSmartPointer<vtkLookupTable>::New();
  table->SetNumberOfTableValues(count);
  table->SetTableRange(0, count - 1);
  for (const auto& [label, i] : indexOf)
  {
    const auto entry = labelTable.find(label);
    if (entry != labelTable.end())
    {
      const std::array<unsigned char, 4>& colour = entry->second.Colour;
      table->SetTableValue(i, colour[0] / 255.0, colour[1] / 255.0, colour[2] / 255.0, 1.0);
      continue;
    }
    const double hue = std::fmod(i * 0.381966, 1.0);
    const double value = i % 3 == 0 ? 0.95 : (i % 3 == 1 ? 0.8 : 0.65);
    double rgb[3];
    vtkMath::HSVToRGB(hue, 0.65, value, rgb, rgb + 1, rgb + 2);
    table->SetTableValue(i, rgb[0], rgb[1], rgb[2], 1.0);
  }
  return table;
}

// The surface to draw: the cells kept (all, or those not cut away), each with the index
// of its material in increasing label order as cell scalars.
vtkSmartPointer<vtkPolyData> ColouredCells(
  vtkPolyData* surface, const m3c::ScreenshotOptions& options, std::map<long long, int>& indexOf)
{
  vtkDataArray* labels = surface->GetCellData()->GetArray("BoundaryLabels");
  if (!labels || labels->GetNumberOfComponents() != 2)
  {
    throw std::runtime_error("the surface has no BoundaryLabels to colour by");
  }
  for (vtkIdType cell = 0; cell < labels->GetNumberOfTuples(); ++cell)
  {
    indexOf.emplace(static_cast<long long>(labels->GetComponent(cell, 0)), 0);
  }
  int materials = 0;
  for (auto& entry : indexOf)
  {
    entry.second = materials++;
  }

  double bounds[6];
  surface->GetBounds(bounds);
  const double cutX = 0.5 * (bounds[0] + bounds[1]);
  vtkNew<vtkCellArray> kept;
  vtkNew<vtkIntArray> material;
  material->SetName("Material");
  vtkNew<vtkIdList> cellPoints;
  for (vtkIdType cell = 0; cell < surface->GetNumberOfCells(); ++cell)
  {
    surface->GetCellPoints(cell, cellPoints);
    if (options.CutAway)
    {
      double centreX = 0.0;
      for (vtkIdType i = 0; i < cellPoints->GetNumberOfIds(); ++i)
      {
        centreX += surface->GetPoint(cellPoints->GetId(i))[0];
      }
      if (centreX > cutX * cellPoints->GetNumberOfIds())
      {
        continue;
      }
    }
    kept->InsertNextCell(cellPoints);
    material->InsertNextValue(indexOf[static_cast<long long>(labels->GetComponent(cell, 0))]);
  }
  auto drawn = vtkSmartPointer<vtkPolyData>::New();
  drawn->SetPoints(surface->GetPoints());
  if (surface->GetNumberOfPolys() > 0)
  {
    drawn->SetPolys(kept);
  }
  else
  {
    drawn->SetLines(kept);
  }
  drawn->GetCellData()->SetScalars(material);
  return drawn;
}
}

void m3c::SaveScreenshot(
  vtkPolyData* surface, const ScreenshotOptions& options, const std::string& path)
{
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display)
  {
    // Debian's VTK renders through X; without a display it would abort.
    throw std::runtime_error("rendering needs an X display (DISPLAY is not set; run m3c "
                             "under xvfb-run)");
  }
  if (surface->GetNumberOfCells() == 0)
  {
    throw std::runtime_error("the surface is empty");
  }
  std::map<long long, int> indexOf;
  vtkSmartPointer<vtkPolyData> drawn = ColouredCells(surface, options, indexOf);

  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(drawn);
  mapper->SetLookupTable(MaterialColours(indexOf, m3c::LabelTableArrays(surface->GetFieldData())));
  mapper->SetScalarModeToUseCellData();
  mapper->UseLookupTableScalarRangeOn();
  mapper->SetColorModeToMapScalars();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetLineWidth(2.0); // 2D images give segments

  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->SetBackground(0.1, 0.1, 0.12);
  // Looking at the cut face (normal +x) from the side, slightly from above and the front.
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetPosition(1.0, -0.7, 0.5);
  camera->SetViewUp(0.0, 0.0, 1.0);
  double bounds[6];
  surface->GetBounds(bounds); // the whole surface, also when cut away
  renderer->ResetCamera(bounds);

  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(options.Width, options.Height);
  window->AddRenderer(renderer);
  window->Render();

  vtkNew<vtkWindowToImageFilter> capture;
  capture->SetInput(window);
  capture->ReadFrontBufferOff();
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(capture->GetOutputPort());
  writer->SetFileName(path.c_str());
  writer->Write();
  if (writer->GetErrorCode() != 0)
  {
    throw std::runtime_error("cannot write the PNG file");
  }
}
