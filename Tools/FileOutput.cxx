#include "FileOutput.h"

#include "Messages.h"

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace m3c::tool
{
namespace
{
// Temporary files in flight, removed by the signal handler; fixed buffers because only
// async-signal-safe calls are allowed there.
constexpr int MaxTemporaryFiles = 8;
constexpr std::size_t MaxTemporaryPath = 4096;
char TemporaryPaths[MaxTemporaryFiles][MaxTemporaryPath];
volatile std::sig_atomic_t TemporaryInUse[MaxTemporaryFiles];

extern "C" void RemoveTemporariesAndExit(int signalNumber)
{
  for (int i = 0; i < MaxTemporaryFiles; ++i)
  {
    if (TemporaryInUse[i])
    {
      unlink(TemporaryPaths[i]);
    }
  }
  _exit(128 + signalNumber);
}

std::string DirectoryOf(const std::string& path)
{
  const std::size_t slash = path.find_last_of('/');
  if (slash == std::string::npos)
  {
    return ".";
  }
  return slash == 0 ? "/" : path.substr(0, slash);
}

std::string BaseNameOf(const std::string& path)
{
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}
}

void RemoveTemporariesOnSignals()
{
  for (const int signalNumber : { SIGINT, SIGTERM, SIGHUP })
  {
    std::signal(signalNumber, RemoveTemporariesAndExit);
  }
}

AtomicOutput::AtomicOutput(const std::string& target, const std::string& role)
  : Target(target)
  , Role(role)
{
  struct stat info;
  if (stat(target.c_str(), &info) == 0 && S_ISDIR(info.st_mode))
  {
    Fail("cannot write " + role + " " + Quoted(target) + ": it is a directory");
  }
  // Ends in the target's extension too: some VTK writers append their extension to a
  // name that lacks it, and would write a different file.
  const std::string name = BaseNameOf(target);
  const std::size_t dot = name.find_last_of('.');
  this->Temporary = DirectoryOf(target) + "/." + name + ".m3c-tmp-" +
    std::to_string(static_cast<long>(getpid())) +
    (dot == std::string::npos || dot == 0 ? std::string() : name.substr(dot));
  if (this->Temporary.size() >= MaxTemporaryPath)
  {
    Fail("cannot write " + role + " " + Quoted(target) + ": path too long");
  }
  // O_EXCL so a planted symlink is not followed; a stale file of a dead run with our pid
  // goes.
  int descriptor = open(this->Temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0666);
  if (descriptor < 0 && errno == EEXIST && unlink(this->Temporary.c_str()) == 0)
  {
    descriptor = open(this->Temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0666);
  }
  if (descriptor < 0)
  {
    Fail("cannot write " + role + " " + Quoted(target) + ": " + SystemError());
  }
  close(descriptor);
  for (int i = 0; i < MaxTemporaryFiles; ++i)
  {
    if (!TemporaryInUse[i])
    {
      std::strcpy(TemporaryPaths[i], this->Temporary.c_str());
      TemporaryInUse[i] = 1;
      this->Slot = i;
      break;
    }
  }
}

AtomicOutput::~AtomicOutput()
{
  if (!this->Committed)
  {
    unlink(this->Temporary.c_str());
  }
  if (this->Slot >= 0)
  {
    TemporaryInUse[this->Slot] = 0;
  }
}

void AtomicOutput::Commit()
{
  if (std::rename(this->Temporary.c_str(), this->Target.c_str()) != 0)
  {
    Fail("cannot write " + this->Role + " " + Quoted(this->Target) + ": " + SystemError());
  }
  this->Committed = true;
}

void SaveBytes(const std::string& path, const std::string& bytes, const std::string& what)
{
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (!file)
  {
    Fail("cannot write " + what + ": " + SystemError());
  }
  errno = 0;
  bool ok = std::fwrite(bytes.data(), 1, bytes.size(), file) == bytes.size();
  ok = std::fflush(file) == 0 && ok;
  const int writeErrno = errno;
  ok = std::fclose(file) == 0 && ok;
  if (!ok)
  {
    errno = writeErrno ? writeErrno : errno;
    Fail("cannot write " + what + ": " + (errno ? SystemError() : std::string("write failed")));
  }
}
}
