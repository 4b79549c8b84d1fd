// The text of a VTK error or warning message without the decoration vtkErrorMacro and
// vtkWarningMacro add, for messages that quote another object's error: the image reader
// and the m3c tool.
#ifndef m3c_VtkMessageText_h
#define m3c_VtkMessageText_h

#include "vtkFiltersMultiMaterialModule.h" // For export macro

#include <string>

namespace m3c
{
/// "ERROR: In file, line N\nvtkClass (0x...): text\n\n" -> "text", its white space runs
/// made single spaces so that it fits on one line; undecorated text keeps its words.
VTKFILTERSMULTIMATERIAL_EXPORT std::string PlainMessage(const std::string& vtkMessage);
}

#endif
