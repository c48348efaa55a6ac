#include "MeshSegEditSession.h"

#include "vtkMRMLMeshNode.h"
#include "vtkMeshSegScene.h"

#include <stdexcept>

namespace meshseg {

EditSession::EditSession(SelfIntersectionFinder& finder, Hooks hooks) : Finder(finder), Callbacks(std::move(hooks)) {}

void EditSession::SetScene(vtkMeshSegScene* scene)
{
  this->Scene = scene;
  this->Steps.Clear();
}

vtkMRMLMeshNode* EditSession::MeshNode(const std::string& id) const
{
  return this->Scene ? vtkMRMLMeshNode::SafeDownCast(this->Scene->GetNodeByID(id)) : nullptr;
}

EditOutcome ComputeGuardVerify(MeshTransaction& transaction, OperationRecord& record,
                               const std::function<void(MeshTransaction&, OperationRecord&)>& compute, Guarding guarding,
                               bool announce, bool guardOn, SelfIntersectionFinder& finder,
                               const std::function<void(const char*)>& stage)
{
  EditOutcome outcome;
  outcome.verticesBefore = transaction.Mesh().n_vertices();
  outcome.facesBefore = transaction.Mesh().n_faces();
  if (announce)
    stage(OperationName(record.kind));
  compute(transaction, record);
  outcome.label = record.label;
  if (guarding == Guarding::MovedVertices && guardOn && !transaction.Empty() && !transaction.ChangesTopology() &&
      !transaction.Moved().empty())
  {
    stage("guard");
    const auto guarded = GuardMovedVertices(transaction.Mesh(), transaction.Moved(), transaction.Before(), finder);
    outcome.selfIntersectionsPrevented = guarded.prevented;
    outcome.scaledTo = guarded.scaledTo;
  }
  if (transaction.Empty()) // nothing changed, or the guard took all of it back: not an operation
  {
    outcome.label.clear();
    outcome.verticesAfter = outcome.verticesBefore;
    outcome.facesAfter = outcome.facesBefore;
    return outcome;
  }
  stage("verify");
  transaction.Verify(guarding != Guarding::ByTheStages && guardOn ? &finder : nullptr);
  outcome.verticesAfter = transaction.Result().n_vertices();
  outcome.facesAfter = transaction.Result().n_faces();
  outcome.committed = true;
  return outcome;
}

EditSession::Outcome EditSession::Commit(Edit edit)
{
  if (!edit.parts.empty())
    return this->CommitParts(edit);
  vtkMRMLMeshNode* mesh = edit.mesh;
  OperationRecord& record = edit.record;
  const bool shown = edit.begun != nullptr; // a live drag showed its state: a rollback must tell the node
  std::unique_ptr<MeshTransaction> begun = std::move(edit.begun);
  if (!shown)
  {
    this->ForgetIfChangedOutside(mesh); // its older steps would restore a mixed state
    begun = std::make_unique<MeshTransaction>(mesh->GetMutableMesh());
  }
  MeshTransaction& transaction = *begun;
  auto rollback = [&] {
    transaction.Rollback();
    if (shown)
    {
      this->Callbacks.verticesMoved(mesh, transaction.Moved());
      this->RememberVersion(mesh);
    }
    else
      mesh->UpdateNormals(transaction.Moved());
  };
  Outcome outcome;
  try
  {
    outcome = ComputeGuardVerify(transaction, record, edit.compute, edit.guarding, !shown, this->GuardOn, this->Finder,
                                 this->Callbacks.stage);
    if (!outcome.committed)
    {
      rollback();
      return outcome;
    }
    // Commit: the mesh and its one event, the undo step, the recording.
    record.meshID = mesh->GetID();
    if (edit.item >= 0)
      record.item = edit.item;
    UndoStep step = transaction.MakeStep();
    step.meshID = mesh->GetID();
    step.record = record;
    if (transaction.ChangesTopology())
      mesh->SetMeshWithCurrentNormals(transaction.Result()); // copied into the mesh the transaction refers to
    else
      this->Callbacks.verticesMoved(mesh, transaction.Moved());
    this->RememberVersion(mesh);
    if (this->Recording)
      this->Recorded.push_back(record);
    this->Steps.Push(std::move(step));
  }
  catch (...)
  {
    rollback();
    throw;
  }
  return outcome;
}

EditSession::Outcome EditSession::CommitParts(Edit& edit)
{
  // The parts' meshes in one scene batch (one event for the views), then one undo step.
  {
    vtkMeshSegSceneBatch batch(this->Scene);
    for (const UndoStep& part : edit.parts)
    {
      vtkMRMLMeshNode* node = this->MeshNode(part.meshID);
      node->AdoptMesh(part.meshAfter); // a node's mesh, or a task's with its normals
      this->RememberVersion(node);
    }
    if (edit.withTheParts)
      edit.withTheParts();
  }
  UndoStep step;
  step.record = edit.record;
  step.parts = std::move(edit.parts);
  Outcome outcome;
  outcome.committed = true;
  outcome.label = step.record.label;
  this->Steps.Push(std::move(step));
  return outcome;
}

void EditSession::Restore(const UndoStep& step, bool forward)
{
  if (step.IsGroup())
  {
    // Parts forward in order, backward in reverse; one scene batch.
    vtkMeshSegSceneBatch batch(this->Scene);
    if (forward)
      for (const UndoStep& part : step.parts)
        this->Restore(part, true);
    else
      for (auto part = step.parts.rbegin(); part != step.parts.rend(); ++part)
        this->Restore(*part, false);
    return;
  }
  vtkMRMLMeshNode* mesh = this->MeshNode(step.meshID);
  if (step.ChangesTopology())
    mesh->AdoptMesh(forward ? step.meshAfter : step.meshBefore); // their normals are up to date
  else
  {
    const auto& positions = forward ? step.after : step.before;
    SurfaceMesh& m = mesh->GetMutableMesh();
    for (size_t i = 0; i < step.vertices.size(); ++i)
      m.set_point(SurfaceMesh::VertexHandle(step.vertices[i]), positions[i]);
    this->Callbacks.verticesMoved(mesh, step.vertices);
  }
  this->RememberVersion(mesh);
}

void EditSession::Undo()
{
  if (!this->Steps.CanUndo())
    throw std::logic_error("Nothing to undo");
  this->CheckRestorable(this->Steps.LastStep());
  this->Restore(this->Steps.Undo(), false);
}

void EditSession::Redo()
{
  if (!this->Steps.CanRedo())
    throw std::logic_error("Nothing to redo");
  this->CheckRestorable(this->Steps.NextStep());
  this->Restore(this->Steps.Redo(), true);
}

void EditSession::CheckRestorable(const UndoStep& step) const
{
  if (step.IsGroup())
  {
    for (const UndoStep& part : step.parts)
      this->CheckRestorable(part);
    return;
  }
  vtkMRMLMeshNode* mesh = this->MeshNode(step.meshID);
  if (!mesh)
    throw std::logic_error("The mesh of '" + step.record.label + "' is no longer in the scene");
  if (mesh->IsLocked())
    throw std::logic_error("The mesh of '" + step.record.label + "' is in use (" + mesh->GetLockReason() + ")");
  if (this->ChangedOutside(mesh))
    throw std::logic_error("The mesh '" + mesh->GetName() +
                           "' was changed outside the logic since its last operation; its undo history no longer applies");
  if (!step.ChangesTopology())
    for (int v : step.vertices)
      if (v >= static_cast<int>(mesh->GetMesh().n_vertices()))
        throw std::logic_error("The mesh of '" + step.record.label + "' has changed its vertices since; it cannot be restored");
}

void EditSession::StartRecording()
{
  this->Recording = true;
  this->Recorded.clear();
}

std::vector<OperationRecord> EditSession::StopRecording()
{
  if (!this->Recording)
    throw std::logic_error("StopRecording: not recording");
  this->Recording = false;
  return std::move(this->Recorded);
}

void EditSession::RememberVersion(vtkMRMLMeshNode* mesh)
{
  this->KnownVersions[mesh->GetID()] = { mesh->GetTopologyVersion(), mesh->GetPointsVersion() };
}

bool EditSession::ChangedOutside(vtkMRMLMeshNode* mesh) const
{
  const auto known = this->KnownVersions.find(mesh->GetID());
  return known != this->KnownVersions.end() &&
    known->second != std::make_pair(mesh->GetTopologyVersion(), mesh->GetPointsVersion());
}

void EditSession::ForgetIfChangedOutside(vtkMRMLMeshNode* mesh)
{
  if (this->ChangedOutside(mesh))
    this->Steps.DropMesh(mesh->GetID());
}

void EditSession::MeshRemoved(const std::string& meshID)
{
  this->Steps.DropMesh(meshID);
  this->KnownVersions.erase(meshID);
}

} // namespace meshseg
