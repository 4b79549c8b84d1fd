// What m3c prints on success (not with --quiet).
#ifndef m3c_tool_Summary_h
#define m3c_tool_Summary_h

#include "Analysis.h"

class vtkImageData;

namespace m3c::tool
{
void PrintSummary(vtkImageData* image, const MeshResult& mesh, const Analysis& analysis,
  const Options& options, const Timings& timings);
}

#endif
