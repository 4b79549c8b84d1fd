// m3c's surface output in the format its extension picks.
#ifndef m3c_tool_SurfaceWriters_h
#define m3c_tool_SurfaceWriters_h

#include "CommandLine.h"
#include "Meshing.h"

#include <string>

namespace m3c::tool
{
/// Writes the surface to path (a temporary file of options.Output) in options.Writer's
/// format; fails with the reason on any error, a full disk included.
void WriteSurface(const MeshResult& mesh, const Options& options, const std::string& path);
}

#endif
