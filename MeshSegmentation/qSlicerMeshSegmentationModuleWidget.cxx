#include "qSlicerMeshSegmentationModuleWidget.h"

#include "MeshSegIcosphere.h"
#include "MeshSegMeshIO.h"
#include "MeshSegNodeAdapters.h"
#include "MeshSegSceneLoading.h"
#include "MeshSegSegmentations.h"
#include "qMeshSegEdgeDetectionWidget.h"
#include "qMeshSegEditSettings.h"
#include "qMeshSegHistoryWidget.h"
#include "qMeshSegOptimisationWidget.h"
#include "qMeshSegSetMeshDialog.h"
#include "qMeshSegSliceCutEditor.h"
#include "qMeshSegThreeDEditor.h"
#include "qMeshSegTransformDeformWidget.h"
#include "qMeshStudioModuleInterface.h"
#include "vtkMRMLEdgeMapNode.h"
#include "vtkMRMLMeshDisplayNode.h"
#include "vtkMRMLMeshNode.h"
#include "vtkMRMLMeshSegVolumeNode.h"
#include "vtkMRMLVolumeSequenceNode.h"
#include "vtkMeshSegScene.h"
#include "vtkSlicerMeshSegmentationLogic.h"

#include <QAction>
#include <QApplication>
#include <QActionGroup>
#include <QCheckBox>
#include <QColorDialog>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QGridLayout>
#include <QGroupBox>
#include <QInputDialog>
#include <QMessageBox>
#include <QLabel>
#include <QPushButton>
#include <QPointer>
#include <QScrollArea>
#include <QScrollBar>
#include <QSlider>
#include <QSpinBox>
#include <QSplitter>
#include <QThread>
#include <QTimer>
#include <QToolBar>
#include <QVBoxLayout>
#include <QVTKOpenGLStereoWidget.h>

#include <itkImage.h>
#include <vtkCallbackCommand.h>
#include <vtkPolyData.h>

#include <QLineEdit>

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

namespace {
const char* const MeshFilter = "Meshes (*.obj *.stl *.ply *.off *.vtk *.vtp)";

/// An operation's label, or what the user is told when it had nothing to do (no undo step).
QString ResultMessage(const vtkSlicerMeshSegmentationLogic::OptimisationResult& result, const QString& nothingToDo)
{
  if (result.label.empty())
    return nothingToDo;
  QString message = QString::fromStdString(result.label);
  if (result.selfIntersectionsPrevented)
    message += QString(" (scaled back to %1 %: all of it would have made the surface cross itself)").arg(100.0 * result.scaledTo, 0, 'f', 0);
  return message;
}
} // namespace

qSlicerMeshSegmentationModuleWidget::qSlicerMeshSegmentationModuleWidget(qMeshStudioApplication* app, QWidget* parent)
  : QWidget(parent)
  , App(app)
{
  this->Logic = vtkSmartPointer<vtkSlicerMeshSegmentationLogic>::New();
  this->Logic->SetScene(app->scene());
  this->Logic->SetUpdatesEdgesItself(false); // updateEdgesInBackground: no drop waits for the edges
  this->Settings = new qMeshSegEditSettings(this);

  // The toolbar (undo, redo, the modes) on top; the areas of figure 5.6 scroll; the history and
  // the last message stay in sight below them.
  auto* outer = new QVBoxLayout(this);
  outer->setContentsMargins(0, 0, 0, 0);
  this->ToolBar = new QToolBar("Mesh Segmentation", this);
  this->ToolBar->setToolButtonStyle(Qt::ToolButtonTextOnly);
  outer->addWidget(this->ToolBar);
  this->ModeBar = new QToolBar("Modes", this);
  this->ModeBar->setToolButtonStyle(Qt::ToolButtonTextOnly);
  outer->addWidget(this->ModeBar);
  auto* splitter = new QSplitter(Qt::Vertical, this);
  outer->addWidget(splitter, 1);
  auto* scroll = new QScrollArea(splitter);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  auto* content = new QWidget(scroll);
  auto* layout = new QVBoxLayout(content);
  scroll->setWidget(content);

  this->buildMeshArea();
  layout->addWidget(this->MeshSelector->parentWidget());
  this->TransformDeform = new qMeshSegTransformDeformWidget(this->Settings, content);
  this->Optimisation = new qMeshSegOptimisationWidget(this->Settings, content);
  this->EdgeDetection = new qMeshSegEdgeDetectionWidget(content);
  layout->addWidget(this->TransformDeform);
  layout->addWidget(this->Optimisation);
  layout->addWidget(this->EdgeDetection);
  layout->addStretch();
  // As wide as the areas need: no horizontal scrolling.
  scroll->setMinimumWidth(content->minimumSizeHint().width() + scroll->verticalScrollBar()->sizeHint().width() + 4);

  auto* bottom = new QWidget(splitter);
  auto* bottomLayout = new QVBoxLayout(bottom);
  bottomLayout->setContentsMargins(0, 0, 0, 0);
  this->History = new qMeshSegHistoryWidget(bottom);
  bottomLayout->addWidget(this->History, 1);
  this->Status = new QLabel(bottom);
  this->Status->setObjectName("MeshSegmentationStatus");
  this->Status->setWordWrap(true);
  bottomLayout->addWidget(this->Status);
  splitter->addWidget(scroll);
  splitter->addWidget(bottom);
  splitter->setStretchFactor(0, 3);
  splitter->setStretchFactor(1, 1);
  splitter->setCollapsible(1, false);

  // The editors in the host's views.
  for (int v = 0; v < app->sliceViewCount(); ++v)
  {
    qMeshStudioSliceView* view = app->sliceView(v);
    qMeshSegSliceViewHooks hooks;
    hooks.eventWidget = view->renderWidget();
    hooks.renderer = view->renderer();
    hooks.axis = [view] { return view->axis(); };
    hooks.sliceIndex = [view] { return view->sliceIndex(); };
    hooks.displayToSlice = [view](const QPoint& pixel, double world[3]) { return view->displayToSlice(pixel, world); };
    hooks.renderNow = [view] { view->renderNow(); };
    auto* editor = new qMeshSegSliceCutEditor(this->Logic, this->Settings, hooks, this);
    this->SliceEditors.push_back(editor);
    connect(view, &qMeshStudioSliceView::sliceIndexChanged, editor, [editor] { editor->refresh(); });
    connect(editor, &qMeshSegSliceCutEditor::guardScaledBack, this, [this](double scaledTo) {
      this->showStatus(QString("%1: scaled back to %2 % of the drag, because all of it would have made the surface "
                               "cross itself. The orange mark is where the mesh stopped, the line leads to where you "
                               "dropped.")
                         .arg(this->statusText())
                         .arg(100.0 * scaledTo, 0, 'f', 0),
                       false);
    });
    connect(editor, &qMeshSegSliceCutEditor::meshMoved, this, [this, editor] {
      // The dragged view rendered itself; the others follow, coalesced.
      for (qMeshSegSliceCutEditor* other : this->SliceEditors)
        if (other != editor)
          other->scheduleFollow();
      this->App->threeDView()->scheduleRender(); // the 3D highlights share the mesh's points
    });
    connect(editor, &qMeshSegSliceCutEditor::operationFinished, this, [this, view](const QString& label) {
      if (!label.isEmpty())
        this->showStatus(label, false);
      this->refreshAll(view); // the dropped-on view first, the others in turn
    });
    connect(editor, &qMeshSegSliceCutEditor::areaChanged, this, [this](const std::vector<int>& area) {
      this->ThreeDEditor->setArea(area);
      this->App->threeDView()->scheduleRender();
    });
    connect(editor, &qMeshSegSliceCutEditor::message, this, &qSlicerMeshSegmentationModuleWidget::showStatus);
    connect(editor, &qMeshSegSliceCutEditor::sphereRequested, this, &qSlicerMeshSegmentationModuleWidget::addStartSphere);
    connect(editor, &qMeshSegSliceCutEditor::growRequested, this, &qSlicerMeshSegmentationModuleWidget::growStart);
  }
  qMeshStudioView* threeD = app->threeDView();
  this->ThreeDEditor = new qMeshSegThreeDEditor(this->Logic, this->Settings, threeD->renderWidget(), threeD->renderer(),
                                                [threeD] { threeD->renderNow(); }, this);
  connect(this->ThreeDEditor, &qMeshSegThreeDEditor::meshMoved, this, [this] {
    for (qMeshSegSliceCutEditor* editor : this->SliceEditors)
      editor->scheduleFollow();
  });
  connect(this->ThreeDEditor, &qMeshSegThreeDEditor::operationFinished, this, [this](const QString& label) {
    if (!label.isEmpty())
      this->showStatus(label, false);
    this->refreshAll();
  });
  connect(this->ThreeDEditor, &qMeshSegThreeDEditor::message, this, &qSlicerMeshSegmentationModuleWidget::showStatus);

  // Sticky Edges turned on finds its edges now, not at the next drop.
  connect(this->Settings, &qMeshSegEditSettings::deformationOptionsChanged, this,
          &qSlicerMeshSegmentationModuleWidget::updateEdgesInBackground);

  // The panel's requests.
  connect(this->Optimisation, &qMeshSegOptimisationWidget::smoothRequested, this,
          [this](meshseg::SmoothingMethod method, int iterations) {
            this->runOperation("Smoothing", [this, method, iterations] {
              return ResultMessage(this->Logic->Smooth(method, iterations),
                                   "Smoothing: nothing to do (no vertex would move, or every move would make the "
                                   "surface cross itself)");
            });
          });
  connect(this->Optimisation, &qMeshSegOptimisationWidget::decimateRequested, this, [this](double threshold) {
    this->runOperation("Decimation", [this, threshold] {
      return ResultMessage(this->Logic->Decimate(threshold),
                           QString("Decimation: nothing to do (no vertex is below the visual importance %1)").arg(threshold));
    });
  });
  connect(this->Optimisation, &qMeshSegOptimisationWidget::subdivideRequested, this, [this] {
    const std::vector<int> faces(this->Settings->markedFaces().begin(), this->Settings->markedFaces().end());
    this->runOperation("Subdivision", [this, faces] {
      return ResultMessage(this->Logic->Subdivide(faces),
                           faces.empty() ? QString("Subdivision: nothing to do (no triangle is marked, and no edge of "
                                                   "the mesh is sharper than 40 degrees; mark triangles in the 3D view)")
                                         : QString("Subdivision: nothing to do for the marked triangles"));
    });
  });
  connect(this->Optimisation, &qMeshSegOptimisationWidget::interpolateRequested, this, [this] {
    vtkMRMLMeshNode* node = this->Logic->GetActiveMesh();
    const int vertex = this->Settings->interpolationVertex();
    if (!node || vertex < 0)
    {
      this->showStatus("Interpolation: nothing to do: mark the vertex with i + click and its sampling triangles with "
                       "clicks in the 3D view first",
                       false);
      return;
    }
    // Sec. 5.4.5: every vertex of a marked triangle samples the surface.
    const meshseg::SurfaceMesh& mesh = node->GetMesh();
    std::set<int> sampling;
    for (int f : this->Settings->markedFaces())
      if (f >= 0 && static_cast<size_t>(f) < mesh.n_faces())
        for (const auto vh : mesh.fv_range(mesh.face_handle(f)))
          if (vh.idx() != vertex)
            sampling.insert(vh.idx());
    const std::vector<int> samples(sampling.begin(), sampling.end());
    this->runOperation("Interpolation", [this, vertex, samples] {
      return ResultMessage(this->Logic->Interpolate(vertex, samples), "Interpolation: nothing to do (the vertex is already there)");
    });
  });
  connect(this->EdgeDetection, &qMeshSegEdgeDetectionWidget::detectRequested, this, &qSlicerMeshSegmentationModuleWidget::detectEdges);
  connect(this->EdgeDetection, &qMeshSegEdgeDetectionWidget::overlayChanged, this, [this](bool visible, bool byClass) {
    for (qMeshSegSliceCutEditor* editor : this->SliceEditors)
      editor->setEdgeOverlay(visible, byClass);
  });
  // 4D (sec. 5.4.4): Set Mesh, Prop. Start / Prop. End, Weight Deform; and Track Mesh.
  connect(this->TransformDeform, &qMeshSegTransformDeformWidget::setMeshRequested, this, [this] {
    vtkMRMLVolumeSequenceNode* sequence = this->Logic->GetActiveSequence();
    if (!sequence)
      return;
    QStringList names;
    for (int i = 0; i < sequence->GetNumberOfItems(); ++i)
      names << QString("%1: %2 (%3)").arg(i).arg(QString::fromStdString(sequence->GetIndexValue(i)),
                                              QString::fromStdString(sequence->GetVolume(i)->GetName()));
    qMeshSegSetMeshDialog dialog(names, this->Logic->GetActiveItem(), this);
    if (dialog.exec() != QDialog::Accepted || dialog.chosenItems().empty())
      return;
    try
    {
      this->showStatus(QString::fromStdString(this->Logic->SetMeshTo(dialog.chosenItems())), false);
    }
    catch (const std::exception& e)
    {
      this->showStatus(e.what(), true);
    }
    this->refreshAll();
  });
  connect(this->TransformDeform, &qMeshSegTransformDeformWidget::propagationStartRequested, this, [this] {
    this->Logic->StartRecording();
    this->TransformDeform->setRecording(true);
    this->showStatus("Recording: the deformations and transformations from now on are propagated at Prop. End", false);
  });
  connect(this->TransformDeform, &qMeshSegTransformDeformWidget::propagationEndRequested, this, [this] {
    const std::vector<meshseg::OperationRecord> operations = this->Logic->StopRecording();
    this->TransformDeform->setRecording(false);
    if (operations.empty())
    {
      this->showStatus("Nothing was recorded: nothing to propagate", false);
      return;
    }
    const bool weighted = this->TransformDeform->weightDeform();
    this->runOperation("Propagation", [this, operations, weighted] {
      const auto result = this->Logic->Propagate(operations, {}, weighted);
      int skipped = 0;
      for (int s : result.skipped)
        skipped += s;
      return QString("%1 in %2 s%3")
        .arg(QString::fromStdString(result.label))
        .arg(result.seconds, 0, 'f', 1)
        .arg(skipped ? QString(" (%1 left out on far or missed items)").arg(skipped) : QString());
    });
  });
  connect(this->TransformDeform, &qMeshSegTransformDeformWidget::trackMeshRequested, this, [this] {
    this->runOperation("Track Mesh", [this] {
      const auto result = this->Logic->TrackMesh();
      const double largest =
        result.largestMove.empty() ? 0.0 : *std::max_element(result.largestMove.begin(), result.largestMove.end());
      return QString("%1 in %2 s (largest move %3 mm)")
        .arg(QString::fromStdString(result.label))
        .arg(result.seconds, 0, 'f', 1)
        .arg(largest, 0, 'f', 1);
    });
  });
  connect(this->History, &qMeshSegHistoryWidget::undoRequested, this, &qSlicerMeshSegmentationModuleWidget::undo);
  connect(this->History, &qMeshSegHistoryWidget::redoRequested, this, &qSlicerMeshSegmentationModuleWidget::redo);
  connect(this->History, &qMeshSegHistoryWidget::goToRequested, this, [this](int done) {
    // Step by step; a step that cannot be restored (or a running task) ends the walk there.
    while (static_cast<int>(this->Logic->GetHistoryLabels().size()) > done && this->restoreStep(false))
      ;
    while (static_cast<int>(this->Logic->GetHistoryLabels().size()) < done && this->restoreStep(true))
      ;
  });
  connect(this->Settings, &qMeshSegEditSettings::modeChanged, this, [this](qMeshSegEditSettings::Mode mode) {
    // Sec. 5.4.3: a deformation method edits in the slice views.
    if (mode == qMeshSegEditSettings::Mode::SimpleDeformation || mode == qMeshSegEditSettings::Mode::NormalsDeformation)
      this->showStatus("Click on or near the pink cut in a slice view to set the centre, shift+wheel for the kernel "
                       "size, right drag to deform",
                       false);
    else if (mode != qMeshSegEditSettings::Mode::Navigate)
      this->showStatus("Right drag in a view to transform the mesh", false);
  });

  // Undo and redo for the whole window.
  this->UndoAction = new QAction("Undo", this);
  this->UndoAction->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Z));
  this->UndoAction->setShortcutContext(Qt::WindowShortcut);
  connect(this->UndoAction, &QAction::triggered, this, &qSlicerMeshSegmentationModuleWidget::undo);
  this->RedoAction = new QAction("Redo", this);
  this->RedoAction->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z));
  this->RedoAction->setShortcutContext(Qt::WindowShortcut);
  connect(this->RedoAction, &QAction::triggered, this, &qSlicerMeshSegmentationModuleWidget::redo);
  this->addAction(this->UndoAction);
  this->addAction(this->RedoAction);
  this->buildToolBar();
  this->addFileMenuActions();

  // Follow the host and the scene.
  connect(app, &qMeshStudioApplication::displayedVolumeChanged, this, [this] { this->syncActive(); });
  connect(app, &qMeshStudioApplication::taskRunningChanged, this, [this](bool running) { this->setEditingEnabled(!running); });
  this->FollowTimer = new QTimer(this);
  this->FollowTimer->setSingleShot(true);
  this->FollowTimer->setInterval(50);
  connect(this->FollowTimer, &QTimer::timeout, this, [this] { this->refreshAll(); });
  this->SyncTimer = new QTimer(this);
  this->SyncTimer->setSingleShot(true);
  this->SyncTimer->setInterval(0);
  connect(this->SyncTimer, &QTimer::timeout, this, [this] { this->syncActive(); });
  this->SceneObserver = vtkSmartPointer<vtkCallbackCommand>::New();
  this->SceneObserver->SetClientData(this);
  this->SceneObserver->SetCallback(&qSlicerMeshSegmentationModuleWidget::SceneCallback);
  for (unsigned long event : { vtkMeshSegScene::NodeAddedEvent, vtkMeshSegScene::NodeRemovedEvent,
                               vtkMeshSegScene::NodeModifiedEvent })
    app->scene()->AddObserver(event, this->SceneObserver);

  this->updateMeshList();
  this->syncActive();
}

qSlicerMeshSegmentationModuleWidget::~qSlicerMeshSegmentationModuleWidget()
{
  this->App->scene()->RemoveObserver(this->SceneObserver);
  // The editors cancel a live drag (mesh restored) before the logic goes.
  for (qMeshSegSliceCutEditor* editor : this->SliceEditors)
    delete editor;
  delete this->ThreeDEditor;
}

void qSlicerMeshSegmentationModuleWidget::buildToolBar()
{
  using Mode = qMeshSegEditSettings::Mode;
  this->UndoAction->setToolTip("Undo the last step (ctrl+z)");
  this->RedoAction->setToolTip("Redo the last undone step (ctrl+shift+z)");
  this->ToolBar->addAction(this->UndoAction);
  this->ToolBar->addAction(this->RedoAction);
  this->ToolBar->addSeparator();
  QAction* sphere = this->ToolBar->addAction("Place sphere");
  sphere->setShortcut(QKeySequence(Qt::Key_P));
  sphere->setShortcutContext(Qt::WindowShortcut);
  sphere->setToolTip("Place start sphere (p): the next left click in a slice view puts it there; Escape stops");
  sphere->setObjectName("Place start sphere");
  connect(sphere, &QAction::triggered, this, [this] { this->Settings->setPlacingSphere(!this->Settings->isPlacingSphere()); });
  QAction* grow = this->ToolBar->addAction("Grow");
  grow->setShortcut(QKeySequence(Qt::Key_G));
  grow->setShortcutContext(Qt::WindowShortcut);
  grow->setToolTip("Grow from click (g): the next left click in a slice view grows a start mesh from the image there; "
                   "Escape stops");
  grow->setObjectName("Grow from click");
  connect(grow, &QAction::triggered, this, [this] { this->Settings->setGrowing(!this->Settings->isGrowing()); });
  // The modes of the Transform / Deform area, one key each (keys 1 to 6).
  auto* modes = new QActionGroup(this);
  const struct
  {
    Mode mode;
    const char* text;
    const char* name;
  } entries[] = {
    { Mode::Navigate, "Nav", "Navigate" },           { Mode::Translate, "Move", "Translate" },
    { Mode::Rotate, "Rot", "Rotate" },               { Mode::Scale, "Scale", "Scale" },
    { Mode::SimpleDeformation, "Deform", "Simple deformation" },
    { Mode::NormalsDeformation, "Normals", "Deformation using the normals" },
  };
  int key = 1;
  for (const auto& entry : entries)
  {
    QAction* action = this->ModeBar->addAction(entry.name);
    action->setIconText(entry.text); // the short name on the button, the full one in menus and Help
    action->setCheckable(true);
    action->setData(static_cast<int>(entry.mode));
    action->setShortcut(QKeySequence(QString::number(key++)));
    action->setShortcutContext(Qt::WindowShortcut);
    action->setToolTip(QString("%1 (%2)").arg(entry.name, action->shortcut().toString()));
    action->setObjectName(QString("mode ") + entry.name);
    modes->addAction(action);
    this->ModeActions.push_back(action);
    connect(action, &QAction::triggered, this, [this, mode = entry.mode] { this->Settings->setMode(mode); });
  }
  auto showMode = [this] {
    for (QAction* action : this->ModeActions)
      action->setChecked(action->data().toInt() == static_cast<int>(this->Settings->mode()));
  };
  connect(this->Settings, &qMeshSegEditSettings::modeChanged, this, showMode);
  showMode();
}

void qSlicerMeshSegmentationModuleWidget::buildMeshArea()
{
  auto* box = new QGroupBox("Mesh", this);
  auto* grid = new QGridLayout(box);
  this->MeshSelector = new QComboBox(box);
  this->MeshSelector->setToolTip("The mesh being segmented, one of the scene's meshes (for a 4D data set, the "
                                 "displayed volume's own mesh)");
  this->RenameButton = new QPushButton("Rename...", box);
  QPushButton* rename = this->RenameButton;
  rename->setToolTip("Rename the chosen mesh");
  this->DeleteButton = new QPushButton("Delete", box);
  this->DeleteButton->setToolTip("Remove the chosen mesh from the scene (its history goes with it)");
  auto* load = new QPushButton("Load...", box);
  load->setToolTip("Load a mesh (OBJ, STL, PLY, OFF, VTK, VTP; millimetres, LPS) and edit it");
  this->SaveButton = new QPushButton("Save...", box);
  QPushButton* save = this->SaveButton;
  save->setToolTip("Save the mesh being segmented");
  this->Visible3D = new QCheckBox("3D", box);
  this->Visible3D->setToolTip("Show the mesh in the 3D view");
  this->Visible2D = new QCheckBox("Slices", box);
  this->Visible2D->setToolTip("Show the mesh's cut in the slice views");
  this->ColourButton = new QPushButton("Colour...", box);
  this->ColourButton->setToolTip("The mesh's colour in the 3D view and of its cut in the slice views");
  this->Opacity = new QSlider(Qt::Horizontal, box);
  this->Opacity->setRange(0, 100);
  this->Opacity->setToolTip("The mesh's opacity in the 3D view and of its cut in the slice views (%)");
  this->SphereRadius = new QDoubleSpinBox(box);
  this->SphereRadius->setRange(0.5, 500.0);
  this->SphereRadius->setValue(10.0);
  this->SphereRadius->setSuffix(" mm");
  this->SphereRadius->setToolTip("Radius of the start sphere (20480 triangles, sec. 6.2.2)");
  this->PlaceSphere = new QPushButton("Place start sphere", box);
  this->PlaceSphere->setCheckable(true);
  this->PlaceSphere->setToolTip("Then click in a slice view: a start sphere is placed at that point (p; Escape stops)");
  this->GrowStart = new QPushButton("Grow from click", box);
  this->GrowStart->setCheckable(true);
  this->GrowStart->setToolTip("Then click on the structure in a slice view: the region of similar intensity around "
                              "the click, within 10 to 40 mm, becomes the start mesh (g; Escape stops). It replaces "
                              "the active mesh (one undo step), or is a new mesh in a bare start");
  grid->addWidget(this->MeshSelector, 0, 0, 1, 4);
  grid->addWidget(rename, 1, 0, 1, 2);
  grid->addWidget(this->DeleteButton, 1, 2, 1, 2);
  grid->addWidget(load, 2, 0, 1, 2);
  grid->addWidget(save, 2, 2, 1, 2);
  grid->addWidget(this->Visible3D, 3, 0);
  grid->addWidget(this->Visible2D, 3, 1);
  grid->addWidget(this->ColourButton, 3, 2);
  grid->addWidget(this->Opacity, 3, 3);
  grid->addWidget(this->SphereRadius, 4, 0, 1, 2);
  grid->addWidget(this->PlaceSphere, 4, 2, 1, 2);
  grid->addWidget(this->GrowStart, 5, 2, 1, 2);
  this->LabelValue = new QSpinBox(box);
  this->LabelValue->setRange(0, 16777216);
  this->LabelValue->setSpecialValueText("auto");
  this->LabelValue->setToolTip("The segment's label value in exported labelmaps and .seg.nrrd files (auto: the "
                               "smallest free one on export)");
  grid->addWidget(new QLabel("Label value", box), 6, 0, 1, 2);
  grid->addWidget(this->LabelValue, 6, 2, 1, 2);
  connect(this->LabelValue, QOverload<int>::of(&QSpinBox::valueChanged), this, [this](int value) {
    if (vtkMRMLMeshNode* mesh = this->chosenMesh())
    {
      meshseg::SegmentProperties properties = mesh->GetSegmentProperties();
      properties.labelValue = value;
      mesh->SetSegmentProperties(properties);
    }
  });
  connect(rename, &QPushButton::clicked, this, [this] {
    vtkMRMLMeshNode* mesh = this->chosenMesh();
    if (!mesh)
      return;
    bool ok = false;
    const QString name = QInputDialog::getText(this, "Rename mesh", "Name", QLineEdit::Normal,
                                               QString::fromStdString(mesh->GetName()), &ok);
    if (ok)
      this->renameMesh(name);
  });
  connect(this->DeleteButton, &QPushButton::clicked, this, [this] {
    vtkMRMLMeshNode* mesh = this->chosenMesh();
    if (!mesh)
      return;
    if (QMessageBox::question(this, "Delete mesh",
                              QString("Remove %1 from the scene? Its history goes with it.").arg(QString::fromStdString(mesh->GetName()))) ==
        QMessageBox::Yes)
      this->deleteMesh();
  });
  connect(this->Visible3D, &QCheckBox::toggled, this, [this](bool on) {
    if (vtkMRMLMeshDisplayNode* display = this->chosenDisplay())
      display->SetVisibility3D(on);
  });
  connect(this->Visible2D, &QCheckBox::toggled, this, [this](bool on) {
    if (vtkMRMLMeshDisplayNode* display = this->chosenDisplay())
    {
      display->SetVisibility2D(on);
      this->refreshAll();
    }
  });
  connect(this->Opacity, &QSlider::valueChanged, this, [this](int percent) {
    if (vtkMRMLMeshDisplayNode* display = this->chosenDisplay())
    {
      display->SetOpacity(percent / 100.0);
      this->refreshAll();
    }
  });
  connect(this->ColourButton, &QPushButton::clicked, this, [this] {
    vtkMRMLMeshDisplayNode* display = this->chosenDisplay();
    if (!display)
      return;
    const auto& c = display->GetColor();
    const QColor chosen = QColorDialog::getColor(QColor::fromRgbF(c[0], c[1], c[2]), this, "Mesh colour");
    if (chosen.isValid())
      this->setMeshColour(chosen);
  });
  connect(load, &QPushButton::clicked, this, [this] {
    const QString file = QFileDialog::getOpenFileName(this, "Load Mesh", QString(), MeshFilter);
    if (!file.isEmpty())
      this->loadMesh(file);
  });
  connect(save, &QPushButton::clicked, this, [this] {
    const QString file = QFileDialog::getSaveFileName(this, "Save Mesh", QString(), MeshFilter);
    if (!file.isEmpty())
      this->saveMesh(file);
  });
  connect(this->PlaceSphere, &QPushButton::toggled, this->Settings, &qMeshSegEditSettings::setPlacingSphere);
  connect(this->Settings, &qMeshSegEditSettings::placingSphereChanged, this->PlaceSphere, &QPushButton::setChecked);
  connect(this->GrowStart, &QPushButton::toggled, this->Settings, &qMeshSegEditSettings::setGrowing);
  connect(this->Settings, &qMeshSegEditSettings::kernelFollowsMeshChanged, this, [this](bool on) {
    if (on) // Auto ticked again: the mesh's kernel now, not at the next operation
    {
      this->AutoKernelFrom = {};
      this->updateAutomaticKernel();
    }
  });
  connect(this->Settings, &qMeshSegEditSettings::growingChanged, this->GrowStart, &QPushButton::setChecked);
  connect(this->MeshSelector, QOverload<int>::of(&QComboBox::activated), this, [this](int) {
    // The user's choice: it becomes the displayed volume's mesh.
    this->makeActive(this->chosenMesh());
  });
}

void qSlicerMeshSegmentationModuleWidget::makeActive(vtkMRMLMeshNode* mesh)
{
  vtkMRMLMeshSegVolumeNode* volume = this->App->displayedVolume();
  vtkMRMLVolumeSequenceNode* sequence = this->App->displayedSequence();
  if (!mesh || !volume)
    return;
  try
  {
    this->Syncing = true;
    if (sequence)
      this->Logic->SetActive(mesh, sequence, sequence->GetCurrentItem());
    else
      this->Logic->SetActive(mesh, volume);
    this->Syncing = false;
    this->Settings->clearMarks();
    this->Settings->clearCentre();
  }
  catch (const std::exception& e)
  {
    this->Syncing = false;
    this->showStatus(e.what(), true);
  }
  this->updateMeshList();
  this->refreshAll();
}

vtkMRMLMeshNode* qSlicerMeshSegmentationModuleWidget::chosenMesh() const
{
  return vtkMRMLMeshNode::SafeDownCast(this->App->scene()->GetNodeByID(this->MeshSelector->currentData().toString().toStdString()));
}

vtkMRMLMeshDisplayNode* qSlicerMeshSegmentationModuleWidget::chosenDisplay() const
{
  vtkMRMLMeshNode* mesh = this->chosenMesh();
  return mesh ? mesh->GetDisplayNode() : nullptr;
}

bool qSlicerMeshSegmentationModuleWidget::renameMesh(const QString& name)
{
  vtkMRMLMeshNode* mesh = this->chosenMesh();
  if (!mesh || name.trimmed().isEmpty())
  {
    this->showStatus("A mesh's name cannot be empty", true);
    return false;
  }
  mesh->SetName(name.trimmed().toStdString());
  this->updateMeshList();
  return true;
}

bool qSlicerMeshSegmentationModuleWidget::deleteMesh()
{
  vtkMRMLMeshNode* mesh = this->chosenMesh();
  if (!mesh)
    return false;
  if (mesh->IsLocked() || this->App->isTaskRunning())
  {
    this->showStatus("The mesh is in use; finish or cancel the operation first", true);
    return false;
  }
  const QString name = QString::fromStdString(mesh->GetName());
  this->Settings->clearMarks();
  this->Settings->clearCentre();
  this->App->scene()->RemoveNode(mesh); // the panel follows the scene event (syncActive)
  this->showStatus("Deleted " + name, false);
  return true;
}

void qSlicerMeshSegmentationModuleWidget::setMeshColour(const QColor& colour)
{
  if (vtkMRMLMeshDisplayNode* display = this->chosenDisplay())
  {
    display->SetColor({ colour.redF(), colour.greenF(), colour.blueF() });
    meshseg::SegmentProperties properties = this->chosenMesh()->GetSegmentProperties();
    properties.colorAutoGenerated = false; // the user's colour (a .seg.nrrd says so)
    this->chosenMesh()->SetSegmentProperties(properties);
    this->updateDisplayControls();
    this->refreshAll();
  }
}

void qSlicerMeshSegmentationModuleWidget::updateDisplayControls()
{
  vtkMRMLMeshDisplayNode* display = this->chosenDisplay();
  for (QWidget* control : std::initializer_list<QWidget*>{ this->Visible3D, this->Visible2D, this->ColourButton, this->Opacity,
                                                         this->RenameButton, this->DeleteButton, this->SaveButton,
                                                         this->LabelValue })
    control->setEnabled(display != nullptr);
  if (!display)
    return;
  const QSignalBlocker b3(this->Visible3D), b2(this->Visible2D), bo(this->Opacity), bl(this->LabelValue);
  this->LabelValue->setValue(this->chosenMesh()->GetSegmentProperties().labelValue);
  this->Visible3D->setChecked(display->GetVisibility3D());
  this->Visible2D->setChecked(display->GetVisibility2D());
  this->Opacity->setValue(static_cast<int>(std::lround(100.0 * display->GetOpacity())));
  const auto& c = display->GetColor();
  this->ColourButton->setStyleSheet(QString("background-color: %1").arg(QColor::fromRgbF(c[0], c[1], c[2]).name()));
}

void qSlicerMeshSegmentationModuleWidget::showPoint(const std::array<double, 3>& world)
{
  vtkMRMLMeshSegVolumeNode* volume = this->App->displayedVolume();
  if (!volume)
    return;
  const auto index = volume->PhysicalToIndex(world);
  const auto dims = volume->GetDimensions();
  for (int v = 0; v < this->App->sliceViewCount(); ++v)
  {
    qMeshStudioSliceView* view = this->App->sliceView(v);
    const long i = std::lround(index[view->axis()]);
    if (i >= 0 && i < static_cast<long>(dims[view->axis()]))
      view->setSliceIndex(static_cast<int>(i));
  }
}

QString qSlicerMeshSegmentationModuleWidget::statusText() const
{
  return this->Status->text();
}

void qSlicerMeshSegmentationModuleWidget::showStatus(const QString& text, bool error)
{
  this->Status->setText(text);
  this->Status->setStyleSheet(error ? "color: #c0392b" : "");
  if (error)
    this->App->showMessage(text, false);
}

void qSlicerMeshSegmentationModuleWidget::updateMeshList()
{
  const QSignalBlocker blocker(this->MeshSelector);
  this->MeshSelector->clear();
  for (vtkMRMLMeshSegNode* node : this->App->scene()->GetNodesByClass("vtkMRMLMeshNode"))
    this->MeshSelector->addItem(QString::fromStdString(node->GetName()), QString::fromStdString(node->GetID()));
  if (vtkMRMLMeshNode* active = this->Logic->GetActiveMesh())
    this->MeshSelector->setCurrentIndex(this->MeshSelector->findData(QString::fromStdString(active->GetID())));
  this->updateDisplayControls();
}

void qSlicerMeshSegmentationModuleWidget::syncActive()
{
  if (this->Syncing || this->App->isTaskRunning() || this->Logic->IsDragging() || this->Logic->IsTransforming())
    return;
  vtkMRMLMeshSegVolumeNode* volume = this->App->displayedVolume();
  vtkMRMLVolumeSequenceNode* sequence = this->App->displayedSequence();
  vtkMRMLMeshNode* mesh = this->Logic->GetActiveMesh();
  if (sequence && sequence->GetMesh(sequence->GetCurrentItem()))
    mesh = sequence->GetMesh(sequence->GetCurrentItem()); // the item's own mesh (sec. 4.15.1)
  if (!mesh)
  {
    const auto meshes = this->App->scene()->GetNodesByClass("vtkMRMLMeshNode");
    if (!meshes.empty())
      mesh = vtkMRMLMeshNode::SafeDownCast(meshes.back());
  }
  if (!mesh && volume && volume != this->Logic->GetActiveVolume())
  {
    // A bare start: no mesh yet, the volume is active so that a start sphere can be placed on it.
    try
    {
      this->Logic->SetActiveVolume(volume);
      this->showStatus("No mesh yet: press Place start sphere (p) or Grow from click (g) and click on the "
                       "structure in a slice view, or Load... a mesh",
                       false);
    }
    catch (const std::exception& e)
    {
      this->showStatus(e.what(), true);
    }
  }
  if (mesh && volume && (mesh != this->Logic->GetActiveMesh() || volume != this->Logic->GetActiveVolume()))
  {
    this->Syncing = true;
    try
    {
      if (sequence)
        this->Logic->SetActive(mesh, sequence, sequence->GetCurrentItem());
      else
        this->Logic->SetActive(mesh, volume);
      this->Settings->clearMarks();
      this->Settings->clearCentre();
      this->showStatus(QString("Editing %1: choose a mode on the toolbar (keys 1 to 6)")
                         .arg(QString::fromStdString(mesh->GetName())),
                       false);
    }
    catch (const std::exception& e)
    {
      this->showStatus(e.what(), true);
    }
    this->Syncing = false;
  }
  this->updateMeshList();
  this->refreshAll();
}

void qSlicerMeshSegmentationModuleWidget::updateAutomaticKernel()
{
  vtkMRMLMeshNode* mesh = this->Logic->GetActiveMesh();
  if (!this->Settings->kernelFollowsMesh() || !mesh || this->App->isTaskRunning())
    return;
  // Measured again only when the mesh changed (a pass over the whole mesh).
  const std::tuple<std::string, unsigned long, unsigned long> version{ mesh->GetID(), mesh->GetPointsVersion(),
                                                                        mesh->GetTopologyVersion() };
  if (version == this->AutoKernelFrom)
    return;
  this->AutoKernelFrom = version;
  try
  {
    this->Settings->setAutomaticKernelSize(this->Logic->AutoKernelSize());
  }
  catch (const std::exception&)
  {
    // a mesh that encloses no volume: the kernel stays as it is
  }
}

void qSlicerMeshSegmentationModuleWidget::updateHistory()
{
  this->updateAutomaticKernel(); // after every operation and change of the active mesh
  this->History->setHistory(this->Logic->GetHistoryLabels(), this->Logic->GetRedoLabels());
  this->UndoAction->setEnabled(this->Logic->CanUndo() && !this->App->isTaskRunning());
  this->RedoAction->setEnabled(this->Logic->CanRedo() && !this->App->isTaskRunning());
  vtkMRMLVolumeSequenceNode* sequence = this->Logic->GetActiveSequence();
  this->TransformDeform->setFourDEnabled(sequence != nullptr,
                                         sequence && sequence->GetKind() == vtkMRMLVolumeSequenceNode::Kind::Time);
  this->TransformDeform->setRecording(this->Logic->IsRecording());
}

void qSlicerMeshSegmentationModuleWidget::refreshAll(qMeshStudioView* first)
{
  this->FollowTimer->stop();
  if (this->App->isTaskRunning())
    return;
  if (first)
  {
    // After a drop: the view the user looks at first (its cut and its render), the rest from the
    // event loop.
    for (int v = 0; v < this->App->sliceViewCount(); ++v)
      if (this->App->sliceView(v) == first)
        this->SliceEditors[static_cast<size_t>(v)]->refresh();
    first->renderNow();
    this->updateHistory(); // the new step is listed at once
    const unsigned long turn = ++this->RefreshTurn; // a newer refresh makes this one's rest moot
    QTimer::singleShot(0, this, [this, turn, view = QPointer<qMeshStudioView>(first)] {
      if (turn == this->RefreshTurn)
        this->refreshRest(view);
    });
    return;
  }
  this->refreshRest(nullptr);
}

void qSlicerMeshSegmentationModuleWidget::refreshRest(qMeshStudioView* rendered)
{
  for (qMeshSegSliceCutEditor* editor : this->SliceEditors)
    editor->refresh();
  this->ThreeDEditor->refresh();
  this->updateHistory();
  if (vtkMRMLEdgeMapNode* map = this->Logic->GetEdgeMap())
    this->EdgeDetection->setStatus(QString("%1 edge voxels in %2 classes (%3)")
                                     .arg(map->GetEdges().size())
                                     .arg(map->GetNumberOfClasses())
                                     .arg(QString::fromStdString(map->GetDescription())));
  this->renderInTurn(rendered);
  // From the event loop: a walk through the history finishes before a task would stop it.
  QTimer::singleShot(0, this, &qSlicerMeshSegmentationModuleWidget::updateEdgesInBackground);
}

void qSlicerMeshSegmentationModuleWidget::updateEdgesInBackground()
{
  if (!this->Settings->stickyEdges() || this->App->isTaskRunning() || !this->Logic->EdgesNeedUpdate())
    return;
  const vtkMRMLMeshNode* mesh = this->Logic->GetActiveMesh();
  const QString attempt = QString("%1 %2 %3 %4")
                            .arg(QString::fromStdString(mesh->GetID()))
                            .arg(QString::fromStdString(this->Logic->GetActiveVolume()->GetID()))
                            .arg(mesh->GetTopologyVersion())
                            .arg(mesh->GetPointsVersion());
  if (attempt == this->EdgeUpdateAttempt)
    return; // a Cancel, or a mesh outside the volume, is not retried until the mesh changes
  this->EdgeUpdateAttempt = attempt;
  const QString status = this->statusText();
  this->runOperation("Edge detection for Sticky Edges", [this, status] {
    if (!this->Logic->UpdateEdges())
      return status;
    const QString found = QString("edges found around the mesh: %1 edge voxels").arg(this->Logic->GetEdgeMap()->GetEdges().size());
    return status.isEmpty() ? found : status + " (" + found + ")";
  });
}

void qSlicerMeshSegmentationModuleWidget::renderInTurn(qMeshStudioView* rendered)
{
  // One view per event: each from the event loop after the one before, so that the mouse and keys
  // are served between two renders (a software-rendered view takes 20 to 50 ms; all four at once
  // blocked the window for 100 to 400 ms after every drop). A newer refresh replaces the views
  // still waiting.
  this->ViewsToRender.clear();
  for (int v = 0; v < this->App->sliceViewCount(); ++v)
    if (this->App->sliceView(v) != rendered)
      this->ViewsToRender.emplace_back(this->App->sliceView(v));
  this->ViewsToRender.emplace_back(this->App->threeDView());
  this->renderNextView();
}

void qSlicerMeshSegmentationModuleWidget::renderNextView()
{
  if (this->ViewsToRender.empty())
    return;
  const QPointer<qMeshStudioView> view = this->ViewsToRender.front();
  this->ViewsToRender.erase(this->ViewsToRender.begin());
  if (view)
    view->renderNow();
  if (!this->ViewsToRender.empty())
    QTimer::singleShot(0, this, &qSlicerMeshSegmentationModuleWidget::renderNextView);
}

void qSlicerMeshSegmentationModuleWidget::SceneCallback(vtkObject*, unsigned long event, void* clientData, void* callData)
{
  auto* self = static_cast<qSlicerMeshSegmentationModuleWidget*>(clientData);
  if (QThread::currentThread() != self->thread())
    return; // a task's thread: the panel refreshes when the task has finished
  self->onSceneEvent(event, callData);
}

void qSlicerMeshSegmentationModuleWidget::onSceneEvent(unsigned long event, void* node)
{
  if (this->App->isTaskRunning())
    return;
  auto* mrmlNode = static_cast<vtkMRMLMeshSegNode*>(node);
  if (event == vtkMeshSegScene::NodeModifiedEvent)
  {
    // A change made elsewhere (or the logic's own commit): the panel and views follow, coalesced.
    // A live drag redraws its own view.
    bool dragging = false;
    for (qMeshSegSliceCutEditor* editor : this->SliceEditors)
      dragging = dragging || editor->isDragging();
    // Every segment's cut is drawn in its colour: another mesh or a display changing shows too.
    if (!dragging && (vtkMRMLMeshNode::SafeDownCast(mrmlNode) || vtkMRMLMeshDisplayNode::SafeDownCast(mrmlNode) ||
                      vtkMRMLEdgeMapNode::SafeDownCast(mrmlNode)))
      this->FollowTimer->start();
    if (vtkMRMLVolumeSequenceNode::SafeDownCast(mrmlNode))
      this->SyncTimer->start();
    return;
  }
  if (vtkMRMLMeshNode::SafeDownCast(mrmlNode) || event == vtkMeshSegScene::NodeRemovedEvent)
    this->SyncTimer->start(); // after the scene's batch has finished: once for all the nodes it added
}

void qSlicerMeshSegmentationModuleWidget::setEditingEnabled(bool enabled)
{
  for (qMeshSegSliceCutEditor* editor : this->SliceEditors)
    editor->setEnabled(enabled);
  this->ThreeDEditor->setEnabled(enabled);
  for (QWidget* area : std::initializer_list<QWidget*>{ this->TransformDeform, this->Optimisation, this->EdgeDetection,
                                                        this->History, this->MeshSelector->parentWidget() })
    area->setEnabled(enabled);
  this->UndoAction->setEnabled(enabled && this->Logic->CanUndo());
  this->RedoAction->setEnabled(enabled && this->Logic->CanRedo());
  if (enabled)
    this->refreshAll();
}

void qSlicerMeshSegmentationModuleWidget::runOperation(const QString& title, std::function<QString()> operation)
{
  if (!this->Logic->GetActiveMesh())
  {
    this->showStatus("There is no mesh to work on: load one or place a start sphere", true);
    return;
  }
  auto message = std::make_shared<QString>();
  const unsigned long topology = this->Logic->GetActiveMesh()->GetTopologyVersion();
  vtkSlicerMeshSegmentationLogic* logic = this->Logic;
  const bool started = this->App->runTask(
    title,
    [logic, operation, message](const std::atomic<bool>& cancelled, const std::function<void(double)>& progress) {
      // A Cancel is an exception from the logic's next stage: the operation then changes nothing.
      int stages = 0;
      logic->SetStageCallback([&](const std::string&) {
        if (cancelled)
          throw std::runtime_error("Cancelled");
        progress(1.0 - 1.0 / (2.0 + stages++));
      });
      try
      {
        *message = operation();
      }
      catch (...)
      {
        logic->SetStageCallback({});
        throw;
      }
      logic->SetStageCallback({});
    },
    [this, message, topology](const QString& error) {
      if (!error.isEmpty())
        this->showStatus(error == "Cancelled" ? QString("Cancelled: nothing changed") : error, error != "Cancelled");
      else
        this->showStatus(*message, false);
      vtkMRMLMeshNode* mesh = this->Logic->GetActiveMesh();
      if (mesh && mesh->GetTopologyVersion() != topology)
        this->Settings->clearMarks(); // the marked triangles' numbers no longer apply
    });
  if (!started)
    this->showStatus("Another task is running", true);
}

void qSlicerMeshSegmentationModuleWidget::detectEdges()
{
  const meshseg::EdgeDetectionSettings settings = this->EdgeDetection->settings();
  try
  {
    meshseg::ValidateEdgeDetectionSettings(settings);
  }
  catch (const std::exception& e)
  {
    this->showStatus(e.what(), true);
    return;
  }
  this->runOperation("Edge detection", [this, settings] {
    const auto result = this->Logic->DetectEdges(settings);
    return QString("%1 edge voxels in %2 classes (%3, %4 s)")
      .arg(result.edgeVoxels)
      .arg(result.classes)
      .arg(QString::fromStdString(result.method))
      .arg(result.seconds, 0, 'f', 2);
  });
}

void qSlicerMeshSegmentationModuleWidget::undo()
{
  this->restoreStep(false);
}

void qSlicerMeshSegmentationModuleWidget::redo()
{
  this->restoreStep(true);
}

bool qSlicerMeshSegmentationModuleWidget::restoreStep(bool forward)
{
  if (!(forward ? this->Logic->CanRedo() : this->Logic->CanUndo()))
    return false;
  if (this->App->isTaskRunning())
  {
    this->showStatus(QString(forward ? "Redo" : "Undo") + " waits for the running task (see the progress bar)", false);
    return false;
  }
  vtkMRMLMeshNode* mesh = this->Logic->GetActiveMesh();
  const unsigned long topology = mesh ? mesh->GetTopologyVersion() : 0;
  bool restored = false;
  try
  {
    const std::string label = forward ? this->Logic->GetRedoLabels().front() : this->Logic->GetHistoryLabels().back();
    forward ? this->Logic->Redo() : this->Logic->Undo();
    this->showStatus(QString(forward ? "Redone: %1" : "Undone: %1").arg(QString::fromStdString(label)), false);
    restored = true;
  }
  catch (const std::exception& e)
  {
    this->showStatus(e.what(), true);
  }
  if (mesh && mesh->GetTopologyVersion() != topology)
    this->Settings->clearMarks(); // the marked triangles' numbers no longer apply
  this->Settings->clearCentre();
  this->refreshAll();
  return restored;
}

bool qSlicerMeshSegmentationModuleWidget::loadMesh(const QString& file)
{
  try
  {
    meshseg::MeshCheckReport report;
    vtkMRMLMeshNode* mesh = meshseg::AddMeshFromFile(this->App->scene(), file.toStdString(), &report);
    this->makeActive(mesh);
    double bounds[6];
    mesh->GetPolyData()->GetBounds(bounds);
    this->showPoint({ 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]), 0.5 * (bounds[4] + bounds[5]) });
    this->showStatus(QString("Loaded %1 (%2 triangles)").arg(file).arg(mesh->GetMesh().n_faces()), false);
    return true;
  }
  catch (const std::exception& e)
  {
    this->showStatus(QString("Cannot load %1: %2").arg(file, e.what()), true);
    return false;
  }
}

bool qSlicerMeshSegmentationModuleWidget::saveMesh(const QString& file)
{
  vtkMRMLMeshNode* mesh = this->Logic->GetActiveMesh();
  if (!mesh)
  {
    this->showStatus("There is no mesh to save", true);
    return false;
  }
  try
  {
    meshseg::WriteSurfaceMesh(mesh->GetMesh(), file.toStdString());
    this->showStatus("Saved " + file, false);
    return true;
  }
  catch (const std::exception& e)
  {
    this->showStatus(QString("Cannot save %1: %2").arg(file, e.what()), true);
    return false;
  }
}

void qSlicerMeshSegmentationModuleWidget::addFileMenuActions()
{
  auto* import = new QAction("&Import Segmentation...", this);
  connect(import, &QAction::triggered, this, [this] {
    const QString file = QFileDialog::getOpenFileName(
      this, "Import Segmentation", QString(),
      "Segmentations (*.seg.nrrd *.nrrd *.nhdr *.nii *.nii.gz *.mha *.mhd);;All files (*)");
    if (!file.isEmpty())
      this->importSegmentation(file);
  });
  auto* exportAction = new QAction("E&xport Segmentation...", this);
  connect(exportAction, &QAction::triggered, this, [this] {
    const QString file = QFileDialog::getSaveFileName(
      this, "Export Segmentation", QString(),
      "3D Slicer segmentation (*.seg.nrrd);;Labelmap and ITK-SNAP label file (*.nii.gz *.nrrd *.nii *.mha)");
    if (!file.isEmpty())
      this->exportSegmentation(file);
  });
  this->App->addFileMenuActions({ import, exportAction });
}

std::vector<const vtkMRMLMeshNode*> qSlicerMeshSegmentationModuleWidget::segmentMeshes() const
{
  std::set<const vtkMRMLMeshSegNode*> otherItems;
  const vtkMRMLVolumeSequenceNode* shown = this->App->displayedSequence();
  for (vtkMRMLMeshSegNode* node : this->App->scene()->GetNodesByClass("vtkMRMLVolumeSequenceNode"))
  {
    auto* sequence = vtkMRMLVolumeSequenceNode::SafeDownCast(node);
    for (int item = 0; item < sequence->GetNumberOfItems(); ++item)
      if (sequence != shown || item != sequence->GetCurrentItem())
        otherItems.insert(sequence->GetMesh(item));
  }
  std::vector<const vtkMRMLMeshNode*> meshes;
  for (vtkMRMLMeshSegNode* node : this->App->scene()->GetNodesByClass("vtkMRMLMeshNode"))
    if (!otherItems.count(node))
      meshes.push_back(vtkMRMLMeshNode::SafeDownCast(node));
  return meshes;
}

bool qSlicerMeshSegmentationModuleWidget::importSegmentation(const QString& file)
{
  vtkMRMLMeshSegVolumeNode* volume = this->App->displayedVolume();
  if (!volume || !volume->HasImage())
  {
    this->showStatus("Open the volume the segmentation belongs to first", true);
    return false;
  }
  const std::string path = file.toStdString();
  const meshseg::FloatImage3* grid = volume->GetImage();
  auto read = std::make_shared<meshseg::SegmentationRead>();
  const bool started = this->App->runTask(
    "Import segmentation",
    [path, grid, read](const std::atomic<bool>& cancelled, const std::function<void(double)>& progress) {
      // Cancel stops after the segment being made; nothing is added to the scene then.
      *read = meshseg::ReadSegmentation(path, grid, "", {}, [&](double done) {
        if (cancelled)
          throw std::runtime_error("Cancelled");
        progress(done);
      });
    },
    [this, file, read](const QString& error) {
      if (error == "Cancelled")
      {
        this->showStatus("Import cancelled: nothing was added", false);
        return;
      }
      if (!error.isEmpty())
      {
        this->showStatus(QString("Cannot import %1: %2").arg(file, error), true);
        return;
      }
      try
      {
        const std::vector<vtkMRMLMeshNode*> nodes = meshseg::AddSegmentation(this->App->scene(), *read);
        this->makeActive(nodes.front());
        QString text = QString("Imported %1 segment%2 from %3").arg(nodes.size()).arg(nodes.size() == 1 ? "" : "s").arg(file);
        for (const std::string& warning : read->warnings)
          text += "; " + QString::fromStdString(warning);
        this->showStatus(text, false);
      }
      catch (const std::exception& e)
      {
        this->showStatus(QString("Cannot import %1: %2").arg(file, e.what()), true);
      }
    });
  if (!started)
    this->showStatus("Another task is running", true);
  return started;
}

bool qSlicerMeshSegmentationModuleWidget::exportSegmentation(const QString& file)
{
  vtkMRMLMeshSegVolumeNode* volume = this->App->displayedVolume();
  const std::vector<const vtkMRMLMeshNode*> meshes = this->segmentMeshes();
  if (!volume || !volume->HasImage() || meshes.empty())
  {
    this->showStatus("Export Segmentation needs a volume on display and a mesh", true);
    return false;
  }
  const std::string path = file.toStdString();
  const meshseg::FloatImage3* grid = volume->GetImage();
  auto warnings = std::make_shared<std::vector<std::string>>();
  const bool started = this->App->runTask(
    "Export segmentation",
    [path, grid, meshes, warnings](const std::atomic<bool>&, const std::function<void(double)>&) {
      *warnings = meshseg::SaveSegmentation(path, meshes, *grid);
    },
    [this, file, meshes, warnings](const QString& error) {
      if (!error.isEmpty())
      {
        this->showStatus(QString("Cannot export %1: %2").arg(file, error), true);
        return;
      }
      QString text = QString("Exported %1 segment%2 to %3").arg(meshes.size()).arg(meshes.size() == 1 ? "" : "s").arg(file);
      for (const std::string& warning : *warnings)
        text += "; " + QString::fromStdString(warning);
      this->showStatus(text, false);
    });
  if (!started)
    this->showStatus("Another task is running", true);
  return started;
}

void qSlicerMeshSegmentationModuleWidget::growStart(double x, double y, double z)
{
  this->Settings->setGrowing(false);
  if (this->App->isTaskRunning())
  {
    this->showStatus("Another task is running", true);
    return;
  }
  vtkMRMLMeshSegVolumeNode* volume = this->App->displayedVolume();
  if (!volume)
    return;
  try
  {
    if (!this->Logic->GetActiveMesh() && this->Logic->GetActiveVolume() != volume)
      this->Logic->SetActiveVolume(volume);
    const bool replaces = this->Logic->GetActiveMesh() != nullptr;
    QApplication::setOverrideCursor(Qt::WaitCursor);
    vtkMRMLMeshNode* mesh = this->Logic->GrowFromClick({ x, y, z });
    QApplication::restoreOverrideCursor();
    this->makeActive(mesh);
    if (replaces)
      this->showStatus(QString::fromStdString(this->Logic->GetHistoryLabels().back()) +
                         "; it replaced the mesh (ctrl+z brings it back)",
                       false);
    else
      this->showStatus(QString("Grown from the click at (%1, %2, %3) mm: %4 triangles")
                         .arg(x, 0, 'f', 1).arg(y, 0, 'f', 1).arg(z, 0, 'f', 1).arg(mesh->GetMesh().n_faces()),
                       false);
  }
  catch (const std::exception& e)
  {
    QApplication::restoreOverrideCursor();
    this->showStatus(e.what(), true);
  }
}

void qSlicerMeshSegmentationModuleWidget::addStartSphere(double x, double y, double z)
{
  this->Settings->setPlacingSphere(false);
  try
  {
    vtkMRMLMeshNode* mesh = meshseg::AddIcosphere(this->App->scene(), { x, y, z }, this->SphereRadius->value(), 5, "Sphere");
    this->makeActive(mesh);
    this->showStatus(QString("Start sphere at (%1, %2, %3) mm, radius %4 mm").arg(x, 0, 'f', 1).arg(y, 0, 'f', 1).arg(z, 0, 'f', 1).arg(this->SphereRadius->value()),
                     false);
  }
  catch (const std::exception& e)
  {
    this->showStatus(e.what(), true);
  }
}
