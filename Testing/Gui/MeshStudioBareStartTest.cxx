// MeshStudio from a bare start, as a new user meets it (QTest under xvfb-run): no demo, a real MRI
// crop opened first, the panel appears, a start sphere is placed with a click, dragged, undone and
// saved; a second volume of another size opens as its own and the two are switched; corrupt and
// mismatched files leave the scene as it was; an exception in an event handler is shown and the
// window goes on; the controls users of 3D Slicer and ITK-SNAP reach for (status line,
// crosshair, window/level numbers, the mesh box, the toolbar, shortcuts) do what they say; and a
// 3D Slicer segmentation is imported, edited in one segment, exported and imported again.
//
// The application is MeshStudio's own (qMeshStudioSafeApplication), so that the event loop's net
// is what is tested.

#include "MeshStudioGuiTestUtilities.h"
#include "MeshSegMeshIO.h"
#include "MeshSegMeshInvariants.h"
#include "MeshSegSegmentationFile.h"
#include "MeshSegSelfIntersection.h"
#include "qMeshSegEditSettings.h"
#include "qMeshSegHistoryWidget.h"
#include "qMeshSegSliceCutEditor.h"
#include "qMeshStudioMainWindow.h"
#include "qMeshStudioSafeApplication.h"
#include "qMeshStudioSliceViewWidget.h"
#include "qMeshStudioThreeDViewWidget.h"
#include "vtkMRMLMeshDisplayNode.h"
#include "vtkMRMLMeshNode.h"
#include "vtkMRMLMeshSegVolumeNode.h"

#include <vtkPolyData.h>
#include "vtkMeshSegScene.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileDialog>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMessageBox>
#include <QPushButton>
#include <QRadioButton>
#include <QScrollArea>
#include <QSlider>
#include <QSpinBox>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include <itkImage.h>
#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <cmath>
#include <memory>
#include <set>
#include <stdexcept>

using namespace meshseg_gui_test;

namespace {

QString RealCrop(const char* name) { return QString(MESHSEG_REAL_DATA_DIR "/") + name; }
QString SharedMri() { return QString(MESHSEG_SHARED_DATA_DIR "/inia19-t1-brain.nii.gz"); }

/// Throws from its event filter: an error in an event handler, as a bug would raise it.
class ThrowingFilter : public QObject
{
public:
  using QObject::QObject;
  bool eventFilter(QObject*, QEvent* event) override
  {
    if (event->type() == QEvent::MouseButtonPress)
      throw std::runtime_error("a handler failed");
    return false;
  }
};

/// The voxels of segment \p n of a segmentation file, as linear indices of its grid.
std::set<size_t> SegmentVoxels(const meshseg::SegmentationFile& file, size_t n)
{
  const meshseg::SegmentDescription& s = file.segments.at(n);
  const meshseg::FloatImage3& layer = *file.layers.at(static_cast<size_t>(s.layer));
  const auto size = layer.GetLargestPossibleRegion().GetSize();
  std::set<size_t> voxels;
  for (int k = s.extent[4]; k <= s.extent[5]; ++k)
    for (int j = s.extent[2]; j <= s.extent[3]; ++j)
      for (int i = s.extent[0]; i <= s.extent[1]; ++i)
      {
        const size_t v = (size_t(k) * size[1] + size_t(j)) * size[0] + size_t(i);
        if (layer.GetBufferPointer()[v] == float(s.labelValue))
          voxels.insert(v);
      }
  return voxels;
}

QAction* FileMenuAction(QWidget* window, const QString& text)
{
  for (QAction* action : window->findChildren<QAction*>())
    if (action->text() == text)
      return action;
  return nullptr;
}

std::set<std::string> NodeIDs(vtkMeshSegScene* scene)
{
  std::set<std::string> ids;
  for (vtkMRMLMeshSegNode* node : scene->GetNodes())
    ids.insert(node->GetID());
  return ids;
}

} // namespace

class MeshStudioBareStartTest : public QObject
{
  Q_OBJECT

private:
  std::unique_ptr<qMeshStudioMainWindow> Window;
  QTemporaryDir Work;
  int ExpectedCaught = 0;

  qMeshStudioSafeApplication* app() const { return qobject_cast<qMeshStudioSafeApplication*>(QCoreApplication::instance()); }
  QWidget* panel() const { return this->Window->modulePanel("MeshSegmentation"); }
  qMeshSegEditSettings* settings() const { return this->panel()->findChild<qMeshSegEditSettings*>(); }
  QListWidget* history() const { return this->panel()->findChild<qMeshSegHistoryWidget*>()->findChild<QListWidget*>(); }
  QString panelStatus() const { return this->panel()->findChild<QLabel*>("MeshSegmentationStatus")->text(); }
  std::vector<vtkMRMLMeshSegNode*> meshes() const { return this->Window->scene()->GetNodesByClass("vtkMRMLMeshNode"); }
  vtkMRMLMeshNode* mesh() const { return vtkMRMLMeshNode::SafeDownCast(this->meshes().back()); }
  qMeshStudioSliceViewWidget* axial() const { return this->Window->sliceViewWidget(0); }

  /// The centre of the axial view's image, where a click is on the volume.
  QPoint viewCentre() const { return this->axial()->renderWidget()->rect().center(); }

  /// Place sphere, then a left click in the axial view: the sphere's centre in world mm.
  std::array<double, 3> placeSphere(const QPoint& pixel)
  {
    QPushButton* place = FindButton<QPushButton>(this->panel(), "Place start sphere");
    place->click();
    double world[3] = { 0, 0, 0 };
    this->axial()->displayToSlice(pixel, world);
    QTest::mouseClick(this->axial()->renderWidget(), Qt::LeftButton, Qt::NoModifier, pixel);
    WaitUntilIdle(this->Window.get()); // the edges around the new sphere, for Sticky Edges
    return { world[0], world[1], world[2] };
  }

  /// A right drag in the axial view from one pixel to another (press, three moves, release).
  void rightDrag(const QPoint& from, const QPoint& to)
  {
    QWidget* widget = this->axial()->renderWidget();
    QTest::mousePress(widget, Qt::RightButton, Qt::NoModifier, from);
    for (int s = 1; s <= 3; ++s)
      SendMove(widget, from + (to - from) * s / 3, Qt::RightButton);
    QTest::mouseRelease(widget, Qt::RightButton, Qt::NoModifier, to);
    WaitUntilIdle(this->Window.get()); // the edges again when the mesh outgrew their box
  }

  /// A dialog the next action opens (modal, so it is handled from a timer that looks for it every
  /// 50 ms, however long it takes to appear on a loaded machine): \p handle it.
  void whenDialogOpens(std::function<void(QWidget*)> handle)
  {
    auto* poll = new QTimer(this);
    poll->setInterval(50);
    connect(poll, &QTimer::timeout, this, [poll, handle] {
      if (QWidget* dialog = QApplication::activeModalWidget())
      {
        poll->stop();
        poll->deleteLater();
        handle(dialog);
      }
    });
    poll->start();
  }

private slots:
  void init()
  {
    QVERIFY(this->Work.isValid());
    this->Window = std::make_unique<qMeshStudioMainWindow>();
    this->Window->setHeadless(true);
    this->Window->resize(1400, 950);
    QCOMPARE(this->Window->loadPlugins(QDir(QCoreApplication::applicationDirPath()).filePath("plugins")), 1);
    this->Window->show();
    QVERIFY(QTest::qWaitForWindowExposed(this->Window.get()));
    this->Window->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(this->Window.get()));
    QVERIFY(!this->panel()); // a bare start: no module panel yet
  }

  void cleanup()
  {
    this->Window.reset();
    QCOMPARE(this->app()->caughtCount(), this->ExpectedCaught); // nothing reached the event loop's net unasked
  }

  void aVolumeFromABareStartGetsAFirstSegmentation()
  {
    QVERIFY(this->Window->openVolumes({ RealCrop("inia19_82_t1.nrrd") }));
    QVERIFY2(this->panel() && this->panel()->isVisible(), "opening a volume shows the Mesh Segmentation panel");
    QVERIFY2(this->panelStatus().contains("Place start sphere"), qPrintable(this->panelStatus())); // what to do first
    QVERIFY(!FindButton<QPushButton>(this->panel(), "Save...")->isEnabled());
    QApplication::processEvents();
    this->Window->renderAllNow();

    const auto centre = this->placeSphere(this->viewCentre());
    QCOMPARE(this->meshes().size(), size_t(1));
    QVERIFY2(!this->settings()->isPlacingSphere(), "the button disarms after one placement");
    QVERIFY(!FindButton<QPushButton>(this->panel(), "Place start sphere")->isChecked());
    meshseg::SurfaceMesh::Point sum(0, 0, 0);
    for (const auto vh : this->mesh()->GetMesh().vertices())
      sum += this->mesh()->GetMesh().point(vh);
    sum /= static_cast<double>(this->mesh()->GetMesh().n_vertices());
    QVERIFY((sum - meshseg::SurfaceMesh::Point(centre[0], centre[1], centre[2])).norm() < 1e-6);
    // A second click is not a second sphere.
    QTest::mouseClick(this->axial()->renderWidget(), Qt::LeftButton, Qt::NoModifier, this->viewCentre() + QPoint(20, 0));
    QCOMPARE(this->meshes().size(), size_t(1));
    // Escape disarms a placement that is not wanted.
    FindButton<QPushButton>(this->panel(), "Place start sphere")->click();
    QVERIFY(this->settings()->isPlacingSphere());
    QTest::keyClick(this->axial()->renderWidget(), Qt::Key_Escape);
    QVERIFY(!this->settings()->isPlacingSphere());

    // Key 5: simple deformation; a click on the cut (the sphere's rightmost point on this slice,
    // radius 10 mm) and a right drag outwards: one step, a valid mesh; ctrl+z: back exactly.
    QTest::keyClick(this->Window.get(), Qt::Key_5);
    QCOMPARE(this->settings()->mode(), qMeshSegEditSettings::Mode::SimpleDeformation);
    const auto before = Points(this->mesh());
    this->Window->renderAllNow();
    double rim[3] = { centre[0] + 10.0, centre[1], centre[2] };
    const QPoint onCut = this->axial()->worldToDisplay(rim).toPoint();
    QTest::mouseClick(this->axial()->renderWidget(), Qt::LeftButton, Qt::NoModifier, onCut);
    const QPoint outwards = this->axial()->worldToDisplay(std::array<double, 3>{ centre[0] + 13.0, centre[1], centre[2] }.data()).toPoint();
    this->rightDrag(onCut, outwards);
    QCOMPARE(this->history()->count(), 1);
    QVERIFY(MaxDifference(Points(this->mesh()), before) > 0.5);
    QCOMPARE(QString::fromStdString(meshseg::MeshInvariantViolation(this->mesh()->GetMesh(), true)), QString());
    QCOMPARE(meshseg::CountSelfIntersections(this->mesh()->GetMesh()), size_t(0));
    QTest::keyClick(this->Window.get(), Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(MaxDifference(Points(this->mesh()), before), 0.0);
    QTest::keyClick(this->Window.get(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);

    const QString saved = QDir(this->Work.path()).filePath("first.obj");
    QVERIFY(this->Window->saveMesh(saved));
    const meshseg::SurfaceMesh read = meshseg::ReadSurfaceMesh(saved.toStdString());
    QCOMPARE(read.n_faces(), size_t(20480));
    QCOMPARE(QString::fromStdString(meshseg::MeshInvariantViolation(read, true)), QString());
  }

  void fileOpenVolumeReadsOffTheGuiThread()
  {
    // File > Open Volume: the window goes on while the file is read; then the volume is shown.
    this->Window->openVolumesInBackground({ SharedMri() });
    QVERIFY(this->Window->isTaskRunning());
    QVERIFY(this->Window->scene()->GetNodesByClass("vtkMRMLMeshSegVolumeNode").empty()); // added when read
    QTRY_VERIFY_WITH_TIMEOUT(!this->Window->isTaskRunning(), 20000);
    QVERIFY(this->Window->displayedVolume());
    QCOMPARE(this->Window->displayedVolume()->GetDimensions()[1], size_t(206));
    QVERIFY(this->panel() && this->panel()->isVisible());
    // A file that fails there: a message, and the scene as it was.
    const auto nodes = NodeIDs(this->Window->scene());
    const QString garbage = QDir(this->Work.path()).filePath("garbage.nii.gz");
    QFile file(garbage);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write("not a NIfTI file");
    file.close();
    this->Window->openVolumesInBackground({ garbage });
    QTRY_VERIFY_WITH_TIMEOUT(!this->Window->isTaskRunning(), 20000);
    QVERIFY(NodeIDs(this->Window->scene()) == nodes);
    QVERIFY(this->Window->findChild<QLabel*>("StatusMessage")->text().startsWith("Cannot open"));
  }

  void aVolumeOfAnotherSizeOpensAsItsOwn()
  {
    QVERIFY(QFile::exists(SharedMri()));
    QVERIFY(this->Window->openVolumes({ RealCrop("inia19_180_t1.nrrd") })); // 29 x 87 x 46
    this->placeSphere(this->viewCentre());
    QCOMPARE(this->meshes().size(), size_t(1));
    // The whole MRI (168 x 206 x 128): every view's middle slice is beyond the first volume's.
    QVERIFY(this->Window->openVolumes({ SharedMri() }));
    vtkMRMLMeshSegVolumeNode* big = this->Window->displayedVolume();
    QCOMPARE(big->GetDimensions()[0], size_t(168));
    QComboBox* selector = this->Window->volumeSelector();
    QCOMPARE(selector->count(), 2);
    for (int round = 0; round < 3; ++round)
      for (int entry : { 0, 1 })
      {
        selector->setCurrentIndex(entry);
        emit selector->activated(entry);
        QApplication::processEvents();
        vtkMRMLMeshSegVolumeNode* shown = this->Window->displayedVolume();
        QCOMPARE(QString::fromStdString(shown->GetID()), selector->itemData(entry).toString());
        for (int v = 0; v < 3; ++v)
        {
          qMeshStudioSliceViewWidget* view = this->Window->sliceViewWidget(v);
          QVERIFY(view->sliceIndex() >= 0 && view->sliceIndex() < static_cast<int>(shown->GetDimensions()[view->axis()]));
        }
        this->Window->renderAllNow();
      }
    QCOMPARE(this->app()->caughtCount(), this->ExpectedCaught);
    QCOMPARE(this->meshes().size(), size_t(1));
  }

  void badAndMismatchedFilesLeaveTheSceneAsItWas()
  {
    QVERIFY(this->Window->openVolumes({ RealCrop("inia19_98_t1.nrrd") }));
    this->placeSphere(this->viewCentre());
    const auto nodes = NodeIDs(this->Window->scene());
    vtkMRMLMeshSegVolumeNode* shown = this->Window->displayedVolume();
    auto write = [this](const char* name, const QByteArray& bytes) {
      const QString path = QDir(this->Work.path()).filePath(name);
      QFile file(path);
      file.open(QIODevice::WriteOnly);
      file.write(bytes);
      return path;
    };
    const QString garbage = write("garbage.nrrd", "this is not a volume\n");
    const QString truncated = write("truncated.nrrd", "NRRD0004\ntype: float\ndimension: 3\nsizes: 64 64 64\nencoding: raw\n\n1234");
    const QString badMesh = write("bad.obj", "v 0 0 0\nv 1 0 0\nf 1 2 7\n");
    const QString badScene = write("bad.mseg", "<MeshSegScene><Volume id='v' file='missing.nrrd'/>");
    auto unchanged = [&](const char* what) {
      QVERIFY2(NodeIDs(this->Window->scene()) == nodes, what);
      QVERIFY2(this->Window->displayedVolume() == shown, what);
      QVERIFY2(this->Window->findChild<QLabel*>("StatusMessage")->text().startsWith("Cannot open"), what);
    };
    QVERIFY(!this->Window->openVolumes({ garbage }));
    unchanged("a file that is not a volume");
    QVERIFY(!this->Window->openVolumes({ truncated }));
    unchanged("a volume whose voxels are missing");
    QVERIFY(!this->Window->openMesh(badMesh));
    unchanged("a mesh with a face of a missing vertex");
    QVERIFY(!this->Window->openScene(badScene));
    unchanged("a broken scene file");
    // Two volumes of different grids are no 4D data set.
    QVERIFY(!this->Window->openVolumes({ RealCrop("inia19_98_t1.nrrd"), RealCrop("inia19_82_t1.nrrd") }));
    unchanged("a 4D data set of mismatched volumes");
    // And the window still works.
    QVERIFY(this->Window->openVolumes({ RealCrop("inia19_82_t1.nrrd") }));
    QCOMPARE(this->Window->scene()->GetNodesByClass("vtkMRMLMeshSegVolumeNode").size(), size_t(2));
  }

  void anExceptionInAnEventHandlerIsShownAndTheWindowGoesOn()
  {
    QVERIFY(this->Window->openVolumes({ RealCrop("inia19_82_t1.nrrd") }));
    QPushButton* place = FindButton<QPushButton>(this->panel(), "Place start sphere");
    ThrowingFilter filter;
    place->installEventFilter(&filter);
    const int before = this->app()->caughtCount();
    QTest::mouseClick(place, Qt::LeftButton);
    QCOMPARE(this->app()->caughtCount(), before + 1);
    QCOMPARE(this->app()->lastError(), QString("a handler failed"));
    place->removeEventFilter(&filter);
    this->ExpectedCaught = before + 1;
    QTRY_VERIFY(this->Window->findChild<QLabel*>("StatusMessage")->text().contains("a handler failed"));
    QVERIFY(this->Window->openVolumes({ RealCrop("inia19_98_t1.nrrd") }));
  }

  void theNavigationShowsWhatTheUserPointsAtAndSets()
  {
    QVERIFY(this->Window->openVolumes({ RealCrop("inia19_82_t1.nrrd") }));
    vtkMRMLMeshSegVolumeNode* volume = this->Window->displayedVolume();
    this->Window->renderAllNow();
    // The status line: position, voxel and value under the mouse.
    QWidget* widget = this->axial()->renderWidget();
    SendMove(widget, this->viewCentre(), Qt::NoButton);
    const QString text = this->Window->cursorLabel()->text();
    QVERIFY2(text.contains(" mm") && text.contains("voxel (") && text.contains("value"), qPrintable(text));
    double world[3];
    QVERIFY(this->axial()->displayToSlice(this->viewCentre(), world));
    const auto index = volume->PhysicalToIndex({ world[0], world[1], world[2] });
    QVERIFY2(text.contains(QString("voxel (%1, %2, %3)").arg(std::lround(index[0])).arg(std::lround(index[1])).arg(std::lround(index[2]))),
             qPrintable(text));

    // Ctrl + click: the other views go to that point, the crosshair is drawn in every view.
    const QPoint off = this->viewCentre() + QPoint(35, -25);
    QVERIFY(this->axial()->displayToSlice(off, world));
    QTest::mouseClick(widget, Qt::LeftButton, Qt::ControlModifier, off);
    const auto at = volume->PhysicalToIndex({ world[0], world[1], world[2] });
    for (int v = 1; v < 3; ++v)
    {
      qMeshStudioSliceViewWidget* view = this->Window->sliceViewWidget(v);
      QCOMPARE(view->sliceIndex(), static_cast<int>(std::lround(at[view->axis()])));
      QVERIFY(view->isCrosshairVisible());
    }
    QVERIFY(this->axial()->isCrosshairVisible());
    QTest::qWait(150); // the views' coalesced renders
    QVERIFY(CountColour(Grab(this->Window->sliceViewWidget(1)), qMeshStudioSliceViewWidget::CrosshairColour, 40) > 20);

    // Window and level in numbers: typed, they change the window; a middle drag changes them.
    QDoubleSpinBox* windowBox = this->Window->windowBox();
    QDoubleSpinBox* levelBox = this->Window->levelBox();
    QVERIFY(windowBox->isEnabled() && levelBox->isEnabled());
    const double autoWindow = windowBox->value();
    windowBox->setValue(autoWindow / 2);
    QCOMPARE(this->Window->windowPresets()->currentText(), QString("Custom"));
    QTest::mousePress(widget, Qt::MiddleButton, Qt::NoModifier, this->viewCentre());
    SendMove(widget, this->viewCentre() + QPoint(60, 30), Qt::MiddleButton);
    QTest::mouseRelease(widget, Qt::MiddleButton, Qt::NoModifier, this->viewCentre() + QPoint(60, 30));
    QVERIFY(windowBox->value() > autoWindow / 2);
    this->Window->windowPresets()->setCurrentIndex(0);
    emit this->Window->windowPresets()->activated(0);
    QCOMPARE(windowBox->value(), autoWindow);
    QVERIFY(this->Window->windowPresets()->currentText().startsWith("Auto"));

    // The 3D view starts oblique, not straight along an axis.
    double projection[3];
    this->Window->threeDViewWidget()->renderer()->GetActiveCamera()->GetDirectionOfProjection(projection);
    for (double component : projection)
      QVERIFY2(std::abs(component) < 0.95, "the 3D view looks along an axis");
    QVERIFY(projection[1] > 0.5); // from the front (anterior, LPS -y) towards the back

    // Help > Shortcuts lists the host's and the module's.
    const QString shortcuts = this->Window->shortcutsText();
    for (const char* expected : { "Ctrl+Z", "Ctrl+Shift+Z", "Ctrl+Shift+S", "Place sphere", "Simple deformation", "crosshair" })
      QVERIFY2(shortcuts.contains(expected), expected);
  }

  void theMeshBoxNamesShowsAndRemovesTheMesh()
  {
    QVERIFY(this->Window->openVolumes({ RealCrop("inia19_82_t1.nrrd") }));
    this->placeSphere(this->viewCentre());
    vtkMRMLMeshNode* node = this->mesh();
    vtkMRMLMeshDisplayNode* display = node->GetDisplayNode();
    this->Window->renderAllNow();
    const QImage shown3D = Grab(this->Window->threeDViewWidget());

    // Rename (the dialog answered from a timer).
    this->whenDialogOpens([](QWidget* dialog) {
      auto* input = qobject_cast<QInputDialog*>(dialog);
      input->setTextValue("Left putamen");
      input->accept();
    });
    FindButton<QPushButton>(this->panel(), "Rename...")->click();
    QCOMPARE(QString::fromStdString(node->GetName()), QString("Left putamen"));
    QComboBox* selector = nullptr;
    for (QComboBox* box : this->panel()->findChildren<QComboBox*>())
      if (box->toolTip().startsWith("The mesh being segmented"))
        selector = box;
    QCOMPARE(selector->currentText(), QString("Left putamen"));

    // Shown in 3D and in the slices, its opacity: the boxes write the display node, the views follow.
    QCheckBox* in3D = FindButton<QCheckBox>(this->panel(), "3D");
    QCheckBox* inSlices = FindButton<QCheckBox>(this->panel(), "Slices");
    QVERIFY(in3D->isChecked() && inSlices->isChecked());
    const double* pink = qMeshSegSliceCutEditor::CurrentCutColour; // the default mesh colour
    QVERIFY(CountColour(Grab(this->axial()), pink, 40) > 20);
    inSlices->setChecked(false);
    QVERIFY(!display->GetVisibility2D());
    this->axial()->renderNow();
    QCOMPARE(CountColour(Grab(this->axial()), pink, 40), 0);
    in3D->setChecked(false);
    QVERIFY(!display->GetVisibility3D());
    this->Window->threeDViewWidget()->renderNow();
    const QImage hidden3D = Grab(this->Window->threeDViewWidget());
    QVERIFY(hidden3D != shown3D);
    QVERIFY(CountColour(shown3D, pink, 90) > CountColour(hidden3D, pink, 90));
    QSlider* opacity = nullptr;
    for (QSlider* slider : this->panel()->findChildren<QSlider*>())
      if (slider->toolTip().startsWith("The mesh's opacity"))
        opacity = slider;
    QVERIFY(opacity);
    opacity->setValue(40);
    QCOMPARE(display->GetOpacity(), 0.4);

    // Delete (the question answered Yes): the mesh leaves the scene, the panel has none.
    this->whenDialogOpens([](QWidget* dialog) {
      auto* box = qobject_cast<QMessageBox*>(dialog);
      box->button(QMessageBox::Yes)->click();
    });
    const QString file = QDir(this->Work.path()).filePath("putamen.obj");
    QVERIFY(this->Window->saveMesh(file));
    FindButton<QPushButton>(this->panel(), "Delete")->click();
    QTRY_COMPARE(this->meshes().size(), size_t(0));
    QTRY_COMPARE(selector->count(), 0);

    // Load... (the file dialog answered from a timer): the mesh is the edited one, the slices on it.
    for (int v = 0; v < 3; ++v)
      this->Window->sliceViewWidget(v)->setSliceIndex(0);
    this->whenDialogOpens([file](QWidget* dialog) {
      auto* files = qobject_cast<QFileDialog*>(dialog);
      // Typed as a person does: selectFile depends on the folder's listing, read in a thread.
      files->findChild<QLineEdit*>("fileNameEdit")->setText(file);
      QMetaObject::invokeMethod(files, "accept"); // a slot (protected as a method)
    });
    FindButton<QPushButton>(this->panel(), "Load...")->click();
    QTRY_COMPARE(this->meshes().size(), size_t(1));
    QTRY_COMPARE(selector->currentText(), QString("putamen"));
    QVERIFY(in3D->isEnabled());
    vtkMRMLMeshSegVolumeNode* volume = this->Window->displayedVolume();
    double bounds[6];
    this->mesh()->GetPolyData()->GetBounds(bounds);
    const auto middle = volume->PhysicalToIndex({ 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]), 0.5 * (bounds[4] + bounds[5]) });
    for (int v = 0; v < 3; ++v)
    {
      qMeshStudioSliceViewWidget* view = this->Window->sliceViewWidget(v);
      QCOMPARE(view->sliceIndex(), static_cast<int>(std::lround(middle[view->axis()])));
    }
    // And it is edited: Translate and a right drag make one step on it.
    FindButton<QRadioButton>(this->panel(), "Translate")->click();
    this->rightDrag(this->viewCentre(), this->viewCentre() + QPoint(15, 0));
    QCOMPARE(this->history()->count(), 1);
  }

  void operationsSayWhatTheyDidOrWhyNothing()
  {
    QVERIFY(this->Window->openVolumes({ RealCrop("inia19_82_t1.nrrd") }));
    const auto centre = this->placeSphere(this->viewCentre());
    // Subdivide with nothing marked on a smooth sphere: nothing to do, and it says why.
    FindButton<QPushButton>(this->panel(), "Subdivide")->click();
    QTRY_VERIFY_WITH_TIMEOUT(!this->Window->isTaskRunning(), 10000);
    QTRY_VERIFY(this->panelStatus().contains("nothing to do"));
    QCOMPARE(this->history()->count(), 0);
    // Decimate: one well-formed label ("Decimate (threshold ...): N -> M triangles", once).
    FindButton<QPushButton>(this->panel(), "Decimate")->click();
    QTRY_VERIFY_WITH_TIMEOUT(!this->Window->isTaskRunning(), 10000);
    QTRY_COMPARE(this->history()->count(), 1);
    const QString label = this->history()->item(0)->text();
    QCOMPARE(label.count("triangles"), 1);
    QCOMPARE(this->panelStatus(), label);

    // Rotate in the axial view: about the view's normal (this crop's direction flips i and j, k
    // stays: the normal is (0, 0, 1)), by the angle the mouse turned about the centre.
    QTest::keyClick(this->Window.get(), Qt::Key_3);
    QCOMPARE(this->settings()->mode(), qMeshSegEditSettings::Mode::Rotate);
    const QPoint middle = this->axial()->worldToDisplay(centre.data()).toPoint();
    this->rightDrag(middle + QPoint(60, 0), middle + QPoint(0, 60));
    QCOMPARE(this->history()->count(), 2);
    const QString rotation = this->history()->item(1)->text();
    QVERIFY2(rotation.contains("about (0, 0, 1)") || rotation.contains("about (0, 0, -1)"), qPrintable(rotation));
    const double angle = rotation.section(' ', 1, 1).toDouble();
    QVERIFY2(std::abs(angle - 90.0) < 3.0, qPrintable(rotation)); // 90 degrees, give or take a pixel
  }

  void aScaledBackDropIsExplainedInTheView()
  {
    QVERIFY(this->Window->openVolumes({ RealCrop("inia19_82_t1.nrrd") }));
    const auto centre = this->placeSphere(this->viewCentre()); // radius 10 mm
    // Normals, no Sticky Edges or smoothing: a drag of the rim 15 mm inwards and sideways would
    // fold the surface through itself; the guard keeps a part of it.
    QTest::keyClick(this->Window.get(), Qt::Key_6);
    QCOMPARE(this->settings()->mode(), qMeshSegEditSettings::Mode::NormalsDeformation);
    FindButton<QCheckBox>(this->panel(), "Sticky Edges")->setChecked(false);
    FindButton<QCheckBox>(this->panel(), "Smooth sharp vertices after a drop")->setChecked(false);
    this->Window->renderAllNow();
    const std::array<double, 3> rim{ centre[0] + 10.0, centre[1], centre[2] };
    const std::array<double, 3> drop{ rim[0] - 7.5, rim[1] + 13.0, rim[2] };
    const QPoint press = this->axial()->worldToDisplay(rim.data()).toPoint();
    const QPoint release = this->axial()->worldToDisplay(drop.data()).toPoint();
    QTest::mouseClick(this->axial()->renderWidget(), Qt::LeftButton, Qt::NoModifier, press);
    this->rightDrag(press, release);
    QCOMPARE(this->history()->count(), 1);
    QVERIFY2(this->panelStatus().contains("scaled back to"), qPrintable(this->panelStatus()));
    QCOMPARE(meshseg::CountSelfIntersections(this->mesh()->GetMesh()), size_t(0));
    auto* editor = this->panel()->findChildren<qMeshSegSliceCutEditor*>().at(0);
    QVERIFY(editor->isGuardMarkShown());
    this->axial()->renderNow();
    QVERIFY(CountColour(Grab(this->axial()), qMeshSegSliceCutEditor::GuardColour, 40) > 10);
    // The next press takes the mark away.
    QTest::mouseClick(this->axial()->renderWidget(), Qt::LeftButton, Qt::NoModifier, press);
    QTest::mousePress(this->axial()->renderWidget(), Qt::RightButton, Qt::NoModifier, press);
    QVERIFY(!editor->isGuardMarkShown());
    QTest::keyClick(this->axial()->renderWidget(), Qt::Key_Escape);
  }

  void aSlicerSegmentationIsImportedEditedExportedAndImportedAgain()
  {
    const QString fixtures = MESHSEG_SEGMENTATION_FIXTURES_DIR;
    const QString original = fixtures + "/three_segments.seg.nrrd";
    QVERIFY(this->Window->openVolumes({ fixtures + "/reference.nrrd" }));
    QAction* import = FileMenuAction(this->Window.get(), "&Import Segmentation...");
    QAction* exportAction = FileMenuAction(this->Window.get(), "E&xport Segmentation...");
    QVERIFY(import && exportAction);
    auto answer = [this](const QString& file) {
      this->whenDialogOpens([file](QWidget* dialog) {
        auto* files = qobject_cast<QFileDialog*>(dialog);
        files->findChild<QLineEdit*>("fileNameEdit")->setText(file);
        QMetaObject::invokeMethod(files, "accept");
      });
    };

    // File > Import Segmentation: three named segments, each a valid mesh in its colour.
    answer(original);
    import->trigger();
    QTRY_COMPARE_WITH_TIMEOUT(this->meshes().size(), size_t(3), 20000);
    QTRY_VERIFY_WITH_TIMEOUT(!this->Window->isTaskRunning(), 20000);
    QVERIFY2(this->panelStatus().startsWith("Imported 3 segments"), qPrintable(this->panelStatus()));
    const char* names[] = { "left kidney | upper pole", "Tumour core", "Segment_3" };
    std::vector<vtkMRMLMeshNode*> segments;
    for (size_t s = 0; s < 3; ++s)
    {
      segments.push_back(vtkMRMLMeshNode::SafeDownCast(this->meshes()[s]));
      QCOMPARE(QString::fromStdString(segments[s]->GetName()), QString(names[s]));
      QCOMPARE(QString::fromStdString(meshseg::MeshInvariantViolation(segments[s]->GetMesh(), true)), QString());
      QCOMPARE(meshseg::CountSelfIntersections(segments[s]->GetMesh()), size_t(0));
    }
    // Every segment's cut in its colour, on the axial slice through its middle (fixture centres
    // k = 5, 9, 11); a tight tolerance, so that no grey of the image counts.
    const int middle[] = { 5, 9, 11 };
    for (size_t s = 0; s < 3; ++s)
    {
      this->axial()->setSliceIndex(middle[s]);
      QApplication::processEvents();
      QTest::qWait(250); // the editors follow, coalesced
      this->Window->renderAllNow();
      const auto c = segments[s]->GetDisplayNode()->GetColor();
      const double colour[3] = { c[0], c[1], c[2] };
      const int pixels = CountColour(Grab(this->axial()), colour, 12);
      QVERIFY2(pixels > 20, qPrintable(QString("segment %1: %2 pixels of its colour").arg(s).arg(pixels)));
    }

    // Edit the tumour: chosen in the mesh box, moved 3 mm to the left by Translate.
    QComboBox* selector = nullptr;
    for (QComboBox* box : this->panel()->findChildren<QComboBox*>())
      if (box->toolTip().startsWith("The mesh being segmented"))
        selector = box;
    QVERIFY(selector);
    const int tumour = selector->findText("Tumour core");
    selector->setCurrentIndex(tumour);
    emit selector->activated(tumour);
    QVERIFY(WaitUntilIdle(this->Window.get()));
    QCOMPARE(selector->currentText(), QString("Tumour core")); // the box shows the edited mesh
    QSpinBox* labelValue = nullptr;
    for (QSpinBox* box : this->panel()->findChildren<QSpinBox*>())
      if (box->toolTip().startsWith("The segment's label value"))
        labelValue = box;
    QVERIFY(labelValue);
    QCOMPARE(labelValue->value(), 2); // the tumour's label in the file
    const auto before = Points(segments[1]);
    FindButton<QRadioButton>(this->panel(), "Translate")->click();
    QCOMPARE(this->settings()->mode(), qMeshSegEditSettings::Mode::Translate);
    this->axial()->setSliceIndex(9);
    QTest::qWait(300); // Sticky Edges' edge detection for the newly edited mesh starts from the event loop
    QVERIFY(WaitUntilIdle(this->Window.get()));
    this->Window->renderAllNow();
    double from[3] = { 0, 0, 0 }, to[3] = { 0, 0, 0 };
    for (const auto vh : segments[1]->GetMesh().vertices())
      for (int d = 0; d < 3; ++d)
        from[d] += segments[1]->GetMesh().point(vh)[d] / double(segments[1]->GetMesh().n_vertices());
    std::copy(from, from + 3, to);
    to[0] += 3.0;
    this->rightDrag(this->axial()->worldToDisplay(from).toPoint(), this->axial()->worldToDisplay(to).toPoint());
    QVERIFY(MaxDifference(Points(segments[1]), before) > 1.0);
    QCOMPARE(this->history()->count(), 1);

    // File > Export Segmentation, then import the file again.
    const QString exported = QDir(this->Work.path()).filePath("edited.seg.nrrd");
    QVERIFY(WaitUntilIdle(this->Window.get())); // Sticky Edges' edges after the drop: one task at a time
    answer(exported);
    exportAction->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(QFile::exists(exported) && !this->Window->isTaskRunning(), 20000);
    QVERIFY2(this->panelStatus().startsWith("Exported 3 segments"), qPrintable(this->panelStatus()));
    const meshseg::SegmentationFile in = meshseg::ReadSegmentationFile(original.toStdString());
    const meshseg::SegmentationFile out = meshseg::ReadSegmentationFile(exported.toStdString());
    QCOMPARE(out.segments.size(), size_t(3));
    for (size_t s = 0; s < 3; ++s)
      QCOMPARE(QString::fromStdString(out.segments[s].name), QString(names[s]));
    QVERIFY2(SegmentVoxels(out, 0) == SegmentVoxels(in, 0), "an untouched segment comes back voxel for voxel");
    QVERIFY2(SegmentVoxels(out, 2) == SegmentVoxels(in, 2), "an untouched segment comes back voxel for voxel");
    QVERIFY2(SegmentVoxels(out, 1) != SegmentVoxels(in, 1), "the edited segment changed");
    QVERIFY(WaitUntilIdle(this->Window.get()));
    answer(exported);
    import->trigger();
    QTRY_COMPARE_WITH_TIMEOUT(this->meshes().size(), size_t(6), 20000);
    QTRY_VERIFY_WITH_TIMEOUT(!this->Window->isTaskRunning(), 20000);
    QCOMPARE(QString::fromStdString(this->meshes()[4]->GetName()), QString("Tumour core"));
  }

  void theHistoryAndTheAreasAreInSight()
  {
    QVERIFY(this->Window->openVolumes({ RealCrop("inia19_82_t1.nrrd") }));
    this->Window->resize(1280, 900); // MeshStudio's default size
    QApplication::processEvents();
    auto* historyWidget = this->panel()->findChild<qMeshSegHistoryWidget*>();
    QVERIFY(historyWidget->isVisible());
    QVERIFY2(historyWidget->visibleRegion().boundingRect().height() >= 120, "the history is seen without scrolling");
    const QRect inWindow(historyWidget->mapTo(this->Window.get(), QPoint(0, 0)), historyWidget->size());
    QVERIFY(this->Window->rect().contains(inWindow));
    QScrollArea* scroll = this->panel()->findChild<QScrollArea*>();
    QCOMPARE(scroll->horizontalScrollBarPolicy(), Qt::ScrollBarAlwaysOff);
    QVERIFY2(scroll->widget()->minimumSizeHint().width() <= scroll->viewport()->width(), "the areas fit the panel's width");
    // The toolbar's undo and redo follow the history.
    QAction* undo = nullptr;
    for (QAction* action : this->panel()->findChildren<QAction*>())
      if (action->text() == "Undo")
        undo = action;
    QVERIFY(undo && !undo->isEnabled());
    this->placeSphere(this->viewCentre());
    QTest::keyClick(this->Window.get(), Qt::Key_2); // translate
    const QPoint c = this->viewCentre();
    this->rightDrag(c, c + QPoint(20, 0));
    QCOMPARE(this->history()->count(), 1);
    QVERIFY(undo->isEnabled());
  }
};

int main(int argc, char* argv[])
{
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLStereoWidget::defaultFormat());
  qMeshStudioSafeApplication app(argc, argv);
  app.setAttribute(Qt::AA_Use96Dpi, true);
  MeshStudioBareStartTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "MeshStudioBareStartTest.moc"
