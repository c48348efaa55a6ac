#pragma once
// The Mesh Segmentation panel (thesis figure 5.6): area 1 loads, saves and places the mesh
// (a start sphere at a clicked point), area 2 is the Transform/Deform area, area 3 the
// optimisation area, area 4 the edge-detection area, and the labelled undo history below. It owns
// the module's logic, keeps the logic's active mesh and volume those on display, puts a slice-cut
// editor into every slice view and a marking editor into the 3D view, runs long operations
// through the host's task runner (progress, Cancel), and follows the scene: a change made
// anywhere shows in the panel and the views.

#include "vtkSlicerMeshSegmentationLogic.h"

#include <vtkSmartPointer.h>

#include <QPointer>
#include <QString>
#include <QWidget>

#include <array>
#include <functional>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

class QAction;
class QCheckBox;
class QColor;
class QComboBox;
class QSlider;
class QSpinBox;
class QToolBar;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QTimer;
class qMeshSegEdgeDetectionWidget;
class qMeshSegEditSettings;
class qMeshSegHistoryWidget;
class qMeshSegOptimisationWidget;
class qMeshSegSliceCutEditor;
class qMeshSegThreeDEditor;
class qMeshSegTransformDeformWidget;
class qMeshStudioApplication;
class qMeshStudioView;
class vtkCallbackCommand;
class vtkObject;
class vtkMRMLMeshDisplayNode;
class vtkMRMLMeshNode;

class qSlicerMeshSegmentationModuleWidget : public QWidget
{
  Q_OBJECT
public:
  qSlicerMeshSegmentationModuleWidget(qMeshStudioApplication* app, QWidget* parent = nullptr);
  ~qSlicerMeshSegmentationModuleWidget() override;

  vtkSlicerMeshSegmentationLogic* logic() const { return this->Logic; }
  qMeshSegEditSettings* settings() const { return this->Settings; }
  qMeshSegTransformDeformWidget* transformDeformWidget() const { return this->TransformDeform; }
  qMeshSegOptimisationWidget* optimisationWidget() const { return this->Optimisation; }
  qMeshSegEdgeDetectionWidget* edgeDetectionWidget() const { return this->EdgeDetection; }
  qMeshSegHistoryWidget* historyWidget() const { return this->History; }
  qMeshSegSliceCutEditor* sliceEditor(int view) const { return this->SliceEditors.at(static_cast<size_t>(view)); }
  qMeshSegThreeDEditor* threeDEditor() const { return this->ThreeDEditor; }
  QComboBox* meshSelector() const { return this->MeshSelector; }
  /// The last message the panel showed (tests read it).
  QString statusText() const;

public slots:
  void undo();
  void redo();
  /// Load a mesh file into the scene and make it the active mesh.
  bool loadMesh(const QString& file);
  /// Save the active mesh (OBJ, STL, PLY, OFF, VTK, VTP; through a temporary file).
  bool saveMesh(const QString& file);
  /// File > Import Segmentation: a .seg.nrrd (3D Slicer), or a labelmap with its ITK-SNAP label
  /// file (NAME.label.txt beside it), onto the displayed volume: every segment a mesh with its
  /// name, colour and label value, made off the GUI thread; the first one becomes the edited mesh.
  /// False when it could not start (no volume, a task running).
  bool importSegmentation(const QString& file);
  /// File > Export Segmentation: the segments (every mesh but other time points' or modalities'
  /// own) as a .seg.nrrd or a labelmap with its label file (by the extension) on the displayed
  /// volume's grid, off the GUI thread. False when it could not start.
  bool exportSegmentation(const QString& file);
  /// A start sphere (20480 triangles) at a point with the panel's radius, made active.
  void addStartSphere(double x, double y, double z);
  /// Grow from click (vtkSlicerMeshSegmentationLogic::GrowFromClick) at a slice view's click.
  void growStart(double x, double y, double z);
  /// The kernel that follows the active mesh's size (the panel's Auto), when the mesh changed.
  void updateAutomaticKernel();
  /// Edge detection with the area's settings, off the GUI thread.
  void detectEdges();
  /// The chosen mesh (the Mesh box) renamed, deleted from the scene, or coloured; false (with a
  /// message) when there is none or it is in use.
  bool renameMesh(const QString& name);
  bool deleteMesh();
  void setMeshColour(const QColor& colour);

private:
  void buildMeshArea();
  /// The module's entries in the host's File menu.
  void addFileMenuActions();
  /// The meshes that are segments of the displayed volume: all but the other items' own meshes
  /// of a 4D data set.
  std::vector<const vtkMRMLMeshNode*> segmentMeshes() const;
  void buildToolBar();
  /// Make a mesh the one edited on the displayed volume (or item).
  void makeActive(vtkMRMLMeshNode* mesh);
  vtkMRMLMeshNode* chosenMesh() const;
  vtkMRMLMeshDisplayNode* chosenDisplay() const;
  void updateDisplayControls();
  /// Put the slice views on a world point (mm), where it is inside the displayed volume.
  void showPoint(const std::array<double, 3>& world);
  /// Make the displayed volume's mesh (a sequence item's own mesh, or the chosen one) the logic's.
  void syncActive();
  void updateMeshList();
  void updateHistory();
  /// Every editor and view shows the current state: with \p first (the view of a drop) that view's
  /// cut and render now and the rest from the event loop; the views render one per event.
  void refreshAll(qMeshStudioView* first = nullptr);
  /// The editors now, then every view but \p rendered in turn.
  void refreshRest(qMeshStudioView* rendered);
  void renderInTurn(qMeshStudioView* rendered);
  void renderNextView();
  void onSceneEvent(unsigned long event, void* node);
  /// Undo (forward false) or redo one step; the marks go when the topology changed. False when
  /// there was none, a task runs, or the step could not be restored (the message says why).
  bool restoreStep(bool forward);
  /// Run a logic operation: off the GUI thread with progress and Cancel, which leaves the mesh as
  /// it was. \p operation returns the message to show.
  void runOperation(const QString& title, std::function<QString()> operation);
  void setEditingEnabled(bool enabled);
  /// Sticky Edges' edge detection (the first drop's, and the recompute of sec. 4.15.1) as a task
  /// of its own, with progress, instead of inside a drop; once per mesh state.
  void updateEdgesInBackground();
  void showStatus(const QString& text, bool error);
  static void SceneCallback(vtkObject*, unsigned long event, void* clientData, void* callData);

  qMeshStudioApplication* App;
  vtkSmartPointer<vtkSlicerMeshSegmentationLogic> Logic;
  vtkSmartPointer<vtkCallbackCommand> SceneObserver;
  qMeshSegEditSettings* Settings;
  qMeshSegTransformDeformWidget* TransformDeform;
  qMeshSegOptimisationWidget* Optimisation;
  qMeshSegEdgeDetectionWidget* EdgeDetection;
  qMeshSegHistoryWidget* History;
  std::vector<qMeshSegSliceCutEditor*> SliceEditors;
  qMeshSegThreeDEditor* ThreeDEditor = nullptr;
  QComboBox* MeshSelector = nullptr;
  QDoubleSpinBox* SphereRadius = nullptr;
  QPushButton* PlaceSphere = nullptr;
  QPushButton* GrowStart = nullptr;
  std::tuple<std::string, unsigned long, unsigned long> AutoKernelFrom; ///< mesh ID and versions of the automatic kernel
  QPushButton* RenameButton = nullptr;
  QPushButton* SaveButton = nullptr;
  QPushButton* DeleteButton = nullptr;
  QPushButton* ColourButton = nullptr;
  QCheckBox* Visible3D = nullptr;
  QCheckBox* Visible2D = nullptr;
  QSlider* Opacity = nullptr;
  QSpinBox* LabelValue = nullptr; ///< the segment's label value in exported files (0: chosen on export)
  QToolBar* ToolBar = nullptr;
  QToolBar* ModeBar = nullptr;
  std::vector<QAction*> ModeActions;
  QLabel* Status = nullptr;
  QAction* UndoAction = nullptr;
  QAction* RedoAction = nullptr;
  QTimer* FollowTimer = nullptr;
  QTimer* SyncTimer = nullptr; ///< syncActive once after a burst of nodes added or removed (an import of hundreds)
  bool Syncing = false;
  unsigned long RefreshTurn = 0;
  QString EdgeUpdateAttempt; ///< the mesh state whose edges were last updated (or tried)
  std::vector<QPointer<qMeshStudioView>> ViewsToRender;
};
