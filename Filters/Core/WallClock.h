// Wall time of the parts of a run, which the core's reports give. Plain C++, header only.
#ifndef m3c_WallClock_h
#define m3c_WallClock_h

#include <chrono>

namespace m3c
{
/// Seconds of wall time since `start`.
inline double SecondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}
}

#endif
