#pragma once
// The settings a recorded deformation carries (sec. 4.15.2): method, attenuation, kernel size,
// Sticky Edges, the automatic smoothing and the resolution keeping, between the record's names and
// the deformation's settings. The recording, the replay and the propagation use these two. And
// the record of a drag, with the positions a replay needs.

#include "MeshSegDeformation.h"
#include "MeshSegLogicExport.h"
#include "MeshSegOperation.h"

#include <array>
#include <optional>

namespace meshseg {

/// Throws std::invalid_argument for an unknown method or attenuation name.
MESHSEGLOGIC_EXPORT DeformationSettings DeformationSettingsOf(const OperationRecord& record);
MESHSEGLOGIC_EXPORT void RecordDeformationSettings(const DeformationSettings& settings, OperationRecord& record);

/// A record's point as a vector, and back.
inline Vec3 VecOf(const OperationRecord::Point& p) { return Vec3(p[0], p[1], p[2]); }
inline OperationRecord::Point PointOf(const Vec3& v) { return { v[0], v[1], v[2] }; }

/// The record of a drag on slice (\p axis, \p index), whose normal in LPS is \p sliceNormal: the
/// press, the release (on the slice), the frame's centre (the cut point the press picked, where
/// the vector starts) and settings, the edge's gradient direction at the drop when there is one,
/// and its label ("Deform (simple, k=10 mm) at axial slice 12").
MESHSEGLOGIC_EXPORT OperationRecord DragRecord(int axis, int index, const std::array<double, 3>& sliceNormal,
                                               const Vec3& press, const Vec3& release, const DeformationFrame& frame,
                                               const std::optional<Vec3>& gradientDirection);

} // namespace meshseg
