// A MeshStudio plugin built for another version of the module interface ("/0"): the host must
// refuse it from its metadata alone. Its code must never run: loading it aborts the process.

#include <QObject>
#include <QString>
#include <QtPlugin>

#include <cstdlib>

class qMeshStudioModuleVersion0
{
public:
  virtual ~qMeshStudioModuleVersion0() = default;
  virtual QString title() const = 0;
};
#define MESHSTUDIO_MODULE_IID_VERSION0 "org.meshsegmentation.MeshStudio.Module/0"
Q_DECLARE_INTERFACE(qMeshStudioModuleVersion0, MESHSTUDIO_MODULE_IID_VERSION0)

namespace {
const bool AbortWhenLoaded = [] {
  std::abort();
  return true;
}();
}

class WrongVersionModule : public QObject, public qMeshStudioModuleVersion0
{
  Q_OBJECT
  Q_PLUGIN_METADATA(IID MESHSTUDIO_MODULE_IID_VERSION0 FILE "WrongVersionPlugin.json")
  Q_INTERFACES(qMeshStudioModuleVersion0)
public:
  QString title() const override { return "Old module"; }
};

#include "WrongVersionPlugin.moc"
