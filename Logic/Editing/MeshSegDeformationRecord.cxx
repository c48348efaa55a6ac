#include "MeshSegDeformationRecord.h"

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

} // namespace meshseg
