// Checks of image file headers that VTK 9.1's readers crash or hang on, made before the
// reader sees the file (Testing/Fuzz/vtk-defects/README.md lists the defects). Each
// returns what is wrong, or "" for a file the reader can take. Private to the module:
// vtkMultiMaterialImageReader runs them.
#ifndef m3c_ImageHeaderChecks_h
#define m3c_ImageHeaderChecks_h

#include <string>

namespace m3c
{
/// .nii and .nii.gz (NiftiHeaderCheck.cxx).
std::string NiftiHeaderProblem(const std::string& path);

/// .mha and .mhd (MetaImageHeaderCheck.cxx).
std::string MetaImageHeaderProblem(const std::string& path);

/// .nrrd (NrrdHeaderCheck.cxx).
std::string NrrdHeaderProblem(const std::string& path);
}

#endif
