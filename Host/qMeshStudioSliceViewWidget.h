#pragma once
// A slice view of MeshStudio (sec. 5.2, figure 5.1): one of the three orthogonal slices of the
// displayed volume, seen as radiologists see it (axial from the feet, coronal from the front,
// sagittal from the patient's left), with a slider and ctrl+wheel for the slice, wheel to zoom,
// left drag to pan, middle drag for window/level, and the slice position in mm and as an index.
// It reports the point under the mouse (the window's status line) and draws the linked crosshair
// (ctrl + left click puts the other views on a point, as ITK-SNAP's crosshair does).

#include "qMeshStudioModuleInterface.h"
#include "qMeshStudioRenderSurface.h"

#include <vtkSmartPointer.h>

#include <QPoint>
#include <QPointer>

class QLabel;
class QSlider;
class QWidget;
class qMeshStudioVolumeDisplay;
class vtkActor;
class vtkImageSlice;
class vtkImageSliceMapper;

class qMeshStudioSliceViewWidget : public qMeshStudioSliceView
{
  Q_OBJECT
public:
  /// \p axis: the volume axis the view looks along (0, 1, 2).
  qMeshStudioSliceViewWidget(int axis, QWidget* parent);
  ~qMeshStudioSliceViewWidget() override;

  /// The whole view (title, render widget, slider) for the layout.
  QWidget* widget() const { return this->Container; }
  /// Show a volume (nullptr: none). Keeps the slice index when the new volume has the same grid.
  void setVolume(qMeshStudioVolumeDisplay* display);
  /// Fit the camera to the volume's slice.
  void resetCamera();
  /// "Axial", "Coronal" or "Sagittal" after the LPS axis closest to the view's normal.
  QString title() const;

  QVTKOpenGLStereoWidget* renderWidget() const override { return this->Surface->widget(); }
  vtkRenderer* renderer() const override { return this->Surface->renderer(); }
  void renderNow() override { this->Surface->renderNow(); }
  void scheduleRender() override { this->Surface->scheduleRender(); }
  QPointF worldToDisplay(const double world[3]) const override { return this->Surface->worldToDisplay(world); }
  int axis() const override { return this->Axis; }
  int sliceIndex() const override { return this->Index; }
  void setSliceIndex(int index) override;
  bool displayToSlice(const QPoint& pixel, double world[3]) const override;

  /// The linked crosshair through a world point (mm), drawn on the current slice along the
  /// volume's two in-plane axes; it follows the slice.
  void setCrosshair(const double world[3]);
  void hideCrosshair();
  bool isCrosshairVisible() const;
  /// Colour of the crosshair lines (RGB in [0, 1]).
  static constexpr double CrosshairColour[3] = { 0.35, 0.6, 1.0 };

  /// Renders so far (tests and benchmarks count them).
  int renderCount() const { return this->Surface->renderCount(); }

signals:
  /// A middle-button drag changed the volume's window or level.
  void windowLevelChanged();
  /// The mouse is over the slice at a world point (mm); cursorLeft when it leaves the view.
  void cursorMoved(double x, double y, double z);
  void cursorLeft();
  /// Ctrl + left click: the user asks for the crosshair (and the other views) at a world point.
  void crosshairRequested(double x, double y, double z);

protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

private:
  void updatePositionLabel();
  void placeCamera(bool keepZoom);
  void updateCrosshair();

  int Axis;
  int Index = 0;
  QWidget* Container;
  QLabel* TitleLabel;
  QLabel* PositionLabel;
  QSlider* Slider;
  qMeshStudioRenderSurface* Surface;
  vtkSmartPointer<vtkImageSliceMapper> Mapper;
  vtkSmartPointer<vtkImageSlice> Slice;
  vtkSmartPointer<vtkActor> Crosshair;
  bool HasCrosshair = false;
  double CrosshairPoint[3] = { 0, 0, 0 };
  qMeshStudioVolumeDisplay* Display = nullptr;
  enum class Drag { None, Pan, WindowLevel } Dragging = Drag::None;
  QPoint DragStart;
  double DragWindow = 1, DragLevel = 0;
};
