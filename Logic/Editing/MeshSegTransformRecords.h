#pragma once
// The transformations of the whole mesh (sec. 4.7) as operations: the record with its numbers and
// label (sec. 4.15.2), and the function that applies it; from numbers, or from a mouse drag
// (sec. 5.4.2: the mouse positions are part of the record).

#include "MeshSegLogicExport.h"
#include "MeshSegOperation.h"
#include "MeshSegSurfaceMesh.h"

#include <functional>
#include <string>

namespace meshseg {

using Vec3 = OpenMesh::Vec3d;

struct MeshTransformation
{
  OperationRecord record;
  /// Validates its numbers (MeshSegTransforms.h) before it moves anything.
  std::function<void(SurfaceMesh&)> apply;
};

MESHSEGLOGIC_EXPORT MeshTransformation Translation(const Vec3& vector);
MESHSEGLOGIC_EXPORT MeshTransformation Rotation(const Vec3& axis, double angleDegrees, const Vec3& centre);
MESHSEGLOGIC_EXPORT MeshTransformation Scaling(double factor, const Vec3& centre);
/// Mode "translate", "rotate" or "scale" (else std::invalid_argument), for a mesh whose bounding
/// box had \p centre and \p extent at the press; \p viewNormal is the axis of a rotation.
MESHSEGLOGIC_EXPORT MeshTransformation TransformationFromMouse(const std::string& mode, const Vec3& centre,
                                                               const Vec3& extent, const Vec3& press,
                                                               const Vec3& current, const Vec3& viewNormal);

} // namespace meshseg
