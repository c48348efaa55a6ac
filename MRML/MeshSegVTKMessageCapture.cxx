#include "MeshSegVTKMessageCapture.h"

#include <algorithm>
#include <cstring>
#include <mutex>

#include <vtkLogger.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>

namespace {

class CollectingOutputWindow : public vtkOutputWindow
{
public:
  static CollectingOutputWindow* New();
  vtkTypeMacro(CollectingOutputWindow, vtkOutputWindow);
  void DisplayText(const char*) override {}
  void DisplayErrorText(const char* text) override
  {
    // An executive's "Algorithm ... returned failure for request" only follows the reader's own
    // message; keep it only when nothing else was said.
    const bool pipeline = text && std::strstr(text, "returned failure for request");
    if (text && (this->FirstError.empty() || (this->ErrorIsPipeline && !pipeline)))
    {
      this->FirstError = pipeline ? "VTK's reader failed (the data does not match what the file declares)" : text;
      this->ErrorIsPipeline = pipeline;
    }
  }
  void DisplayWarningText(const char* text) override
  {
    if (this->FirstWarning.empty() && text)
      this->FirstWarning = text;
  }
  void DisplayGenericWarningText(const char* text) override { this->DisplayWarningText(text); }
  void DisplayDebugText(const char*) override {}
  std::string FirstError, FirstWarning;
  bool ErrorIsPipeline = false;
};
vtkStandardNewMacro(CollectingOutputWindow);

/// The collector of this thread's innermost capture (none: messages go to the window that was
/// there before the first capture).
thread_local CollectingOutputWindow* threadCollector = nullptr;

/// VTK's output window is one for the process; the Python module releases the GIL during reads,
/// so captures on several threads overlap. One routing window is installed at the first capture
/// and stays: each message goes to the collector of the thread that produced it.
class RoutingOutputWindow : public vtkOutputWindow
{
public:
  static RoutingOutputWindow* New();
  vtkTypeMacro(RoutingOutputWindow, vtkOutputWindow);
  void DisplayText(const char* text) override
  {
    if (!threadCollector)
      this->Outside->DisplayText(text);
  }
  void DisplayErrorText(const char* text) override
  {
    threadCollector ? threadCollector->DisplayErrorText(text) : this->Outside->DisplayErrorText(text);
  }
  void DisplayWarningText(const char* text) override
  {
    threadCollector ? threadCollector->DisplayWarningText(text) : this->Outside->DisplayWarningText(text);
  }
  void DisplayGenericWarningText(const char* text) override
  {
    threadCollector ? threadCollector->DisplayGenericWarningText(text) : this->Outside->DisplayGenericWarningText(text);
  }
  void DisplayDebugText(const char* text) override
  {
    if (!threadCollector)
      this->Outside->DisplayDebugText(text);
  }
  vtkSmartPointer<vtkOutputWindow> Outside;
};
vtkStandardNewMacro(RoutingOutputWindow);

void InstallRoutingOutputWindow()
{
  static std::once_flag installed;
  std::call_once(installed, [] {
    auto router = vtkSmartPointer<RoutingOutputWindow>::New();
    router->Outside = vtkOutputWindow::GetInstance();
    vtkOutputWindow::SetInstance(router);
  });
}

/// "ERROR: In file, line 12\nvtkXReader (0x...): message\n\n" -> "message"; also
/// "Generic Warning: In file, line 12\nmessage".
std::string WithoutPrefix(std::string message)
{
  while (!message.empty() && (message.back() == '\n' || message.back() == ' '))
    message.pop_back();
  const auto colon = message.find("): ");
  if (colon != std::string::npos)
    message = message.substr(colon + 3);
  else if (message.find(": In ") != std::string::npos && message.find('\n') != std::string::npos)
    message = message.substr(message.find('\n') + 1);
  std::replace(message.begin(), message.end(), '\n', ' ');
  return message;
}

} // namespace

namespace meshseg {

void SilenceToolkitLogging() { vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF); }

VTKMessageCapture::VTKMessageCapture()
  : Collector(vtkSmartPointer<CollectingOutputWindow>::New())
{
  InstallRoutingOutputWindow();
  this->Outer = threadCollector;
  threadCollector = static_cast<CollectingOutputWindow*>(this->Collector.Get());
}

VTKMessageCapture::~VTKMessageCapture()
{
  threadCollector = static_cast<CollectingOutputWindow*>(this->Outer);
}

bool VTKMessageCapture::HasError() const
{
  return !static_cast<CollectingOutputWindow*>(this->Collector.Get())->FirstError.empty();
}

std::string VTKMessageCapture::FirstMessage() const
{
  const auto* collector = static_cast<CollectingOutputWindow*>(this->Collector.Get());
  return WithoutPrefix(collector->FirstError.empty() ? collector->FirstWarning : collector->FirstError);
}

} // namespace meshseg
