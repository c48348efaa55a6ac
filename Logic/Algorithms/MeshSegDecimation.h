#pragma once
// Decimation after Hussain et al. (sec. 4.11, eq. 4.19 to 4.21, alg. 4.13), in the batched form
// the thesis uses (more than 30 times faster than one collapse per round).
//
// A round:
// 1. the visual importance of every vertex, w = 1 - |sum_t a(t) n_t / sum_t a(t)| over its
//    triangles (eq. 4.19, 4.20): 0 on a flat one-ring, growing with its curvature;
// 2. for every vertex below the threshold (0.0006, table 6.3: one-rings whose normals spread by
//    about 2 degrees or less), the cost of replacing it by each neighbour,
//      Cost(v_i, v_j) = sum_{t around v_i, not on edge ij} 0.5 (a(t) + a(t')) (1 - n_t . n_t')
//    (eq. 4.21, with Hussain's approximation of the angle), and its cheapest one;
// 3. the vertices in order of cost x importance (then cost): each is replaced by its neighbour
//    (a half-edge collapse) unless its one-ring, or its neighbour's, touches the one-ring of a
//    vertex already replaced in this round; beyond the thesis, the neighbour then moves to the
//    point nearest the planes of the input's triangles the two replaced (Garland and Heckbert's
//    quadrics), where that turns no triangle over: the thesis' neighbour position cuts the
//    chord of curved parts (on a 50 mm sphere the Hausdorff distance to the input went from 2.9
//    to 1.3 times vtkQuadricDecimation's at the same face count; docs/performance.md);
// 4. again, until a round replaces nothing.
// A replacement is never made when it breaks the link condition (a non-manifold edge, a closed
// hole), turns a triangle over (n_t . n_t' <= 0) or collapses one
// (zero area); border vertices stay, so holes keep their outline.
//
// In:  a triangle mesh. Out: the same surface with fewer vertices; garbage is collected, so
// vertex and face indices change. Normals are not updated.

#include "MeshSegAlgorithmsExport.h"
#include "MeshSegSurfaceMesh.h"

#include <cstddef>

namespace meshseg {

constexpr double DefaultDecimationThreshold = 0.0006; // table 6.3

struct DecimationResult
{
  int rounds = 0;         ///< rounds that replaced something
  size_t collapses = 0;
  size_t verticesBefore = 0, verticesAfter = 0;
  size_t facesBefore = 0, facesAfter = 0;
};

/// Throws std::invalid_argument for a threshold outside (0, 1].
MESHSEGALGORITHMS_EXPORT DecimationResult DecimateMesh(SurfaceMesh& mesh,
                                                       double visualImportanceThreshold = DefaultDecimationThreshold);

} // namespace meshseg
