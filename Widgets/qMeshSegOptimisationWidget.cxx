#include "qMeshSegOptimisationWidget.h"

#include "MeshSegDecimation.h"
#include "qMeshSegEditSettings.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QGroupBox>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

qMeshSegOptimisationWidget::qMeshSegOptimisationWidget(qMeshSegEditSettings* settings, QWidget* parent)
  : QWidget(parent)
  , Settings(settings)
{
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  auto* box = new QGroupBox("Optimisation", this);
  layout->addWidget(box);
  auto* grid = new QGridLayout(box);

  this->SmoothButton = new QPushButton("Smooth", box);
  this->SmoothButton->setToolTip("Smooth the whole mesh (sec. 4.12; the recursive umbrella operator is the thesis' choice)");
  this->SmoothMethod = new QComboBox(box);
  this->SmoothMethod->addItem("Recursive umbrella", static_cast<int>(meshseg::SmoothingMethod::RecursiveUmbrella));
  this->SmoothMethod->addItem("Umbrella", static_cast<int>(meshseg::SmoothingMethod::Umbrella));
  this->SmoothMethod->addItem("Barycentre", static_cast<int>(meshseg::SmoothingMethod::Barycentre));
  this->SmoothMethod->setToolTip("Umbrella: each vertex to the mean of its neighbours (eq. 4.28); recursive umbrella: "
                                 "the umbrella of the umbrella, less shrinkage (sec. 4.12.2); barycentre: towards the "
                                 "barycentre with weight 0.15 (eq. 4.30)");
  this->Iterations = new QSpinBox(box);
  this->Iterations->setRange(1, 100);
  this->Iterations->setValue(1);
  this->Iterations->setToolTip("Smoothing passes over the mesh");
  grid->addWidget(this->SmoothButton, 0, 0);
  grid->addWidget(this->SmoothMethod, 0, 1);
  grid->addWidget(this->Iterations, 0, 2);

  this->DecimateButton = new QPushButton("Decimate", box);
  this->DecimateButton->setToolTip("Remove vertices of low visual importance (Hussain et al., sec. 4.11)");
  this->Threshold = new QDoubleSpinBox(box);
  this->Threshold->setDecimals(5);
  this->Threshold->setRange(0.00001, 1.0);
  this->Threshold->setSingleStep(0.0001);
  this->Threshold->setValue(meshseg::DefaultDecimationThreshold);
  this->Threshold->setToolTip("Visual-importance threshold: vertices below it are removed (table 6.3: 0.0006)");
  grid->addWidget(this->DecimateButton, 1, 0);
  grid->addWidget(this->Threshold, 1, 1, 1, 2);

  this->SubdivideButton = new QPushButton("Subdivide", box);
  this->SubdivideButton->setToolTip("Adaptive sqrt(3) subdivision of the marked triangles (sec. 4.10.2), or with none "
                                    "marked of the triangles at edges sharper than 40 degrees (sec. 4.15.3)");
  this->InterpolateButton = new QPushButton("Interpolate", box);
  this->InterpolateButton->setToolTip("Move the vertex marked with i + click to the surface through the vertices of the "
                                      "marked triangles (sec. 4.9): removes valleys between slices");
  grid->addWidget(this->SubdivideButton, 2, 0);
  grid->addWidget(this->InterpolateButton, 2, 1);
  this->ClearMarksButton = new QPushButton("Clear marks", box);
  this->ClearMarksButton->setToolTip("Unmark every triangle and the interpolation vertex");
  grid->addWidget(this->ClearMarksButton, 2, 2);
  this->MarksLabel = new QLabel(box);
  this->MarksLabel->setToolTip("In the 3D view: click a triangle to mark it, shift + click to mark more, click again to "
                               "unmark; hold i and click to mark the vertex to interpolate (sec. 5.4.5)");
  grid->addWidget(this->MarksLabel, 3, 0, 1, 3);

  connect(this->SmoothButton, &QPushButton::clicked, this, [this] {
    emit this->smoothRequested(static_cast<meshseg::SmoothingMethod>(this->SmoothMethod->currentData().toInt()),
                               this->Iterations->value());
  });
  connect(this->DecimateButton, &QPushButton::clicked, this, [this] { emit this->decimateRequested(this->Threshold->value()); });
  connect(this->SubdivideButton, &QPushButton::clicked, this, &qMeshSegOptimisationWidget::subdivideRequested);
  connect(this->InterpolateButton, &QPushButton::clicked, this, &qMeshSegOptimisationWidget::interpolateRequested);
  connect(this->ClearMarksButton, &QPushButton::clicked, settings, &qMeshSegEditSettings::clearMarks);
  connect(settings, &qMeshSegEditSettings::marksChanged, this, &qMeshSegOptimisationWidget::updateFromSettings);
  this->updateFromSettings();
}

void qMeshSegOptimisationWidget::updateFromSettings()
{
  const size_t faces = this->Settings->markedFaces().size();
  const int vertex = this->Settings->interpolationVertex();
  this->MarksLabel->setText(QString("Marked: %1 triangle%2, %3")
                              .arg(faces)
                              .arg(faces == 1 ? "" : "s")
                              .arg(vertex >= 0 ? QString("vertex %1 to interpolate").arg(vertex) : QString("no vertex to interpolate")));
  this->SubdivideButton->setText(faces ? QString("Subdivide %1").arg(faces) : QString("Subdivide"));
  this->InterpolateButton->setEnabled(vertex >= 0 && faces > 0);
}
