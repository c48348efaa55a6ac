#include "MeshSegLabelmap.h"

#include "MeshSegMeshBuilder.h"

#include <itkImage.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

namespace meshseg {

namespace {

/// A triangle's corner in the grid's continuous index space.
struct Corner
{
  double i, j, k;
};

/// Twice the signed area of (a, b, p) in the (j, k) plane.
double EdgeFunction(const Corner& a, const Corner& b, double j, double k)
{
  return (b.j - a.j) * (k - a.k) - (b.k - a.k) * (j - a.j);
}

/// The top-left rule for a counter-clockwise triangle in (j, k): a row centre on edge a->b belongs
/// to the triangle when the edge goes down (dk < 0), or is level and goes left.
bool OwnsTheEdge(const Corner& a, const Corner& b) { return b.k < a.k || (b.k == a.k && b.j < a.j); }

/// Writes \p value into the voxels of \p image (the reference's grid) whose centres lie inside
/// \p mesh: scanline parity along the I rows (see the header).
void RasteriseInto(const SurfaceMesh& mesh, float value, FloatImage3& image, const std::string& what)
{
  if (!CheckSurfaceMesh(mesh).closed)
    throw std::invalid_argument(what + " is not closed, so it has no inside");
  std::vector<Corner> corners(mesh.n_vertices());
  for (const auto vh : mesh.vertices())
  {
    const auto& p = mesh.point(vh);
    if (!IsFinite(p))
      throw std::invalid_argument(what + ": vertex " + std::to_string(vh.idx()) + " is not finite");
    itk::Point<double, 3> point;
    for (unsigned d = 0; d < 3; ++d)
      point[d] = p[d];
    itk::ContinuousIndex<double, 3> index;
    image.TransformPhysicalPointToContinuousIndex(point, index);
    corners[vh.idx()] = { index[0], index[1], index[2] };
  }
  const auto dimensions = image.GetLargestPossibleRegion().GetSize();
  const long long nx = static_cast<long long>(dimensions[0]), ny = static_cast<long long>(dimensions[1]),
                  nz = static_cast<long long>(dimensions[2]);

  // Every crossing of a row (j, k) with a triangle: (row, i of the crossing).
  std::vector<std::pair<long long, double>> crossings;
  for (const auto fh : mesh.faces())
  {
    auto v = mesh.cfv_iter(fh);
    Corner a = corners[v->idx()], b = corners[(++v)->idx()], c = corners[(++v)->idx()];
    double area = EdgeFunction(a, b, c.j, c.k);
    if (area == 0.0)
      continue; // edge-on to the rows: its neighbours hold the crossings
    if (area < 0.0)
    {
      std::swap(b, c);
      area = -area;
    }
    const long long j0 = std::max(0LL, static_cast<long long>(std::ceil(std::min({ a.j, b.j, c.j }))));
    const long long j1 = std::min(ny - 1, static_cast<long long>(std::floor(std::max({ a.j, b.j, c.j }))));
    const long long k0 = std::max(0LL, static_cast<long long>(std::ceil(std::min({ a.k, b.k, c.k }))));
    const long long k1 = std::min(nz - 1, static_cast<long long>(std::floor(std::max({ a.k, b.k, c.k }))));
    const bool ownsBC = OwnsTheEdge(b, c), ownsCA = OwnsTheEdge(c, a), ownsAB = OwnsTheEdge(a, b);
    for (long long k = k0; k <= k1; ++k)
      for (long long j = j0; j <= j1; ++j)
      {
        const double wa = EdgeFunction(b, c, double(j), double(k)); // the weight of a
        const double wb = EdgeFunction(c, a, double(j), double(k));
        const double wc = EdgeFunction(a, b, double(j), double(k));
        if (wa < 0.0 || wb < 0.0 || wc < 0.0 || (wa == 0.0 && !ownsBC) || (wb == 0.0 && !ownsCA) ||
            (wc == 0.0 && !ownsAB))
          continue;
        crossings.emplace_back(k * ny + j, (wa * a.i + wb * b.i + wc * c.i) / area);
      }
  }
  std::sort(crossings.begin(), crossings.end());

  // Parity: a voxel centre i is inside when an odd number of crossings lie before it.
  float* voxels = image.GetBufferPointer();
  for (size_t first = 0; first + 1 < crossings.size();)
  {
    const long long row = crossings[first].first;
    size_t last = first;
    while (last < crossings.size() && crossings[last].first == row)
      ++last;
    for (size_t c = first; c + 1 < last; c += 2)
    {
      const long long from = std::max(0LL, static_cast<long long>(std::floor(crossings[c].second)) + 1);
      const long long to = std::min(nx - 1, static_cast<long long>(std::floor(crossings[c + 1].second)));
      if (from <= to)
        std::fill(voxels + row * nx + from, voxels + row * nx + to + 1, value);
    }
    first = last;
  }
}

FloatImage3Pointer EmptyLabelmap(const FloatImage3& reference)
{
  auto image = FloatImage3::New();
  image->CopyInformation(&reference);
  image->SetRegions(reference.GetLargestPossibleRegion());
  image->Allocate(true);
  return image;
}

} // namespace

FloatImage3Pointer MeshToLabelmap(const SurfaceMesh& mesh, const FloatImage3& reference)
{
  FloatImage3Pointer image = EmptyLabelmap(reference);
  RasteriseInto(mesh, 1.0f, *image, "MeshToLabelmap: the mesh");
  return image;
}

FloatImage3Pointer MeshesToLabelmap(const std::vector<const SurfaceMesh*>& meshes, const std::vector<double>& values,
                                    const FloatImage3& reference)
{
  if (values.size() != meshes.size())
    throw std::invalid_argument("MeshesToLabelmap: " + std::to_string(meshes.size()) + " meshes but " +
                                std::to_string(values.size()) + " label values");
  for (size_t i = 0; i < meshes.size(); ++i)
    if (!meshes[i] || !std::isfinite(values[i]) || values[i] == 0.0)
      throw std::invalid_argument("MeshesToLabelmap: mesh " + std::to_string(i + 1) +
                                  (meshes[i] ? " has label value 0 or one that is not finite" : " is missing"));
  FloatImage3Pointer image = EmptyLabelmap(reference);
  for (size_t i = 0; i < meshes.size(); ++i)
    RasteriseInto(*meshes[i], static_cast<float>(values[i]), *image, "MeshesToLabelmap: mesh " + std::to_string(i + 1));
  return image;
}

} // namespace meshseg
