// The label lists behind the filters' indexed label properties (SetNumberOf...Labels,
// Set...Label(index, label), Get...Label(index)), the form ParaView's repeated
// IntVectorProperty calls. Private to the module.
#ifndef m3c_LabelList_h
#define m3c_LabelList_h

#include <cstddef>
#include <vector>

namespace m3c
{
/// Resizes `list` to `count` entries (new ones 0); true when it changed. A negative count
/// changes nothing.
inline bool ResizeLabelList(std::vector<long long>& list, int count)
{
  if (count < 0 || static_cast<std::size_t>(count) == list.size())
  {
    return false;
  }
  list.resize(count, 0);
  return true;
}

/// Sets entry `index` (>= 0), growing the list as needed; true when it changed.
inline bool SetLabelListEntry(std::vector<long long>& list, int index, long long label)
{
  if (static_cast<std::size_t>(index) >= list.size())
  {
    list.resize(index + 1, 0);
  }
  else if (list[index] == label)
  {
    return false;
  }
  list[index] = label;
  return true;
}

/// Entry `index`, or 0 outside the list.
inline long long LabelListEntry(const std::vector<long long>& list, int index)
{
  return index >= 0 && static_cast<std::size_t>(index) < list.size() ? list[index] : 0;
}
}

#endif
