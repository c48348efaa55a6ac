#pragma once
// The edge-detection bounding box (sec. 4.3) and when to recompute it (sec. 4.15.1, table 6.3).
// The box is 1.5 x the mesh's extent per axis, centred on the mesh's bounding-box centre,
// converted to voxel indices of the volume and clipped to it.

#include "MeshSegAlgorithmsExport.h"
#include "MeshSegImageForward.h"
#include "MeshSegSurfaceMesh.h"

#include <array>
#include <cstdint>

namespace meshseg {

/// (i0, i1, j0, j1, k0, k1), inclusive. Throws std::invalid_argument when the mesh lies outside
/// the volume.
MESHSEGALGORITHMS_EXPORT std::array<int64_t, 6> EdgeDetectionBox(const SurfaceMesh& mesh, const FloatImage3& image,
                                                                 double factor = 1.5);

/// Sec. 4.15.1: recompute when the mesh's extent along an axis grew by more than \p ratio
/// (1.2) or its centre moved along an axis by more than \p centreChange (0.1) of the old extent.
MESHSEGALGORITHMS_EXPORT bool EdgesNeedRecompute(const std::array<double, 3>& oldExtent, const std::array<double, 3>& oldCentre,
                                                 const SurfaceMesh& mesh, double ratio = 1.2, double centreChange = 0.1);

} // namespace meshseg
