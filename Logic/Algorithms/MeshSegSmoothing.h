#pragma once
// Mesh smoothing (sec. 4.12). Three denoising operators, each pulling a vertex towards the centre
// of its one-ring; all new positions of an iteration are computed first and committed together
// (Jacobi style, independent of the vertex order).
//
// With the umbrella operator L(v_i) = (1/n) sum_{x in one-ring} (v_x - v_i)  (eq. 4.23, 4.24):
// - Umbrella (Desbrun et al., eq. 4.25):             v' = v + L(v)
// - Recursive umbrella (Kobbelt et al., eq. 4.26-4.28, the default):
//                                                    v' = v - L(L(v)) / d,
//   L(L(v_i)) = (1/n) sum_j (L(v_j) - L(v_i)),  d = 1 + (1/val(v_i)) sum_j 1/val(v_j)
// - Barycentre (Kainmueller et al., eq. 4.29, 4.30): v' = v - w (v - centroid) = v + w L(v), w = 0.15
//
// In:  the mesh, the vertices to move (all when empty), iterations >= 1.
// Out: the moved vertices' new positions (normals are not updated). Border vertices of an open
//      mesh stay where they are. Vertices outside the set stay too, but the recursive operator
//      reads their umbrella vectors.
// Throws std::out_of_range for a vertex index or an iteration count out of range.

#include "MeshSegAlgorithmsExport.h"
#include "MeshSegSurfaceMesh.h"

#include <cstdint>
#include <string>
#include <vector>

namespace meshseg {

enum class SmoothingMethod
{
  Umbrella,
  RecursiveUmbrella,
  Barycentre
};

/// "umbrella", "recursive_umbrella" or "barycentre"; throws std::invalid_argument otherwise.
MESHSEGALGORITHMS_EXPORT SmoothingMethod SmoothingMethodFromName(const std::string& name);
MESHSEGALGORITHMS_EXPORT const char* SmoothingMethodName(SmoothingMethod method);

constexpr double BarycentreSmoothingWeight = 0.15; // eq. 4.30, after Kainmueller et al.
constexpr int MaxSmoothingIterations = 100000;

/// Keeps its scratch arrays between calls (automatic smoothing runs it after every release).
class MESHSEGALGORITHMS_EXPORT MeshSmoother
{
public:
  /// Smooth; returns the vertices that were free to move (the set minus border vertices) and,
  /// when \p before is given, their positions before, in the same order.
  std::vector<int> Smooth(SurfaceMesh& mesh, SmoothingMethod method, int iterations,
                          const std::vector<int>& vertices = {}, std::vector<OpenMesh::Vec3d>* before = nullptr);

private:
  void Gather(const SurfaceMesh& mesh, const std::vector<int>& vertices, bool withNeighbours);
  std::vector<int> Local;              // vertices whose umbrella is needed; the free ones first
  size_t FreeCount = 0;
  std::vector<int> NeighbourStart;     // CSR of the one-rings, in local indices where known
  std::vector<int> Neighbours;         // global vertex indices
  std::vector<int> NeighbourLocal;     // local index of each neighbour, -1 when not gathered
  std::vector<uint32_t> Stamp;
  std::vector<int> LocalIndex;
  uint32_t Current = 0;
  std::vector<OpenMesh::Vec3d> Umbrella, NewPosition;
  std::vector<double> Diagonal;       // 1/d of eq. 4.28
  std::vector<double> InverseValence;
};

/// One-shot convenience over MeshSmoother.
MESHSEGALGORITHMS_EXPORT std::vector<int> SmoothMesh(SurfaceMesh& mesh, SmoothingMethod method, int iterations,
                                                     const std::vector<int>& vertices = {});

} // namespace meshseg
