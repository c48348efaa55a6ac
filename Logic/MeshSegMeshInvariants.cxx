#include "MeshSegMeshInvariants.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace meshseg {

std::string MeshInvariantViolation(const SurfaceMesh& mesh, bool mustBeClosed)
{
  std::vector<int> ring;
  for (const auto vh : mesh.vertices())
  {
    const auto& p = mesh.point(vh);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      return "vertex " + std::to_string(vh.idx()) + " has a non-finite coordinate";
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
