#include "qMeshStudioSafeApplication.h"

#include <QMetaObject>

#include <exception>

qMeshStudioSafeApplication::qMeshStudioSafeApplication(int& argc, char** argv)
  : QApplication(argc, argv)
{
}

bool qMeshStudioSafeApplication::notify(QObject* receiver, QEvent* event)
{
  try
  {
    return QApplication::notify(receiver, event);
  }
  catch (const std::exception& e)
  {
    this->report(QString::fromUtf8(e.what()));
  }
  catch (...)
  {
    this->report("an unknown error");
  }
  return false;
}

void qMeshStudioSafeApplication::report(const QString& message)
{
  ++this->Caught;
  this->LastError = message;
  QMetaObject::invokeMethod(this, [this, message] { emit this->errorCaught(message); }, Qt::QueuedConnection);
}
