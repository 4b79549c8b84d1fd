// The case logic of multi-material marching squares (M3S) and cubes (M3C).
//
// Plain C++ over corner ranks, no VTK. A rank orders the materials of one square or cube
// by connectivity priority: a smaller rank has the higher priority. Only the order of the
// ranks matters, so every configuration is one of the weak orderings of its corners.
//
// Geometry is in "doubled" coordinates: the unit square or cube spans [0, 2] per axis, so
// every node (mid-edge, face centre, cube centre) has integer coordinates.
#ifndef m3c_CubeCases_h
#define m3c_CubeCases_h

#include <array>
#include <cstdint>
#include <vector>

namespace m3c
{
// ---- Squares --------------------------------------------------------------------------
// Corners 0..3 run counter-clockwise: (0,0) (2,0) (2,2) (0,2). Edge k joins corners k and
// k+1 (mod 4); its mid-edge node is node k. Node 4 is the square centre.
constexpr int SquareCentreNode = 4;

struct SquareSegment
{
  std::uint8_t From, To;    // nodes; travelling From -> To ...
  std::uint8_t Left, Right; // ... the material of rank Left lies on the left
};

struct SquareCase
{
  bool HasCentre = false;
  int NumberOfSegments = 0;
  std::array<SquareSegment, 4> Segments{};
};

/// The M3S pattern of a square: mid-edge nodes on edges whose ends differ, a centre node
/// when three materials have their repeated one along an edge or when there are four.
SquareCase ComputeSquareCase(const std::uint8_t ranks[4]);

/// Doubled coordinates of square node 0..4.
std::array<int, 2> SquareNodePosition(int node);

// ---- Cubes ----------------------------------------------------------------------------
// Corner c has coordinate bit a = (c >> a) & 1 on axis a.
// Edge e = 4 * axis + b1 + 2 * b2 (b1, b2 the corner bits on axes axis+1 and axis+2,
// mod 3) is node e (0..11). Face f = 2 * axis + side is node 12 + f. Node 18 is the centre.
constexpr int NumberOfCubeNodes = 19;
constexpr int FirstFaceNode = 12;
constexpr int CubeCentreNode = 18;

struct CubeTriangle
{
  std::uint8_t Node[3];
  std::uint8_t From, To; // ranks: the right-hand normal points from From into To
};

/// Holders of a centre node whose triangles in the cube carry one pair only.
constexpr std::uint8_t NoJunction = 0xFF;

struct CubeCase
{
  std::vector<CubeTriangle> Triangles;
  std::uint32_t NodeMask = 0; // bit n: node n is a vertex of some triangle
  /// Per face centre and cube centre (index node - FirstFaceNode): how many of its
  /// neighbours in this cube (the nodes it shares a triangle with) hold all of its
  /// materials, or NoJunction. A face centre's materials are those of its face's corners,
  /// the same in both cubes that share the face, and no such neighbour lies in both: its
  /// edge-or-corner class (Documentation/Method.md) follows from the sum of the two cubes' counts.
  std::array<std::uint8_t, NumberOfCubeNodes - FirstFaceNode> Holders{};
};

/// The M3C triangulation of a cube given the ranks of its 8 corners.
CubeCase ComputeCubeCase(const std::uint8_t ranks[8]);

/// The M3S pattern of cube face f, as the cube sees it: nodes are cube nodes, and Left
/// and Right are seen from outside the cube.
struct CubeFaceSegment
{
  std::uint8_t From, To, Left, Right;
};
std::vector<CubeFaceSegment> CubeFaceSegments(const std::uint8_t ranks[8], int face);

/// Doubled coordinates of cube node 0..18.
std::array<int, 3> CubeNodePosition(int node);

/// The corners of cube face f in counter-clockwise order seen from the +axis side.
std::array<int, 4> CubeFaceCorners(int face);

/// The cube edge joining two corners that differ in one bit.
int CubeEdgeOfCorners(int c0, int c1);
}

#endif
