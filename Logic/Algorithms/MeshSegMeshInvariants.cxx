#include "MeshSegMeshInvariants.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace meshseg {

std::string MeshInvariantViolation(const SurfaceMesh& mesh, bool mustBeClosed)
{
  // The halfedge structure itself: links, faces of three halfedges, outgoing halfedges.
  for (const auto h : mesh.halfedges())
  {
    const auto next = mesh.next_halfedge_handle(h);
    if (!next.is_valid() || mesh.prev_halfedge_handle(next) != h || mesh.from_vertex_handle(next) != mesh.to_vertex_handle(h) ||
        mesh.face_handle(next) != mesh.face_handle(h))
      return "halfedge " + std::to_string(h.idx()) + " is not linked consistently";
  }
  for (const auto f : mesh.faces())
  {
    const auto h = mesh.halfedge_handle(f);
    if (mesh.face_handle(h) != f || mesh.next_halfedge_handle(mesh.next_halfedge_handle(mesh.next_halfedge_handle(h))) != h)
      return "face " + std::to_string(f.idx()) + " is not a triangle of its own halfedges";
  }
  std::vector<int> ring;
  for (const auto vh : mesh.vertices())
  {
    const auto& p = mesh.point(vh);
    if (!IsFinite(p))
      return "vertex " + std::to_string(vh.idx()) + " has a non-finite coordinate";
    if (!mesh.is_isolated(vh) && mesh.from_vertex_handle(mesh.halfedge_handle(vh)) != vh)
      return "vertex " + std::to_string(vh.idx()) + " has a wrong outgoing halfedge";
    if (!mesh.is_manifold(vh))
      return "vertex " + std::to_string(vh.idx()) + " is not manifold";
    ring.clear();
    for (const auto wh : mesh.vv_range(vh))
      ring.push_back(wh.idx());
    std::sort(ring.begin(), ring.end());
    if (std::adjacent_find(ring.begin(), ring.end()) != ring.end())
      return "vertex " + std::to_string(vh.idx()) + " has two edges to the same neighbour";
  }
  if (mustBeClosed)
    for (const auto eh : mesh.edges())
      if (mesh.is_boundary(eh))
        return "the mesh has a hole (edge " + std::to_string(eh.idx()) + " is on a border)";
  return {};
}

} // namespace meshseg
