#include "MeshSegInterpolation.h"

#include "MeshSegDeformation.h"

#include <algorithm>
#include <stdexcept>

namespace meshseg {

InterpolationResult InterpolateVertex(SurfaceMesh& mesh, int vertex, const std::vector<int>& samplingVertices,
                                      DeformationAreaFinder& finder)
{
  const int n = static_cast<int>(mesh.n_vertices());
  auto check = [n](int v) {
    if (v < 0 || v >= n)
      throw std::out_of_range("Interpolation: vertex " + std::to_string(v) + " is out of range [0, " +
                              std::to_string(n - 1) + "]");
  };
  check(vertex);
  std::vector<int> samples = samplingVertices;
  for (int s : samples)
    check(s);
  std::sort(samples.begin(), samples.end());
  samples.erase(std::unique(samples.begin(), samples.end()), samples.end());
  if (std::binary_search(samples.begin(), samples.end(), vertex))
    throw std::invalid_argument("Interpolation: the vertex to interpolate cannot be one of its sampling vertices");
  if (samples.size() < 2)
    throw std::invalid_argument("Interpolation needs at least two distinct sampling vertices, got " +
                                std::to_string(samples.size()));

  const OpenMesh::Vec3d p = mesh.point(SurfaceMesh::VertexHandle(vertex));
  double total = 0.0, kernel = 0.0;
  for (int s : samples)
  {
    const double squared = (mesh.point(SurfaceMesh::VertexHandle(s)) - p).sqrnorm();
    total += squared;
    kernel = std::max(kernel, std::sqrt(squared)); // eq. 4.13
  }
  if (!(total > 0.0))
    throw std::invalid_argument("Interpolation: all sampling vertices are at the vertex' position");
  OpenMesh::Vec3d mean(0, 0, 0);
  const double m = static_cast<double>(samples.size());
  for (int s : samples) // eq. 4.12
  {
    const OpenMesh::Vec3d& q = mesh.point(SurfaceMesh::VertexHandle(s));
    mean += q * ((total - (q - p).sqrnorm()) / (total * (m - 1.0)));
  }
  InterpolationResult result;
  result.deformationVector = mean - p; // eq. 4.11
  result.kernelSize = kernel;
  std::vector<AreaVertex> around;
  DeformSimpleAroundVertex(mesh, vertex, result.deformationVector, kernel, finder, around, [&](int v) {
    result.moved.push_back(v);
    result.before.push_back(mesh.point(SurfaceMesh::VertexHandle(v)));
  });
  return result;
}

} // namespace meshseg
