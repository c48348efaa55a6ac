#include "qMeshSegTransformDeformWidget.h"

#include <QButtonGroup>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QPushButton>
#include <QRadioButton>
#include <QSlider>
#include <QVBoxLayout>

#include <cmath>

namespace {
// The slider works in tenths of a millimetre.
constexpr double SliderStep = 0.1;
}

qMeshSegTransformDeformWidget::qMeshSegTransformDeformWidget(qMeshSegEditSettings* settings, QWidget* parent)
  : QWidget(parent)
  , Settings(settings)
{
  using Mode = qMeshSegEditSettings::Mode;
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  auto* box = new QGroupBox("Transform / Deform", this);
  layout->addWidget(box);
  auto* boxLayout = new QVBoxLayout(box);

  auto* kernelRow = new QHBoxLayout;
  this->KernelSlider = new QSlider(Qt::Horizontal, box);
  this->KernelSlider->setRange(static_cast<int>(qMeshSegEditSettings::MinimumKernelSize / SliderStep),
                               static_cast<int>(qMeshSegEditSettings::MaximumKernelSize / 2 / SliderStep));
  this->KernelSpinBox = new QDoubleSpinBox(box);
  this->KernelSpinBox->setRange(qMeshSegEditSettings::MinimumKernelSize, qMeshSegEditSettings::MaximumKernelSize);
  this->KernelSpinBox->setDecimals(1);
  this->KernelSpinBox->setSingleStep(0.5);
  this->KernelSpinBox->setSuffix(" mm");
  const QString kernelTip = "Kernel size k (mm): the deformation moves the vertices within edge-path distance k of "
                            "the deformation centre, attenuated with the distance (sec. 4.7, eq. 4.5). Also shift + "
                            "mouse wheel in a slice view.";
  this->KernelSlider->setToolTip(kernelTip);
  this->KernelSpinBox->setToolTip(kernelTip);
  this->KernelAutoBox = new QCheckBox("Auto", box);
  this->KernelAutoBox->setToolTip("The kernel follows the mesh's size (half its thickness scale 3V/A, a sphere's "
                                  "radius); setting a kernel turns this off");
  kernelRow->addWidget(this->KernelSlider, 1);
  kernelRow->addWidget(this->KernelSpinBox);
  kernelRow->addWidget(this->KernelAutoBox);
  auto* form = new QFormLayout;
  form->addRow("Kernel size", kernelRow);
  boxLayout->addLayout(form);

  this->Modes = new QButtonGroup(this);
  const struct
  {
    Mode mode;
    const char* text;
    const char* tip;
  } modes[] = {
    { Mode::Navigate, "Navigate", "The views only navigate; nothing is edited" },
    { Mode::Translate, "Translate", "Right drag in a view moves the whole mesh by the mouse motion (sec. 5.4.2)" },
    { Mode::Rotate, "Rotate", "Right drag rotates the mesh about its centre by the angle between the centre-to-press "
                              "and centre-to-mouse vectors (sec. 5.4.2)" },
    { Mode::Scale, "Scale", "Right drag scales the mesh about its centre: 1 + the largest coordinate difference of "
                            "the drag over the mesh extent along it (sec. 5.4.2)" },
    { Mode::SimpleDeformation, "Simple deformation",
      "Click on or near the pink cut in a slice view to set the deformation centre, right drag to deform: the "
      "area's vertices move along the drag vector, attenuated (sec. 4.7.1)" },
    { Mode::NormalsDeformation, "Deformation using the normals",
      "As the simple deformation, but each vertex moves along its normal turned by the drag's angle (sec. 4.7.2, "
      "eq. 4.3): the outline keeps its shape" },
  };
  auto* modeGrid = new QVBoxLayout;
  for (const auto& m : modes)
  {
    auto* button = new QRadioButton(m.text, box);
    button->setToolTip(m.tip);
    this->Modes->addButton(button, static_cast<int>(m.mode));
    this->ModeButtons[m.mode] = button;
    modeGrid->addWidget(button);
  }
  boxLayout->addLayout(modeGrid);

  auto* options = new QFormLayout;
  this->AttenuationBox = new QComboBox(box);
  this->AttenuationBox->addItem("Gaussian", "gauss");
  this->AttenuationBox->addItem("Cubic", "cubic");
  this->AttenuationBox->setToolTip("How the motion falls off with the distance from the centre: Gaussian with "
                                   "sigma = k/3 (eq. 4.5, 4.6) or the cubic 2x^3 - 3x^2 + 1 of x = d/k (eq. 4.7, 4.8)");
  options->addRow("Attenuation", this->AttenuationBox);
  boxLayout->addLayout(options);
  this->StickyBox = new QCheckBox("Sticky Edges", box);
  this->StickyBox->setToolTip("After a drop, pull the dragged outline's vertices onto the nearby image edge of the class "
                              "the drag aimed at (sec. 4.8); the edges are detected first when there are none");
  this->AutoSmoothBox = new QCheckBox("Smooth sharp vertices after a drop", box);
  this->AutoSmoothBox->setToolTip("After a drop, smooth the area's vertices whose curvature exceeds 0.3, at most 10 "
                                  "passes (sec. 4.15.1)");
  boxLayout->addWidget(this->StickyBox);
  boxLayout->addWidget(this->AutoSmoothBox);
  // Sec. 5.4.4: Set Mesh copies this volume's mesh into chosen volumes; Prop. Start records the
  // operations from now on, Prop. End propagates them to the other volumes.
  auto* fourD = new QGridLayout;
  this->SetMeshButton = new QPushButton("Set Mesh...", box);
  this->SetMeshButton->setToolTip("Copy the mesh of the volume on display into the volumes you choose (alg. 4.16); one undo step");
  this->PropStartButton = new QPushButton("Prop. Start", box);
  this->PropStartButton->setToolTip("Record the deformations and transformations from now on (sec. 4.15.2)");
  this->PropEndButton = new QPushButton("Prop. End", box);
  this->PropEndButton->setToolTip("Stop recording and apply the recorded operations to every other volume of the 4D data "
                                  "set, each on its own outline and edges, one task per volume (alg. 4.17); one undo step");
  this->TrackMeshButton = new QPushButton("Track Mesh", box);
  this->TrackMeshButton->setToolTip("Carry the mesh of the time point on display to every other time point along the "
                                    "image motion between them, instead of copying it (diffeomorphic demons); one undo step");
  fourD->addWidget(this->SetMeshButton, 0, 0);
  fourD->addWidget(this->TrackMeshButton, 0, 1);
  fourD->addWidget(this->PropStartButton, 1, 0);
  fourD->addWidget(this->PropEndButton, 1, 1);
  boxLayout->addLayout(fourD);
  this->WeightDeformBox = new QCheckBox("Weight Deform", box);
  this->WeightDeformBox->setToolTip("Scale each propagated operation by the Gaussian of the number of volumes between "
                                    "(sigma: a third of the volumes, sec. 4.14): translations, angles, scale changes, "
                                    "deformation vectors and kernel sizes");
  this->WeightDeformBox->setChecked(true);
  boxLayout->addWidget(this->WeightDeformBox);
  connect(this->SetMeshButton, &QPushButton::clicked, this, &qMeshSegTransformDeformWidget::setMeshRequested);
  connect(this->PropStartButton, &QPushButton::clicked, this, &qMeshSegTransformDeformWidget::propagationStartRequested);
  connect(this->PropEndButton, &QPushButton::clicked, this, &qMeshSegTransformDeformWidget::propagationEndRequested);
  connect(this->TrackMeshButton, &QPushButton::clicked, this, &qMeshSegTransformDeformWidget::trackMeshRequested);
  this->setFourDEnabled(false);

  connect(this->KernelSlider, &QSlider::valueChanged, this, [this](int value) {
    if (!this->Updating)
      this->Settings->setKernelSize(value * SliderStep);
  });
  connect(this->KernelSpinBox, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this, [this](double value) {
    if (!this->Updating)
      this->Settings->setKernelSize(value);
  });
  connect(this->KernelAutoBox, &QCheckBox::toggled, this, [this](bool on) {
    if (!this->Updating)
      this->Settings->setKernelFollowsMesh(on);
  });
  connect(this->Modes, QOverload<int>::of(&QButtonGroup::idClicked), this, [this](int id) {
    if (!this->Updating)
      this->Settings->setMode(static_cast<Mode>(id));
  });
  connect(this->AttenuationBox, QOverload<int>::of(&QComboBox::currentIndexChanged), this, [this](int) {
    if (!this->Updating)
      this->Settings->setAttenuation(meshseg::AttenuationFromName(this->AttenuationBox->currentData().toString().toStdString()));
  });
  connect(this->StickyBox, &QCheckBox::toggled, this, [this](bool on) {
    if (!this->Updating)
      this->Settings->setStickyEdges(on);
  });
  connect(this->AutoSmoothBox, &QCheckBox::toggled, this, [this](bool on) {
    if (!this->Updating)
      this->Settings->setAutoSmooth(on);
  });
  connect(settings, &qMeshSegEditSettings::kernelSizeChanged, this, &qMeshSegTransformDeformWidget::updateFromSettings);
  connect(settings, &qMeshSegEditSettings::kernelFollowsMeshChanged, this, &qMeshSegTransformDeformWidget::updateFromSettings);
  connect(settings, &qMeshSegEditSettings::modeChanged, this, &qMeshSegTransformDeformWidget::updateFromSettings);
  connect(settings, &qMeshSegEditSettings::deformationOptionsChanged, this, &qMeshSegTransformDeformWidget::updateFromSettings);
  this->updateFromSettings();
}

bool qMeshSegTransformDeformWidget::weightDeform() const
{
  return this->WeightDeformBox->isChecked();
}

void qMeshSegTransformDeformWidget::setFourDEnabled(bool enabled, bool timeSeries)
{
  this->FourD = enabled;
  this->TimeSeries = enabled && timeSeries;
  this->setRecording(this->Recording);
}

void qMeshSegTransformDeformWidget::setRecording(bool recording)
{
  this->Recording = recording;
  this->SetMeshButton->setEnabled(this->FourD && !recording);
  this->PropStartButton->setEnabled(this->FourD && !recording);
  this->PropEndButton->setEnabled(this->FourD && recording);
  this->TrackMeshButton->setEnabled(this->TimeSeries && !recording);
  this->PropStartButton->setText(recording ? "Recording..." : "Prop. Start");
}

QAbstractButton* qMeshSegTransformDeformWidget::modeButton(qMeshSegEditSettings::Mode mode) const
{
  return this->ModeButtons.at(mode);
}

void qMeshSegTransformDeformWidget::updateFromSettings()
{
  if (this->Updating)
    return;
  this->Updating = true;
  const double k = this->Settings->kernelSize();
  this->KernelSlider->setValue(static_cast<int>(std::lround(k / SliderStep)));
  this->KernelSpinBox->setValue(k);
  this->KernelAutoBox->setChecked(this->Settings->kernelFollowsMesh());
  this->ModeButtons.at(this->Settings->mode())->setChecked(true);
  this->AttenuationBox->setCurrentIndex(this->Settings->attenuation() == meshseg::Attenuation::Gauss ? 0 : 1);
  this->StickyBox->setChecked(this->Settings->stickyEdges());
  this->AutoSmoothBox->setChecked(this->Settings->autoSmooth());
  this->Updating = false;
}
