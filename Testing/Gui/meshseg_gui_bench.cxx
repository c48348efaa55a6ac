// meshseg_gui_bench: how fast MeshStudio redraws while the user drags a cut (Google Benchmark;
// run it under `xvfb-run -a -s "-screen 0 3400x1500x24"`: four views of 800 x 600).
//
// BM_ViewDrag/N            a synthetic mouse-move event during a right drag in the axial view,
//                          to the finished render of that view (the drag, its five cuts, the
//                          area, the render); N triangles
// BM_ViewDragAllViews/N    the same, to the finished render of all four views (the other views'
//                          cuts recomputed and every view rendered, not coalesced)
// BM_ViewRender_VTK/N      the baseline: VTK's own render of the axial view with the same props
//                          and nothing else (no event, no drag, no cut)
// BM_AllViewsRender_VTK/N  the baseline for all four views
// BM_ViewDrop/N            the release of a drag (the drop: Sticky Edges, smoothing, the guard,
//                          the commit) to every view rendered, through the event loop as a user
//                          gets it; counters: dragged_view_ms (release to the dragged view's
//                          finished render), release_handler_ms (the release event's handler
//                          alone), blocked_ms (the longest time an event waited on the GUI
//                          thread, the release handler included, probed by a 1 ms timer; mean
//                          and worst)
// "Finished" means glFinish (vtkRenderWindow::WaitForCompletion) after the render.

#include "MeshSegIcosphere.h"
#include "MeshSegNodeAdapters.h"
#include "MeshStudioGuiTestUtilities.h"
#include "qMeshSegSliceCutEditor.h"
#include "qMeshStudioMainWindow.h"
#include "qMeshStudioSliceViewWidget.h"
#include "qMeshStudioThreeDViewWidget.h"
#include "vtkMRMLMeshNode.h"
#include "vtkMeshSegScene.h"
#include "vtkSlicerMeshSegmentationLogic.h"

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QMouseEvent>
#include <QRadioButton>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QVTKOpenGLStereoWidget.h>

#include <benchmark/benchmark.h>
#include <vtkRenderWindow.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <stdexcept>

namespace {

QTemporaryDir* DemoFolder = nullptr;

/// MeshStudio with the plugin, the demo brain MR and a start sphere of \p triangles triangles,
/// four 800 x 600 views, the simple deformation chosen and the centre clicked on the axial cut.
struct Session
{
  std::unique_ptr<qMeshStudioMainWindow> window;
  QWidget* panel = nullptr;
  qMeshStudioSliceViewWidget* axial = nullptr;
  QPoint centre;

  explicit Session(int64_t triangles)
  {
    window = std::make_unique<qMeshStudioMainWindow>();
    window->setHeadless(true);
    window->loadPlugins(QDir(QCoreApplication::applicationDirPath()).filePath("plugins"));
    for (int v = 0; v < 3; ++v)
      window->sliceViewWidget(v)->renderWidget()->setFixedSize(800, 600);
    window->threeDViewWidget()->renderWidget()->setFixedSize(800, 600);
    window->show();
    if (!QTest::qWaitForWindowExposed(window.get()))
      throw std::runtime_error("the main window was not shown (is there a display?)");
    if (!window->openVolumes({ QDir(DemoFolder->path()).filePath("mr_brain.nrrd") }))
      throw std::runtime_error("cannot open the demo MR");
    int subdivisions = 0;
    while (20 * (int64_t(1) << (2 * subdivisions)) < triangles)
      ++subdivisions;
    meshseg::AddIcosphere(window->scene(), { 0, 36, 8 }, 8.0, subdivisions, "Sphere");
    const double centreWorld[3] = { 0, 36, 8 };
    window->centreSlicesOn(centreWorld);
    window->activateModule("MeshSegmentation");
    panel = window->modulePanel("MeshSegmentation");
    for (QRadioButton* button : panel->findChildren<QRadioButton*>())
      if (button->text() == "Simple deformation")
        button->click();
    QApplication::processEvents();
    axial = window->sliceViewWidget(0);
    waitUntilIdle(); // Sticky Edges' edges around the sphere, found in the background
    window->renderAllNow();
    const double rightmost[3] = { 8, 36, 8 };
    centre = axial->worldToDisplay(rightmost).toPoint();
    QTest::mouseClick(axial->renderWidget(), Qt::LeftButton, Qt::NoModifier, centre);
    QApplication::processEvents();
  }

  /// As a user waits for the progress bar to go.
  void waitUntilIdle()
  {
    if (!meshseg_gui_test::WaitUntilIdle(window.get()))
      throw std::runtime_error("a task of MeshStudio did not end within 30 s");
  }
  void press() { QTest::mousePress(axial->renderWidget(), Qt::RightButton, Qt::NoModifier, centre); }
  void move(int dx)
  {
    const QPoint pos = centre + QPoint(dx, 0);
    QMouseEvent event(QEvent::MouseMove, pos, axial->renderWidget()->mapToGlobal(pos), Qt::NoButton, Qt::RightButton,
                      Qt::NoModifier);
    QApplication::sendEvent(axial->renderWidget(), &event);
  }
  void release() { QTest::mouseRelease(axial->renderWidget(), Qt::RightButton, Qt::NoModifier, centre + QPoint(4, 0)); }
  vtkRenderWindow* renderWindow(qMeshStudioView* view) { return view->renderWidget()->renderWindow(); }
  std::vector<qMeshStudioView*> views()
  {
    return { window->sliceViewWidget(0), window->sliceViewWidget(1), window->sliceViewWidget(2), window->threeDViewWidget() };
  }
  /// The other views' follow-up, done now instead of coalesced.
  void followNow()
  {
    const auto editors = panel->findChildren<qMeshSegSliceCutEditor*>();
    for (qMeshSegSliceCutEditor* editor : editors)
      if (!editor->isDragging())
        editor->refresh();
    for (int v = 1; v < 3; ++v)
      window->sliceViewWidget(v)->renderNow();
    window->threeDViewWidget()->renderNow();
  }
};

void BM_ViewDrag(benchmark::State& state)
{
  Session session(state.range(0));
  session.press();
  int step = 0;
  for (auto _ : state)
  {
    session.move(2 + (step++ % 24)); // 2 to 25 pixels to the right and back
    session.renderWindow(session.axial)->WaitForCompletion();
  }
  session.release();
}

void BM_ViewDragAllViews(benchmark::State& state)
{
  Session session(state.range(0));
  session.press();
  int step = 0;
  for (auto _ : state)
  {
    session.move(2 + (step++ % 24));
    session.followNow();
    for (qMeshStudioView* view : session.views())
      session.renderWindow(view)->WaitForCompletion();
  }
  session.release();
}

void BM_ViewDrop(benchmark::State& state)
{
  Session session(state.range(0));
  const std::vector<qMeshStudioView*> views = session.views();
  auto renders = [&](qMeshStudioView* view) {
    if (auto* slice = dynamic_cast<qMeshStudioSliceViewWidget*>(view))
      return slice->renderCount();
    return static_cast<qMeshStudioThreeDViewWidget*>(view)->renderCount();
  };
  double draggedSum = 0, handlerSum = 0, blockedWorst = 0, blockedSum = 0;
  int drops = 0;
  for (auto _ : state)
  {
    // The drag itself is not timed: a press and moves of 4 to 20 pixels, then the event loop idle.
    session.press();
    for (int dx = 4; dx <= 20; dx += 4)
      session.move(dx);
    QTest::qWait(250);
    std::vector<int> before;
    for (qMeshStudioView* view : views)
      before.push_back(renders(view));

    QElapsedTimer clock;
    clock.start();
    const QPoint at = session.centre + QPoint(20, 0);
    QMouseEvent release(QEvent::MouseButtonRelease, at, session.axial->renderWidget()->mapToGlobal(at), Qt::RightButton,
                        Qt::NoButton, Qt::NoModifier);
    QApplication::sendEvent(session.axial->renderWidget(), &release);
    const double handler = clock.nsecsElapsed() * 1e-6;
    double blocked = handler; // the release handler ran on the GUI thread
    session.renderWindow(session.axial)->WaitForCompletion();
    const double dragged = clock.nsecsElapsed() * 1e-6;
    // Then the event loop as it runs for the user. A probe timer of 1 ms stands for the user's
    // input: the longest interval between two of its calls is the longest time an event waited.
    double last = clock.nsecsElapsed() * 1e-6, allRendered = -1;
    QTimer probe;
    probe.setTimerType(Qt::PreciseTimer);
    probe.setInterval(1);
    QObject::connect(&probe, &QTimer::timeout, [&] {
      const double now = clock.nsecsElapsed() * 1e-6;
      blocked = std::max(blocked, now - last);
      last = now;
    });
    probe.start();
    while (clock.elapsed() < 3000)
    {
      QApplication::processEvents(QEventLoop::WaitForMoreEvents);
      const double now = clock.nsecsElapsed() * 1e-6;
      bool all = true;
      for (size_t v = 0; v < views.size(); ++v)
        all = all && renders(views[v]) > before[v];
      if (all && allRendered < 0)
        allRendered = now;
      if (allRendered >= 0 && now - allRendered > 300)
        break; // nothing follows 300 ms after the last view (the coalesced renders are 100 ms)
    }
    probe.stop();
    for (qMeshStudioView* view : views)
      session.renderWindow(view)->WaitForCompletion();
    state.SetIterationTime((allRendered < 0 ? last : allRendered) * 1e-3);
    draggedSum += dragged;
    handlerSum += handler;
    blockedSum += blocked;
    blockedWorst = std::max(blockedWorst, blocked);
    ++drops;
    // Back to the start mesh (not timed), and the centre clicked again.
    session.waitUntilIdle();
    QTest::keyClick(session.axial->renderWidget(), Qt::Key_Z, Qt::ControlModifier);
    QTest::qWait(250);
    QTest::mouseClick(session.axial->renderWidget(), Qt::LeftButton, Qt::NoModifier, session.centre);
    QApplication::processEvents();
  }
  state.counters["dragged_view_ms"] = draggedSum / std::max(1, drops);
  state.counters["blocked_ms"] = blockedSum / std::max(1, drops);
  state.counters["release_handler_ms"] = handlerSum / std::max(1, drops);
  state.counters["blocked_worst_ms"] = blockedWorst;
}

void BM_ViewRender_VTK(benchmark::State& state)
{
  Session session(state.range(0));
  vtkRenderWindow* window = session.renderWindow(session.axial);
  for (auto _ : state)
  {
    window->Render();
    window->WaitForCompletion();
  }
}

void BM_AllViewsRender_VTK(benchmark::State& state)
{
  Session session(state.range(0));
  for (auto _ : state)
    for (qMeshStudioView* view : session.views())
    {
      session.renderWindow(view)->Render();
      session.renderWindow(view)->WaitForCompletion();
    }
}

} // namespace

BENCHMARK(BM_ViewDrag)->Arg(20480)->Arg(81920)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ViewRender_VTK)->Arg(20480)->Arg(81920)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ViewDragAllViews)->Arg(20480)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AllViewsRender_VTK)->Arg(20480)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ViewDrop)->Arg(20480)->UseManualTime()->Iterations(8)->Unit(benchmark::kMillisecond);

int main(int argc, char** argv)
{
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLStereoWidget::defaultFormat());
  QApplication app(argc, argv);
  QTemporaryDir demo;
  DemoFolder = &demo;
  {
    // The demo data, written by the meshseg command as MeshStudio's --demo does.
    qMeshStudioMainWindow writer;
    writer.setHeadless(true);
    if (!writer.openDemo(demo.path()))
    {
      std::fprintf(stderr, "meshseg_gui_bench: cannot write the demo data\n");
      return 1;
    }
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
