// m3c's surface files (-o and each file of --split) in the format their extension picks.
#ifndef m3c_tool_SurfaceWriters_h
#define m3c_tool_SurfaceWriters_h

#include "CommandLine.h"

#include <array>
#include <string>

class vtkPolyData;

namespace m3c::tool
{
/// One surface file: written to Path (a temporary file of Target, which messages name).
struct SurfaceFile
{
  std::string Target;
  std::string Path;
  OutputFormat Format = OutputFormat::XMLPolyData;
  /// The colour of every point (RGBA), for the formats that carry one (PLY); null for none.
  const std::array<unsigned char, 4>* Colour = nullptr;
};

/// Writes the surface of cells of cellSize points (3 triangles, 2 segments) to the file;
/// fails with the reason on any error, a full disk included.
void WriteSurface(vtkPolyData* surface, int cellSize, const SurfaceFile& file);
}

#endif
