#include "qSlicerMeshSegmentationModule.h"

#include "qSlicerMeshSegmentationModuleWidget.h"

#include <QIcon>

QString qSlicerMeshSegmentationModule::title() const
{
  return "Mesh Segmentation";
}

QString qSlicerMeshSegmentationModule::description() const
{
  return "Segment a structure by deforming a mesh: drag its outline in a slice view, Sticky Edges pulls it onto "
         "the image edges (Deformation Based Manual Segmentation in Three and Four Dimensions)";
}

QIcon qSlicerMeshSegmentationModule::icon() const
{
  Q_INIT_RESOURCE(MeshSegmentation);
  return QIcon(":/Icons/MeshSegmentation.png");
}

QWidget* qSlicerMeshSegmentationModule::createPanel(qMeshStudioApplication* app, QWidget* parent)
{
  return new qSlicerMeshSegmentationModuleWidget(app, parent);
}
