#pragma once
// The edges of a volume in the scene (sec. 4.3 to 4.5, 5.3): its edge map node, and an edge
// detection around a mesh written into it (created when the volume has none). Edges are derived
// data: no undo step.

#include "MeshSegMeshEdges.h"
#include "MeshSegLogicExport.h"
#include "MeshSegSurfaceMesh.h"

#include <array>
#include <cstdint>
#include <functional>
#include <string>

class vtkMeshSegScene;
class vtkMRMLEdgeMapNode;
class vtkMRMLMeshSegVolumeNode;

namespace meshseg {

/// The edge map of the volume with this ID, or nullptr.
MESHSEGLOGIC_EXPORT vtkMRMLEdgeMapNode* EdgeMapOf(vtkMeshSegScene* scene, const std::string& volumeID);

struct EdgeMapDetection
{
  vtkMRMLEdgeMapNode* map = nullptr;
  std::array<int64_t, 6> box{};
  std::string method; ///< what "auto" chose
};
/// Detects and classifies the edges of \p volume in the box around \p mesh (EdgeDetectionBox) into
/// the volume's edge map, which remembers the mesh's extent and centre for the recompute criteria
/// (sec. 4.15.1). \p stage hears "edge detection" before every slab and "edge classification"; an
/// exception from it, or from the detection, leaves the scene unchanged.
MESHSEGLOGIC_EXPORT EdgeMapDetection DetectEdgesIntoMap(vtkMeshSegScene* scene, vtkMRMLMeshSegVolumeNode* volume,
                                                        const SurfaceMesh& mesh, const EdgeDetectionSettings& settings,
                                                        const std::function<void(const char*)>& stage);

/// Writes detected edges into an edge map node, with the geometry of the volume they belong to.
MESHSEGLOGIC_EXPORT void SetEdgeMap(vtkMRMLEdgeMapNode* map, MeshEdges edges, const vtkMRMLMeshSegVolumeNode* volume);

} // namespace meshseg
