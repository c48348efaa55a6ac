#pragma once
// Sticky Edges (sec. 4.8, eq. 4.9, 4.10, alg. 4.9), run after a deformation's release.
//
// 1. The centre's edge class: the class of the edge voxel at the dropped centre c' (the nearest
//    edge voxel among the voxel of c' and its 26 neighbours: edges are one voxel thick and the
//    boundary lies within a voxel of them); otherwise of
//    the first edge voxel e on the way from c' back to the old centre c, provided
//        delta = (l(Mx) d_x / d_sum + l(My) d_y / d_sum + l(Mz) d_z / d_sum) / u  >  |e - c'|
//    (d_a = |c'_a - e_a|, d_sum their sum, l(M) the mesh's extent, u = 5). Otherwise nothing snaps.
// 2. For every vertex of the deformation area: along its deformation vector (from its press
//    position to where it is now), forwards or backwards and within the centre's drag length (at
//    most k / 2; the thesis: the vertex' own vector's length, which leaves the outer vertices
//    short of the edge), the nearest edge voxel of that class (the voxels along the ray, sampled at a
//    quarter of the smallest spacing) whose gradient agrees with the surface there: the gradient, signed
//    as at the centre's edge, within 45 degrees of the vertex' normal. (Beyond the thesis: on
//    real images the class alone lets vertices snap to the edges of neighbouring structures and
//    to noise, which made results worse; measured in docs/edges.md.) The snap target is the point
//    of the ray nearest the voxel's centre, so that the vertex moves along its own motion.
// 3. Beyond the thesis, the snaps are combined into one smooth displacement D of the area instead
//    of one small simple deformation per vertex (whose overlaps fold the surface): D minimises
//        sum over snapped i of c_i |D_i - s_i|^2  +  lambda sum over area edges |D_u - D_v|^2
//    with D = 0 on the area's border (s_i the snap, c_i = |g . n_i| its confidence, lambda = 0.1),
//    by 150 Jacobi sweeps. An isolated snap is damped by its neighbours; a run of agreeing snaps
//    moves the outline onto the edge.
// 4. D is halved (up to 8 times, then dropped) until no triangle around the area turns over
//    (each keeps a quarter of its normal in the old direction).

#include "MeshSegDeformation.h"
#include "MeshSegEdgeVoxels.h"
#include "MeshSegImageForward.h"
#include "MeshSegAlgorithmsExport.h"

#include <optional>
#include <vector>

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
/// dropped; \p edges are sorted by voxel, found on \p image (whose geometry maps them to
/// millimetres). Vertex normals are not updated.
MESHSEGALGORITHMS_EXPORT StickyEdgesResult ApplyStickyEdges(SurfaceMesh& mesh, const DeformationFrame& frame,
                                                            const Vec3& droppedCentre, const std::vector<EdgeVoxel>& edges,
                                                            const FloatImage3& image, double u = 5.0);

} // namespace meshseg
