#pragma once
// The one commit path (docs/architecture.md) and what it feeds: the undo history, the recording
// (sec. 4.15.2) and the versions of the meshes the logic last left, which tell a change from
// outside. Every mutating operation of the logic is one Edit given to Commit:
//
//   check arguments (the caller) -> compute on a transaction -> guard (when on) -> verify ->
//   commit: the mesh, one labelled undo step, the recording, one event
//
// and an exception at any stage rolls the mesh back, so that nothing changed. An operation on
// several meshes of a 4D data set (Set Mesh, propagation, Track Mesh) gives its whole-mesh parts,
// computed and guarded by its tasks, and they are committed together as one step.

#include "MeshSegLogicExport.h"
#include "MeshSegMeshTransaction.h"
#include "MeshSegOperation.h"
#include "MeshSegSelfIntersection.h"
#include "MeshSegUndoHistory.h"

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

class vtkMeshSegScene;
class vtkMRMLMeshNode;

namespace meshseg {

/// Which guard an operation needs.
enum class Guarding
{
  MovedVertices, ///< the moved vertices are scaled back until none intersect (optimisations)
  ByTheStages,   ///< the computation guarded each of its stages (a drop)
  NotNeeded,     ///< rigid motions and uniform scaling cannot make a mesh intersect itself
};

struct EditOutcome
{
  bool committed = false; ///< false: nothing changed (or the guard took all of it back)
  std::string label;
  size_t verticesBefore = 0, verticesAfter = 0, facesBefore = 0, facesAfter = 0;
  bool selfIntersectionsPrevented = false;
  double scaledTo = 1.0;
};

/// The commit path's stages on one mesh before its commit: compute on the transaction (which
/// fills in the record's label), the guard (when \p guardOn and the edit asks for it), Verify.
/// Returns the outcome, committed = false when nothing changed (then the caller rolls back and
/// commits nothing). Throws what a stage throws; the caller rolls back. The scene's commit
/// (EditSession::Commit) and a propagation's item (MeshSegItemEditor.h) both run their
/// operations through it.
MESHSEGLOGIC_EXPORT EditOutcome ComputeGuardVerify(
  MeshTransaction& transaction, OperationRecord& record,
  const std::function<void(MeshTransaction&, OperationRecord&)>& compute, Guarding guarding, bool announce,
  bool guardOn, SelfIntersectionFinder& finder, const std::function<void(const char*)>& stage);

class MESHSEGLOGIC_EXPORT EditSession
{
public:
  struct Hooks
  {
    /// Called with a stage's name before it runs; an exception from it (a Cancel) aborts.
    std::function<void(const char* stage)> stage;
    /// The mesh node's vertices moved: its event, and the owner's caches of it.
    std::function<void(vtkMRMLMeshNode* mesh, const std::vector<int>& vertices)> verticesMoved;
  };
  EditSession(SelfIntersectionFinder& finder, Hooks hooks);

  void SetScene(vtkMeshSegScene* scene);
  /// The self-intersection guard (on by default).
  void SetGuard(bool on) { this->GuardOn = on; }
  bool GetGuard() const { return this->GuardOn; }

  using Guarding = meshseg::Guarding;
  using Outcome = EditOutcome;
  struct Edit
  {
    OperationRecord record;
    int item = -1; ///< the item of a 4D data set it is made on, recorded
    // One mesh, changed by compute through a transaction (its label goes into the record):
    vtkMRMLMeshNode* mesh = nullptr;
    std::function<void(MeshTransaction&, OperationRecord&)> compute;
    Guarding guarding = Guarding::MovedVertices;
    /// A live drag's transaction, whose state the mesh shows already (nullptr: a new one).
    std::unique_ptr<MeshTransaction> begun;
    // Or several meshes, each replaced whole (meshBefore, meshAfter per part):
    std::vector<UndoStep> parts;
    /// Scene changes that belong with the parts (a propagation's new edge maps), in their batch.
    std::function<void()> withTheParts;
  };
  /// The one commit path. Throws what a stage throws, after the rollback.
  Outcome Commit(Edit edit);

  /// Undo and redo of the history's steps on the scene's meshes. Throw std::logic_error when
  /// there is none, or when the step's mesh is gone, in use, or changed outside the logic.
  void Undo();
  void Redo();
  UndoHistory& History() { return this->Steps; }
  const UndoHistory& History() const { return this->Steps; }

  void StartRecording();
  std::vector<OperationRecord> StopRecording();
  bool IsRecording() const { return this->Recording; }

  /// The logic leaves the mesh as it is now (after a live drag or transformation).
  void RememberVersion(vtkMRMLMeshNode* mesh);
  /// Was the mesh changed since the logic last left it? Then its history no longer applies.
  bool ChangedOutside(vtkMRMLMeshNode* mesh) const;
  /// Drops the history of a mesh changed outside (before a new operation starts on it).
  void ForgetIfChangedOutside(vtkMRMLMeshNode* mesh);
  /// A mesh removed from the scene takes its history with it.
  void MeshRemoved(const std::string& meshID);

private:
  Outcome CommitParts(Edit& edit);
  void Restore(const UndoStep& step, bool forward);
  void CheckRestorable(const UndoStep& step) const;
  vtkMRMLMeshNode* MeshNode(const std::string& id) const;

  SelfIntersectionFinder& Finder;
  Hooks Callbacks;
  vtkMeshSegScene* Scene = nullptr;
  bool GuardOn = true;
  UndoHistory Steps;
  bool Recording = false;
  std::vector<OperationRecord> Recorded;
  std::map<std::string, std::pair<unsigned long, unsigned long>> KnownVersions; // mesh ID -> (topology, points)
};

} // namespace meshseg
