#include "MeshSegLogicReplay.h"

#include "MeshSegDeformationRecord.h"
#include "vtkSlicerMeshSegmentationLogic.h"

namespace meshseg {

namespace {

std::optional<Vec3> OptionalVecOf(const std::optional<OperationRecord::Point>& p)
{
  return p ? std::optional<Vec3>(VecOf(*p)) : std::nullopt;
}

} // namespace

std::string LogicReplay::Deform(const OperationRecord& r)
{
  return this->Logic.Deform(r.sliceAxis, r.sliceIndex, VecOf(r.press.value()), VecOf(r.release.value()),
                            DeformationSettingsOf(r))
    .label;
}

std::string LogicReplay::Translate(const Point& vector) { return this->Logic.Translate(VecOf(vector)); }

std::string LogicReplay::Rotate(const Point& axis, double angleDegrees, const std::optional<Point>& centre)
{
  return this->Logic.Rotate(VecOf(axis), angleDegrees, OptionalVecOf(centre));
}

std::string LogicReplay::Scale(double factor, const std::optional<Point>& centre)
{
  return this->Logic.Scale(factor, OptionalVecOf(centre));
}

std::string LogicReplay::Smooth(const std::string& method, int iterations, const std::vector<int>& vertices)
{
  return this->Logic.Smooth(SmoothingMethodFromName(method), iterations, vertices).label;
}

std::string LogicReplay::Subdivide(const std::vector<int>& faces, bool uniform)
{
  return this->Logic.Subdivide(faces, uniform).label;
}

std::string LogicReplay::Decimate(double threshold) { return this->Logic.Decimate(threshold).label; }

std::string LogicReplay::Interpolate(int vertex, const std::vector<int>& samplingVertices)
{
  return this->Logic.Interpolate(vertex, samplingVertices).label;
}

std::string LogicReplay::DeformToOutline(const OperationRecord& r)
{
  std::vector<Vec3> points;
  for (const OperationRecord::Point& p : r.outline)
    points.push_back(VecOf(p));
  return this->Logic
    .DeformToOutline(r.sliceAxis, r.sliceIndex, points, r.closed, r.kernelSize, AttenuationFromName(r.attenuation), r.strength)
    .label;
}

} // namespace meshseg
