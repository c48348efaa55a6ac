#include "MeshSegItemEdits.h"

#include "vtkMRMLMeshNode.h"
#include "vtkMRMLVolumeSequenceNode.h"

#include <set>
#include <stdexcept>

namespace meshseg {

std::vector<int> TargetsOrAllOthers(const std::vector<int>& targets, const vtkMRMLVolumeSequenceNode& sequence,
                                    int source)
{
  if (!targets.empty())
    return targets;
  std::vector<int> items;
  for (int i = 0; i < sequence.GetNumberOfItems(); ++i)
    if (i != source)
      items.push_back(i);
  return items;
}

void CheckTargetItems(const vtkMRMLVolumeSequenceNode& sequence, const std::vector<int>& items, int activeItem,
                      const vtkMRMLMeshNode* source, const char* what)
{
  std::set<int> seen;
  for (int item : items)
  {
    if (item < 0 || item >= sequence.GetNumberOfItems())
      throw std::out_of_range("Item " + std::to_string(item) + " is out of range (" +
                              std::to_string(sequence.GetNumberOfItems()) + " items)");
    const vtkMRMLMeshNode* target = sequence.GetMesh(item);
    if (source && item == activeItem)
      throw std::invalid_argument(std::string(what) + ": item " + std::to_string(item) + " is the active item");
    if (!seen.insert(item).second)
      throw std::invalid_argument(std::string(what) + ": item " + std::to_string(item) + " is given twice");
    if (!target || target == source)
      throw std::invalid_argument(std::string(what) + ": item " + std::to_string(item) + " has no mesh of its own");
    if (target->IsLocked())
      throw std::logic_error(std::string(what) + ": the mesh of item " + std::to_string(item) + " is in use (" +
                             target->GetLockReason() + ")");
  }
}

std::string ItemCount(size_t count) { return std::to_string(count) + (count == 1 ? " item" : " items"); }

EditSession::Edit ItemMeshesEdit(OperationKind kind, const std::string& label, const vtkMRMLVolumeSequenceNode& sequence,
                                 const std::vector<int>& items,
                                 const std::vector<std::shared_ptr<const SurfaceMesh>>& meshes)
{
  EditSession::Edit edit;
  edit.record.kind = kind;
  edit.record.label = label;
  for (size_t i = 0; i < items.size(); ++i)
  {
    vtkMRMLMeshNode* node = sequence.GetMesh(items[i]);
    UndoStep part;
    part.meshID = node->GetID();
    part.record.label = label;
    part.meshBefore = node->ShareMesh();
    part.meshAfter = meshes[i];
    edit.parts.push_back(std::move(part));
  }
  return edit;
}

} // namespace meshseg
