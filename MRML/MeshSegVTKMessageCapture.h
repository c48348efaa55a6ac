#pragma once
// While an object of this class lives, VTK's error and warning messages are collected instead of
// printed, so that a failed read becomes one clear exception rather than a screen of pipeline
// messages. A capture collects the messages of its own thread only (captures on other threads
// run at the same time); an inner capture on the same thread takes them until it ends.

#include "MeshSegMRMLExport.h"

#include <vtkSmartPointer.h>

#include <string>

class vtkOutputWindow;

namespace meshseg {

/// Stops VTK's logger from printing its own coloured lines on stderr, so that VTK's messages only
/// reach the program through its output window (and so through VTKMessageCapture). The command
/// line, the Python module and MeshStudio call it once at start.
MESHSEGMRML_EXPORT void SilenceToolkitLogging();

class MESHSEGMRML_EXPORT VTKMessageCapture
{
public:
  VTKMessageCapture();
  ~VTKMessageCapture();
  VTKMessageCapture(const VTKMessageCapture&) = delete;
  VTKMessageCapture& operator=(const VTKMessageCapture&) = delete;

  /// The first error (or, when there was none, the first warning), without VTK's prefix.
  std::string FirstMessage() const;
  bool HasError() const;

private:
  vtkSmartPointer<vtkOutputWindow> Collector;
  vtkOutputWindow* Outer = nullptr; // the thread's enclosing capture's collector, or none
};

} // namespace meshseg
