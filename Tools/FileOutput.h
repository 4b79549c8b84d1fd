// m3c's output files: each is written under a temporary name next to its target and
// renamed over it only when complete, so that a failure (or Ctrl-C) never leaves a
// partial file; and the one way bytes are written, noticing every failed write.
#ifndef m3c_tool_FileOutput_h
#define m3c_tool_FileOutput_h

#include <string>

namespace m3c::tool
{
/// Removes the temporary files in flight when SIGINT, SIGTERM or SIGHUP ends the process.
void RemoveTemporariesOnSignals();

/// A file written under a temporary name in the target's directory (so rename() is
/// atomic) and moved over the target by Commit(); removed if never committed. Creating
/// it finds an unwritable place before any expensive work.
class AtomicOutput
{
public:
  /// `role` names the file in messages ("output", "stats", ...).
  AtomicOutput(const std::string& target, const std::string& role);
  ~AtomicOutput();
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;

  const std::string& TemporaryPath() const { return this->Temporary; }
  void Commit();

private:
  std::string Target;
  std::string Role;
  std::string Temporary;
  bool Committed = false;
  int Slot = -1;
};

/// Writes bytes to path, failing with "cannot write <what>: <reason>" on any error,
/// including the "disk full" that only fclose() may see.
void SaveBytes(const std::string& path, const std::string& bytes, const std::string& what);
}

#endif
