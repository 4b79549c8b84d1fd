// The guard for VTK 9.1's MetaImage reader, MetaIO (ImageHeaderChecks.h).
#include "ImageHeaderChecks.h"

#include <cctype>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace m3c
{
namespace
{
// Bytes per value of MetaIO's scalar element types; 0 for the others.
int ElementSize(const std::string& type)
{
  static const struct
  {
    const char* Name;
    int Size;
  } sizes[] = { { "MET_CHAR", 1 }, { "MET_UCHAR", 1 }, { "MET_SHORT", 2 }, { "MET_USHORT", 2 },
    { "MET_INT", 4 }, { "MET_UINT", 4 }, { "MET_LONG", 4 }, { "MET_ULONG", 4 },
    { "MET_LONG_LONG", 8 }, { "MET_ULONG_LONG", 8 }, { "MET_FLOAT", 4 }, { "MET_DOUBLE", 8 } };
  for (const auto& entry : sizes)
  {
    if (type == entry.Name)
    {
      return entry.Size;
    }
  }
  return 0;
}

bool IsWholeNumber(const std::string& text)
{
  return !text.empty() && text.size() < 19 &&
    text.find_first_not_of("0123456789") == std::string::npos;
}

// The fields that say how much data follows the header.
struct DataLayout
{
  int Dimensions = 0;
  std::vector<std::int64_t> Sizes; // DimSize
  int Channels = 1;                // ElementNumberOfChannels
  int ElementBytes = 0;            // 0: a type this check does not size
  std::int64_t HeaderBytes = 0;    // HeaderSize of a data file; -1: data at its end
  bool Compressed = false;
  bool CompressedSize = false;

  void Read(const std::string& name, const std::string& value)
  {
    std::istringstream words(value);
    if (name == "DimSize")
    {
      Sizes.clear();
      for (std::string word; words >> word && IsWholeNumber(word);)
      {
        Sizes.push_back(std::stoll(word));
      }
    }
    else if (name == "ElementNumberOfChannels")
    {
      Channels = IsWholeNumber(value) && value.size() < 6 ? std::stoi(value) : 0;
    }
    else if (name == "ElementType")
    {
      ElementBytes = ElementSize(value);
    }
    else if (name == "HeaderSize")
    {
      HeaderBytes = value == "-1" ? -1 : IsWholeNumber(value) ? std::stoll(value) : 0;
    }
    else if (name == "CompressedData")
    {
      Compressed = value == "True";
    }
    else if (name == "CompressedDataSize")
    {
      CompressedSize = IsWholeNumber(value);
    }
  }

  // Bytes of the data array, or -1 when the header does not say (MetaIO complains then).
  double Bytes() const
  {
    if (ElementBytes == 0 || Channels < 1 || static_cast<int>(Sizes.size()) < Dimensions)
    {
      return -1;
    }
    double bytes = static_cast<double>(ElementBytes) * Channels;
    for (int axis = 0; axis < Dimensions; ++axis)
    {
      bytes *= static_cast<double>(Sizes[axis]);
    }
    return bytes;
  }
};

std::string DirectoryOf(const std::string& path)
{
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

// Size in bytes of the file at path, or -1.
double FileBytes(const std::string& path)
{
  std::ifstream file(path, std::ios::binary | std::ios::ate);
  return file ? static_cast<double>(file.tellg()) : -1;
}
}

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
// reader or reads garbage, so a '%' is refused. Uncompressed data (after the header, or
// in the one data file named) must be as long as the header announces: MetaIO only
// prints to std::cerr when it is not, and returns the image with garbage in it.
std::string MetaImageHeaderProblem(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  auto separator = [](int c) { return c == '=' || c == ':'; };
  // Past this MetaIO gives up reading (it copies no name).
  constexpr std::size_t maximumRead = 500;
  DataLayout layout;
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
      layout.Dimensions = std::stoi(value);
    }
    std::getline(in, rest);
    rest.erase(rest.find_last_not_of(" \t\r") + 1);
    rest.erase(0, rest.find_first_not_of(" \t"));
    layout.Read(name, rest);
    if (name != "ElementDataFile")
    {
      continue;
    }
    if (rest.find('%') != std::string::npos)
    {
      return "MetaImage ElementDataFile is a file name pattern (several files are not "
             "supported)";
    }
    if (layout.Compressed)
    {
      return layout.CompressedSize ? "" : "compressed MetaImage data without CompressedDataSize";
    }
    const double needed = layout.Bytes();
    if (needed < 0 || rest == "LIST")
    {
      return "";
    }
    double available = 0;
    if (rest == "LOCAL")
    {
      const double dataStart = in ? static_cast<double>(in.tellg()) : FileBytes(path);
      available = FileBytes(path) - dataStart;
    }
    else
    {
      if (rest.empty())
      {
        return "MetaImage header with an empty ElementDataFile";
      }
      available = FileBytes(rest.front() == '/' ? rest : DirectoryOf(path) + rest);
      if (available < 0)
      {
        return "cannot open the MetaImage data file '" + rest + "'";
      }
    }
    if (layout.HeaderBytes > 0)
    {
      available -= static_cast<double>(layout.HeaderBytes);
    }
    return available < needed ? "MetaImage file shorter than the data its header announces" : "";
  }
}
}
