#pragma once
// Helpers of the GUI tests: synthetic events, the pixels a view rendered, and the meshes' points.

#include "qMeshStudioModuleInterface.h"
#include "vtkMRMLMeshNode.h"

#include <QApplication>
#include <QImage>
#include <QMouseEvent>
#include <QTest>
#include <QVTKOpenGLStereoWidget.h>
#include <QWheelEvent>
#include <QWidget>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkWindowToImageFilter.h>

#include <cmath>
#include <cstring>
#include <vector>

namespace meshseg_gui_test {

/// Waits as a user waits for the progress bar to go: until no task (an operation, a file read,
/// Sticky Edges' edge detection) runs. False when one still runs after \p milliseconds.
template <typename Window>
bool WaitUntilIdle(Window* window, int milliseconds = 30000)
{
  QTest::qWait(50); // a task is started from the event loop after the change that needs it
  return QTest::qWaitFor([window] { return !window->isTaskRunning(); }, milliseconds);
}

inline std::vector<meshseg::SurfaceMesh::Point> Points(const vtkMRMLMeshNode* node)
{
  std::vector<meshseg::SurfaceMesh::Point> points;
  for (const auto vh : node->GetMesh().vertices())
    points.push_back(node->GetMesh().point(vh));
  return points;
}

inline double MaxDifference(const std::vector<meshseg::SurfaceMesh::Point>& a, const std::vector<meshseg::SurfaceMesh::Point>& b)
{
  if (a.size() != b.size())
    return INFINITY;
  double worst = 0.0;
  for (size_t i = 0; i < a.size(); ++i)
    worst = std::max(worst, (a[i] - b[i]).norm());
  return worst;
}

inline void SendMove(QWidget* widget, const QPoint& pos, Qt::MouseButtons buttons, Qt::KeyboardModifiers modifiers = Qt::NoModifier)
{
  QMouseEvent move(QEvent::MouseMove, pos, widget->mapToGlobal(pos), Qt::NoButton, buttons, modifiers);
  QApplication::sendEvent(widget, &move);
}

inline void SendWheel(QWidget* widget, const QPoint& pos, int steps, Qt::KeyboardModifiers modifiers)
{
  QWheelEvent wheel(QPointF(pos), QPointF(widget->mapToGlobal(pos)), QPoint(), QPoint(0, 120 * steps), Qt::NoButton,
                    modifiers, Qt::NoScrollPhase, false);
  QApplication::sendEvent(widget, &wheel);
}

/// The view's last rendered frame.
inline QImage Grab(qMeshStudioView* view)
{
  vtkRenderWindow* window = view->renderWidget()->renderWindow();
  vtkNew<vtkWindowToImageFilter> capture;
  capture->SetInput(window);
  capture->ReadFrontBufferOff();
  capture->SetInputBufferTypeToRGB();
  capture->Update();
  vtkImageData* image = capture->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  QImage result(dims[0], dims[1], QImage::Format_RGB888);
  const auto* pixels = static_cast<const unsigned char*>(image->GetScalarPointer());
  for (int y = 0; y < dims[1]; ++y)
    std::memcpy(result.scanLine(dims[1] - 1 - y), pixels + 3 * size_t(y) * dims[0], 3 * size_t(dims[0]));
  return result;
}

/// Pixels within a tolerance of an overlay colour.
inline int CountColour(const QImage& image, const double rgb[3], int tolerance = 40, QRect region = QRect())
{
  if (region.isNull())
    region = image.rect();
  int count = 0;
  for (int y = region.top(); y <= region.bottom(); ++y)
    for (int x = region.left(); x <= region.right(); ++x)
    {
      if (!image.rect().contains(x, y))
        continue;
      const QColor c = image.pixelColor(x, y);
      if (std::abs(c.red() - 255 * rgb[0]) <= tolerance && std::abs(c.green() - 255 * rgb[1]) <= tolerance &&
          std::abs(c.blue() - 255 * rgb[2]) <= tolerance)
        ++count;
    }
  return count;
}

template <typename T>
T* FindButton(QWidget* root, const QString& text)
{
  for (T* button : root->findChildren<T*>())
    if (button->text() == text)
      return button;
  return nullptr;
}

} // namespace meshseg_gui_test
