#pragma once
// Edge classification (sec. 4.5): classes are the connected components of the graph that joins
// two edge voxels when one lies in the other's 5 x 5 x 5 neighbourhood (centre excluded) and
// their gradient directions differ by at most 45 degrees. Union-find over the edge voxels, so
// the result does not depend on the order of traversal; classes are numbered in the order of
// their first voxel.

#include "MeshSegEdgeDetection.h"
#include "MeshSegAlgorithmsExport.h"

#include <array>
#include <cstdint>
#include <vector>

namespace meshseg {

/// One class per edge voxel of \p edges (voxels of a volume of the given dimensions).
MESHSEGALGORITHMS_EXPORT std::vector<uint32_t> ClassifyEdges(const DetectedEdges& edges, const std::array<size_t, 3>& dimensions,
                                                              double maximumAngleDegrees = 45.0);

} // namespace meshseg
