// The logic facade's 4D operations (sec. 4.14, 4.15.2): the mesh of an item, Set Mesh (alg. 4.16),
// the propagation of recorded operations (alg. 4.17, 4.19; MeshSegPropagation.h) and Track Mesh
// (MeshSegMotionTracking.h), each one undo step over several meshes.

#include "vtkSlicerMeshSegmentationLogic.h"

#include "MeshSegPropagation.h"
#include "vtkMRMLEdgeMapNode.h"
#include "vtkMRMLMeshNode.h"
#include "vtkMRMLVolumeNode.h"
#include "vtkMRMLVolumeSequenceNode.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <chrono>
#include <cstdio>
#include <exception>
#include <memory>
#include <mutex>
#include <set>
#include <thread>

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

} // namespace

vtkMRMLMeshNode* vtkSlicerMeshSegmentationLogic::MeshOf(int item) const
{
  vtkMRMLVolumeSequenceNode* sequence = RequireSequence(this->GetActiveSequence(), "MeshOf");
  if (item < 0 || item >= sequence->GetNumberOfItems())
    throw std::out_of_range("Item " + std::to_string(item) + " is out of range (" +
                            std::to_string(sequence->GetNumberOfItems()) + " items)");
  return sequence->GetMesh(item);
}

void vtkSlicerMeshSegmentationLogic::SetEdgeDetectionSettings(const meshseg::EdgeDetectionSettings& settings)
{
  meshseg::ValidateEdgeDetectionSettings(settings);
  this->EdgeSettings = settings;
}

void vtkSlicerMeshSegmentationLogic::CheckTargetItems(const std::vector<int>& items, const vtkMRMLMeshNode* source,
                                                      const char* what) const
{
  std::set<int> seen;
  for (int item : items)
  {
    vtkMRMLMeshNode* target = this->MeshOf(item); // range checked
    if (source && item == this->ActiveItem)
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

std::string vtkSlicerMeshSegmentationLogic::CommitMeshParts(meshseg::UndoStep step)
{
  {
    vtkMeshSegSceneBatch batch(this->Scene);
    for (const meshseg::UndoStep& part : step.parts)
    {
      auto* node = vtkMRMLMeshNode::SafeDownCast(this->Scene->GetNodeByID(part.meshID));
      node->AdoptMesh(part.meshAfter); // a node's mesh, or tracked with its normals
      this->RememberVersion(node);
    }
  }
  const std::string label = step.record.label;
  this->History.Push(std::move(step));
  return label;
}

std::string vtkSlicerMeshSegmentationLogic::SetMeshTo(const std::vector<int>& items)
{
  RequireSequence(this->GetActiveSequence(), "SetMeshTo");
  vtkMRMLMeshNode* source = this->RequireEditableMesh("Set Mesh");
  if (items.empty())
    throw std::invalid_argument("SetMeshTo: no items given");
  this->CheckTargetItems(items, source, "SetMeshTo");
  meshseg::UndoStep step;
  step.record.type = "set_mesh";
  step.record.label = "Set the mesh of item " + std::to_string(this->ActiveItem) + " to " +
                      std::to_string(items.size()) + (items.size() == 1 ? " item" : " items");
  const MeshPointer copy = source->ShareMesh();
  for (int item : items)
    step.parts.push_back(MeshPart(this->MeshOf(item), this->MeshOf(item)->ShareMesh(), copy, step.record.label));
  return this->CommitMeshParts(std::move(step));
}

vtkSlicerMeshSegmentationLogic::PropagationResult vtkSlicerMeshSegmentationLogic::Propagate(
  const std::vector<meshseg::OperationRecord>& operations, const std::vector<int>& targets, bool weighted,
  std::optional<double> sigma, int threads)
{
  const auto start = std::chrono::steady_clock::now();
  vtkMRMLVolumeSequenceNode* sequence = RequireSequence(this->GetActiveSequence(), "Propagate");
  if (this->Drag || this->LiveTransform)
    throw std::logic_error("Propagate cannot start during a drag; end or cancel the drag first");
  if (operations.empty())
    throw std::invalid_argument("Propagate: no operations given");
  int recordedItem = this->ActiveItem;
  for (size_t i = 0; i < operations.size(); ++i)
  {
    const meshseg::OperationRecord& op = operations[i];
    try
    {
      meshseg::ValidateOperation(op);
    }
    catch (const std::invalid_argument& error)
    {
      throw std::invalid_argument("Propagate: operation " + std::to_string(i) + ": " + error.what());
    }
    // The items share one geometry: a slice beyond it is wrong for every item.
    if (op.type == "deform" &&
        static_cast<size_t>(op.sliceIndex) >= sequence->GetVolume(0)->GetDimensions()[static_cast<size_t>(op.sliceAxis)])
      throw std::invalid_argument("Propagate: operation " + std::to_string(i) + " drags in slice " +
                                  std::to_string(op.sliceIndex) + " of axis " + std::to_string(op.sliceAxis) +
                                  ", beyond the volumes");
    if (op.item >= 0)
      recordedItem = op.item;
  }
  if (recordedItem < 0 || recordedItem >= sequence->GetNumberOfItems())
    throw std::out_of_range("Propagate: the operations were recorded on item " + std::to_string(recordedItem) +
                            ", which this data set does not have");
  const double s = sigma ? *sigma : meshseg::DefaultPropagationSigma(sequence->GetNumberOfItems());
  meshseg::PropagationWeight(0, s); // checks sigma
  if (threads < 0)
    throw std::invalid_argument("Propagate: the number of threads must be >= 0");

  PropagationResult result;
  result.items = TargetsOrAllOthers(targets, sequence, recordedItem);
  this->CheckTargetItems(result.items, nullptr, "Propagate"); // the operations replay on any item
  std::vector<meshseg::PropagationTarget> inputs;
  inputs.reserve(result.items.size());
  for (int item : result.items)
  {
    meshseg::PropagationTarget target;
    target.item = item;
    target.volume = sequence->GetVolume(item);
    target.mesh = this->MeshOf(item)->ShareMesh(); // the tasks never read the scene; also the undo step's before
    for (vtkMRMLNode* node : this->Scene->GetNodesByClass("vtkMRMLEdgeMapNode"))
      if (vtkMRMLEdgeMapNode::SafeDownCast(node)->GetVolumeID() == target.volume->GetID())
        target.edges = vtkMRMLEdgeMapNode::SafeDownCast(node);
    inputs.push_back(std::move(target));
  }

  std::vector<meshseg::PropagationOutcome> outcomes(inputs.size());
  const meshseg::EdgeDetectionSettings edgeSettings = this->EdgeSettings;
  this->RunItemTasks(inputs.size(), threads, "propagation", [&](size_t i, const std::atomic<bool>& cancel) {
    outcomes[i] = meshseg::PropagateToItem(inputs[i], operations, recordedItem, weighted, s, edgeSettings, cancel);
  });

  // Commit: the targets' meshes and one undo step; edges the tasks found go into the scene.
  char weighting[64];
  std::snprintf(weighting, sizeof(weighting), weighted ? "weighted, sigma %.3g" : "unweighted", s);
  meshseg::UndoStep step;
  step.record.type = "propagate";
  step.record.label = "Propagate " + std::to_string(operations.size()) + " operations from item " +
                      std::to_string(recordedItem) + " to " + std::to_string(inputs.size()) + " items (" + weighting + ")";
  for (size_t i = 0; i < inputs.size(); ++i)
    step.parts.push_back(MeshPart(this->MeshOf(inputs[i].item), inputs[i].mesh, outcomes[i].mesh, step.record.label));
  {
    vtkMeshSegSceneBatch batch(this->Scene);
    for (size_t i = 0; i < inputs.size(); ++i)
    {
      auto* node = vtkMRMLMeshNode::SafeDownCast(this->Scene->GetNodeByID(step.parts[i].meshID));
      node->AdoptMesh(step.parts[i].meshAfter); // the task's node kept its normals
      this->RememberVersion(node);
      if (outcomes[i].edges)
      {
        if (inputs[i].edges)
          this->Scene->RemoveNode(const_cast<vtkMRMLEdgeMapNode*>(inputs[i].edges));
        outcomes[i].edges->SetName(inputs[i].volume->GetName() + " edges");
        this->Scene->AddNode(outcomes[i].edges);
      }
      result.applied.push_back(outcomes[i].applied);
      result.skipped.push_back(outcomes[i].skipped);
      for (const std::string& why : outcomes[i].skippedWhy)
        result.skippedWhy.push_back("item " + std::to_string(inputs[i].item) + ": " + why);
    }
  }
  result.label = step.record.label;
  this->History.Push(std::move(step));
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

void vtkSlicerMeshSegmentationLogic::RunItemTasks(size_t count, int threads, const char* stage,
                                                  const std::function<void(size_t, const std::atomic<bool>&)>& task)
{
  // One task per item; workers take the next item until none is left.
  const int workers = std::max(1, std::min<int>(static_cast<int>(count),
                                                threads > 0 ? threads : static_cast<int>(std::thread::hardware_concurrency())));
  std::vector<std::exception_ptr> errors(count);
  std::atomic<size_t> next{ 0 };
  std::atomic<int> running{ workers };
  std::atomic<bool> cancel{ false };
  std::vector<std::thread> pool;
  for (int w = 0; w < workers; ++w)
    pool.emplace_back([&] {
      for (size_t i = next++; i < count && !cancel; i = next++)
        try
        {
          task(i, cancel);
        }
        catch (...)
        {
          errors[i] = std::current_exception();
          cancel = true; // one failure fails them all: stop the others
        }
      --running;
    });
  std::exception_ptr stopped;
  while (running > 0)
  {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (!stopped)
      try
      {
        this->Stage(stage);
      }
      catch (...)
      {
        stopped = std::current_exception();
        cancel = true;
      }
  }
  for (std::thread& t : pool)
    t.join();
  if (stopped)
    std::rethrow_exception(stopped);
  // The failure that stopped the others, not the Cancel they then saw.
  std::exception_ptr cancelled;
  for (const std::exception_ptr& error : errors)
    if (error)
      try
      {
        std::rethrow_exception(error);
      }
      catch (const meshseg::PropagationCancelled&)
      {
        cancelled = error;
      }
  if (cancelled)
    std::rethrow_exception(cancelled);
}

vtkSlicerMeshSegmentationLogic::TrackingResult vtkSlicerMeshSegmentationLogic::TrackMesh(
  const std::vector<int>& targets, const meshseg::MotionTrackingSettings& settings, int threads)
{
  const auto start = std::chrono::steady_clock::now();
  vtkMRMLVolumeSequenceNode* sequence = RequireSequence(this->GetActiveSequence(), "TrackMesh");
  vtkMRMLMeshNode* source = this->RequireEditableMesh("Track Mesh");
  if (sequence->GetKind() != vtkMRMLVolumeSequenceNode::Kind::Time)
    throw std::invalid_argument("Track Mesh follows motion between time points; the items of a multimodal data set "
                                "show different contrasts of one registered anatomy (use Set Mesh)");
  meshseg::ValidateMotionTrackingSettings(settings);
  if (threads < 0)
    throw std::invalid_argument("TrackMesh: the number of threads must be >= 0");
  TrackingResult result;
  result.items = TargetsOrAllOthers(targets, sequence, this->ActiveItem);
  this->CheckTargetItems(result.items, source, "TrackMesh");

  // The tasks read the source mesh and the volumes only (copies and read-only images).
  const MeshPointer shared = source->ShareMesh();
  const meshseg::SurfaceMesh& sourceMesh = *shared;
  const vtkMRMLVolumeNode* fixed = sequence->GetVolume(this->ActiveItem);
  std::vector<MeshPointer> carried(result.items.size());
  result.largestMove.assign(result.items.size(), 0.0);
  result.scaledTo.assign(result.items.size(), 1.0);
  this->RunItemTasks(result.items.size(), threads, "tracking", [&](size_t i, const std::atomic<bool>& cancel) {
    const vtkMRMLVolumeNode* moving = sequence->GetVolume(result.items[i]);
    const std::vector<Vec3> motion = meshseg::TrackVertices(*fixed, *moving, sourceMesh, settings, &cancel);
    auto tracked = std::make_shared<meshseg::SurfaceMesh>(sourceMesh);
    meshseg::SurfaceMesh& mesh = *tracked;
    std::vector<int> vertices(mesh.n_vertices());
    std::vector<Vec3> from(mesh.n_vertices());
    for (const auto v : mesh.vertices())
    {
      const size_t k = static_cast<size_t>(v.idx());
      vertices[k] = v.idx();
      from[k] = mesh.point(v);
      mesh.set_point(v, from[k] + motion[k]);
      result.largestMove[i] = std::max(result.largestMove[i], motion[k].norm());
      if (!std::isfinite(motion[k][0] + motion[k][1] + motion[k][2]))
        throw std::runtime_error("Track Mesh: the motion to item " + std::to_string(result.items[i]) +
                                 " is not finite; nothing was changed");
    }
    meshseg::SelfIntersectionFinder finder;
    result.scaledTo[i] = meshseg::GuardMovedVertices(mesh, vertices, from, finder).scaledTo;
    mesh.update_normals();
    carried[i] = std::move(tracked);
  });

  meshseg::UndoStep step;
  step.record.type = "track_mesh";
  step.record.label = "Track the mesh of item " + std::to_string(this->ActiveItem) + " to " +
                      std::to_string(result.items.size()) + (result.items.size() == 1 ? " item" : " items");
  for (size_t i = 0; i < result.items.size(); ++i)
    step.parts.push_back(MeshPart(this->MeshOf(result.items[i]), this->MeshOf(result.items[i])->ShareMesh(),
                                  carried[i], step.record.label));
  result.label = this->CommitMeshParts(std::move(step));
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}
