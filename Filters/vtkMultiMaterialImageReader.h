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
 *   below 1, empty or patterned data file names, no NRRD000N magic line).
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

#include <string> // For the inner reader's first error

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
  static void OnReaderMessage(vtkObject*, unsigned long event, void* self, void* message);

  vtkSmartPointer<vtkAlgorithm> Reader;
  std::string ReaderFormat;
  std::string ReaderError; // the inner reader's first error message, plain
  bool Refused = true;     // the last RequestInformation failed
};

#endif
