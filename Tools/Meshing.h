// m3c's pipeline: vtkMultiMaterialMarchingCubes, then vtkMultiMaterialSmooth and
// vtkMultiMaterialDecimate when asked for, with the progress bar.
#ifndef m3c_tool_Meshing_h
#define m3c_tool_Meshing_h

#include "CommandLine.h"

#include <vtkPolyData.h> // For MeshResult's destructor
#include <vtkSmartPointer.h>

class vtkImageData;

namespace m3c::tool
{
struct MeshResult
{
  vtkSmartPointer<vtkPolyData> Surface;
  int CellSize = 3;                // 3 triangles, 2 segments
  double AchievedReduction = -1.0; // after --decimate
  /// The extractor closed every material at the image border (CloseBoundary), so every
  /// material's surface is closed: the extractor makes it so, the smoother moves points
  /// only and the decimator keeps every material closed.
  bool ClosedByConstruction = false;
};

/// Meshes the image as the options say; fails with the filters' first error, or when
/// there is nothing to mesh.
MeshResult Mesh(vtkImageData* image, const Options& options);
}

#endif
