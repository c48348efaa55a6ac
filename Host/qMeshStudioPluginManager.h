#pragma once
// Finds and loads MeshStudio modules: every shared library in the plugin directories whose Qt
// plugin metadata carries MeshStudio's module interface ID (MESHSTUDIO_MODULE_IID). The ID is read
// from the metadata before the library's code is loaded, so a plugin built for another interface
// version is refused with a message instead of being run.

#include <QObject>
#include <QPluginLoader>
#include <QString>
#include <QStringList>

#include <memory>
#include <vector>

class qMeshStudioModule;

class qMeshStudioPluginManager : public QObject
{
  Q_OBJECT
public:
  struct LoadedModule
  {
    QString file;
    QString name; ///< from the plugin's metadata ("name"), else the file name
    QString version;
    qMeshStudioModule* module = nullptr; ///< owned by its loader
    std::unique_ptr<QPluginLoader> loader;
  };

  using QObject::QObject;
  ~qMeshStudioPluginManager() override;

  /// Load every module of the folder (a library that is not a Qt plugin is skipped silently, a
  /// MeshStudio plugin that cannot be used is refused with a message). Returns how many loaded.
  int loadFolder(const QString& folder);
  /// Load one plugin file; false (and a message in refusals()) when it is refused.
  bool loadFile(const QString& file);

  const std::vector<std::unique_ptr<LoadedModule>>& modules() const { return this->Modules; }
  /// Why plugins were refused, one line each.
  const QStringList& refusals() const { return this->Refusals; }

signals:
  void refused(const QString& message);

private:
  void refuse(const QString& message);
  std::vector<std::unique_ptr<LoadedModule>> Modules;
  QStringList Refusals;
};
