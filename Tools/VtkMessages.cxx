#include "VtkMessages.h"

#include "VtkMessageText.h"

#include <vtkCommand.h>
#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkObject.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>

#include <cstdio>
#include <iostream>
#include <unistd.h>

namespace m3c::tool
{
namespace
{
// Collects the error messages of the objects it watches. Observing an event keeps VTK
// from printing it; warnings are observed only to silence them (e.g. the NIfTI reader's
// "SFormMatrix is flipped compared to QFormMatrix" on the mricron atlases).
class MessageCollector : public vtkCommand
{
public:
  static MessageCollector* New() { return new MessageCollector; }

  void Execute(vtkObject*, unsigned long eventId, void* callData) override
  {
    if (eventId == vtkCommand::ErrorEvent)
    {
      const std::string text =
        callData ? m3c::PlainMessage(static_cast<const char*>(callData)) : std::string();
      this->Errors.push_back(text.empty() ? std::string("unknown error") : text);
    }
    else if (eventId == vtkCommand::WarningEvent && callData)
    {
      this->Warnings.push_back(m3c::PlainMessage(static_cast<const char*>(callData)));
    }
  }

  void Watch(vtkObject* object)
  {
    object->AddObserver(vtkCommand::ErrorEvent, this);
    object->AddObserver(vtkCommand::WarningEvent, this);
  }

  void Unwatch(vtkObject* object) { object->RemoveObserver(this); }

  std::vector<std::string> Errors;
  std::vector<std::string> Warnings;
};

class CapturingOutputWindow : public vtkOutputWindow
{
public:
  static CapturingOutputWindow* New();
  vtkTypeMacro(CapturingOutputWindow, vtkOutputWindow);

  void DisplayText(const char*) override {}
  void DisplayErrorText(const char* text) override
  {
    this->Errors.push_back(m3c::PlainMessage(text ? text : ""));
  }
  void DisplayWarningText(const char*) override {}
  void DisplayGenericWarningText(const char*) override {}
  void DisplayDebugText(const char*) override {}

  std::vector<std::string> Errors;

protected:
  CapturingOutputWindow() = default;
};
vtkStandardNewMacro(CapturingOutputWindow);

CapturingOutputWindow* GlobalOutputWindow = nullptr;

// While alive, sends file descriptor 2 into a temporary file; FirstLine() ends the
// capture and tells what was printed.
class StderrCapture
{
public:
  StderrCapture()
  {
    std::fflush(stderr);
    std::cerr.flush();
    this->Capture = std::tmpfile();
    this->SavedDescriptor = this->Capture ? dup(STDERR_FILENO) : -1;
    if (this->SavedDescriptor < 0 || dup2(fileno(this->Capture), STDERR_FILENO) < 0)
    {
      this->Restore();
    }
  }
  ~StderrCapture() { this->Restore(); }
  StderrCapture(const StderrCapture&) = delete;
  StderrCapture& operator=(const StderrCapture&) = delete;

  std::string FirstLine()
  {
    this->Restore();
    return this->FirstLineText;
  }

private:
  void Restore()
  {
    if (this->SavedDescriptor >= 0)
    {
      std::fflush(stderr);
      std::cerr.flush();
      dup2(this->SavedDescriptor, STDERR_FILENO);
      close(this->SavedDescriptor);
      this->SavedDescriptor = -1;
    }
    if (this->Capture)
    {
      std::rewind(this->Capture);
      char line[1024];
      while (this->FirstLineText.empty() && std::fgets(line, sizeof(line), this->Capture))
      {
        this->FirstLineText = m3c::PlainMessage(line);
      }
      std::fclose(this->Capture);
      this->Capture = nullptr;
    }
  }

  std::FILE* Capture = nullptr;
  int SavedDescriptor = -1;
  std::string FirstLineText;
};

bool IsExecutiveFailure(const std::string& message)
{
  return message.rfind("Algorithm ", 0) == 0 &&
    message.find("returned failure for request") != std::string::npos;
}
}

void CaptureVtkOutput()
{
  // Our own window, not GlobalWarningDisplayOff(): that would also mute the observers
  // whose messages make the error line.
  vtkNew<CapturingOutputWindow> window;
  vtkOutputWindow::SetInstance(window);
  GlobalOutputWindow = window;
  // VTK 9.1 also logs errors through loguru, past the output window.
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
}

void ReleaseVtkOutput()
{
  vtkOutputWindow::SetInstance(nullptr);
  GlobalOutputWindow = nullptr;
}

StepMessages RunWatched(
  const std::vector<vtkObject*>& watched, bool captureStderr, const std::function<void()>& step)
{
  vtkNew<MessageCollector> collector;
  for (vtkObject* object : watched)
  {
    collector->Watch(object);
  }
  const std::size_t globalBefore = GlobalOutputWindow ? GlobalOutputWindow->Errors.size() : 0;
  StepMessages messages;
  if (captureStderr)
  {
    StderrCapture capture;
    step();
    messages.Printed = capture.FirstLine();
  }
  else
  {
    step();
  }
  for (vtkObject* object : watched)
  {
    collector->Unwatch(object);
  }

  std::vector<std::string> errors = collector->Errors;
  if (GlobalOutputWindow)
  {
    errors.insert(errors.end(), GlobalOutputWindow->Errors.begin() + globalBefore,
      GlobalOutputWindow->Errors.end());
  }
  messages.Warnings = collector->Warnings;
  messages.Failed = !errors.empty();
  if (!errors.empty() && !IsExecutiveFailure(errors.front()))
  {
    messages.Reason = errors.front();
  }
  return messages;
}
}
