#pragma once
// Sticky Edges (sec. 4.8, eq. 4.9, 4.10, alg. 4.9), run after a deformation's release.
//
// 1. The centre's edge class: the class of the edge voxel at the dropped centre c' (the nearest
//    edge voxel among the voxel of c' and its 26 neighbours: edges are one voxel thick and the
//    boundary lies within a voxel of them); otherwise of
//    the first edge voxel e on the way from c' back to the old centre c, provided
//        delta = (l(Mx) d_x / d_sum + l(My) d_y / d_sum + l(Mz) d_z / d_sum) / u  >  |e - c'|
//    (d_a = |c'_a - e_a|, d_sum their sum, l(M) the mesh's extent, u = 5). Otherwise nothing snaps.
// 2. For every vertex of the deformation area, nearest first: along its deformation vector (from
//    its press position to where it is now), forwards or backwards and within the vector's length,
//    the nearest edge voxel of that class (the voxels along the ray, sampled at a quarter of the
//    smallest spacing). The vertex moves there by the simple deformation centred on it, with
//    kernel 2 x that distance (its neighbours follow with the Gaussian weights; vertices facing
//    away, more than 90 degrees, stay). Later vertices see where earlier snaps moved them.

#include "MeshSegDeformation.h"
#include "MeshSegLogicExport.h"

#include <optional>
#include <vector>

class vtkMRMLEdgeMapNode;
class vtkMRMLVolumeNode;

namespace meshseg {

struct StickyEdgesResult
{
  int centreClass = -1;                          ///< -1: no edge found, nothing snapped
  std::optional<Vec3> gradientDirection;         ///< of the centre's edge voxel (recorded, sec. 4.15.2)
  std::vector<std::pair<int, uint64_t>> snapped; ///< (vertex, edge voxel it was moved onto)
  std::vector<int> moved;                        ///< every vertex the snaps moved
  std::vector<Vec3> before;                      ///< their positions before the snaps
};

/// \pre the mesh's vertex normals are up to date; the frame is the drag's, the mesh is as
/// dropped. Vertex normals are not updated.
MESHSEGLOGIC_EXPORT StickyEdgesResult ApplyStickyEdges(SurfaceMesh& mesh, const DeformationFrame& frame,
                                                       const Vec3& droppedCentre, const vtkMRMLEdgeMapNode& edges,
                                                       const vtkMRMLVolumeNode& volume, DeformationAreaFinder& finder,
                                                       double u = 5.0);

} // namespace meshseg
