#include "qMeshSegEdgeDetectionWidget.h"

#include <QButtonGroup>
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QRadioButton>
#include <QSpinBox>
#include <QVBoxLayout>

namespace {
const char* const MethodNames[3] = { "canny", "log", "auto" };
}

qMeshSegEdgeDetectionWidget::qMeshSegEdgeDetectionWidget(QWidget* parent)
  : QWidget(parent)
{
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  auto* box = new QGroupBox("Edge detection", this);
  layout->addWidget(box);
  auto* boxLayout = new QVBoxLayout(box);
  auto* methods = new QHBoxLayout;
  this->Method = new QButtonGroup(this);
  const char* labels[3] = { "Canny", "LoG", "Auto" };
  const char* tips[3] = { "Canny's operator: gradient maxima with hysteresis thresholds T1 > T2 (sec. 4.4.1)",
                          "Marr-Hildreth: zero crossings of the Laplacian of the Gaussian (sec. 4.4.2)",
                          "Choose by the image noise: LoG for low noise, Canny for high (sec. 4.4.3)" };
  for (int m = 0; m < 3; ++m)
  {
    auto* button = new QRadioButton(labels[m], box);
    button->setToolTip(tips[m]);
    this->Method->addButton(button, m);
    methods->addWidget(button);
  }
  boxLayout->addLayout(methods);
  auto* form = new QFormLayout;
  this->KernelSize = new QSpinBox(box);
  this->KernelSize->setRange(3, 31);
  this->KernelSize->setSingleStep(2);
  this->KernelSize->setSuffix(" voxels");
  this->KernelSize->setToolTip("Size of the convolution kernel, odd (table 6.2: 7)");
  form->addRow("Kernel Size", this->KernelSize);
  this->Sigma = new QDoubleSpinBox(box);
  this->Sigma->setRange(0.1, 20.0);
  this->Sigma->setSingleStep(0.1);
  this->Sigma->setSuffix(" mm");
  this->Sigma->setToolTip("Standard deviation of the Gaussian smoothing (table 6.2: 2.3 mm)");
  form->addRow("Sigma", this->Sigma);
  this->ManualThresholds = new QCheckBox("Set the Canny thresholds", box);
  this->ManualThresholds->setToolTip("Off: T1 and T2 follow the image's intensity range");
  form->addRow(this->ManualThresholds);
  this->Canny1 = new QDoubleSpinBox(box);
  this->Canny1->setRange(0.0001, 1e6);
  this->Canny1->setDecimals(4);
  this->Canny1->setToolTip("Canny T1: gradient magnitude that starts an edge (intensity units per mm)");
  form->addRow("Canny1 (T1)", this->Canny1);
  this->Canny2 = new QDoubleSpinBox(box);
  this->Canny2->setRange(0.0001, 1e6);
  this->Canny2->setDecimals(4);
  this->Canny2->setToolTip("Canny T2 <= T1: gradient magnitude that continues an edge");
  form->addRow("Canny2 (T2)", this->Canny2);
  this->ZeroCrossing = new QDoubleSpinBox(box);
  this->ZeroCrossing->setRange(0.0, 1.0);
  this->ZeroCrossing->setDecimals(3);
  this->ZeroCrossing->setSingleStep(0.01);
  this->ZeroCrossing->setToolTip("LoG zero-crossing threshold: the jump across a zero crossing must exceed this "
                                 "fraction of the intensity range (table 6.2: 0.05)");
  form->addRow("Z.-C.-Threshold", this->ZeroCrossing);
  boxLayout->addLayout(form);
  auto* row = new QHBoxLayout;
  this->DetectButton = new QPushButton("Detect", box);
  this->DetectButton->setToolTip("Detect and classify the edges in the box of 1.5 x the mesh extent around the mesh "
                                 "(sec. 4.3 to 4.5); runs in the background, Cancel leaves the scene as it was");
  this->Overlay = new QCheckBox("Show edges", box);
  this->Overlay->setToolTip("Overlay the edge voxels on the slice views (figure 4.10)");
  this->ByClass = new QCheckBox("by class", box);
  this->ByClass->setToolTip("Colour the edge voxels by their edge class (sec. 4.5, figure 4.4)");
  row->addWidget(this->DetectButton);
  row->addWidget(this->Overlay);
  row->addWidget(this->ByClass);
  boxLayout->addLayout(row);
  this->Status = new QLabel("No edges yet", box);
  this->Status->setWordWrap(true);
  boxLayout->addWidget(this->Status);

  connect(this->DetectButton, &QPushButton::clicked, this, &qMeshSegEdgeDetectionWidget::detectRequested);
  connect(this->Method, QOverload<int>::of(&QButtonGroup::idClicked), this, [this](int) { this->updateEnabled(); });
  connect(this->ManualThresholds, &QCheckBox::toggled, this, [this](bool) { this->updateEnabled(); });
  auto overlay = [this](bool) { emit this->overlayChanged(this->Overlay->isChecked(), this->ByClass->isChecked()); };
  connect(this->Overlay, &QCheckBox::toggled, this, overlay);
  connect(this->ByClass, &QCheckBox::toggled, this, overlay);
  meshseg::EdgeDetectionSettings defaults;
  defaults.cannyUpper = 40.0;
  defaults.cannyLower = 20.0;
  this->setSettings(defaults);
  this->ManualThresholds->setChecked(false);
  this->updateEnabled();
}

meshseg::EdgeDetectionSettings qMeshSegEdgeDetectionWidget::settings() const
{
  meshseg::EdgeDetectionSettings s;
  s.method = MethodNames[std::max(0, this->Method->checkedId())];
  s.kernelSize = this->KernelSize->value();
  s.sigma = this->Sigma->value();
  s.zeroCrossingThreshold = this->ZeroCrossing->value();
  if (this->ManualThresholds->isChecked())
  {
    s.cannyUpper = this->Canny1->value();
    s.cannyLower = this->Canny2->value();
  }
  return s;
}

void qMeshSegEdgeDetectionWidget::setSettings(const meshseg::EdgeDetectionSettings& s)
{
  for (int m = 0; m < 3; ++m)
    if (s.method == MethodNames[m])
      this->Method->button(m)->setChecked(true);
  this->KernelSize->setValue(s.kernelSize);
  this->Sigma->setValue(s.sigma);
  this->ZeroCrossing->setValue(s.zeroCrossingThreshold);
  this->ManualThresholds->setChecked(s.cannyUpper.has_value());
  if (s.cannyUpper)
    this->Canny1->setValue(*s.cannyUpper);
  if (s.cannyLower)
    this->Canny2->setValue(*s.cannyLower);
  this->updateEnabled();
}

void qMeshSegEdgeDetectionWidget::setStatus(const QString& text)
{
  this->Status->setText(text);
}

void qMeshSegEdgeDetectionWidget::updateEnabled()
{
  const int method = this->Method->checkedId();
  const bool canny = method == 0 || method == 2, log = method == 1 || method == 2;
  this->ManualThresholds->setEnabled(canny);
  this->Canny1->setEnabled(canny && this->ManualThresholds->isChecked());
  this->Canny2->setEnabled(canny && this->ManualThresholds->isChecked());
  this->ZeroCrossing->setEnabled(log);
}
