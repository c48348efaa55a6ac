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
                                      const std::vector<int>& vertices, std::vector<OpenMesh::Vec3d>* before)
{
  if (iterations < 1 || iterations > MaxSmoothingIterations)
    throw std::out_of_range("Smoothing: iterations must be in [1, " + std::to_string(MaxSmoothingIterations) +
                            "], got " + std::to_string(iterations));
  const bool recursive = method == SmoothingMethod::RecursiveUmbrella;
  this->Gather(mesh, vertices, recursive);
  const size_t local = this->Local.size(), free = this->FreeCount;
  using Vec3 = OpenMesh::Vec3d;
  if (free == 0)
    return {};
  // Plain arrays in the loops below (the mesh's accessors look the point property up per call,
  // and member vectors may alias each other for the compiler).
  Vec3* points = &mesh.point(SurfaceMesh::VertexHandle(0));
  if (before)
  {
    before->resize(free);
    for (size_t i = 0; i < free; ++i)
      (*before)[i] = points[this->Local[i]];
  }
  this->Umbrella.resize(local);
  this->NewPosition.resize(free);
  this->InverseValence.resize(local);
  const int* start = this->NeighbourStart.data();
  const int* neighbours = this->Neighbours.data();
  const int* neighbourLocal = this->NeighbourLocal.data();
  const int* vertex = this->Local.data();
  double* inverseValence = this->InverseValence.data();
  for (size_t i = 0; i < local; ++i)
    inverseValence[i] = 1.0 / (start[i + 1] - start[i]);
  if (recursive)
  {
    // Eq. 4.28: the diagonal element depends on the valences only.
    this->Diagonal.resize(free);
    for (size_t i = 0; i < free; ++i)
    {
      double sum = 0.0;
      for (int k = start[i]; k < start[i + 1]; ++k)
        sum += inverseValence[neighbourLocal[k]];
      this->Diagonal[i] = 1.0 / (1.0 + sum * inverseValence[i]); // kept as 1/d
    }
  }
  Vec3* umbrella = this->Umbrella.data();
  Vec3* next = this->NewPosition.data();
  const double* inverseDiagonal = this->Diagonal.data();
  const size_t umbrellaCount = recursive ? local : free;
  for (int iteration = 0; iteration < iterations; ++iteration)
  {
    for (size_t i = 0; i < umbrellaCount; ++i) // eq. 4.23 with w = 1/n
    {
      double x = 0.0, y = 0.0, z = 0.0; // plain scalars: OpenMesh's vector loops stay loops at -O2
      for (int k = start[i]; k < start[i + 1]; ++k)
      {
        const Vec3& q = points[neighbours[k]];
        x += q[0];
        y += q[1];
        z += q[2];
      }
      const Vec3& p = points[vertex[i]];
      const double w = inverseValence[i];
      umbrella[i] = Vec3(x * w - p[0], y * w - p[1], z * w - p[2]);
    }
    switch (method)
    {
      case SmoothingMethod::Umbrella: // eq. 4.25
        for (size_t i = 0; i < free; ++i)
          next[i] = points[vertex[i]] + umbrella[i];
        break;
      case SmoothingMethod::Barycentre: // eq. 4.29, 4.30
        for (size_t i = 0; i < free; ++i)
          next[i] = points[vertex[i]] + umbrella[i] * BarycentreSmoothingWeight;
        break;
      case SmoothingMethod::RecursiveUmbrella: // eq. 4.26, 4.27
        for (size_t i = 0; i < free; ++i)
        {
          double x = 0.0, y = 0.0, z = 0.0;
          for (int k = start[i]; k < start[i + 1]; ++k)
          {
            const Vec3& u = umbrella[neighbourLocal[k]];
            x += u[0];
            y += u[1];
            z += u[2];
          }
          const double w = inverseValence[i], d = inverseDiagonal[i];
          const Vec3& p = points[vertex[i]];
          const Vec3& u = umbrella[i];
          next[i] = Vec3(p[0] - (x * w - u[0]) * d, p[1] - (y * w - u[1]) * d, p[2] - (z * w - u[2]) * d);
        }
        break;
    }
    for (size_t i = 0; i < free; ++i)
      points[vertex[i]] = next[i];
  }
  return std::vector<int>(this->Local.begin(), this->Local.begin() + free);
}

std::vector<int> SmoothMesh(SurfaceMesh& mesh, SmoothingMethod method, int iterations, const std::vector<int>& vertices)
{
  MeshSmoother smoother;
  return smoother.Smooth(mesh, method, iterations, vertices);
}

} // namespace meshseg
