#pragma once
// Editing in the 3D view: marking (sec. 5.4.5, figure 5.12: a click on a triangle marks it,
// shift+click marks more, a second click unmarks; i+click marks the vertex to interpolate, shown
// white), the marked triangles highlighted yellow, the deformation area's vertices shown while a
// centre is chosen or a drag runs, and the transformations by right drag (sec. 5.4.2) on the
// plane through the mesh centre facing the camera. A left drag still rotates the camera: only a
// click (press and release within a few pixels) marks.

#include "MeshSegWidgetsExport.h"

#include <vtkSmartPointer.h>

#include <QObject>
#include <QPoint>

#include <functional>
#include <vector>

class QWidget;
class qMeshSegEditSettings;
class vtkActor;
class vtkCellPicker;
class vtkRenderer;
class vtkSlicerMeshSegmentationLogic;

class MESHSEGWIDGETS_EXPORT qMeshSegThreeDEditor : public QObject
{
  Q_OBJECT
public:
  /// Flat (unlit) colour of the marked triangles; tests look for it in screenshots.
  static constexpr double MarkColour[3] = { 1.0, 1.0, 0.0 };
  qMeshSegThreeDEditor(vtkSlicerMeshSegmentationLogic* logic, qMeshSegEditSettings* settings, QWidget* eventWidget,
                       vtkRenderer* renderer, std::function<void()> renderNow, QObject* parent = nullptr);
  ~qMeshSegThreeDEditor() override;

  /// Rebuild the highlights from the marks, the area and the active mesh (no render).
  void refresh();
  void setArea(const std::vector<int>& vertices);
  void setEnabled(bool enabled);
  /// The face and vertex under a widget pixel on the active mesh (-1 when none).
  bool pick(const QPoint& pixel, int& face, int& vertex) const;

signals:
  void meshMoved();
  void operationFinished(const QString& label);
  void message(const QString& text, bool error);

protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

private:
  bool pointOnViewPlane(const QPoint& pixel, double world[3], double normal[3]) const;

  vtkSlicerMeshSegmentationLogic* Logic;
  qMeshSegEditSettings* Settings;
  QWidget* EventWidget;
  vtkRenderer* Renderer;
  std::function<void()> RenderNow;
  vtkSmartPointer<vtkCellPicker> Picker;
  vtkSmartPointer<vtkActor> MarkedFaces, InterpolationVertex, AreaVertices;
  std::vector<int> Area;
  bool Enabled = true;
  bool HoldingI = false;
  bool Transforming = false;
  QPoint LeftPress;
  bool LeftDown = false;
  double TransformNormal[3] = { 0, 0, 1 };
  double TransformCentre[3] = { 0, 0, 0 };
};
