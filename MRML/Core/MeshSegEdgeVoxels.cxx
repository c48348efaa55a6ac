#include "MeshSegEdgeVoxels.h"

#include <algorithm>
#include <cmath>

namespace meshseg {

const EdgeVoxel* FindEdgeVoxel(const std::vector<EdgeVoxel>& sorted, uint64_t voxel)
{
  const auto it = std::lower_bound(sorted.begin(), sorted.end(), voxel,
                                   [](const EdgeVoxel& e, uint64_t v) { return e.voxel < v; });
  return it != sorted.end() && it->voxel == voxel ? &*it : nullptr;
}

std::array<int16_t, 2> EncodeEdgeDirection(const std::array<double, 3>& n)
{
  const double l1 = std::abs(n[0]) + std::abs(n[1]) + std::abs(n[2]);
  double u = n[0] / l1, v = n[1] / l1;
  if (n[2] < 0.0)
  {
    const double pu = u, pv = v;
    u = (1.0 - std::abs(pv)) * (pu >= 0.0 ? 1.0 : -1.0);
    v = (1.0 - std::abs(pu)) * (pv >= 0.0 ? 1.0 : -1.0);
  }
  return { static_cast<int16_t>(std::lround(u * 32767.0)), static_cast<int16_t>(std::lround(v * 32767.0)) };
}

std::array<double, 3> DecodeEdgeDirection(const int16_t encoded[2])
{
  const double u = encoded[0] / 32767.0, v = encoded[1] / 32767.0;
  double x = u, y = v;
  const double z = 1.0 - std::abs(u) - std::abs(v);
  if (z < 0.0)
  {
    x = (1.0 - std::abs(v)) * (u >= 0.0 ? 1.0 : -1.0);
    y = (1.0 - std::abs(u)) * (v >= 0.0 ? 1.0 : -1.0);
  }
  const double length = std::sqrt(x * x + y * y + z * z);
  return { x / length, y / length, z / length };
}

} // namespace meshseg
