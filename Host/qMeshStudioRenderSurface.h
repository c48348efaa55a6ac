#pragma once
// One render area of MeshStudio, owned by a slice view or the 3D view: the VTK widget, its
// render window and renderer; renders now or coalesced (at most one per 100 ms, never a
// backlog); and the mapping between world points (mm) and widget pixels (Qt coordinates).

#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <QObject>
#include <QPointF>

#include <functional>

class QPoint;
class QTimer;
class QVTKOpenGLStereoWidget;
class QWidget;
class vtkGenericOpenGLRenderWindow;

class qMeshStudioRenderSurface : public QObject
{
  Q_OBJECT
public:
  qMeshStudioRenderSurface(QWidget* widgetParent, QObject* parent);
  ~qMeshStudioRenderSurface() override;

  QVTKOpenGLStereoWidget* widget() const { return this->Widget; }
  vtkRenderer* renderer() const { return this->Renderer; }
  /// Runs before every render, e.g. to bring lazily updated data up to date.
  void setBeforeRender(std::function<void()> beforeRender) { this->BeforeRender = std::move(beforeRender); }
  void renderNow();
  void scheduleRender();
  int renderCount() const { return this->Renders; }
  QPointF worldToDisplay(const double world[3]) const;
  /// The world points under a widget pixel on the near and the far clipping plane.
  void displayRay(const QPoint& pixel, double nearPoint[3], double farPoint[3]) const;

private:
  QVTKOpenGLStereoWidget* Widget;
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> Window;
  vtkSmartPointer<vtkRenderer> Renderer;
  QTimer* Timer;
  std::function<void()> BeforeRender;
  int Renders = 0;
};
