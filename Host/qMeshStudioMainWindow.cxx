#include "qMeshStudioMainWindow.h"

#include "MeshSegDemoData.h"
#include "MeshSegErrors.h"
#include "MeshSegMeshIO.h"
#include "MeshSegSceneLoading.h"
#include "MeshSegVolumeIO.h"
#include "qMeshStudioModuleInterface.h"
#include "qMeshStudioPluginManager.h"
#include "qMeshStudioSafeApplication.h"
#include "qMeshStudioSliceViewWidget.h"
#include "qMeshStudioThreeDViewWidget.h"
#include "qMeshStudioVolumeDisplay.h"
#include "vtkMRMLMeshDisplayNode.h"
#include "vtkMRMLMeshNode.h"
#include "vtkMRMLMeshSegVolumeNode.h"
#include "vtkMRMLVolumeSequenceNode.h"
#include "vtkMeshSegScene.h"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QCloseEvent>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QEventLoop>
#include <QDoubleSpinBox>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QFutureWatcher>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QInputDialog>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QPainter>
#include <QPointer>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QShortcut>
#include <QSlider>
#include <QSplitter>
#include <QStatusBar>
#include <QTabWidget>
#include <QTextBrowser>
#include <QThread>
#include <QVBoxLayout>
#include <QVTKOpenGLStereoWidget.h>
#include <QtConcurrent/QtConcurrentRun>

#include <itkImage.h>
#include <vtkCallbackCommand.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <set>

namespace {

const char* const MeshFilter = "Meshes (*.obj *.stl *.ply *.off *.vtk *.vtp)";
const char* const VolumeFilter = "Volumes (*.nrrd *.nhdr *.nii *.nii.gz *.mha *.mhd)";
const char* const SceneFilter = "MeshSegmentation scenes (*.mseg)";
constexpr int MaxRecentFiles = 10;

bool HasExtension(const QString& file, std::initializer_list<const char*> extensions)
{
  const QString lower = file.toLower();
  for (const char* e : extensions)
    if (lower.endsWith(e))
      return true;
  return false;
}

bool IsMeshFile(const QString& file) { return HasExtension(file, { ".obj", ".stl", ".ply", ".off", ".vtk", ".vtp" }); }
bool IsSceneFile(const QString& file) { return HasExtension(file, { ".mseg" }); }

} // namespace

/// The host as its modules see it.
class qMeshStudioApplicationImpl : public qMeshStudioApplication
{
public:
  explicit qMeshStudioApplicationImpl(qMeshStudioMainWindow* window)
    : Window(window)
  {
  }
  vtkMeshSegScene* scene() const override { return this->Window->scene(); }
  vtkMRMLMeshSegVolumeNode* displayedVolume() const override { return this->Window->displayedVolume(); }
  vtkMRMLVolumeSequenceNode* displayedSequence() const override { return this->Window->displayedSequence(); }
  int sliceViewCount() const override { return 3; }
  qMeshStudioSliceView* sliceView(int view) const override { return this->Window->SliceViews.at(view); }
  qMeshStudioView* threeDView() const override { return this->Window->ThreeDView; }
  void scheduleRenderAll() override { this->Window->scheduleRenderAll(); }
  bool runTask(const QString& title, TaskWork work, std::function<void(const QString&)> finished) override
  {
    return this->Window->runTask(title, std::move(work), std::move(finished));
  }
  bool isTaskRunning() const override { return this->Window->isTaskRunning(); }
  void cancelTask() override { this->Window->cancelTask(); }
  void showMessage(const QString& message, bool error) override { this->Window->showMessage(message, error); }
  void addFileMenuActions(const QList<QAction*>& actions) override { this->Window->addFileMenuActions(actions); }

private:
  qMeshStudioMainWindow* Window;
};

qMeshStudioMainWindow::qMeshStudioMainWindow(QWidget* parent)
  : QMainWindow(parent)
{
  this->setWindowTitle("MeshStudio");
  this->Scene = vtkSmartPointer<vtkMeshSegScene>::New();
  this->App = std::make_unique<qMeshStudioApplicationImpl>(this);
  this->Plugins = new qMeshStudioPluginManager(this);

  // Four-up layout, as 3D Slicer and ITK-SNAP users know it: axial | 3D over sagittal | coronal.
  auto* central = new QWidget(this);
  auto* grid = new QGridLayout(central);
  grid->setContentsMargins(2, 2, 2, 2);
  grid->setSpacing(4);
  const int axisOfView[3] = { 2, 0, 1 };
  for (int v = 0; v < 3; ++v)
    this->SliceViews[v] = new qMeshStudioSliceViewWidget(axisOfView[v], central);
  this->ThreeDView = new qMeshStudioThreeDViewWidget(central);
  grid->addWidget(this->SliceViews[0]->widget(), 0, 0);
  grid->addWidget(this->ThreeDView->widget(), 0, 1);
  grid->addWidget(this->SliceViews[1]->widget(), 1, 0);
  grid->addWidget(this->SliceViews[2]->widget(), 1, 1);
  this->setCentralWidget(central);
  for (qMeshStudioSliceViewWidget* view : this->SliceViews)
  {
    connect(view, &qMeshStudioSliceView::sliceIndexChanged, this,
            [this, view](int index) { this->ThreeDView->setSlice(view->axis(), index); });
    connect(view, &qMeshStudioSliceViewWidget::windowLevelChanged, this, [this, view] {
      for (qMeshStudioSliceViewWidget* other : this->SliceViews)
        if (other != view)
          other->scheduleRender();
      this->ThreeDView->scheduleRender();
      this->updateWindowLevelBoxes();
    });
    connect(view, &qMeshStudioSliceViewWidget::cursorMoved, this, [this](double x, double y, double z) {
      const double world[3] = { x, y, z };
      this->CursorLabel->setText(this->cursorText(world));
    });
    connect(view, &qMeshStudioSliceViewWidget::cursorLeft, this, [this] { this->CursorLabel->clear(); });
    connect(view, &qMeshStudioSliceViewWidget::crosshairRequested, this, [this](double x, double y, double z) {
      const double world[3] = { x, y, z };
      this->placeCrosshair(world);
    });
  }

  this->buildMenus();
  this->buildNavigation();

  this->MessageLabel = new QLabel(this);
  this->MessageLabel->setObjectName("StatusMessage");
  this->Progress = new QProgressBar(this);
  this->Progress->setRange(0, 1000);
  this->Progress->setMaximumWidth(220);
  this->Progress->hide();
  this->CancelButton = new QPushButton("Cancel", this);
  this->CancelButton->setToolTip("Stop the running task; the scene stays as it was");
  this->CancelButton->hide();
  connect(this->CancelButton, &QPushButton::clicked, this, &qMeshStudioMainWindow::cancelTask);
  this->CursorLabel = new QLabel(this);
  this->CursorLabel->setToolTip("Under the mouse: position (mm, LPS), voxel index (i, j, k) and the voxel's value");
  this->CursorLabel->setMinimumWidth(420);
  this->statusBar()->addWidget(this->MessageLabel, 1);
  this->statusBar()->addPermanentWidget(this->CursorLabel);
  this->statusBar()->addPermanentWidget(this->Progress);
  this->statusBar()->addPermanentWidget(this->CancelButton);

  this->SceneObserver = vtkSmartPointer<vtkCallbackCommand>::New();
  this->SceneObserver->SetClientData(this);
  this->SceneObserver->SetCallback(&qMeshStudioMainWindow::SceneCallback);
  for (unsigned long event : { vtkMeshSegScene::NodeAddedEvent, vtkMeshSegScene::NodeRemovedEvent,
                               vtkMeshSegScene::NodeModifiedEvent, vtkMeshSegScene::EndBatchProcessEvent })
    this->Scene->AddObserver(event, this->SceneObserver);

  // Left and right arrows switch the volumes of a 4D data set (sec. 5.2, area 5).
  auto* previous = new QShortcut(QKeySequence(Qt::Key_Left), this);
  connect(previous, &QShortcut::activated, this, [this] {
    if (auto* sequence = this->displayedSequence())
      this->setCurrentItem(sequence->GetCurrentItem() - 1);
  });
  auto* next = new QShortcut(QKeySequence(Qt::Key_Right), this);
  connect(next, &QShortcut::activated, this, [this] {
    if (auto* sequence = this->displayedSequence())
      this->setCurrentItem(sequence->GetCurrentItem() + 1);
  });
  // The net below every operation's own checks: an exception that reaches the event loop is shown
  // and the views are brought in line with the scene, instead of ending the process.
  if (auto* safe = qobject_cast<qMeshStudioSafeApplication*>(QCoreApplication::instance()))
    connect(safe, &qMeshStudioSafeApplication::errorCaught, this, [this](const QString& message) {
      this->showMessage("Error: " + message, true);
      this->refreshFromScene();
    });
  this->resize(1280, 900);
  this->showMessage("Open a volume (File > Open Volume); the Mesh Segmentation panel opens with it", false);
}

qMeshStudioMainWindow::~qMeshStudioMainWindow()
{
  // A task's thread uses the scene and the modules' logic: it stops (its next stage throws) and
  // ends before they go.
  if (this->TaskRunning)
  {
    this->cancelTask();
    this->Task.waitForFinished();
  }
  this->Scene->RemoveObserver(this->SceneObserver);
  // Panels (and the modules' observers) go before the scene and the views they use.
  delete this->ModuleTabs;
  this->ModuleTabs = nullptr;
  this->Panels.clear();
}

vtkMeshSegScene* qMeshStudioMainWindow::scene() const
{
  return this->Scene;
}

void qMeshStudioMainWindow::addFileMenuActions(const QList<QAction*>& actions)
{
  QMenu* file = qobject_cast<QMenu*>(this->ModuleFileActions->parent());
  file->insertSeparator(this->ModuleFileActions);
  file->insertActions(this->ModuleFileActions, actions);
}

qMeshStudioApplication* qMeshStudioMainWindow::application() const
{
  return this->App.get();
}

void qMeshStudioMainWindow::buildMenus()
{
  QMenu* file = this->menuBar()->addMenu("&File");
  file->addAction("Open &Volume...", this, [this] {
    const QStringList files = QFileDialog::getOpenFileNames(
      this, "Open Volume (several files: a 4D data set, in the order selected)", QString(), VolumeFilter);
    if (!files.isEmpty())
      this->openVolumesInBackground(files);
  }, QKeySequence::Open);
  file->addAction("Open &DICOM...", this, [this] {
    const QString folder = QFileDialog::getExistingDirectory(this, "Open DICOM series folder");
    if (!folder.isEmpty())
      this->openDicom(folder);
  });
  file->addAction("Open &Scene...", this, [this] {
    const QString scene = QFileDialog::getOpenFileName(this, "Open Scene", QString(), SceneFilter);
    if (!scene.isEmpty())
      this->openScene(scene);
  });
  file->addAction("Open &Mesh...", this, [this] {
    const QString mesh = QFileDialog::getOpenFileName(this, "Open Mesh", QString(), MeshFilter);
    if (!mesh.isEmpty())
      this->openMesh(mesh);
  });
  this->RecentMenu = file->addMenu("&Recent Files");
  file->addSeparator();
  file->addAction("Save S&cene...", this, [this] {
    const QString scene = QFileDialog::getSaveFileName(this, "Save Scene", QString(), SceneFilter);
    if (!scene.isEmpty())
      this->saveScene(scene.endsWith(".mseg") ? scene : scene + ".mseg");
  }, QKeySequence::Save);
  file->addAction("Save M&esh...", this, [this] {
    const QString mesh = QFileDialog::getSaveFileName(this, "Save Mesh", QString(), MeshFilter);
    if (!mesh.isEmpty())
      this->saveMesh(mesh);
  }, QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S));
  this->ModuleFileActions = file->addSeparator();
  file->addAction("&Quit", this, &QWidget::close, QKeySequence::Quit);
  this->updateRecentMenu();

  // Figure 5.5: the Plugins menu lists the loaded modules; choosing one opens its panel.
  this->PluginsMenu = this->menuBar()->addMenu("&Plugins");
  this->PluginsSeparator = this->PluginsMenu->addSeparator();
  this->PluginsMenu->addAction("&Load Plugin...", this, [this] {
    const QString plugin = QFileDialog::getOpenFileName(this, "Load Plugin", QString(), "Plugins (*.so *.dylib *.dll)");
    if (plugin.isEmpty())
      return;
    const size_t before = this->Plugins->modules().size();
    if (this->Plugins->loadFile(plugin) && this->Plugins->modules().size() > before)
    {
      const auto& loaded = this->Plugins->modules().back();
      QAction* action = new QAction(loaded->name, this->PluginsMenu);
      connect(action, &QAction::triggered, this, [this, name = loaded->name] { this->activateModule(name); });
      this->PluginsMenu->insertAction(this->PluginsSeparator, action);
    }
  });
  connect(this->Plugins, &qMeshStudioPluginManager::refused, this,
          [this](const QString& message) { this->showMessage("Plugin refused: " + message, true); });

  QMenu* view = this->menuBar()->addMenu("&View");
  this->CrosshairAction = view->addAction("&Crosshair");
  this->CrosshairAction->setCheckable(true);
  this->CrosshairAction->setToolTip("The linked crosshair: ctrl + left click in a slice view puts it, and the other "
                                    "views, on that point");
  this->CrosshairAction->setEnabled(false);
  connect(this->CrosshairAction, &QAction::toggled, this, [this](bool on) {
    if (!on)
      this->hideCrosshair();
  });
  view->addAction("&Reset 3D View", this, [this] { this->ThreeDView->resetCamera(); });

  QMenu* help = this->menuBar()->addMenu("&Help");
  help->addAction("&Shortcuts", this, [this] {
    QDialog dialog(this);
    dialog.setWindowTitle("MeshStudio shortcuts");
    auto* layout = new QVBoxLayout(&dialog);
    auto* text = new QTextBrowser(&dialog);
    text->setPlainText(this->shortcutsText());
    text->setMinimumSize(560, 480);
    layout->addWidget(text);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, &dialog);
    connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    layout->addWidget(buttons);
    dialog.exec();
  }, QKeySequence::HelpContents);
}

QString qMeshStudioMainWindow::shortcutsText() const
{
  QStringList lines = {
    "Slice views",
    "  ctrl + wheel, up / down, page up / page down    slice",
    "  wheel                                           zoom",
    "  left drag                                       pan (when the module does not use it)",
    "  middle drag                                     window / level (right: wider, down: higher)",
    "  ctrl + left click                               crosshair: the other views go to that point",
    "  r                                               reset the view",
    "3D view",
    "  left drag / wheel / middle drag                 rotate / zoom / pan",
    "  r                                               reset the view",
    "4D data sets",
    "  left / right                                    previous / next volume",
    "",
    "Actions",
  };
  std::set<QString> seen;
  for (const QAction* action : this->findChildren<QAction*>())
  {
    if (action->shortcut().isEmpty())
      continue;
    QString name = action->text();
    name.remove('&');
    const QString line = QString("  %1%2").arg(action->shortcut().toString(QKeySequence::NativeText), -48).arg(name);
    if (seen.insert(line).second)
      lines << line;
  }
  return lines.join('\n');
}

void qMeshStudioMainWindow::buildNavigation()
{
  // Figure 5.1, the navigation tab: volume, 4D volume slider, intensity window, planes, clipping.
  auto* dock = new QDockWidget("Navigation", this);
  dock->setObjectName("NavigationDock");
  dock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
  auto* panel = new QWidget(dock);
  auto* layout = new QVBoxLayout(panel);

  auto* volumeBox = new QGroupBox("Volume", panel);
  auto* volumeForm = new QFormLayout(volumeBox);
  this->VolumeSelector = new QComboBox(volumeBox);
  this->VolumeSelector->setToolTip("The volume or 4D data set on display");
  volumeForm->addRow("Show", this->VolumeSelector);
  connect(this->VolumeSelector, QOverload<int>::of(&QComboBox::activated), this, [this](int index) {
    const std::string id = this->VolumeSelector->itemData(index).toString().toStdString();
    this->setDisplayedVolume(this->Scene->GetNodeByID(id));
  });
  this->ItemSlider = new QSlider(Qt::Horizontal, volumeBox);
  this->ItemSlider->setToolTip("The volume of the 4D data set on display (also the left and right arrow keys)");
  this->ItemSlider->setEnabled(false);
  this->ItemLabel = new QLabel("-", volumeBox);
  auto* itemRow = new QHBoxLayout;
  itemRow->addWidget(this->ItemSlider, 1);
  itemRow->addWidget(this->ItemLabel);
  volumeForm->addRow("4D volume", itemRow);
  connect(this->ItemSlider, &QSlider::valueChanged, this, &qMeshStudioMainWindow::setCurrentItem);
  this->WindowPresets = new QComboBox(volumeBox);
  this->WindowPresets->setToolTip("Intensity window presets; drag with the middle button in a slice view to adjust "
                                  "(right: wider window, down: higher level). Each volume keeps its own window.");
  volumeForm->addRow("Window", this->WindowPresets);
  connect(this->WindowPresets, QOverload<int>::of(&QComboBox::activated), this, [this](int index) {
    auto* volume = this->displayedVolume();
    if (!volume)
      return;
    qMeshStudioVolumeDisplay* display = this->displayFor(volume);
    const auto presets = display->presets();
    if (index < 0 || static_cast<size_t>(index) >= presets.size())
      return; // "Custom": the boxes hold it
    display->applyPreset(presets[static_cast<size_t>(index)]);
    this->updateWindowLevelBoxes();
    this->scheduleRenderAll();
  });
  // The window in numbers, as 3D Slicer's and ITK-SNAP's users read and type it.
  this->WindowBox = new QDoubleSpinBox(volumeBox);
  this->LevelBox = new QDoubleSpinBox(volumeBox);
  for (QDoubleSpinBox* box : { this->WindowBox, this->LevelBox })
  {
    box->setRange(-1e9, 1e9);
    box->setDecimals(1);
    box->setKeyboardTracking(false);
    box->setEnabled(false);
  }
  this->WindowBox->setMinimum(1e-3);
  this->WindowBox->setToolTip("Window width: the intensity range from black to white");
  this->LevelBox->setToolTip("Level: the intensity at the middle grey");
  auto* windowRow = new QHBoxLayout;
  windowRow->addWidget(new QLabel("W", volumeBox));
  windowRow->addWidget(this->WindowBox, 1);
  windowRow->addWidget(new QLabel("L", volumeBox));
  windowRow->addWidget(this->LevelBox, 1);
  volumeForm->addRow("", windowRow);
  auto typed = [this] {
    auto* volume = this->displayedVolume();
    if (!volume)
      return;
    vtkImageProperty* property = this->displayFor(volume)->property();
    property->SetColorWindow(this->WindowBox->value());
    property->SetColorLevel(this->LevelBox->value());
    this->updateWindowLevelBoxes();
    this->scheduleRenderAll();
  };
  connect(this->WindowBox, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this, typed);
  connect(this->LevelBox, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this, typed);
  layout->addWidget(volumeBox);

  auto* planeBox = new QGroupBox("Planes in the 3D view", panel);
  auto* planeLayout = new QVBoxLayout(planeBox);
  const char* planeNames[3] = { "Sagittal (I)", "Coronal (J)", "Axial (K)" };
  for (int a = 0; a < 3; ++a)
  {
    this->PlaneCheckBoxes[a] = new QCheckBox(planeNames[a], planeBox);
    this->PlaneCheckBoxes[a]->setChecked(true);
    this->PlaneCheckBoxes[a]->setToolTip("Show or hide this slice plane in the 3D view");
    connect(this->PlaneCheckBoxes[a], &QCheckBox::toggled, this, [this, a](bool on) { this->ThreeDView->setPlaneVisible(a, on); });
    planeLayout->addWidget(this->PlaneCheckBoxes[a]);
  }
  auto* clipRow = new QHBoxLayout;
  this->ClipSide = new QComboBox(planeBox);
  this->ClipSide->addItems({ "No clipping", "Cut off above", "Cut off below" });
  this->ClipSide->setToolTip("Cut the mesh off on one side of a plane in the 3D view (figure 5.2)");
  this->ClipAxis = new QComboBox(planeBox);
  this->ClipAxis->addItems({ "I plane", "J plane", "K plane" });
  this->ClipAxis->setCurrentIndex(2);
  clipRow->addWidget(this->ClipSide);
  clipRow->addWidget(this->ClipAxis);
  planeLayout->addLayout(clipRow);
  auto applyClipping = [this] {
    const int side = this->ClipSide->currentIndex() == 0 ? 0 : (this->ClipSide->currentIndex() == 1 ? 1 : -1);
    this->ThreeDView->setClipping(this->ClipAxis->currentIndex(), side);
  };
  // Narrow combo boxes: the views get the width.
  for (QComboBox* box : { this->VolumeSelector, this->WindowPresets, this->ClipSide, this->ClipAxis })
  {
    box->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    box->setMinimumContentsLength(8);
  }
  connect(this->ClipSide, QOverload<int>::of(&QComboBox::currentIndexChanged), this, applyClipping);
  connect(this->ClipAxis, QOverload<int>::of(&QComboBox::currentIndexChanged), this, applyClipping);
  layout->addWidget(planeBox);
  layout->addStretch();
  dock->setWidget(panel);
  this->addDockWidget(Qt::LeftDockWidgetArea, dock);

  this->ModuleDock = new QDockWidget("Modules", this);
  this->ModuleDock->setObjectName("ModuleDock");
  this->ModuleDock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
  this->ModuleTabs = new QTabWidget(this->ModuleDock);
  this->ModuleDock->setWidget(this->ModuleTabs);
  this->addDockWidget(Qt::RightDockWidgetArea, this->ModuleDock);
  this->ModuleDock->hide();
}

int qMeshStudioMainWindow::loadPlugins(const QString& folder)
{
  const size_t before = this->Plugins->modules().size();
  const int loaded = this->Plugins->loadFolder(folder);
  for (size_t m = before; m < this->Plugins->modules().size(); ++m)
  {
    const auto& module = this->Plugins->modules()[m];
    QAction* action = new QAction(module->module->icon(), module->name, this->PluginsMenu);
    action->setToolTip(module->module->description());
    connect(action, &QAction::triggered, this, [this, name = module->name] { this->activateModule(name); });
    this->PluginsMenu->insertAction(this->PluginsSeparator, action);
  }
  return loaded;
}

bool qMeshStudioMainWindow::activateModule(const QString& name)
{
  for (const auto& loaded : this->Plugins->modules())
    if (loaded->name == name)
    {
      QWidget*& panel = this->Panels[name];
      if (!panel)
      {
        panel = loaded->module->createPanel(this->App.get(), this->ModuleTabs);
        panel->setObjectName(name + "Panel");
        this->ModuleTabs->addTab(panel, loaded->module->icon(), loaded->module->title());
      }
      this->ModuleTabs->setCurrentWidget(panel);
      this->ModuleDock->show();
      return true;
    }
  return false;
}

void qMeshStudioMainWindow::showFirstModule()
{
  if (!this->ModuleDock->isHidden() || this->Plugins->modules().empty())
    return;
  this->activateModule(this->Plugins->modules().front()->name);
}

QWidget* qMeshStudioMainWindow::modulePanel(const QString& name) const
{
  const auto it = this->Panels.find(name);
  return it == this->Panels.end() ? nullptr : it->second;
}

void qMeshStudioMainWindow::showMessage(const QString& message, bool error)
{
  this->MessageLabel->setText(message);
  this->MessageLabel->setStyleSheet(error ? "color: #c0392b" : "");
  if (error && !this->Headless && this->isVisible())
    QMessageBox::warning(this, "MeshStudio", message);
}

bool qMeshStudioMainWindow::askSequenceKind(const QStringList& files, std::string& kind)
{
  kind = "time";
  if (files.size() < 2 || this->Headless)
    return true;
  bool ok = false;
  const QString chosen = QInputDialog::getItem(this, "Open Volume", QString("The %1 volumes are a 4D data set of").arg(files.size()),
                                               { "time", "modality" }, 0, false, &ok);
  kind = chosen.toStdString();
  return ok;
}

bool qMeshStudioMainWindow::openVolumes(const QStringList& files)
{
  if (files.isEmpty())
    return false;
  if (files.size() == 1 && IsSceneFile(files[0]))
    return this->openScene(files[0]);
  if (files.size() == 1 && IsMeshFile(files[0]))
    return this->openMesh(files[0]);
  std::string kind;
  if (!this->askSequenceKind(files, kind))
    return false;
  try
  {
    std::vector<std::string> paths;
    for (const QString& f : files)
      paths.push_back(f.toStdString());
    return this->addVolumes(files, meshseg::ReadVolumeFiles(paths, kind));
  }
  catch (const std::exception& e)
  {
    this->showMessage(QString("Cannot open %1: %2").arg(files.join(", "), e.what()), true);
    return false;
  }
}

void qMeshStudioMainWindow::openVolumesInBackground(const QStringList& files)
{
  if (files.size() == 1 && (IsSceneFile(files[0]) || IsMeshFile(files[0])))
  {
    this->openVolumes(files);
    return;
  }
  std::string kind;
  if (files.isEmpty() || !this->askSequenceKind(files, kind))
    return;
  std::vector<std::string> paths;
  for (const QString& f : files)
    paths.push_back(f.toStdString());
  auto loaded = std::make_shared<meshseg::LoadedVolumeSet>();
  const bool started = this->runTask(
    "Reading " + QFileInfo(files[0]).fileName() + (files.size() > 1 ? QString(" and %1 more").arg(files.size() - 1) : QString()),
    [loaded, paths, kind](const std::atomic<bool>& cancelled, const std::function<void(double)>& progress) {
      progress(0.1);
      *loaded = meshseg::ReadVolumeFiles(paths, kind); // no scene is touched on this thread
      if (cancelled)
        throw std::runtime_error("Cancelled");
      progress(1.0);
    },
    [this, loaded, files](const QString& error) {
      if (!error.isEmpty())
        this->showMessage(QString("Cannot open %1: %2").arg(files.join(", "), error), error != "Cancelled");
      else
        this->addVolumes(files, *loaded);
    });
  if (!started)
    this->showMessage("Another task is running; open the volume when it has finished", true);
}

bool qMeshStudioMainWindow::addVolumes(const QStringList& files, const meshseg::LoadedVolumeSet& loaded)
{
  const std::set<std::string> before = this->nodeIDs();
  const std::string displayed = this->DisplayedID;
  try
  {
    vtkMRMLMeshSegNode* added = meshseg::AddVolumeSet(this->Scene, loaded);
    // Each view takes its slice range from the volume it shows; another size or geometry is a
    // volume of its own, shown on its own grid.
    this->setDisplayedVolume(added);
    for (const QString& f : files)
      this->addRecentFile(f);
    this->showFirstModule();
    this->showMessage(QString("Opened %1").arg(QString::fromStdString(added->GetName())), false);
    return true;
  }
  catch (const std::exception& e)
  {
    this->rollBack(before, displayed);
    this->showMessage(QString("Cannot open %1: %2").arg(files.join(", "), e.what()), true);
    return false;
  }
}

std::set<std::string> qMeshStudioMainWindow::nodeIDs() const
{
  std::set<std::string> ids;
  for (vtkMRMLMeshSegNode* node : this->Scene->GetNodes())
    ids.insert(node->GetID());
  return ids;
}

void qMeshStudioMainWindow::rollBack(const std::set<std::string>& before, const std::string& displayed)
{
  std::vector<vtkSmartPointer<vtkMRMLMeshSegNode>> added;
  for (vtkMRMLMeshSegNode* node : this->Scene->GetNodes())
    if (!before.count(node->GetID()))
      added.emplace_back(node);
  if (!added.empty())
  {
    vtkMeshSegSceneBatch batch(this->Scene);
    for (vtkMRMLMeshSegNode* node : added)
      this->Scene->RemoveNode(node);
  }
  this->DisplayedID = this->Scene->GetNodeByID(displayed) ? displayed : std::string();
  this->refreshFromScene();
}

bool qMeshStudioMainWindow::openFiles(const QStringList& files)
{
  QStringList volumes, meshes;
  for (const QString& file : files)
    (IsMeshFile(file) ? meshes : volumes) << file;
  bool opened = volumes.isEmpty() || this->openVolumes(volumes);
  for (const QString& mesh : meshes)
    opened = this->openMesh(mesh) && opened;
  return opened;
}

bool qMeshStudioMainWindow::openMesh(const QString& file)
{
  const std::set<std::string> before = this->nodeIDs();
  const std::string displayed = this->DisplayedID;
  try
  {
    meshseg::MeshCheckReport report;
    vtkMRMLMeshNode* mesh = meshseg::AddMeshFromFile(this->Scene, file.toStdString(), &report);
    this->addRecentFile(file);
    double bounds[6];
    mesh->GetPolyData()->GetBounds(bounds);
    const double centre[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]), 0.5 * (bounds[4] + bounds[5]) };
    this->centreSlicesOn(centre);
    this->showMessage(QString("Opened mesh %1 (%2 triangles)").arg(QString::fromStdString(mesh->GetName())).arg(mesh->GetMesh().n_faces()),
                      false);
    return true;
  }
  catch (const std::exception& e)
  {
    this->rollBack(before, displayed);
    this->showMessage(QString("Cannot open %1: %2").arg(file, e.what()), true);
    return false;
  }
}

bool qMeshStudioMainWindow::openScene(const QString& file)
{
  try
  {
    // Read into a scratch scene first: an error leaves this scene as it was.
    vtkNew<vtkMeshSegScene> check;
    check->Import(file.toStdString());
    this->Scene->Clear();
    this->DisplayedID.clear();
    this->Displays.clear();
    this->Scene->Import(file.toStdString());
    this->addRecentFile(file);
    const auto sequences = this->Scene->GetNodesByClass("vtkMRMLVolumeSequenceNode");
    const auto volumes = this->Scene->GetNodesByClass("vtkMRMLMeshSegVolumeNode");
    this->setDisplayedVolume(!sequences.empty() ? sequences[0] : (!volumes.empty() ? volumes[0] : nullptr));
    this->showFirstModule();
    this->showMessage(QString("Opened scene %1 (%2 nodes)").arg(file).arg(this->Scene->GetNumberOfNodes()), false);
    return true;
  }
  catch (const std::exception& e)
  {
    this->showMessage(QString("Cannot open scene %1: %2").arg(file, e.what()), true);
    return false;
  }
}

bool qMeshStudioMainWindow::saveScene(const QString& file)
{
  try
  {
    this->Scene->Save(file.toStdString());
    this->addRecentFile(file);
    this->showMessage("Saved " + file, false);
    return true;
  }
  catch (const std::exception& e)
  {
    this->showMessage(QString("Cannot save %1: %2").arg(file, e.what()), true);
    return false;
  }
}

bool qMeshStudioMainWindow::saveMesh(const QString& file)
{
  const auto meshes = this->Scene->GetNodesByClass("vtkMRMLMeshNode");
  if (meshes.empty())
  {
    this->showMessage("There is no mesh to save", true);
    return false;
  }
  vtkMRMLMeshSegNode* chosen = meshes.back();
  if (meshes.size() > 1 && !this->Headless)
  {
    QStringList names;
    for (vtkMRMLMeshSegNode* node : meshes)
      names << QString::fromStdString(node->GetName());
    bool ok = false;
    const QString name = QInputDialog::getItem(this, "Save Mesh", "Mesh", names, names.size() - 1, false, &ok);
    if (!ok)
      return false;
    chosen = meshes[static_cast<size_t>(names.indexOf(name))];
  }
  try
  {
    meshseg::WriteSurfaceMesh(vtkMRMLMeshNode::SafeDownCast(chosen)->GetMesh(), file.toStdString());
    this->showMessage("Saved " + file, false);
    return true;
  }
  catch (const std::exception& e)
  {
    this->showMessage(QString("Cannot save %1: %2").arg(file, e.what()), true);
    return false;
  }
}

void qMeshStudioMainWindow::openDicom(const QString& folder)
{
  auto loaded = std::make_shared<meshseg::LoadedVolume>();
  const std::string path = folder.toStdString();
  const std::set<std::string> before = this->nodeIDs();
  const std::string displayed = this->DisplayedID;
  this->runTask(
    "Reading DICOM " + folder,
    [loaded, path](const std::atomic<bool>& cancelled, const std::function<void(double)>& progress) {
      progress(0.1);
      *loaded = meshseg::ReadVolume(path);
      if (cancelled)
        throw std::runtime_error("Cancelled");
      progress(1.0);
    },
    [this, loaded, folder, before, displayed](const QString& error) {
      if (!error.isEmpty())
      {
        this->showMessage(QString("Cannot open DICOM %1: %2").arg(folder, error), error != "Cancelled");
        return;
      }
      try
      {
        auto node = vtkSmartPointer<vtkMRMLMeshSegVolumeNode>::New();
        node->SetName(QDir(folder).dirName().toStdString());
        node->SetImage(loaded->image);
        node->SetOriginalComponentType(loaded->componentType);
        this->Scene->AddNode(node);
        this->addRecentFile(folder);
        this->setDisplayedVolume(node);
        this->showFirstModule();
      }
      catch (const std::exception& e)
      {
        this->rollBack(before, displayed);
        this->showMessage(QString("Cannot open DICOM %1: %2").arg(folder, e.what()), true);
      }
    });
}

bool qMeshStudioMainWindow::openDemo(const QString& folder)
{
  if (!meshseg::HasDemoData(folder.toStdString()))
  {
    // Written in process, off the GUI thread with progress; the window waits in its event loop.
    auto error = std::make_shared<QString>();
    auto done = std::make_shared<bool>(false);
    QEventLoop wait;
    const std::string path = folder.toStdString();
    const bool started = this->runTask(
      "Writing the demo data",
      [path](const std::atomic<bool>& cancelled, const std::function<void(double)>& progress) {
        meshseg::WriteDemoData(path, [&](double fraction) {
          if (cancelled)
            throw std::runtime_error("Cancelled");
          progress(fraction);
        });
      },
      [error, done, &wait](const QString& failed) {
        *error = failed;
        *done = true;
        wait.quit();
      });
    if (!started)
    {
      this->showMessage("Another task is running; open the demo data when it has finished", true);
      return false;
    }
    if (!*done)
      wait.exec();
    if (!error->isEmpty())
    {
      this->showMessage(QString("Cannot write the demo data into %1: %2").arg(folder, *error), true);
      return false;
    }
  }
  const meshseg::DemoDataStart start = meshseg::DemoDataStartFiles();
  const QDir dir(folder);
  return this->openVolumes({ dir.filePath(QString::fromStdString(start.volume)) }) &&
    this->openMesh(dir.filePath(QString::fromStdString(start.mesh)));
}

void qMeshStudioMainWindow::addRecentFile(const QString& file)
{
  QSettings settings;
  QStringList recent = settings.value("recentFiles").toStringList();
  const QString absolute = QFileInfo(file).absoluteFilePath();
  recent.removeAll(absolute);
  recent.prepend(absolute);
  while (recent.size() > MaxRecentFiles)
    recent.removeLast();
  settings.setValue("recentFiles", recent);
  this->updateRecentMenu();
}

void qMeshStudioMainWindow::updateRecentMenu()
{
  this->RecentMenu->clear();
  const QStringList recent = QSettings().value("recentFiles").toStringList();
  for (const QString& file : recent)
    this->RecentMenu->addAction(file, this, [this, file] {
      if (QFileInfo(file).isDir())
        this->openDicom(file);
      else
        this->openVolumesInBackground({ file });
    });
  this->RecentMenu->setEnabled(!recent.isEmpty());
}

qMeshStudioVolumeDisplay* qMeshStudioMainWindow::displayFor(vtkMRMLMeshSegVolumeNode* volume)
{
  std::unique_ptr<qMeshStudioVolumeDisplay>& display = this->Displays[volume->GetID()];
  if (!display)
    display = std::make_unique<qMeshStudioVolumeDisplay>(volume);
  return display.get();
}

vtkMRMLVolumeSequenceNode* qMeshStudioMainWindow::displayedSequence() const
{
  return vtkMRMLVolumeSequenceNode::SafeDownCast(this->Scene->GetNodeByID(this->DisplayedID));
}

vtkMRMLMeshSegVolumeNode* qMeshStudioMainWindow::displayedVolume() const
{
  vtkMRMLMeshSegNode* node = this->Scene->GetNodeByID(this->DisplayedID);
  if (auto* sequence = vtkMRMLVolumeSequenceNode::SafeDownCast(node))
    return sequence->GetNumberOfItems() > 0 ? sequence->GetVolume(sequence->GetCurrentItem()) : nullptr;
  return vtkMRMLMeshSegVolumeNode::SafeDownCast(node);
}

void qMeshStudioMainWindow::setDisplayedVolume(vtkMRMLMeshSegNode* node)
{
  this->DisplayedID = node ? node->GetID() : std::string();
  this->updateVolumeList();
  this->updateItemSlider();
  this->showVolume(this->displayedVolume());
}

void qMeshStudioMainWindow::showVolume(vtkMRMLMeshSegVolumeNode* volume)
{
  qMeshStudioVolumeDisplay* display = volume ? this->displayFor(volume) : nullptr;
  for (qMeshStudioSliceViewWidget* view : this->SliceViews)
    view->setVolume(display);
  this->ThreeDView->setVolume(display);
  for (qMeshStudioSliceViewWidget* view : this->SliceViews)
    this->ThreeDView->setSlice(view->axis(), view->sliceIndex());
  this->WindowPresets->clear();
  if (display)
  {
    for (const auto& preset : display->presets())
      this->WindowPresets->addItem(preset.name);
    this->WindowPresets->addItem("Custom");
  }
  this->updateWindowLevelBoxes();
  emit this->displayedVolumeChanged();
  emit this->App->displayedVolumeChanged();
  this->scheduleRenderAll();
}

void qMeshStudioMainWindow::setCurrentItem(int item)
{
  vtkMRMLVolumeSequenceNode* sequence = this->displayedSequence();
  if (!sequence || sequence->GetNumberOfItems() == 0)
    return;
  item = std::clamp(item, 0, sequence->GetNumberOfItems() - 1);
  if (item != sequence->GetCurrentItem())
    sequence->SetCurrentItem(item); // the scene event brings the views along
}

void qMeshStudioMainWindow::updateVolumeList()
{
  const QSignalBlocker blocker(this->VolumeSelector);
  this->VolumeSelector->clear();
  std::set<std::string> inSequences;
  for (vtkMRMLMeshSegNode* node : this->Scene->GetNodesByClass("vtkMRMLVolumeSequenceNode"))
  {
    auto* sequence = vtkMRMLVolumeSequenceNode::SafeDownCast(node);
    for (int i = 0; i < sequence->GetNumberOfItems(); ++i)
      inSequences.insert(sequence->GetVolume(i)->GetID());
    this->VolumeSelector->addItem(QString("%1 (4D, %2 %3)")
                                    .arg(QString::fromStdString(sequence->GetName()))
                                    .arg(sequence->GetNumberOfItems())
                                    .arg(vtkMRMLVolumeSequenceNode::KindName(sequence->GetKind()) == std::string("time")
                                           ? "time points" : "modalities"),
                                  QString::fromStdString(sequence->GetID()));
  }
  for (vtkMRMLMeshSegNode* node : this->Scene->GetNodesByClass("vtkMRMLMeshSegVolumeNode"))
    if (!inSequences.count(node->GetID()))
      this->VolumeSelector->addItem(QString::fromStdString(node->GetName()), QString::fromStdString(node->GetID()));
  this->VolumeSelector->setCurrentIndex(this->VolumeSelector->findData(QString::fromStdString(this->DisplayedID)));
}

void qMeshStudioMainWindow::updateItemSlider()
{
  vtkMRMLVolumeSequenceNode* sequence = this->displayedSequence();
  const QSignalBlocker blocker(this->ItemSlider);
  if (!sequence || sequence->GetNumberOfItems() == 0)
  {
    this->ItemSlider->setEnabled(false);
    this->ItemLabel->setText("-");
    return;
  }
  this->ItemSlider->setEnabled(true);
  this->ItemSlider->setRange(0, sequence->GetNumberOfItems() - 1);
  this->ItemSlider->setValue(sequence->GetCurrentItem());
  this->ItemLabel->setText(QString("%1 / %2 (%3)")
                             .arg(sequence->GetCurrentItem())
                             .arg(sequence->GetNumberOfItems() - 1)
                             .arg(QString::fromStdString(sequence->GetIndexValue(sequence->GetCurrentItem()))));
}

void qMeshStudioMainWindow::centreSlicesOn(const double world[3])
{
  vtkMRMLMeshSegVolumeNode* volume = this->displayedVolume();
  if (!volume)
    return;
  const auto index = volume->PhysicalToIndex({ world[0], world[1], world[2] });
  for (qMeshStudioSliceViewWidget* view : this->SliceViews)
    view->setSliceIndex(static_cast<int>(std::lround(index[view->axis()])));
}

void qMeshStudioMainWindow::placeCrosshair(const double world[3])
{
  if (!this->displayedVolume())
    return;
  this->centreSlicesOn(world);
  for (qMeshStudioSliceViewWidget* view : this->SliceViews)
    view->setCrosshair(world);
  this->CrosshairAction->setEnabled(true);
  const QSignalBlocker blocker(this->CrosshairAction);
  this->CrosshairAction->setChecked(true);
  this->CursorLabel->setText(this->cursorText(world));
}

void qMeshStudioMainWindow::hideCrosshair()
{
  for (qMeshStudioSliceViewWidget* view : this->SliceViews)
    view->hideCrosshair();
  const QSignalBlocker blocker(this->CrosshairAction);
  this->CrosshairAction->setChecked(false);
}

QString qMeshStudioMainWindow::cursorText(const double world[3]) const
{
  const QString position = QString("(%1, %2, %3) mm").arg(world[0], 0, 'f', 1).arg(world[1], 0, 'f', 1).arg(world[2], 0, 'f', 1);
  vtkMRMLMeshSegVolumeNode* volume = this->displayedVolume();
  if (!volume)
    return position;
  const auto index = volume->PhysicalToIndex({ world[0], world[1], world[2] });
  const auto dims = volume->GetDimensions();
  int ijk[3];
  for (int a = 0; a < 3; ++a)
  {
    ijk[a] = static_cast<int>(std::lround(index[a]));
    if (ijk[a] < 0 || ijk[a] >= static_cast<int>(dims[a]))
      return position + "   outside the volume";
  }
  const auto it = this->Displays.find(volume->GetID());
  const QString value = it == this->Displays.end()
    ? QString("-")
    : QString::number(it->second->image()->GetScalarComponentAsDouble(ijk[0], ijk[1], ijk[2], 0), 'g', 6);
  return QString("%1   voxel (%2, %3, %4)   value %5").arg(position).arg(ijk[0]).arg(ijk[1]).arg(ijk[2]).arg(value);
}

void qMeshStudioMainWindow::updateWindowLevelBoxes()
{
  vtkMRMLMeshSegVolumeNode* volume = this->displayedVolume();
  for (QDoubleSpinBox* box : { this->WindowBox, this->LevelBox })
    box->setEnabled(volume != nullptr);
  if (!volume)
    return;
  qMeshStudioVolumeDisplay* display = this->displayFor(volume);
  const double window = display->property()->GetColorWindow(), level = display->property()->GetColorLevel();
  {
    const QSignalBlocker blockWindow(this->WindowBox), blockLevel(this->LevelBox);
    this->WindowBox->setValue(window);
    this->LevelBox->setValue(level);
  }
  // The preset that gives this window, or "Custom" (the last entry).
  const auto presets = display->presets();
  int shown = static_cast<int>(presets.size());
  for (size_t p = 0; p < presets.size(); ++p)
    if (std::abs(presets[p].window - window) <= 1e-6 * std::max(1.0, std::abs(window)) &&
        std::abs(presets[p].level - level) <= 1e-6 * std::max(1.0, std::abs(level)))
    {
      shown = static_cast<int>(p);
      break;
    }
  const QSignalBlocker blocker(this->WindowPresets);
  this->WindowPresets->setCurrentIndex(std::min(shown, this->WindowPresets->count() - 1));
}

namespace {
/// The nodes the host's views and lists show; the others (an edge map, say) are the modules'.
bool ShownByTheHost(vtkMRMLMeshSegNode* node)
{
  return vtkMRMLMeshSegVolumeNode::SafeDownCast(node) || vtkMRMLVolumeSequenceNode::SafeDownCast(node) ||
    vtkMRMLMeshNode::SafeDownCast(node) || vtkMRMLMeshDisplayNode::SafeDownCast(node);
}
} // namespace

void qMeshStudioMainWindow::SceneCallback(vtkObject*, unsigned long event, void* clientData, void* callData)
{
  auto* self = static_cast<qMeshStudioMainWindow*>(clientData);
  auto* node = static_cast<vtkMRMLMeshSegNode*>(callData);
  if (node && !ShownByTheHost(node))
    return; // no view of the host changes (refreshing them all cost 60 to 80 ms after every edge update)
  if (QThread::currentThread() != self->thread())
  {
    // An event from a task's thread: the views follow on the GUI thread once the task is done.
    self->SceneDirtyDuringTask = true;
    return;
  }
  self->onSceneEvent(event, node);
}

void qMeshStudioMainWindow::onSceneEvent(unsigned long event, vtkMRMLMeshSegNode* node)
{
  if (this->TaskRunning)
  {
    this->SceneDirtyDuringTask = true;
    return;
  }
  if (this->Scene->IsBatchProcessing() && event != vtkMeshSegScene::EndBatchProcessEvent)
  {
    this->SceneDirtyDuringTask = true; // refreshed once at the end of the batch
    return;
  }
  if (event == vtkMeshSegScene::EndBatchProcessEvent)
  {
    if (this->SceneDirtyDuringTask)
      this->refreshFromScene();
    return;
  }
  if (event == vtkMeshSegScene::NodeModifiedEvent && vtkMRMLMeshNode::SafeDownCast(node))
  {
    this->ThreeDView->meshesModified();
    return;
  }
  if (event == vtkMeshSegScene::NodeModifiedEvent && vtkMRMLMeshDisplayNode::SafeDownCast(node))
  {
    this->ThreeDView->updateMeshes(this->Scene); // colour, opacity, visibility
    return;
  }
  if (event == vtkMeshSegScene::NodeModifiedEvent && vtkMRMLVolumeSequenceNode::SafeDownCast(node))
  {
    if (node->GetID() == this->DisplayedID)
    {
      this->updateItemSlider();
      this->showVolume(this->displayedVolume());
    }
    else
      this->updateVolumeList();
    return;
  }
  if (event == vtkMeshSegScene::NodeModifiedEvent && vtkMRMLMeshSegVolumeNode::SafeDownCast(node))
  {
    // A volume's image may have been replaced: its display is rebuilt.
    this->Displays.erase(node->GetID());
    if (node == this->displayedVolume())
      this->showVolume(this->displayedVolume());
    this->updateVolumeList();
    return;
  }
  this->refreshFromScene();
}

void qMeshStudioMainWindow::refreshFromScene()
{
  this->SceneDirtyDuringTask = false;
  if (!this->DisplayedID.empty() && !this->Scene->GetNodeByID(this->DisplayedID))
    this->DisplayedID.clear();
  for (auto it = this->Displays.begin(); it != this->Displays.end();)
    if (!this->Scene->GetNodeByID(it->first) || this->Scene->GetNodeByID(it->first) != it->second->volume())
      it = this->Displays.erase(it);
    else
      ++it;
  if (this->DisplayedID.empty())
  {
    const auto sequences = this->Scene->GetNodesByClass("vtkMRMLVolumeSequenceNode");
    const auto volumes = this->Scene->GetNodesByClass("vtkMRMLMeshSegVolumeNode");
    if (!sequences.empty())
      this->DisplayedID = sequences[0]->GetID();
    else if (!volumes.empty())
      this->DisplayedID = volumes[0]->GetID();
  }
  this->updateVolumeList();
  this->updateItemSlider();
  this->showVolume(this->displayedVolume());
  this->ThreeDView->updateMeshes(this->Scene);
}

void qMeshStudioMainWindow::scheduleRenderAll()
{
  for (qMeshStudioSliceViewWidget* view : this->SliceViews)
    view->scheduleRender();
  this->ThreeDView->scheduleRender();
}

void qMeshStudioMainWindow::renderAllNow()
{
  for (qMeshStudioSliceViewWidget* view : this->SliceViews)
    view->renderNow();
  this->ThreeDView->renderNow();
}

bool qMeshStudioMainWindow::saveScreenshot(const QString& file)
{
  QApplication::processEvents();
  this->renderAllNow();
  QApplication::processEvents();
  QPixmap pixmap = this->grab();
  {
    // The views are native windows, which a widget grab leaves empty: each paints its own frame.
    QPainter painter(&pixmap);
    std::vector<QVTKOpenGLStereoWidget*> views{ this->ThreeDView->renderWidget() };
    for (qMeshStudioSliceViewWidget* view : this->SliceViews)
      views.push_back(view->renderWidget());
    for (QVTKOpenGLStereoWidget* view : views)
      if (view->isVisible())
        painter.drawImage(QRect(view->mapTo(this, QPoint(0, 0)), view->size()), view->grabFramebuffer());
  }
  if (pixmap.isNull() || !pixmap.save(file, "PNG"))
  {
    this->showMessage("Cannot write the screenshot " + file, true);
    return false;
  }
  return true;
}

bool qMeshStudioMainWindow::runTask(const QString& title,
                                    std::function<void(const std::atomic<bool>&, const std::function<void(double)>&)> work,
                                    std::function<void(const QString&)> finished)
{
  if (this->TaskRunning)
    return false;
  this->TaskRunning = true;
  this->TaskCancelled = std::make_shared<std::atomic<bool>>(false);
  this->Progress->setValue(0);
  this->Progress->show();
  this->CancelButton->show();
  this->CancelButton->setEnabled(true);
  this->showMessage(title + "...", false);
  emit this->App->taskRunningChanged(true);

  auto* watcher = new QFutureWatcher<QString>(this);
  std::shared_ptr<std::atomic<bool>> cancelled = this->TaskCancelled;
  QPointer<QProgressBar> bar = this->Progress;
  auto progress = [bar](double fraction) {
    QMetaObject::invokeMethod(bar, [bar, fraction] {
      if (bar)
        bar->setValue(static_cast<int>(1000 * std::clamp(fraction, 0.0, 1.0)));
    }, Qt::QueuedConnection);
  };
  connect(watcher, &QFutureWatcher<QString>::finished, this, [this, watcher, title, finished] {
    const QString error = watcher->result();
    watcher->deleteLater();
    this->TaskRunning = false;
    this->Progress->hide();
    this->CancelButton->hide();
    this->showMessage(error.isEmpty() ? title + ": done" : title + ": " + error, false);
    if (finished)
      finished(error);
    emit this->App->taskRunningChanged(false);
    if (this->SceneDirtyDuringTask)
      this->refreshFromScene();
  });
  this->Task = QtConcurrent::run([work = std::move(work), cancelled, progress]() -> QString {
    try
    {
      work(*cancelled, progress);
      return QString(); // finished: a Cancel that came too late changes nothing
    }
    catch (const std::exception& e)
    {
      return *cancelled ? QString("Cancelled") : QString::fromUtf8(e.what());
    }
  });
  watcher->setFuture(this->Task);
  return true;
}

void qMeshStudioMainWindow::cancelTask()
{
  if (this->TaskRunning && this->TaskCancelled)
  {
    *this->TaskCancelled = true;
    this->CancelButton->setEnabled(false);
    this->showMessage("Cancelling...", false);
  }
}

void qMeshStudioMainWindow::closeEvent(QCloseEvent* event)
{
  if (this->TaskRunning)
  {
    // The task's thread uses the scene: stop it before the window goes.
    this->cancelTask();
    while (this->TaskRunning)
      QApplication::processEvents(QEventLoop::WaitForMoreEvents, 50);
  }
  event->accept();
}
