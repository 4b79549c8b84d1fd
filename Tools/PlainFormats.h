// The geometry-only formats m3c writes itself, as bytes for SaveBytes(): VTK 9.1's
// vtkOBJWriter does not notice a failed write (a full disk gives a truncated file and
// success) and has no in-memory output, and vtkPLYWriter writes single-precision points
// only (the extractor gives double precision for rotated images).
#ifndef m3c_tool_PlainFormats_h
#define m3c_tool_PlainFormats_h

#include <array>
#include <string>

class vtkPolyData;

namespace m3c::tool
{
/// Wavefront OBJ text: the points, then the triangles (f) or segments (l) of cellSize
/// points each.
std::string ObjText(vtkPolyData* surface, int cellSize);

/// Binary little-endian PLY of the triangles, points in their own precision; with a
/// colour, every vertex gets it (red, green, blue, alpha: uchar properties, the ones
/// MeshLab, Blender and slicers for 3D printing read).
std::string PlyBytes(vtkPolyData* surface, const std::array<unsigned char, 4>* colour = nullptr);
}

#endif
