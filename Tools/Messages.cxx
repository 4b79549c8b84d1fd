#include "Messages.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>

namespace m3c::tool
{
void Fail(const std::string& message)
{
  throw ToolError(ExitFailure, message);
}

void UsageFail(const std::string& message)
{
  throw ToolError(ExitUsage, message + " (see m3c --help)");
}

void PrintWarnings(const std::vector<std::string>& warnings, bool quiet)
{
  for (const std::string& warning : warnings)
  {
    if (!quiet)
    {
      std::fprintf(stderr, "m3c: warning: %s\n", warning.c_str());
    }
  }
}

std::string Quoted(const std::string& text)
{
  return "'" + text + "'";
}

std::string SystemError()
{
  return std::strerror(errno);
}

std::string LowerCase(std::string text)
{
  std::transform(text.begin(), text.end(), text.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

std::string JoinLabels(const std::vector<long long>& labels)
{
  std::string text;
  for (std::size_t i = 0; i < labels.size(); ++i)
  {
    text += (i ? ", " : "") + std::to_string(labels[i]);
  }
  return text;
}
}
