#include "MeshSegPropagation.h"

#include "MeshSegEdgeMaps.h"
#include "MeshSegErrors.h"
#include "MeshSegFormat.h"
#include "MeshSegItemEditor.h"
#include "MeshSegItemTasks.h"
#include "vtkMRMLEdgeMapNode.h"
#include "vtkMRMLMeshNode.h"
#include "vtkMRMLMeshSegVolumeNode.h"
#include "vtkMRMLVolumeSequenceNode.h"
#include "vtkMeshSegScene.h"

#include <cmath>

namespace meshseg {

double DefaultPropagationSigma(int items)
{
  return std::max(1, items) / 3.0;
}

double PropagationWeight(int itemDistance, double sigma)
{
  if (!(sigma > 0.0) || !std::isfinite(sigma))
    throw std::invalid_argument("The propagation sigma must be positive, got " + std::to_string(sigma));
  const double n = static_cast<double>(itemDistance);
  return std::exp(-n * n / (2.0 * sigma * sigma));
}

int RecordedItemOf(const std::vector<OperationRecord>& operations, const std::array<size_t, 3>& dimensions, int items,
                   int activeItem)
{
  int recordedItem = activeItem;
  for (size_t i = 0; i < operations.size(); ++i)
  {
    const OperationRecord& op = operations[i];
    try
    {
      ValidateOperation(op);
    }
    catch (const std::invalid_argument& error)
    {
      throw std::invalid_argument("Propagate: operation " + std::to_string(i) + ": " + error.what());
    }
    // The items share one geometry: a slice beyond it is wrong for every item.
    if (op.kind == OperationKind::Deform && static_cast<size_t>(op.sliceIndex) >= dimensions[static_cast<size_t>(op.sliceAxis)])
      throw std::invalid_argument("Propagate: operation " + std::to_string(i) + " drags in slice " +
                                  std::to_string(op.sliceIndex) + " of axis " + std::to_string(op.sliceAxis) +
                                  ", beyond the volumes");
    if (op.item >= 0)
      recordedItem = op.item;
  }
  if (recordedItem < 0 || recordedItem >= items)
    throw std::out_of_range("Propagate: the operations were recorded on item " + std::to_string(recordedItem) +
                            ", which this data set does not have");
  return recordedItem;
}

namespace {

/// The edges of an edge map node, as the item editor keeps them.
MeshEdges EdgesOf(const vtkMRMLEdgeMapNode& map)
{
  MeshEdges edges;
  edges.voxels = map.GetEdges();
  edges.box = map.GetBox();
  edges.meshExtent = map.GetMeshExtent();
  edges.meshCentre = map.GetMeshCentre();
  edges.description = map.GetDescription();
  return edges;
}

} // namespace

PropagationOutcome PropagateToItem(const PropagationTarget& target, const std::vector<OperationRecord>& operations,
                                   int recordedItem, bool weight, double sigma,
                                   const EdgeDetectionSettings& edgeSettings, const std::atomic<bool>& cancel)
{
  if (!target.volume || !target.volume->HasImage())
    throw std::invalid_argument("PropagateToItem: the item has no volume");
  // The task's own copy of the item's mesh and edges, on the item's voxels (read only).
  ItemEditor item(*target.mesh, *target.volume->GetImage(),
                  target.edges ? std::optional<MeshEdges>(EdgesOf(*target.edges)) : std::nullopt, edgeSettings, cancel);
  PropagationOutcome outcome;
  auto skip = [&](const OperationRecord& op, const std::string& why) {
    ++outcome.skipped;
    outcome.skippedWhy.push_back(std::string(OperationName(op.kind)) + ": " + why);
  };
  for (const OperationRecord& recorded : operations)
  {
    if (cancel)
      throw OperationCancelled();
    const double w = weight ? PropagationWeight(std::abs(target.item - recordedItem), sigma) : 1.0;
    const bool motion = IsMotion(recorded.kind);
    if (motion && w < MinimumPropagationWeight)
    {
      skip(recorded, "weight below the minimum");
      continue;
    }
    const OperationRecord op = motion ? WeightOperation(recorded, w) : recorded;
    try
    {
      ReplayOperation(op, item);
      ++outcome.applied;
    }
    catch (const OperationCancelled&)
    {
      throw;
    }
    catch (const std::bad_optional_access&)
    {
      skip(op, "the record lacks its numbers");
    }
    catch (const std::exception& e)
    {
      skip(op, e.what()); // e.g. the guard refused the result on this item
    }
  }
  outcome.mesh = item.Mesh(); // the task's copy goes with it: no copy
  if (item.EdgesChanged())
  {
    outcome.edges = vtkSmartPointer<vtkMRMLEdgeMapNode>::New();
    outcome.edges->SetName(target.volume->GetName() + " edges");
    SetEdgeMap(outcome.edges, *item.Edges(), target.volume);
    outcome.edges->SetVolumeID(target.volume->GetID());
  }
  return outcome;
}

std::vector<PropagationTarget> PropagationTargets(vtkMeshSegScene* scene, const vtkMRMLVolumeSequenceNode& sequence,
                                                  const std::vector<int>& items)
{
  std::vector<PropagationTarget> targets;
  targets.reserve(items.size());
  for (int item : items)
  {
    PropagationTarget target;
    target.item = item;
    target.volume = sequence.GetVolume(item);
    target.mesh = sequence.GetMesh(item)->ShareMesh(); // the tasks never read the scene
    target.edges = EdgeMapOf(scene, target.volume->GetID());
    targets.push_back(std::move(target));
  }
  return targets;
}

std::vector<PropagationOutcome> PropagateToItems(const std::vector<PropagationTarget>& targets,
                                                 const std::vector<OperationRecord>& operations, int recordedItem,
                                                 bool weight, double sigma, const EdgeDetectionSettings& edgeSettings,
                                                 int threads, const std::function<void()>& progress)
{
  std::vector<PropagationOutcome> outcomes(targets.size());
  RunItemTasks(targets.size(), threads, progress, [&](size_t i, const std::atomic<bool>& cancel) {
    outcomes[i] = PropagateToItem(targets[i], operations, recordedItem, weight, sigma, edgeSettings, cancel);
  });
  return outcomes;
}

std::string PropagationLabel(size_t operations, int recordedItem, size_t items, bool weight, double sigma)
{
  return "Propagate " + std::to_string(operations) + " operations from item " + std::to_string(recordedItem) + " to " +
         std::to_string(items) + " items (" + (weight ? Format("weighted, sigma %.3g", sigma) : "unweighted") + ")";
}

void AddEdgesFound(vtkMeshSegScene* scene, const std::vector<PropagationTarget>& targets,
                   const std::vector<PropagationOutcome>& outcomes)
{
  for (size_t i = 0; i < targets.size(); ++i)
    if (outcomes[i].edges)
    {
      if (targets[i].edges)
        scene->RemoveNode(const_cast<vtkMRMLEdgeMapNode*>(targets[i].edges));
      outcomes[i].edges->SetName(targets[i].volume->GetName() + " edges");
      scene->AddNode(outcomes[i].edges);
    }
}

} // namespace meshseg
