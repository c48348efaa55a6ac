#include "MeshSegVTKMessageCapture.h"

#include <algorithm>
#include <cstring>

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
  : Previous(vtkOutputWindow::GetInstance()), Collector(vtkSmartPointer<CollectingOutputWindow>::New())
{
  vtkOutputWindow::SetInstance(this->Collector);
}

VTKMessageCapture::~VTKMessageCapture()
{
  vtkOutputWindow::SetInstance(this->Previous);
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
