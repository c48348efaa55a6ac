#pragma once
// The edge voxels of one volume (sec. 4.4, 4.5): each with its quantised gradient direction and
// its edge class, sorted by voxel for a binary-search look-up. 16 bytes per edge voxel (voxel
// index 8, direction 4, class 4). The scene's edge map node holds them; Sticky Edges reads them.

#include "MeshSegCoreExport.h"

#include <array>
#include <cstdint>
#include <vector>

namespace meshseg {

struct EdgeVoxel
{
  uint64_t voxel;        ///< linear index i + nx (j + ny k) in the volume
  int16_t direction[2];  ///< unit gradient direction, octahedral encoding
  uint32_t edgeClass;
};
static_assert(sizeof(EdgeVoxel) == 16, "16 bytes per edge voxel");

/// The edge at a voxel of \p sorted (sorted by voxel), or nullptr.
MESHSEGCORE_EXPORT const EdgeVoxel* FindEdgeVoxel(const std::vector<EdgeVoxel>& sorted, uint64_t voxel);
/// Octahedral mapping of a unit direction onto two 16-bit numbers (Meyer et al. 2010), and back.
MESHSEGCORE_EXPORT std::array<int16_t, 2> EncodeEdgeDirection(const std::array<double, 3>& unit);
MESHSEGCORE_EXPORT std::array<double, 3> DecodeEdgeDirection(const int16_t encoded[2]);

} // namespace meshseg
