// MeshStudio: the host application. Loads the modules of its plugin directory (beside the binary:
// <bin>/plugins) and of every --plugin-path, opens the files given, and runs.
//
//   MeshStudio [FILE...] [--plugin-path DIR]... [--module NAME] [--demo [DIR]] [--screenshot PNG]
//
// --demo opens the built-in demo data (written in process when DIR has none; default
// <bin>/../demo-data) with its start mesh, and activates the MeshSegmentation module;
// --screenshot renders the window, saves it as a PNG and exits (headless use, e.g. under xvfb-run).

#include "MeshSegVTKMessageCapture.h"
#include "qMeshStudioMainWindow.h"
#include "qMeshStudioPluginManager.h"
#include "qMeshStudioSafeApplication.h"

#include <QCommandLineParser>
#include <QDir>
#include <QSurfaceFormat>
#include <QTimer>
#include <QVTKOpenGLStereoWidget.h>

#include <cstdio>

int main(int argc, char* argv[])
{
  meshseg::SilenceToolkitLogging();
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLStereoWidget::defaultFormat());
  qMeshStudioSafeApplication app(argc, argv); // an exception in an event handler is shown, not fatal
  QCoreApplication::setOrganizationName("MeshSegmentation");
  QCoreApplication::setApplicationName("MeshStudio");
  QCoreApplication::setApplicationVersion("0.1.0");

  QCommandLineParser parser;
  parser.setApplicationDescription("MeshStudio: deformation based segmentation of 3D and 4D medical images");
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addPositionalArgument("files", "Volumes (several: one 4D data set, in this order), meshes or a scene");
  const QCommandLineOption pluginPath("plugin-path", "Also load the modules of DIR (repeatable).", "DIR");
  const QCommandLineOption module("module", "Activate module NAME after start.", "NAME");
  const QCommandLineOption demo("demo", "Open the built-in demo data with a start mesh and MeshSegmentation active.");
  const QCommandLineOption demoFolder("demo-data", "Folder of the demo data (default <bin>/../demo-data).", "DIR");
  const QCommandLineOption screenshot("screenshot", "Render the window, save it as PNG FILE and exit.", "FILE");
  const QCommandLineOption size("size", "Window size WIDTHxHEIGHT (default 1280x900).", "WxH");
  parser.addOptions({ pluginPath, module, demo, demoFolder, screenshot, size });
  parser.process(app);

  qMeshStudioMainWindow window;
  window.setHeadless(parser.isSet(screenshot));
  const QDir bin(QCoreApplication::applicationDirPath());
  window.loadPlugins(bin.filePath("plugins"));
  for (const QString& folder : parser.values(pluginPath))
    window.loadPlugins(folder);
  for (const QString& refusal : window.pluginManager()->refusals())
    std::fprintf(stderr, "MeshStudio: plugin refused: %s\n", qPrintable(refusal));
  if (parser.isSet(size))
  {
    const QStringList wh = parser.value(size).split('x');
    if (wh.size() == 2 && wh[0].toInt() > 0 && wh[1].toInt() > 0)
      window.resize(wh[0].toInt(), wh[1].toInt());
  }
  window.show();
  // Keyboard focus from the start, so that the shortcuts the panel names (p: Place sphere) work
  // before the first click, also where no window manager gives it.
  window.activateWindow();

  int status = 0;
  if (parser.isSet(demo))
  {
    const QString folder = parser.isSet(demoFolder) ? parser.value(demoFolder) : bin.filePath("../demo-data");
    if (!window.openDemo(QDir::cleanPath(folder)))
      status = 1;
    if (!window.activateModule("MeshSegmentation"))
    {
      std::fprintf(stderr, "MeshStudio: the MeshSegmentation module is not loaded\n");
      status = 1;
    }
  }
  if (!parser.positionalArguments().isEmpty() && !window.openFiles(parser.positionalArguments()))
    status = 1;
  if (parser.isSet(module) && !window.activateModule(parser.value(module)))
  {
    std::fprintf(stderr, "MeshStudio: no module named %s\n", qPrintable(parser.value(module)));
    status = 1;
  }
  if (parser.isSet(screenshot))
  {
    // Let the window lay out and the views render once before grabbing it.
    QTimer::singleShot(300, &window, [&] {
      if (!window.saveScreenshot(parser.value(screenshot)))
        status = 1;
      else
        std::printf("MeshStudio: wrote %s\n", qPrintable(parser.value(screenshot)));
      app.exit(status);
    });
    return app.exec();
  }
  if (status != 0)
    std::fprintf(stderr, "MeshStudio: see the status bar for what failed\n");
  return app.exec();
}
