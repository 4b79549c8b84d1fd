// Checks of image file headers that VTK 9.1's readers crash or hang on, made before the
// reader sees the file (Testing/Fuzz/vtk-defects/README.md lists the defects). Each
// returns what is wrong, or "" for a file the reader can take. Private to the module:
// vtkMultiMaterialImageReader runs them.
#ifndef m3c_ImageHeaderChecks_h
#define m3c_ImageHeaderChecks_h

#include "SlicerSegmentation.h" // For NrrdKeyValues

#include <string>
#include <vector>

namespace m3c
{
/// .nii and .nii.gz (NiftiHeaderCheck.cxx).
std::string NiftiHeaderProblem(const std::string& path);

/// .mha and .mhd (MetaImageHeaderCheck.cxx).
std::string MetaImageHeaderProblem(const std::string& path);

/// .nrrd (NrrdHeaderCheck.cxx).
std::string NrrdHeaderProblem(const std::string& path);

/// What a NRRD header declares, read as written: VTK 9.1's reader lets "space" reset the
/// dimension to 3, so it reads only three of the four sizes of a 4D file (a multi-layer
/// Slicer segmentation), and it guesses a vector axis where "kinds" says there is none.
struct NrrdHeader
{
  NrrdKeyValues KeyValues; // the "key:=value" lines
  int Dimension = 0;
  std::vector<long> Sizes;
  std::vector<std::string> Kinds; // empty when not given
  std::vector<double> Spacings;   // from "space directions" or "spacings"; 0 for "none"
};

/// The header of a NRRD file that NrrdHeaderProblem passed.
NrrdHeader ReadNrrdHeader(const std::string& path);
}

#endif
