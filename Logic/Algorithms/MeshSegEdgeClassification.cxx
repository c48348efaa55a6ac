#include "MeshSegEdgeClassification.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>

namespace meshseg {

namespace {

struct UnionFind
{
  explicit UnionFind(size_t n) : Parent(n) { std::iota(Parent.begin(), Parent.end(), 0u); }
  uint32_t Find(uint32_t x)
  {
    while (Parent[x] != x)
      x = Parent[x] = Parent[Parent[x]];
    return x;
  }
  void Join(uint32_t a, uint32_t b)
  {
    a = Find(a);
    b = Find(b);
    if (a != b)
      Parent[std::max(a, b)] = std::min(a, b);
  }
  std::vector<uint32_t> Parent;
};

} // namespace

std::vector<uint32_t> ClassifyEdges(const DetectedEdges& edges, const std::array<size_t, 3>& dims, double maximumAngleDegrees)
{
  const size_t n = edges.voxels.size();
  // Edge voxel by volume index: the voxels are sorted, so a binary search would do; a hash map
  // is faster for the 124 look-ups per voxel.
  std::unordered_map<uint64_t, uint32_t> byVoxel;
  byVoxel.reserve(n);
  for (size_t e = 0; e < n; ++e)
    byVoxel.emplace(edges.voxels[e], static_cast<uint32_t>(e));
  const double minimumCosine = std::cos(maximumAngleDegrees * M_PI / 180.0);
  UnionFind classes(n);
  const int64_t nx = static_cast<int64_t>(dims[0]), ny = static_cast<int64_t>(dims[1]), nz = static_cast<int64_t>(dims[2]);
  for (size_t e = 0; e < n; ++e)
  {
    const int64_t v = static_cast<int64_t>(edges.voxels[e]);
    const int64_t i = v % nx, j = (v / nx) % ny, k = v / (nx * ny);
    const auto& g = edges.gradients[e];
    // Each pair once: only the neighbours that come later in index order.
    for (int64_t dk = 0; dk <= 2; ++dk)
      for (int64_t dj = (dk == 0 ? 0 : -2); dj <= 2; ++dj)
        for (int64_t di = (dk == 0 && dj == 0 ? 1 : -2); di <= 2; ++di)
        {
          const int64_t a = i + di, b = j + dj, c = k + dk;
          if (a < 0 || a >= nx || b < 0 || b >= ny || c >= nz)
            continue;
          const auto found = byVoxel.find(static_cast<uint64_t>((c * ny + b) * nx + a));
          if (found == byVoxel.end())
            continue;
          const auto& h = edges.gradients[found->second];
          if (g[0] * h[0] + g[1] * h[1] + g[2] * h[2] >= minimumCosine)
            classes.Join(static_cast<uint32_t>(e), found->second);
        }
  }
  std::vector<uint32_t> result(n);
  std::unordered_map<uint32_t, uint32_t> number;
  for (size_t e = 0; e < n; ++e)
    result[e] = number.emplace(classes.Find(static_cast<uint32_t>(e)), static_cast<uint32_t>(number.size())).first->second;
  return result;
}

} // namespace meshseg
