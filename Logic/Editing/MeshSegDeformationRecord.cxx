#include "MeshSegDeformationRecord.h"

#include "MeshSegFormat.h"

namespace meshseg {

DeformationSettings DeformationSettingsOf(const OperationRecord& record)
{
  DeformationSettings settings;
  settings.kernelSize = record.kernelSize;
  settings.method = DeformationMethodFromName(record.method);
  settings.attenuation = AttenuationFromName(record.attenuation);
  settings.stickyEdges = record.stickyEdges;
  settings.autoSmooth = record.autoSmooth;
  settings.keepResolution = record.keepResolution;
  return settings;
}

void RecordDeformationSettings(const DeformationSettings& settings, OperationRecord& record)
{
  record.method = DeformationMethodName(settings.method);
  record.attenuation = AttenuationName(settings.attenuation);
  record.kernelSize = settings.kernelSize;
  record.stickyEdges = settings.stickyEdges;
  record.autoSmooth = settings.autoSmooth;
  record.keepResolution = settings.keepResolution;
}

OperationRecord DragRecord(int axis, int index, const std::array<double, 3>& sliceNormal, const Vec3& press,
                           const Vec3& release, const DeformationFrame& frame, const std::optional<Vec3>& gradientDirection)
{
  OperationRecord record;
  record.kind = OperationKind::Deform;
  record.sliceAxis = axis;
  record.sliceIndex = index;
  record.press = PointOf(press);
  record.release = PointOf(release);
  record.center = PointOf(frame.centre);
  if (gradientDirection)
    record.gradientDirection = PointOf(*gradientDirection);
  RecordDeformationSettings(frame.settings, record);
  record.label = "Deform (" + record.method + ", k=" + Format("%g", frame.settings.kernelSize) + " mm) at " +
                 SliceOrientationName(sliceNormal) + " slice " + std::to_string(index);
  return record;
}

} // namespace meshseg
