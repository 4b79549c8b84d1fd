#include "MemoryPlan.h"

#include "PieceGhosts.h"
#include "vtkMultiMaterialSmooth.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkSMPThreadLocal.h>
#include <vtkSMPTools.h>
#include <vtkType.h>

#include <algorithm>

namespace m3c::tool
{
namespace
{
// Measured on AAL and on AAL upsampled 2.5x (Documentation/Pieces.md, "Memory"): the
// surface has up to 2.8 triangles per voxel face between two labels (AAL 2.23, JHU 2.16,
// AICHA 2.78), and each stage's peak grows by this many bytes per triangle.
constexpr double TrianglesPerFace = 3.0;
constexpr double ExtractionBytes = 80.0;  // the extractor's output
constexpr double SmoothingBytes = 360.0;  // with the smoother
constexpr double DecimationBytes = 470.0; // with the decimator
constexpr double ProcessBytes = 64.0 * 1024 * 1024;
// Faces between two voxels of different labels, and faces of non-background voxels on
// the image's border (the closing layer meshes them).
template <typename T>
double CountFaces(const T* labels, const int dims[3], long long background)
{
  const vtkIdType nx = dims[0], ny = dims[1], nz = dims[2];
  vtkSMPThreadLocal<double> faces(0.0);
  vtkSMPTools::For(0, nz,
    [&](vtkIdType firstZ, vtkIdType pastZ)
    {
      double& count = faces.Local();
      for (vtkIdType z = firstZ; z < pastZ; ++z)
      {
        for (vtkIdType y = 0; y < ny; ++y)
        {
          const T* row = labels + (z * ny + y) * nx;
          for (vtkIdType x = 0; x < nx; ++x)
          {
            const T value = row[x];
            const bool border =
              x == 0 || x == nx - 1 || y == 0 || y == ny - 1 || z == 0 || z == nz - 1;
            count += border && static_cast<long long>(value) != background ? 1 : 0;
            count += x + 1 < nx && row[x + 1] != value ? 1 : 0;
            count += y + 1 < ny && row[x + nx] != value ? 1 : 0;
            count += z + 1 < nz && row[x + nx * ny] != value ? 1 : 0;
          }
        }
      }
    });
  double total = 0.0;
  for (const double count : faces)
  {
    total += count;
  }
  return total;
}

double EstimateTriangles(vtkImageData* image, long long background)
{
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  int dims[3];
  image->GetDimensions(dims);
  double faces = 0.0;
  switch (scalars->GetDataType())
  {
    vtkTemplateMacro(
      faces = CountFaces(static_cast<const VTK_TT*>(scalars->GetVoidPointer(0)), dims, background));
  }
  return TrianglesPerFace * faces;
}

// The largest share of the image's points one block of `pieces` takes, with `ghosts`
// levels around it (the extractor's own split).
double LargestBlockShare(vtkImageData* image, int pieces, int ghosts)
{
  int whole[6];
  image->GetExtent(whole);
  const double all = static_cast<double>(image->GetNumberOfPoints());
  double largest = 0.0;
  for (int piece = 0; piece < pieces; ++piece)
  {
    int extent[6];
    if (!m3c::BlockOfPiece({ piece, pieces, ghosts }, ghosts, whole, extent))
    {
      return 2.0; // cannot be split this far
    }
    const double points = double(extent[1] - extent[0] + 1) * double(extent[3] - extent[2] + 1) *
      double(extent[5] - extent[4] + 1);
    largest = std::max(largest, points / all);
  }
  return largest;
}
}

MemoryPlan PlanPieces(vtkImageData* image, const Options& options, double limitBytes)
{
  MemoryPlan plan;
  plan.Triangles = EstimateTriangles(image, options.Background);
  const bool smooth = options.SmoothIterations > 0, decimate = options.Decimate > 0.0;
  const double perTriangle = decimate ? DecimationBytes : smooth ? SmoothingBytes : ExtractionBytes;
  vtkNew<vtkMultiMaterialSmooth> smoother; // the ghost levels it asks each block for
  smoother->SetNumberOfIterations(options.SmoothIterations);
  const int ghosts = smooth ? smoother->GetGhostLevelsNeeded() : 0;
  // What outlives the blocks: the decimated blocks and the release over them (about a
  // tenth more than the target keeps), or the streamed surface and its joined copy.
  const double kept = std::min(1.0, 1.0 - options.Decimate + 0.1);
  const double tail =
    decimate ? DecimationBytes * kept * plan.Triangles : 2.0 * ExtractionBytes * plan.Triangles;
  const double fixed =
    ProcessBytes + image->GetPointData()->GetScalars()->GetActualMemorySize() * 1024.0;
  // One block more at a time up to 64, then doubling.
  for (int pieces = 1; pieces <= MostPlannedPieces; pieces = pieces < 64 ? pieces + 1 : 2 * pieces)
  {
    const double block =
      perTriangle * plan.Triangles * (pieces == 1 ? 1.0 : LargestBlockShare(image, pieces, ghosts));
    plan.PeakBytes = fixed + block + (pieces == 1 ? 0.0 : tail);
    if (plan.PeakBytes <= limitBytes)
    {
      plan.Pieces = pieces;
      return plan;
    }
  }
  return plan;
}
}
