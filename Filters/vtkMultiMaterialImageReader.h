/**
 * @class   vtkMultiMaterialImageReader
 * @brief   reads a label image with VTK's reader for its format, refusing the malformed
 *          files that make VTK 9.1's readers crash or hang
 *
 * The reader is picked by the file name's extension (any case): vtkNIFTIImageReader for
 * .nii and .nii.gz, vtkMetaImageReader for .mha and .mhd, vtkNrrdReader for .nrrd,
 * vtkXMLImageDataReader for .vti. Before that reader sees the file, its header is
 * checked for what VTK 9.1's readers do not survive (Testing/Fuzz/vtk-defects/README.md):
 * - NIfTI: an unknown datatype (the reader runs off its type table and dies with SIGBUS
 *   or reads garbage), a bitpix that does not match it, 0 or more than 7 dimensions, a
 *   size below 1, a bad vox_offset, a wrong sizeof_hdr, and a file (for .nii.gz: its
 *   decompressed data, one more pass) that does not hold the whole data array the
 *   header announces (the reader allocates it first);
 * - MetaImage: field names of 255 characters or more (a buffer overflow in MetaIO), an
 *   NDims outside 1 to 10, compressed data without CompressedDataSize, data file name
 *   patterns, and uncompressed data shorter than announced (MetaIO only prints that);
 * - NRRD: headers the reader loops on or crashes on (other than 2 or 3 image axes, sizes
 *   below 1, empty or patterned data file names, no NRRD000N magic line). The image then
 *   takes the shape the header declares, where VTK's reader misreads it: all four axes of
 *   a 4D file (it reads three), no vector axis where "kinds" says the first is a domain.
 *
 * A 3D Slicer segmentation (.seg.nrrd, or any .nrrd whose header has "Segment<N>_" keys)
 * brings its segments' names, colours and label values: the output's field data carries
 * them as LabelValues, LabelNames and LabelColours, as vtkMultiMaterialMarchingCubes does
 * for a label table file, and that filter passes them on (Documentation/LabelTables.md).
 * Segments the header describes badly (no label value, a label value twice in a layer, a
 * bad colour, a layer the image lacks) and, when the whole image is read, segments whose
 * label value no voxel holds are named in warnings, each beginning "The segmentation
 * '<FileName>'" (m3c prints these, not the inner readers' warnings). A segmentation of
 * several layers (segments that overlap: a 4D file whose first axis lists the layers) is
 * refused with an error that lists its layers and their segments, unless Layer picks one.
 *
 * Every failure (no FileName, an unknown extension, a missing file, a directory, a
 * refused header, or an error of the inner reader) is one vtkErrorMacro naming the file
 * and what is wrong; the output is then empty and GetErrorCode() is not 0. Warnings of
 * the inner reader are passed on as warnings of this reader.
 *
 * The output is the inner reader's image: point scalars, origin, spacing and, for .vti,
 * the direction matrix (the NIfTI q/s-form is not applied, as by vtkNIFTIImageReader).
 * The requested update extent is passed on, so a pipeline can read pieces.
 */

#ifndef vtkMultiMaterialImageReader_h
#define vtkMultiMaterialImageReader_h

#include "vtkFiltersMultiMaterialModule.h" // For export macro
#include "vtkImageAlgorithm.h"
#include "vtkSmartPointer.h" // For the inner reader

#include <memory> // For the segments
#include <set>    // For the warnings given
#include <string> // For the inner reader's first error

class vtkImageData;
namespace m3c
{
struct SlicerSegmentation;
}

class VTKFILTERSMULTIMATERIAL_EXPORT vtkMultiMaterialImageReader : public vtkImageAlgorithm
{
public:
  static vtkMultiMaterialImageReader* New();
  vtkTypeMacro(vtkMultiMaterialImageReader, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The image file.
   */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /**
   * The layer read from an image with several components per voxel (default -1: all of
   * them): a multi-layer 3D Slicer segmentation, whose layers are read one at a time
   * (one surface cannot hold overlapping materials), or any multi-component image. The
   * output then has one component, and a segmentation's label table is that layer's.
   * Layer 0 of a one-component image is the image. A layer the image does not have is an
   * error; values below -1 are clamped to -1.
   */
  vtkSetClampMacro(Layer, int, -1, VTK_INT_MAX);
  vtkGetMacro(Layer, int);
  ///@}

  /**
   * The format a file name's extension picks: "NIfTI", "MetaImage", "NRRD" or
   * "VTK XML image"; null for an extension this reader does not read.
   */
  static const char* GetFormatName(const char* fileName);

  /**
   * The extensions read, for messages: ".nii, .nii.gz, .mha, .mhd, .nrrd or .vti".
   */
  static const char* GetExtensionList();

protected:
  vtkMultiMaterialImageReader();
  ~vtkMultiMaterialImageReader() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;
  int Layer = -1;

private:
  vtkMultiMaterialImageReader(const vtkMultiMaterialImageReader&) = delete;
  void operator=(const vtkMultiMaterialImageReader&) = delete;

  // What is wrong with FileName before any reader opens it ("" when nothing).
  std::string FileProblem() const;
  // Makes Reader the reader of FileName's format, reading FileName.
  void PrepareReader(const char* format);
  // After a call into Reader: false, with one error reported, when it failed.
  bool ReaderSucceeded();
  void Refuse(unsigned long errorCode, const std::string& problem);
  // Reads the segments of a NRRD header and decides the layer read; false, with one error
  // reported, when the layer cannot be read.
  bool PrepareLayer(int components);
  // The picked layer's component of the output's scalars, alone.
  void KeepLayer(vtkImageData* output) const;
  // The segments' label table on the output, and warnings for the segments no voxel holds.
  void AddSegments(vtkImageData* output, bool wholeImage);
  static void OnReaderMessage(vtkObject*, unsigned long event, void* self, void* message);
  // Reports a warning about the file unless it was reported for this FileName already:
  // ParaView asks for the information again on every change of a property.
  void WarnOnce(const std::string& warning);

  vtkSmartPointer<vtkAlgorithm> Reader;
  std::string ReaderFormat;
  std::string ReaderError; // the inner reader's first error message, plain
  bool Refused = true;     // the last RequestInformation failed
  std::unique_ptr<m3c::SlicerSegmentation> Segments; // of a Slicer segmentation, else null
  int ReadLayer = -1;                                // the component kept, -1 for all
  std::string WarnedFile;                            // the FileName of the warnings given
  std::set<std::string> Warned;                      // given for WarnedFile
};

#endif
