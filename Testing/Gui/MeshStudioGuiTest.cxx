// MeshStudio as a user uses it (QTest, under xvfb-run): the host loads the MeshSegmentation plugin
// from its directory, opens the demo data, and the user clicks near the cut, right-drags in a
// slice view, undoes, changes the kernel and the slice with the wheel, marks triangles in the 3D
// view, cancels an edge detection. Every result is compared with what the logic (the API Python
// scripts use) does with the same input, and the rendered views are checked for the overlay
// colours so that a broken render fails.

#include "MeshStudioGuiTestUtilities.h"
#include "MeshSegMeshInvariants.h"
#include "MeshSegSceneLoading.h"
#include "MeshSegSelfIntersection.h"
#include "MeshSegSliceCut.h"
#include "qMeshSegEditSettings.h"
#include "qMeshSegSetMeshDialog.h"
#include "qMeshSegSliceCutEditor.h"
#include "qMeshSegThreeDEditor.h"
#include "qMeshStudioMainWindow.h"
#include "qMeshStudioPluginManager.h"
#include "qMeshStudioSliceViewWidget.h"
#include "qMeshStudioThreeDViewWidget.h"
#include "vtkMRMLEdgeMapNode.h"
#include "vtkMRMLMeshDisplayNode.h"
#include "vtkMRMLMeshNode.h"
#include "vtkMRMLMeshSegVolumeNode.h"
#include "vtkMRMLVolumeSequenceNode.h"
#include "vtkMeshSegScene.h"
#include "vtkSlicerMeshSegmentationLogic.h"

#include <QAbstractButton>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QElapsedTimer>
#include <QDir>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QListWidget>
#include <QMenuBar>
#include <QPushButton>
#include <QRadioButton>
#include <QSlider>
#include <QStandardPaths>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QTimer>
#include <QTest>
#include <QVTKOpenGLStereoWidget.h>

#include <vtkCamera.h>
#include <vtkMath.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkWindowToImageFilter.h>

#include <cmath>
#include <cstring>
#include <memory>

namespace {

using Vec3 = meshseg::Vec3;
using namespace meshseg_gui_test;

} // namespace

class MeshStudioGuiTest : public QObject
{
  Q_OBJECT

private:
  QTemporaryDir Demo;
  QString Output;
  std::unique_ptr<qMeshStudioMainWindow> Window;
  QWidget* Panel = nullptr;

  QString pluginFolder() const { return QDir(QCoreApplication::applicationDirPath()).filePath("plugins"); }
  vtkMRMLMeshNode* mesh() const
  {
    return vtkMRMLMeshNode::SafeDownCast(this->Window->scene()->GetNodesByClass("vtkMRMLMeshNode").back());
  }
  qMeshSegEditSettings* settings() const { return this->Panel->findChild<qMeshSegEditSettings*>(); }
  QListWidget* historyList() const { return this->Panel->findChild<QListWidget*>(); }
  void chooseMode(const QString& text)
  {
    QRadioButton* button = FindButton<QRadioButton>(this->Panel, text);
    QVERIFY2(button, qPrintable("no mode button " + text));
    button->click();
  }
  /// A reference scene with the same files, edited through the logic directly.
  struct Reference
  {
    vtkNew<vtkMeshSegScene> scene;
    vtkNew<vtkSlicerMeshSegmentationLogic> logic;
    vtkMRMLMeshNode* mesh = nullptr;
  };
  std::unique_ptr<Reference> reference() const
  {
    auto ref = std::make_unique<Reference>();
    vtkMRMLMeshSegVolumeNode* volume = meshseg::AddVolumeFromFile(ref->scene, QDir(this->Demo.path()).filePath("mr_brain.nrrd").toStdString());
    ref->mesh = meshseg::AddMeshFromFile(ref->scene, QDir(this->Demo.path()).filePath("mr_brain_start_sphere.obj").toStdString());
    ref->logic->SetScene(ref->scene);
    ref->logic->SetActive(ref->mesh, volume);
    return ref;
  }
  /// The pixel of the axial view where the cut's rightmost point is.
  QPoint rightmostCutPixel(Reference& ref) const
  {
    qMeshStudioSliceViewWidget* view = this->Window->sliceViewWidget(0);
    const meshseg::SliceCut cut = ref.logic->CutSlice(view->axis(), view->sliceIndex());
    int best = 0;
    for (size_t p = 0; p < cut.points.size(); ++p)
      if (cut.points[p].position[0] > cut.points[best].position[0])
        best = static_cast<int>(p);
    const Vec3 w = cut.points[static_cast<size_t>(best)].position;
    const double world[3] = { w[0], w[1], w[2] };
    return view->worldToDisplay(world).toPoint();
  }

  /// Simple deformation chosen, a click on the axial cut's rightmost point and the right button
  /// pressed there: a drag begins. Returns that pixel.
  QPoint beginDragAtTheCut()
  {
    auto ref = this->reference();
    this->chooseMode("Simple deformation");
    QWidget* widget = this->Window->sliceViewWidget(0)->renderWidget();
    const QPoint start = this->rightmostCutPixel(*ref);
    QTest::mouseClick(widget, Qt::LeftButton, Qt::NoModifier, start);
    QTest::mousePress(widget, Qt::RightButton, Qt::NoModifier, start);
    return start;
  }

private slots:
  void initTestCase()
  {
    QVERIFY(this->Demo.isValid());
    this->Output = QDir::current().filePath("gui-output");
    QDir().mkpath(this->Output);
  }

  void init()
  {
    this->Window = std::make_unique<qMeshStudioMainWindow>();
    this->Window->setHeadless(true);
    this->Window->resize(1400, 950);
    QCOMPARE(this->Window->loadPlugins(this->pluginFolder()), 1);
    this->Window->show();
    QVERIFY(QTest::qWaitForWindowExposed(this->Window.get()));
    this->Window->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(this->Window.get())); // keyboard shortcuts need an active window
    QVERIFY(this->Window->openDemo(this->Demo.path()));
    QVERIFY(this->Window->activateModule("MeshSegmentation"));
    this->Panel = this->Window->modulePanel("MeshSegmentation");
    QVERIFY(this->Panel);
    QVERIFY(WaitUntilIdle(this->Window.get())); // Sticky Edges finds the edges around the start mesh
    this->Window->renderAllNow();
  }

  void cleanup()
  {
    this->Panel = nullptr;
    this->Window.reset();
  }

  void pluginIsListedInThePluginsMenu()
  {
    QMenu* plugins = nullptr;
    for (QAction* action : this->Window->menuBar()->actions())
      if (action->text() == "&Plugins")
        plugins = action->menu();
    QVERIFY(plugins);
    QStringList names;
    for (QAction* action : plugins->actions())
      names << action->text();
    QVERIFY2(names.contains("MeshSegmentation"), qPrintable(names.join(", ")));
    QCOMPARE(this->Window->pluginManager()->modules().size(), size_t(1));
    QVERIFY(this->Window->pluginManager()->refusals().isEmpty());
  }

  void aPluginOfAnotherInterfaceVersionIsRefused()
  {
    const QString folder = QDir(QCoreApplication::applicationDirPath()).filePath("../Testing/Gui/wrong-version-plugins");
    QVERIFY(QDir(folder).exists());
    // Loading its code would abort this process: it is refused from its metadata.
    QCOMPARE(this->Window->loadPlugins(folder), 0);
    const QStringList refusals = this->Window->pluginManager()->refusals();
    QCOMPARE(refusals.size(), 1);
    QVERIFY2(refusals[0].contains("Module/0") && refusals[0].contains("Module/3"), qPrintable(refusals[0]));
    QCOMPARE(this->Window->pluginManager()->modules().size(), size_t(1));
  }

  void rightDragInASliceViewDeformsAsTheLogicDoes()
  {
    auto ref = this->reference();
    const auto before = Points(this->mesh());
    QCOMPARE(MaxDifference(before, Points(ref->mesh)), 0.0);
    this->chooseMode("Simple deformation");
    qMeshStudioSliceViewWidget* view = this->Window->sliceViewWidget(0);
    QWidget* widget = view->renderWidget();
    const QPoint start = this->rightmostCutPixel(*ref);

    // A click near the cut sets the centre and shows the area.
    QTest::mouseClick(widget, Qt::LeftButton, Qt::NoModifier, start + QPoint(2, 1));
    QVERIFY(this->settings()->centre().has_value());
    const auto centre = this->settings()->centre()->position;
    auto* editor = this->Panel->findChildren<qMeshSegSliceCutEditor*>().at(0);
    QVERIFY(!editor->areaVertices().empty());

    // Right drag 24 pixels to the right in 6 moves, with the kernel of the press (it follows the
    // mesh's size afterwards).
    const meshseg::DeformationSettings settings = this->settings()->deformationSettings();
    QTest::mousePress(widget, Qt::RightButton, Qt::NoModifier, start);
    QPoint end = start;
    for (int step = 1; step <= 6; ++step)
    {
      end = start + QPoint(4 * step, 0);
      SendMove(widget, end, Qt::RightButton);
    }
    QVERIFY(this->mesh()->IsLocked()); // a drag in progress
    QTest::mouseRelease(widget, Qt::RightButton, Qt::NoModifier, end);
    QVERIFY(!this->mesh()->IsLocked());
    double release[3];
    QVERIFY(view->displayToSlice(end, release));

    // The same drag through the logic.
    const auto result = ref->logic->Deform(view->axis(), view->sliceIndex(), Vec3(centre[0], centre[1], centre[2]),
                                           Vec3(release[0], release[1], release[2]), settings);
    const auto after = Points(this->mesh());
    QVERIFY(MaxDifference(after, before) > 1.0); // it moved
    // What the user gets is a valid segmentation: closed, manifold, no self-intersection.
    QCOMPARE(QString::fromStdString(meshseg::MeshInvariantViolation(this->mesh()->GetMesh(), true)), QString());
    QCOMPARE(meshseg::CountSelfIntersections(this->mesh()->GetMesh()), size_t(0));
    QVERIFY2(MaxDifference(after, Points(ref->mesh)) < 1e-9, qPrintable(QString::number(MaxDifference(after, Points(ref->mesh)))));

    // One labelled step in the history; ctrl+z undoes it.
    QCOMPARE(this->historyList()->count(), 1);
    QCOMPARE(this->historyList()->item(0)->text(), QString::fromStdString(result.label));
    QTest::keyClick(this->Window.get(), Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(MaxDifference(Points(this->mesh()), before), 0.0);
    QCOMPARE(this->historyList()->count(), 1); // now greyed, to redo
    QVERIFY(this->historyList()->item(0)->font().italic());
    QTest::keyClick(this->Window.get(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    QVERIFY(MaxDifference(Points(this->mesh()), Points(ref->mesh)) < 1e-9);
  }

  void rightDragTranslatesInTranslateMode()
  {
    this->chooseMode("Translate");
    qMeshStudioSliceViewWidget* view = this->Window->sliceViewWidget(0);
    QWidget* widget = view->renderWidget();
    const auto before = Points(this->mesh());
    const QPoint a(widget->width() / 2, widget->height() / 2), b = a + QPoint(-30, 12);
    QTest::mousePress(widget, Qt::RightButton, Qt::NoModifier, a);
    SendMove(widget, a + QPoint(-10, 4), Qt::RightButton);
    QVERIFY(MaxDifference(Points(this->mesh()), before) > 0.5); // the mesh follows the mouse
    SendMove(widget, b, Qt::RightButton);
    QTest::mouseRelease(widget, Qt::RightButton, Qt::NoModifier, b);
    double wa[3], wb[3];
    QVERIFY(view->displayToSlice(a, wa) && view->displayToSlice(b, wb));
    const Vec3 shift(wb[0] - wa[0], wb[1] - wa[1], wb[2] - wa[2]);
    const auto after = Points(this->mesh());
    for (size_t i = 0; i < after.size(); ++i)
      QVERIFY((after[i] - before[i] - shift).norm() < 1e-9);
    QCOMPARE(this->historyList()->count(), 1);
    QVERIFY(this->historyList()->item(0)->text().startsWith("Translate"));
  }

  void shiftWheelAndTheKernelSliderAgree()
  {
    this->chooseMode("Simple deformation");
    auto* spin = FindButton<QRadioButton>(this->Panel, "Simple deformation")->parentWidget()->findChild<QDoubleSpinBox*>();
    QVERIFY(spin);
    QSlider* slider = nullptr;
    for (QSlider* s : this->Panel->findChildren<QSlider*>())
      if (s->toolTip().startsWith("Kernel size"))
        slider = s;
    QVERIFY(slider);
    const double k = this->settings()->kernelSize();
    QWidget* widget = this->Window->sliceViewWidget(0)->renderWidget();
    const int slice = this->Window->sliceViewWidget(0)->sliceIndex();
    SendWheel(widget, QPoint(50, 50), 3, Qt::ShiftModifier);
    QCOMPARE(this->settings()->kernelSize(), k + 3.0);
    QCOMPARE(spin->value(), k + 3.0);
    QCOMPARE(slider->value(), static_cast<int>(std::lround((k + 3.0) * 10)));
    QCOMPARE(this->Window->sliceViewWidget(0)->sliceIndex(), slice); // shift+wheel is not the slice
    slider->setValue(55);
    QCOMPARE(this->settings()->kernelSize(), 5.5);
    QCOMPARE(spin->value(), 5.5);
    // ctrl+wheel changes the slice (and the slider under the view).
    SendWheel(widget, QPoint(50, 50), 2, Qt::ControlModifier);
    QCOMPARE(this->Window->sliceViewWidget(0)->sliceIndex(), slice + 2);
    QCOMPARE(this->settings()->kernelSize(), 5.5);

    // The area follows the kernel: a larger kernel, a larger area.
    auto ref = this->reference();
    this->Window->sliceViewWidget(0)->setSliceIndex(slice);
    QTest::mouseClick(widget, Qt::LeftButton, Qt::NoModifier, this->rightmostCutPixel(*ref));
    auto* editor = this->Panel->findChildren<qMeshSegSliceCutEditor*>().at(0);
    const size_t small = editor->areaVertices().size();
    QVERIFY(small > 0);
    SendWheel(widget, QPoint(50, 50), 4, Qt::ShiftModifier);
    QVERIFY(editor->areaVertices().size() > small);
  }

  void clicksInTheThreeDViewMarkTriangles()
  {
    qMeshStudioThreeDViewWidget* view = this->Window->threeDViewWidget();
    // Hide the planes so that the mesh is what the click hits.
    for (QCheckBox* box : this->Window->findChildren<QCheckBox*>())
      if (box->toolTip().startsWith("Show or hide this slice plane"))
        box->setChecked(false);
    view->renderer()->GetActiveCamera()->Zoom(3.0); // a triangle of the sphere covers a few pixels, not one
    view->renderNow();
    double bounds[6];
    this->mesh()->GetPolyData()->GetBounds(bounds);
    const double centre[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]), 0.5 * (bounds[4] + bounds[5]) };
    const QPoint middle = view->worldToDisplay(centre).toPoint();
    QWidget* widget = view->renderWidget();
    QCOMPARE(CountColour(Grab(view), qMeshSegThreeDEditor::MarkColour, 8), 0);
    QTest::mouseClick(widget, Qt::LeftButton, Qt::NoModifier, middle);
    QCOMPARE(this->settings()->markedFaces().size(), size_t(1));
    QTest::mouseClick(widget, Qt::LeftButton, Qt::ShiftModifier, middle + QPoint(6, 0));
    QCOMPARE(this->settings()->markedFaces().size(), size_t(2));
    QTest::mouseClick(widget, Qt::LeftButton, Qt::ShiftModifier, middle + QPoint(6, 0)); // again: unmarked
    QCOMPARE(this->settings()->markedFaces().size(), size_t(1));
    const QImage image = Grab(view);
    image.save(QDir(this->Output).filePath("threeD-marked.png"));
    QVERIFY(CountColour(image, qMeshSegThreeDEditor::MarkColour, 8) > 0);
    QTest::keyPress(widget, Qt::Key_I);
    QTest::mouseClick(widget, Qt::LeftButton, Qt::NoModifier, middle + QPoint(0, 30));
    QTest::keyRelease(widget, Qt::Key_I);
    QVERIFY(this->settings()->interpolationVertex() >= 0);
    QCOMPARE(this->settings()->markedFaces().size(), size_t(1)); // i+click marks the vertex only

    // Subdivide uses the marked triangle.
    const size_t faces = this->mesh()->GetMesh().n_faces();
    FindButton<QPushButton>(this->Panel, "Subdivide 1")->click();
    QTRY_VERIFY_WITH_TIMEOUT(!this->Window->isTaskRunning(), 20000);
    QVERIFY(this->mesh()->GetMesh().n_faces() > faces);
    QVERIFY(this->mesh()->GetMesh().n_faces() < faces + 20); // only around the marked one
    QVERIFY(this->settings()->markedFaces().empty()); // the numbers no longer apply
  }

  void cancelDuringEdgeDetectionLeavesTheSceneUnchanged()
  {
    // Sticky Edges found the edges around the start mesh when it became active.
    QCOMPARE(this->Window->scene()->GetNodesByClass("vtkMRMLEdgeMapNode").size(), size_t(1));
    auto* map = vtkMRMLEdgeMapNode::SafeDownCast(this->Window->scene()->GetNodesByClass("vtkMRMLEdgeMapNode")[0]);
    const size_t edges = map->GetEdges().size();
    const std::string description = map->GetDescription();
    QVERIFY(edges > 0);
    const size_t nodes = this->Window->scene()->GetNumberOfNodes();
    const auto before = Points(this->mesh());
    QPushButton* detect = FindButton<QPushButton>(this->Panel, "Detect");
    QVERIFY(detect);
    QDoubleSpinBox* sigma = nullptr;
    for (QDoubleSpinBox* box : this->Panel->findChildren<QDoubleSpinBox*>())
      if (box->toolTip().startsWith("Standard deviation of the Gaussian"))
        sigma = box;
    QVERIFY(sigma);
    sigma->setValue(sigma->value() + 0.5); // other edges than those found
    detect->click();
    QVERIFY(this->Window->isTaskRunning());
    QVERIFY(this->Window->cancelButton()->isVisible());
    QVERIFY(!detect->isEnabled()); // editing waits for the task
    this->Window->cancelButton()->click();
    QVERIFY(WaitUntilIdle(this->Window.get(), 60000));
    QCOMPARE(this->Window->scene()->GetNumberOfNodes(), nodes);
    QCOMPARE(map->GetEdges().size(), edges);
    QCOMPARE(map->GetDescription(), description);
    QCOMPARE(MaxDifference(Points(this->mesh()), before), 0.0);
    QVERIFY(detect->isEnabled());

    // Without the Cancel the same button finds the other edges.
    detect->click();
    QVERIFY(WaitUntilIdle(this->Window.get(), 60000));
    QCOMPARE(this->Window->scene()->GetNodesByClass("vtkMRMLEdgeMapNode").size(), size_t(1));
    QVERIFY2(map->GetDescription() != description, map->GetDescription().c_str());
  }

  void stickyEdgesFindsItsEdgesOffTheGuiThread()
  {
    // The panel says which mesh is edited (the volume opened first had said there was none).
    const QString status = this->Panel->findChild<QLabel*>("MeshSegmentationStatus")->text();
    QVERIFY2(status.startsWith("Editing mr_brain_start_sphere") && !status.contains("No mesh yet"), qPrintable(status));
    // Found when the start mesh became active (init waited for it), not at the first drop.
    const auto maps = this->Window->scene()->GetNodesByClass("vtkMRMLEdgeMapNode");
    QCOMPARE(maps.size(), size_t(1));
    auto* map = vtkMRMLEdgeMapNode::SafeDownCast(maps[0]);
    const auto box = map->GetBox();
    // A translation past the recompute criteria (sec. 4.15.1): the release does not find the
    // edges again itself; a task does, with the progress bar, and then they follow the mesh.
    this->chooseMode("Translate");
    QWidget* widget = this->Window->sliceViewWidget(0)->renderWidget();
    const QPoint a(widget->width() / 2, widget->height() / 2), b = a + QPoint(60, 0);
    QTest::mousePress(widget, Qt::RightButton, Qt::NoModifier, a);
    SendMove(widget, b, Qt::RightButton);
    QTest::mouseRelease(widget, Qt::RightButton, Qt::NoModifier, b);
    QCOMPARE(this->historyList()->count(), 1);
    QVERIFY(map->GetBox() == box);
    QTRY_VERIFY_WITH_TIMEOUT(this->Window->isTaskRunning() || map->GetBox() != box, 2000);
    QVERIFY(WaitUntilIdle(this->Window.get()));
    QVERIFY(map->GetBox() != box);
    QCOMPARE(this->Window->scene()->GetNodesByClass("vtkMRMLEdgeMapNode").size(), size_t(1));
  }

  void otherViewsFollowCoalescedWhileTheDraggedViewRendersEveryMove()
  {
    qMeshStudioSliceViewWidget* view = this->Window->sliceViewWidget(0);
    QWidget* widget = view->renderWidget();
    const QPoint start = this->beginDragAtTheCut();
    QApplication::processEvents();
    const int dragged = view->renderCount(), other = this->Window->sliceViewWidget(2)->renderCount(),
              threeD = this->Window->threeDViewWidget()->renderCount();
    QElapsedTimer clock;
    clock.start();
    const int moves = 40;
    for (int m = 1; m <= moves; ++m)
    {
      SendMove(widget, start + QPoint(m % 20, 0), Qt::RightButton);
      QTest::qWait(10); // the user moves the mouse every 10 ms; the event loop runs between
    }
    const double elapsed = static_cast<double>(clock.elapsed());
    QTest::qWait(150);
    const int otherRenders = this->Window->sliceViewWidget(2)->renderCount() - other;
    const int threeDRenders = this->Window->threeDViewWidget()->renderCount() - threeD;
    QVERIFY2(view->renderCount() - dragged >= moves, "the dragged view renders every move");
    const int allowed = static_cast<int>(elapsed / 100.0) + 3;
    QVERIFY2(otherRenders >= 1 && otherRenders <= allowed,
             qPrintable(QString("coronal view: %1 renders in %2 ms").arg(otherRenders).arg(elapsed)));
    QVERIFY2(threeDRenders >= 1 && threeDRenders <= allowed,
             qPrintable(QString("3D view: %1 renders in %2 ms").arg(threeDRenders).arg(elapsed)));
    QTest::mouseRelease(widget, Qt::RightButton, Qt::NoModifier, start + QPoint(moves % 20, 0));
    QCOMPARE(this->historyList()->count(), 1);
  }

  void thePanelAndTheViewsFollowAChangeMadeOutside()
  {
    // As a Python script's mesh.set_vertices would: the views show the new mesh.
    qMeshStudioSliceViewWidget* view = this->Window->sliceViewWidget(0);
    auto pinkCentreX = [&] {
      const QImage image = Grab(view);
      double sum = 0;
      int count = 0;
      for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
        {
          const QColor c = image.pixelColor(x, y);
          if (std::abs(c.red() - 255) <= 40 && std::abs(c.green() - 76) <= 40 && std::abs(c.blue() - 191) <= 40)
          {
            sum += x;
            ++count;
          }
        }
      return count > 50 ? sum / count : -1.0;
    };
    const double before = pinkCentreX();
    QVERIFY(before > 0);
    const double a[3] = { 0, 36, 8 }, b[3] = { 6, 36, 8 };
    const double pixels = view->worldToDisplay(b).x() - view->worldToDisplay(a).x(); // 6 mm to the patient's left
    auto points = Points(this->mesh());
    for (auto& p : points)
      p[0] += 6.0;
    this->mesh()->SetPoints(points);
    QTRY_VERIFY_WITH_TIMEOUT(std::abs(pinkCentreX() - (before + pixels)) < 0.2 * std::abs(pixels), 2000);
  }

  void edgeOverlayShowsTheDetectedEdges()
  {
    const double* cyan = qMeshSegSliceCutEditor::EdgeColour;
    qMeshStudioSliceViewWidget* view = this->Window->sliceViewWidget(0);
    QCheckBox* show = FindButton<QCheckBox>(this->Panel, "Show edges");
    QVERIFY(show);
    view->renderNow();
    QCOMPARE(CountColour(Grab(view), cyan, 30), 0); // the overlay is off
    show->setChecked(true); // the edges Sticky Edges found around the start mesh
    QTRY_VERIFY_WITH_TIMEOUT(CountColour(Grab(view), cyan, 30) > 20, 2000);
    Grab(view).save(QDir(this->Output).filePath("slice-view-edges.png"));
    show->setChecked(false);
    QTRY_COMPARE_WITH_TIMEOUT(CountColour(Grab(view), cyan, 30), 0, 2000);
  }

  void aStartSphereOnAFourDDataSetIsTheDisplayedItemsMesh()
  {
    // On the 4D cine: the sphere becomes the displayed item's mesh, and the next click (meant as a
    // deformation centre) places no second sphere.
    QVERIFY(this->Window->openVolumes({ QDir(this->Demo.path()).filePath("lv_cine.nrrd") }));
    vtkMRMLVolumeSequenceNode* sequence = this->Window->displayedSequence();
    QVERIFY(sequence);
    QVERIFY(WaitUntilIdle(this->Window.get()));
    qMeshStudioSliceViewWidget* view = this->Window->sliceViewWidget(0);
    this->Window->renderAllNow();
    FindButton<QPushButton>(this->Panel, "Place start sphere")->click();
    const QPoint pixel = view->renderWidget()->rect().center();
    QTest::mouseClick(view->renderWidget(), Qt::LeftButton, Qt::NoModifier, pixel);
    QVERIFY(WaitUntilIdle(this->Window.get()));
    vtkMRMLMeshNode* sphere = this->mesh();
    QCOMPARE(QString::fromStdString(sphere->GetName()), QString("Sphere"));
    QCOMPARE(sequence->GetMesh(sequence->GetCurrentItem()), sphere);
    QVERIFY(!this->settings()->isPlacingSphere());
    const size_t meshes = this->Window->scene()->GetNodesByClass("vtkMRMLMeshNode").size();
    this->chooseMode("Simple deformation");
    QTest::mouseClick(view->renderWidget(), Qt::LeftButton, Qt::NoModifier, pixel + QPoint(30, 0));
    QApplication::processEvents();
    QCOMPARE(this->Window->scene()->GetNodesByClass("vtkMRMLMeshNode").size(), meshes);
  }

  void aStartSphereIsPlacedWhereTheUserClicks()
  {
    qMeshStudioSliceViewWidget* view = this->Window->sliceViewWidget(0);
    const size_t meshes = this->Window->scene()->GetNodesByClass("vtkMRMLMeshNode").size();
    FindButton<QPushButton>(this->Panel, "Place start sphere")->click();
    const QPoint pixel(view->renderWidget()->width() / 3, view->renderWidget()->height() / 3);
    double world[3];
    QVERIFY(view->displayToSlice(pixel, world));
    QTest::mouseClick(view->renderWidget(), Qt::LeftButton, Qt::NoModifier, pixel);
    QCOMPARE(this->Window->scene()->GetNodesByClass("vtkMRMLMeshNode").size(), meshes + 1);
    const meshseg::SurfaceMesh& sphere = this->mesh()->GetMesh();
    QCOMPARE(sphere.n_faces(), size_t(20480));
    meshseg::SurfaceMesh::Point sum(0, 0, 0);
    for (const auto vh : sphere.vertices())
      sum += sphere.point(vh);
    sum /= static_cast<double>(sphere.n_vertices());
    QVERIFY((sum - meshseg::SurfaceMesh::Point(world[0], world[1], world[2])).norm() < 1e-6);
    QComboBox* selector = nullptr;
    for (QComboBox* box : this->Panel->findChildren<QComboBox*>())
      if (box->toolTip().startsWith("The mesh being segmented"))
        selector = box;
    QVERIFY(selector);
    QCOMPARE(selector->currentText(), QString("Sphere"));
    QVERIFY(!FindButton<QPushButton>(this->Panel, "Place start sphere")->isChecked());
  }

  void aLeftDragDrawsAnOutlineThatTheCutFollows()
  {
    auto ref = this->reference();
    this->chooseMode("Simple deformation");
    qMeshStudioSliceViewWidget* view = this->Window->sliceViewWidget(0);
    QWidget* widget = view->renderWidget();
    const int axis = view->axis(), index = view->sliceIndex();
    // A circle 2 mm outside the sphere's cut, about the cut's centre, drawn in 36 mouse moves.
    const meshseg::SliceCut cut = ref->logic->CutSlice(axis, index);
    Vec3 centre(0, 0, 0);
    for (const auto& p : cut.points)
      centre += p.position;
    centre /= static_cast<double>(cut.points.size());
    const double radius = (cut.points[0].position - centre).norm() + 2.0;
    std::vector<QPoint> pixels;
    for (int i = 0; i <= 36; ++i)
    {
      const double a = 2.0 * M_PI * i / 36.0;
      const double world[3] = { centre[0] + radius * std::cos(a), centre[1] + radius * std::sin(a), centre[2] };
      pixels.push_back(view->worldToDisplay(world).toPoint());
    }
    const auto before = Points(this->mesh());
    QTest::mousePress(widget, Qt::LeftButton, Qt::NoModifier, pixels.front());
    for (const QPoint& pixel : pixels)
      SendMove(widget, pixel, Qt::LeftButton);
    QTest::mouseRelease(widget, Qt::LeftButton, Qt::NoModifier, pixels.back());
    QCOMPARE(this->historyList()->count(), 1);
    QVERIFY2(this->historyList()->item(0)->text().startsWith("Outline (closed"), qPrintable(this->historyList()->item(0)->text()));
    // The cut now runs along the drawn circle, to a pixel (the mouse positions are whole pixels).
    QCOMPARE(axis, 2); // the axial view of the demo volume (identity directions): the plane z = centre's
    double origin[3], right[3];
    QVERIFY(view->displayToSlice(QPoint(0, 0), origin) && view->displayToSlice(QPoint(1, 0), right));
    const double pixelMm = std::sqrt(vtkMath::Distance2BetweenPoints(origin, right));
    meshseg::SliceCutter cutter(this->mesh()->GetMesh(), Vec3(0, 0, 1), 1.0);
    const meshseg::SliceCut moved = cutter.Cut(centre[2]);
    QCOMPARE(moved.polylines.size(), size_t(1));
    for (const auto& p : moved.points)
    {
      const double off = std::abs(Vec3(p.position[0] - centre[0], p.position[1] - centre[1], 0.0).norm() - radius);
      QVERIFY2(off < 1.5 * pixelMm + 0.1, qPrintable(QString("%1 mm off the drawn circle").arg(off)));
    }
    QCOMPARE(meshseg::CountSelfIntersections(this->mesh()->GetMesh()), size_t(0));
    QTest::keyClick(this->Window.get(), Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(MaxDifference(Points(this->mesh()), before), 0.0);

    // The same circle laid by shift+clicks (every third point, the last on the first), Enter ends it.
    for (size_t i = 0; i < pixels.size(); i += 3)
      QTest::mouseClick(widget, Qt::LeftButton, Qt::ShiftModifier, pixels[i]);
    QTest::mouseClick(widget, Qt::LeftButton, Qt::ShiftModifier, pixels.back());
    QCOMPARE(MaxDifference(Points(this->mesh()), before), 0.0); // nothing moves before Enter
    QTest::keyClick(widget, Qt::Key_Return);
    QCOMPARE(this->historyList()->count(), 1);
    QVERIFY2(this->historyList()->item(0)->text().startsWith("Outline (closed, 14 points"),
             qPrintable(this->historyList()->item(0)->text()));
    QVERIFY(MaxDifference(Points(this->mesh()), before) > 1.0);
  }

  void growFromClickReplacesTheStartAsTheLogicDoes()
  {
    auto ref = this->reference();
    qMeshStudioSliceViewWidget* view = this->Window->sliceViewWidget(0);
    // The click at structure a of the demo phantom (-21, -2, -1 mm): its axial slice first.
    const double world[3] = { -21.0, -2.0, -1.0 };
    vtkMRMLMeshSegVolumeNode* volume = this->Window->displayedVolume();
    view->setSliceIndex(static_cast<int>(std::lround(volume->PhysicalToIndex({ world[0], world[1], world[2] })[2])));
    double onSlice[3];
    const QPoint pixel = view->worldToDisplay(world).toPoint();
    QVERIFY(view->displayToSlice(pixel, onSlice));
    const size_t faces = this->mesh()->GetMesh().n_faces();
    FindButton<QPushButton>(this->Panel, "Grow from click")->click();
    QVERIFY(this->settings()->isGrowing());
    QTest::mouseClick(view->renderWidget(), Qt::LeftButton, Qt::NoModifier, pixel);
    QVERIFY(!this->settings()->isGrowing());
    QCOMPARE(this->historyList()->count(), 1);
    QVERIFY2(this->historyList()->item(0)->text().startsWith("Grow from click"), qPrintable(this->historyList()->item(0)->text()));
    ref->logic->GrowFromClick(Vec3(onSlice[0], onSlice[1], onSlice[2]));
    QCOMPARE(MaxDifference(Points(this->mesh()), Points(ref->mesh)), 0.0);
    QCOMPARE(QString::fromStdString(meshseg::MeshInvariantViolation(this->mesh()->GetMesh(), true)), QString());
    // The kernel follows the grown mesh (Auto), until the user sets one.
    QVERIFY(this->settings()->kernelFollowsMesh());
    QCOMPARE(this->settings()->kernelSize(), std::round(ref->logic->AutoKernelSize() * 10.0) / 10.0);
    QTest::keyClick(this->Window.get(), Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(this->mesh()->GetMesh().n_faces(), faces);
    this->settings()->setKernelSize(7.0);
    QVERIFY(!this->settings()->kernelFollowsMesh());
    QCheckBox* automatic = nullptr;
    for (QCheckBox* box : this->Panel->findChildren<QCheckBox*>())
      if (box->text() == "Auto")
        automatic = box;
    QVERIFY(automatic && !automatic->isChecked());
  }

  void aClickInTheHistoryGoesBackToThatStep()
  {
    this->chooseMode("Translate");
    QWidget* widget = this->Window->sliceViewWidget(0)->renderWidget();
    const QPoint a(widget->width() / 2, widget->height() / 2);
    std::vector<std::vector<meshseg::SurfaceMesh::Point>> states{ Points(this->mesh()) };
    for (int drag = 1; drag <= 3; ++drag)
    {
      QTest::mousePress(widget, Qt::RightButton, Qt::NoModifier, a);
      SendMove(widget, a + QPoint(5 * drag, 0), Qt::RightButton);
      QTest::mouseRelease(widget, Qt::RightButton, Qt::NoModifier, a + QPoint(5 * drag, 0));
      QVERIFY(WaitUntilIdle(this->Window.get())); // the edges follow the moved mesh
      states.push_back(Points(this->mesh()));
    }
    QListWidget* list = this->historyList();
    QCOMPARE(list->count(), 3);
    QTest::mouseClick(list->viewport(), Qt::LeftButton, Qt::NoModifier, list->visualItemRect(list->item(0)).center());
    QCOMPARE(MaxDifference(Points(this->mesh()), states[1]), 0.0);
    QCOMPARE(list->count(), 3);
    QVERIFY(!list->item(0)->font().italic() && list->item(1)->font().italic() && list->item(2)->font().italic());
    QTest::mouseClick(list->viewport(), Qt::LeftButton, Qt::NoModifier, list->visualItemRect(list->item(2)).center());
    QCOMPARE(MaxDifference(Points(this->mesh()), states[3]), 0.0);
  }

  void aFourDDataSetSwitchesVolumesWithTheArrowKeys()
  {
    QVERIFY(this->Window->openVolumes({ QDir(this->Demo.path()).filePath("lv_cine.nrrd") }));
    vtkMRMLVolumeSequenceNode* sequence = this->Window->displayedSequence();
    QVERIFY(sequence);
    QVERIFY(sequence->GetNumberOfItems() > 2);
    QCOMPARE(sequence->GetCurrentItem(), 0);
    QApplication::processEvents();
    // Every item got a copy of the active mesh (sec. 4.15.1).
    for (int i = 0; i < sequence->GetNumberOfItems(); ++i)
      QVERIFY(sequence->GetMesh(i));
    QTest::keyClick(this->Window.get(), Qt::Key_Right);
    QCOMPARE(sequence->GetCurrentItem(), 1);
    QCOMPARE(this->Window->displayedVolume(), sequence->GetVolume(1));
    QComboBox* selector = nullptr;
    for (QComboBox* box : this->Panel->findChildren<QComboBox*>())
      if (box->toolTip().startsWith("The mesh being segmented"))
        selector = box;
    QTRY_COMPARE(selector->currentText(), QString::fromStdString(sequence->GetMesh(1)->GetName()));
    QTest::keyClick(this->Window.get(), Qt::Key_Left);
    QCOMPARE(sequence->GetCurrentItem(), 0);
    QTRY_COMPARE(selector->currentText(), QString::fromStdString(sequence->GetMesh(0)->GetName()));
  }

  void severalVolumeFilesAreOneFourDDataSetInTheirOrder()
  {
    const QString labels = QDir(this->Demo.path()).filePath("mr_brain_labels.nrrd");
    const QString brain = QDir(this->Demo.path()).filePath("mr_brain.nrrd");
    QVERIFY(this->Window->openVolumes({ labels, brain }));
    vtkMRMLVolumeSequenceNode* sequence = this->Window->displayedSequence();
    QVERIFY(sequence);
    QCOMPARE(sequence->GetNumberOfItems(), 2);
    QCOMPARE(QString::fromStdString(sequence->GetVolume(0)->GetName()), QString("mr_brain_labels"));
    QCOMPARE(QString::fromStdString(sequence->GetVolume(1)->GetName()), QString("mr_brain"));
    QVERIFY(WaitUntilIdle(this->Window.get()));
    // A file that is not a volume: an error, and the scene as it was.
    const size_t nodes = this->Window->scene()->GetNumberOfNodes();
    QVERIFY(!this->Window->openVolumes({ brain, QDir(this->Demo.path()).filePath("MANIFEST.txt") }));
    QCOMPARE(this->Window->scene()->GetNumberOfNodes(), nodes);
  }

  void theMeshCanBeCutOffAtAPlaneInTheThreeDView()
  {
    qMeshStudioThreeDViewWidget* view = this->Window->threeDViewWidget();
    this->mesh()->GetDisplayNode()->SetColor({ 1.0, 0.8, 0.1 }); // orange: the pixels counted below
    for (QCheckBox* box : this->Window->findChildren<QCheckBox*>())
      if (box->toolTip().startsWith("Show or hide this slice plane"))
        box->setChecked(false);
    auto meshPixels = [&] {
      view->renderNow();
      const QImage image = Grab(view);
      int count = 0;
      for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
        {
          const QColor c = image.pixelColor(x, y);
          count += c.red() > 120 && c.green() > 80 && c.blue() < 60 && c.red() > c.blue() + 80;
        }
      return count;
    };
    const int whole = meshPixels();
    QVERIFY(whole > 1000);
    QComboBox* side = nullptr;
    for (QComboBox* box : this->Window->findChildren<QComboBox*>())
      if (box->toolTip().startsWith("Cut the mesh off"))
        side = box;
    QVERIFY(side);
    side->setCurrentIndex(1); // cut off above the axial plane, which runs through the sphere
    const int cut = meshPixels();
    QVERIFY2(cut < 0.8 * whole && cut > 0.2 * whole, qPrintable(QString("%1 of %2 pixels").arg(cut).arg(whole)));
    side->setCurrentIndex(0);
    QCOMPARE(meshPixels(), whole);
  }

  void theCommandLineOpensA4DFileAndAMeshTogether()
  {
    // `MeshStudio lv_cine.nrrd lv_cine_start_sphere.obj`: the volumes first, then the meshes.
    const QDir demo(this->Demo.path());
    QVERIFY(this->Window->openFiles({ demo.filePath("lv_cine.nrrd"), demo.filePath("lv_cine_start_sphere.obj") }));
    vtkMRMLVolumeSequenceNode* sequence = this->Window->displayedSequence();
    QVERIFY(sequence);
    QCOMPARE(sequence->GetNumberOfItems(), 25);
    QVERIFY(!this->Window->scene()->GetNodesByName("lv_cine_start_sphere").empty());
    QVERIFY(!this->Window->openFiles({ demo.filePath("missing.nrrd"), demo.filePath("lv_cine_start_sphere.obj") }));
  }

  void setMeshAndPropagationFromThePanel()
  {
    QVERIFY(this->Window->openVolumes({ QDir(this->Demo.path()).filePath("lv_cine.nrrd") }));
    vtkMRMLVolumeSequenceNode* sequence = this->Window->displayedSequence();
    QVERIFY(sequence);
    const int items = sequence->GetNumberOfItems();
    // The cine's start sphere becomes item 0's mesh (chosen in the panel's mesh selector).
    QVERIFY(this->Window->openMesh(QDir(this->Demo.path()).filePath("lv_cine_start_sphere.obj")));
    QComboBox* selector = nullptr;
    for (QComboBox* box : this->Panel->findChildren<QComboBox*>())
      if (box->toolTip().startsWith("The mesh being segmented"))
        selector = box;
    QVERIFY(selector);
    QApplication::processEvents();
    selector->setCurrentIndex(selector->findText("lv_cine_start_sphere"));
    emit selector->activated(selector->currentIndex());
    QVERIFY(WaitUntilIdle(this->Window.get()));
    vtkMRMLMeshNode* cineSphere = sequence->GetMesh(0);
    QCOMPARE(QString::fromStdString(cineSphere->GetName()), QString("lv_cine_start_sphere"));

    // Set Mesh...: every other item gets the sphere, in one undo step.
    QPushButton* setMesh = FindButton<QPushButton>(this->Panel, "Set Mesh...");
    QVERIFY(setMesh && setMesh->isEnabled());
    QTimer::singleShot(0, this, [] {
      auto* dialog = qobject_cast<qMeshSegSetMeshDialog*>(QApplication::activeModalWidget());
      QVERIFY(dialog);
      for (int i = 0; i < 30; ++i)
        dialog->setChosen(i, true);
      dialog->accept();
    });
    setMesh->click();
    QVERIFY(WaitUntilIdle(this->Window.get()));
    for (int i = 1; i < items; ++i)
      QCOMPARE(MaxDifference(Points(sequence->GetMesh(i)), Points(cineSphere)), 0.0);
    QVERIFY(this->historyList()->item(this->historyList()->count() - 1)->text().startsWith("Set the mesh of item 0"));

    // Prop. Start, a right drag in Translate mode, Prop. End with Weight Deform: the other items
    // move by the Gaussian of their distance.
    std::vector<std::vector<meshseg::SurfaceMesh::Point>> before;
    for (int i = 0; i < items; ++i)
      before.push_back(Points(sequence->GetMesh(i)));
    FindButton<QPushButton>(this->Panel, "Prop. Start")->click();
    this->chooseMode("Translate");
    QWidget* widget = this->Window->sliceViewWidget(0)->renderWidget();
    const QPoint a(widget->width() / 2, widget->height() / 2), b = a + QPoint(20, 0);
    QTest::mousePress(widget, Qt::RightButton, Qt::NoModifier, a);
    SendMove(widget, b, Qt::RightButton);
    QTest::mouseRelease(widget, Qt::RightButton, Qt::NoModifier, b);
    QVERIFY(WaitUntilIdle(this->Window.get())); // the edges follow the moved mesh
    const double shift = (Points(cineSphere)[0] - before[0][0])[0];
    QVERIFY(std::abs(shift) > 1.0);
    QPushButton* end = FindButton<QPushButton>(this->Panel, "Prop. End");
    QVERIFY(end && end->isEnabled());
    QVERIFY(FindButton<QCheckBox>(this->Panel, "Weight Deform")->isChecked());
    end->click();
    QTRY_VERIFY_WITH_TIMEOUT(!this->Window->isTaskRunning(), 60000);
    const double sigma = items / 3.0;
    for (int i : { 1, 2, 5, items - 1 })
    {
      const double w = std::exp(-i * i / (2 * sigma * sigma));
      const double moved = (Points(sequence->GetMesh(i))[0] - before[static_cast<size_t>(i)][0])[0];
      QVERIFY2(std::abs(moved - (w < 0.05 ? 0.0 : w * shift)) < 1e-9,
               qPrintable(QString("item %1 moved %2, expected %3").arg(i).arg(moved).arg(w * shift)));
    }
    QVERIFY(this->historyList()->item(this->historyList()->count() - 1)->text().startsWith("Propagate 1 operations"));
    // One ctrl+z undoes the propagation on every item.
    QTest::keyClick(this->Window.get(), Qt::Key_Z, Qt::ControlModifier);
    for (int i = 1; i < items; ++i)
      QCOMPARE(MaxDifference(Points(sequence->GetMesh(i)), before[static_cast<size_t>(i)]), 0.0);
    QVERIFY(WaitUntilIdle(this->Window.get()));

    // Track Mesh: every other time point gets item 0's mesh carried along the image motion (the
    // cavity contracts, so the far items move by millimetres), in one undo step.
    QPushButton* track = FindButton<QPushButton>(this->Panel, "Track Mesh");
    QVERIFY(track && track->isEnabled());
    track->click();
    QTRY_VERIFY_WITH_TIMEOUT(!this->Window->isTaskRunning(), 120000);
    QVERIFY(this->historyList()->item(this->historyList()->count() - 1)->text().startsWith("Track the mesh of item 0"));
    const int endSystole = items / 2;
    QVERIFY2(MaxDifference(Points(sequence->GetMesh(endSystole)), Points(cineSphere)) > 1.0,
             qPrintable(QString("item %1 moved %2 mm").arg(endSystole).arg(MaxDifference(Points(sequence->GetMesh(endSystole)), Points(cineSphere)))));
    QTest::keyClick(this->Window.get(), Qt::Key_Z, Qt::ControlModifier);
    for (int i = 1; i < items; ++i)
      QCOMPARE(MaxDifference(Points(sequence->GetMesh(i)), before[static_cast<size_t>(i)]), 0.0);
  }

  void screenshotsShowTheCutsAndTheArea()
  {
    qMeshStudioSliceViewWidget* view = this->Window->sliceViewWidget(0);
    QWidget* widget = view->renderWidget();
    const QPoint start = this->beginDragAtTheCut();
    SendMove(widget, start + QPoint(12, 0), Qt::RightButton);
    SendMove(widget, start + QPoint(25, 0), Qt::RightButton);
    const QImage during = Grab(view);
    during.save(QDir(this->Output).filePath("slice-view-during-drag.png"));
    QTest::mouseRelease(widget, Qt::RightButton, Qt::NoModifier, start + QPoint(25, 0));

    // Pink (the cut), green (the neighbours' cuts) and yellow (the area) are drawn, the yellow
    // around the dragged point.
    const int pink = CountColour(during, qMeshSegSliceCutEditor::CurrentCutColour);
    const int green = CountColour(during, qMeshSegSliceCutEditor::NeighbourCutColour);
    const int yellow = CountColour(during, qMeshSegSliceCutEditor::AreaColour);
    const QRect aroundDrop(start.x() - 20, start.y() - 40, 70, 80);
    const int yellowNearDrop = CountColour(during, qMeshSegSliceCutEditor::AreaColour, 40, aroundDrop);
    QVERIFY2(pink > 100 && green > 20 && yellow > 30 && yellowNearDrop > 0.5 * yellow,
             qPrintable(QString("pink %1 green %2 yellow %3 near the drop %4").arg(pink).arg(green).arg(yellow).arg(yellowNearDrop)));
    // After the release there is no area any more, and the cut is still drawn.
    const QImage after = Grab(view);
    QCOMPARE(CountColour(after, qMeshSegSliceCutEditor::AreaColour), 0);
    QVERIFY(CountColour(after, qMeshSegSliceCutEditor::CurrentCutColour) > 100);

    const QString file = QDir(this->Output).filePath("main-window.png");
    QVERIFY(this->Window->saveScreenshot(file));
    const QImage window(file);
    QVERIFY(window.width() >= 1000);
    QVERIFY(CountColour(window, qMeshSegSliceCutEditor::CurrentCutColour) > 100);
  }
};

int main(int argc, char* argv[])
{
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLStereoWidget::defaultFormat());
  QApplication app(argc, argv);
  QStandardPaths::setTestModeEnabled(true); // recent files go to a test location
  QCoreApplication::setOrganizationName("MeshSegmentation");
  QCoreApplication::setApplicationName("MeshStudioGuiTest");
  MeshStudioGuiTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "MeshStudioGuiTest.moc"
