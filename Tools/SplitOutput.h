// m3c --split DIR: one closed, outward-oriented surface file per material
// (vtkMultiMaterialExtractMaterial), named after the material and made safe for file
// systems (Documentation/Tool.md, "One file per material").
#ifndef m3c_tool_SplitOutput_h
#define m3c_tool_SplitOutput_h

#include "CommandLine.h"
#include "LabelTable.h"
#include "Meshing.h"

#include <vtkMultiBlockDataSet.h>
#include <vtkSmartPointer.h>

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace m3c::tool
{
/// The surface split into materials: one closed, outward polydata block per material with
/// the material's name (the label table's, else "label_<L>") and label, in label order.
struct MaterialBlocks
{
  vtkSmartPointer<vtkMultiBlockDataSet> Blocks;
  std::vector<std::string> Names;
  std::vector<long long> Labels;
  m3c::LabelTable Table; // the surface's label table arrays

  /// Block b's colour in the table (RGBA), null when the table gives it none.
  const std::array<unsigned char, 4>* Colour(std::size_t b) const;
};

/// Splits the surface with vtkMultiMaterialExtractMaterial; fails with VTK's reason.
MaterialBlocks ExtractMaterials(const MeshResult& mesh);

/// Creates the directory when it does not exist (its parent must); fails when it is not
/// a directory or not writable. Before meshing, so that a bad destination fails fast.
void PrepareSplitDirectory(const std::string& directory);

/// File names (without extension) for materials named `names` (in label order) with the
/// labels `labels`: each name with '/', '\', control characters and the characters
/// Windows forbids (< > : " | ? *) replaced by '_', leading dots and spaces and trailing
/// dots and spaces removed, cut to 200 bytes (at a whole UTF-8 character), "label_<L>"
/// when nothing is left, a '_' appended to names Windows reserves (CON, NUL, COM1, ...),
/// and made unique regardless of letter case by appending "_<L>" (then "_2", "_3", ...).
std::vector<std::string> SplitFileNames(
  const std::vector<std::string>& names, const std::vector<long long>& labels);

/// Writes each material's surface (cells of cellSize points) to options.SplitDirectory in
/// options.SplitFormat. Each file goes through a temporary file and is complete when it
/// appears; a failure leaves the files written before it. Returns the number of files.
std::size_t WriteSplitSurfaces(
  const MaterialBlocks& materials, int cellSize, const Options& options);
}

#endif
