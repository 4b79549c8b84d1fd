// Pieces of a distributed surface and their ghost cells (Documentation/Pieces.md): the
// block of the image a requested piece is, which of an extracted block's cells are
// ghosts (meshed from the ghost layers, owned by a neighbouring piece), and dropping them
// once a filter no longer needs them. Private to the module.
#ifndef m3c_PieceGhosts_h
#define m3c_PieceGhosts_h

#include "vtkFiltersMultiMaterialModule.h" // For export macro

class vtkImageData;
class vtkInformation;
class vtkPolyData;

namespace m3c
{
/// The piece, the number of pieces and the ghost levels a pipeline request asks for.
struct PieceRequest
{
  int Piece = 0;
  int Pieces = 1;
  int GhostLevels = 0;
};

PieceRequest RequestedPiece(vtkInformation* outputInformation);

/// For the filters that need the whole surface (a piece's would crack): asked for one
/// piece of several, the first piece asks its input for all of it (piece 0 of 1, no ghost
/// levels); the other pieces' requests stay, and such a filter leaves their output empty.
void RequestWholeSurfaceOnFirstPiece(
  vtkInformation* outputInformation, vtkInformation* inputInformation);

/// The point extent of the piece's block of `whole` grown by `ghostLevels` points on every
/// side inside `whole` (VTK's extent translator in block mode): neighbouring blocks share
/// the points of their seam, so every cube lies in exactly one block of ghost level 0.
/// Returns false when the image cannot be split into that many blocks.
VTKFILTERSMULTIMATERIAL_EXPORT bool BlockOfPiece(
  const PieceRequest& request, int ghostLevels, const int whole[6], int extent[6]);

/// Marks, in the cell array vtkDataSetAttributes::GhostArrayName(), the cells of
/// `surface` (meshed from `image` over a block grown by ghost levels) whose cube lies
/// outside `block` as duplicate cells. A cell lies strictly inside its cube, so its
/// centroid tells the cube's block; cells of the closing layer beyond the whole extent
/// belong to the block on that border. Points are not marked: seam points belong to the
/// cells of both blocks.
void MarkGhostCells(
  vtkPolyData* surface, vtkImageData* image, const int block[6], const int whole[6], int flatAxis);

/// Removes the cells marked as duplicate cells, then the points no cell uses, keeping
/// every point and cell array and the order of what remains; removes the ghost array.
void DropGhostCells(vtkPolyData* surface);
}

#endif
