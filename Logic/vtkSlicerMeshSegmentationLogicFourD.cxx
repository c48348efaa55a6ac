// The logic facade's 4D operations (sec. 4.14, 4.15.2): the mesh of an item, Set Mesh (alg. 4.16),
// the propagation of recorded operations (alg. 4.17, 4.19; MeshSegPropagation.h) and Track Mesh
// (MeshSegMotionTracking.h), each one undo step over several meshes.

#include "vtkSlicerMeshSegmentationLogic.h"
#include "vtkSlicerMeshSegmentationLogicInternal.h"

#include "MeshSegItemEdits.h"
#include "MeshSegMeshTracking.h"
#include "MeshSegPropagation.h"
#include "vtkMRMLMeshNode.h"
#include "vtkMRMLMeshSegVolumeNode.h"
#include "vtkMRMLVolumeSequenceNode.h"

#include <chrono>
#include <memory>

namespace {

vtkMRMLVolumeSequenceNode* RequireSequence(vtkMRMLVolumeSequenceNode* sequence, const char* what)
{
  if (!sequence)
    throw std::logic_error(std::string(what) + " needs a 4D data set: call SetActive(mesh, sequence, item) first");
  return sequence;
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
  vtkMRMLVolumeSequenceNode* sequence = RequireSequence(this->GetActiveSequence(), "SetMeshTo");
  vtkMRMLMeshNode* source = this->Internal->RequireEditableMesh("Set Mesh");
  if (items.empty())
    throw std::invalid_argument("SetMeshTo: no items given");
  meshseg::CheckTargetItems(*sequence, items, this->Internal->ActiveItem, source, "SetMeshTo");
  const std::string label =
    "Set the mesh of item " + std::to_string(this->Internal->ActiveItem) + " to " + meshseg::ItemCount(items.size());
  const std::vector<std::shared_ptr<const meshseg::SurfaceMesh>> copies(items.size(), source->ShareMesh());
  return this->Internal->Session.Commit(meshseg::ItemMeshesEdit(meshseg::OperationKind::SetMesh, label, *sequence,
                                                                items, copies)).label;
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
  result.items = meshseg::TargetsOrAllOthers(targets, *sequence, recordedItem);
  // The operations replay on any item, the recorded one too.
  meshseg::CheckTargetItems(*sequence, result.items, this->Internal->ActiveItem, nullptr, "Propagate");
  const std::vector<meshseg::PropagationTarget> inputs =
    meshseg::PropagationTargets(this->Internal->Scene, *sequence, result.items);
  const std::vector<meshseg::PropagationOutcome> outcomes = meshseg::PropagateToItems(
    inputs, operations, recordedItem, weighted, s, this->Internal->EdgeSettings, threads,
    [this] { this->Internal->Stage("propagation"); });

  // Commit: the targets' meshes and one undo step; edges the tasks found go into the scene.
  std::vector<std::shared_ptr<const meshseg::SurfaceMesh>> meshes;
  for (size_t i = 0; i < inputs.size(); ++i)
  {
    meshes.push_back(outcomes[i].mesh);
    result.applied.push_back(outcomes[i].applied);
    result.skipped.push_back(outcomes[i].skipped);
    for (const std::string& why : outcomes[i].skippedWhy)
      result.skippedWhy.push_back("item " + std::to_string(inputs[i].item) + ": " + why);
  }
  const std::string label = meshseg::PropagationLabel(operations.size(), recordedItem, inputs.size(), weighted, s);
  meshseg::EditSession::Edit edit =
    meshseg::ItemMeshesEdit(meshseg::OperationKind::Propagate, label, *sequence, result.items, meshes);
  edit.withTheParts = [&] { meshseg::AddEdgesFound(this->Internal->Scene, inputs, outcomes); };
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
  result.items = meshseg::TargetsOrAllOthers(targets, *sequence, this->Internal->ActiveItem);
  meshseg::CheckTargetItems(*sequence, result.items, this->Internal->ActiveItem, sourceNode, "TrackMesh");
  const std::shared_ptr<const meshseg::SurfaceMesh> source = sourceNode->ShareMesh(); // the tasks never read the scene
  const std::vector<meshseg::TrackedMesh> carried =
    meshseg::TrackMeshToItems(*source, *sequence, this->Internal->ActiveItem, result.items, settings,
                              threads, [this] { this->Internal->Stage("tracking"); });
  std::vector<std::shared_ptr<const meshseg::SurfaceMesh>> meshes;
  for (const meshseg::TrackedMesh& tracked : carried)
  {
    meshes.push_back(tracked.mesh);
    result.largestMove.push_back(tracked.largestMove);
    result.scaledTo.push_back(tracked.scaledTo);
  }
  const std::string label = "Track the mesh of item " + std::to_string(this->Internal->ActiveItem) + " to " +
                            meshseg::ItemCount(result.items.size());
  meshseg::EditSession::Edit edit =
    meshseg::ItemMeshesEdit(meshseg::OperationKind::TrackMesh, label, *sequence, result.items, meshes);
  result.label = this->Internal->Session.Commit(std::move(edit)).label;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}
