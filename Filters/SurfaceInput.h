// The VTK side shared by the filters: reading a multi-material surface (an extractor,
// smoother or decimator output) into the plain arrays the core works on, with the checks
// every surface filter makes on its input, sizing their output arrays and the class of
// their output nodes. Private to
// the module (not installed); exported for its unit test.
#ifndef m3c_SurfaceInput_h
#define m3c_SurfaceInput_h

#include "LargeArrays.h"

#include "vtkFiltersMultiMaterialModule.h" // For export macro
#include "vtkType.h"                       // For vtkIdType

#include <string>

class vtkDataArray;
class vtkPolyData;

namespace m3c
{
struct SurfaceArrays
{
  int CellSize = 3;                 // 3 for triangles, 2 for segments
  LargeArray<long long> CellPoints; // CellSize ids per cell
  LargeArray<long long> Pairs;      // BoundaryLabels, 2 per cell
  LargeArray<double> Points;        // 3 per point
};

/// Fills `surface` from `input`: triangles only (Polys) or segments only (Lines of two
/// points), a 2-component "BoundaryLabels" cell array of integral values, finite points.
/// Returns an empty string on success, else what is wrong (for an error message).
VTKFILTERSMULTIMATERIAL_EXPORT std::string ReadSurface(vtkPolyData* input, SurfaceArrays& surface);

/// Sizes `array` to `tuples` tuples, its storage in huge pages where it is large
/// (LargeArrays.h): for the filters' output arrays, before their values are written.
VTKFILTERSMULTIMATERIAL_EXPORT void ResizeInHugePages(vtkDataArray* array, vtkIdType tuples);

/// Adds (or replaces) point data "NodeType" of a triangle or segment mesh with a
/// 2-component "BoundaryLabels" (ReadSurface accepted it), the pairs sorted per cell so
/// that the same two materials read alike.
VTKFILTERSMULTIMATERIAL_EXPORT void AddNodeTypes(vtkPolyData* mesh);

/// The field-data array `name` of `input` with `components` components, or null.
VTKFILTERSMULTIMATERIAL_EXPORT vtkDataArray* FieldArray(
  vtkPolyData* input, const char* name, int components);
}

#endif
