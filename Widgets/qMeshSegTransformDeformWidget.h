#pragma once
// The Transform/Deform area of the Mesh Segmentation panel (figure 5.6, area 2): the kernel size
// slider (mm), the transformation and deformation modes, the attenuation function, Sticky Edges
// and the automatic smoothing after a drop. It edits a qMeshSegEditSettings and follows it (the
// kernel size also changes with shift+wheel in a slice view). The 4D buttons of figure 5.6 go
// into fourDLayout() once their logic exists.

#include "MeshSegWidgetsExport.h"
#include "qMeshSegEditSettings.h"

#include <QWidget>

#include <map>

class QAbstractButton;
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
  QAbstractButton* modeButton(qMeshSegEditSettings::Mode mode) const;
  QComboBox* attenuationComboBox() const { return this->AttenuationBox; }
  QCheckBox* stickyEdgesCheckBox() const { return this->StickyBox; }
  QVBoxLayout* fourDLayout() const { return this->FourDLayout; }

public slots:
  /// Re-read the settings (guarded against re-entry through the widgets' signals).
  void updateFromSettings();

private:
  qMeshSegEditSettings* Settings;
  QSlider* KernelSlider;
  QDoubleSpinBox* KernelSpinBox;
  QButtonGroup* Modes;
  std::map<qMeshSegEditSettings::Mode, QAbstractButton*> ModeButtons;
  QComboBox* AttenuationBox;
  QCheckBox* StickyBox;
  QCheckBox* AutoSmoothBox;
  QVBoxLayout* FourDLayout;
  bool Updating = false;
};
