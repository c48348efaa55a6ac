#include "MeshSegCurvature.h"

#include <algorithm>
#include <cmath>

namespace meshseg {

namespace {
const double CotangentBound = 1.0 / std::tan(3.0 * M_PI / 180.0);
}

double ClampedCotangent(const OpenMesh::Vec3d& apex, const OpenMesh::Vec3d& a, const OpenMesh::Vec3d& b)
{
  const OpenMesh::Vec3d u = a - apex, v = b - apex;
  const double cosine = u | v;
  const double sine = (u % v).norm();
  if (sine <= std::abs(cosine) / CotangentBound)
    return cosine >= 0.0 ? CotangentBound : -CotangentBound;
  return std::clamp(cosine / sine, -CotangentBound, CotangentBound);
}

OpenMesh::Vec3d CurvatureNormal(const SurfaceMesh& mesh, SurfaceMesh::VertexHandle vertex)
{
  if (mesh.is_boundary(vertex))
    return OpenMesh::Vec3d(0, 0, 0);
  const OpenMesh::Vec3d& p = mesh.point(vertex);
  OpenMesh::Vec3d sum(0, 0, 0);
  double area = 0.0, squaredEdges = 0.0;
  int valence = 0;
  // Each outgoing halfedge (p -> q) with the next one around p, (p -> r), spans triangle (p, q, r).
  for (const auto h : mesh.voh_range(vertex))
  {
    const OpenMesh::Vec3d& q = mesh.point(mesh.to_vertex_handle(h));
    const OpenMesh::Vec3d& across = mesh.point(mesh.to_vertex_handle(mesh.next_halfedge_handle(h)));
    const OpenMesh::Vec3d& opposite = mesh.point(mesh.to_vertex_handle(mesh.next_halfedge_handle(mesh.opposite_halfedge_handle(h))));
    const double weight = ClampedCotangent(across, p, q) + ClampedCotangent(opposite, p, q);
    sum += (q - p) * weight;
    area += 0.5 * ((q - p) % (across - p)).norm();
    squaredEdges += (q - p).sqrnorm();
    ++valence;
  }
  if (valence == 0)
    return OpenMesh::Vec3d(0, 0, 0);
  area = std::max(area, 1e-6 * squaredEdges / valence);
  return sum * (-1.0 / (4.0 * area));
}

void CurvatureNormalMagnitudes(const SurfaceMesh& mesh, const std::vector<int>& vertices, std::vector<double>& magnitudes)
{
  magnitudes.resize(vertices.size());
  for (size_t i = 0; i < vertices.size(); ++i)
    magnitudes[i] = CurvatureNormal(mesh, SurfaceMesh::VertexHandle(vertices[i])).norm();
}

} // namespace meshseg
