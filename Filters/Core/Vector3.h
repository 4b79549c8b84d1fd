// Small 3D vectors read from the core's coordinate arrays, their arithmetic, segment
// distances and float rounding, shared by the core's geometry (crossing search,
// decimation, volume-mesh export, measures). Plain C++, header only.
#ifndef m3c_Vector3_h
#define m3c_Vector3_h

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace m3c
{
using Vector3 = std::array<double, 3>;

/// The point whose coordinates start at p (3 doubles a point, as the core's arrays hold them).
inline Vector3 Load(const double* p)
{
  return { p[0], p[1], p[2] };
}

inline Vector3 operator+(const Vector3& a, const Vector3& b)
{
  return { a[0] + b[0], a[1] + b[1], a[2] + b[2] };
}
inline Vector3 operator-(const Vector3& a, const Vector3& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}
inline Vector3 operator*(double s, const Vector3& a)
{
  return { s * a[0], s * a[1], s * a[2] };
}
inline double Dot(const Vector3& a, const Vector3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
inline Vector3 Cross(const Vector3& a, const Vector3& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}
inline double Norm(const Vector3& a)
{
  return std::sqrt(Dot(a, a));
}
/// a scaled to length 1; the zero vector stays zero.
inline Vector3 Unit(const Vector3& a)
{
  const double length = Norm(a);
  return length > 0 ? (1.0 / length) * a : a;
}

/// Distance from point p to segment ab.
inline double PointSegmentDistance(const Vector3& p, const Vector3& a, const Vector3& b)
{
  const Vector3 d = b - a;
  const double length2 = Dot(d, d);
  const double t = length2 > 0 ? std::clamp(Dot(p - a, d) / length2, 0.0, 1.0) : 0.0;
  return Norm(p - (a + t * d));
}

/// Distance between segments pq and rs (closest points by clamped parameters).
inline double SegmentDistance(
  const Vector3& p, const Vector3& q, const Vector3& r, const Vector3& s)
{
  const Vector3 d1 = q - p, d2 = s - r, w = p - r;
  const double a = Dot(d1, d1), e = Dot(d2, d2), f = Dot(d2, w);
  double u = 0, v = 0;
  if (a <= 0 && e <= 0)
  {
    return Norm(w);
  }
  if (a <= 0)
  {
    v = std::clamp(f / e, 0.0, 1.0);
  }
  else
  {
    const double c = Dot(d1, w);
    if (e <= 0)
    {
      u = std::clamp(-c / a, 0.0, 1.0);
    }
    else
    {
      const double b = Dot(d1, d2), denominator = a * e - b * b;
      u = denominator > 0 ? std::clamp((b * f - c * e) / denominator, 0.0, 1.0) : 0.0;
      v = (b * u + f) / e;
      if (v < 0)
      {
        v = 0;
        u = std::clamp(-c / a, 0.0, 1.0);
      }
      else if (v > 1)
      {
        v = 1;
        u = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return Norm((p + u * d1) - (r + v * d2));
}

// The largest float not above x, and the smallest not below it, for float boxes that
// hold their double ones (a libm call per coordinate would cost more than the rest).
inline float FloatBelow(double x)
{
  const float f = static_cast<float>(x);
  return static_cast<double>(f) <= x ? f
                                     : std::nextafter(f, -std::numeric_limits<float>::infinity());
}
inline float FloatAbove(double x)
{
  const float f = static_cast<float>(x);
  return static_cast<double>(f) >= x ? f
                                     : std::nextafter(f, std::numeric_limits<float>::infinity());
}
}

#endif
