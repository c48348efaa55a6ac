#include "MeshSegSelfIntersection.h"

#include <vtkIntersectionPolyDataFilter.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>
#include <vector>

namespace meshseg {

size_t CountSelfIntersections(const SurfaceMesh& mesh)
{
  const size_t faceCount = mesh.n_faces();
  if (faceCount < 2)
    return 0;
  std::vector<std::array<int, 3>> corners(faceCount);
  std::vector<std::array<double, 6>> boxes(faceCount);
  double edgeSum = 0.0;
  for (const auto fh : mesh.faces())
  {
    int k = 0;
    auto& box = boxes[fh.idx()];
    box = { INFINITY, INFINITY, INFINITY, -INFINITY, -INFINITY, -INFINITY };
    for (const auto vh : mesh.fv_range(fh))
    {
      corners[fh.idx()][k++] = vh.idx();
      const auto& p = mesh.point(vh);
      for (int d = 0; d < 3; ++d)
      {
        box[d] = std::min(box[d], p[d]);
        box[d + 3] = std::max(box[d + 3], p[d]);
      }
    }
    edgeSum += (box[3] - box[0]) + (box[4] - box[1]) + (box[5] - box[2]);
  }
  const double cell = std::max(edgeSum / faceCount, 1e-9);
  std::array<double, 3> lower{ INFINITY, INFINITY, INFINITY };
  for (const auto& box : boxes)
    for (int d = 0; d < 3; ++d)
      lower[d] = std::min(lower[d], box[d]);

  auto key = [](long long i, long long j, long long k) {
    return (i * 73856093LL) ^ (j * 19349663LL) ^ (k * 83492791LL);
  };
  std::unordered_map<long long, std::vector<int>> grid;
  for (size_t f = 0; f < faceCount; ++f)
  {
    const auto& box = boxes[f];
    std::array<long long, 6> range;
    for (int d = 0; d < 3; ++d)
    {
      range[d] = static_cast<long long>(std::floor((box[d] - lower[d]) / cell));
      range[d + 3] = static_cast<long long>(std::floor((box[d + 3] - lower[d]) / cell));
    }
    for (long long i = range[0]; i <= range[3]; ++i)
      for (long long j = range[1]; j <= range[4]; ++j)
        for (long long k = range[2]; k <= range[5]; ++k)
          grid[key(i, j, k)].push_back(static_cast<int>(f));
  }

  std::vector<std::pair<int, int>> candidates;
  for (const auto& [cellKey, faces] : grid)
    for (size_t a = 0; a < faces.size(); ++a)
      for (size_t b = a + 1; b < faces.size(); ++b)
      {
        const int f = std::min(faces[a], faces[b]), g = std::max(faces[a], faces[b]);
        const auto& bf = boxes[f];
        const auto& bg = boxes[g];
        if (bf[0] > bg[3] || bg[0] > bf[3] || bf[1] > bg[4] || bg[1] > bf[4] || bf[2] > bg[5] || bg[2] > bf[5])
          continue;
        bool sharesVertex = false;
        for (int u : corners[f])
          for (int v : corners[g])
            sharesVertex = sharesVertex || u == v;
        if (!sharesVertex)
          candidates.emplace_back(f, g);
      }
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());

  size_t intersections = 0;
  for (const auto& [f, g] : candidates)
  {
    std::array<std::array<double, 3>, 6> p;
    for (int c = 0; c < 3; ++c)
    {
      const auto& a = mesh.point(SurfaceMesh::VertexHandle(corners[f][c]));
      const auto& b = mesh.point(SurfaceMesh::VertexHandle(corners[g][c]));
      p[c] = { a[0], a[1], a[2] };
      p[c + 3] = { b[0], b[1], b[2] };
    }
    int coplanar = 0;
    double pt1[3], pt2[3], surfaceId[2];
    if (vtkIntersectionPolyDataFilter::TriangleTriangleIntersection(p[0].data(), p[1].data(), p[2].data(), p[3].data(),
                                                                    p[4].data(), p[5].data(), coplanar, pt1, pt2,
                                                                    surfaceId, 1e-9))
      ++intersections;
  }
  return intersections;
}

} // namespace meshseg
