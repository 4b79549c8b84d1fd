#include "SlicerSegmentation.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

namespace m3c
{
namespace
{
const std::string SegmentPrefix = "Segment";

// A segment's fields as the header gives them (field name -> value).
using SegmentFields = std::map<std::string, std::string>;

// "Segment12_Name" -> 12 and "Name"; false for other keys ("Segmentation_...").
bool SplitSegmentKey(const std::string& key, int& index, std::string& field)
{
  if (key.compare(0, SegmentPrefix.size(), SegmentPrefix) != 0)
  {
    return false;
  }
  const std::size_t digits = SegmentPrefix.size();
  const std::size_t underscore = key.find('_', digits);
  if (underscore == std::string::npos || underscore == digits || underscore - digits > 9 ||
    key.find_first_not_of("0123456789", digits) != underscore)
  {
    return false;
  }
  index = std::atoi(key.substr(digits, underscore - digits).c_str());
  field = key.substr(underscore + 1);
  return !field.empty();
}

std::string Trimmed(const std::string& text)
{
  const std::size_t first = text.find_first_not_of(" \t");
  if (first == std::string::npos)
  {
    return "";
  }
  return text.substr(first, text.find_last_not_of(" \t") + 1 - first);
}

// Slicer's colours: three numbers from 0 to 1, separated by spaces.
bool ParseColour(const std::string& text, std::array<unsigned char, 4>& colour)
{
  std::istringstream stream(text);
  for (int c = 0; c < 3; ++c)
  {
    std::string word;
    char* end = nullptr;
    if (!(stream >> word))
    {
      return false;
    }
    const double value = std::strtod(word.c_str(), &end);
    if (*end != '\0' || !(value >= 0.0 && value <= 1.0))
    {
      return false;
    }
    colour[c] = static_cast<unsigned char>(std::lround(value * 255.0));
  }
  std::string extra;
  colour[3] = 255;
  return !(stream >> extra);
}

std::string Field(const SegmentFields& fields, const char* name)
{
  const auto found = fields.find(name);
  return found == fields.end() ? std::string() : found->second;
}

// The name messages give a segment: "Segment3 ('Liver')".
std::string SegmentLabel(int index, const std::string& name)
{
  return SegmentPrefix + std::to_string(index) + (name.empty() ? "" : " ('" + name + "')");
}

// Adds one segment to its layer, or says why it is left out.
void AddSegment(int index, const SegmentFields& fields, int layerCount,
  std::map<int, std::map<long long, int>>& segmentOfLabel, SlicerSegmentation& segmentation)
{
  LabelEntry entry;
  entry.Name = Trimmed(Field(fields, "Name"));
  if (entry.Name.empty())
  {
    entry.Name = Trimmed(Field(fields, "ID"));
  }
  const std::string who = SegmentLabel(index, entry.Name);
  const auto leaveOut = [&](const std::string& why)
  { segmentation.Warnings.push_back(who + " is left out: " + why); };

  long long label = 0;
  const auto labelValue = fields.find("LabelValue");
  if (labelValue == fields.end())
  {
    leaveOut("it has no LabelValue");
    return;
  }
  if (!ParseInteger(Trimmed(labelValue->second), label))
  {
    leaveOut("its LabelValue \"" + labelValue->second + "\" is not an integer");
    return;
  }
  long long layer = layerCount == 1 ? 0 : index;
  const auto layerValue = fields.find("Layer");
  if (layerValue != fields.end() && !ParseInteger(Trimmed(layerValue->second), layer))
  {
    leaveOut("its Layer \"" + layerValue->second + "\" is not an integer");
    return;
  }
  if (layer < 0 || layer >= layerCount)
  {
    leaveOut("its layer " + std::to_string(layer) + " is not in the image, which has " +
      std::to_string(layerCount) + (layerCount == 1 ? " layer" : " layers"));
    return;
  }
  const auto earlier = segmentOfLabel[static_cast<int>(layer)].emplace(label, index);
  if (!earlier.second)
  {
    leaveOut("its label value " + std::to_string(label) + " is that of " +
      SegmentLabel(
        earlier.first->second, segmentation.Layers[static_cast<int>(layer)][label].Name) +
      " in layer " + std::to_string(layer));
    return;
  }
  const auto colour = fields.find("Color");
  if (colour != fields.end())
  {
    entry.HasColour = ParseColour(colour->second, entry.Colour);
    if (!entry.HasColour)
    {
      segmentation.Warnings.push_back(who + " has no colour: its Color \"" + colour->second +
        "\" is not three numbers from 0 to 1");
    }
  }
  segmentation.Layers[static_cast<int>(layer)][label] = entry;
}
}

bool HasSlicerSegments(const NrrdKeyValues& keyValues)
{
  int index = 0;
  std::string field;
  for (const auto& keyValue : keyValues)
  {
    if (SplitSegmentKey(keyValue.first, index, field))
    {
      return true;
    }
  }
  return false;
}

SlicerSegmentation ParseSlicerSegmentation(const NrrdKeyValues& keyValues, int layerCount)
{
  SlicerSegmentation segmentation;
  std::map<int, SegmentFields> segments;
  for (const auto& keyValue : keyValues)
  {
    int index = 0;
    std::string field;
    if (!SplitSegmentKey(keyValue.first, index, field))
    {
      continue;
    }
    if (!segments[index].emplace(field, keyValue.second).second)
    {
      segmentation.Warnings.push_back("the key " + keyValue.first +
        " is given again; its first value \"" + segments[index][field] + "\" is used");
    }
  }
  std::map<int, std::map<long long, int>> segmentOfLabel; // layer -> label -> segment index
  for (const auto& indexFields : segments)
  {
    AddSegment(indexFields.first, indexFields.second, layerCount, segmentOfLabel, segmentation);
  }
  return segmentation;
}

std::string DescribeLayers(const SlicerSegmentation& segmentation)
{
  std::string text;
  for (const auto& layerTable : segmentation.Layers)
  {
    text += (text.empty() ? "layer " : "; layer ") + std::to_string(layerTable.first) + ":";
    const char* separator = " ";
    for (const auto& labelEntry : layerTable.second)
    {
      text +=
        separator + ("'" + labelEntry.second.Name + "' (") + std::to_string(labelEntry.first) + ")";
      separator = ", ";
    }
  }
  return text;
}
}
