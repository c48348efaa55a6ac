#pragma once
// MeshStudio's QApplication: the one place where an exception that would otherwise leave a Qt
// event handler (and end the process) is caught. The error is reported once, after the event has
// unwound, through errorCaught(); the window shows it. Each operation keeps the scene as it was
// on its own errors (it checks, or rolls back); this is the net below them.

#include <QApplication>
#include <QString>

class qMeshStudioSafeApplication : public QApplication
{
  Q_OBJECT
public:
  qMeshStudioSafeApplication(int& argc, char** argv);
  bool notify(QObject* receiver, QEvent* event) override;
  /// Exceptions caught so far, and the last one's message (tests read them).
  int caughtCount() const { return this->Caught; }
  QString lastError() const { return this->LastError; }

signals:
  /// Queued: emitted from the event loop after the failed event has unwound.
  void errorCaught(const QString& message);

private:
  void report(const QString& message);
  int Caught = 0;
  QString LastError;
};
