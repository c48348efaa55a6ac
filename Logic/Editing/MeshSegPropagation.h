#pragma once
// 4D propagation (sec. 4.14, 4.15.2, alg. 4.17, 4.19): the operations recorded on one item of a
// 4D data set replayed on another item as the user would have done them there, scaled by the
// Gaussian of eq. 4.5 over the number of items between the two.
//
// Weighting (sec. 4.14): w = exp(-n^2 / (2 sigma^2)), n = |target item - recorded item| (our
// reading of "the number of datasets that lie between": the index distance, so that the item
// itself has w = 1), sigma = a third of the number of items by default (sec. 4.15.2). A
// translation, a rotation angle and a scale's change (factor - 1) are multiplied by w; a
// deformation's vector and its kernel size too. An operation whose weight is below
// MinimumPropagationWeight is left out on that item (the Gaussian's tail: a drag of less than 5%
// of its length).
//
// Replay on an item (PropagateToItem): a deformation's centre is the point of that item's own cut
// on the recorded slice closest to the recorded centre, whatever that mesh's topology; the drop
// is that centre plus the weighted vector; Sticky Edges uses the item's edges (detected with the
// given settings when the item has none yet). A rotation or scaling is about the item's own mesh
// centre, as the user's would be there. Optimisations replay unweighted; one given as vertex or
// face numbers only where those numbers exist in the item's mesh (on another tessellation they
// name other elements: such records are best left out of a propagation). Each item's task runs the
// operation table's rows on its own copy of the item's mesh and edges, on the item's voxels (read
// only), with no scene (MeshSegItemEditor.h); so items are replayed in parallel, and the caller
// commits the results.

#include "MeshSegEdgeDetection.h"
#include "MeshSegLogicExport.h"
#include "MeshSegOperation.h"
#include "MeshSegSurfaceMesh.h"

#include <vtkSmartPointer.h>

#include <array>
#include <atomic>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

class vtkMeshSegScene;
class vtkMRMLEdgeMapNode;
class vtkMRMLMeshSegVolumeNode;
class vtkMRMLVolumeSequenceNode;

namespace meshseg {

constexpr double MinimumPropagationWeight = 0.05;

/// Sec. 4.15.2: a third of the number of items.
MESHSEGLOGIC_EXPORT double DefaultPropagationSigma(int items);
/// Eq. 4.5 normalised by gauss(0), at the index distance; throws std::invalid_argument unless
/// sigma > 0 and finite.
MESHSEGLOGIC_EXPORT double PropagationWeight(int itemDistance, double sigma);

/// The item the operations were recorded on (the last record's item, or \p activeItem for records
/// made on a 3D volume). Throws std::invalid_argument, naming the operation, for an invalid record
/// or a drag in a slice beyond the items' \p dimensions, std::out_of_range for an item the data
/// set of \p items items does not have.
MESHSEGLOGIC_EXPORT int RecordedItemOf(const std::vector<OperationRecord>& operations,
                                       const std::array<size_t, 3>& dimensions, int items, int activeItem);

struct PropagationTarget
{
  int item = -1;
  vtkMRMLMeshSegVolumeNode* volume = nullptr;        ///< read only
  std::shared_ptr<const SurfaceMesh> mesh;    ///< a copy of the item's mesh
  const vtkMRMLEdgeMapNode* edges = nullptr;  ///< the item's edges, or nullptr; read only
};

struct PropagationOutcome
{
  std::shared_ptr<const SurfaceMesh> mesh;
  int applied = 0, skipped = 0;
  std::vector<std::string> skippedWhy;
  /// Edges the replay detected or recomputed for the item (nullptr: its edges did not change).
  vtkSmartPointer<vtkMRMLEdgeMapNode> edges;
};

/// Replay \p operations (recorded on item \p recordedItem) on one target. \p weight: scale by the
/// Gaussian; \p sigma in items. Throws OperationCancelled once \p cancel is set (checked before
/// every stage); an operation that cannot be applied on this item is skipped and reported.
MESHSEGLOGIC_EXPORT PropagationOutcome PropagateToItem(const PropagationTarget& target,
                                                       const std::vector<OperationRecord>& operations,
                                                       int recordedItem, bool weight, double sigma,
                                                       const EdgeDetectionSettings& edgeSettings,
                                                       const std::atomic<bool>& cancel);

/// The targets of \p items of \p sequence in \p scene: their volumes, a share of their meshes (no
/// copy; also the undo step's meshes before) and their edge maps.
MESHSEGLOGIC_EXPORT std::vector<PropagationTarget> PropagationTargets(vtkMeshSegScene* scene,
                                                                      const vtkMRMLVolumeSequenceNode& sequence,
                                                                      const std::vector<int>& items);

/// PropagateToItem on every target, in parallel on up to \p threads (MeshSegItemTasks.h; \p
/// progress on the calling thread). Throws the first failure once all tasks have ended.
MESHSEGLOGIC_EXPORT std::vector<PropagationOutcome> PropagateToItems(
  const std::vector<PropagationTarget>& targets, const std::vector<OperationRecord>& operations, int recordedItem,
  bool weight, double sigma, const EdgeDetectionSettings& edgeSettings, int threads,
  const std::function<void()>& progress);

/// "Propagate 3 operations from item 0 to 5 items (weighted, sigma 2)": the undo step's label.
MESHSEGLOGIC_EXPORT std::string PropagationLabel(size_t operations, int recordedItem, size_t items, bool weight,
                                                 double sigma);

/// The edges the tasks found put into \p scene, each in place of its item's edge map (part of the
/// propagation's commit).
MESHSEGLOGIC_EXPORT void AddEdgesFound(vtkMeshSegScene* scene, const std::vector<PropagationTarget>& targets,
                                       const std::vector<PropagationOutcome>& outcomes);

} // namespace meshseg
