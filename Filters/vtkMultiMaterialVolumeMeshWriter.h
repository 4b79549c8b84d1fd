/**
 * @class   vtkMultiMaterialVolumeMeshWriter
 * @brief   writes a multi-material surface as the input of a tetrahedral mesher
 *
 * The input is a vtkPolyData keeping the output contract of vtkMultiMaterialMarchingCubes
 * (triangles, cell data "BoundaryLabels", every material closed). The writer builds a
 * piecewise-linear complex with m3c::BuildPiecewiseLinearComplex (Filters/Core): every
 * triangle once with a facet marker that names its material pair, a seed point strictly
 * inside every connected region of every material, a hole point in every background
 * region the materials enclose. It writes one of
 * - TetGen .smesh: facets with markers, holes, regions with the material label as
 *   attribute (`tetgen -pA FILE.smesh`);
 * - medit .mesh: triangles whose reference is the marker (MMG, meshio);
 * - Gmsh .msh 2.2: triangles whose physical tag is the marker, named "interface A B".
 * The marker table is in the files (comments, physical names); markers are 1, 2, ... in
 * the order of the pairs sorted by (component 0, component 1).
 *
 * The background label comes from the input's field data "BackgroundLabel" (set by the
 * multi-material filters) and otherwise from BackgroundLabel. A surface that cannot make
 * a valid complex (an open material, a triangle listed twice, ...) is reported with
 * vtkErrorMacro and nothing is written.
 *
 * Documentation/VolumeMeshExport.md describes the formats.
 */

#ifndef vtkMultiMaterialVolumeMeshWriter_h
#define vtkMultiMaterialVolumeMeshWriter_h

#include "vtkFiltersMultiMaterialModule.h" // For export macro
#include "vtkWriter.h"

class vtkPolyData;

class VTKFILTERSMULTIMATERIAL_EXPORT vtkMultiMaterialVolumeMeshWriter : public vtkWriter
{
public:
  static vtkMultiMaterialVolumeMeshWriter* New();
  vtkTypeMacro(vtkMultiMaterialVolumeMeshWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum FileFormats
  {
    TETGEN_SMESH = 0,
    MEDIT_MESH = 1,
    GMSH_MSH = 2
  };

  ///@{
  /**
   * The file to write.
   */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /**
   * The format (default TETGEN_SMESH).
   */
  vtkSetClampMacro(FileFormat, int, TETGEN_SMESH, GMSH_MSH);
  vtkGetMacro(FileFormat, int);
  void SetFileFormatToTetGen() { this->SetFileFormat(TETGEN_SMESH); }
  void SetFileFormatToMedit() { this->SetFileFormat(MEDIT_MESH); }
  void SetFileFormatToGmsh() { this->SetFileFormat(GMSH_MSH); }
  ///@}

  ///@{
  /**
   * The background label, used when the input has no "BackgroundLabel" field data
   * (default 0).
   */
  vtkSetMacro(BackgroundLabel, long long);
  vtkGetMacro(BackgroundLabel, long long);
  ///@}

  ///@{
  /**
   * After a successful Write(): the number of material regions seeded, of enclosed
   * background regions (holes) and of distinct material pairs (facet markers).
   */
  vtkGetMacro(NumberOfRegions, int);
  vtkGetMacro(NumberOfHoles, int);
  vtkGetMacro(NumberOfInterfaces, int);
  ///@}

  vtkPolyData* GetInput();

protected:
  vtkMultiMaterialVolumeMeshWriter();
  ~vtkMultiMaterialVolumeMeshWriter() override;

  void WriteData() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;

  char* FileName = nullptr;
  int FileFormat = TETGEN_SMESH;
  long long BackgroundLabel = 0;
  int NumberOfRegions = 0;
  int NumberOfHoles = 0;
  int NumberOfInterfaces = 0;

private:
  vtkMultiMaterialVolumeMeshWriter(const vtkMultiMaterialVolumeMeshWriter&) = delete;
  void operator=(const vtkMultiMaterialVolumeMeshWriter&) = delete;
};

#endif
