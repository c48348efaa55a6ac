#include "MeshSegEdgeBox.h"

#include "MeshSegTransforms.h"

#include <itkImage.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace meshseg {

std::array<int64_t, 6> EdgeDetectionBox(const SurfaceMesh& mesh, const FloatImage3& image, double factor)
{
  if (mesh.n_vertices() == 0)
    throw std::invalid_argument("The mesh has no vertices");
  const Vec3 centre = MeshCentre(mesh), half = MeshExtent(mesh) * (0.5 * factor);
  double lower[3], upper[3];
  for (int d = 0; d < 3; ++d)
  {
    lower[d] = std::numeric_limits<double>::infinity();
    upper[d] = -lower[d];
  }
  for (int corner = 0; corner < 8; ++corner)
  {
    const Vec3 p = centre + Vec3(corner & 1 ? half[0] : -half[0], corner & 2 ? half[1] : -half[1],
                                 corner & 4 ? half[2] : -half[2]);
    itk::Point<double, 3> point;
    for (unsigned d = 0; d < 3; ++d)
      point[d] = p[d];
    itk::ContinuousIndex<double, 3> index;
    image.TransformPhysicalPointToContinuousIndex(point, index);
    for (int d = 0; d < 3; ++d)
    {
      lower[d] = std::min(lower[d], index[d]);
      upper[d] = std::max(upper[d], index[d]);
    }
  }
  const auto dimensions = image.GetLargestPossibleRegion().GetSize();
  std::array<int64_t, 6> box;
  for (int d = 0; d < 3; ++d)
  {
    const int64_t last = static_cast<int64_t>(dimensions[d]) - 1;
    box[2 * d] = std::max<int64_t>(0, static_cast<int64_t>(std::floor(lower[d])));
    box[2 * d + 1] = std::min<int64_t>(last, static_cast<int64_t>(std::ceil(upper[d])));
    if (box[2 * d] > box[2 * d + 1])
      throw std::invalid_argument("The mesh lies outside the volume: no edges can be detected around it");
  }
  return box;
}

bool EdgesNeedRecompute(const std::array<double, 3>& oldExtent, const std::array<double, 3>& oldCentre,
                        const SurfaceMesh& mesh, double ratio, double centreChange)
{
  Vec3 lower, upper;
  MeshBounds(mesh, lower, upper);
  const Vec3 extent = upper - lower, centre = (lower + upper) * 0.5;
  for (int d = 0; d < 3; ++d)
  {
    if (oldExtent[d] <= 0.0)
      return true;
    if (extent[d] / oldExtent[d] > ratio || std::abs(centre[d] - oldCentre[d]) / oldExtent[d] > centreChange)
      return true;
  }
  return false;
}

} // namespace meshseg
