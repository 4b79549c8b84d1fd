// Test-side checkers of the output contract in Documentation/Conventions.md.
//
// Written independently of the filters so that a test does not grade a filter with the
// filter's own logic: the node classification, the closure check and the intersection
// search here are separate implementations.
#ifndef mmtest_MeshChecks_h
#define mmtest_MeshChecks_h

#include "MeshMeasures.h"

#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkOutputWindow.h>
#include <vtkSmartPointer.h>
#include <vtkType.h>

#include <cstddef>
#include <set>
#include <string>
#include <utility>
#include <vector>

class vtkPolyData;

namespace mmtest
{
/// True when two closed triangles meet anywhere other than in the vertices/edge they
/// share. Shared vertices are recognised by id (equal ids = same point); a vertex of one
/// triangle that merely coincides with a vertex of the other counts as a contact.
/// Touching counts (a vertex on the other's interior, an edge along the other's edge),
/// so do crossings and coplanar overlaps; two triangles with all three ids in common
/// coincide and count too. A degenerate triangle (repeated id or zero area) gives false:
/// degeneracy is a separate defect.
/// Exact (integer predicates only) for |coordinate| < 2^30, so in particular < 2^16;
/// throws std::out_of_range for larger coordinates.
bool TrianglesIntersectImproperly(const long long a[3][3], const long long aIds[3],
  const long long b[3][3], const long long bIds[3]);

/// The same question for arbitrary coordinates, with the same shared-id rules and a
/// relative tolerance: an orientation determinant below 1e-10 of the product of its
/// vectors' lengths counts as zero (a point within an angle of ~1e-10 of a plane or line
/// lies on it). So contacts survive rounding (after smoothing or an anisotropic spacing)
/// and near-coplanar fold-backs count as overlaps; a triangle of zero area up to the
/// tolerance gives false.
bool TrianglesIntersectImproperly(
  const double a[3][3], const long long aIds[3], const double b[3][3], const long long bIds[3]);

/// Pairs of triangles of `mesh` (its Polys; cell ids, smaller first) that intersect
/// improperly; stops after maxReported pairs. When every coordinate * 2 is an integer
/// (half-voxel grid, identity spacing) the exact test is used, else the double one.
/// Uses a uniform grid over the triangles' bounding boxes, so it scales linearly.
std::vector<std::pair<vtkIdType, vtkIdType>> FindIntersectingTriangles(
  vtkPolyData* mesh, std::size_t maxReported = 10);

struct InvariantOptions
{
  bool checkIntersections = true; // 3D only
  bool expectClosed = true;
  double planeNormal[3] = { 0, 0, 1 }; // 2D orientation and enclosed areas
};

struct InvariantReport
{
  bool ok() const { return problems.empty(); }
  // Human-readable, at most ~20, each naming the first offending cell/point/label.
  std::vector<std::string> problems;
  std::vector<m3c::MaterialMeasure> materials; // from MeasureMaterials
};

/// Checks the invariants every filter output keeps (Documentation/Conventions.md): triangles
/// only or segments only; BoundaryLabels (2 components, comp0 != comp1, comp0 < comp1
/// unless comp1 is the background, comp0 never the background); NodeType (unsigned char)
/// equal to an independent classification after Documentation/Method.md; when expectClosed, every
/// non-background material closed, consistently oriented and of positive volume; no
/// duplicate or degenerate cells, no coincident or unused points; and when
/// checkIntersections (3D), no improperly intersecting triangles.
/// A mesh without points and cells is valid (the empty output of a failed filter).
InvariantReport CheckInvariants(
  vtkPolyData* mesh, long long background, const InvariantOptions& options = {});

/// The report as text for a gtest failure message.
std::string Describe(const InvariantReport& report);

/// The labels that appear in a mesh's BoundaryLabels.
std::set<long long> MaterialsOf(vtkPolyData* mesh);

/// A triangle mesh as the core functions take it: 3 coordinates per point, 3 point ids
/// and the 2 BoundaryLabels per triangle.
struct CoreArrays
{
  std::vector<double> Points;
  std::vector<long long> Triangles, Labels;
};
CoreArrays CoreArraysOf(vtkPolyData* mesh);

/// An output window that prints nothing and counts errors: tests and fuzzers install it
/// so that expected errors stay quiet while unexpected ones are still counted.
class SilentOutputWindow : public vtkOutputWindow
{
public:
  static SilentOutputWindow* New();
  vtkTypeMacro(SilentOutputWindow, vtkOutputWindow);
  void DisplayText(const char*) override {}
  void DisplayErrorText(const char*) override { ++this->Errors; }
  void DisplayWarningText(const char*) override {}
  void DisplayGenericWarningText(const char*) override {}
  void DisplayDebugText(const char*) override {}
  int Errors = 0;

protected:
  SilentOutputWindow() = default;
};

/// While it lives, VTK's errors go to a SilentOutputWindow that counts them, and
/// vtkLogger's stderr sink is off: VTK 9.1 sends unobserved errors (the executive's) to
/// both. For tests that expect errors.
class SilencedErrors
{
public:
  SilencedErrors();
  ~SilencedErrors();
  SilencedErrors(const SilencedErrors&) = delete;
  SilencedErrors& operator=(const SilencedErrors&) = delete;

  int Errors() const { return this->Window->Errors; }

private:
  vtkSmartPointer<vtkOutputWindow> Previous;
  vtkLogger::Verbosity PreviousVerbosity;
  vtkNew<SilentOutputWindow> Window;
};
}

#endif
