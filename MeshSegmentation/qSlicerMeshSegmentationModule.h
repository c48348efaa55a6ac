#pragma once
// The Mesh Segmentation module as MeshStudio loads it (thesis sec. 5.2, figure 5.5: the Mesh
// Plugin): a Qt plugin whose root object is this module; its panel is
// qSlicerMeshSegmentationModuleWidget.

#include "qMeshStudioModuleInterface.h"

#include <QObject>

class qSlicerMeshSegmentationModule : public QObject, public qMeshStudioModule
{
  Q_OBJECT
  Q_PLUGIN_METADATA(IID MESHSTUDIO_MODULE_IID FILE "MeshSegmentation.json")
  Q_INTERFACES(qMeshStudioModule)
public:
  using QObject::QObject;
  QString title() const override;
  QString description() const override;
  QIcon icon() const override;
  QWidget* createPanel(qMeshStudioApplication* app, QWidget* parent) override;
};
