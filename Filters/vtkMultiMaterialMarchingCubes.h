/**
 * @class   vtkMultiMaterialMarchingCubes
 * @brief   one shared, closed surface for all materials of a label image (M3C)
 *
 * vtkMultiMaterialMarchingCubes implements the multiple-material marching cubes of
 * Wu and Sullivan (2003). The input is a vtkImageData whose point scalars are integer
 * material labels; every boundary between two materials is extracted once, in one sweep
 * over the volume, as triangles (3D images) or line segments (images with one dimension
 * of size 1, the M3S variant). Nodes lie at mid-edges, face centres and cube centres of
 * the grid; no threshold interpolation takes place.
 *
 * Output contract (see Documentation/Conventions.md):
 * - shared points; triangles only (3D) or line segments only (2D);
 * - cell data "BoundaryLabels" (2 components, the input label type): the two labels a
 *   cell separates, component 0 < component 1 except that the background label is
 *   always component 1; they are the active cell scalars;
 * - a triangle's right-hand normal points from the component-0 material into the
 *   component-1 material; for a segment a->b of a 2D image with plane normal n (the
 *   positive direction of the image's flat axis), (b - a) x n does;
 * - point data "NodeType" (unsigned char): 0 simple, 1 edge, 2 corner node;
 * - field data "BackgroundLabel" (1 value) and "VoxelSpacing" (3 values), which the
 *   smoothing and decimation filters read; with a LabelTableFileName, or an input that
 *   carries them (a 3D Slicer segmentation read by vtkMultiMaterialImageReader), the
 *   names and colours of the labels in "LabelValues", "LabelNames" and "LabelColours".
 *
 * Ambiguous faces are resolved by connectivity priority: by default the smaller label
 * has the higher priority; SetPriorityLabel() lists labels that go first, in order.
 * With CloseBoundary on (default) the image is treated as surrounded by the background
 * label, so every material's surface is closed. The filter honours the requested update
 * extent: a block of the image gives exactly its part of the whole-image surface, with
 * closing faces only on the borders of the whole extent.
 *
 * The labels are the input's active point scalars unless SetInputArrayToProcess names
 * another point array; an empty name (what ParaView sets when the filter is made before
 * its input has arrays) means the active scalars too.
 *
 * The work is threaded with vtkSMPTools and the output is identical for any number of
 * threads.
 */

#ifndef vtkMultiMaterialMarchingCubes_h
#define vtkMultiMaterialMarchingCubes_h

#include "vtkFiltersMultiMaterialModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

#include <vector> // For the label lists

class VTKFILTERSMULTIMATERIAL_EXPORT vtkMultiMaterialMarchingCubes : public vtkPolyDataAlgorithm
{
public:
  static vtkMultiMaterialMarchingCubes* New();
  vtkTypeMacro(vtkMultiMaterialMarchingCubes, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The label of the material that surrounds everything (default 0). Triangles between
   * the background and another material carry the background in component 1.
   */
  vtkSetMacro(BackgroundLabel, long long);
  vtkGetMacro(BackgroundLabel, long long);
  ///@}

  ///@{
  /**
   * Treat the image as if surrounded by the background label, so that materials touching
   * the border of the whole extent are closed there (default on). Off, surfaces stay open
   * at the image border.
   */
  vtkSetMacro(CloseBoundary, bool);
  vtkGetMacro(CloseBoundary, bool);
  vtkBooleanMacro(CloseBoundary, bool);
  ///@}

  ///@{
  /**
   * Connectivity priority: labels listed here win ambiguous faces, the first listed
   * first; labels not listed follow in increasing label order. Empty by default (pure
   * label order).
   */
  void SetNumberOfPriorityLabels(int count);
  int GetNumberOfPriorityLabels() const { return static_cast<int>(this->PriorityLabels.size()); }
  void SetPriorityLabel(int index, long long label);
  long long GetPriorityLabel(int index) const;
  void RemoveAllPriorityLabels() { this->SetNumberOfPriorityLabels(0); }
  ///@}

  ///@{
  /**
   * Labels to extract. Empty (default) extracts every label; otherwise the labels not
   * listed are treated as background.
   */
  void SetNumberOfSelectedLabels(int count);
  int GetNumberOfSelectedLabels() const { return static_cast<int>(this->SelectedLabels.size()); }
  void SetSelectedLabel(int index, long long label);
  long long GetSelectedLabel(int index) const;
  void RemoveAllSelectedLabels() { this->SetNumberOfSelectedLabels(0); }
  ///@}

  ///@{
  /**
   * Precision of the output points. DEFAULT_PRECISION (default): single precision for
   * axis-aligned images (direction matrix a signed permutation), double precision for
   * rotated ones, where rounding to float could make nearly coplanar triangles cross.
   * SINGLE_PRECISION or DOUBLE_PRECISION force one.
   */
  vtkSetClampMacro(OutputPointsPrecision, int, SINGLE_PRECISION, DEFAULT_PRECISION);
  vtkGetMacro(OutputPointsPrecision, int);
  ///@}

  ///@{
  /**
   * Memory the output may take, in MiB. 0 (default): the physical memory available when
   * the filter runs. A surface estimated (after the first pass) to need more is refused
   * with an error instead of exhausting memory.
   */
  vtkSetClampMacro(MaximumOutputMemory, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MaximumOutputMemory, double);
  ///@}

  ///@{
  /**
   * Mesh labels even when they look like the intensities of an MRI or CT rather than a
   * segmentation (default off). Such an image meshes as hundreds of materials, each
   * voxel nearly its own region: tens of millions of triangles and gigabytes of memory.
   * Off, a 3D image whose surface (counted in the first pass, before the output is
   * allocated) crosses at least 10,000 cubes with more than 10 triangles per cube on
   * average is refused with an error that gives these figures. Segmentations, even of
   * small cells meeting at many junctions, give at most about 6; T1 templates 14 to 20.
   * A piece of a streamed image is judged on its own block.
   */
  vtkSetMacro(AllowFragmentedLabels, bool);
  vtkGetMacro(AllowFragmentedLabels, bool);
  vtkBooleanMacro(AllowFragmentedLabels, bool);
  ///@}

  ///@{
  /**
   * A label table file that names the labels and gives their colours (default none):
   * a mricron names file (.txt, with the palette of the same name and extension .lut
   * beside it) or palette (.lut), an ITK-SNAP label description, or a FreeSurfer or
   * 3D Slicer colour table (Documentation/LabelTables.md). The output's field data then
   * carries LabelValues (64-bit integers), LabelNames (strings) and LabelColours (RGBA,
   * unsigned char), one tuple per entry of the table in increasing label order. A table
   * that cannot be read or is malformed is an error; labels of the image the table does
   * not list are named in a warning. Without a file, the input's own field data arrays of
   * those names (a Slicer segmentation's segments) are the table; a file given wins.
   */
  vtkSetStringMacro(LabelTableFileName);
  vtkGetStringMacro(LabelTableFileName);
  ///@}

  /**
   * Number of distinct materials (background included) seen in the last run.
   */
  vtkGetMacro(NumberOfMaterials, int);

protected:
  vtkMultiMaterialMarchingCubes();
  ~vtkMultiMaterialMarchingCubes() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int FillInputPortInformation(int port, vtkInformation* info) override;

  long long BackgroundLabel = 0;
  bool CloseBoundary = true;
  int OutputPointsPrecision = DEFAULT_PRECISION;
  double MaximumOutputMemory = 0.0;
  bool AllowFragmentedLabels = false;
  char* LabelTableFileName = nullptr;
  std::vector<long long> PriorityLabels;
  std::vector<long long> SelectedLabels;
  int NumberOfMaterials = 0;

private:
  // True when SetInputArrayToProcess chose the label array by a non-empty name.
  bool LabelArrayNamed();

  vtkMultiMaterialMarchingCubes(const vtkMultiMaterialMarchingCubes&) = delete;
  void operator=(const vtkMultiMaterialMarchingCubes&) = delete;
};

#endif
