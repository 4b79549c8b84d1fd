#include "MeshChecks.h"

#include <vtkObjectFactory.h>

#include <vtkAbstractArray.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <mutex>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <type_traits>

namespace mmtest
{
namespace
{
// ---- Orientation kernels ----------------------------------------------------------------
// The intersection logic below is written once over a kernel that gives the signs of the
// 3D and projected 2D orientation determinants.

template <typename Integer>
int SignOf(Integer value)
{
  return (value > 0) - (value < 0);
}

// Integer coordinates with exact signs. Wide is the type of the products: with
// |coordinate| < 2^19 differences stay below 2^20, cross products below 2^41 and
// determinants below 2^63, so long long suffices (and is several times faster); below
// 2^30, a 128-bit integer holds everything with a wide margin.
template <typename Wide>
struct IntegerKernel
{
  using Coord = long long;

  static int Orient3D(const Coord* p, const Coord* q, const Coord* r, const Coord* s)
  {
    const Wide u[3] = { q[0] - p[0], q[1] - p[1], q[2] - p[2] };
    const Wide v[3] = { r[0] - p[0], r[1] - p[1], r[2] - p[2] };
    const Wide w[3] = { s[0] - p[0], s[1] - p[1], s[2] - p[2] };
    const Wide det = u[0] * (v[1] * w[2] - v[2] * w[1]) + u[1] * (v[2] * w[0] - v[0] * w[2]) +
      u[2] * (v[0] * w[1] - v[1] * w[0]);
    return SignOf(det);
  }

  // A triangle's plane, to classify many points against it: Side(MakePlane(a, b, c), p)
  // == Orient3D(a, b, c, p).
  struct Plane
  {
    Wide Normal[3];
    const Coord* Origin;
  };

  static Plane MakePlane(const Coord* a, const Coord* b, const Coord* c)
  {
    const Wide u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    const Wide v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
    return { { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0] },
      a };
  }

  static int Side(const Plane& plane, const Coord* p)
  {
    const Coord* o = plane.Origin;
    return SignOf(plane.Normal[0] * Wide(p[0] - o[0]) + plane.Normal[1] * Wide(p[1] - o[1]) +
      plane.Normal[2] * Wide(p[2] - o[2]));
  }

  // Orientation in the projection that drops axis `drop`.
  static int Orient2D(const Coord* p, const Coord* q, const Coord* r, int drop)
  {
    const int i = (drop + 1) % 3;
    const int j = (drop + 2) % 3;
    const Wide cross =
      Wide(q[i] - p[i]) * Wide(r[j] - p[j]) - Wide(q[j] - p[j]) * Wide(r[i] - p[i]);
    return SignOf(cross);
  }

  // Axis of the largest normal component (the projection that keeps the triangle widest),
  // or -1 for a zero-area triangle.
  static int MajorAxis(const Coord* a, const Coord* b, const Coord* c)
  {
    Wide n[3];
    std::copy_n(MakePlane(a, b, c).Normal, 3, n);
    for (Wide& component : n)
    {
      component = component < 0 ? -component : component;
    }
    if (n[0] == 0 && n[1] == 0 && n[2] == 0)
    {
      return -1;
    }
    return n[0] >= n[1] ? (n[0] >= n[2] ? 0 : 2) : (n[1] >= n[2] ? 1 : 2);
  }
};

using NarrowKernel = IntegerKernel<long long>;
// __extension__ keeps -Wpedantic quiet about the GCC/Clang 128-bit integer.
__extension__ typedef __int128 Int128;
using WideKernel = IntegerKernel<Int128>;
constexpr long long NarrowCoordinateLimit = 1LL << 19;
constexpr long long ExactCoordinateLimit = 1LL << 30;

// Doubles: a determinant counts as zero when it is below RelativeTolerance times the
// product of the lengths of its vectors (its largest possible value), i.e. when the point
// is within that angle of the plane (3D) or line (2D) seen from the base point. That is
// scale- and rotation-invariant and far above rounding noise (~1e-15 of the same product).
struct ToleranceKernel
{
  using Coord = double;
  static constexpr double RelativeTolerance = 1e-10;

  static double Length(const double v[3])
  {
    return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  }

  static int SignWithin(double value, double magnitude)
  {
    if (std::abs(value) <= RelativeTolerance * magnitude)
    {
      return 0;
    }
    return value > 0 ? 1 : -1;
  }

  static int Orient3D(const Coord* p, const Coord* q, const Coord* r, const Coord* s)
  {
    const double u[3] = { q[0] - p[0], q[1] - p[1], q[2] - p[2] };
    const double v[3] = { r[0] - p[0], r[1] - p[1], r[2] - p[2] };
    const double w[3] = { s[0] - p[0], s[1] - p[1], s[2] - p[2] };
    const double det = u[0] * (v[1] * w[2] - v[2] * w[1]) + u[1] * (v[2] * w[0] - v[0] * w[2]) +
      u[2] * (v[0] * w[1] - v[1] * w[0]);
    return SignWithin(det, Length(u) * Length(v) * Length(w));
  }

  struct Plane
  {
    double Normal[3];
    double Scale; // product of the two edge lengths
    const Coord* Origin;
  };

  static Plane MakePlane(const Coord* a, const Coord* b, const Coord* c)
  {
    const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
    return { { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0] },
      Length(u) * Length(v), a };
  }

  static int Side(const Plane& plane, const Coord* p)
  {
    const double w[3] = { p[0] - plane.Origin[0], p[1] - plane.Origin[1], p[2] - plane.Origin[2] };
    return SignWithin(plane.Normal[0] * w[0] + plane.Normal[1] * w[1] + plane.Normal[2] * w[2],
      plane.Scale * Length(w));
  }

  static int Orient2D(const Coord* p, const Coord* q, const Coord* r, int drop)
  {
    const int i = (drop + 1) % 3;
    const int j = (drop + 2) % 3;
    const double u[2] = { q[i] - p[i], q[j] - p[j] };
    const double v[2] = { r[i] - p[i], r[j] - p[j] };
    return SignWithin(u[0] * v[1] - u[1] * v[0],
      std::sqrt(u[0] * u[0] + u[1] * u[1]) * std::sqrt(v[0] * v[0] + v[1] * v[1]));
  }

  static int MajorAxis(const Coord* a, const Coord* b, const Coord* c)
  {
    const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
    const double n[3] = { std::abs(u[1] * v[2] - u[2] * v[1]), std::abs(u[2] * v[0] - u[0] * v[2]),
      std::abs(u[0] * v[1] - u[1] * v[0]) };
    if (SignWithin(Length(n), Length(u) * Length(v)) == 0)
    {
      return -1;
    }
    return n[0] >= n[1] ? (n[0] >= n[2] ? 0 : 2) : (n[1] >= n[2] ? 1 : 2);
  }
};

// ---- Closed-set intersection predicates over a kernel ------------------------------------

template <typename K>
using CoordOf = typename K::Coord;

// Coplanar tests work in the projection that drops `drop`, which must keep the triangle
// involved non-degenerate. Two closed convex polygons in a plane are disjoint iff a line
// through an edge of one has the other strictly on its outer side (separating axis), so
// only orientation signs are needed.

// All of points[0..count) strictly on the outer side of t's edge e (the side away from
// t's third vertex).
template <typename K>
bool OutsideEdge2D(
  const CoordOf<K>* const t[3], int e, const CoordOf<K>* const* points, int count, int drop)
{
  const CoordOf<K>* from = t[e];
  const CoordOf<K>* to = t[(e + 1) % 3];
  const int inner = K::Orient2D(from, to, t[(e + 2) % 3], drop);
  for (int i = 0; i < count; ++i)
  {
    if (K::Orient2D(from, to, points[i], drop) * inner >= 0)
    {
      return false;
    }
  }
  return true;
}

template <typename K>
bool SeparatedByAnEdge2D(
  const CoordOf<K>* const t[3], const CoordOf<K>* const* points, int count, int drop)
{
  return OutsideEdge2D<K>(t, 0, points, count, drop) ||
    OutsideEdge2D<K>(t, 1, points, count, drop) || OutsideEdge2D<K>(t, 2, points, count, drop);
}

// Closed coplanar triangles a and b.
template <typename K>
bool CoplanarTrianglesMeet(const CoordOf<K>* const a[3], const CoordOf<K>* const b[3], int drop)
{
  return !SeparatedByAnEdge2D<K>(a, b, 3, drop) && !SeparatedByAnEdge2D<K>(b, a, 3, drop);
}

// Closed segment pq and closed triangle t, coplanar. The segment's own line is the one
// further candidate for a separating line.
template <typename K>
bool CoplanarSegmentMeetsTriangle(
  const CoordOf<K>* p, const CoordOf<K>* q, const CoordOf<K>* const t[3], int drop)
{
  const CoordOf<K>* const segment[2] = { p, q };
  if (SeparatedByAnEdge2D<K>(t, segment, 2, drop))
  {
    return false;
  }
  const int s0 = K::Orient2D(p, q, t[0], drop);
  const int s1 = K::Orient2D(p, q, t[1], drop);
  const int s2 = K::Orient2D(p, q, t[2], drop);
  return !((s0 > 0 && s1 > 0 && s2 > 0) || (s0 < 0 && s1 < 0 && s2 < 0));
}

// Closed segment pq against closed triangle t; sp and sq are the sides of p and q
// relative to t's plane, tDrop is t's major axis.
template <typename K>
bool SegmentMeetsTriangle(
  const CoordOf<K>* p, const CoordOf<K>* q, int sp, int sq, const CoordOf<K>* const t[3], int tDrop)
{
  if (sp * sq > 0)
  {
    return false;
  }
  if (sp == 0 && sq == 0)
  {
    return CoplanarSegmentMeetsTriangle<K>(p, q, t, tDrop);
  }
  if constexpr (std::is_same<K, ToleranceKernel>::value)
  {
    // With tolerances the line-edge orientations below degrade for a segment that
    // crosses the plane at a grazing angle (all nearly zero); judge the crossing point
    // itself in the plane instead.
    const double n[3] = { (t[1][1] - t[0][1]) * (t[2][2] - t[0][2]) -
        (t[1][2] - t[0][2]) * (t[2][1] - t[0][1]),
      (t[1][2] - t[0][2]) * (t[2][0] - t[0][0]) - (t[1][0] - t[0][0]) * (t[2][2] - t[0][2]),
      (t[1][0] - t[0][0]) * (t[2][1] - t[0][1]) - (t[1][1] - t[0][1]) * (t[2][0] - t[0][0]) };
    const double dp = n[0] * (p[0] - t[0][0]) + n[1] * (p[1] - t[0][1]) + n[2] * (p[2] - t[0][2]);
    const double dq = n[0] * (q[0] - t[0][0]) + n[1] * (q[1] - t[0][1]) + n[2] * (q[2] - t[0][2]);
    const double f = sp == 0 ? 0.0 : sq == 0 ? 1.0 : dp / (dp - dq);
    const double x[3] = { p[0] + f * (q[0] - p[0]), p[1] + f * (q[1] - p[1]),
      p[2] + f * (q[2] - p[2]) };
    const double* const point[1] = { x };
    return !SeparatedByAnEdge2D<K>(t, point, 1, tDrop);
  }
  // The segment reaches the plane; its line passes through the closed triangle when the
  // line is on the same side of (or on) all three edges.
  const int s0 = K::Orient3D(p, q, t[0], t[1]);
  const int s1 = K::Orient3D(p, q, t[1], t[2]);
  const int s2 = K::Orient3D(p, q, t[2], t[0]);
  const bool anyPositive = s0 > 0 || s1 > 0 || s2 > 0;
  const bool anyNegative = s0 < 0 || s1 < 0 || s2 < 0;
  return !(anyPositive && anyNegative);
}

// Direction w - v lies in the closed cone at v spanned by e1 - v and e2 - v; all four
// points coplanar, `drop` keeps the cone's triangle non-degenerate.
template <typename K>
bool InCone2D(
  const CoordOf<K>* v, const CoordOf<K>* e1, const CoordOf<K>* e2, const CoordOf<K>* w, int drop)
{
  const int coneSign = K::Orient2D(v, e1, e2, drop);
  return K::Orient2D(v, e1, w, drop) * coneSign >= 0 && K::Orient2D(v, w, e2, drop) * coneSign >= 0;
}

// The two triangles of a pair, with the side of each vertex relative to the other
// triangle's plane (computed once: every test below needs them).
template <typename K>
struct TrianglePair
{
  const CoordOf<K>* A[3];
  const CoordOf<K>* B[3];
  int SideOfA[3]; // relative to B's plane
  int SideOfB[3]; // relative to A's plane
  int DropA = -1;
  int DropB = -1;
};

// Every vertex not flagged as shared strictly on one side of the other's plane.
inline bool StrictlyOneSide(const int sides[3], const bool shared[3])
{
  int side = 0;
  for (int i = 0; i < 3; ++i)
  {
    if (shared[i])
    {
      continue;
    }
    if (sides[i] == 0 || (side != 0 && sides[i] != side))
    {
      return false;
    }
    side = sides[i];
  }
  return side != 0;
}

template <typename K>
bool ClosedTrianglesMeet(const TrianglePair<K>& pair)
{
  const int* sa = pair.SideOfA;
  const int* sb = pair.SideOfB;
  if ((sb[0] == 0 && sb[1] == 0 && sb[2] == 0) || (sa[0] == 0 && sa[1] == 0 && sa[2] == 0))
  {
    return CoplanarTrianglesMeet<K>(pair.A, pair.B, pair.DropA);
  }
  // Non-coplanar: the intersection is a segment whose ends lie on the boundary of one of
  // the two, so it is non-empty iff an edge of one meets the other.
  for (int i = 0; i < 3; ++i)
  {
    const int j = (i + 1) % 3;
    if (SegmentMeetsTriangle<K>(pair.A[i], pair.A[j], sa[i], sa[j], pair.B, pair.DropB) ||
      SegmentMeetsTriangle<K>(pair.B[i], pair.B[j], sb[i], sb[j], pair.A, pair.DropA))
    {
      return true;
    }
  }
  return false;
}

// With one shared vertex v (A = v a1 a2, B = v b1 b2), A and B meet elsewhere iff an
// opposite edge meets the other triangle, or an edge from v lies in the other's plane and
// points into its corner at v. (The intersection is convex and contains v; its far end is
// on the boundary of A or B, either on an opposite edge or on an edge from v.)
template <typename K>
bool MeetBeyondSharedVertex(const TrianglePair<K>& pair, int aShared, int bShared)
{
  const int a1 = (aShared + 1) % 3;
  const int a2 = (aShared + 2) % 3;
  const int b1 = (bShared + 1) % 3;
  const int b2 = (bShared + 2) % 3;
  const auto& A = pair.A;
  const auto& B = pair.B;
  if (pair.SideOfB[b1] == 0 && pair.SideOfB[b2] == 0)
  {
    // Coplanar: near v both triangles are their corners at v, and two such corners (convex,
    // with a common apex) overlap iff a side of one lies in the other.
    return InCone2D<K>(B[bShared], B[b1], B[b2], A[a1], pair.DropB) ||
      InCone2D<K>(B[bShared], B[b1], B[b2], A[a2], pair.DropB) ||
      InCone2D<K>(A[aShared], A[a1], A[a2], B[b1], pair.DropA) ||
      InCone2D<K>(A[aShared], A[a1], A[a2], B[b2], pair.DropA);
  }
  if (SegmentMeetsTriangle<K>(A[a1], A[a2], pair.SideOfA[a1], pair.SideOfA[a2], B, pair.DropB) ||
    SegmentMeetsTriangle<K>(B[b1], B[b2], pair.SideOfB[b1], pair.SideOfB[b2], A, pair.DropA))
  {
    return true;
  }
  for (const int w : { a1, a2 })
  {
    if (pair.SideOfA[w] == 0 && InCone2D<K>(B[bShared], B[b1], B[b2], A[w], pair.DropB))
    {
      return true;
    }
  }
  for (const int w : { b1, b2 })
  {
    if (pair.SideOfB[w] == 0 && InCone2D<K>(A[aShared], A[a1], A[a2], B[w], pair.DropA))
    {
      return true;
    }
  }
  return false;
}

template <typename K>
bool IntersectImproperly(const CoordOf<K> aCoords[3][3], const long long aIds[3],
  const CoordOf<K> bCoords[3][3], const long long bIds[3])
{
  for (const long long* ids : { aIds, bIds })
  {
    if (ids[0] == ids[1] || ids[1] == ids[2] || ids[2] == ids[0])
    {
      return false;
    }
  }
  bool aShared[3] = { false, false, false };
  bool bShared[3] = { false, false, false };
  int sharedCount = 0;
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      if (aIds[i] == bIds[j])
      {
        aShared[i] = bShared[j] = true;
        ++sharedCount;
      }
    }
  }
  if (sharedCount == 3)
  {
    return true; // the same triangle twice
  }
  TrianglePair<K> pair;
  for (int i = 0; i < 3; ++i)
  {
    pair.A[i] = aCoords[i];
    pair.B[i] = bCoords[i];
  }
  // The common case: one triangle's own vertices strictly on one side of the other's
  // plane, so the two meet at most in their shared vertices. (A shared vertex lies in both
  // planes by definition.)
  const typename K::Plane planeA = K::MakePlane(pair.A[0], pair.A[1], pair.A[2]);
  for (int i = 0; i < 3; ++i)
  {
    pair.SideOfB[i] = bShared[i] ? 0 : K::Side(planeA, pair.B[i]);
  }
  if (StrictlyOneSide(pair.SideOfB, bShared))
  {
    return false;
  }
  const typename K::Plane planeB = K::MakePlane(pair.B[0], pair.B[1], pair.B[2]);
  for (int i = 0; i < 3; ++i)
  {
    pair.SideOfA[i] = aShared[i] ? 0 : K::Side(planeB, pair.A[i]);
  }
  if (StrictlyOneSide(pair.SideOfA, aShared))
  {
    return false;
  }
  // Degeneracy is checked only now because it is rarely needed: a zero-area triangle has
  // no plane, so the rejection above can only have used the other one's.
  pair.DropA = K::MajorAxis(pair.A[0], pair.A[1], pair.A[2]);
  pair.DropB = K::MajorAxis(pair.B[0], pair.B[1], pair.B[2]);
  if (pair.DropA < 0 || pair.DropB < 0)
  {
    return false;
  }

  if (sharedCount == 0)
  {
    return ClosedTrianglesMeet<K>(pair);
  }
  if (sharedCount == 2)
  {
    // Reaching here, the two are coplanar (else rejected above): they overlap iff the
    // unshared vertices lie on the same side of the shared edge (folded back).
    int aOther = 0;
    int bOther = 0;
    while (aShared[aOther])
    {
      ++aOther;
    }
    while (bShared[bOther])
    {
      ++bOther;
    }
    const CoordOf<K>* u = pair.A[(aOther + 1) % 3];
    const CoordOf<K>* v = pair.A[(aOther + 2) % 3];
    return K::Orient2D(u, v, pair.A[aOther], pair.DropA) *
      K::Orient2D(u, v, pair.B[bOther], pair.DropA) >
      0;
  }
  int aVertex = 0;
  int bVertex = 0;
  while (!aShared[aVertex])
  {
    ++aVertex;
  }
  while (!bShared[bVertex])
  {
    ++bVertex;
  }
  return MeetBeyondSharedVertex<K>(pair, aVertex, bVertex);
}
}

bool TrianglesIntersectImproperly(const long long a[3][3], const long long aIds[3],
  const long long b[3][3], const long long bIds[3])
{
  long long largest = 0;
  for (int i = 0; i < 3; ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      largest = std::max({ largest, std::abs(a[i][k]), std::abs(b[i][k]) });
    }
  }
  if (largest >= ExactCoordinateLimit)
  {
    throw std::out_of_range("TrianglesIntersectImproperly: |coordinate| must be below 2^30");
  }
  return largest < NarrowCoordinateLimit ? IntersectImproperly<NarrowKernel>(a, aIds, b, bIds)
                                         : IntersectImproperly<WideKernel>(a, aIds, b, bIds);
}

bool TrianglesIntersectImproperly(
  const double a[3][3], const long long aIds[3], const double b[3][3], const long long bIds[3])
{
  return IntersectImproperly<ToleranceKernel>(a, aIds, b, bIds);
}

namespace
{
// ---- Mesh access --------------------------------------------------------------------------

struct CellList
{
  int CellSize = 0;               // 3 triangles, 2 segments
  std::vector<long long> Points;  // CellSize ids per cell
  std::vector<vtkIdType> CellIds; // cell id in the vtkPolyData
  std::size_t WrongSizeCount = 0; // cells of the wrong size, skipped
  vtkIdType FirstWrongSize = -1;
};

// Cells of one of the poly data's arrays, read straight from its offsets and connectivity
// (much faster than a cell iterator on million-cell meshes). vtkPolyData numbers verts,
// then lines, then polys, then strips, so the cell id is the array's offset plus the index.
template <typename IdArray>
void ReadCellStorage(
  IdArray* offsetArray, IdArray* connectivityArray, vtkIdType firstCellId, CellList& list)
{
  const vtkIdType cellCount = std::max<vtkIdType>(0, offsetArray->GetNumberOfValues() - 1);
  const auto* offsets = offsetArray->GetPointer(0);
  const auto* connectivity = connectivityArray->GetPointer(0);
  list.Points.reserve(static_cast<std::size_t>(cellCount) * list.CellSize);
  list.CellIds.reserve(static_cast<std::size_t>(cellCount));
  for (vtkIdType cell = 0; cell < cellCount; ++cell)
  {
    if (offsets[cell + 1] - offsets[cell] != list.CellSize)
    {
      if (list.WrongSizeCount++ == 0)
      {
        list.FirstWrongSize = firstCellId + cell;
      }
      continue;
    }
    list.Points.insert(
      list.Points.end(), connectivity + offsets[cell], connectivity + offsets[cell + 1]);
    list.CellIds.push_back(firstCellId + cell);
  }
}

CellList ReadCells(vtkCellArray* cells, vtkIdType firstCellId, int cellSize)
{
  CellList list;
  list.CellSize = cellSize;
  if (!cells)
  {
    return list;
  }
  if (cells->IsStorage64Bit())
  {
    ReadCellStorage(cells->GetOffsetsArray64(), cells->GetConnectivityArray64(), firstCellId, list);
  }
  else
  {
    ReadCellStorage(cells->GetOffsetsArray32(), cells->GetConnectivityArray32(), firstCellId, list);
  }
  return list;
}

std::vector<double> ReadPoints(vtkPolyData* mesh)
{
  const vtkIdType count = mesh->GetNumberOfPoints();
  std::vector<double> coords(3 * static_cast<std::size_t>(count));
  if (count == 0)
  {
    return coords;
  }
  vtkDataArray* data = mesh->GetPoints()->GetData();
  if (data->GetDataType() == VTK_DOUBLE && data->HasStandardMemoryLayout())
  {
    const double* values = static_cast<const double*>(data->GetVoidPointer(0));
    std::copy(values, values + coords.size(), coords.begin());
    return coords;
  }
  for (vtkIdType i = 0; i < count; ++i)
  {
    data->GetTuple(i, &coords[3 * static_cast<std::size_t>(i)]);
  }
  return coords;
}

// ---- Intersection search ------------------------------------------------------------------

// Half-voxel coordinates times two as integers, or empty when some coordinate is not a
// multiple of 0.5 (or too large for the exact predicates).
std::vector<long long> DoubledIntegerCoordinates(const std::vector<double>& coords)
{
  std::vector<long long> doubled(coords.size());
  for (std::size_t i = 0; i < coords.size(); ++i)
  {
    const double twice = 2.0 * coords[i];
    if (!(std::abs(twice) < static_cast<double>(ExactCoordinateLimit)) ||
      twice != std::floor(twice))
    {
      return {};
    }
    doubled[i] = static_cast<long long>(twice);
  }
  return doubled;
}

struct TriangleGrid
{
  double Origin[3] = { 0, 0, 0 };
  double CellSize = 1.0;
  long long Dims[3] = { 1, 1, 1 };
  std::vector<int> CellRange;         // per triangle: lo[3], hi[3] grid indices
  std::vector<std::size_t> Offsets;   // per grid cell into Entries (size cells + 1)
  std::vector<std::uint32_t> Entries; // triangle indices, grouped by grid cell

  long long CellIndexOf(const int c[3]) const { return c[0] + Dims[0] * (c[1] + Dims[1] * c[2]); }
};

int GridIndex(double x, double origin, double cellSize, long long dim)
{
  const long long index = static_cast<long long>(std::floor((x - origin) / cellSize));
  return static_cast<int>(std::min(std::max(index, 0LL), dim - 1));
}

// Grid cells of about twice the mean edge length hold a few dozen triangles each. Cells are
// enlarged when the grid or its entry list would be out of proportion to the mesh (huge
// sparse extents, or a few triangles far larger than the rest).
TriangleGrid BuildGrid(const std::vector<double>& boxes, double meanEdge)
{
  const std::size_t triangleCount = boxes.size() / 6;
  TriangleGrid grid;
  double hi[3];
  for (int k = 0; k < 3; ++k)
  {
    grid.Origin[k] = boxes[k];
    hi[k] = boxes[3 + k];
  }
  for (std::size_t t = 0; t < triangleCount; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      grid.Origin[k] = std::min(grid.Origin[k], boxes[6 * t + k]);
      hi[k] = std::max(hi[k], boxes[6 * t + 3 + k]);
    }
  }
  const double extent =
    std::max({ hi[0] - grid.Origin[0], hi[1] - grid.Origin[1], hi[2] - grid.Origin[2] });
  grid.CellSize = meanEdge > 0 ? 2.0 * meanEdge : (extent > 0 ? extent : 1.0);
  const double cellBudget = 4.0 * static_cast<double>(triangleCount) + 1024.0;
  const double entryBudget = 16.0 * static_cast<double>(triangleCount) + 1024.0;
  grid.CellRange.resize(6 * triangleCount);
  for (;;)
  {
    double cellCount = 1.0;
    for (int k = 0; k < 3; ++k)
    {
      grid.Dims[k] =
        static_cast<long long>(std::floor((hi[k] - grid.Origin[k]) / grid.CellSize)) + 1;
      cellCount *= static_cast<double>(grid.Dims[k]);
    }
    if (cellCount > cellBudget)
    {
      grid.CellSize *= std::cbrt(cellCount / cellBudget) * 1.01;
      continue;
    }
    double entryCount = 0.0;
    for (std::size_t t = 0; t < triangleCount; ++t)
    {
      double span = 1.0;
      for (int k = 0; k < 3; ++k)
      {
        const int lo = GridIndex(boxes[6 * t + k], grid.Origin[k], grid.CellSize, grid.Dims[k]);
        const int up = GridIndex(boxes[6 * t + 3 + k], grid.Origin[k], grid.CellSize, grid.Dims[k]);
        grid.CellRange[6 * t + k] = lo;
        grid.CellRange[6 * t + 3 + k] = up;
        span *= up - lo + 1;
      }
      entryCount += span;
    }
    if (entryCount > entryBudget)
    {
      grid.CellSize *= 1.5;
      continue;
    }
    break;
  }

  const std::size_t cellCount =
    static_cast<std::size_t>(grid.Dims[0] * grid.Dims[1] * grid.Dims[2]);
  grid.Offsets.assign(cellCount + 1, 0);
  auto forEachCell = [&](std::size_t t, auto&& visit)
  {
    const int* range = &grid.CellRange[6 * t];
    int c[3];
    for (c[2] = range[2]; c[2] <= range[5]; ++c[2])
    {
      for (c[1] = range[1]; c[1] <= range[4]; ++c[1])
      {
        for (c[0] = range[0]; c[0] <= range[3]; ++c[0])
        {
          visit(static_cast<std::size_t>(grid.CellIndexOf(c)));
        }
      }
    }
  };
  for (std::size_t t = 0; t < triangleCount; ++t)
  {
    forEachCell(t, [&](std::size_t cell) { ++grid.Offsets[cell + 1]; });
  }
  std::partial_sum(grid.Offsets.begin(), grid.Offsets.end(), grid.Offsets.begin());
  grid.Entries.resize(grid.Offsets.back());
  std::vector<std::size_t> fill(grid.Offsets.begin(), grid.Offsets.end() - 1);
  for (std::size_t t = 0; t < triangleCount; ++t)
  {
    forEachCell(
      t, [&](std::size_t cell) { grid.Entries[fill[cell]++] = static_cast<std::uint32_t>(t); });
  }
  return grid;
}
}

std::vector<std::pair<vtkIdType, vtkIdType>> FindIntersectingTriangles(
  vtkPolyData* mesh, std::size_t maxReported)
{
  std::vector<std::pair<vtkIdType, vtkIdType>> found;
  if (!mesh || maxReported == 0 || mesh->GetNumberOfPoints() == 0)
  {
    return found;
  }
  const vtkIdType firstPolyId =
    mesh->GetVerts()->GetNumberOfCells() + mesh->GetLines()->GetNumberOfCells();
  const CellList triangles = ReadCells(mesh->GetPolys(), firstPolyId, 3);
  const std::size_t triangleCount = triangles.CellIds.size();
  if (triangleCount < 2)
  {
    return found;
  }
  const std::vector<double> coords = ReadPoints(mesh);
  const std::size_t pointCount = coords.size() / 3;
  for (const long long id : triangles.Points)
  {
    if (id < 0 || static_cast<std::size_t>(id) >= pointCount)
    {
      return found; // invalid connectivity; CheckInvariants reports it
    }
  }
  if (!std::all_of(coords.begin(), coords.end(), [](double x) { return std::isfinite(x); }))
  {
    return found; // no grid over NaN; CheckInvariants reports it
  }
  const std::vector<long long> exactCoords = DoubledIntegerCoordinates(coords);
  const bool exact = !exactCoords.empty();
  const bool narrow = std::all_of(exactCoords.begin(), exactCoords.end(),
    [](long long x) { return std::abs(x) < NarrowCoordinateLimit; });

  std::vector<double> boxes(6 * triangleCount);
  double edgeSum = 0.0;
  for (std::size_t t = 0; t < triangleCount; ++t)
  {
    const long long* ids = &triangles.Points[3 * t];
    for (int k = 0; k < 3; ++k)
    {
      boxes[6 * t + k] =
        std::min({ coords[3 * ids[0] + k], coords[3 * ids[1] + k], coords[3 * ids[2] + k] });
      boxes[6 * t + 3 + k] =
        std::max({ coords[3 * ids[0] + k], coords[3 * ids[1] + k], coords[3 * ids[2] + k] });
    }
    for (int e = 0; e < 3; ++e)
    {
      const double* p = &coords[3 * ids[e]];
      const double* q = &coords[3 * ids[(e + 1) % 3]];
      edgeSum += std::sqrt((q[0] - p[0]) * (q[0] - p[0]) + (q[1] - p[1]) * (q[1] - p[1]) +
        (q[2] - p[2]) * (q[2] - p[2]));
    }
  }
  const TriangleGrid grid = BuildGrid(boxes, edgeSum / (3.0 * static_cast<double>(triangleCount)));

  auto intersect = [&](std::size_t s, std::size_t t)
  {
    const long long* sIds = &triangles.Points[3 * s];
    const long long* tIds = &triangles.Points[3 * t];
    if (exact)
    {
      long long a[3][3];
      long long b[3][3];
      for (int i = 0; i < 3; ++i)
      {
        for (int k = 0; k < 3; ++k)
        {
          a[i][k] = exactCoords[3 * sIds[i] + k];
          b[i][k] = exactCoords[3 * tIds[i] + k];
        }
      }
      return narrow ? IntersectImproperly<NarrowKernel>(a, sIds, b, tIds)
                    : IntersectImproperly<WideKernel>(a, sIds, b, tIds);
    }
    double a[3][3];
    double b[3][3];
    for (int i = 0; i < 3; ++i)
    {
      for (int k = 0; k < 3; ++k)
      {
        a[i][k] = coords[3 * sIds[i] + k];
        b[i][k] = coords[3 * tIds[i] + k];
      }
    }
    return TrianglesIntersectImproperly(a, sIds, b, tIds);
  };

  // Grid cells are split among threads; each pair is tested only in the first grid cell
  // common to both boxes, so no pair is tested twice.
  const std::size_t gridCellCount = grid.Offsets.size() - 1;
  const unsigned threadCount = std::max(1u, std::min(8u, std::thread::hardware_concurrency()));
  std::atomic<std::size_t> nextChunk{ 0 };
  std::atomic<std::size_t> foundCount{ 0 };
  std::mutex foundMutex;
  constexpr std::size_t chunkSize = 256;
  auto work = [&]()
  {
    std::vector<std::pair<vtkIdType, vtkIdType>> local;
    for (;;)
    {
      const std::size_t begin = nextChunk.fetch_add(chunkSize);
      if (begin >= gridCellCount || foundCount.load() >= maxReported)
      {
        break;
      }
      const std::size_t end = std::min(gridCellCount, begin + chunkSize);
      for (std::size_t cell = begin; cell < end; ++cell)
      {
        const int c[3] = { static_cast<int>(cell % grid.Dims[0]),
          static_cast<int>((cell / grid.Dims[0]) % grid.Dims[1]),
          static_cast<int>(cell / (grid.Dims[0] * grid.Dims[1])) };
        for (std::size_t i = grid.Offsets[cell]; i < grid.Offsets[cell + 1]; ++i)
        {
          const std::size_t s = grid.Entries[i];
          const double* sBox = &boxes[6 * s];
          const int* sRange = &grid.CellRange[6 * s];
          for (std::size_t j = i + 1; j < grid.Offsets[cell + 1]; ++j)
          {
            const std::size_t t = grid.Entries[j];
            const double* tBox = &boxes[6 * t];
            if (sBox[0] > tBox[3] || tBox[0] > sBox[3] || sBox[1] > tBox[4] || tBox[1] > sBox[4] ||
              sBox[2] > tBox[5] || tBox[2] > sBox[5])
            {
              continue;
            }
            const int* tRange = &grid.CellRange[6 * t];
            if (std::max(sRange[0], tRange[0]) != c[0] || std::max(sRange[1], tRange[1]) != c[1] ||
              std::max(sRange[2], tRange[2]) != c[2])
            {
              continue;
            }
            if (intersect(s, t))
            {
              const vtkIdType first = triangles.CellIds[s];
              const vtkIdType second = triangles.CellIds[t];
              local.emplace_back(std::min(first, second), std::max(first, second));
              foundCount.fetch_add(1);
            }
          }
        }
      }
    }
    std::lock_guard<std::mutex> lock(foundMutex);
    found.insert(found.end(), local.begin(), local.end());
  };
  std::vector<std::thread> threads;
  for (unsigned i = 1; i < threadCount; ++i)
  {
    threads.emplace_back(work);
  }
  work();
  for (std::thread& thread : threads)
  {
    thread.join();
  }
  // Sorted so that a report does not depend on thread timing (when all pairs were found).
  std::sort(found.begin(), found.end());
  if (found.size() > maxReported)
  {
    found.resize(maxReported);
  }
  return found;
}
}

namespace mmtest
{
namespace
{
// ---- Invariant report -------------------------------------------------------------------

constexpr std::size_t MaxProblems = 20;

template <typename... Parts>
std::string Text(const Parts&... parts)
{
  std::ostringstream stream;
  (stream << ... << parts);
  return stream.str();
}

// Keeps the report short: after MaxProblems entries, one line says that more exist.
class ProblemList
{
public:
  explicit ProblemList(std::vector<std::string>& problems)
    : Problems(problems)
  {
  }

  void Add(const std::string& problem)
  {
    if (this->Problems.size() < MaxProblems)
    {
      this->Problems.push_back(problem);
    }
    else if (this->Problems.size() == MaxProblems)
    {
      this->Problems.push_back("... more problems not listed");
    }
  }

private:
  std::vector<std::string>& Problems;
};

std::string JoinLabels(const long long* begin, const long long* end)
{
  std::string joined;
  for (const long long* label = begin; label != end; ++label)
  {
    joined += (label == begin ? "" : ",") + std::to_string(*label);
  }
  return "{" + joined + "}";
}

template <typename T>
void CopyLabels(const T* values, const std::vector<vtkIdType>& cellIds,
  std::vector<long long>& labels, ProblemList& problems)
{
  std::size_t nonIntegral = 0;
  vtkIdType firstNonIntegral = -1;
  for (std::size_t i = 0; i < cellIds.size(); ++i)
  {
    for (int component = 0; component < 2; ++component)
    {
      const T value = values[2 * static_cast<std::size_t>(cellIds[i]) + component];
      // Whole numbers in [-2^63, 2^63), the range a long long holds.
      if (std::is_floating_point<T>::value &&
        (value != std::floor(value) || !(static_cast<double>(value) < 9223372036854775808.0) ||
          static_cast<double>(value) < -9223372036854775808.0))
      {
        if (nonIntegral++ == 0)
        {
          firstNonIntegral = cellIds[i];
        }
        labels[2 * i + component] = 0;
        continue;
      }
      labels[2 * i + component] = static_cast<long long>(value);
    }
  }
  if (nonIntegral > 0)
  {
    problems.Add(Text(
      "BoundaryLabels: ", nonIntegral, " non-integral values; first in cell ", firstNonIntegral));
  }
}

// BoundaryLabels of the listed cells as long long, or false when the array is unusable.
bool ReadBoundaryLabels(vtkPolyData* mesh, const std::vector<vtkIdType>& cellIds,
  std::vector<long long>& labels, ProblemList& problems)
{
  vtkAbstractArray* abstractArray = mesh->GetCellData()->GetAbstractArray("BoundaryLabels");
  if (!abstractArray)
  {
    problems.Add("cell data BoundaryLabels is missing");
    return false;
  }
  vtkDataArray* array = vtkDataArray::SafeDownCast(abstractArray);
  if (!array)
  {
    problems.Add(Text("BoundaryLabels is not numeric (", abstractArray->GetClassName(), ")"));
    return false;
  }
  if (array->GetNumberOfComponents() != 2)
  {
    problems.Add(
      Text("BoundaryLabels has ", array->GetNumberOfComponents(), " components, expected 2"));
    return false;
  }
  if (array->GetNumberOfTuples() != mesh->GetNumberOfCells())
  {
    problems.Add(Text("BoundaryLabels has ", array->GetNumberOfTuples(), " tuples for ",
      mesh->GetNumberOfCells(), " cells"));
    return false;
  }
  labels.assign(2 * cellIds.size(), 0);
  if (array->HasStandardMemoryLayout())
  {
    switch (array->GetDataType())
    {
      vtkTemplateMacro(CopyLabels(
        static_cast<const VTK_TT*>(array->GetVoidPointer(0)), cellIds, labels, problems));
      default:
        problems.Add(Text("BoundaryLabels has unsupported type ", array->GetDataTypeAsString()));
        return false;
    }
  }
  else
  {
    std::vector<double> values(2 * static_cast<std::size_t>(array->GetNumberOfTuples()));
    for (vtkIdType tuple = 0; tuple < array->GetNumberOfTuples(); ++tuple)
    {
      array->GetTuple(tuple, &values[2 * static_cast<std::size_t>(tuple)]);
    }
    CopyLabels(values.data(), cellIds, labels, problems);
  }
  return true;
}

void CheckLabelPairs(const std::vector<long long>& labels, const std::vector<vtkIdType>& cellIds,
  long long background, ProblemList& problems)
{
  struct Tally
  {
    const char* What;
    std::size_t Count = 0;
    std::size_t First = 0;
  };
  Tally same{ "the same material on both sides" };
  Tally backgroundFirst{ "the background as component 0" };
  Tally unordered{ "component 0 > component 1 (and component 1 is not the background)" };
  for (std::size_t i = 0; i < cellIds.size(); ++i)
  {
    const long long comp0 = labels[2 * i];
    const long long comp1 = labels[2 * i + 1];
    Tally* tally = nullptr;
    if (comp0 == comp1)
    {
      tally = &same;
    }
    else if (comp0 == background)
    {
      tally = &backgroundFirst;
    }
    else if (comp0 > comp1 && comp1 != background)
    {
      tally = &unordered;
    }
    if (tally && tally->Count++ == 0)
    {
      tally->First = i;
    }
  }
  for (const Tally* tally : { &same, &backgroundFirst, &unordered })
  {
    if (tally->Count > 0)
    {
      problems.Add(Text(tally->Count, " cells have ", tally->What, "; first: cell ",
        cellIds[tally->First], " with BoundaryLabels (", labels[2 * tally->First], ",",
        labels[2 * tally->First + 1], ")"));
    }
  }
}

// Compressed lists per point: the cells around it, the materials around it.
struct PointIncidence
{
  std::vector<std::size_t> CellOffsets;
  std::vector<std::size_t> Cells;
  std::vector<std::size_t> MaterialOffsets;
  std::vector<long long> Materials; // sorted per point
};

PointIncidence BuildIncidence(
  const CellList& cells, const std::vector<long long>& labels, std::size_t pointCount)
{
  PointIncidence incidence;
  const std::size_t cellCount = cells.CellIds.size();
  incidence.CellOffsets.assign(pointCount + 1, 0);
  for (const long long id : cells.Points)
  {
    ++incidence.CellOffsets[static_cast<std::size_t>(id) + 1];
  }
  std::partial_sum(
    incidence.CellOffsets.begin(), incidence.CellOffsets.end(), incidence.CellOffsets.begin());
  incidence.Cells.resize(cells.Points.size());
  std::vector<std::size_t> fill(incidence.CellOffsets.begin(), incidence.CellOffsets.end() - 1);
  for (std::size_t cell = 0; cell < cellCount; ++cell)
  {
    for (int k = 0; k < cells.CellSize; ++k)
    {
      const std::size_t point = static_cast<std::size_t>(cells.Points[cells.CellSize * cell + k]);
      incidence.Cells[fill[point]++] = cell;
    }
  }
  incidence.MaterialOffsets.assign(pointCount + 1, 0);
  std::vector<long long> around;
  for (std::size_t point = 0; point < pointCount; ++point)
  {
    around.clear();
    for (std::size_t i = incidence.CellOffsets[point]; i < incidence.CellOffsets[point + 1]; ++i)
    {
      around.push_back(labels[2 * incidence.Cells[i]]);
      around.push_back(labels[2 * incidence.Cells[i] + 1]);
    }
    std::sort(around.begin(), around.end());
    around.erase(std::unique(around.begin(), around.end()), around.end());
    incidence.Materials.insert(incidence.Materials.end(), around.begin(), around.end());
    incidence.MaterialOffsets[point + 1] = incidence.Materials.size();
  }
  return incidence;
}

// The node classes of Documentation/Method.md: 2 materials simple (0); 3+ materials with
// exactly two neighbours (over a cell edge) whose material sets contain all of them edge
// (1); otherwise corner (2).
// -1 for a point with fewer than two materials, which has no class.
std::vector<int> ReferenceNodeTypes(const CellList& cells, const PointIncidence& incidence)
{
  const std::size_t pointCount = incidence.CellOffsets.size() - 1;
  std::vector<int> types(pointCount, -1);
  std::vector<long long> neighbours;
  for (std::size_t point = 0; point < pointCount; ++point)
  {
    const long long* materials = &incidence.Materials[0] + incidence.MaterialOffsets[point];
    const std::size_t materialCount =
      incidence.MaterialOffsets[point + 1] - incidence.MaterialOffsets[point];
    if (materialCount < 2)
    {
      continue;
    }
    if (materialCount == 2)
    {
      types[point] = 0;
      continue;
    }
    // In a triangle or a segment every other point is joined to this one by an edge.
    neighbours.clear();
    for (std::size_t i = incidence.CellOffsets[point]; i < incidence.CellOffsets[point + 1]; ++i)
    {
      const long long* ids = &cells.Points[cells.CellSize * incidence.Cells[i]];
      for (int k = 0; k < cells.CellSize; ++k)
      {
        if (ids[k] != static_cast<long long>(point))
        {
          neighbours.push_back(ids[k]);
        }
      }
    }
    std::sort(neighbours.begin(), neighbours.end());
    neighbours.erase(std::unique(neighbours.begin(), neighbours.end()), neighbours.end());
    int fullNeighbours = 0;
    for (const long long neighbour : neighbours)
    {
      const long long* begin = &incidence.Materials[0] + incidence.MaterialOffsets[neighbour];
      const long long* end = &incidence.Materials[0] + incidence.MaterialOffsets[neighbour + 1];
      if (std::includes(begin, end, materials, materials + materialCount))
      {
        ++fullNeighbours;
      }
    }
    types[point] = fullNeighbours == 2 ? 1 : 2;
  }
  return types;
}

// The NodeType array if it has the promised form, else null (with the problem reported).
vtkAbstractArray* NodeTypeArray(vtkPolyData* mesh, ProblemList& problems)
{
  vtkAbstractArray* array = mesh->GetPointData()->GetAbstractArray("NodeType");
  if (!array)
  {
    problems.Add("point data NodeType is missing");
    return nullptr;
  }
  if (array->GetDataType() != VTK_UNSIGNED_CHAR)
  {
    problems.Add(Text("NodeType is ", array->GetDataTypeAsString(), ", expected unsigned char"));
    return nullptr;
  }
  if (array->GetNumberOfComponents() != 1 ||
    array->GetNumberOfTuples() != mesh->GetNumberOfPoints())
  {
    problems.Add(Text("NodeType has ", array->GetNumberOfComponents(), " components and ",
      array->GetNumberOfTuples(), " tuples, expected 1 and ", mesh->GetNumberOfPoints()));
    return nullptr;
  }
  return array;
}

void CheckNodeTypes(vtkAbstractArray* array, const CellList& cells, const PointIncidence& incidence,
  ProblemList& problems)
{
  const std::vector<int> expected = ReferenceNodeTypes(cells, incidence);
  std::size_t wrong = 0;
  std::size_t first = 0;
  for (std::size_t point = 0; point < expected.size(); ++point)
  {
    if (expected[point] < 0)
    {
      continue;
    }
    const int actual = array->GetVariantValue(static_cast<vtkIdType>(point)).ToInt();
    if (actual != expected[point] && wrong++ == 0)
    {
      first = point;
    }
  }
  if (wrong > 0)
  {
    const long long* materials = &incidence.Materials[0] + incidence.MaterialOffsets[first];
    const long long* materialsEnd = &incidence.Materials[0] + incidence.MaterialOffsets[first + 1];
    problems.Add(Text(wrong, " points have a wrong NodeType; first: point ", first, " has ",
      array->GetVariantValue(static_cast<vtkIdType>(first)).ToInt(), ", expected ", expected[first],
      " (materials ", JoinLabels(materials, materialsEnd), ")"));
  }
}

// Every material's cells, oriented outward of it, must match each directed edge (a, b)
// with a (b, a); in 2D every point must have as many outgoing as incoming segments.
// Entries are grouped by undirected edge (2D: by point) and the signed uses summed per
// material within each group.
void CheckClosure(const CellList& cells, const std::vector<long long>& labels, long long background,
  ProblemList& problems)
{
  struct Use
  {
    long long Key0, Key1; // undirected edge (lo, hi); 2D: (point, -1)
    std::size_t Cell;
    int Sign; // +1: lo -> hi (2D: leaves the point) outward of component 0
    bool operator<(const Use& other) const
    {
      return Key0 != other.Key0 ? Key0 < other.Key0 : Key1 < other.Key1;
    }
  };
  const std::size_t cellCount = cells.CellIds.size();
  std::vector<Use> uses;
  uses.reserve(cellCount * static_cast<std::size_t>(cells.CellSize));
  for (std::size_t cell = 0; cell < cellCount; ++cell)
  {
    const long long* ids = &cells.Points[cells.CellSize * cell];
    if (cells.CellSize == 3)
    {
      for (int e = 0; e < 3; ++e)
      {
        const long long from = ids[e];
        const long long to = ids[(e + 1) % 3];
        uses.push_back({ std::min(from, to), std::max(from, to), cell, from < to ? 1 : -1 });
      }
    }
    else
    {
      uses.push_back({ ids[0], -1, cell, 1 });
      uses.push_back({ ids[1], -1, cell, -1 });
    }
  }
  std::sort(uses.begin(), uses.end());

  struct Unmatched
  {
    std::size_t Count = 0;
    long long Key0 = 0, Key1 = 0;
    int Net = 0;
  };
  std::vector<std::pair<long long, Unmatched>> unmatchedByLabel; // few labels: linear search
  std::vector<std::pair<long long, int>> netByLabel;
  auto addNet = [&netByLabel](long long label, int sign)
  {
    for (auto& entry : netByLabel)
    {
      if (entry.first == label)
      {
        entry.second += sign;
        return;
      }
    }
    netByLabel.emplace_back(label, sign);
  };
  for (std::size_t begin = 0; begin < uses.size();)
  {
    std::size_t end = begin + 1;
    while (
      end < uses.size() && uses[end].Key0 == uses[begin].Key0 && uses[end].Key1 == uses[begin].Key1)
    {
      ++end;
    }
    netByLabel.clear();
    for (std::size_t i = begin; i < end; ++i)
    {
      const long long comp0 = labels[2 * uses[i].Cell];
      const long long comp1 = labels[2 * uses[i].Cell + 1];
      if (comp0 != background)
      {
        addNet(comp0, uses[i].Sign);
      }
      if (comp1 != background)
      {
        addNet(comp1, -uses[i].Sign);
      }
    }
    for (const auto& entry : netByLabel)
    {
      if (entry.second == 0)
      {
        continue;
      }
      auto found = std::find_if(unmatchedByLabel.begin(), unmatchedByLabel.end(),
        [&entry](const std::pair<long long, Unmatched>& u) { return u.first == entry.first; });
      if (found == unmatchedByLabel.end())
      {
        unmatchedByLabel.push_back(
          { entry.first, { 0, uses[begin].Key0, uses[begin].Key1, entry.second } });
        found = unmatchedByLabel.end() - 1;
      }
      ++found->second.Count;
    }
    begin = end;
  }
  std::sort(unmatchedByLabel.begin(), unmatchedByLabel.end(),
    [](const std::pair<long long, Unmatched>& x, const std::pair<long long, Unmatched>& y)
    { return x.first < y.first; });
  for (const auto& entry : unmatchedByLabel)
  {
    const Unmatched& u = entry.second;
    if (cells.CellSize == 3)
    {
      const long long from = u.Net > 0 ? u.Key0 : u.Key1;
      const long long to = u.Net > 0 ? u.Key1 : u.Key0;
      problems.Add(Text("material ", entry.first, " is not closed and consistently oriented: ",
        u.Count, " unmatched edges; first: directed edge ", from, "->", to, " (outward of it) ",
        "occurs ", std::abs(u.Net), " more time(s) than ", to, "->", from));
    }
    else
    {
      problems.Add(Text("material ", entry.first, " is not closed and consistently oriented: ",
        u.Count, " unbalanced points; first: point ", u.Key0, " has ", std::abs(u.Net), " more ",
        u.Net > 0 ? "outgoing than incoming" : "incoming than outgoing", " segments"));
    }
  }
}

void CheckDuplicateCells(const CellList& cells, ProblemList& problems)
{
  struct Key
  {
    std::array<long long, 3> Ids;
    std::size_t Cell;
  };
  const std::size_t cellCount = cells.CellIds.size();
  std::vector<Key> keys(cellCount);
  for (std::size_t cell = 0; cell < cellCount; ++cell)
  {
    keys[cell].Ids = { -1, -1, -1 };
    std::copy_n(&cells.Points[cells.CellSize * cell], cells.CellSize, keys[cell].Ids.begin());
    std::sort(keys[cell].Ids.begin(), keys[cell].Ids.begin() + cells.CellSize);
    keys[cell].Cell = cell;
  }
  std::sort(keys.begin(), keys.end(),
    [](const Key& x, const Key& y) { return x.Ids != y.Ids ? x.Ids < y.Ids : x.Cell < y.Cell; });
  std::size_t duplicates = 0;
  std::pair<std::size_t, std::size_t> first;
  for (std::size_t i = 1; i < cellCount; ++i)
  {
    if (keys[i].Ids == keys[i - 1].Ids && duplicates++ == 0)
    {
      first = { keys[i - 1].Cell, keys[i].Cell };
    }
  }
  if (duplicates > 0)
  {
    problems.Add(Text(duplicates, " duplicate cells (same points); first: cells ",
      cells.CellIds[first.first], " and ", cells.CellIds[first.second]));
  }
}

void CheckDegenerateCells(
  const CellList& cells, const std::vector<double>& coords, ProblemList& problems)
{
  std::size_t repeated = 0;
  std::size_t zeroSize = 0;
  std::size_t firstRepeated = 0;
  std::size_t firstZeroSize = 0;
  for (std::size_t cell = 0; cell < cells.CellIds.size(); ++cell)
  {
    const long long* ids = &cells.Points[cells.CellSize * cell];
    const bool repeats = cells.CellSize == 3
      ? (ids[0] == ids[1] || ids[1] == ids[2] || ids[2] == ids[0])
      : ids[0] == ids[1];
    if (repeats)
    {
      if (repeated++ == 0)
      {
        firstRepeated = cell;
      }
      continue;
    }
    const double* p = &coords[3 * ids[0]];
    const double* q = &coords[3 * ids[1]];
    const double u[3] = { q[0] - p[0], q[1] - p[1], q[2] - p[2] };
    bool zero = false;
    if (cells.CellSize == 2)
    {
      zero = u[0] == 0 && u[1] == 0 && u[2] == 0;
    }
    else
    {
      // Zero area up to rounding: the sine of the angle at p below 1e-12.
      const double* r = &coords[3 * ids[2]];
      const double v[3] = { r[0] - p[0], r[1] - p[1], r[2] - p[2] };
      const double n[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
        u[0] * v[1] - u[1] * v[0] };
      const double crossLength = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      const double lengths = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]) *
        std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
      zero = !(crossLength > 1e-12 * lengths);
    }
    if (zero && zeroSize++ == 0)
    {
      firstZeroSize = cell;
    }
  }
  if (repeated > 0)
  {
    problems.Add(Text(repeated, " degenerate cells with a repeated point; first: cell ",
      cells.CellIds[firstRepeated]));
  }
  if (zeroSize > 0)
  {
    problems.Add(Text(zeroSize, " degenerate cells of zero ",
      cells.CellSize == 3 ? "area" : "length", "; first: cell ", cells.CellIds[firstZeroSize]));
  }
}

void CheckPoints(const CellList& cells, const std::vector<double>& coords, ProblemList& problems)
{
  const std::size_t pointCount = coords.size() / 3;
  std::size_t nonFinite = 0;
  std::size_t firstNonFinite = 0;
  for (std::size_t point = 0; point < pointCount; ++point)
  {
    const double* p = &coords[3 * point];
    if (!(std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2])) && nonFinite++ == 0)
    {
      firstNonFinite = point;
    }
  }
  if (nonFinite > 0)
  {
    problems.Add(
      Text(nonFinite, " points with non-finite coordinates; first: point ", firstNonFinite));
  }

  std::vector<std::size_t> order(pointCount);
  std::iota(order.begin(), order.end(), std::size_t(0));
  auto coordinatesOf = [&coords](std::size_t point)
  {
    return std::array<double, 3>{ coords[3 * point], coords[3 * point + 1], coords[3 * point + 2] };
  };
  std::sort(order.begin(), order.end(),
    [&](std::size_t x, std::size_t y)
    {
      const auto cx = coordinatesOf(x);
      const auto cy = coordinatesOf(y);
      return cx != cy ? cx < cy : x < y;
    });
  std::size_t coincident = 0;
  std::pair<std::size_t, std::size_t> first;
  for (std::size_t i = 1; i < pointCount; ++i)
  {
    if (coordinatesOf(order[i]) == coordinatesOf(order[i - 1]) && coincident++ == 0)
    {
      first = { order[i - 1], order[i] };
    }
  }
  if (coincident > 0)
  {
    const auto c = coordinatesOf(first.first);
    problems.Add(Text(coincident, " coincident unmerged points; first: points ", first.first,
      " and ", first.second, " at (", c[0], ", ", c[1], ", ", c[2], ")"));
  }

  std::vector<bool> used(pointCount, false);
  for (const long long id : cells.Points)
  {
    used[static_cast<std::size_t>(id)] = true;
  }
  const auto unusedIt = std::find(used.begin(), used.end(), false);
  if (unusedIt != used.end())
  {
    problems.Add(Text(std::count(used.begin(), used.end(), false), " unused points; first: point ",
      unusedIt - used.begin()));
  }
}
}

InvariantReport CheckInvariants(
  vtkPolyData* mesh, long long background, const InvariantOptions& options)
{
  InvariantReport report;
  ProblemList problems(report.problems);
  if (!mesh)
  {
    problems.Add("the mesh is null");
    return report;
  }
  const vtkIdType vertCount = mesh->GetVerts()->GetNumberOfCells();
  const vtkIdType lineCount = mesh->GetLines()->GetNumberOfCells();
  const vtkIdType polyCount = mesh->GetPolys()->GetNumberOfCells();
  const vtkIdType stripCount = mesh->GetStrips()->GetNumberOfCells();
  if (mesh->GetNumberOfPoints() == 0 && mesh->GetNumberOfCells() == 0)
  {
    return report;
  }
  if (vertCount > 0 || stripCount > 0)
  {
    problems.Add(Text("the mesh has ", vertCount, " vertex cells and ", stripCount,
      " triangle strips; only triangles or only line segments are allowed"));
  }
  if (lineCount > 0 && polyCount > 0)
  {
    problems.Add(Text("the mesh mixes ", polyCount, " polygons and ", lineCount,
      " lines; it must hold triangles only (3D) or segments only (2D)"));
    return report;
  }
  const bool is2D = lineCount > 0;
  const CellList cells = is2D ? ReadCells(mesh->GetLines(), vertCount, 2)
                              : ReadCells(mesh->GetPolys(), vertCount + lineCount, 3);
  if (cells.WrongSizeCount > 0)
  {
    problems.Add(Text(cells.WrongSizeCount,
      is2D ? " lines are not 2-point segments" : " polygons are not triangles", "; first: cell ",
      cells.FirstWrongSize));
    return report;
  }
  if (cells.CellIds.empty())
  {
    problems.Add(Text("the mesh has ", mesh->GetNumberOfPoints(), " points but no cells"));
    return report;
  }
  const std::vector<double> coords = ReadPoints(mesh);
  const std::size_t pointCount = coords.size() / 3;
  for (std::size_t i = 0; i < cells.Points.size(); ++i)
  {
    if (cells.Points[i] < 0 || static_cast<std::size_t>(cells.Points[i]) >= pointCount)
    {
      problems.Add(Text("cell ", cells.CellIds[i / cells.CellSize], " refers to point ",
        cells.Points[i], " of ", pointCount));
      return report;
    }
  }

  std::vector<long long> labels;
  const bool haveLabels = ReadBoundaryLabels(mesh, cells.CellIds, labels, problems);
  vtkAbstractArray* nodeTypes = NodeTypeArray(mesh, problems);
  if (haveLabels)
  {
    CheckLabelPairs(labels, cells.CellIds, background, problems);
    if (nodeTypes)
    {
      CheckNodeTypes(nodeTypes, cells, BuildIncidence(cells, labels, pointCount), problems);
    }
    try
    {
      report.materials = m3c::MeasureMaterials(coords.data(), pointCount, cells.Points.data(),
        cells.CellSize, cells.CellIds.size(), labels.data(), background, options.planeNormal);
    }
    catch (const std::exception& error)
    {
      problems.Add(Text("cannot measure the materials: ", error.what()));
    }
    if (options.expectClosed)
    {
      CheckClosure(cells, labels, background, problems);
      for (const m3c::MaterialMeasure& material : report.materials)
      {
        if (!(material.volume > 0))
        {
          problems.Add(Text("material ", material.label, " encloses a non-positive ",
            is2D ? "area " : "volume ", material.volume, " (inside out or open)"));
        }
      }
    }
  }
  CheckDuplicateCells(cells, problems);
  CheckDegenerateCells(cells, coords, problems);
  CheckPoints(cells, coords, problems);
  if (options.checkIntersections && !is2D)
  {
    const auto pairs = FindIntersectingTriangles(mesh, 10);
    if (!pairs.empty())
    {
      problems.Add(Text(pairs.size(), pairs.size() >= 10 ? " or more" : "",
        " pairs of triangles intersect improperly; first: cells ", pairs[0].first, " and ",
        pairs[0].second));
    }
  }
  return report;
}

std::string Describe(const InvariantReport& report)
{
  std::ostringstream text;
  if (report.ok())
  {
    text << "all invariants hold\n";
  }
  else
  {
    text << report.problems.size() << " problem(s):\n";
    for (const std::string& problem : report.problems)
    {
      text << "  - " << problem << "\n";
    }
  }
  for (const m3c::MaterialMeasure& material : report.materials)
  {
    text << "  material " << material.label << ": " << material.cells << " cells, area "
         << material.area << ", volume " << material.volume << "\n";
  }
  return text.str();
}

std::set<long long> MaterialsOf(vtkPolyData* mesh)
{
  // Read through the array's own type: 64-bit labels do not survive a trip through double.
  std::vector<vtkIdType> cellIds(static_cast<std::size_t>(mesh->GetNumberOfCells()));
  std::iota(cellIds.begin(), cellIds.end(), 0);
  std::vector<long long> labels;
  std::vector<std::string> ignored;
  ProblemList problems(ignored);
  if (!mesh->GetCellData()->GetAbstractArray("BoundaryLabels") ||
    !ReadBoundaryLabels(mesh, cellIds, labels, problems))
  {
    return {};
  }
  return std::set<long long>(labels.begin(), labels.end());
}

CoreArrays CoreArraysOf(vtkPolyData* mesh)
{
  CoreArrays arrays;
  arrays.Points.resize(3 * static_cast<std::size_t>(mesh->GetNumberOfPoints()));
  for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p)
  {
    mesh->GetPoint(p, &arrays.Points[3 * p]);
  }
  vtkDataArray* labels = mesh->GetCellData()->GetArray("BoundaryLabels");
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    vtkIdType count;
    const vtkIdType* ids;
    mesh->GetPolys()->GetCellAtId(c, count, ids);
    arrays.Triangles.insert(arrays.Triangles.end(), ids, ids + count);
    arrays.Labels.push_back(static_cast<long long>(labels->GetComponent(c, 0)));
    arrays.Labels.push_back(static_cast<long long>(labels->GetComponent(c, 1)));
  }
  return arrays;
}

vtkStandardNewMacro(SilentOutputWindow);

SilencedErrors::SilencedErrors()
  : Previous(vtkOutputWindow::GetInstance())
  , PreviousVerbosity(vtkLogger::GetCurrentVerbosityCutoff())
{
  vtkOutputWindow::SetInstance(this->Window);
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
}

SilencedErrors::~SilencedErrors()
{
  vtkLogger::SetStderrVerbosity(this->PreviousVerbosity);
  vtkOutputWindow::SetInstance(this->Previous);
}
}
