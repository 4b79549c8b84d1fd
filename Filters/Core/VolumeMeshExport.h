// From a multi-material surface to the input of a tetrahedral mesher.
//
// Plain C++, no VTK. The surface is the output of vtkMultiMaterialMarchingCubes (or of a
// filter that keeps its contract, Documentation/Conventions.md): triangles over shared points,
// each separating the two materials of its BoundaryLabels pair and oriented from
// component 0 into component 1. BuildPiecewiseLinearComplex() turns it into a
// piecewise-linear complex (PLC): every triangle once, tagged with a facet marker that
// names its material pair, one seed point strictly inside every connected region of every
// non-background material, and one hole point inside every region of the background that
// the materials enclose. The writers put the PLC into the files TetGen, medit/MMG and
// Gmsh read. Documentation/VolumeMeshExport.md is the user guide.
#ifndef m3c_VolumeMeshExport_h
#define m3c_VolumeMeshExport_h

#include <cstddef>
#include <ostream>
#include <vector>

namespace m3c
{
/// A material pair and the facet marker of its triangles. Markers are 1, 2, 3, ... in
/// the order of the pairs sorted by (label0, label1); 0 is left for "no marker", which is
/// what TetGen gives the faces it adds.
struct InterfaceMarker
{
  long long label0; // BoundaryLabels component 0
  long long label1; // component 1 (the background, when the pair touches it)
  int marker;
};

/// A point strictly inside one connected region of one label.
struct RegionSeed
{
  long long label;  // the material of the region (the background for a hole)
  double point[3];  // on the inward ray from a boundary triangle, halfway to the next hit
  double clearance; // distance along that ray to the nearest surface (> 0)
};

struct PiecewiseLinearComplex
{
  long long background = 0;
  std::vector<double> points;              // 3 per point: the surface points used by a facet
  std::vector<long long> triangles;        // 3 ids into points per facet, as oriented on input
  std::vector<int> facetMarkers;           // per facet: the marker of its material pair
  std::vector<InterfaceMarker> interfaces; // every pair present, by marker
  std::vector<RegionSeed> regions;         // per material region, sorted by label
  std::vector<RegionSeed> holes;           // per enclosed background region (cavity)

  /// The pair of a marker; nullptr for a marker that is not in the table.
  const InterfaceMarker* InterfaceOf(int marker) const;
};

/// points: numPoints * 3 doubles; triangles: numTriangles * 3 point ids; boundaryLabels:
/// numTriangles * 2 labels. Points no triangle uses are left out (TetGen would make them
/// mesh vertices); the others keep their order.
///
/// Regions: the triangles bounding a label are split into closed shells by edge
/// adjacency, pairing the triangles around an edge shared by several pieces of the label
/// by angle, so that shells of regions that touch along an edge or at a point stay apart.
/// A shell whose enclosed volume is positive (measured outward of the label) is the
/// outer shell of exactly one region. From its triangles, largest first, a ray is cast
/// into the region along the inward normal; the nearest other triangle it hits is found
/// with a uniform grid, and the seed is the midpoint. A seed is kept only when the
/// winding numbers confirm it: 1 for the label's whole surface (0 for the background's,
/// which winds -1 around the materials; counted by signed ray crossings through the grid)
/// and 1 for the shell (solid angles).
///
/// Throws std::invalid_argument when the surface cannot make a PLC: a point id out of
/// range, a degenerate id triple, a pair with the same label twice, a triangle listed
/// twice, a label TetGen cannot store exactly as a region attribute (|label| > 2^53), no
/// non-background material, or a material whose surface is not closed (the message names
/// it). Throws std::runtime_error when no confirmed seed exists for a region (a surface
/// that intersects itself).
PiecewiseLinearComplex BuildPiecewiseLinearComplex(const double* points, std::size_t numPoints,
  const long long* triangles, std::size_t numTriangles, const long long* boundaryLabels,
  long long background);

/// TetGen .smesh: nodes, facets with markers, holes, and regions whose attribute is the
/// material label (run `tetgen -pA FILE.smesh`; -q, -a as wanted). The marker table is
/// in the leading comments. Nodes are numbered from 1.
void WriteTetGenSmesh(const PiecewiseLinearComplex& complex, std::ostream& out);

/// medit .mesh (MeshVersionFormatted 2, read by MMG, meshio, TetGen -p): vertices and
/// triangles whose reference is the facet marker. The format has no region seeds; the
/// marker table and the seeds are in comments.
void WriteMedit(const PiecewiseLinearComplex& complex, std::ostream& out);

/// Gmsh .msh 2.2 ASCII: triangles whose physical and elementary tags are the facet
/// marker, with a physical name "interface A B" per marker.
void WriteGmsh(const PiecewiseLinearComplex& complex, std::ostream& out);
}

#endif
