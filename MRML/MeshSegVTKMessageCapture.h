#pragma once
// While an object of this class lives, VTK's error and warning messages are collected instead of
// printed, so that a failed read becomes one clear exception rather than a screen of pipeline
// messages. Not thread-safe: VTK's output window is global.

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
  vtkSmartPointer<vtkOutputWindow> Previous;
  vtkSmartPointer<vtkOutputWindow> Collector;
};

} // namespace meshseg
