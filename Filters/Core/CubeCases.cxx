#include "CubeCases.h"

#include <cmath>
#include <limits>
#include <utility>

namespace m3c
{
namespace
{
constexpr std::array<std::array<int, 2>, 4> SquareCorners = { { { 0, 0 }, { 2, 0 }, { 2, 2 },
  { 0, 2 } } };

int CountDistinct(const std::uint8_t r[4])
{
  int count = 0;
  for (int i = 0; i < 4; ++i)
  {
    bool seen = false;
    for (int j = 0; j < i; ++j)
    {
      seen = seen || r[j] == r[i];
    }
    count += seen ? 0 : 1;
  }
  return count;
}

// A segment through the mid-edge node of edge k separates corners k and k+1; which of
// them lies on its left follows from the sign of a 2D cross product.
SquareSegment OrientedSegment(int from, int to, const std::uint8_t r[4])
{
  const int edge = from < SquareCentreNode ? from : to;
  const auto a = SquareNodePosition(from);
  const auto b = SquareNodePosition(to);
  const auto& corner = SquareCorners[edge];
  const int dx = b[0] - a[0], dy = b[1] - a[1];
  const int wx = 2 * corner[0] - (a[0] + b[0]), wy = 2 * corner[1] - (a[1] + b[1]);
  const bool cornerOnLeft = dx * wy - dy * wx > 0;
  const std::uint8_t here = r[edge], next = r[(edge + 1) % 4];
  return SquareSegment{ static_cast<std::uint8_t>(from), static_cast<std::uint8_t>(to),
    cornerOnLeft ? here : next, cornerOnLeft ? next : here };
}
}

std::array<int, 2> SquareNodePosition(int node)
{
  if (node == SquareCentreNode)
  {
    return { 1, 1 };
  }
  const auto& a = SquareCorners[node];
  const auto& b = SquareCorners[(node + 1) % 4];
  return { (a[0] + b[0]) / 2, (a[1] + b[1]) / 2 };
}

SquareCase ComputeSquareCase(const std::uint8_t r[4])
{
  SquareCase result;
  int cutEdges[4];
  int numberOfCuts = 0;
  for (int k = 0; k < 4; ++k)
  {
    if (r[k] != r[(k + 1) % 4])
    {
      cutEdges[numberOfCuts++] = k;
    }
  }
  if (numberOfCuts == 0)
  {
    return result;
  }
  auto add = [&](int from, int to)
  { result.Segments[result.NumberOfSegments++] = OrientedSegment(from, to, r); };

  const int distinct = CountDistinct(r);
  const bool diagonal02 = r[0] == r[2];
  const bool diagonal13 = r[1] == r[3];
  if (distinct == 4 || (distinct == 3 && !diagonal02 && !diagonal13))
  {
    // Rule 3: a face centre joined to every mid-edge node.
    result.HasCentre = true;
    for (int i = 0; i < numberOfCuts; ++i)
    {
      add(SquareCentreNode, cutEdges[i]);
    }
  }
  else if (numberOfCuts == 2)
  {
    add(cutEdges[0], cutEdges[1]);
  }
  else
  {
    // A material repeated on a diagonal stays connected across the square; when both
    // diagonals qualify, the higher priority (smaller rank) wins. The two other corners
    // are cut off, corner c by the segment joining the nodes of edges c-1 and c.
    const bool keep02 = diagonal02 && (!diagonal13 || r[0] < r[1]);
    const int firstCut = keep02 ? 1 : 0;
    add((firstCut + 3) % 4, firstCut);
    add((firstCut + 1) % 4, firstCut + 2);
  }
  return result;
}

std::array<int, 3> CubeNodePosition(int node)
{
  std::array<int, 3> p{ 1, 1, 1 };
  if (node < FirstFaceNode)
  {
    const int axis = node / 4, bits = node % 4;
    p[(axis + 1) % 3] = 2 * (bits & 1);
    p[(axis + 2) % 3] = 2 * (bits >> 1);
  }
  else if (node < CubeCentreNode)
  {
    const int face = node - FirstFaceNode;
    p[face / 2] = 2 * (face % 2);
  }
  return p;
}

std::array<int, 4> CubeFaceCorners(int face)
{
  const int axis = face / 2, side = face % 2;
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  const int base = side << axis;
  return { base, base | (1 << u), base | (1 << u) | (1 << v), base | (1 << v) };
}

int CubeEdgeOfCorners(int c0, int c1)
{
  const int difference = c0 ^ c1;
  const int axis = difference == 1 ? 0 : (difference == 2 ? 1 : 2);
  const int b1 = (c0 >> ((axis + 1) % 3)) & 1;
  const int b2 = (c0 >> ((axis + 2) % 3)) & 1;
  return 4 * axis + b1 + 2 * b2;
}

std::vector<CubeFaceSegment> CubeFaceSegments(const std::uint8_t ranks[8], int face)
{
  const auto corners = CubeFaceCorners(face);
  std::uint8_t faceRanks[4];
  for (int k = 0; k < 4; ++k)
  {
    faceRanks[k] = ranks[corners[k]];
  }
  const SquareCase square = ComputeSquareCase(faceRanks);
  auto cubeNode = [&](int squareNode)
  {
    return static_cast<std::uint8_t>(squareNode == SquareCentreNode
        ? FirstFaceNode + face
        : CubeEdgeOfCorners(corners[squareNode], corners[(squareNode + 1) % 4]));
  };
  // The square's corners run counter-clockwise seen from +axis, which is outside only for
  // the side-1 face; from outside a side-0 face left and right swap.
  const bool seenFromOutside = face % 2 == 1;
  std::vector<CubeFaceSegment> segments;
  for (int s = 0; s < square.NumberOfSegments; ++s)
  {
    const SquareSegment& seg = square.Segments[s];
    segments.push_back({ cubeNode(seg.From), cubeNode(seg.To),
      seenFromOutside ? seg.Left : seg.Right, seenFromOutside ? seg.Right : seg.Left });
  }
  return segments;
}

namespace
{
// Faces (bit f) that a node lies on.
std::uint8_t NodeFaces(int node)
{
  const auto p = CubeNodePosition(node);
  std::uint8_t faces = 0;
  for (int axis = 0; axis < 3; ++axis)
  {
    if (p[axis] != 1)
    {
      faces |= 1 << (2 * axis + p[axis] / 2);
    }
  }
  return faces;
}

double TriangleArea(int a, int b, int c)
{
  const auto pa = CubeNodePosition(a), pb = CubeNodePosition(b), pc = CubeNodePosition(c);
  const double u[3] = { double(pb[0] - pa[0]), double(pb[1] - pa[1]), double(pb[2] - pa[2]) };
  const double v[3] = { double(pc[0] - pa[0]), double(pc[1] - pa[1]), double(pc[2] - pa[2]) };
  const double n[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
    u[0] * v[1] - u[1] * v[0] };
  return 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
}

// Minimum-area triangulation of a closed loop of nodes (the last joins the first). A
// diagonal may not join two nodes of one face, and no triangle may be degenerate or lie
// in a face: either would put surface on a face where the neighbour cube sees none. A
// diagonal through the cube centre is avoided where possible: two twisted loops of one
// cube would otherwise both put one there and cross. Returns whether one was needed.
bool TriangulateLoop(const std::vector<std::uint8_t>& loop, std::uint8_t from, std::uint8_t to,
  std::vector<CubeTriangle>& triangles)
{
  const int m = static_cast<int>(loop.size());
  constexpr double unreachable = std::numeric_limits<double>::infinity();
  std::vector<double> cost(m * m, unreachable);
  std::vector<int> apex(m * m, -1);
  auto isLoopEdge = [m](int i, int j) { return j == i + 1 || (i == 0 && j == m - 1); };
  auto throughCentre = [&](int i, int j)
  {
    const auto a = CubeNodePosition(loop[i]), b = CubeNodePosition(loop[j]);
    return a[0] + b[0] == 2 && a[1] + b[1] == 2 && a[2] + b[2] == 2;
  };
  auto edgeAllowed = [&](int i, int j)
  { return isLoopEdge(i, j) || (NodeFaces(loop[i]) & NodeFaces(loop[j])) == 0; };
  // More than any triangulation's area: a diagonal through the centre only when no other
  // triangulation exists (a flat square loop through the centre has no other).
  constexpr double centrePenalty = 1000.0;
  for (int i = 0; i + 1 < m; ++i)
  {
    cost[i * m + i + 1] = 0.0;
  }
  for (int span = 2; span < m; ++span)
  {
    for (int i = 0; i + span < m; ++i)
    {
      const int j = i + span;
      if (!edgeAllowed(i, j))
      {
        continue;
      }
      const double penalty = !isLoopEdge(i, j) && throughCentre(i, j) ? centrePenalty : 0.0;
      for (int k = i + 1; k < j; ++k)
      {
        const double sub = cost[i * m + k] + cost[k * m + j];
        if (sub == unreachable ||
          (NodeFaces(loop[i]) & NodeFaces(loop[k]) & NodeFaces(loop[j])) != 0)
        {
          continue;
        }
        const double area = TriangleArea(loop[i], loop[k], loop[j]);
        if (area > 0.0 && sub + area + penalty < cost[i * m + j])
        {
          cost[i * m + j] = sub + area + penalty;
          apex[i * m + j] = k;
        }
      }
    }
  }
  // Unwind the choice of apexes from the outermost span.
  bool usesCentre = false;
  std::vector<std::pair<int, int>> pending{ { 0, m - 1 } };
  while (!pending.empty())
  {
    const auto [i, j] = pending.back();
    pending.pop_back();
    const int k = apex[i * m + j];
    if (k < 0)
    {
      continue;
    }
    triangles.push_back({ { loop[i], loop[k], loop[j] }, from, to });
    usesCentre = usesCentre || (!isLoopEdge(i, j) && throughCentre(i, j));
    pending.push_back({ i, k });
    pending.push_back({ k, j });
  }
  return usesCentre;
}
}

namespace
{
// Fills cube.Holders from the triangles: each centre node's materials (rank bits) and
// neighbours (node bits), then the neighbours whose materials include all of its own.
// Mid-edge neighbours carry two materials only, too few to hold a junction's.
void CountHolders(CubeCase& cube)
{
  constexpr int centres = NumberOfCubeNodes - FirstFaceNode;
  std::array<std::uint32_t, NumberOfCubeNodes> materials{}, neighbours{};
  for (const CubeTriangle& t : cube.Triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      const int node = t.Node[k];
      materials[node] |= (1u << t.From) | (1u << t.To);
      neighbours[node] |= (1u << t.Node[(k + 1) % 3]) | (1u << t.Node[(k + 2) % 3]);
    }
  }
  for (int c = 0; c < centres; ++c)
  {
    const int node = FirstFaceNode + c;
    const std::uint32_t own = materials[node];
    if (__builtin_popcount(own) < 3)
    {
      cube.Holders[c] = NoJunction;
      continue;
    }
    int holders = 0;
    for (int other = FirstFaceNode; other < NumberOfCubeNodes; ++other)
    {
      holders += ((neighbours[node] >> other) & 1) && (materials[other] & own) == own ? 1 : 0;
    }
    cube.Holders[c] = static_cast<std::uint8_t>(holders);
  }
}
}

CubeCase ComputeCubeCase(const std::uint8_t ranks[8])
{
  std::vector<CubeFaceSegment> segments;
  int faceCentres = 0;
  for (int face = 0; face < 6; ++face)
  {
    const auto faceSegments = CubeFaceSegments(ranks, face);
    const bool hasCentre =
      !faceSegments.empty() && faceSegments.front().From == FirstFaceNode + face;
    faceCentres += hasCentre ? 1 : 0;
    for (CubeFaceSegment s : faceSegments)
    {
      // Direct every segment with the larger rank on its left: along a loop, whose
      // segments all separate the same two materials, they then chain head to tail.
      if (s.Left < s.Right)
      {
        std::swap(s.From, s.To);
        std::swap(s.Left, s.Right);
      }
      segments.push_back(s);
    }
  }

  // Every mid-edge node has one outgoing segment in the cube; face centres have several.
  std::array<int, NumberOfCubeNodes> outgoing;
  outgoing.fill(-1);
  for (int s = 0; s < static_cast<int>(segments.size()); ++s)
  {
    if (segments[s].From < FirstFaceNode)
    {
      outgoing[segments[s].From] = s;
    }
  }
  std::vector<bool> used(segments.size(), false);
  auto follow = [&](int s, std::vector<std::uint8_t>& chain)
  {
    // Walks from segment s until a face centre or the start of the chain is reached.
    chain.push_back(segments[s].From);
    while (true)
    {
      used[s] = true;
      const std::uint8_t next = segments[s].To;
      if (next >= FirstFaceNode || next == chain.front())
      {
        if (next >= FirstFaceNode)
        {
          chain.push_back(next);
        }
        return;
      }
      chain.push_back(next);
      s = outgoing[next];
      if (s < 0 || used[s])
      {
        return;
      }
    }
  };

  // The boundaries to span: open polylines from face centre to face centre, and closed
  // loops of mid-edge nodes. Each separates one pair of materials.
  struct Boundary
  {
    std::vector<std::uint8_t> Nodes;
    std::uint8_t From, To;
    bool Open;
  };
  std::vector<Boundary> boundaries;
  for (int pass = 0; pass < 2; ++pass)
  {
    for (int s = 0; s < static_cast<int>(segments.size()); ++s)
    {
      const bool open = segments[s].From >= FirstFaceNode;
      if (used[s] || open != (pass == 0))
      {
        continue;
      }
      Boundary b{ {}, segments[s].Right, segments[s].Left, open };
      follow(s, b.Nodes);
      boundaries.push_back(std::move(b));
    }
  }

  // Two face centres: the chord between them closes each polyline into a loop. Otherwise
  // a cube-centre node joins all face centres and each polyline is fanned from it.
  bool fanPolylines = faceCentres != 2;
  int centreUsers = faceCentres > 0 && fanPolylines ? 1 : 0;
  if (faceCentres == 2)
  {
    const auto a = CubeNodePosition(boundaries.front().Nodes.front());
    const auto b = CubeNodePosition(boundaries.front().Nodes.back());
    const bool oppositeFaces = a[0] + b[0] == 2 && a[1] + b[1] == 2 && a[2] + b[2] == 2;
    centreUsers += oppositeFaces ? 1 : 0;
  }
  std::vector<std::vector<CubeTriangle>> spans(boundaries.size());
  std::vector<bool> throughCentre(boundaries.size(), false);
  for (std::size_t i = 0; i < boundaries.size(); ++i)
  {
    const Boundary& b = boundaries[i];
    if (b.Open && fanPolylines)
    {
      continue;
    }
    std::vector<std::uint8_t> loop = b.Nodes;
    if (b.Open && loop.back() == loop.front())
    {
      loop.pop_back(); // a polyline back to its own face centre is closed already
    }
    throughCentre[i] = TriangulateLoop(loop, b.From, b.To, spans[i]);
    centreUsers += throughCentre[i] ? 1 : 0;
  }
  // Two spans through the cube centre would cross there (twisted loops that have no
  // other triangulation): those spans, and all polylines, are fanned from a cube-centre
  // node instead; cones from the centre over disjoint boundaries meet only at the centre.
  if (centreUsers >= 2)
  {
    fanPolylines = true;
  }
  CubeCase result;
  for (std::size_t i = 0; i < boundaries.size(); ++i)
  {
    const Boundary& b = boundaries[i];
    if ((b.Open && fanPolylines) || (centreUsers >= 2 && throughCentre[i]))
    {
      std::vector<std::uint8_t> chain = b.Nodes;
      if (!b.Open)
      {
        chain.push_back(chain.front());
      }
      for (std::size_t k = 0; k + 1 < chain.size(); ++k)
      {
        result.Triangles.push_back(
          { { static_cast<std::uint8_t>(CubeCentreNode), chain[k], chain[k + 1] }, b.From, b.To });
      }
    }
    else
    {
      result.Triangles.insert(result.Triangles.end(), spans[i].begin(), spans[i].end());
    }
  }
  for (const auto& t : result.Triangles)
  {
    for (const auto n : t.Node)
    {
      result.NodeMask |= 1u << n;
    }
  }
  CountHolders(result);
  return result;
}
}
