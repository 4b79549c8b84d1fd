// The guard for VTK 9.1's NRRD reader (ImageHeaderChecks.h).
#include "ImageHeaderChecks.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace m3c
{
namespace
{
// The header's lines after the magic line, up to the blank line that ends it (`ended`
// false when the file ends first), without line ends. Returns the problem, or "".
std::string ReadHeaderLines(std::istream& in, std::vector<std::string>& lines, bool& ended)
{
  constexpr std::size_t maximumHeader = 1 << 20;
  std::string line;
  std::size_t read = 0;
  ended = false;
  for (int number = 0; std::getline(in, line); ++number)
  {
    read += line.size() + 1;
    if (read > maximumHeader || line.find('\0') != std::string::npos)
    {
      return "malformed NRRD header";
    }
    if (!line.empty() && line.back() == '\r')
    {
      line.pop_back();
    }
    if (number == 0)
    {
      const bool magic =
        line.size() == 8 && line.compare(0, 7, "NRRD000") == 0 && line[7] >= '1' && line[7] <= '9';
      if (!magic)
      {
        return "not a NRRD file (no NRRD000N magic line)";
      }
      continue;
    }
    if (line.empty())
    {
      ended = true;
      return "";
    }
    lines.push_back(line);
  }
  return "";
}

// The length of a "space directions" vector "(x,y,z)"; 0 for "none" and anything else, as
// for the reader.
double DirectionLength(const std::string& word)
{
  double squares = 0;
  if (word.size() > 1 && word.front() == '(' && word.back() == ')')
  {
    std::istringstream vector(word.substr(1, word.size() - 2));
    for (std::string component; std::getline(vector, component, ',');)
    {
      const double x = std::atof(component.c_str());
      squares += x * x;
    }
  }
  return std::sqrt(squares);
}

std::vector<std::string> Words(const std::string& text)
{
  std::istringstream stream(text);
  std::vector<std::string> words;
  for (std::string word; stream >> word;)
  {
    words.push_back(word);
  }
  return words;
}
}

// VTK 9.1's NRRD reader can loop forever on a malformed header, and it crashes when the
// header leaves it with other than 2 or 3 image axes (it never opens the data file; a
// missing "sizes", a 1D image, or a 2D one whose first axis it takes for vector
// components), with an empty size, with an empty "data file" name, or with a file name
// pattern (which it passes to snprintf as the format). So the header is checked first:
// a "NRRD000N" magic line, then comment ("#"), field ("key: value") or key/value
// ("key:=value") lines up to a blank line, with no NUL bytes; a header that ends the file
// must name a detached data file. The fields that decide the image's shape are read as
// the reader reads them, in order (the "dimension" in force when "sizes" comes, "space"
// setting 3): "sizes" must give every axis a size of at least 1 and leave 2 or 3 axes
// besides the vector axis the reader guesses (a first size of at most 9, a first spacing
// of 0, or more than 3 axes); "data file" must name one file. Returns the problem, or ""
// for a header the reader can take.
std::string NrrdHeaderProblem(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::vector<std::string> lines;
  bool ended = false;
  const std::string problem = ReadHeaderLines(in, lines, ended);
  if (!problem.empty())
  {
    return problem;
  }
  // The reader's vectors are sized by "dimension"; NRRD allows 16 axes.
  constexpr int maximumAxes = 16;
  bool detachedData = false;
  int dimension = 0;
  std::vector<long> sizes;
  std::vector<double> spacings;
  for (std::size_t number = 0; number < lines.size(); ++number)
  {
    const std::string& line = lines[number];
    if (line[0] == '#')
    {
      continue;
    }
    const std::size_t separator = line.find(": ");
    if (separator == std::string::npos)
    {
      if (line.find(":=") == std::string::npos)
      {
        return "malformed NRRD header line " + std::to_string(number + 2);
      }
      continue;
    }
    const std::string field = line.substr(0, separator);
    std::vector<std::string> words = Words(line.substr(separator + 2));
    if (field == "dimension" || field == "space dimension")
    {
      dimension = words.empty() ? 0 : std::atoi(words[0].c_str());
    }
    else if (field == "space")
    {
      dimension = 3;
    }
    else if (field == "sizes" || field == "spacings")
    {
      if (dimension < 1 || dimension > maximumAxes)
      {
        return "NRRD \"" + field + "\" without a dimension of 1 to 16 before it";
      }
      // Missing values count as 0, as for the reader.
      words.resize(dimension, "0");
      if (field == "sizes")
      {
        sizes.clear();
        for (const std::string& word : words)
        {
          sizes.push_back(std::atol(word.c_str()));
        }
      }
      else
      {
        spacings.clear();
        for (const std::string& word : words)
        {
          spacings.push_back(std::atof(word.c_str()));
        }
      }
    }
    else if (field == "space directions")
    {
      // The reader's lengths: 0 for "none" and for anything but "(x,y,...)".
      spacings.clear();
      for (const std::string& word : words)
      {
        spacings.push_back(DirectionLength(word));
      }
    }
    else if (field == "data file" || field == "datafile")
    {
      if (words.empty())
      {
        return "NRRD header with an empty data file name";
      }
      if (words[0] == "LIST" || words.size() >= 4)
      {
        return "NRRD data split over several files is not supported";
      }
      detachedData = true;
    }
  }
  if (!ended && !detachedData)
  {
    return "truncated NRRD header";
  }
  if (sizes.empty())
  {
    return "NRRD header without sizes";
  }
  for (const long size : sizes)
  {
    if (size < 1)
    {
      return "NRRD header with a size below 1";
    }
  }
  const bool vectorAxis =
    sizes.size() > 3 || sizes[0] <= 9 || (!spacings.empty() && spacings[0] == 0);
  const std::size_t axes = sizes.size() - (vectorAxis ? 1 : 0);
  if (axes != 2 && axes != 3)
  {
    return "NRRD image with " + std::to_string(axes) + " axes besides vector components" +
      " (VTK's reader needs 2 or 3)";
  }
  return "";
}

NrrdHeader ReadNrrdHeader(const std::string& path)
{
  NrrdHeader header;
  std::ifstream in(path, std::ios::binary);
  std::vector<std::string> lines;
  bool ended = false;
  ReadHeaderLines(in, lines, ended);
  for (const std::string& line : lines)
  {
    const std::size_t keyEnd = line.find(":=");
    const std::size_t fieldEnd = line.find(": ");
    if (keyEnd != std::string::npos && keyEnd < fieldEnd)
    {
      header.KeyValues.emplace_back(line.substr(0, keyEnd), line.substr(keyEnd + 2));
      continue;
    }
    if (line[0] == '#' || fieldEnd == std::string::npos)
    {
      continue;
    }
    const std::string field = line.substr(0, fieldEnd);
    const std::vector<std::string> words = Words(line.substr(fieldEnd + 2));
    if (field == "dimension" && !words.empty())
    {
      header.Dimension = std::atoi(words[0].c_str());
    }
    else if (field == "sizes")
    {
      header.Sizes.clear();
      for (const std::string& word : words)
      {
        header.Sizes.push_back(std::atol(word.c_str()));
      }
    }
    else if (field == "kinds")
    {
      header.Kinds = words;
    }
    else if (field == "space directions" || field == "spacings")
    {
      header.Spacings.clear();
      for (const std::string& word : words)
      {
        header.Spacings.push_back(
          field == "spacings" ? std::atof(word.c_str()) : DirectionLength(word));
      }
    }
  }
  return header;
}
}
