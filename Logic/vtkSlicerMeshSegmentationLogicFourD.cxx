// The logic facade's 4D operations (sec. 4.14, 4.15.2): the mesh of an item, Set Mesh (alg. 4.16),
// the propagation of recorded operations (alg. 4.17, 4.19; MeshSegPropagation.h) and Track Mesh
// (MeshSegMotionTracking.h), each one undo step over several meshes.

#include "vtkSlicerMeshSegmentationLogic.h"
#include "vtkSlicerMeshSegmentationLogicInternal.h"

#include "MeshSegEdgeMaps.h"
#include "MeshSegItemTasks.h"
#include "MeshSegMeshTracking.h"
#include "MeshSegPropagation.h"
#include "vtkMRMLEdgeMapNode.h"
#include "vtkMRMLMeshNode.h"
#include "vtkMRMLMeshSegVolumeNode.h"
#include "vtkMRMLVolumeSequenceNode.h"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <memory>
#include <set>

namespace {

vtkMRMLVolumeSequenceNode* RequireSequence(vtkMRMLVolumeSequenceNode* sequence, const char* what)
{
  if (!sequence)
    throw std::logic_error(std::string(what) + " needs a 4D data set: call SetActive(mesh, sequence, item) first");
  return sequence;
}

// OpenMesh's meshes have no move, so a mesh passed by value or "moved" is copied whole; the 4D
// operations pass shared meshes instead, and take the items' meshes with ShareMesh (no copy).
using MeshPointer = std::shared_ptr<const meshseg::SurfaceMesh>;

/// The given target items, or when none are given every item but \p source.
std::vector<int> TargetsOrAllOthers(const std::vector<int>& targets, const vtkMRMLVolumeSequenceNode* sequence,
                                    int source)
{
  if (!targets.empty())
    return targets;
  std::vector<int> items;
  for (int i = 0; i < sequence->GetNumberOfItems(); ++i)
    if (i != source)
      items.push_back(i);
  return items;
}

/// A whole-mesh part of a group step.
meshseg::UndoStep MeshPart(vtkMRMLMeshNode* node, MeshPointer before, MeshPointer after, const std::string& label)
{
  meshseg::UndoStep part;
  part.meshID = node->GetID();
  part.record.label = label;
  part.meshBefore = std::move(before);
  part.meshAfter = std::move(after);
  return part;
}

/// Throws before anything changes for a target item of a whole-mesh 4D operation that is out of
/// range, given twice, without a mesh of its own or with one in use; and, for an operation that
/// carries the \p source mesh (the active item's) to others, the active item itself.
void CheckTargetItems(const vtkSlicerMeshSegmentationLogic& logic, const std::vector<int>& items,
                      const vtkMRMLMeshNode* source, const char* what)
{
  std::set<int> seen;
  for (int item : items)
  {
    vtkMRMLMeshNode* target = logic.MeshOf(item); // range checked
    if (source && item == logic.GetActiveItem())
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

} // namespace

vtkMRMLMeshNode* vtkSlicerMeshSegmentationLogic::MeshOf(int item) const
{
  vtkMRMLVolumeSequenceNode* sequence = RequireSequence(this->GetActiveSequence(), "MeshOf");
  if (item < 0 || item >= sequence->GetNumberOfItems())
    throw std::out_of_range("Item " + std::to_string(item) + " is out of range (" +
                            std::to_string(sequence->GetNumberOfItems()) + " items)");
  return sequence->GetMesh(item);
}

std::string vtkSlicerMeshSegmentationLogic::SetMeshTo(const std::vector<int>& items)
{
  RequireSequence(this->GetActiveSequence(), "SetMeshTo");
  vtkMRMLMeshNode* source = this->Internal->RequireEditableMesh("Set Mesh");
  if (items.empty())
    throw std::invalid_argument("SetMeshTo: no items given");
  CheckTargetItems(*this, items, source, "SetMeshTo");
  meshseg::EditSession::Edit edit;
  edit.record.kind = meshseg::OperationKind::SetMesh;
  edit.record.label = "Set the mesh of item " + std::to_string(this->Internal->ActiveItem) + " to " +
                      std::to_string(items.size()) + (items.size() == 1 ? " item" : " items");
  const MeshPointer copy = source->ShareMesh();
  for (int item : items)
    edit.parts.push_back(MeshPart(this->MeshOf(item), this->MeshOf(item)->ShareMesh(), copy, edit.record.label));
  return this->Internal->Session.Commit(std::move(edit)).label;
}

vtkSlicerMeshSegmentationLogic::PropagationResult vtkSlicerMeshSegmentationLogic::Propagate(
  const std::vector<meshseg::OperationRecord>& operations, const std::vector<int>& targets, bool weighted,
  std::optional<double> sigma, int threads)
{
  const auto start = std::chrono::steady_clock::now();
  vtkMRMLVolumeSequenceNode* sequence = RequireSequence(this->GetActiveSequence(), "Propagate");
  if (this->Internal->Drag || this->Internal->LiveTransform)
    throw std::logic_error("Propagate cannot start during a drag; end or cancel the drag first");
  if (operations.empty())
    throw std::invalid_argument("Propagate: no operations given");
  const int recordedItem = meshseg::RecordedItemOf(operations, sequence->GetVolume(0)->GetDimensions(),
                                                   sequence->GetNumberOfItems(), this->Internal->ActiveItem);
  const double s = sigma ? *sigma : meshseg::DefaultPropagationSigma(sequence->GetNumberOfItems());
  meshseg::PropagationWeight(0, s); // checks sigma
  if (threads < 0)
    throw std::invalid_argument("Propagate: the number of threads must be >= 0");

  PropagationResult result;
  result.items = TargetsOrAllOthers(targets, sequence, recordedItem);
  CheckTargetItems(*this, result.items, nullptr, "Propagate"); // the operations replay on any item
  std::vector<meshseg::PropagationTarget> inputs;
  inputs.reserve(result.items.size());
  for (int item : result.items)
  {
    meshseg::PropagationTarget target;
    target.item = item;
    target.volume = sequence->GetVolume(item);
    target.mesh = this->MeshOf(item)->ShareMesh(); // the tasks never read the scene; also the undo step's before
    target.edges = meshseg::EdgeMapOf(this->Internal->Scene, target.volume->GetID());
    inputs.push_back(std::move(target));
  }

  std::vector<meshseg::PropagationOutcome> outcomes(inputs.size());
  const meshseg::EdgeDetectionSettings edgeSettings = this->Internal->EdgeSettings;
  meshseg::RunItemTasks(inputs.size(), threads, [this] { this->Internal->Stage("propagation"); }, [&](size_t i, const std::atomic<bool>& cancel) {
    outcomes[i] = meshseg::PropagateToItem(inputs[i], operations, recordedItem, weighted, s, edgeSettings, cancel);
  });

  // Commit: the targets' meshes and one undo step; edges the tasks found go into the scene.
  char weighting[64];
  std::snprintf(weighting, sizeof(weighting), weighted ? "weighted, sigma %.3g" : "unweighted", s);
  meshseg::EditSession::Edit edit;
  edit.record.kind = meshseg::OperationKind::Propagate;
  edit.record.label = "Propagate " + std::to_string(operations.size()) + " operations from item " +
                      std::to_string(recordedItem) + " to " + std::to_string(inputs.size()) + " items (" + weighting + ")";
  for (size_t i = 0; i < inputs.size(); ++i)
  {
    edit.parts.push_back(MeshPart(this->MeshOf(inputs[i].item), inputs[i].mesh, outcomes[i].mesh, edit.record.label));
    result.applied.push_back(outcomes[i].applied);
    result.skipped.push_back(outcomes[i].skipped);
    for (const std::string& why : outcomes[i].skippedWhy)
      result.skippedWhy.push_back("item " + std::to_string(inputs[i].item) + ": " + why);
  }
  edit.withTheParts = [&] { // the edges the tasks found
    for (size_t i = 0; i < inputs.size(); ++i)
      if (outcomes[i].edges)
      {
        if (inputs[i].edges)
          this->Internal->Scene->RemoveNode(const_cast<vtkMRMLEdgeMapNode*>(inputs[i].edges));
        outcomes[i].edges->SetName(inputs[i].volume->GetName() + " edges");
        this->Internal->Scene->AddNode(outcomes[i].edges);
      }
  };
  result.label = this->Internal->Session.Commit(std::move(edit)).label;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

vtkSlicerMeshSegmentationLogic::TrackingResult vtkSlicerMeshSegmentationLogic::TrackMesh(
  const std::vector<int>& targets, const meshseg::MotionTrackingSettings& settings, int threads)
{
  const auto start = std::chrono::steady_clock::now();
  vtkMRMLVolumeSequenceNode* sequence = RequireSequence(this->GetActiveSequence(), "TrackMesh");
  vtkMRMLMeshNode* sourceNode = this->Internal->RequireEditableMesh("Track Mesh");
  if (sequence->GetKind() != vtkMRMLVolumeSequenceNode::Kind::Time)
    throw std::invalid_argument("Track Mesh follows motion between time points; the items of a multimodal data set "
                                "show different contrasts of one registered anatomy (use Set Mesh)");
  meshseg::ValidateMotionTrackingSettings(settings);
  if (threads < 0)
    throw std::invalid_argument("TrackMesh: the number of threads must be >= 0");
  TrackingResult result;
  result.items = TargetsOrAllOthers(targets, sequence, this->Internal->ActiveItem);
  CheckTargetItems(*this, result.items, sourceNode, "TrackMesh");

  // The tasks read the source mesh and the volumes only (copies and read-only images).
  const MeshPointer source = sourceNode->ShareMesh();
  const meshseg::FloatImage3* fixed = sequence->GetVolume(this->Internal->ActiveItem)->GetImage();
  std::vector<meshseg::TrackedMesh> carried(result.items.size());
  meshseg::RunItemTasks(result.items.size(), threads, [this] { this->Internal->Stage("tracking"); },
                        [&](size_t i, const std::atomic<bool>& cancel) {
                          carried[i] = meshseg::TrackMeshToItem(*source, *fixed, *sequence->GetVolume(result.items[i])->GetImage(),
                                                                settings, result.items[i], cancel);
                        });
  meshseg::EditSession::Edit edit;
  edit.record.kind = meshseg::OperationKind::TrackMesh;
  edit.record.label = "Track the mesh of item " + std::to_string(this->Internal->ActiveItem) + " to " +
                      std::to_string(result.items.size()) + (result.items.size() == 1 ? " item" : " items");
  for (size_t i = 0; i < result.items.size(); ++i)
  {
    edit.parts.push_back(MeshPart(this->MeshOf(result.items[i]), this->MeshOf(result.items[i])->ShareMesh(),
                                  carried[i].mesh, edit.record.label));
    result.largestMove.push_back(carried[i].largestMove);
    result.scaledTo.push_back(carried[i].scaledTo);
  }
  result.label = this->Internal->Session.Commit(std::move(edit)).label;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}
