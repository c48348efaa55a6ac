#include "MeshSegSliceDrag.h"

#include "MeshSegFormat.h"

#include <itkImage.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace meshseg {

void CheckDragArguments(const DeformationSettings& settings, const Vec3& press)
{
  if (!(settings.kernelSize > 0.0) || !std::isfinite(settings.kernelSize))
    throw std::invalid_argument("The kernel size must be positive, got " + std::to_string(settings.kernelSize));
  if (settings.autoSmooth &&
      (!(settings.smoothing.curvatureThreshold > 0.0) || !std::isfinite(settings.smoothing.curvatureThreshold) ||
       settings.smoothing.maxPasses < 1))
    throw std::invalid_argument("Automatic smoothing needs a positive curvature threshold and at least one pass");
  if (!IsFinite(press))
    throw std::invalid_argument("The press position must be finite");
}

int MovedSincePress(const SurfaceMesh& mesh, const DeformationFrame& frame)
{
  int moved = 0;
  for (size_t i = 0; i < frame.vertices.size(); ++i)
    moved += mesh.point(SurfaceMesh::VertexHandle(frame.vertices[i])) != frame.positions[i];
  return moved;
}

CutPoint PickCutPoint(const SliceCut& cut, const SlicePlane& plane, const Vec3& onPlane, double kernelSize, int axis,
                      int index)
{
  double distance = 0.0;
  const int nearest = cut.FindNearest(onPlane, &distance);
  const double tolerance = std::max(kernelSize, 2.0 * plane.pickSpacing);
  if (nearest < 0)
    throw std::invalid_argument("The mesh does not cross slice " + std::to_string(index) + " of axis " +
                                std::to_string(axis));
  if (distance > tolerance)
    throw std::invalid_argument(Format("The press is %.3g mm from the mesh outline; it must be within %.3g mm", distance,
                                       tolerance));
  return cut.points[nearest];
}

double DragReach(const Vec3& centre, const FloatImage3& image)
{
  const auto size = image.GetLargestPossibleRegion().GetSize();
  itk::ContinuousIndex<double, 3> first, last;
  first.Fill(0.0);
  for (unsigned d = 0; d < 3; ++d)
    last[d] = static_cast<double>(size[d]);
  itk::Point<double, 3> p, q;
  image.TransformContinuousIndexToPhysicalPoint(first, p);
  image.TransformContinuousIndexToPhysicalPoint(last, q);
  const Vec3 first3(p[0], p[1], p[2]), last3(q[0], q[1], q[2]);
  return (centre - 0.5 * (first3 + last3)).norm() + (last3 - first3).norm();
}

DragPress PressOnSlice(const SurfaceMesh& mesh, const FloatImage3& image, const SlicePlane& plane, SliceCutter& cutter,
                       int axis, int index, const Vec3& press, const DeformationSettings& settings,
                       DeformationAreaFinder& areaFinder)
{
  DragPress result;
  result.plane = plane;
  result.press = result.plane.Project(press);
  const CutPoint centre =
    PickCutPoint(cutter.Cut(result.plane.offset), result.plane, result.press, settings.kernelSize, axis, index);
  result.reach = DragReach(centre.position, image);
  result.frame = PrepareDeformation(mesh, centre, result.plane.normal, settings, areaFinder);
  return result;
}

Vec3 DropVector(const DragPress& press, const Vec3& release, Vec3& onPlane)
{
  if (!IsFinite(release))
    throw std::invalid_argument("The release position must be finite");
  onPlane = press.plane.Project(release);
  if (!IsFinite(onPlane))
    throw std::invalid_argument("The release position is too far away to be used");
  const Vec3 vector = onPlane - press.frame.centre;
  if (vector.norm() > press.reach)
    throw std::invalid_argument(Format("The drop is %.3g mm from the centre; a drag reaches at most %.3g mm (the "
                                       "distance to the volume's centre plus its diagonal)", vector.norm(), press.reach));
  return vector;
}

} // namespace meshseg
