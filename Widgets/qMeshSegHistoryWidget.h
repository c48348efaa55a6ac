#pragma once
// The undo history as a list (every operation is one labelled step): the done steps, oldest
// first, then the undone ones greyed; Undo and Redo buttons; a click on an entry goes back (or
// forward) to just after that step. The panel gives it the labels and performs the requests.

#include "MeshSegWidgetsExport.h"

#include <QWidget>

#include <string>
#include <vector>

class QListWidget;
class QPushButton;

class MESHSEGWIDGETS_EXPORT qMeshSegHistoryWidget : public QWidget
{
  Q_OBJECT
public:
  explicit qMeshSegHistoryWidget(QWidget* parent = nullptr);

  void setHistory(const std::vector<std::string>& done, const std::vector<std::string>& undone);
  QListWidget* list() const { return this->List; }
  QPushButton* undoButton() const { return this->UndoButton; }
  QPushButton* redoButton() const { return this->RedoButton; }

signals:
  void undoRequested();
  void redoRequested();
  /// Undo or redo until exactly \p done steps are done.
  void goToRequested(int done);

private:
  QListWidget* List;
  QPushButton* UndoButton;
  QPushButton* RedoButton;
  int Done = 0;
};
