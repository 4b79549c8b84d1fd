// m3c's input: the label image, read with vtkMultiMaterialImageReader.
#ifndef m3c_tool_Input_h
#define m3c_tool_Input_h

#include <vtkSmartPointer.h>

#include <string>

class vtkImageData;

namespace m3c::tool
{
/// The image at path (its component `layer`, unless -1), with one scalar component per
/// point; fails with one message (the reader's, or what the reader printed, or what the
/// image lacks) otherwise. Prints the reader's warnings about a segmentation's segments
/// unless quiet; those of VTK's readers (NIfTI s-form notes) do not concern the labels.
vtkSmartPointer<vtkImageData> ReadImage(const std::string& path, int layer, bool quiet);

/// The flat axis of a 2D image (the first of size 1), or -1 for a 3D one.
int FlatAxisOf(vtkImageData* image);
}

#endif
