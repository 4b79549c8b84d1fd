// A guard for VTK 9.1's NRRD reader, shared by the m3c tool and the reader fuzzer.
#ifndef m3c_NrrdHeaderCheck_h
#define m3c_NrrdHeaderCheck_h

#include <fstream>
#include <string>

// VTK 9.1's NRRD reader can loop forever on a malformed header, so the header is checked
// first: a "NRRD000N" magic line, then comment ("#"), field ("key: value") or key/value
// ("key:=value") lines up to a blank line, with no NUL bytes; a header that ends the file
// must name a detached data file. Returns the problem, or "" for a well-formed header.
inline std::string NrrdHeaderProblem(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  constexpr std::size_t maximumHeader = 1 << 20;
  std::string line;
  bool detachedData = false;
  std::size_t read = 0;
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
      return "";
    }
    const bool comment = line[0] == '#';
    const bool field = line.find(": ") != std::string::npos || line.find(":=") != std::string::npos;
    if (!comment && !field)
    {
      return "malformed NRRD header line " + std::to_string(number + 1);
    }
    detachedData =
      detachedData || line.compare(0, 9, "data file") == 0 || line.compare(0, 8, "datafile") == 0;
  }
  return detachedData ? "" : "truncated NRRD header";
}

#endif
