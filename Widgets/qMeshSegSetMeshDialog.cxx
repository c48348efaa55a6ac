#include "qMeshSegSetMeshDialog.h"

#include <QCheckBox>
#include <QDialogButtonBox>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QVBoxLayout>

qMeshSegSetMeshDialog::qMeshSegSetMeshDialog(const QStringList& names, int current, QWidget* parent)
  : QDialog(parent)
{
  this->setWindowTitle("Set Mesh");
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(new QLabel(QString("Set the mesh of %1 in these volumes:").arg(names.value(current)), this));
  auto* scroll = new QScrollArea(this);
  auto* list = new QWidget(scroll);
  auto* listLayout = new QVBoxLayout(list);
  for (int i = 0; i < names.size(); ++i)
  {
    QCheckBox* box = nullptr;
    if (i != current)
    {
      box = new QCheckBox(names[i], list);
      listLayout->addWidget(box);
    }
    this->Boxes.push_back(box);
  }
  scroll->setWidget(list);
  scroll->setWidgetResizable(true);
  layout->addWidget(scroll);
  auto* all = new QPushButton("All", this);
  connect(all, &QPushButton::clicked, this, [this] {
    for (int i = 0; i < static_cast<int>(this->Boxes.size()); ++i)
      this->setChosen(i, true);
  });
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  buttons->addButton(all, QDialogButtonBox::ResetRole);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  layout->addWidget(buttons);
}

std::vector<int> qMeshSegSetMeshDialog::chosenItems() const
{
  std::vector<int> items;
  for (int i = 0; i < static_cast<int>(this->Boxes.size()); ++i)
    if (this->Boxes[static_cast<size_t>(i)] && this->Boxes[static_cast<size_t>(i)]->isChecked())
      items.push_back(i);
  return items;
}

void qMeshSegSetMeshDialog::setChosen(int item, bool chosen)
{
  if (item >= 0 && item < static_cast<int>(this->Boxes.size()) && this->Boxes[static_cast<size_t>(item)])
    this->Boxes[static_cast<size_t>(item)]->setChecked(chosen);
}
