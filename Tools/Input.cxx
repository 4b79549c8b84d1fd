#include "Input.h"

#include "Messages.h"
#include "VtkMessages.h"

#include "vtkMultiMaterialImageReader.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>

#include <vector>

namespace m3c::tool
{
vtkSmartPointer<vtkImageData> ReadImage(const std::string& path, int layer, bool quiet)
{
  vtkNew<vtkMultiMaterialImageReader> reader;
  reader->SetFileName(path.c_str());
  reader->SetLayer(layer);
  // MetaIO prints some of its errors to std::cerr and still returns an image: anything
  // printed counts as a failure rather than meshing garbage.
  const StepMessages messages = RunWatched({ reader }, true, [&] { reader->Update(); });
  vtkSmartPointer<vtkImageData> image = reader->GetOutput();
  if (!messages.Reason.empty())
  {
    Fail(messages.Reason);
  }
  if (!messages.Printed.empty() || reader->GetErrorCode() != 0 || !image ||
    image->GetNumberOfPoints() == 0)
  {
    const std::string reason = !messages.Printed.empty() ? messages.Printed
                                                         : std::string("not a valid ") +
        vtkMultiMaterialImageReader::GetFormatName(path.c_str()) + " file";
    Fail("cannot read input " + Quoted(path) + ": " + reason);
  }
  std::vector<std::string> segmentWarnings;
  for (const std::string& warning : messages.Warnings)
  {
    if (warning.rfind("The segmentation ", 0) == 0)
    {
      segmentWarnings.push_back(warning);
    }
  }
  PrintWarnings(segmentWarnings, quiet);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  if (!scalars)
  {
    Fail("input " + Quoted(path) + " has no scalar values");
  }
  if (scalars->GetNumberOfComponents() != 1)
  {
    Fail("input " + Quoted(path) + " has " + std::to_string(scalars->GetNumberOfComponents()) +
      " components per voxel; a label image has 1 (--layer K meshes component K)");
  }
  return image;
}

int FlatAxisOf(vtkImageData* image)
{
  int dims[3];
  image->GetDimensions(dims);
  for (int axis = 0; axis < 3; ++axis)
  {
    if (dims[axis] == 1)
    {
      return axis;
    }
  }
  return -1;
}
}
