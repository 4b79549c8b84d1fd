// Plain copies of a surface's arrays for the core functions m3c calls (measures,
// closure, volume-mesh export) and for its own OBJ and PLY writers.
#ifndef m3c_tool_SurfaceArrays_h
#define m3c_tool_SurfaceArrays_h

#include <vector>

class vtkDataArray;
class vtkPolyData;

namespace m3c::tool
{
/// Any numeric array as a flat vector of T (components interleaved).
template <typename T>
std::vector<T> Flatten(vtkDataArray* array);

extern template std::vector<double> Flatten<double>(vtkDataArray*);
extern template std::vector<long long> Flatten<long long>(vtkDataArray*);

/// The point ids of the surface's cells, cellSize of them each: its triangles (3) or its
/// segments (2).
std::vector<long long> CellPointIds(vtkPolyData* surface, int cellSize);
}

#endif
