#pragma once
// The deformation area (sec. 4.7, 4.15.1): the vertices whose shortest edge-path distance from
// the deformation centre is below the kernel size k (Dijkstra over the mesh edges, stopped at k).
//
// The centre lies on a mesh edge (it is a point of the 2D cut); the two ends of that edge start at
// their distance from the centre point, so that the area is measured from the centre itself and
// no vertex beyond k of it is included. The finder keeps its scratch arrays between calls, so
// that a call costs time in proportion to the area, not to the mesh.

#include "MeshSegAlgorithmsExport.h"
#include "MeshSegSurfaceMesh.h"

#include <cstdint>
#include <vector>

namespace meshseg {

using Vec3 = OpenMesh::Vec3d;

struct AreaVertex
{
  int vertex;
  double distance; ///< shortest edge-path distance from the centre point, mm
};

/// The position of each vertex in a list of vertices (-1: not in it); marks sized to the mesh are
/// kept between lists, so that a list costs time in proportion to its length.
class MESHSEGALGORITHMS_EXPORT VertexIndex
{
public:
  /// Forget the last list; \p vertexCount is the mesh's.
  void Reset(size_t vertexCount);
  void Set(int vertex, int position)
  {
    this->Stamp[static_cast<size_t>(vertex)] = this->Current;
    this->Position[static_cast<size_t>(vertex)] = position;
  }
  int Find(int vertex) const
  {
    return this->Stamp[static_cast<size_t>(vertex)] == this->Current ? this->Position[static_cast<size_t>(vertex)] : -1;
  }
  /// Reset, then each vertex of the list at its position.
  void Assign(size_t vertexCount, const std::vector<int>& vertices);

private:
  std::vector<int> Position;
  std::vector<uint32_t> Stamp;
  uint32_t Current = 0;
};

class MESHSEGALGORITHMS_EXPORT DeformationAreaFinder
{
public:
  /// Vertices within distance < k of the point \p centre on edge \p centreEdge, nearest first;
  /// the path runs through either end of the edge. Throws std::invalid_argument for k <= 0 or an
  /// edge index out of range.
  std::vector<AreaVertex> Find(const SurfaceMesh& mesh, int centreEdge, const Vec3& centre, double kernelSize);
  /// The same around a vertex (distance 0 at the vertex), into \p area (reused between calls).
  void FindAroundVertex(const SurfaceMesh& mesh, int vertex, double kernelSize, std::vector<AreaVertex>& area);
  /// The same from several seeds, each at its start distance (a curve's vertices: the outline
  /// deformation, MeshSegOutlineDeformation.h): the distance to the nearest seed.
  void FindAroundVertices(const SurfaceMesh& mesh, const std::vector<AreaVertex>& seeds, double kernelSize,
                          std::vector<AreaVertex>& area);

  /// Where each vertex is in the area the last call found.
  const VertexIndex& LastArea() const { return this->Positions; }

private:
  void Search(const SurfaceMesh& mesh, const AreaVertex* seeds, int seedCount, double kernelSize,
              std::vector<AreaVertex>& area);
  std::vector<std::pair<double, int>> Heap; // (distance, vertex), a min-heap kept between calls
  std::vector<double> Distance;
  std::vector<uint32_t> Stamp;
  uint32_t Current = 0;
  VertexIndex Positions;
};

} // namespace meshseg
