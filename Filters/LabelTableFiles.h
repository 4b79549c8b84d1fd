// Label tables on disk and on the surface: reading a table file (with the mricron palette
// beside a names file), finding the table of an image by the usual names, and the field
// data arrays that carry it (Documentation/LabelTables.md). Used by the extractor and m3c.
#ifndef m3c_LabelTableFiles_h
#define m3c_LabelTableFiles_h

#include "LabelTable.h"
#include "vtkFiltersMultiMaterialModule.h" // For export macro

#include <string>

class vtkFieldData;

namespace m3c
{
/// Reads the table in `path`. A mricron names file (.txt) takes its colours from the
/// palette of the same name with extension .lut when there is one. False with a message
/// naming the file when a file cannot be read or is not a well-formed table.
VTKFILTERSMULTIMATERIAL_EXPORT bool ReadLabelTable(
  const std::string& path, LabelTable& table, std::string& error);

/// The table beside an image: for "dir/aal.nii.gz" the first existing of dir/aal.nii.txt,
/// .ctbl, .label, .lut, then dir/aal.txt, .ctbl, .label, .lut; "" when there is none.
VTKFILTERSMULTIMATERIAL_EXPORT std::string FindLabelTable(const std::string& imagePath);

/// Adds the field data arrays LabelValues, LabelNames and LabelColours: one tuple per
/// entry of the table, in increasing label order.
VTKFILTERSMULTIMATERIAL_EXPORT void AddLabelTableArrays(
  const LabelTable& table, vtkFieldData* fieldData);

/// The table the arrays of AddLabelTableArrays hold; empty when they are missing or do not
/// match.
VTKFILTERSMULTIMATERIAL_EXPORT LabelTable LabelTableArrays(vtkFieldData* fieldData);
}

#endif
