#pragma once
// Interpolation between slices (sec. 4.9, eq. 4.11 to 4.13, alg. 4.10): lifts the bottom of a
// "valley" left between two far-apart slices. One vertex v_i is moved towards the weighted mean of
// n >= 2 sampling vertices,
//
//   d_i = (sum_j w_j v_j) - v_i,  w_j = (S - |v_j - v_i|^2) / (S (n - 1)),  S = sum_s |v_s - v_i|^2
//
// (the weights sum to 1; nearer samples weigh more; equal distances give the plain mean), by the
// simple deformation centred on v_i with kernel k = max_j |v_i - v_j| (eq. 4.13): its neighbours
// follow with the Gaussian weights.
//
// Throws std::out_of_range for an index out of range and std::invalid_argument for fewer than two
// distinct sampling vertices, or the vertex itself among them, or all of them at its position.

#include "MeshSegDeformationArea.h"
#include "MeshSegAlgorithmsExport.h"
#include "MeshSegSurfaceMesh.h"

#include <vector>

namespace meshseg {

struct InterpolationResult
{
  OpenMesh::Vec3d deformationVector; ///< d_i
  double kernelSize = 0.0;           ///< k, mm
  std::vector<int> moved;            ///< the vertices the deformation moved
  std::vector<OpenMesh::Vec3d> before;
};

/// \pre vertex normals up to date; they are not updated.
MESHSEGALGORITHMS_EXPORT InterpolationResult InterpolateVertex(SurfaceMesh& mesh, int vertex,
                                                               const std::vector<int>& samplingVertices,
                                                               DeformationAreaFinder& finder);

} // namespace meshseg
