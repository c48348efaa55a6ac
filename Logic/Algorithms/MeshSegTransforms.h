#pragma once
// Transformations of the whole mesh (sec. 4.7, figure 4.6) and their values from a mouse drag
// (sec. 5.4.2). The mesh centre is the centre of its bounding box, as for the edge-detection box
// (sec. 4.3) and the edge recompute criteria (sec. 4.15.1).

#include "MeshSegAlgorithmsExport.h"
#include "MeshSegSurfaceMesh.h"

namespace meshseg {

using Vec3 = OpenMesh::Vec3d;

/// The smallest and largest vertex coordinate per axis.
MESHSEGALGORITHMS_EXPORT void MeshBounds(const SurfaceMesh& mesh, Vec3& lower, Vec3& upper);
/// The centre of the bounds.
MESHSEGALGORITHMS_EXPORT Vec3 MeshCentre(const SurfaceMesh& mesh);
/// Maximal extent per axis (max - min of the vertex coordinates).
MESHSEGALGORITHMS_EXPORT Vec3 MeshExtent(const SurfaceMesh& mesh);

/// Every vertex moved by t (figure 4.6 a). Throws std::invalid_argument for non-finite values.
MESHSEGALGORITHMS_EXPORT void TranslateMesh(SurfaceMesh& mesh, const Vec3& translation);
/// Rotation by angle (degrees, right-handed) about an axis through centre (figure 4.6 c-e).
/// Throws std::invalid_argument for a zero axis or non-finite values.
MESHSEGALGORITHMS_EXPORT void RotateMesh(SurfaceMesh& mesh, const Vec3& axis, double angleDegrees, const Vec3& centre);
/// Uniform scaling about centre (figure 4.6 b). Throws std::invalid_argument unless factor > 0.
MESHSEGALGORITHMS_EXPORT void ScaleMesh(SurfaceMesh& mesh, double factor, const Vec3& centre);

/// Sec. 5.4.2 translation: current - press.
MESHSEGALGORITHMS_EXPORT Vec3 TranslationFromMouse(const Vec3& press, const Vec3& current);
/// Sec. 5.4.2 rotation about the view's normal: the angle (degrees, in [0, 180]) between
/// centre->press and centre->current projected onto the view plane; axis is the normal, signed so
/// that the turn is positive. Throws std::invalid_argument when either projection is a point.
MESHSEGALGORITHMS_EXPORT double RotationFromMouse(const Vec3& centre, const Vec3& press, const Vec3& current,
                                                  const Vec3& viewNormal, Vec3& axis);
/// Sec. 5.4.2 scaling: 1 + (the largest coordinate difference of current - press, with its sign)
/// / (the mesh's extent along that coordinate). Throws std::invalid_argument when that is <= 0.
MESHSEGALGORITHMS_EXPORT double ScaleFactorFromMouse(const Vec3& extent, const Vec3& press, const Vec3& current);

} // namespace meshseg
