#pragma once
// The settings a recorded deformation carries (sec. 4.15.2): method, attenuation, kernel size,
// Sticky Edges, the automatic smoothing and the resolution keeping, between the record's names and
// the deformation's settings. The recording, the replay and the propagation use these two.

#include "MeshSegDeformation.h"
#include "MeshSegLogicExport.h"
#include "MeshSegOperation.h"

namespace meshseg {

/// Throws std::invalid_argument for an unknown method or attenuation name.
MESHSEGLOGIC_EXPORT DeformationSettings DeformationSettingsOf(const OperationRecord& record);
MESHSEGLOGIC_EXPORT void RecordDeformationSettings(const DeformationSettings& settings, OperationRecord& record);

} // namespace meshseg
