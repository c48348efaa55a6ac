#pragma once
// The Transform/Deform area of the Mesh Segmentation panel (figure 5.6, area 2): the kernel size
// slider (mm) and its Auto (the kernel follows the mesh's size), the transformation and deformation modes, the attenuation function, Sticky Edges
// and the automatic smoothing after a drop. It edits a qMeshSegEditSettings and follows it (the
// kernel size also changes with shift+wheel in a slice view). Below them the 4D buttons of
// figure 5.6 (sec. 5.4.4): Set Mesh..., Prop. Start, Prop. End and Weight Deform, enabled for a
// 4D data set; the panel performs what they ask for.

#include "MeshSegWidgetsExport.h"
#include "qMeshSegEditSettings.h"

#include <QWidget>

#include <map>

class QAbstractButton;
class QPushButton;
class QButtonGroup;
class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QSlider;
class QVBoxLayout;

class MESHSEGWIDGETS_EXPORT qMeshSegTransformDeformWidget : public QWidget
{
  Q_OBJECT
public:
  explicit qMeshSegTransformDeformWidget(qMeshSegEditSettings* settings, QWidget* parent = nullptr);

  QSlider* kernelSlider() const { return this->KernelSlider; }
  QDoubleSpinBox* kernelSpinBox() const { return this->KernelSpinBox; }
  QCheckBox* kernelAutoCheckBox() const { return this->KernelAutoBox; }
  QAbstractButton* modeButton(qMeshSegEditSettings::Mode mode) const;
  QComboBox* attenuationComboBox() const { return this->AttenuationBox; }
  QCheckBox* stickyEdgesCheckBox() const { return this->StickyBox; }
  QPushButton* setMeshButton() const { return this->SetMeshButton; }
  QPushButton* propagationStartButton() const { return this->PropStartButton; }
  QPushButton* propagationEndButton() const { return this->PropEndButton; }
  QPushButton* trackMeshButton() const { return this->TrackMeshButton; }
  QCheckBox* weightDeformCheckBox() const { return this->WeightDeformBox; }
  bool weightDeform() const;
  /// The 4D buttons work on a 4D data set only; Track Mesh on a time series only.
  void setFourDEnabled(bool enabled, bool timeSeries = false);
  /// Prop. Start was pressed and Prop. End not yet: operations are being recorded.
  void setRecording(bool recording);

signals:
  void setMeshRequested();
  void propagationStartRequested();
  void propagationEndRequested();
  void trackMeshRequested();

public slots:
  /// Re-read the settings (guarded against re-entry through the widgets' signals).
  void updateFromSettings();

private:
  qMeshSegEditSettings* Settings;
  QSlider* KernelSlider;
  QDoubleSpinBox* KernelSpinBox;
  QCheckBox* KernelAutoBox;
  QButtonGroup* Modes;
  std::map<qMeshSegEditSettings::Mode, QAbstractButton*> ModeButtons;
  QComboBox* AttenuationBox;
  QCheckBox* StickyBox;
  QCheckBox* AutoSmoothBox;
  QPushButton* SetMeshButton;
  QPushButton* PropStartButton;
  QPushButton* PropEndButton;
  QPushButton* TrackMeshButton;
  QCheckBox* WeightDeformBox;
  bool FourD = false, TimeSeries = false, Recording = false;
  bool Updating = false;
};
