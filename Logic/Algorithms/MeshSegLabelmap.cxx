#include "MeshSegLabelmap.h"

#include "MeshSegMeshBuilder.h"

#include <itkImage.h>

#include <algorithm>
#include <array>
#include <string>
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

/// The runs of \p image's voxels whose centres lie inside \p mesh: scanline parity along the I rows
/// (see the header).
std::vector<VoxelRun> RunsInside(const SurfaceMesh& mesh, const FloatImage3& image, const std::string& what)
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
  std::vector<VoxelRun> runs;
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
        runs.push_back({ row, from, to });
    }
    first = last;
  }
  return runs;
}

void Fill(const std::vector<VoxelRun>& runs, float value, FloatImage3& image)
{
  float* voxels = image.GetBufferPointer();
  const long long nx = static_cast<long long>(image.GetLargestPossibleRegion().GetSize()[0]);
  for (const VoxelRun& run : runs)
    std::fill(voxels + run.row * nx + run.first, voxels + run.row * nx + run.last + 1, value);
}



FloatImage3Pointer EmptyLabelmap(const FloatImage3& reference)
{
  auto image = FloatImage3::New();
  image->CopyInformation(&reference);
  image->SetRegions(reference.GetLargestPossibleRegion());
  image->Allocate(true);
  return image;
}

void CheckMeshesAndValues(const std::vector<const SurfaceMesh*>& meshes, const std::vector<double>& values,
                          const std::string& what)
{
  if (values.size() != meshes.size())
    throw std::invalid_argument(what + ": " + std::to_string(meshes.size()) + " meshes but " +
                                std::to_string(values.size()) + " label values");
  for (size_t i = 0; i < meshes.size(); ++i)
    if (!meshes[i] || !std::isfinite(values[i]) || values[i] == 0.0)
      throw std::invalid_argument(what + ": mesh " + std::to_string(i + 1) +
                                  (meshes[i] ? " has label value 0 or one that is not finite" : " is missing"));
}

void CheckRunsAndValues(const std::vector<std::vector<VoxelRun>>& runs, const std::vector<double>& values,
                        const FloatImage3& reference, const std::string& what)
{
  if (values.size() != runs.size())
    throw std::invalid_argument(what + ": " + std::to_string(runs.size()) + " segments but " +
                                std::to_string(values.size()) + " label values");
  const auto size = reference.GetLargestPossibleRegion().GetSize();
  const long long rows = static_cast<long long>(size[1] * size[2]), nx = static_cast<long long>(size[0]);
  for (size_t i = 0; i < runs.size(); ++i)
  {
    if (!std::isfinite(values[i]) || values[i] == 0.0)
      throw std::invalid_argument(what + ": segment " + std::to_string(i + 1) + " has label value 0 or one that is not finite");
    for (const VoxelRun& run : runs[i])
      if (run.row < 0 || run.row >= rows || run.first < 0 || run.last >= nx || run.first > run.last)
        throw std::invalid_argument(what + ": segment " + std::to_string(i + 1) + " has voxels outside the grid");
  }
}

} // namespace

FloatImage3Pointer MeshToLabelmap(const SurfaceMesh& mesh, const FloatImage3& reference)
{
  FloatImage3Pointer image = EmptyLabelmap(reference);
  Fill(RunsInside(mesh, reference, "MeshToLabelmap: the mesh"), 1.0f, *image);
  return image;
}

std::vector<VoxelRun> InsideVoxelRuns(const SurfaceMesh& mesh, const FloatImage3& grid)
{
  return RunsInside(mesh, grid, "InsideVoxelRuns: the mesh");
}

FloatImage3Pointer MeshesToLabelmap(const std::vector<const SurfaceMesh*>& meshes, const std::vector<double>& values,
                                    const FloatImage3& reference)
{
  CheckMeshesAndValues(meshes, values, "MeshesToLabelmap");
  FloatImage3Pointer image = EmptyLabelmap(reference);
  for (size_t i = 0; i < meshes.size(); ++i)
    Fill(RunsInside(*meshes[i], reference, "MeshesToLabelmap: mesh " + std::to_string(i + 1)),
         static_cast<float>(values[i]), *image);
  return image;
}

FloatImage3Pointer RunsToLabelmap(const std::vector<std::vector<VoxelRun>>& runs, const std::vector<double>& values,
                                  const FloatImage3& reference)
{
  CheckRunsAndValues(runs, values, reference, "RunsToLabelmap");
  FloatImage3Pointer image = EmptyLabelmap(reference);
  for (size_t i = 0; i < runs.size(); ++i)
    Fill(runs[i], static_cast<float>(values[i]), *image);
  return image;
}

LayeredLabelmap RunsToLayers(const std::vector<std::vector<VoxelRun>>& runsOfSegments, const std::vector<double>& values,
                             const FloatImage3& reference)
{
  CheckRunsAndValues(runsOfSegments, values, reference, "RunsToLayers");
  LayeredLabelmap result;
  const auto size = reference.GetLargestPossibleRegion().GetSize();
  const long long nx = static_cast<long long>(size[0]), ny = static_cast<long long>(size[1]);
  std::vector<std::vector<double>> valuesOfLayer;
  for (size_t m = 0; m < runsOfSegments.size(); ++m)
  {
    const std::vector<VoxelRun>& runs = runsOfSegments[m];
    // The first layer where none of the segment's voxels is taken and no segment has its value.
    size_t layer = 0;
    for (; layer < result.layers.size(); ++layer)
    {
      const std::vector<double>& taken = valuesOfLayer[layer];
      if (std::find(taken.begin(), taken.end(), values[m]) != taken.end())
        continue;
      const float* voxels = result.layers[layer]->GetBufferPointer();
      const bool vacant = std::all_of(runs.begin(), runs.end(), [&](const VoxelRun& run) {
        const float* row = voxels + run.row * nx;
        return std::all_of(row + run.first, row + run.last + 1, [](float v) { return v == 0.0f; });
      });
      if (vacant)
        break;
    }
    if (layer == result.layers.size())
    {
      result.layers.push_back(EmptyLabelmap(reference));
      valuesOfLayer.emplace_back();
    }
    Fill(runs, static_cast<float>(values[m]), *result.layers[layer]);
    valuesOfLayer[layer].push_back(values[m]);
    result.layerOfMesh.push_back(static_cast<int>(layer));
    std::array<int, 6> extent{ { int(size[0]), -1, int(size[1]), -1, int(size[2]), -1 } };
    for (const VoxelRun& run : runs)
    {
      const int j = int(run.row % ny), k = int(run.row / ny);
      extent = { std::min(extent[0], int(run.first)), std::max(extent[1], int(run.last)), std::min(extent[2], j),
                 std::max(extent[3], j), std::min(extent[4], k), std::max(extent[5], k) };
    }
    result.extentOfMesh.push_back(runs.empty() ? std::array<int, 6>{ { 0, -1, 0, -1, 0, -1 } } : extent);
  }
  if (result.layers.empty())
    result.layers.push_back(EmptyLabelmap(reference));
  return result;
}

} // namespace meshseg
