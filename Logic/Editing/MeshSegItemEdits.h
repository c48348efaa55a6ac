#pragma once
// Whole-mesh edits of several items of a 4D data set (sec. 4.14, 4.15.2): Set Mesh (alg. 4.16),
// the propagation (alg. 4.17, 4.19) and Track Mesh replace the meshes of their target items, all
// of them in one undo step (EditSession::Edit's parts). Which items they target, the checks made
// before anything changes, and the edit that commits the items' new meshes.

#include "MeshSegEditSession.h"
#include "MeshSegLogicExport.h"
#include "MeshSegOperation.h"
#include "MeshSegSurfaceMesh.h"

#include <memory>
#include <string>
#include <vector>

class vtkMRMLMeshNode;
class vtkMRMLVolumeSequenceNode;

namespace meshseg {

/// The given target items, or when none are given every item of \p sequence but \p source.
MESHSEGLOGIC_EXPORT std::vector<int> TargetsOrAllOthers(const std::vector<int>& targets,
                                                        const vtkMRMLVolumeSequenceNode& sequence, int source);

/// Throws, before anything changes, for a target item that is out of range (std::out_of_range),
/// given twice, without a mesh of its own (std::invalid_argument) or with one in use
/// (std::logic_error); and, for an operation that carries the \p source mesh (the active item's)
/// to others, for the active item itself. \p what names the operation in the message.
MESHSEGLOGIC_EXPORT void CheckTargetItems(const vtkMRMLVolumeSequenceNode& sequence, const std::vector<int>& items,
                                          int activeItem, const vtkMRMLMeshNode* source, const char* what);

/// "1 item", "3 items".
MESHSEGLOGIC_EXPORT std::string ItemCount(size_t count);

/// The edit that replaces the mesh of each of \p items with the mesh at the same place in \p meshes,
/// in one undo step of this kind and label (the meshes before are the items' meshes now).
MESHSEGLOGIC_EXPORT EditSession::Edit ItemMeshesEdit(OperationKind kind, const std::string& label,
                                                     const vtkMRMLVolumeSequenceNode& sequence,
                                                     const std::vector<int>& items,
                                                     const std::vector<std::shared_ptr<const SurfaceMesh>>& meshes);

} // namespace meshseg
