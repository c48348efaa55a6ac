#include "MeshSegAreaRefinement.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace meshseg {

int RefineDeformationArea(SurfaceMesh& mesh, DeformationFrame& frame, const Vec3& d, double targetLength)
{
  if (!(targetLength > 0.0) || !std::isfinite(targetLength))
    throw std::invalid_argument("The target edge length must be positive, got " + std::to_string(targetLength));
  const double longest = 4.0 / 3.0 * targetLength;
  const auto centreHalfedge = mesh.halfedge_handle(SurfaceMesh::EdgeHandle(frame.centreEdge), 0);
  const int centreEnds[2] = { mesh.from_vertex_handle(centreHalfedge).idx(), mesh.to_vertex_handle(centreHalfedge).idx() };
  int splits = 0;
  VertexIndex positions;
  for (int round = 0; round < 6; ++round)
  {
    ApplyDeformation(frame, d, mesh);
    if (round == 5)
      break;
    std::vector<std::pair<int, int>> stretched;
    for (const auto& [a, b] : frame.edges)
    {
      const int u = frame.vertices[a], w = frame.vertices[b];
      if ((u == centreEnds[0] || u == centreEnds[1]) && (w == centreEnds[0] || w == centreEnds[1]))
        continue;
      const double now = (mesh.point(SurfaceMesh::VertexHandle(u)) - mesh.point(SurfaceMesh::VertexHandle(w))).norm();
      if (now > longest && (frame.positions[a] - frame.positions[b]).norm() > 0.05 * targetLength)
        stretched.emplace_back(a, b);
    }
    if (stretched.empty())
      break;
    ApplyDeformation(frame, Vec3(0, 0, 0), mesh); // back to the press positions: split there
    for (const auto& [a, b] : stretched)
    {
      const auto h = mesh.find_halfedge(SurfaceMesh::VertexHandle(frame.vertices[a]), SurfaceMesh::VertexHandle(frame.vertices[b]));
      if (!h.is_valid())
        continue;
      const Vec3 middle = 0.5 * (frame.positions[a] + frame.positions[b]);
      const auto added = mesh.split(mesh.edge_handle(h), middle);
      const double half = 0.5 * (frame.positions[a] - frame.positions[b]).norm();
      Vec3 normal = frame.normals[a] + frame.normals[b];
      const double length = normal.norm();
      normal = length > 0.0 ? normal / length : frame.normals[a];
      frame.vertices.push_back(added.idx());
      frame.distances.push_back(std::min(frame.distances[a], frame.distances[b]) + half);
      frame.positions.push_back(middle);
      frame.normals.push_back(normal);
      frame.motions.push_back(frame.motions[a] == frame.motions[b] ? frame.motions[a] : VertexMotion::Simple);
      frame.alignments.push_back(normal | frame.centreNormal);
      frame.tapers.push_back(0.5 * (frame.tapers[a] + frame.tapers[b]));
      mesh.set_normal(added, normal);
      ++splits;
    }
    positions.Assign(mesh.n_vertices(), frame.vertices);
    CollectAreaEdges(mesh, positions, frame);
  }
  return splits;
}

} // namespace meshseg
