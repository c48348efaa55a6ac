#pragma once
// Deformation of the mesh around a centre on the 2D cut (sec. 4.7.1, 4.7.2, 4.15.1).
//
// PrepareDeformation is run at the mouse press: it takes the deformation centre (a cut point),
// finds the deformation area and keeps the positions and normals of its vertices as they are.
// ApplyDeformation is run at every mouse move: it writes the area's positions for a deformation
// vector d computed from the press state, so that moves never accumulate error, and a drag
// ending at d equals a one-shot deformation by d.
//
// - Simple (4.7.1, alg. 4.7): v' = v + w(dist) d, for vertices whose initial normal is within 90
//   degrees of the centre's normal; the others stay (the thin process of figure 4.7).
// - Normals (4.7.2, eq. 4.3, 4.4, alg. 4.8): v' = v + |d| w(dist) (n_v . n_c) R n_v, where R turns
//   by the angle from the centre's normal to d about the slice normal u (measured in the slice
//   plane). A vertex whose normal ray crosses the centre's in front of the surface (a concave
//   configuration, figure 4.8) falls back to the simple method; the 90 degree suppression holds.
// Vertex normals are the mean of the adjacent face normals; the centre's normal is the mean of
// the normals of the two vertices of its edge.

#include "MeshSegAttenuation.h"
#include "MeshSegAutoSmoothing.h"
#include "MeshSegDeformationArea.h"
#include "MeshSegLogicExport.h"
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
MESHSEGLOGIC_EXPORT DeformationMethod DeformationMethodFromName(const std::string& name);
MESHSEGLOGIC_EXPORT const char* DeformationMethodName(DeformationMethod method);

struct DeformationSettings
{
  double kernelSize = 20.0; ///< k, mm
  DeformationMethod method = DeformationMethod::Simple;
  Attenuation attenuation = Attenuation::Gauss;
  bool stickyEdges = false; ///< run Sticky Edges at the release (sec. 4.8); used by the logic
  bool autoSmooth = false;  ///< then smooth the area's sharp vertices (sec. 4.15.1); used by the logic
  AutoSmoothingSettings smoothing;
};

/// What a drag needs from the mesh as it was at the press.
struct DeformationFrame
{
  DeformationSettings settings;
  Vec3 centre;       ///< the deformation centre (a cut point)
  int centreEdge = -1;
  Vec3 centreNormal; ///< unit
  Vec3 sliceNormal;  ///< unit, the rotation axis u of eq. 4.3
  std::vector<int> vertices;    ///< the deformation area
  std::vector<double> weights;  ///< attenuation weight of each area vertex
  std::vector<Vec3> positions;  ///< positions at the press
  std::vector<Vec3> normals;    ///< vertex normals at the press
};

/// \pre the mesh's vertex normals are up to date. Throws std::invalid_argument for k <= 0 or a
/// centre that is not on a mesh edge.
MESHSEGLOGIC_EXPORT DeformationFrame PrepareDeformation(const SurfaceMesh& mesh, const CutPoint& centre,
                                                        const Vec3& sliceNormal, const DeformationSettings& settings,
                                                        DeformationAreaFinder& finder);

/// Write the positions of the area's vertices for deformation vector d (mm). Returns how many
/// vertices are away from their press position. Normals are not updated.
MESHSEGLOGIC_EXPORT int ApplyDeformation(const DeformationFrame& frame, const Vec3& deformationVector, SurfaceMesh& mesh);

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
