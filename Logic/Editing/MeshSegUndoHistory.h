#pragma once
// Undo and redo (every mutating operation is one labelled step). A step keeps what it changed:
// the moved vertices with their positions before and after, so that undo and redo restore them
// bit for bit; an operation that changes the topology (subdivision, decimation) keeps the whole
// mesh before and after. The history drops its oldest steps when it holds more than its memory
// limit; a whole mesh that several steps or parts share (Set Mesh's items, a propagation's
// before-states; mesh nodes copy on write) is counted once.

#include "MeshSegLogicExport.h"
#include "MeshSegOperation.h"
#include "MeshSegSurfaceMesh.h"

#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

namespace meshseg {

struct MESHSEGLOGIC_EXPORT UndoStep
{
  OperationRecord record; ///< its label names the step
  std::string meshID;
  std::vector<int> vertices;                        ///< moved vertices
  std::vector<OpenMesh::Vec3d> before, after;       ///< their positions
  std::shared_ptr<const SurfaceMesh> meshBefore, meshAfter; ///< set when the topology changed
  /// An operation on several meshes (Set Mesh, a propagation over the items of a 4D data set):
  /// one step made of one part per mesh; meshID and the fields above are then unused.
  std::vector<UndoStep> parts;
  bool ChangesTopology() const { return this->meshBefore != nullptr; }
  bool IsGroup() const { return !this->parts.empty(); }
  /// Does the step change this mesh (itself or one of its parts)?
  bool Touches(const std::string& mesh) const;
  /// What the step holds besides whole meshes (those are counted by the history, once each).
  size_t BytesBesidesMeshes() const;
  /// Every whole mesh the step and its parts hold.
  void ForEachMesh(const std::function<void(const SurfaceMesh*)>& visit) const;
};

class MESHSEGLOGIC_EXPORT UndoHistory
{
public:
  /// Record a new step; clears the redo steps; drops the oldest steps beyond the memory limit.
  void Push(UndoStep step);
  bool CanUndo() const { return !this->Done.empty(); }
  bool CanRedo() const { return !this->Undone.empty(); }
  /// The step to undo, moved to the redo list (throws std::logic_error when there is none).
  const UndoStep& Undo();
  /// The step to redo, moved back to the undo list (throws std::logic_error when there is none).
  const UndoStep& Redo();
  /// The step Undo() would take, and the one Redo() would (\pre CanUndo(), CanRedo()).
  const UndoStep& LastStep() const { return this->Done.back(); }
  const UndoStep& NextStep() const { return this->Undone.back(); }
  /// Labels of the undoable steps, oldest first.
  std::vector<std::string> Labels() const;
  /// Labels of the redoable steps, the one Redo() would take first.
  std::vector<std::string> RedoLabels() const;
  void Clear();
  /// Drop every step of one mesh (its history no longer applies: it was changed outside).
  void DropMesh(const std::string& meshID);

  /// Default 256 MiB. A single step larger than the limit is still kept (the newest one).
  void SetMemoryLimit(size_t bytes);
  size_t GetMemoryLimit() const { return this->MemoryLimit; }
  size_t GetMemoryUsed() const { return this->MemoryUsed; }

private:
  void Count(const UndoStep& step);
  void Uncount(const UndoStep& step);
  void Trim();
  std::deque<UndoStep> Done;
  std::vector<UndoStep> Undone;
  size_t MemoryLimit = size_t(256) << 20;
  size_t MemoryUsed = 0;
  std::unordered_map<const SurfaceMesh*, int> MeshUses; ///< distinct whole meshes held, and by how many
};

} // namespace meshseg
