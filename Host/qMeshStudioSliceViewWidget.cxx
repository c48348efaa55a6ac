#include "qMeshStudioSliceViewWidget.h"

#include "qMeshStudioVolumeDisplay.h"
#include "vtkMRMLMeshSegVolumeNode.h"

#include <QLabel>
#include <QMouseEvent>
#include <QSlider>
#include <QVBoxLayout>
#include <QHBoxLayout>
#include <QVTKOpenGLStereoWidget.h>
#include <QWheelEvent>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkImageProperty.h>
#include <vtkImageSlice.h>
#include <vtkImageSliceMapper.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cmath>

namespace {

using Vector3 = vtkMRMLMeshSegVolumeNode::Vector3;

Vector3 Column(const vtkMRMLMeshSegVolumeNode::Matrix3& m, int c) { return { m[0][c], m[1][c], m[2][c] }; }
double Dot(const Vector3& a, const Vector3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
int Dominant(const Vector3& v)
{
  int best = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(v[i]) > std::abs(v[best]))
      best = i;
  return best;
}

} // namespace

qMeshStudioSliceViewWidget::qMeshStudioSliceViewWidget(int axis, QWidget* parent)
  : qMeshStudioSliceView(parent)
  , Axis(axis)
{
  this->Container = new QWidget(parent);
  auto* layout = new QVBoxLayout(this->Container);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(2);
  auto* header = new QHBoxLayout;
  this->TitleLabel = new QLabel(this->Container);
  this->TitleLabel->setStyleSheet("font-weight: bold");
  this->PositionLabel = new QLabel(this->Container);
  this->PositionLabel->setToolTip("The slice: index / last index, and its position along the view's normal in mm");
  header->addWidget(this->TitleLabel);
  header->addStretch();
  header->addWidget(this->PositionLabel);
  layout->addLayout(header);

  this->Surface = new qMeshStudioRenderSurface(this->Container, this);
  this->renderer()->SetBackground(0, 0, 0);
  this->renderer()->GetActiveCamera()->ParallelProjectionOn();
  // The view's interaction is ours (eventFilter) and the modules'; VTK's styles stay out of it.
  this->renderWidget()->renderWindow()->GetInteractor()->SetInteractorStyle(nullptr);
  this->renderWidget()->installEventFilter(this);
  this->renderWidget()->setMouseTracking(true); // the status line follows the mouse
  layout->addWidget(this->renderWidget(), 1);

  this->Slider = new QSlider(Qt::Horizontal, this->Container);
  this->Slider->setToolTip("Slice (also ctrl + mouse wheel in the view)");
  this->Slider->setEnabled(false);
  layout->addWidget(this->Slider);
  connect(this->Slider, &QSlider::valueChanged, this, &qMeshStudioSliceViewWidget::setSliceIndex);

  this->Mapper = vtkSmartPointer<vtkImageSliceMapper>::New();
  this->Mapper->SetOrientation(axis);
  this->Slice = vtkSmartPointer<vtkImageSlice>::New();
  this->Slice->SetMapper(this->Mapper);
  this->Slice->VisibilityOff();
  this->renderer()->AddViewProp(this->Slice);

  this->Crosshair = vtkSmartPointer<vtkActor>::New();
  vtkNew<vtkPolyDataMapper> crosshairMapper;
  vtkNew<vtkPolyData> empty;
  crosshairMapper->SetInputData(empty);
  this->Crosshair->SetMapper(crosshairMapper);
  this->Crosshair->GetProperty()->SetColor(CrosshairColour[0], CrosshairColour[1], CrosshairColour[2]);
  this->Crosshair->GetProperty()->SetLineWidth(2.0f);
  this->Crosshair->GetProperty()->LightingOff();
  this->Crosshair->PickableOff();
  this->Crosshair->VisibilityOff();
  this->renderer()->AddActor(this->Crosshair);
  this->TitleLabel->setText(this->title());
}

qMeshStudioSliceViewWidget::~qMeshStudioSliceViewWidget() = default;

QString qMeshStudioSliceViewWidget::title() const
{
  static const char* names[3] = { "Sagittal", "Coronal", "Axial" };
  int lps = this->Axis;
  if (this->Display)
    lps = Dominant(Column(this->Display->volume()->GetDirection(), this->Axis));
  return QString("%1 (axis %2)").arg(names[lps]).arg(QChar("IJK"[this->Axis]));
}

void qMeshStudioSliceViewWidget::setVolume(qMeshStudioVolumeDisplay* display)
{
  const bool sameGrid = display && this->Display &&
                        display->volume()->HasSameGeometry(this->Display->volume());
  this->Display = display;
  this->TitleLabel->setText(this->title());
  if (!display)
  {
    this->Slice->VisibilityOff();
    this->hideCrosshair();
    this->Slider->setEnabled(false);
    this->updatePositionLabel();
    this->scheduleRender();
    return;
  }
  this->Mapper->SetInputData(display->image());
  this->Slice->SetUserMatrix(display->imageToWorld());
  this->Slice->SetProperty(display->property());
  this->Slice->VisibilityOn();
  const int last = static_cast<int>(display->volume()->GetDimensions()[this->Axis]) - 1;
  {
    const QSignalBlocker blocker(this->Slider);
    this->Slider->setRange(0, last);
    this->Slider->setEnabled(true);
  }
  if (!sameGrid)
  {
    this->Index = -1;
    this->setSliceIndex(last / 2);
    this->resetCamera();
  }
  else
  {
    const int index = std::clamp(this->Index, 0, last);
    this->Index = -1;
    this->setSliceIndex(index);
  }
}

void qMeshStudioSliceViewWidget::setSliceIndex(int index)
{
  if (!this->Display)
    return;
  const int last = static_cast<int>(this->Display->volume()->GetDimensions()[this->Axis]) - 1;
  index = std::clamp(index, 0, last);
  if (index == this->Index)
    return;
  this->Index = index;
  this->Mapper->SetSliceNumber(index);
  {
    const QSignalBlocker blocker(this->Slider);
    this->Slider->setValue(index);
  }
  this->placeCamera(true);
  this->updatePositionLabel();
  this->updateCrosshair();
  emit this->sliceIndexChanged(index);
  this->renderNow();
}

void qMeshStudioSliceViewWidget::setCrosshair(const double world[3])
{
  this->HasCrosshair = true;
  std::copy(world, world + 3, this->CrosshairPoint);
  this->updateCrosshair();
  this->scheduleRender();
}

void qMeshStudioSliceViewWidget::hideCrosshair()
{
  this->HasCrosshair = false;
  this->Crosshair->VisibilityOff();
  this->scheduleRender();
}

bool qMeshStudioSliceViewWidget::isCrosshairVisible() const
{
  return this->Crosshair->GetVisibility() != 0;
}

void qMeshStudioSliceViewWidget::updateCrosshair()
{
  if (!this->HasCrosshair || !this->Display)
  {
    this->Crosshair->VisibilityOff();
    return;
  }
  // Two lines across the volume along its in-plane axes, through the point, on this slice,
  // nudged a tenth of a voxel towards the camera (as the module's overlays are).
  const vtkMRMLMeshSegVolumeNode* volume = this->Display->volume();
  const auto dims = volume->GetDimensions();
  Vector3 at = volume->PhysicalToIndex({ this->CrosshairPoint[0], this->CrosshairPoint[1], this->CrosshairPoint[2] });
  double towards[3];
  this->renderer()->GetActiveCamera()->GetDirectionOfProjection(towards);
  const double facing = Dot(Column(volume->GetDirection(), this->Axis), { towards[0], towards[1], towards[2] });
  at[this->Axis] = this->Index - (facing >= 0 ? 0.1 : -0.1);
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  for (int a = 0; a < 3; ++a)
  {
    if (a == this->Axis)
      continue;
    Vector3 from = at, to = at;
    from[a] = -0.5;
    to[a] = dims[a] - 0.5;
    const Vector3 p = volume->IndexToPhysical(from), q = volume->IndexToPhysical(to);
    lines->InsertNextCell(2);
    lines->InsertCellPoint(points->InsertNextPoint(p.data()));
    lines->InsertCellPoint(points->InsertNextPoint(q.data()));
  }
  vtkNew<vtkPolyData> data;
  data->SetPoints(points);
  data->SetLines(lines);
  vtkPolyDataMapper::SafeDownCast(this->Crosshair->GetMapper())->SetInputData(data);
  this->Crosshair->VisibilityOn();
}

void qMeshStudioSliceViewWidget::updatePositionLabel()
{
  if (!this->Display)
  {
    this->PositionLabel->setText("no volume");
    return;
  }
  const vtkMRMLMeshSegVolumeNode* volume = this->Display->volume();
  Vector3 index{ 0, 0, 0 };
  index[this->Axis] = this->Index;
  const Vector3 p = volume->IndexToPhysical(index);
  const Vector3 n = Column(volume->GetDirection(), this->Axis);
  const int last = static_cast<int>(volume->GetDimensions()[this->Axis]) - 1;
  this->PositionLabel->setText(QString("%1 = %2 / %3   %4 mm")
                                 .arg(QChar("ijk"[this->Axis]))
                                 .arg(this->Index)
                                 .arg(last)
                                 .arg(Dot(n, p), 0, 'f', 2));
}

void qMeshStudioSliceViewWidget::placeCamera(bool keepZoom)
{
  if (!this->Display)
    return;
  const vtkMRMLMeshSegVolumeNode* volume = this->Display->volume();
  const auto dims = volume->GetDimensions();
  const auto spacing = volume->GetSpacing();
  const auto direction = volume->GetDirection();
  const Vector3 n = Column(direction, this->Axis);
  // Radiological convention: axial seen from the feet, coronal from the front, sagittal from the
  // patient's left (LPS: look along +z, +y, -x; up -y, +z, +z).
  const int lps = Dominant(n);
  Vector3 look{ 0, 0, 0 }, up{ 0, 0, 0 };
  look[lps] = lps == 0 ? -1.0 : 1.0;
  up[lps == 2 ? 1 : 2] = lps == 2 ? -1.0 : 1.0;
  const double sign = Dot(n, look) >= 0 ? 1.0 : -1.0;
  Vector3 viewDir{ sign * n[0], sign * n[1], sign * n[2] };
  const double upAlong = Dot(up, viewDir);
  Vector3 viewUp{ up[0] - upAlong * viewDir[0], up[1] - upAlong * viewDir[1], up[2] - upAlong * viewDir[2] };

  Vector3 centreIndex{ 0.5 * (dims[0] - 1.0), 0.5 * (dims[1] - 1.0), 0.5 * (dims[2] - 1.0) };
  centreIndex[this->Axis] = this->Index;
  const Vector3 focal = volume->IndexToPhysical(centreIndex);
  vtkCamera* camera = this->renderer()->GetActiveCamera();
  double extent = 0.0;
  for (int a = 0; a < 3; ++a)
    if (a != this->Axis)
      extent = std::max(extent, dims[a] * spacing[a]);
  const double distance = 4.0 * extent + 100.0;
  if (keepZoom && camera->GetParallelScale() > 0)
  {
    // Keep the pan and zoom: move the focal point onto the new slice only.
    double f[3];
    camera->GetFocalPoint(f);
    const double along = Dot(n, { f[0] - focal[0], f[1] - focal[1], f[2] - focal[2] });
    const double fp[3] = { f[0] - along * n[0], f[1] - along * n[1], f[2] - along * n[2] };
    camera->SetFocalPoint(fp);
    camera->SetPosition(fp[0] - distance * viewDir[0], fp[1] - distance * viewDir[1], fp[2] - distance * viewDir[2]);
  }
  else
  {
    camera->SetFocalPoint(focal[0], focal[1], focal[2]);
    camera->SetPosition(focal[0] - distance * viewDir[0], focal[1] - distance * viewDir[1], focal[2] - distance * viewDir[2]);
    camera->SetParallelScale(0.55 * extent);
  }
  camera->SetViewUp(viewUp[0], viewUp[1], viewUp[2]);
  camera->SetClippingRange(0.5 * distance, 1.5 * distance);
}

void qMeshStudioSliceViewWidget::resetCamera()
{
  this->placeCamera(false);
  this->scheduleRender();
}

bool qMeshStudioSliceViewWidget::displayToSlice(const QPoint& pixel, double world[3]) const
{
  if (!this->Display)
    return false;
  double ends[2][3];
  this->Surface->displayRay(pixel, ends[0], ends[1]);
  const vtkMRMLMeshSegVolumeNode* volume = this->Display->volume();
  const Vector3 n = Column(volume->GetDirection(), this->Axis);
  Vector3 index{ 0, 0, 0 };
  index[this->Axis] = this->Index;
  const double offset = Dot(n, volume->IndexToPhysical(index));
  const Vector3 a{ ends[0][0], ends[0][1], ends[0][2] };
  const Vector3 ray{ ends[1][0] - a[0], ends[1][1] - a[1], ends[1][2] - a[2] };
  const double along = Dot(n, ray);
  if (std::abs(along) < 1e-12)
    return false;
  const double t = (offset - Dot(n, a)) / along;
  for (int i = 0; i < 3; ++i)
    world[i] = a[i] + t * ray[i];
  return true;
}

bool qMeshStudioSliceViewWidget::eventFilter(QObject* watched, QEvent* event)
{
  if (watched != this->renderWidget())
    return false;
  vtkCamera* camera = this->renderer()->GetActiveCamera();
  switch (event->type())
  {
    case QEvent::Wheel:
    {
      auto* wheel = static_cast<QWheelEvent*>(event);
      const int steps = wheel->angleDelta().y() / 120;
      if (steps == 0)
        return true;
      if (wheel->modifiers() & Qt::ControlModifier)
        this->setSliceIndex(this->Index + steps);
      else if (!(wheel->modifiers() & Qt::ShiftModifier)) // shift+wheel belongs to the modules
      {
        camera->SetParallelScale(camera->GetParallelScale() * std::pow(0.9, steps));
        this->renderNow();
      }
      return true;
    }
    case QEvent::MouseButtonPress:
    {
      auto* mouse = static_cast<QMouseEvent*>(event);
      this->DragStart = mouse->pos();
      if (mouse->button() == Qt::MiddleButton && this->Display)
      {
        this->Dragging = Drag::WindowLevel;
        this->DragWindow = this->Display->property()->GetColorWindow();
        this->DragLevel = this->Display->property()->GetColorLevel();
      }
      else if (mouse->button() == Qt::LeftButton && (mouse->modifiers() & Qt::ControlModifier))
      {
        double world[3];
        if (this->displayToSlice(mouse->pos(), world))
          emit this->crosshairRequested(world[0], world[1], world[2]);
      }
      else if (mouse->button() == Qt::LeftButton)
        this->Dragging = Drag::Pan;
      return true;
    }
    case QEvent::MouseMove:
    {
      auto* mouse = static_cast<QMouseEvent*>(event);
      const QPoint delta = mouse->pos() - this->DragStart;
      double under[3];
      if (this->displayToSlice(mouse->pos(), under))
        emit this->cursorMoved(under[0], under[1], under[2]);
      if (this->Dragging == Drag::WindowLevel && this->Display)
      {
        // Right: wider window; down: higher level (as in ITK-SNAP and Slicer).
        const double range = std::max(this->Display->maximum() - this->Display->minimum(), 1e-6);
        const double scale = range / std::max(1, this->renderWidget()->height());
        this->Display->property()->SetColorWindow(std::max(1e-6, this->DragWindow + delta.x() * scale));
        this->Display->property()->SetColorLevel(this->DragLevel + delta.y() * scale);
        emit this->windowLevelChanged();
        this->renderNow();
      }
      else if (this->Dragging == Drag::Pan)
      {
        double a[3], b[3];
        if (this->displayToSlice(this->DragStart, a) && this->displayToSlice(mouse->pos(), b))
        {
          double f[3], p[3];
          camera->GetFocalPoint(f);
          camera->GetPosition(p);
          for (int i = 0; i < 3; ++i)
          {
            f[i] -= b[i] - a[i];
            p[i] -= b[i] - a[i];
          }
          camera->SetFocalPoint(f);
          camera->SetPosition(p);
          this->DragStart = mouse->pos();
          this->renderNow();
        }
      }
      return true;
    }
    case QEvent::MouseButtonRelease:
      this->Dragging = Drag::None;
      return true;
    case QEvent::MouseButtonDblClick:
      return true;
    case QEvent::Leave:
      emit this->cursorLeft();
      return false;
    case QEvent::KeyPress:
    {
      auto* key = static_cast<QKeyEvent*>(event);
      if (key->key() == Qt::Key_Up || key->key() == Qt::Key_PageUp)
        this->setSliceIndex(this->Index + 1);
      else if (key->key() == Qt::Key_Down || key->key() == Qt::Key_PageDown)
        this->setSliceIndex(this->Index - 1);
      else if (key->key() == Qt::Key_R && key->modifiers() == Qt::NoModifier)
        this->resetCamera();
      else
        return false; // e.g. left/right: the host switches volumes
      return true;
    }
    default:
      return false;
  }
}
