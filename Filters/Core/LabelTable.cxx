#include "LabelTable.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <vector>

namespace m3c
{
namespace
{
const std::size_t PaletteBytes = 768;

bool EndsWithLut(const std::string& fileName)
{
  const std::size_t size = fileName.size();
  if (size < 4 || fileName[size - 4] != '.')
  {
    return false;
  }
  std::string extension = fileName.substr(size - 3);
  for (char& c : extension)
  {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return extension == "lut";
}

// Text tables hold printable characters (UTF-8 names included), tabs and line ends.
bool IsText(const std::string& bytes)
{
  for (const char c : bytes)
  {
    const unsigned char byte = static_cast<unsigned char>(c);
    if (byte < 0x20 && byte != '\t' && byte != '\n' && byte != '\r')
    {
      return false;
    }
  }
  return true;
}

bool ParseReal(const std::string& text, double& value)
{
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return !text.empty() && *end == '\0' && std::isfinite(value);
}

bool ParseColourValue(const std::string& text, unsigned char& value)
{
  long long number = 0;
  if (!ParseInteger(text, number) || number < 0 || number > 255)
  {
    return false;
  }
  value = static_cast<unsigned char>(number);
  return true;
}

std::vector<std::string> Tokens(const std::string& line)
{
  std::vector<std::string> tokens;
  std::istringstream stream(line);
  std::string token;
  while (stream >> token)
  {
    tokens.push_back(token);
  }
  return tokens;
}

// One line of a text table: the label and its entry, or false with what is wrong.
using LineParser = bool (*)(
  const std::string& line, long long& label, LabelEntry& entry, std::string& problem);

bool ParseMricronNames(
  const std::string& line, long long& label, LabelEntry& entry, std::string& problem)
{
  const std::vector<std::string> tokens = Tokens(line);
  if (tokens.size() < 2 || !ParseInteger(tokens[0], label))
  {
    problem = "expected a label and a name";
    return false;
  }
  // AAL and AICHA add an integer code after a one-word name; other names may have spaces.
  long long code = 0;
  if (tokens.size() == 3 && ParseInteger(tokens[2], code))
  {
    entry.Name = tokens[1];
    return true;
  }
  const std::size_t nameStart = line.find(tokens[1], line.find(tokens[0]) + tokens[0].size());
  entry.Name = line.substr(nameStart, line.find_last_not_of(" \t") + 1 - nameStart);
  return true;
}

bool ParseColourTable(
  const std::string& line, long long& label, LabelEntry& entry, std::string& problem)
{
  const std::vector<std::string> tokens = Tokens(line);
  if (tokens.size() != 6 || !ParseInteger(tokens[0], label))
  {
    problem = "expected \"index name R G B A\"";
    return false;
  }
  entry.Name = tokens[1];
  for (int c = 0; c < 4; ++c)
  {
    if (!ParseColourValue(tokens[2 + c], entry.Colour[c]))
    {
      problem = "the colour value \"" + tokens[2 + c] + "\" is not an integer from 0 to 255";
      return false;
    }
  }
  entry.HasColour = true;
  return true;
}

bool ParseItkSnap(
  const std::string& line, long long& label, LabelEntry& entry, std::string& problem)
{
  const std::size_t open = line.find('"');
  const std::size_t close = open == std::string::npos ? open : line.find('"', open + 1);
  const std::vector<std::string> numbers = Tokens(line.substr(0, open));
  if (close == std::string::npos || numbers.size() != 7 ||
    line.find_first_not_of(" \t", close + 1) != std::string::npos ||
    !ParseInteger(numbers[0], label))
  {
    problem = "expected IDX R G B A VIS MSH \"LABEL\"";
    return false;
  }
  for (int c = 0; c < 3; ++c)
  {
    if (!ParseColourValue(numbers[1 + c], entry.Colour[c]))
    {
      problem = "the colour value \"" + numbers[1 + c] + "\" is not an integer from 0 to 255";
      return false;
    }
  }
  double alpha = 0.0;
  if (!ParseReal(numbers[4], alpha) || alpha < 0.0 || alpha > 1.0)
  {
    problem = "the opacity \"" + numbers[4] + "\" is not a number from 0 to 1";
    return false;
  }
  entry.Colour[3] = static_cast<unsigned char>(std::lround(alpha * 255.0));
  entry.HasColour = true;
  entry.Name = line.substr(open + 1, close - open - 1);
  return true;
}

// The format of a text table, from its first entry.
LabelTableFormat TextFormatOf(const std::string& firstEntry)
{
  if (firstEntry.find('"') != std::string::npos)
  {
    return LabelTableFormat::ItkSnap;
  }
  const std::vector<std::string> tokens = Tokens(firstEntry);
  long long value = 0;
  bool colours = tokens.size() == 6;
  for (std::size_t t = 2; colours && t < 6; ++t)
  {
    colours = ParseInteger(tokens[t], value);
  }
  return colours ? LabelTableFormat::ColourTable : LabelTableFormat::MricronNames;
}

void ParsePalette(const std::string& bytes, LabelTable& table)
{
  for (std::size_t index = 0; index < 256; ++index)
  {
    LabelEntry& entry = table[static_cast<long long>(index)];
    for (std::size_t c = 0; c < 3; ++c)
    {
      entry.Colour[c] = static_cast<unsigned char>(bytes[256 * c + index]);
    }
    entry.HasColour = true;
  }
}

bool ParseText(const std::string& bytes, const std::string& quotedName, LabelTable& table,
  LabelTableFormat& format, std::string& error)
{
  std::istringstream stream(bytes);
  std::string line;
  std::map<long long, int> lineOf;
  LineParser parse = nullptr;
  bool allTransparent = true;
  for (int number = 1; std::getline(stream, line); ++number)
  {
    if (!line.empty() && line.back() == '\r')
    {
      line.pop_back();
    }
    const std::size_t first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#')
    {
      continue;
    }
    if (!parse)
    {
      format = TextFormatOf(line);
      parse = format == LabelTableFormat::ItkSnap ? ParseItkSnap
        : format == LabelTableFormat::ColourTable ? ParseColourTable
                                                  : ParseMricronNames;
    }
    const std::string where = quotedName + ", line " + std::to_string(number) + ": ";
    long long label = 0;
    LabelEntry entry;
    std::string problem;
    if (!parse(line, label, entry, problem))
    {
      error = where + problem + ", not \"" + line.substr(0, 80) + "\"";
      return false;
    }
    const auto known = lineOf.emplace(label, number);
    if (!known.second)
    {
      error = where + "label " + std::to_string(label) + " is listed again (first on line " +
        std::to_string(known.first->second) + ")";
      return false;
    }
    allTransparent = allTransparent && entry.Colour[3] == 0;
    table[label] = entry;
  }
  if (table.empty())
  {
    error = quotedName + ": no label entries";
    return false;
  }
  // FreeSurfer's own tables give every label A = 0 and mean it opaque.
  if (format == LabelTableFormat::ColourTable && allTransparent)
  {
    for (auto& labelEntry : table)
    {
      labelEntry.second.Colour[3] = 255;
    }
  }
  return true;
}
}

bool ParseInteger(const std::string& text, long long& value)
{
  if (text.empty())
  {
    return false;
  }
  errno = 0;
  char* end = nullptr;
  value = std::strtoll(text.c_str(), &end, 10);
  return *end == '\0' && errno == 0;
}

bool ParseLabelTable(const std::string& bytes, const std::string& fileName, LabelTable& table,
  LabelTableFormat& format, std::string& error)
{
  table.clear();
  const std::string quotedName = "'" + fileName + "'";
  if (EndsWithLut(fileName) && bytes.size() == PaletteBytes)
  {
    format = LabelTableFormat::MricronPalette;
    ParsePalette(bytes, table);
    return true;
  }
  if (!IsText(bytes))
  {
    error = quotedName + ": binary data, not a label table" +
      (EndsWithLut(fileName) ? " (a mricron .lut palette has exactly 768 bytes, this one has " +
            std::to_string(bytes.size()) + ")"
                             : std::string());
    return false;
  }
  return ParseText(bytes, quotedName, table, format, error);
}

void AddPaletteColours(const LabelTable& palette, LabelTable& table)
{
  for (auto& labelEntry : table)
  {
    const auto colour = palette.find(labelEntry.first);
    if (!labelEntry.second.HasColour && colour != palette.end() && colour->second.HasColour)
    {
      labelEntry.second.Colour = colour->second.Colour;
      labelEntry.second.HasColour = true;
    }
  }
}
}
