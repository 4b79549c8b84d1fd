// A guard for VTK 9.1's MetaImage reader (MetaIO), shared by the m3c tool and the reader
// fuzzer.
#ifndef m3c_MetaImageHeaderCheck_h
#define m3c_MetaImageHeaderCheck_h

#include <cctype>
#include <fstream>
#include <string>

// MetaIO's header parser reads a field name of up to 500 characters and copies an
// unknown one with strcpy into a 255-byte name (a buffer overflow), and reads as many
// values for DimSize, ElementSpacing, Offset and the like as NDims says (NDims squared
// for TransformMatrix) into 255 slots. So the header is checked first, walked as MetaIO
// walks it up to ElementDataFile (the last field): a name runs from the first
// non-blank character to '=', ':' or the end of the line; its value from the next '='
// or ':' (even lines later) to the end of that line. Every name must be shorter than
// 255 characters (blanks before the separator included), and NDims a whole number from
// 1 to 10, MetaIO's limit. Compressed data must come with its CompressedDataSize:
// without it MetaIO measures the file, and on a stream that failed it gets a size near
// 2^63 and allocates it. An ElementDataFile with a '%' is a file name pattern, which
// MetaIO hands to its printf-style formatting unchecked: a malformed one throws out of the
// reader or reads garbage, and m3c reads one data file anyway, so a '%' is refused.
// Returns the problem, or "" for a header MetaIO can take.
inline std::string MetaImageHeaderProblem(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  auto separator = [](int c) { return c == '=' || c == ':'; };
  // Past this MetaIO gives up reading (it copies no name).
  constexpr std::size_t maximumRead = 500;
  bool compressed = false, compressedSize = false;
  for (;;)
  {
    int c = in.get();
    while (c != EOF && !separator(c) && std::isspace(c))
    {
      c = in.get();
    }
    std::string name;
    while (c != EOF && !separator(c) && c != '\r' && c != '\n' && name.size() < maximumRead)
    {
      name += static_cast<char>(c);
      c = in.get();
    }
    if (name.size() >= 255)
    {
      return "MetaImage header field name longer than 254 characters";
    }
    // Compared without the blanks before the separator, as MetaIO compares names.
    name.erase(name.find_last_not_of(" \t") + 1);
    while (c != EOF && !separator(c))
    {
      c = in.get();
    }
    if (c == EOF)
    {
      return "";
    }
    std::string value, rest;
    if (name == "NDims")
    {
      in >> value;
      if (value.size() > 2 || value.find_first_not_of("0123456789") != std::string::npos ||
        value.empty() || std::stoi(value) < 1 || std::stoi(value) > 10)
      {
        return "MetaImage NDims must be a whole number from 1 to 10";
      }
    }
    std::getline(in, rest);
    rest.erase(rest.find_last_not_of(" \t\r") + 1);
    rest.erase(0, rest.find_first_not_of(" \t"));
    compressed = compressed || (name == "CompressedData" && rest == "True");
    compressedSize = compressedSize ||
      (name == "CompressedDataSize" && !rest.empty() &&
        rest.find_first_not_of("0123456789") == std::string::npos);
    if (name == "ElementDataFile")
    {
      if (rest.find('%') != std::string::npos)
      {
        return "MetaImage ElementDataFile is a file name pattern (several files are not "
               "supported)";
      }
      return compressed && !compressedSize ? "compressed MetaImage data without CompressedDataSize"
                                           : "";
    }
  }
}

#endif
