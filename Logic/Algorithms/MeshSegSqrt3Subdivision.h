#pragma once
// Sqrt(3) subdivision after Kobbelt (sec. 4.10).
//
// One step over a set of edges E (alg. 4.12; the uniform step is E = all edges, sec. 4.10.1):
// 1. every triangle next to an edge of E gets a vertex at its centre (eq. 4.14) and is split
//    1-to-3;
// 2. every edge of E is flipped so that it joins the two new centres, except border edges and,
//    when feature edges are kept, feature edges (normals more than the feature angle apart);
// 3. such a kept edge has a counter of the steps it was passed over. Figure 4.14 shows the first
//    step leaving it whole and the second inserting two vertices at its thirds (eq. 4.17, 4.18),
//    joined to the neighbouring centres; Kobbelt's boundary rule is the same. We follow that:
//    the edge is split when its counter is odd (the text of sec. 4.10.2 has the parity the other
//    way round, which would split it at the first step, unlike its figure). The counter then goes
//    up by one. Counters live in the mesh (an edge property) so that later calls continue them;
//    the new thirds inherit their edge's counter;
// 4. the old vertices inside the refined region (all their triangles split) move by eq. 4.15,
//    4.16,  v' = (1 - a) v + (a / n) sum of its n neighbours,  a = (4 - 2 cos(2 pi / n)) / 9,
//    from the positions before the step, except border vertices and the vertices of kept
//    feature edges, which stay. The thesis does not say which old vertices of a partial step
//    move; moving also those on the region's rim creased a cube's rounded edges up to 118
//    degrees under the whole-mesh criterion, keeping them still leaves at most 90.
// Old vertices keep their indices (new ones are appended): the vertex correspondence between
// the meshes of a 4D data set survives (sec. 4.10). What changes is the triangles next to E and
// the one-rings of the vertices that move. Normals are not updated.
//
// The whole-mesh criterion (sec. 4.15.3): E = the edges whose two triangles' normals are more
// than 40 degrees apart, and the border edges due to be split; one step; again, for at most five
// steps or until E is empty. Feature edges are not kept there (the aim is a mesh without sharp
// edges).

#include "MeshSegAlgorithmsExport.h"
#include "MeshSegSurfaceMesh.h"

#include <vector>

namespace meshseg {

struct SubdivisionResult
{
  int steps = 0;
  size_t splitFaces = 0;   ///< 1-to-3 splits
  size_t flippedEdges = 0;
  size_t splitEdges = 0;   ///< kept edges split at their thirds
};

constexpr double DefaultFeatureAngleDegrees = 60.0;
constexpr double WholeMeshDihedralAngleDegrees = 40.0; // sec. 4.15.3
constexpr int WholeMeshMaxSteps = 5;                   // sec. 4.15.3

/// One uniform step (sec. 4.10.1): every face split, every inner edge flipped.
MESHSEGALGORITHMS_EXPORT SubdivisionResult SubdivideSqrt3Uniform(SurfaceMesh& mesh);

/// One adaptive step over edges \p edges (sec. 4.10.2, alg. 4.12). Feature edges are kept when
/// featureAngleDegrees is in (0, 180). Throws std::out_of_range for an edge index out of range,
/// std::invalid_argument for an empty set.
MESHSEGALGORITHMS_EXPORT SubdivisionResult SubdivideSqrt3Adaptive(SurfaceMesh& mesh, const std::vector<int>& edges,
                                                                  double featureAngleDegrees = DefaultFeatureAngleDegrees);

/// The edges of the given faces (user-marked triangles, sec. 5.4.5), each once, sorted. Throws
/// std::out_of_range for a face index out of range, std::invalid_argument for an empty list.
MESHSEGALGORITHMS_EXPORT std::vector<int> EdgesOfFaces(const SurfaceMesh& mesh, const std::vector<int>& faces);

/// The whole-mesh criterion of sec. 4.15.3 (see above); steps = how many ran (0: nothing to do).
MESHSEGALGORITHMS_EXPORT SubdivisionResult SubdivideSqrt3WholeMesh(SurfaceMesh& mesh,
                                                                   double dihedralAngleDegrees = WholeMeshDihedralAngleDegrees,
                                                                   int maxSteps = WholeMeshMaxSteps);

/// The counter of step 3 for an edge (0 when the mesh has none yet).
MESHSEGALGORITHMS_EXPORT int Sqrt3EdgeCounter(const SurfaceMesh& mesh, SurfaceMesh::EdgeHandle edge);

} // namespace meshseg
