// VTK's messages during a step of m3c (reading, meshing, writing), kept for the one error
// line instead of reaching the terminal.
#ifndef m3c_tool_VtkMessages_h
#define m3c_tool_VtkMessages_h

#include <functional>
#include <string>
#include <vector>

class vtkObject;

namespace m3c::tool
{
/// Replaces VTK's global output window for the rest of the process, so that messages of
/// objects nobody observes (executives, helpers inside readers) are kept for the error
/// line; warnings and text are dropped. Undone by ReleaseVtkOutput().
void CaptureVtkOutput();
void ReleaseVtkOutput();

struct StepMessages
{
  /// Some VTK object reported an error.
  bool Failed = false;
  /// The most specific error, plain: the first of a watched object, else the first that
  /// reached the global output window; "" when it was only an executive's "Algorithm ...
  /// returned failure for request", which names no cause.
  std::string Reason;
  /// With captureStderr: the first line printed to stderr (MetaIO prints its errors).
  std::string Printed;
  /// The warnings of the watched objects, plain.
  std::vector<std::string> Warnings;
};

/// Runs `step`, observing the errors and warnings of `watched` (so VTK prints none).
StepMessages RunWatched(
  const std::vector<vtkObject*>& watched, bool captureStderr, const std::function<void()>& step);
}

#endif
