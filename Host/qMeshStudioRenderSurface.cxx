#include "qMeshStudioRenderSurface.h"

#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QPoint>
#include <QTimer>
#include <QVTKOpenGLStereoWidget.h>

#include <vtkGenericOpenGLRenderWindow.h>

namespace {

/// Whether OpenGL here is a software rasteriser (Mesa's llvmpipe or softpipe, as on most remote
/// desktops and virtual machines, or Windows' GDI renderer), asked once of a context of Qt's.
bool SoftwareOpenGL()
{
  static const bool software = [] {
    QOffscreenSurface surface;
    surface.create();
    QOpenGLContext context;
    if (!context.create() || !context.makeCurrent(&surface))
      return false;
    const auto* renderer = reinterpret_cast<const char*>(context.functions()->glGetString(GL_RENDERER));
    const QString name = QString::fromLatin1(renderer ? renderer : "").toLower();
    context.doneCurrent();
    return name.contains("llvmpipe") || name.contains("softpipe") || name.contains("software") ||
      name.contains("gdi generic");
  }();
  return software;
}

} // namespace

qMeshStudioRenderSurface::qMeshStudioRenderSurface(QWidget* widgetParent, QObject* parent)
  : QObject(parent)
{
  this->Widget = new QVTKOpenGLStereoWidget(widgetParent);
  this->Widget->setMinimumSize(160, 120);
  this->Widget->setFocusPolicy(Qt::StrongFocus);
  this->Window = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  // VTK's default of 8 samples per pixel costs a software rasteriser 8 times the fill: at 800 x
  // 600 under llvmpipe a slice view's render took 18.4 ms with them and 3.7 ms without (FXAA
  // instead: 15.5 ms); hardware keeps them (docs/performance.md).
  if (SoftwareOpenGL())
    this->Window->SetMultiSamples(0);
  this->Widget->setRenderWindow(this->Window);
  this->Renderer = vtkSmartPointer<vtkRenderer>::New();
  this->Window->AddRenderer(this->Renderer);
  this->Timer = new QTimer(this);
  this->Timer->setSingleShot(true);
  this->Timer->setInterval(100); // coalesced renders: at most 10 per second, never a backlog
  connect(this->Timer, &QTimer::timeout, this, &qMeshStudioRenderSurface::renderNow);
}

qMeshStudioRenderSurface::~qMeshStudioRenderSurface() = default;

void qMeshStudioRenderSurface::renderNow()
{
  this->Timer->stop();
  if (this->BeforeRender)
    this->BeforeRender();
  ++this->Renders;
  this->Window->Render();
}

void qMeshStudioRenderSurface::scheduleRender()
{
  if (!this->Timer->isActive())
    this->Timer->start();
}

QPointF qMeshStudioRenderSurface::worldToDisplay(const double world[3]) const
{
  this->Renderer->SetWorldPoint(world[0], world[1], world[2], 1.0);
  this->Renderer->WorldToDisplay();
  double display[3];
  this->Renderer->GetDisplayPoint(display);
  const double ratio = this->Widget->devicePixelRatioF();
  return QPointF(display[0] / ratio, this->Widget->height() - display[1] / ratio);
}

void qMeshStudioRenderSurface::displayRay(const QPoint& pixel, double nearPoint[3], double farPoint[3]) const
{
  const double ratio = this->Widget->devicePixelRatioF();
  const double x = pixel.x() * ratio, y = (this->Widget->height() - pixel.y()) * ratio;
  double* ends[2] = { nearPoint, farPoint };
  for (int e = 0; e < 2; ++e)
  {
    double world[4];
    this->Renderer->SetDisplayPoint(x, y, e);
    this->Renderer->DisplayToWorld();
    this->Renderer->GetWorldPoint(world);
    for (int i = 0; i < 3; ++i)
      ends[e][i] = world[i] / world[3];
  }
}
