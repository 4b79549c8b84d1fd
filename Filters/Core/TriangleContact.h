// The triangle geometry of the decimation (Decimation.h): a triangle's quality, a point's
// distance to a triangle, and the contact predicate that keeps a step's new triangles
// from touching others. Distances here are absolute; the crossing search (CellCrossings.h)
// has predicates of its own, with a tolerance relative to each pair's size and a shared
// point judged by angles. Plain C++.
#ifndef m3c_TriangleContact_h
#define m3c_TriangleContact_h

#include "Vector3.h"

#include <cmath>

namespace m3c
{
/// 1 for an equilateral triangle, 0 for a degenerate one.
inline double Quality(Vector3 a, Vector3 b, Vector3 c)
{
  const double squares = Dot(b - a, b - a) + Dot(c - b, c - b) + Dot(a - c, a - c);
  return squares > 0 ? 2.0 * std::sqrt(3.0) * Norm(Cross(b - a, c - a)) / squares : 0.0;
}

/// Distance from p to triangle abc, by its closest point (Ericson, Real-Time Collision
/// Detection, 5.1.5). Inline: the decimation's error bound samples it many times a step.
inline double TriangleDistance(Vector3 p, Vector3 a, Vector3 b, Vector3 c)
{
  const Vector3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = Dot(ab, ap), d2 = Dot(ac, ap);
  if (d1 <= 0 && d2 <= 0)
  {
    return Norm(ap);
  }
  const Vector3 bp = p - b;
  const double d3 = Dot(ab, bp), d4 = Dot(ac, bp);
  if (d3 >= 0 && d4 <= d3)
  {
    return Norm(bp);
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0)
  {
    return Norm(p - (a + (d1 / (d1 - d3)) * ab));
  }
  const Vector3 cp = p - c;
  const double d5 = Dot(ab, cp), d6 = Dot(ac, cp);
  if (d6 >= 0 && d5 <= d6)
  {
    return Norm(cp);
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0)
  {
    return Norm(p - (a + (d2 / (d2 - d6)) * ac));
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
  {
    return Norm(p - (b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b)));
  }
  const double denominator = 1.0 / (va + vb + vc);
  return Norm(p - (a + (vb * denominator) * ab + (vc * denominator) * ac));
}

/// A triangle's unit normal; Flat when it has no area (or no finite one).
struct Facet
{
  Vector3 Normal;
  bool Flat;
};

inline Facet FacetOf(const Vector3 c[3])
{
  const Vector3 n = Cross(c[1] - c[0], c[2] - c[0]);
  const double length = Norm(n);
  return { (1.0 / length) * n, !(length > 0) };
}

/// TrianglesTouch, with each triangle's facet given: a triangle meeting many others has it
/// computed once.
bool FacetsTouch(const Vector3 a[3], const int aIds[3], const Facet& fa, const Vector3 b[3],
  const int bIds[3], const Facet& fb, double tolerance);

/// The intersection predicate of the decimation, exposed for unit tests: true when the
/// two triangles come closer than `tolerance` anywhere except at the points they share
/// by id (equal ids are the same point); a shared edge is allowed only with the two
/// triangles on opposite sides of it or out of each other's plane. Degenerate triangles
/// and triangles with all three ids in common count as touching.
bool TrianglesTouch(const double a[3][3], const int aIds[3], const double b[3][3],
  const int bIds[3], double tolerance);
}

#endif
