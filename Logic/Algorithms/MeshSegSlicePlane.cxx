#include "MeshSegSlicePlane.h"

#include <itkImage.h>

#include <algorithm>
#include <stdexcept>
#include <string>

namespace meshseg {

SlicePlane PlaneOfSlice(const FloatImage3& image, int axis, int index)
{
  if (axis < 0 || axis > 2)
    throw std::out_of_range("The slice axis must be 0, 1 or 2, got " + std::to_string(axis));
  const auto dimensions = image.GetLargestPossibleRegion().GetSize();
  if (index < 0 || index >= static_cast<int>(dimensions[axis]))
    throw std::out_of_range("Slice index " + std::to_string(index) + " is out of range [0, " +
                            std::to_string(dimensions[axis] - 1) + "] along axis " + std::to_string(axis));
  const auto& direction = image.GetDirection();
  const auto& spacing = image.GetSpacing();
  SlicePlane plane;
  plane.normal = OpenMesh::Vec3d(direction(0, axis), direction(1, axis), direction(2, axis)).normalized();
  itk::ContinuousIndex<double, 3> ijk;
  ijk.Fill(0.0);
  ijk[axis] = index;
  itk::Point<double, 3> point;
  image.TransformContinuousIndexToPhysicalPoint(ijk, point);
  plane.offset = plane.normal | OpenMesh::Vec3d(point[0], point[1], point[2]);
  plane.binWidth = spacing[axis];
  plane.pickSpacing = std::min(spacing[(axis + 1) % 3], spacing[(axis + 2) % 3]);
  return plane;
}

} // namespace meshseg
