#include "qMeshStudioPluginManager.h"

#include "qMeshStudioModuleInterface.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonObject>
#include <QLibrary>

qMeshStudioPluginManager::~qMeshStudioPluginManager()
{
  // The modules' objects belong to their loaders; the libraries stay loaded until exit (unloading
  // a library whose widgets may still exist would be unsafe).
  this->Modules.clear();
}

int qMeshStudioPluginManager::loadFolder(const QString& folder)
{
  int loaded = 0;
  const QDir dir(folder);
  for (const QFileInfo& file : dir.entryInfoList(QDir::Files, QDir::Name))
    if (QLibrary::isLibrary(file.fileName()))
    {
      QPluginLoader probe(file.absoluteFilePath());
      const QJsonObject meta = probe.metaData();
      if (meta.isEmpty() || !meta.value("IID").toString().startsWith("org.meshsegmentation.MeshStudio.Module"))
        continue; // not a MeshStudio plugin
      loaded += this->loadFile(file.absoluteFilePath()) ? 1 : 0;
    }
  return loaded;
}

bool qMeshStudioPluginManager::loadFile(const QString& file)
{
  auto loader = std::make_unique<QPluginLoader>(file);
  const QJsonObject meta = loader->metaData();
  const QString fileName = QFileInfo(file).fileName();
  if (meta.isEmpty())
  {
    this->refuse(QString("%1 is not a Qt plugin: %2").arg(fileName, loader->errorString()));
    return false;
  }
  const QString iid = meta.value("IID").toString();
  if (iid != QLatin1String(MESHSTUDIO_MODULE_IID))
  {
    this->refuse(QString("%1 was built for the module interface \"%2\"; this MeshStudio provides \"%3\". "
                         "Rebuild the plugin against this version.")
                   .arg(fileName, iid, QLatin1String(MESHSTUDIO_MODULE_IID)));
    return false;
  }
  const QJsonObject info = meta.value("MetaData").toObject();
  const QString name = info.value("name").toString(QFileInfo(file).baseName());
  for (const auto& existing : this->Modules)
    if (existing->name == name)
    {
      this->refuse(QString("%1: a module named %2 is already loaded from %3").arg(fileName, name, existing->file));
      return false;
    }
  QObject* root = loader->instance();
  auto* module = qobject_cast<qMeshStudioModule*>(root);
  if (!module)
  {
    this->refuse(QString("%1 could not be loaded: %2").arg(fileName, root ? QString("its root object is not a module")
                                                                          : loader->errorString()));
    return false;
  }
  auto entry = std::make_unique<LoadedModule>();
  entry->file = file;
  entry->name = name;
  entry->version = info.value("version").toString();
  entry->module = module;
  entry->loader = std::move(loader);
  this->Modules.push_back(std::move(entry));
  return true;
}

void qMeshStudioPluginManager::refuse(const QString& message)
{
  this->Refusals << message;
  emit this->refused(message);
}
