/**
 * @class   vtkMultiMaterialExtractMaterial
 * @brief   each material's closed, outward-oriented surface out of a multi-material surface
 *
 * vtkMultiMaterialExtractMaterial takes a multi-material surface (the output of
 * vtkMultiMaterialMarchingCubes, vtkMultiMaterialSmooth or vtkMultiMaterialDecimate:
 * triangles, or the segments of a 2D image, with cell data "BoundaryLabels") and gives
 * one vtkPolyData per material, the blocks of a vtkMultiBlockDataSet in increasing label
 * order. A material's block is a view of the shared surface, not a new mesh: the cells
 * that carry its label, those where it is component 1 of BoundaryLabels reversed so that
 * every normal points out of the material (the orientation rule of
 * Documentation/Conventions.md, "Output of every filter"), over the points they use, renumbered
 * compactly in the input's order. Each block is closed wherever the input's material is, and two
 * blocks that share an interface hold the same cells over the same points with opposite
 * orientations.
 *
 * A block is named (vtkCompositeDataSet::NAME()) after the material: its name in the
 * input's label table (field data "LabelNames", Documentation/LabelTables.md) when it has
 * a non-empty one, else "label_<value>". Its arrays:
 * - point data "SharedPointIds" (vtkIdType): the point's id in the input, so that users
 *   match interfaces, and the input's point data (NodeType, ...) of that point;
 * - cell data "SharedCellIds" (vtkIdType): the cell's id in the input, and
 *   "NeighbourLabel" (64-bit): the material on the cell's other side;
 * - field data: the input's (LabelValues, LabelNames, LabelColours, BackgroundLabel, ...)
 *   and "MaterialLabel" (64-bit, one value): the block's label.
 *
 * The background (field data "BackgroundLabel", 0 when the input has none) surrounds
 * everything and gets no block. Errors: an input without a valid "BoundaryLabels", a
 * selected label that no cell carries, the background label selected.
 *
 * The materials are built in parallel with vtkSMPTools; the output is identical for any
 * number of threads. Pieces: a material's part of one piece of a distributed surface is
 * not closed, so, asked for one piece of several, the filter extracts the materials of
 * the whole surface on the first piece and gives the other pieces an empty output: over
 * MPI ranks (one piece per rank) it gathers the ranks' pieces on the first rank, as
 * vtkMultiMaterialDecimate does, otherwise it asks its input for the whole surface there.
 */

#ifndef vtkMultiMaterialExtractMaterial_h
#define vtkMultiMaterialExtractMaterial_h

#include "vtkFiltersMultiMaterialModule.h" // For export macro
#include "vtkMultiBlockDataSetAlgorithm.h"

#include <vector> // For the selected labels

class VTKFILTERSMULTIMATERIAL_EXPORT vtkMultiMaterialExtractMaterial
  : public vtkMultiBlockDataSetAlgorithm
{
public:
  static vtkMultiMaterialExtractMaterial* New();
  vtkTypeMacro(vtkMultiMaterialExtractMaterial, vtkMultiBlockDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The materials to extract, one block each in the order listed (a label listed twice
   * counts once). Empty (default): every material of the input but the background, in
   * increasing label order.
   */
  void SetNumberOfSelectedLabels(int count);
  int GetNumberOfSelectedLabels() const { return static_cast<int>(this->SelectedLabels.size()); }
  void SetSelectedLabel(int index, long long label);
  long long GetSelectedLabel(int index) const;
  void RemoveAllSelectedLabels() { this->SetNumberOfSelectedLabels(0); }
  ///@}

protected:
  vtkMultiMaterialExtractMaterial() = default;
  ~vtkMultiMaterialExtractMaterial() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::vector<long long> SelectedLabels;

private:
  vtkMultiMaterialExtractMaterial(const vtkMultiMaterialExtractMaterial&) = delete;
  void operator=(const vtkMultiMaterialExtractMaterial&) = delete;
};

#endif
