// The error quadric of the decimation's EdgeCollapse method (Garland-Heckbert, see
// Decimation.h): the sum of weighted squared distances to planes, its value at a point
// and its best point, in space or on a segment. Plain C++, header only.
#ifndef m3c_Quadric_h
#define m3c_Quadric_h

#include "Vector3.h"

#include <algorithm>
#include <cmath>

namespace m3c
{
/// Error quadric of squared distances to planes: p^T A p + 2 b.p + c.
struct Quadric
{
  double A[6] = {}; // xx xy xz yy yz zz
  double B[3] = {};
  double C = 0;

  void AddPlane(Vector3 n, double d, double weight)
  {
    A[0] += weight * n[0] * n[0];
    A[1] += weight * n[0] * n[1];
    A[2] += weight * n[0] * n[2];
    A[3] += weight * n[1] * n[1];
    A[4] += weight * n[1] * n[2];
    A[5] += weight * n[2] * n[2];
    B[0] += weight * d * n[0];
    B[1] += weight * d * n[1];
    B[2] += weight * d * n[2];
    C += weight * d * d;
  }
  Quadric& operator+=(const Quadric& o)
  {
    for (int i = 0; i < 6; ++i)
    {
      A[i] += o.A[i];
    }
    for (int i = 0; i < 3; ++i)
    {
      B[i] += o.B[i];
    }
    C += o.C;
    return *this;
  }
  Vector3 Times(Vector3 p) const
  {
    return { A[0] * p[0] + A[1] * p[1] + A[2] * p[2], A[1] * p[0] + A[3] * p[1] + A[4] * p[2],
      A[2] * p[0] + A[4] * p[1] + A[5] * p[2] };
  }
  double Value(Vector3 p) const
  {
    return std::max(0.0, Dot(p, Times(p)) + 2.0 * (B[0] * p[0] + B[1] * p[1] + B[2] * p[2]) + C);
  }
  // The best point of segment [a, b].
  Vector3 SegmentMinimum(Vector3 a, Vector3 b) const
  {
    const Vector3 d = b - a;
    const double curvature = Dot(d, Times(d));
    const double slope = Dot(d, Times(a)) + B[0] * d[0] + B[1] * d[1] + B[2] * d[2];
    const double t = curvature > 0 ? std::clamp(-slope / curvature, 0.0, 1.0) : 0.5;
    return a + t * d;
  }
  // The unconstrained minimum; false when A is nearly singular.
  bool Minimum(Vector3& p) const
  {
    const double c0 = A[3] * A[5] - A[4] * A[4], c1 = A[2] * A[4] - A[1] * A[5],
                 c2 = A[1] * A[4] - A[2] * A[3];
    const double determinant = A[0] * c0 + A[1] * c1 + A[2] * c2;
    const double scale = A[0] + A[3] + A[5];
    if (!(std::fabs(determinant) > 1e-6 * scale * scale * scale))
    {
      return false;
    }
    const double inverse[6] = { c0, c1, c2, A[0] * A[5] - A[2] * A[2], A[1] * A[2] - A[0] * A[4],
      A[0] * A[3] - A[1] * A[1] };
    const Vector3 b{ -B[0], -B[1], -B[2] };
    p = (1.0 / determinant) *
      Vector3{ inverse[0] * b[0] + inverse[1] * b[1] + inverse[2] * b[2],
        inverse[1] * b[0] + inverse[3] * b[1] + inverse[4] * b[2],
        inverse[2] * b[0] + inverse[4] * b[1] + inverse[5] * b[2] };
    return true;
  }
};
}

#endif
