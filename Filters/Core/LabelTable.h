// Label tables: what each label of a segmentation is called and its colour, read from the
// files atlases and segmentation tools write beside their images
// (Documentation/LabelTables.md lists the formats). Plain C++.
#ifndef m3c_LabelTable_h
#define m3c_LabelTable_h

#include <array>
#include <map>
#include <string>

namespace m3c
{
struct LabelEntry
{
  std::string Name;
  bool HasColour = false;
  std::array<unsigned char, 4> Colour{ { 0, 0, 0, 255 } }; // RGBA
};

/// Label value -> entry, in increasing label order.
using LabelTable = std::map<long long, LabelEntry>;

enum class LabelTableFormat
{
  MricronNames,   // "index name [code]" lines (mricron .txt)
  MricronPalette, // 768 bytes: 256 red, then 256 green, then 256 blue values (mricron .lut)
  ItkSnap,        // "IDX R G B A VIS MSH "LABEL"" lines (ITK-SNAP label description)
  ColourTable     // "index name R G B A" lines (FreeSurfer and 3D Slicer colour tables)
};

/// The bytes of a table file to entries. `fileName` names the file in messages (quoted), and its
/// extension .lut with a size of 768 bytes means a mricron palette; every other table is
/// text whose format is recognised from its first entry. False, with a message naming the
/// line, for anything not a well-formed table: unknown lines, duplicate labels, colours
/// out of range, binary bytes, no entries at all.
bool ParseLabelTable(const std::string& bytes, const std::string& fileName, LabelTable& table,
  LabelTableFormat& format, std::string& error);

/// The whole of `text` as a decimal integer (a label value); false for anything else ("",
/// "1.5", "12a", out of range).
bool ParseInteger(const std::string& text, long long& value);

/// Gives the entries of `table` that have no colour the palette's colour of their label.
void AddPaletteColours(const LabelTable& palette, LabelTable& table);
}

#endif
