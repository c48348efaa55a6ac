#pragma once
// The edge-detection area of the Mesh Segmentation panel (figure 5.6, area 4; sec. 4.4): Canny,
// LoG (Marr-Hildreth) or Auto (the noise estimate chooses, sec. 4.4.3), Kernel Size, Sigma, the
// Canny thresholds T1 and T2 (automatic unless set), the zero-crossing threshold, Detect, and
// the overlay of the edge voxels in the slice views (figure 4.10), optionally by class (4.4).

#include "MeshSegWidgetsExport.h"

#include "MeshSegEdgeDetection.h"

#include <QWidget>

class QButtonGroup;
class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSpinBox;

class MESHSEGWIDGETS_EXPORT qMeshSegEdgeDetectionWidget : public QWidget
{
  Q_OBJECT
public:
  explicit qMeshSegEdgeDetectionWidget(QWidget* parent = nullptr);

  /// The settings as entered (validated by the logic when used).
  meshseg::EdgeDetectionSettings settings() const;
  void setSettings(const meshseg::EdgeDetectionSettings& settings);
  QPushButton* detectButton() const { return this->DetectButton; }
  QCheckBox* overlayCheckBox() const { return this->Overlay; }
  QCheckBox* byClassCheckBox() const { return this->ByClass; }
  void setStatus(const QString& text);

signals:
  void detectRequested();
  void overlayChanged(bool visible, bool byClass);

private:
  void updateEnabled();
  QButtonGroup* Method;
  QSpinBox* KernelSize;
  QDoubleSpinBox* Sigma;
  QCheckBox* ManualThresholds;
  QDoubleSpinBox* Canny1;
  QDoubleSpinBox* Canny2;
  QDoubleSpinBox* ZeroCrossing;
  QPushButton* DetectButton;
  QCheckBox* Overlay;
  QCheckBox* ByClass;
  QLabel* Status;
};
