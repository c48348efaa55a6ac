#pragma once
// Track Mesh's task for one target item (MeshSegMotionTracking.h; beyond the thesis): the source
// mesh carried along the image motion from the source item to the target, guarded: where the
// carried mesh would intersect itself more than the source, the motion is scaled back (bisection).

#include "MeshSegImageForward.h"
#include "MeshSegLogicExport.h"
#include "MeshSegMotionTracking.h"
#include "MeshSegSurfaceMesh.h"

#include <atomic>
#include <functional>
#include <memory>
#include <vector>

class vtkMRMLVolumeSequenceNode;

namespace meshseg {

struct TrackedMesh
{
  std::shared_ptr<const SurfaceMesh> mesh; ///< with its normals
  double largestMove = 0.0;                ///< mm: the longest vertex displacement
  double scaledTo = 1.0;                   ///< the share of the motion the guard kept
};

/// Throws std::runtime_error when the motion is not finite (\p item names the target in the
/// message), OperationCancelled once \p cancel is set, and what TrackVertices throws.
MESHSEGLOGIC_EXPORT TrackedMesh TrackMeshToItem(const SurfaceMesh& source, const FloatImage3& fixed,
                                                const FloatImage3& moving, const MotionTrackingSettings& settings,
                                                int item, const std::atomic<bool>& cancel);

/// TrackMeshToItem from item \p sourceItem of \p sequence to each of \p items, in parallel on up to
/// \p threads (MeshSegItemTasks.h; \p progress on the calling thread). The tasks read \p source and
/// the volumes only. Throws the first failure once all tasks have ended.
MESHSEGLOGIC_EXPORT std::vector<TrackedMesh> TrackMeshToItems(const SurfaceMesh& source,
                                                              const vtkMRMLVolumeSequenceNode& sequence,
                                                              int sourceItem, const std::vector<int>& items,
                                                              const MotionTrackingSettings& settings, int threads,
                                                              const std::function<void()>& progress);

} // namespace meshseg
