// Region areas of M3S squares, for the exhaustive tests and the core fuzzer.
#ifndef mmtest_SquareRegions_h
#define mmtest_SquareRegions_h

#include "CubeCases.h"

#include <array>
#include <cstdint>
#include <map>

namespace mmtest
{
// Twice the signed area of each material's region of an M3S square, in doubled
// coordinates, from Green's theorem over the square's boundary pieces and the segments.
inline std::map<int, long long> TwiceRegionAreas(
  const m3c::SquareCase& square, const std::uint8_t r[4])
{
  std::map<int, long long> twiceArea;
  auto add = [&](int material, std::array<int, 2> p, std::array<int, 2> q)
  {
    twiceArea[material] +=
      static_cast<long long>(p[0]) * q[1] - static_cast<long long>(p[1]) * q[0];
  };
  const std::array<std::array<int, 2>, 4> corners = { { { 0, 0 }, { 2, 0 }, { 2, 2 }, { 0, 2 } } };
  for (int k = 0; k < 4; ++k)
  {
    const int next = (k + 1) % 4;
    if (r[k] == r[next])
    {
      add(r[k], corners[k], corners[next]);
    }
    else
    {
      const auto mid = m3c::SquareNodePosition(k);
      add(r[k], corners[k], mid);
      add(r[next], mid, corners[next]);
    }
  }
  for (int s = 0; s < square.NumberOfSegments; ++s)
  {
    const auto& seg = square.Segments[s];
    const auto a = m3c::SquareNodePosition(seg.From), b = m3c::SquareNodePosition(seg.To);
    add(seg.Left, a, b);
    add(seg.Right, b, a);
  }
  return twiceArea;
}
}

#endif
