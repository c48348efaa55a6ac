#pragma once
// The Set Mesh dialog (figure 5.7): a check box for every volume of the 4D data set but the one on
// display; OK sets the checked ones' meshes to the displayed volume's mesh.

#include "MeshSegWidgetsExport.h"

#include <QDialog>
#include <QStringList>

#include <vector>

class QCheckBox;

class MESHSEGWIDGETS_EXPORT qMeshSegSetMeshDialog : public QDialog
{
  Q_OBJECT
public:
  /// \p names: one per item; \p current: the item on display (no check box).
  qMeshSegSetMeshDialog(const QStringList& names, int current, QWidget* parent = nullptr);
  /// The checked items.
  std::vector<int> chosenItems() const;
  /// Check or uncheck an item (tests, "all").
  void setChosen(int item, bool chosen);

private:
  std::vector<QCheckBox*> Boxes; // by item; nullptr for the current one
};
