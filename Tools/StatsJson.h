// m3c --stats: the figures of a run as JSON (nlohmann/json).
#ifndef m3c_tool_StatsJson_h
#define m3c_tool_StatsJson_h

#include "Analysis.h"

#include <string>

class vtkImageData;

namespace m3c::tool
{
/// Writes the figures to path (a temporary file of options.StatsPath).
void WriteStats(const std::string& path, vtkImageData* image, const MeshResult& mesh,
  const Analysis& analysis, const Options& options, const Timings& timings);
}

#endif
