#include "TriangleContact.h"

#include <algorithm>

namespace m3c
{
namespace
{
bool HasId(const int ids[3], int id)
{
  return ids[0] == id || ids[1] == id || ids[2] == id;
}

// x (in or near the plane of t, unit normal n) within tolerance of triangle t.
bool NearTriangle(Vector3 x, const Vector3 t[3], Vector3 n, double tolerance)
{
  for (int i = 0; i < 3; ++i)
  {
    const Vector3 edge = t[(i + 1) % 3] - t[i];
    const double length = Norm(edge);
    if (Dot(Cross(n, edge), x - t[i]) < -tolerance * length)
    {
      return false;
    }
  }
  return true;
}

// A segment leaving corner `corner` of t along `direction`, in t's plane: does it enter t?
// Directions along the corner's edges count as entering (conservative).
bool EntersCorner(const Vector3 t[3], int corner, Vector3 n, Vector3 direction)
{
  constexpr double angleTolerance = 1e-7;
  const Vector3 e1 = t[(corner + 1) % 3] - t[corner], e2 = t[(corner + 2) % 3] - t[corner];
  const double length = Norm(direction);
  return Dot(n, Cross(e1, direction)) >= -angleTolerance * Norm(e1) * length &&
    Dot(n, Cross(direction, e2)) >= -angleTolerance * Norm(e2) * length;
}

bool SegmentTouchesTriangle(Vector3 p, Vector3 q, int pId, int qId, const Vector3 t[3],
  const int tIds[3], Vector3 n, double tolerance)
{
  const bool pShared = HasId(tIds, pId), qShared = HasId(tIds, qId);
  if (pShared && qShared)
  {
    return false; // a shared edge: the other edges decide
  }
  const double dp = Dot(n, p - t[0]), dq = Dot(n, q - t[0]);
  if ((dp > tolerance && dq > tolerance) || (dp < -tolerance && dq < -tolerance))
  {
    return false;
  }
  if (std::fabs(dp) <= tolerance && std::fabs(dq) <= tolerance)
  {
    if (pShared || qShared)
    {
      const int shared = pShared ? pId : qId;
      const int corner = tIds[0] == shared ? 0 : (tIds[1] == shared ? 1 : 2);
      return EntersCorner(t, corner, n, pShared ? q - p : p - q);
    }
    if (NearTriangle(p, t, n, tolerance) || NearTriangle(q, t, n, tolerance))
    {
      return true;
    }
    for (int i = 0; i < 3; ++i)
    {
      if (SegmentDistance(p, q, t[i], t[(i + 1) % 3]) <= tolerance)
      {
        return true;
      }
    }
    return false;
  }
  if (pShared || qShared)
  {
    return false; // crosses the plane at the shared point only
  }
  const double s = std::clamp(dp / (dp - dq), 0.0, 1.0);
  return NearTriangle(p + s * (q - p), t, n, tolerance);
}

// The vertices of t not shared with `other` all lie beyond tolerance on one side of the
// plane (unit normal n through `origin`): then t meets that plane at shared points only.
bool OffPlane(const Vector3 t[3], const int tIds[3], const int otherIds[3], Vector3 n,
  Vector3 origin, double tolerance)
{
  int above = 0, below = 0, free = 0;
  for (int i = 0; i < 3; ++i)
  {
    if (!HasId(otherIds, tIds[i]))
    {
      ++free;
      const double d = Dot(n, t[i] - origin);
      above += d > tolerance;
      below += d < -tolerance;
    }
  }
  return free > 0 && (above == free || below == free);
}

// For triangles in one plane (unit normal n): an edge line of one triangle with the other
// beyond it by more than tolerance, except for shared points on that line.
bool SeparatedInPlane(const Vector3 a[3], const int aIds[3], const Vector3 b[3], const int bIds[3],
  Vector3 n, double tolerance)
{
  for (int side = 0; side < 2; ++side)
  {
    const Vector3* t = side ? b : a;
    const Vector3* other = side ? a : b;
    const int* tIds = side ? bIds : aIds;
    const int* otherIds = side ? aIds : bIds;
    for (int i = 0; i < 3; ++i)
    {
      const int j = (i + 1) % 3;
      Vector3 m = Cross(t[j] - t[i], n);
      const double length = Norm(m);
      if (!(length > 0))
      {
        continue;
      }
      m = (1.0 / length) * m;
      if (Dot(m, t[(i + 2) % 3] - t[i]) > 0)
      {
        m = -1.0 * m; // points away from t
      }
      bool separated = true;
      for (int k = 0; k < 3 && separated; ++k)
      {
        separated = HasId(tIds, otherIds[k]) ? otherIds[k] == tIds[i] || otherIds[k] == tIds[j]
                                             : Dot(m, other[k] - t[i]) > tolerance;
      }
      if (separated)
      {
        return true;
      }
    }
  }
  return false;
}
}

bool FacetsTouch(const Vector3 a[3], const int aIds[3], const Facet& fa, const Vector3 b[3],
  const int bIds[3], const Facet& fb, double tolerance)
{
  if (HasId(bIds, aIds[0]) && HasId(bIds, aIds[1]) && HasId(bIds, aIds[2]))
  {
    return true;
  }
  if (fa.Flat || fb.Flat)
  {
    return true;
  }
  const Vector3 na = fa.Normal, nb = fb.Normal;
  if (OffPlane(b, bIds, aIds, na, a[0], tolerance) || OffPlane(a, aIds, bIds, nb, b[0], tolerance))
  {
    return false;
  }
  int sharedCount = 0, aApex = 0, bApex = 0;
  for (int k = 0; k < 3; ++k)
  {
    sharedCount += HasId(bIds, aIds[k]);
    aApex = HasId(bIds, aIds[k]) ? aApex : k;
    bApex = HasId(aIds, bIds[k]) ? bApex : k;
  }
  if (sharedCount == 2)
  {
    // Both apexes in one plane with the edge (else OffPlane returned): they touch when
    // folded onto the same side of the shared edge.
    const Vector3 s = a[(aApex + 1) % 3], edge = a[(aApex + 2) % 3] - s;
    return Dot(Cross(edge, a[aApex] - s), Cross(edge, b[bApex] - s)) >= 0;
  }
  const bool coplanar = std::fabs(Dot(na, b[0] - a[0])) <= tolerance &&
    std::fabs(Dot(na, b[1] - a[0])) <= tolerance && std::fabs(Dot(na, b[2] - a[0])) <= tolerance;
  if (coplanar && SeparatedInPlane(a, aIds, b, bIds, na, tolerance))
  {
    return false;
  }
  for (int i = 0; i < 3; ++i)
  {
    const int j = (i + 1) % 3;
    if (SegmentTouchesTriangle(a[i], a[j], aIds[i], aIds[j], b, bIds, nb, tolerance) ||
      SegmentTouchesTriangle(b[i], b[j], bIds[i], bIds[j], a, aIds, na, tolerance))
    {
      return true;
    }
  }
  return false;
}

bool TrianglesTouch(const double a[3][3], const int aIds[3], const double b[3][3],
  const int bIds[3], double tolerance)
{
  const Vector3 pa[3] = { Load(a[0]), Load(a[1]), Load(a[2]) };
  const Vector3 pb[3] = { Load(b[0]), Load(b[1]), Load(b[2]) };
  return FacetsTouch(pa, aIds, FacetOf(pa), pb, bIds, FacetOf(pb), tolerance);
}
}
