#pragma once
// Deformation of the mesh around a centre on the 2D cut (sec. 4.7.1, 4.7.2, 4.15.1).
//
// PrepareDeformation is run at the mouse press: it takes the deformation centre (a cut point),
// finds the deformation area and keeps the positions and normals of its vertices as they are.
// ApplyDeformation is run at every mouse move: it writes the area's positions for a deformation
// vector d computed from the press state, so that moves never accumulate error, and a drag
// ending at d equals a one-shot deformation by d.
//
// - Simple (4.7.1, alg. 4.7): v' = v + w d, for vertices whose initial normal is within 90
//   degrees of the centre's normal; the others stay (the thin process of figure 4.7). Beyond the
//   thesis, the rule is continuous (a smoothstep from 60 to 90 degrees) and holds only for the
//   vertices behind the centre along d: a vertex ahead that stayed would be run over by the
//   dragged surface (measured: pleats, then self-intersections, on real MRI).
// - Normals (4.7.2, eq. 4.3, 4.4, alg. 4.8): v' = v + |d| w (n_v . n_c) R n_v, where R turns
//   by the angle from the centre's normal to d about the slice normal u (measured in the slice
//   plane). A vertex whose turned normal ray crosses the centre's path within the drag's length
//   (a concave configuration, figure 4.8, or a convex one pushed inwards) falls back to the
//   simple method, continuously. Every normals vertex also gets d - R n_c, so that the centre
//   lands on the drop point as alg. 4.8 moves it (its edge is a blend of two vertices) and the
//   field joins the simple direction continuously; the field is then smoothed over the area
//   (100 Jacobi sweeps): a vertex keeps its direction for the whole drag, and neighbours with
//   different directions would shear past each other.
// Vertex normals are the mean of the adjacent face normals; the centre's normal is the mean of
// the normals of the two vertices of its edge.
//
// Fold-free drags (beyond the thesis): the weight is w(|v - c|), eq. 4.5/4.7 at the Euclidean
// distance to the moving centre c, times a taper that falls from 1 at k/2 to 0 at the area's
// border (edge-path distance k from the centre at the press); d is applied as a path of equal
// sub-steps from the centre to the drop point, the centre advancing with every step. A step by
// s moves a vertex by s w f, f the unit field of the method (the direction times the vertex'
// factor); it is injective while s (L_w + L_f) < 1, L_w = 1 / InjectiveStepLength the
// attenuation's steepest slope and L_f the largest change of f per mm along the area's edges.
// Each step is kept to 0.75 of that bound (at most 128 steps): a composition of injective maps
// stays injective (von Funck, Theisel and Seidel, "Vector field based shape deformations",
// 2006), and a weight that follows the moving centre pushes the surface ahead of it along instead
// of letting the centre run over it. (The edge-path distance of the press, used before, held the
// weight of the vertices ahead at w(their distance at the press) and made pleats.) The geodesic
// area can still push a wall through a part of the surface that is near in space but far along
// it: the logic's self-intersection guard catches that.

#include "MeshSegAttenuation.h"
#include "MeshSegAutoSmoothing.h"
#include "MeshSegDeformationArea.h"
#include "MeshSegAlgorithmsExport.h"
#include "MeshSegSliceCut.h"

#include <string>
#include <vector>

namespace meshseg {

enum class DeformationMethod
{
  Simple,
  Normals
};

/// "simple" or "normals"; throws std::invalid_argument otherwise.
MESHSEGALGORITHMS_EXPORT DeformationMethod DeformationMethodFromName(const std::string& name);
MESHSEGALGORITHMS_EXPORT const char* DeformationMethodName(DeformationMethod method);

struct DeformationSettings
{
  double kernelSize = 20.0; ///< k, mm
  DeformationMethod method = DeformationMethod::Simple;
  Attenuation attenuation = Attenuation::Gauss;
  bool stickyEdges = true; ///< run Sticky Edges at the release (sec. 4.8); used by the logic
  bool autoSmooth = true;  ///< then smooth the area's sharp vertices (sec. 4.15.1); used by the logic
  bool keepResolution = false; ///< then refine the area's stretched triangles (MeshSegAreaRefinement.h; off: docs/deformation.md)
  AutoSmoothingSettings smoothing;
};

/// How an area vertex moves (decided at the press).
enum class VertexMotion : unsigned char
{
  Simple,  ///< alg. 4.7, or the concave fallback of alg. 4.8
  Normals, ///< eq. 4.3
};

/// What a drag needs from the mesh as it was at the press.
struct DeformationFrame
{
  DeformationSettings settings;
  Vec3 centre;       ///< the deformation centre (a cut point)
  int centreEdge = -1;
  int centreEnds[2] = { -1, -1 }; ///< the centre edge's vertices as indices into `vertices` (-1: not in the area)
  double centreT = 0.0;           ///< centre = (1 - t) end 0 + t end 1
  Vec3 centreNormal; ///< unit
  Vec3 sliceNormal;  ///< unit, the rotation axis u of eq. 4.3
  std::vector<int> vertices;          ///< the deformation area, nearest first
  std::vector<double> distances;      ///< edge-path distance of each from the centre, mm
  std::vector<Vec3> positions;        ///< positions at the press
  std::vector<Vec3> normals;          ///< vertex normals at the press
  std::vector<VertexMotion> motions;  ///< how each moves
  std::vector<double> alignments;     ///< n_v . n_c of each
  std::vector<double> tapers;         ///< the border taper of each, in [0, 1]
  std::vector<std::pair<int, int>> edges; ///< mesh edges between area vertices (indices into `vertices`)
  /// The same edges as rows: vertex i's area neighbours are neighbours[neighbourStart[i]] up to
  /// neighbours[neighbourStart[i + 1]] (exclusive), in the order of `edges`.
  std::vector<int> neighbourStart, neighbours;
};

/// The median length of the area's edges at the press (mm; 0 without edges).
MESHSEGALGORITHMS_EXPORT double MedianAreaEdgeLength(const DeformationFrame& frame);

/// Fill frame.edges and the neighbour rows with the mesh edges between the frame's vertices;
/// \p positions holds each frame vertex' position in frame.vertices.
MESHSEGALGORITHMS_EXPORT void CollectAreaEdges(const SurfaceMesh& mesh, const VertexIndex& positions,
                                               DeformationFrame& frame);

/// The number of sub-steps a drag by d takes: \p length = |d|, \p fieldSlope = L_f (1/mm).
MESHSEGALGORITHMS_EXPORT int DeformationSubSteps(const DeformationSettings& settings, double length, double fieldSlope);

/// \pre the mesh's vertex normals are up to date. Throws std::invalid_argument for k <= 0 or a
/// centre that is not on a mesh edge.
MESHSEGALGORITHMS_EXPORT DeformationFrame PrepareDeformation(const SurfaceMesh& mesh, const CutPoint& centre,
                                                             const Vec3& sliceNormal, const DeformationSettings& settings,
                                                             DeformationAreaFinder& finder);

/// Write the positions of the area's vertices for deformation vector d (mm): the centre moves
/// exactly by d. Returns how many vertices are away from their press position. Normals are not
/// updated.
MESHSEGALGORITHMS_EXPORT int ApplyDeformation(const DeformationFrame& frame, const Vec3& deformationVector, SurfaceMesh& mesh);

/// The simple deformation (alg. 4.7) centred on a vertex, used by Sticky Edges (sec. 4.8) and the
/// interpolation (sec. 4.9): the vertex moves by d exactly; the vertices within edge-path distance
/// k follow with the Gaussian weight; those whose normal is more than 90 degrees from the
/// vertex' stay. \p beforeMove(vertex) is called before each vertex moves (to remember where it
/// was). \p around is scratch. \pre vertex normals up to date; they are not updated.
template <typename BeforeMove>
void DeformSimpleAroundVertex(SurfaceMesh& mesh, int vertex, const Vec3& d, double kernelSize,
                              DeformationAreaFinder& finder, std::vector<AreaVertex>& around, BeforeMove&& beforeMove)
{
  const SurfaceMesh::VertexHandle vh(vertex);
  const Vec3 normal = mesh.normal(vh);
  const Vec3 target = mesh.point(vh) + d;
  finder.FindAroundVertex(mesh, vertex, kernelSize, around);
  for (const AreaVertex& a : around)
  {
    const SurfaceMesh::VertexHandle wh(a.vertex);
    if ((mesh.normal(wh) | normal) <= 0.0)
      continue;
    beforeMove(a.vertex);
    mesh.set_point(wh, mesh.point(wh) + d * AttenuationWeight(Attenuation::Gauss, a.distance, kernelSize));
  }
  mesh.set_point(vh, target); // weight 1 at distance 0: exactly by d
}

} // namespace meshseg
