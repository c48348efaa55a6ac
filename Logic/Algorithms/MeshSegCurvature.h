#pragma once
// The curvature normal of Desbrun et al. (sec. 4.13, eq. 4.32), which decides where the mesh is
// smoothed after a deformation (sec. 4.15.1):
//
//   kn_i = -1 / (4 sum_t a(t)) * sum_x (cot alpha_x + cot beta_x) (v_x - v_i)
//
// over the triangles t around v_i and its one-ring neighbours v_x; alpha_x, beta_x are the angles
// opposite the edge (v_i, v_x). It is zero on a flat one-ring, whatever the vertex' place in it.
//
// Unit: 1/mm. Eq. 4.32 divides by the whole one-ring area (not the vertex' third of it), so on a
// sphere of radius R, |kn| = 1/(3R): the thesis' threshold 0.3 /mm picks out regions curved more
// tightly than a sphere of about 1.1 mm radius, i.e. spikes and creases, not the shape.
//
// Robust on bad triangles: each cotangent is clamped to +-cot(3 degrees) (an obtuse angle near 180
// degrees, or a needle, would otherwise dominate), and the area is floored at 1e-6 of the squared
// mean edge length, so a collapsed one-ring gives a large finite value, never NaN.
// Border vertices (open meshes) get 0: their one-ring is not closed.

#include "MeshSegAlgorithmsExport.h"
#include "MeshSegSurfaceMesh.h"

#include <vector>

namespace meshseg {

/// cot of the angle at \p apex in triangle (apex, a, b), clamped to [-cot 3deg, cot 3deg].
MESHSEGALGORITHMS_EXPORT double ClampedCotangent(const OpenMesh::Vec3d& apex, const OpenMesh::Vec3d& a,
                                                 const OpenMesh::Vec3d& b);

/// Eq. 4.32 at one vertex (1/mm).
MESHSEGALGORITHMS_EXPORT OpenMesh::Vec3d CurvatureNormal(const SurfaceMesh& mesh, SurfaceMesh::VertexHandle vertex);

/// |eq. 4.32| at each of \p vertices, into \p magnitudes (resized). Indices must be valid.
MESHSEGALGORITHMS_EXPORT void CurvatureNormalMagnitudes(const SurfaceMesh& mesh, const std::vector<int>& vertices,
                                                        std::vector<double>& magnitudes);

} // namespace meshseg
