#pragma once
// MeshStudio's main window (thesis sec. 5.2, figures 5.1 to 5.5): File and Plugins menus, three
// orthogonal slice views and a 3D view, the navigation panel (displayed volume, 4D volume slider
// and arrow keys, window/level presets, plane visibility, clipping of the mesh at a plane), the
// loaded modules' panels, and a status bar with the progress and Cancel of long tasks.

#include "vtkMeshSegScene.h"

#include <vtkSmartPointer.h>

#include <QFuture>
#include <QMainWindow>
#include <QStringList>

#include <array>
#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>

class QAction;
class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QDockWidget;
class QLabel;
class QMenu;
class QProgressBar;
class QPushButton;
class QSlider;
class QTabWidget;
class qMeshStudioApplication;
class qMeshStudioPluginManager;
class qMeshStudioSliceViewWidget;
class qMeshStudioThreeDViewWidget;
class qMeshStudioVolumeDisplay;
class vtkCallbackCommand;
class vtkObject;

class vtkMRMLMeshSegNode;
class vtkMRMLMeshSegVolumeNode;
class vtkMRMLVolumeSequenceNode;
namespace meshseg { struct LoadedVolumeSet; }

class qMeshStudioMainWindow : public QMainWindow
{
  Q_OBJECT
public:
  explicit qMeshStudioMainWindow(QWidget* parent = nullptr);
  ~qMeshStudioMainWindow() override;

  vtkMeshSegScene* scene() const;
  qMeshStudioApplication* application() const;
  /// A module's entries in the File menu, in a group above Quit (qMeshStudioApplication).
  void addFileMenuActions(const QList<QAction*>& actions);
  qMeshStudioPluginManager* pluginManager() const { return this->Plugins; }
  qMeshStudioSliceViewWidget* sliceViewWidget(int view) const { return this->SliceViews[view]; }
  qMeshStudioThreeDViewWidget* threeDViewWidget() const { return this->ThreeDView; }

  /// Load the modules of a folder; refusals are reported in the status bar and the Plugins menu.
  int loadPlugins(const QString& folder);
  /// Show a loaded module's panel (the Plugins menu does this); false when there is none of that name.
  bool activateModule(const QString& name);
  /// The panel of an activated module, or nullptr.
  QWidget* modulePanel(const QString& name) const;

  /// Open files as the File menu does: volumes (several: a 4D data set in that order), meshes,
  /// or a scene. Throws nothing: errors go to the status bar (and a dialog unless headless);
  /// returns false on an error, leaving the scene as it was.
  bool openVolumes(const QStringList& files);
  /// File > Open Volume and Recent Files: the same, with the files read off the GUI thread
  /// (progress, Cancel) and added when read; errors as openVolumes.
  void openVolumesInBackground(const QStringList& files);
  /// What the command line names: volumes (several: one 4D data set, in this order) or a scene,
  /// then meshes, each opened as its own File menu entry would.
  bool openFiles(const QStringList& files);
  bool openMesh(const QString& file);
  bool openScene(const QString& file);
  bool saveScene(const QString& file);
  /// Save the first selected mesh (or the only one).
  bool saveMesh(const QString& file);
  /// Read a DICOM series folder off the GUI thread (progress, Cancel), then add it.
  void openDicom(const QString& folder);
  /// The demo data of `meshseg demo-data` in \p folder (written first by the meshseg command next
  /// to this program when the folder has none): the brain MR and its start sphere.
  bool openDemo(const QString& folder);

  /// Show a volume node or the current item of a sequence.
  void setDisplayedVolume(vtkMRMLMeshSegNode* volumeOrSequence);
  vtkMRMLMeshSegVolumeNode* displayedVolume() const;
  vtkMRMLVolumeSequenceNode* displayedSequence() const;
  /// For a 4D data set: show item \p item (also the volume slider and the left/right arrows).
  void setCurrentItem(int item);
  /// Centre the slices on a world point (mm).
  void centreSlicesOn(const double world[3]);
  /// The linked crosshair (ctrl + left click in a slice view): every slice view shows the point's
  /// slice and the crosshair through it.
  void placeCrosshair(const double world[3]);
  void hideCrosshair();

  /// The status line's text for the mouse at a world point: position (mm, LPS), voxel index and
  /// value of the displayed volume ("outside the volume" beyond its voxels).
  QString cursorText(const double world[3]) const;
  QLabel* cursorLabel() const { return this->CursorLabel; }
  /// The displayed volume's window and level boxes (editable; a middle drag updates them).
  QDoubleSpinBox* windowBox() const { return this->WindowBox; }
  QDoubleSpinBox* levelBox() const { return this->LevelBox; }
  QComboBox* windowPresets() const { return this->WindowPresets; }
  QComboBox* volumeSelector() const { return this->VolumeSelector; }
  /// Help > Shortcuts: the host's mouse and keys, and every action of the window (the modules'
  /// included) that has a shortcut.
  QString shortcutsText() const;

  /// Headless: errors are not shown in dialogs (tests, --screenshot).
  void setHeadless(bool headless) { this->Headless = headless; }
  bool isHeadless() const { return this->Headless; }
  /// Render every view and save the window as a PNG; false when it cannot be written.
  bool saveScreenshot(const QString& file);
  void renderAllNow();
  void scheduleRenderAll();

  bool isTaskRunning() const { return this->TaskRunning; }
  QPushButton* cancelButton() const { return this->CancelButton; }
  void showMessage(const QString& message, bool error);

signals:
  void displayedVolumeChanged();

protected:
  void closeEvent(QCloseEvent* event) override;

private:
  friend class qMeshStudioApplicationImpl;
  void buildMenus();
  void buildNavigation();
  void addRecentFile(const QString& file);
  void updateRecentMenu();
  void updateVolumeList();
  void updateItemSlider();
  void updateWindowLevelBoxes();
  /// Several files: time points or modalities (asked unless headless); false when cancelled.
  bool askSequenceKind(const QStringList& files, std::string& kind);
  /// Add volumes read by meshseg::ReadVolumeFiles and show them; a failure rolls back.
  bool addVolumes(const QStringList& files, const meshseg::LoadedVolumeSet& loaded);
  /// Every node added since \p before goes again and the display is \p displayed again: a failed
  /// open leaves the scene as it was.
  void rollBack(const std::set<std::string>& before, const std::string& displayed);
  std::set<std::string> nodeIDs() const;
  /// A volume opened from a bare start shows the first loaded module's panel.
  void showFirstModule();
  void onSceneEvent(unsigned long event, vtkMRMLMeshSegNode* node);
  void refreshFromScene();
  qMeshStudioVolumeDisplay* displayFor(vtkMRMLMeshSegVolumeNode* volume);
  void showVolume(vtkMRMLMeshSegVolumeNode* volume);
  bool runTask(const QString& title,
               std::function<void(const std::atomic<bool>&, const std::function<void(double)>&)> work,
               std::function<void(const QString&)> finished);
  void cancelTask();
  static void SceneCallback(vtkObject* caller, unsigned long event, void* clientData, void* callData);

  vtkSmartPointer<vtkMeshSegScene> Scene;
  vtkSmartPointer<vtkCallbackCommand> SceneObserver;
  std::unique_ptr<qMeshStudioApplication> App;
  qMeshStudioPluginManager* Plugins;
  std::array<qMeshStudioSliceViewWidget*, 3> SliceViews{};
  qMeshStudioThreeDViewWidget* ThreeDView = nullptr;
  std::map<std::string, std::unique_ptr<qMeshStudioVolumeDisplay>> Displays; // by volume node ID
  std::string DisplayedID; // a volume's or a sequence's ID
  std::map<QString, QWidget*> Panels;

  QMenu* RecentMenu = nullptr;
  QMenu* PluginsMenu = nullptr;
  QAction* PluginsSeparator = nullptr;
  QAction* ModuleFileActions = nullptr; ///< the separator above Quit: modules' File entries go before it
  QComboBox* VolumeSelector = nullptr;
  QSlider* ItemSlider = nullptr;
  QLabel* ItemLabel = nullptr;
  QComboBox* WindowPresets = nullptr;
  QDoubleSpinBox* WindowBox = nullptr;
  QDoubleSpinBox* LevelBox = nullptr;
  QAction* CrosshairAction = nullptr;
  QLabel* CursorLabel = nullptr;
  std::array<QCheckBox*, 3> PlaneCheckBoxes{};
  QComboBox* ClipAxis = nullptr;
  QComboBox* ClipSide = nullptr;
  QDockWidget* ModuleDock = nullptr;
  QTabWidget* ModuleTabs = nullptr;
  QLabel* MessageLabel = nullptr;
  QProgressBar* Progress = nullptr;
  QPushButton* CancelButton = nullptr;
  bool Headless = false;
  bool TaskRunning = false;
  std::atomic<bool> SceneDirtyDuringTask{ false }; // also set from a task's thread
  std::shared_ptr<std::atomic<bool>> TaskCancelled;
  QFuture<QString> Task; ///< the running task's result, waited for before the window goes
};
