#include "VtkMessageText.h"

#include <cctype>

namespace m3c
{
std::string PlainMessage(const std::string& vtkMessage)
{
  std::string text = vtkMessage;
  if (text.rfind("ERROR: In ", 0) == 0 || text.rfind("Warning: In ", 0) == 0 ||
    text.rfind("Generic Warning: In ", 0) == 0)
  {
    const std::size_t lineEnd = text.find('\n');
    text = lineEnd == std::string::npos ? std::string() : text.substr(lineEnd + 1);
  }
  const std::size_t objectEnd = text.find("): ");
  if (objectEnd != std::string::npos && text.compare(0, 3, "vtk") == 0 &&
    text.find(" (", 0) < objectEnd)
  {
    text = text.substr(objectEnd + 3);
  }
  std::string oneLine;
  bool pendingSpace = false;
  for (const char c : text)
  {
    if (std::isspace(static_cast<unsigned char>(c)))
    {
      pendingSpace = !oneLine.empty();
      continue;
    }
    if (pendingSpace)
    {
      oneLine += ' ';
      pendingSpace = false;
    }
    oneLine += c;
  }
  return oneLine;
}
}
