// VTK 9.1's NRRD reader, made to read the image shape the header declares
// (ImageHeaderChecks.h, NrrdHeader): all four axes of a 4D file (a multi-layer 3D Slicer
// segmentation, whose "space" line comes before its sizes), and no vector axis where
// "kinds" says the first axis is a domain axis; and all the values of a gzip-encoded image
// of several components per voxel (it inflates one per voxel). Private to the module:
// vtkMultiMaterialImageReader reads .nrrd files with it.
#ifndef m3c_NrrdDeclaredShapeReader_h
#define m3c_NrrdDeclaredShapeReader_h

#include "vtkImageReader2.h"
#include "vtkSmartPointer.h"

namespace m3c
{
/// A vtkNrrdReader that corrects its guess of the image shape from the header; a header
/// whose declared shape has other than 2 or 3 image axes, or a size below 1, is an error
/// of the reader.
vtkSmartPointer<vtkImageReader2> NewNrrdDeclaredShapeReader();
}

#endif
