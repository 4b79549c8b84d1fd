// How m3c fails: every failure is a ToolError, which main() prints as one
// "m3c: error: ..." line and turns into the exit status; and the small text helpers of
// its messages.
#ifndef m3c_tool_Messages_h
#define m3c_tool_Messages_h

#include <stdexcept>
#include <string>
#include <vector>

namespace m3c::tool
{
constexpr int ExitFailure = 1; // unreadable input, meshing or writing error
constexpr int ExitUsage = 2;   // bad option, option value or file extension

struct ToolError : std::runtime_error
{
  ToolError(int exitCode, const std::string& message)
    : std::runtime_error(message)
    , ExitCode(exitCode)
  {
  }
  int ExitCode;
};

/// Throws ToolError(ExitFailure, message).
[[noreturn]] void Fail(const std::string& message);

/// Throws ToolError(ExitUsage, message), pointing to --help.
[[noreturn]] void UsageFail(const std::string& message);

/// Prints each as one "m3c: warning: ..." line, unless quiet.
void PrintWarnings(const std::vector<std::string>& warnings, bool quiet);

/// 'text', for names in messages.
std::string Quoted(const std::string& text);

/// strerror(errno).
std::string SystemError();

/// The text with ASCII letters in lower case.
std::string LowerCase(std::string text);

/// "1, 2, 3".
std::string JoinLabels(const std::vector<long long>& labels);
}

#endif
