// What a piece of a distributed surface needs to be decimated on its own
// (Documentation/Pieces.md, "Decimation: seams locked, then released"): the block of the image it
// was meshed from, as three slabs in world space, and how far its points may lie outside that
// block; the extractor records both in field data, the smoother widens the reach by its motion
// bound. Also the one way the module joins pieces into one surface. Private to the module.
#ifndef m3c_PieceSeams_h
#define m3c_PieceSeams_h

#include "PieceGhosts.h" // For PieceRequest

#include "vtkFiltersMultiMaterialModule.h" // For export macro
#include "vtkSmartPointer.h"

#include <array>
#include <vector>

class vtkImageData;
class vtkMultiProcessController;
class vtkPolyData;

namespace m3c
{
/// A block of an image as the points p with Low[a] <= Axes[a] . p <= High[a] for the three
/// unit normals of the image's index planes (infinite bounds where the block reaches the
/// border of the whole image, which no other piece lies beyond), and the distance by which
/// the piece's points may lie outside it.
struct PieceBlock
{
  std::array<double, 9> Axes = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  std::array<double, 3> Low{}, High{};
  double Reach = 0.0;
};

/// Records the point extent `block` of `image` (inside `whole`; `flatAxis` of a 2D image
/// or -1) as field data "PieceBlock" (3 tuples: axis, low, high) and "PieceReach" (0).
void AddPieceBlock(
  vtkPolyData* surface, vtkImageData* image, const int block[6], const int whole[6], int flatAxis);

/// The block of a piece, or false when `surface` carries none or no reach (a surface not
/// made by the extractor, or smoothed without a motion bound).
VTKFILTERSMULTIMATERIAL_EXPORT bool ReadPieceBlock(vtkPolyData* surface, PieceBlock& block);

/// Widens "PieceReach" of `surface`, where it has one, by `distance`, or removes it when
/// `distance` is infinite (points may then lie anywhere). A new array: the input's stays.
void WidenPieceReach(vtkPolyData* surface, double distance);

/// The pieces appended and their coincident points merged (tolerance 0), cell order kept;
/// point and cell data the pieces have in common, field data of the first piece but its
/// PieceBlock and PieceReach, NodeType classified anew. Seams computed alike by both pieces are
/// bit-identical, so this gives one surface.
VTKFILTERSMULTIMATERIAL_EXPORT vtkSmartPointer<vtkPolyData> JoinPieces(
  const std::vector<vtkPolyData*>& pieces);

/// The global controller when `request` is one piece per MPI rank (as many processes as
/// pieces, this rank's piece: pvbatch, pvserver, a vtkMPIController program), else null.
/// Every rank then decides alike, so the filters that gather call the controller's
/// collectives on all ranks or on none.
vtkMultiProcessController* RanksOf(const PieceRequest& request);

/// Every rank's `piece` (VTK's Gather) joined on the first rank; an empty surface on the
/// others. Every rank must call it.
vtkSmartPointer<vtkPolyData> GatherOnFirstRank(
  vtkMultiProcessController* controller, vtkPolyData* piece);
}

#endif
