#pragma once
// Track Mesh's task for one target item (MeshSegMotionTracking.h; beyond the thesis): the source
// mesh carried along the image motion from the source item to the target, guarded: where the
// carried mesh would intersect itself more than the source, the motion is scaled back (bisection).

#include "MeshSegImageForward.h"
#include "MeshSegLogicExport.h"
#include "MeshSegMotionTracking.h"
#include "MeshSegSurfaceMesh.h"

#include <atomic>
#include <memory>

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

} // namespace meshseg
