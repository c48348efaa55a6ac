#pragma once
// The optimisation area of the Mesh Segmentation panel (figure 5.6, area 3; sec. 5.4.5): Smooth
// (method, iterations), Decimate (visual-importance threshold), Subdivide (the marked triangles,
// or the whole-mesh criterion of sec. 4.15.3 when none are marked) and Interpolate (the i-marked
// vertex from the marked triangles' vertices). It shows the marks of a qMeshSegEditSettings and
// asks for the operations with signals; the panel runs them.

#include "MeshSegWidgetsExport.h"

#include "MeshSegSmoothing.h"

#include <QWidget>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSpinBox;
class qMeshSegEditSettings;

class MESHSEGWIDGETS_EXPORT qMeshSegOptimisationWidget : public QWidget
{
  Q_OBJECT
public:
  explicit qMeshSegOptimisationWidget(qMeshSegEditSettings* settings, QWidget* parent = nullptr);

  QPushButton* smoothButton() const { return this->SmoothButton; }
  QPushButton* decimateButton() const { return this->DecimateButton; }
  QPushButton* subdivideButton() const { return this->SubdivideButton; }
  QPushButton* interpolateButton() const { return this->InterpolateButton; }

signals:
  void smoothRequested(meshseg::SmoothingMethod method, int iterations);
  void decimateRequested(double threshold);
  /// With the marked faces, or all of the mesh by the criterion when none are marked.
  void subdivideRequested();
  void interpolateRequested();

private slots:
  void updateFromSettings();

private:
  qMeshSegEditSettings* Settings;
  QComboBox* SmoothMethod;
  QSpinBox* Iterations;
  QDoubleSpinBox* Threshold;
  QPushButton* SmoothButton;
  QPushButton* DecimateButton;
  QPushButton* SubdivideButton;
  QPushButton* InterpolateButton;
  QPushButton* ClearMarksButton;
  QLabel* MarksLabel;
};
