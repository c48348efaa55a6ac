#pragma once
// The edges around a mesh (sec. 4.3 to 4.5), as an edge map holds them: detected in the box
// around the mesh (MeshSegEdgeBox.h), classified (MeshSegEdgeClassification.h), their gradient
// directions encoded (MeshSegEdgeVoxels.h), with the mesh's extent and centre for the recompute
// criteria of sec. 4.15.1 and a description of how they were found.

#include "MeshSegAlgorithmsExport.h"
#include "MeshSegEdgeDetection.h"
#include "MeshSegEdgeVoxels.h"
#include "MeshSegImageForward.h"
#include "MeshSegSurfaceMesh.h"

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace meshseg {

struct MeshEdges
{
  std::vector<EdgeVoxel> voxels; ///< by voxel, increasing
  std::array<int64_t, 6> box{};
  std::string method; ///< what "auto" chose
  std::array<double, 3> meshExtent{}, meshCentre{};
  std::string description; ///< e.g. "log kernel=7 sigma=2.3 zc=0.05"
};

/// \p stage hears "edge detection" before every slab and "edge classification"; an exception
/// from it ends the detection. Throws std::invalid_argument for a mesh outside the image.
MESHSEGALGORITHMS_EXPORT MeshEdges DetectMeshEdges(const FloatImage3& image, const SurfaceMesh& mesh,
                                                   const EdgeDetectionSettings& settings,
                                                   const std::function<void(const char*)>& stage);

} // namespace meshseg
