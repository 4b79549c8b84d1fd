// m3c --export-tetgen/--export-medit/--export-gmsh: the surface as the input of a
// tetrahedral mesher.
#ifndef m3c_tool_VolumeMeshInputs_h
#define m3c_tool_VolumeMeshInputs_h

#include "CommandLine.h"
#include "Meshing.h"

#include "VolumeMeshExport.h"

#include <string>
#include <vector>

namespace m3c::tool
{
/// Writes the exports of options.VolumeMeshExports to `paths` (their temporary files, in
/// the same order) from one piecewise-linear complex, returned for the summary.
m3c::PiecewiseLinearComplex WriteVolumeMeshInputs(
  const MeshResult& mesh, const Options& options, const std::vector<std::string>& paths);
}

#endif
