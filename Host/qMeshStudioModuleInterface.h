#pragma once
// The interface between MeshStudio (the host application) and its modules, the only host header
// a module includes. A module is a Qt plugin (QPluginLoader) whose root object implements
// qMeshStudioModule; the host gives it a qMeshStudioApplication: the scene, the displayed volume,
// the slice views and the 3D view, and a runner for long work.
//
// Versioned: the interface ID ends with the version number. A plugin built against another
// version carries another ID in its metadata, and the host refuses it before loading its code.

#include "MeshStudioModuleInterfaceExport.h"

#include <QList>
#include <QObject>
#include <QString>
#include <QtPlugin>

#include <atomic>
#include <functional>

class QAction;
class QIcon;
class QPoint;
class QPointF;
class QWidget;
class QVTKOpenGLStereoWidget;
class vtkMeshSegScene;
class vtkMRMLMeshSegVolumeNode;
class vtkMRMLVolumeSequenceNode;
class vtkRenderer;

#define MESHSTUDIO_MODULE_INTERFACE_VERSION 2
#define MESHSTUDIO_MODULE_IID "org.meshsegmentation.MeshStudio.Module/3"

/// A render view of the host (a slice view or the 3D view).
class MESHSTUDIOMODULEINTERFACE_EXPORT qMeshStudioView : public QObject
{
  Q_OBJECT
public:
  using QObject::QObject;
  /// The widget that receives the mouse and keyboard; modules install event filters on it. It
  /// renders into a native window of its own (no composition of the main window after each render
  /// in software OpenGL), whose events it receives.
  virtual QVTKOpenGLStereoWidget* renderWidget() const = 0;
  /// The renderer into which modules add their props.
  virtual vtkRenderer* renderer() const = 0;
  /// Render now (the view being interacted with).
  virtual void renderNow() = 0;
  /// Render soon: requests are coalesced, at most one render per interval, never a backlog.
  virtual void scheduleRender() = 0;
  /// Display (widget pixel, Qt coordinates) of a world point (mm, LPS).
  virtual QPointF worldToDisplay(const double world[3]) const = 0;
};

/// One of the three orthogonal slice views. Slice \p index along volume axis \p axis is the
/// plane through the voxel centres of that slice.
class MESHSTUDIOMODULEINTERFACE_EXPORT qMeshStudioSliceView : public qMeshStudioView
{
  Q_OBJECT
public:
  using qMeshStudioView::qMeshStudioView;
  virtual int axis() const = 0;
  virtual int sliceIndex() const = 0;
  virtual void setSliceIndex(int index) = 0;
  /// The point of the slice plane under a widget pixel (world, mm); false when there is no
  /// volume on display.
  virtual bool displayToSlice(const QPoint& pixel, double world[3]) const = 0;
signals:
  void sliceIndexChanged(int index);
};

/// What the host offers a module.
class MESHSTUDIOMODULEINTERFACE_EXPORT qMeshStudioApplication : public QObject
{
  Q_OBJECT
public:
  using QObject::QObject;
  virtual vtkMeshSegScene* scene() const = 0;
  /// The volume on display: a 3D volume, or the current item of the displayed sequence.
  virtual vtkMRMLMeshSegVolumeNode* displayedVolume() const = 0;
  /// The displayed sequence (nullptr for a 3D volume) and its current item.
  virtual vtkMRMLVolumeSequenceNode* displayedSequence() const = 0;
  virtual int sliceViewCount() const = 0;
  virtual qMeshStudioSliceView* sliceView(int view) const = 0;
  virtual qMeshStudioView* threeDView() const = 0;
  /// Render every view soon (coalesced).
  virtual void scheduleRenderAll() = 0;

  /// A long task: \p work runs off the GUI thread while the host shows \p title with a progress bar
  /// and a Cancel button; it reports progress in [0, 1] and must stop (by throwing) once
  /// \p cancelled is set; work must not touch widgets. \p finished runs on the GUI thread with an
  /// empty message on success, or the error ("Cancelled" after a Cancel). One task at a time:
  /// returns false when one is running.
  using TaskWork = std::function<void(const std::atomic<bool>& cancelled, const std::function<void(double)>& progress)>;
  virtual bool runTask(const QString& title, TaskWork work, std::function<void(const QString& error)> finished) = 0;
  virtual bool isTaskRunning() const = 0;
  virtual void cancelTask() = 0;

  /// A message in the status bar (\p error also shows it in a dialog unless the host is headless).
  virtual void showMessage(const QString& message, bool error = false) = 0;

  /// Entries of the module in the host's File menu (e.g. Import Segmentation), above Quit; the
  /// module owns the actions.
  virtual void addFileMenuActions(const QList<QAction*>& actions) = 0;
signals:
  /// The displayed volume changed (another volume, or another item of the sequence).
  void displayedVolumeChanged();
  /// A long task started or finished (modules disable their editing meanwhile).
  void taskRunningChanged(bool running);
};

/// The root object of a module plugin.
class qMeshStudioModule
{
public:
  virtual ~qMeshStudioModule() = default;
  virtual QString title() const = 0;
  virtual QString description() const = 0;
  virtual QIcon icon() const = 0;
  /// The module's panel, shown in the host's module area; the module keeps \p app for its lifetime.
  virtual QWidget* createPanel(qMeshStudioApplication* app, QWidget* parent) = 0;
};

Q_DECLARE_INTERFACE(qMeshStudioModule, MESHSTUDIO_MODULE_IID)
