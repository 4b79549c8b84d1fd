// Mesh comparison for regression tests against stored baselines.
#ifndef mmtest_BaselineCompare_h
#define mmtest_BaselineCompare_h

#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkPolyData;

namespace mmtest
{
// Compares a mesh against a baseline: point and cell counts, point coordinates within `tolerance`
// (same order), identical cell connectivity and cell types, and equal values of the named
// cell/point arrays. Returns "" when equal, else a message naming the first difference.
std::string CompareMeshes(vtkPolyData* actual, vtkPolyData* baseline, double tolerance,
  const std::vector<std::string>& cellArrays, const std::vector<std::string>& pointArrays);

// A baseline mesh (.vtp); empty when the file cannot be read.
vtkSmartPointer<vtkPolyData> ReadBaseline(const std::string& path);

// Writes a baseline (.vtp, compressed appended binary), creating its folder; true on success.
bool WriteBaseline(vtkPolyData* mesh, const std::string& path);

// True when MULTIMATERIAL_UPDATE_BASELINES=1: tests write baselines instead of comparing.
bool UpdatingBaselines();
}

#endif
