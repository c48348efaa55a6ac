#include "MeshSegSmoothing.h"

#include <stdexcept>

namespace meshseg {

SmoothingMethod SmoothingMethodFromName(const std::string& name)
{
  if (name == "umbrella")
    return SmoothingMethod::Umbrella;
  if (name == "recursive_umbrella")
    return SmoothingMethod::RecursiveUmbrella;
  if (name == "barycentre")
    return SmoothingMethod::Barycentre;
  throw std::invalid_argument("The smoothing method must be 'umbrella', 'recursive_umbrella' or 'barycentre', got '" +
                              name + "'");
}

const char* SmoothingMethodName(SmoothingMethod method)
{
  switch (method)
  {
    case SmoothingMethod::Umbrella: return "umbrella";
    case SmoothingMethod::RecursiveUmbrella: return "recursive_umbrella";
    case SmoothingMethod::Barycentre: return "barycentre";
  }
  return "";
}

void MeshSmoother::Gather(const SurfaceMesh& mesh, const std::vector<int>& vertices, bool withNeighbours)
{
  const size_t n = mesh.n_vertices();
  if (this->Stamp.size() != n)
  {
    this->Stamp.assign(n, 0);
    this->LocalIndex.assign(n, -1);
    this->Current = 0;
  }
  if (++this->Current == 0)
  {
    std::fill(this->Stamp.begin(), this->Stamp.end(), 0);
    this->Current = 1;
  }
  this->Local.clear();
  auto add = [&](int v) {
    if (this->Stamp[v] == this->Current)
      return;
    this->Stamp[v] = this->Current;
    this->LocalIndex[v] = static_cast<int>(this->Local.size());
    this->Local.push_back(v);
  };
  if (vertices.empty())
  {
    for (const auto vh : mesh.vertices())
      if (!mesh.is_boundary(vh) && !mesh.is_isolated(vh))
        add(vh.idx());
  }
  else
    for (int v : vertices)
    {
      if (v < 0 || v >= static_cast<int>(n))
        throw std::out_of_range("Smoothing: vertex " + std::to_string(v) + " is out of range [0, " +
                                std::to_string(n - 1) + "]");
      const SurfaceMesh::VertexHandle vh(v);
      if (!mesh.is_boundary(vh) && !mesh.is_isolated(vh))
        add(v);
    }
  this->FreeCount = this->Local.size();
  // The one-rings of the free vertices; with the recursive operator also the vertices whose
  // umbrella vectors those one-rings need.
  const size_t ringsNeeded = withNeighbours ? this->FreeCount : 0;
  for (size_t i = 0; i < ringsNeeded; ++i)
    for (const auto wh : mesh.vv_range(SurfaceMesh::VertexHandle(this->Local[i])))
      add(wh.idx());
  this->NeighbourStart.assign(1, 0);
  this->Neighbours.clear();
  this->NeighbourLocal.clear();
  for (int v : this->Local)
  {
    for (const auto wh : mesh.vv_range(SurfaceMesh::VertexHandle(v)))
    {
      this->Neighbours.push_back(wh.idx());
      this->NeighbourLocal.push_back(this->Stamp[wh.idx()] == this->Current ? this->LocalIndex[wh.idx()] : -1);
    }
    this->NeighbourStart.push_back(static_cast<int>(this->Neighbours.size()));
  }
}

std::vector<int> MeshSmoother::Smooth(SurfaceMesh& mesh, SmoothingMethod method, int iterations,
                                      const std::vector<int>& vertices)
{
  if (iterations < 1 || iterations > MaxSmoothingIterations)
    throw std::out_of_range("Smoothing: iterations must be in [1, " + std::to_string(MaxSmoothingIterations) +
                            "], got " + std::to_string(iterations));
  const bool recursive = method == SmoothingMethod::RecursiveUmbrella;
  this->Gather(mesh, vertices, recursive);
  const size_t local = this->Local.size(), free = this->FreeCount;
  const OpenMesh::Vec3d* points = mesh.points();
  this->Umbrella.resize(local);
  this->NewPosition.resize(free);
  if (recursive)
  {
    // Eq. 4.28: the diagonal element depends on the valences only.
    this->Diagonal.resize(free);
    for (size_t i = 0; i < free; ++i)
    {
      const int begin = this->NeighbourStart[i], end = this->NeighbourStart[i + 1];
      double sum = 0.0;
      for (int k = begin; k < end; ++k)
      {
        const int j = this->NeighbourLocal[k];
        sum += 1.0 / (this->NeighbourStart[j + 1] - this->NeighbourStart[j]);
      }
      this->Diagonal[i] = 1.0 + sum / (end - begin);
    }
  }
  const size_t umbrellaCount = recursive ? local : free;
  for (int iteration = 0; iteration < iterations; ++iteration)
  {
    for (size_t i = 0; i < umbrellaCount; ++i) // eq. 4.23 with w = 1/n
    {
      const int begin = this->NeighbourStart[i], end = this->NeighbourStart[i + 1];
      OpenMesh::Vec3d centroid(0, 0, 0);
      for (int k = begin; k < end; ++k)
        centroid += points[this->Neighbours[k]];
      this->Umbrella[i] = centroid / double(end - begin) - points[this->Local[i]];
    }
    for (size_t i = 0; i < free; ++i)
    {
      const OpenMesh::Vec3d& p = points[this->Local[i]];
      switch (method)
      {
        case SmoothingMethod::Umbrella: // eq. 4.25
          this->NewPosition[i] = p + this->Umbrella[i];
          break;
        case SmoothingMethod::Barycentre: // eq. 4.29, 4.30
          this->NewPosition[i] = p + this->Umbrella[i] * BarycentreSmoothingWeight;
          break;
        case SmoothingMethod::RecursiveUmbrella: // eq. 4.26, 4.27
        {
          const int begin = this->NeighbourStart[i], end = this->NeighbourStart[i + 1];
          OpenMesh::Vec3d mean(0, 0, 0);
          for (int k = begin; k < end; ++k)
            mean += this->Umbrella[this->NeighbourLocal[k]];
          const OpenMesh::Vec3d squared = mean / double(end - begin) - this->Umbrella[i];
          this->NewPosition[i] = p - squared / this->Diagonal[i];
          break;
        }
      }
    }
    for (size_t i = 0; i < free; ++i)
      mesh.set_point(SurfaceMesh::VertexHandle(this->Local[i]), this->NewPosition[i]);
  }
  return std::vector<int>(this->Local.begin(), this->Local.begin() + free);
}

std::vector<int> SmoothMesh(SurfaceMesh& mesh, SmoothingMethod method, int iterations, const std::vector<int>& vertices)
{
  MeshSmoother smoother;
  return smoother.Smooth(mesh, method, iterations, vertices);
}

} // namespace meshseg
