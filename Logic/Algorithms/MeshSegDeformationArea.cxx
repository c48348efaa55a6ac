#include "MeshSegDeformationArea.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>

namespace meshseg {

void VertexIndex::Reset(size_t vertexCount)
{
  if (this->Stamp.size() != vertexCount)
  {
    this->Position.assign(vertexCount, -1);
    this->Stamp.assign(vertexCount, 0);
    this->Current = 0;
  }
  if (++this->Current == 0)
  {
    std::fill(this->Stamp.begin(), this->Stamp.end(), 0);
    this->Current = 1;
  }
}

void VertexIndex::Assign(size_t vertexCount, const std::vector<int>& vertices)
{
  this->Reset(vertexCount);
  for (size_t i = 0; i < vertices.size(); ++i)
    this->Set(vertices[i], static_cast<int>(i));
}

std::vector<AreaVertex> DeformationAreaFinder::Find(const SurfaceMesh& mesh, int centreEdge, const Vec3& centre,
                                                    double kernelSize)
{
  if (centreEdge < 0 || centreEdge >= static_cast<int>(mesh.n_edges()))
    throw std::invalid_argument("The centre edge " + std::to_string(centreEdge) + " is not an edge of the mesh");
  const auto h = mesh.halfedge_handle(SurfaceMesh::EdgeHandle(centreEdge), 0);
  const auto a = mesh.from_vertex_handle(h), b = mesh.to_vertex_handle(h);
  const AreaVertex seeds[2] = { { a.idx(), (mesh.point(a) - centre).norm() },
                                { b.idx(), (mesh.point(b) - centre).norm() } };
  std::vector<AreaVertex> area;
  this->Search(mesh, seeds, 2, kernelSize, area);
  return area;
}

void DeformationAreaFinder::FindAroundVertex(const SurfaceMesh& mesh, int vertex, double kernelSize,
                                             std::vector<AreaVertex>& area)
{
  if (vertex < 0 || vertex >= static_cast<int>(mesh.n_vertices()))
    throw std::invalid_argument("Vertex " + std::to_string(vertex) + " is not a vertex of the mesh");
  const AreaVertex seed{ vertex, 0.0 };
  this->Search(mesh, &seed, 1, kernelSize, area);
}

void DeformationAreaFinder::FindAroundVertices(const SurfaceMesh& mesh, const std::vector<AreaVertex>& seeds,
                                               double kernelSize, std::vector<AreaVertex>& area)
{
  for (const AreaVertex& seed : seeds)
    if (seed.vertex < 0 || seed.vertex >= static_cast<int>(mesh.n_vertices()))
      throw std::invalid_argument("Vertex " + std::to_string(seed.vertex) + " is not a vertex of the mesh");
  this->Search(mesh, seeds.data(), static_cast<int>(seeds.size()), kernelSize, area);
}

void DeformationAreaFinder::Search(const SurfaceMesh& mesh, const AreaVertex* seeds, int seedCount,
                                   double kernelSize, std::vector<AreaVertex>& area)
{
  if (!(kernelSize > 0.0) || !std::isfinite(kernelSize))
    throw std::invalid_argument("The kernel size must be positive, got " + std::to_string(kernelSize));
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

  const OpenMesh::Vec3d* points = mesh.points();
  auto& heap = this->Heap;
  const std::greater<std::pair<double, int>> later;
  heap.clear();
  area.clear();
  this->Positions.Reset(mesh.n_vertices());
  for (int s = 0; s < seedCount; ++s)
  {
    const AreaVertex& seed = seeds[s];
    if (seed.distance >= kernelSize || (known(seed.vertex) && this->Distance[seed.vertex] <= seed.distance))
      continue;
    this->Stamp[seed.vertex] = this->Current;
    this->Distance[seed.vertex] = seed.distance;
    heap.emplace_back(seed.distance, seed.vertex);
    std::push_heap(heap.begin(), heap.end(), later);
  }
  while (!heap.empty())
  {
    std::pop_heap(heap.begin(), heap.end(), later);
    const auto [distance, v] = heap.back();
    heap.pop_back();
    if (distance > this->Distance[v])
      continue; // an outdated heap entry
    this->Positions.Set(v, static_cast<int>(area.size()));
    area.push_back({ v, distance });
    const OpenMesh::Vec3d& p = points[v];
    // Scalar arithmetic: OpenMesh's vector operations stay loops at -O2.
    ForEachOutgoingHalfedge(mesh, SurfaceMesh::VertexHandle(v), [&](SurfaceMesh::HalfedgeHandle h) {
      const int w = mesh.to_vertex_handle(h).idx();
      const OpenMesh::Vec3d& q = points[w];
      const double dx = q[0] - p[0], dy = q[1] - p[1], dz = q[2] - p[2];
      const double candidate = distance + std::sqrt(dx * dx + dy * dy + dz * dz);
      if (candidate >= kernelSize)
        return;
      if (!known(w) || candidate < this->Distance[w])
      {
        this->Stamp[w] = this->Current;
        this->Distance[w] = candidate;
        heap.emplace_back(candidate, w);
        std::push_heap(heap.begin(), heap.end(), later);
      }
    });
  }
}

} // namespace meshseg
