#include "qMeshSegHistoryWidget.h"

#include <QGroupBox>
#include <QHBoxLayout>
#include <QListWidget>
#include <QPushButton>
#include <QVBoxLayout>

qMeshSegHistoryWidget::qMeshSegHistoryWidget(QWidget* parent)
  : QWidget(parent)
{
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  auto* box = new QGroupBox("History", this);
  layout->addWidget(box);
  auto* boxLayout = new QVBoxLayout(box);
  this->List = new QListWidget(box);
  this->List->setToolTip("Every operation is one step; click a step to go back (or forward) to just after it. "
                         "Greyed steps are undone and can be redone.");
  this->List->setMinimumHeight(90);
  boxLayout->addWidget(this->List);
  auto* row = new QHBoxLayout;
  this->UndoButton = new QPushButton("Undo", box);
  this->UndoButton->setToolTip("Undo the last step (ctrl+z)");
  this->RedoButton = new QPushButton("Redo", box);
  this->RedoButton->setToolTip("Redo the last undone step (ctrl+shift+z)");
  row->addWidget(this->UndoButton);
  row->addWidget(this->RedoButton);
  boxLayout->addLayout(row);
  connect(this->UndoButton, &QPushButton::clicked, this, &qMeshSegHistoryWidget::undoRequested);
  connect(this->RedoButton, &QPushButton::clicked, this, &qMeshSegHistoryWidget::redoRequested);
  connect(this->List, &QListWidget::itemClicked, this, [this](QListWidgetItem* item) {
    const int row = this->List->row(item) + 1; // just after the clicked step
    if (row != this->Done)
      emit this->goToRequested(row);
  });
}

void qMeshSegHistoryWidget::setHistory(const std::vector<std::string>& done, const std::vector<std::string>& undone)
{
  this->Done = static_cast<int>(done.size());
  this->List->clear();
  for (const std::string& label : done)
    this->List->addItem(QString::fromStdString(label));
  for (const std::string& label : undone)
  {
    auto* item = new QListWidgetItem(QString::fromStdString(label), this->List);
    QFont font = item->font();
    font.setItalic(true);
    item->setFont(font);
    item->setForeground(Qt::gray);
  }
  if (this->Done > 0)
    this->List->setCurrentRow(this->Done - 1);
  this->UndoButton->setEnabled(!done.empty());
  this->RedoButton->setEnabled(!undone.empty());
}
