// Hand-made multi-material cells for the core's unit tests: point ids and BoundaryLabels
// pairs, added cell by cell, and the smallest closed example with an interface.
#ifndef mmtest_HandMadeCells_h
#define mmtest_HandMadeCells_h

#include <cstddef>
#include <vector>

namespace mmtest
{
struct Cells
{
  int Size = 3; // 3 triangles, 2 segments
  std::vector<long long> Points;
  std::vector<long long> Labels;

  void Add(std::vector<long long> points, long long first, long long second)
  {
    this->Points.insert(this->Points.end(), points.begin(), points.end());
    this->Labels.insert(this->Labels.end(), { first, second });
  }
  std::size_t Count() const { return this->Labels.size() / 2; }
};

/// Two tetrahedra on the triangle 0 1 2: material 1 with apex 3 above it, material 2 with
/// apex 4 below, background 0; every triangle oriented outward of its first label, so
/// the shared face is seen reversed by material 2. Material 2's cells come first.
/// TetrahedraPoints places them: 0 1 2 in z = 0, 3 at z = 1, 4 at z = -1.
inline Cells TwoTetrahedra()
{
  Cells cells;
  cells.Add({ 0, 4, 1 }, 2, 0);
  cells.Add({ 0, 2, 4 }, 2, 0);
  cells.Add({ 1, 4, 2 }, 2, 0);
  cells.Add({ 0, 2, 1 }, 1, 2); // the shared face
  cells.Add({ 0, 1, 3 }, 1, 0);
  cells.Add({ 0, 3, 2 }, 1, 0);
  cells.Add({ 1, 2, 3 }, 1, 0);
  return cells;
}

inline const std::vector<double> TetrahedraPoints = { 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0,
  -1 };
}

#endif
