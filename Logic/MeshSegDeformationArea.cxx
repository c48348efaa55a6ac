#include "MeshSegDeformationArea.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <queue>
#include <stdexcept>
#include <string>

namespace meshseg {

std::vector<AreaVertex> DeformationAreaFinder::Find(const SurfaceMesh& mesh, int centreEdge, double kernelSize)
{
  if (!(kernelSize > 0.0) || !std::isfinite(kernelSize))
    throw std::invalid_argument("The kernel size must be positive, got " + std::to_string(kernelSize));
  if (centreEdge < 0 || centreEdge >= static_cast<int>(mesh.n_edges()))
    throw std::invalid_argument("The centre edge " + std::to_string(centreEdge) + " is not an edge of the mesh");
  if (this->Stamp.size() != mesh.n_vertices())
  {
    this->Distance.assign(mesh.n_vertices(), 0.0);
    this->Stamp.assign(mesh.n_vertices(), 0);
    this->Current = 0;
  }
  if (++this->Current == 0)
  {
    std::fill(this->Stamp.begin(), this->Stamp.end(), 0);
    this->Current = 1;
  }
  auto known = [&](int v) { return this->Stamp[v] == this->Current; };

  using Item = std::pair<double, int>; // (distance, vertex)
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  const auto h = mesh.halfedge_handle(SurfaceMesh::EdgeHandle(centreEdge), 0);
  for (const auto v : { mesh.from_vertex_handle(h), mesh.to_vertex_handle(h) })
  {
    this->Stamp[v.idx()] = this->Current;
    this->Distance[v.idx()] = 0.0;
    queue.emplace(0.0, v.idx());
  }
  std::vector<AreaVertex> area;
  while (!queue.empty())
  {
    const auto [distance, v] = queue.top();
    queue.pop();
    if (distance > this->Distance[v])
      continue; // an outdated queue entry
    area.push_back({ v, distance });
    const auto& p = mesh.point(SurfaceMesh::VertexHandle(v));
    for (const auto w : mesh.vv_range(SurfaceMesh::VertexHandle(v)))
    {
      const double candidate = distance + (mesh.point(w) - p).norm();
      if (candidate >= kernelSize)
        continue;
      if (!known(w.idx()) || candidate < this->Distance[w.idx()])
      {
        this->Stamp[w.idx()] = this->Current;
        this->Distance[w.idx()] = candidate;
        queue.emplace(candidate, w.idx());
      }
    }
  }
  return area;
}

} // namespace meshseg
