// The meshing progress bar on stderr, redrawn in place; drawn only once enabled (when
// stderr is a terminal and the run is not quiet).
#ifndef m3c_tool_ProgressBar_h
#define m3c_tool_ProgressBar_h

namespace m3c::tool
{
class ProgressBar
{
public:
  void Enable() { this->Enabled = true; }
  bool IsEnabled() const { return this->Enabled; }
  void Update(double fraction);
  /// Draws 100% and ends the line.
  void Finish();
  /// Wipes an unfinished bar so an error line starts clean.
  void Abandon();

private:
  bool Enabled = false;
  bool Drawn = false;
  int LastPercent = -1;
};

/// The process's one bar; global so that main()'s error handler can still wipe it.
ProgressBar& TheProgressBar();
}

#endif
