#pragma once
// Motion tracking between two time points of a 3D+T data set: where the anatomy under each vertex
// of a mesh that fits one item has moved to in another item. Beyond the thesis (sec. 7.2 asks for
// correspondences between the items' meshes): the correspondence is taken from the images, so a
// mesh segmented on one time point is carried to the others along the motion instead of copied.
//
// In:  the volume the mesh fits (fixed), the volume it is carried to (moving, same geometry), the
//      mesh, and the settings.
// Out: a displacement per vertex (mm, LPS): vertex v of the fixed item is at v + d(v) in the
//      moving one.
// How: ITK's DiffeomorphicDemonsRegistrationFilter (Vercauteren et al. 2009, symmetric (ESM)
//      forces) on the mesh's bounding box plus a margin, coarse to fine over three levels
//      (MultiResolutionPDEDeformableRegistration; a thick-slice axis is not coarsened), the field
//      smoothed each iteration by a Gaussian of the given standard deviation (mm, at least a
//      voxel), and each iteration's update by a Gaussian of a few voxels (ITK's fluid
//      regularisation: the demons' forces are noisy voxel by voxel, and on noisy frames with
//      thick slices the field otherwise follows the noise); both Gaussians are recursive (Deriche).
//      The field is the exponential of a smooth velocity field, so the map is one to
//      one; the mesh's triangles are straight, so the caller still checks the carried mesh for
//      self-intersections. The field is sampled at each vertex by linear interpolation. The two
//      items must show the same contrast (time points, not modalities).
//
// Measured (docs/evaluation.md, "4D propagation"; docs/fourd.md for the settings): on the real MRI
// warped by up to 2.5 mm the carried mesh keeps item 0's Dice on every item where a copy loses up
// to 0.06; on the 11 mm-slice ventricle phantom it is above the copy on every item.

#include "MeshSegAlgorithmsExport.h"
#include "MeshSegImageForward.h"
#include "MeshSegSurfaceMesh.h"

#include <atomic>
#include <vector>

namespace meshseg {

using Vec3 = OpenMesh::Vec3d;

struct MotionTrackingSettings
{
  int iterations = 40;         ///< demons iterations, 1 to 1000
  double smoothing = 2.5;      ///< mm, the field's Gaussian standard deviation, > 0
  double updateSmoothing = 4.0; ///< voxels, the Gaussian of each iteration's update, 0 (none) to 10
  double margin = 5.0;         ///< mm around the mesh's box that the registration sees, >= 0
};

/// Throws std::invalid_argument for settings out of range.
MESHSEGALGORITHMS_EXPORT void ValidateMotionTrackingSettings(const MotionTrackingSettings& settings);

/// The displacement of every vertex of \p mesh (which fits \p fixed) to the same anatomy in
/// \p moving. Throws std::invalid_argument when the two images differ in geometry or the mesh lies
/// outside them, and OperationCancelled (MeshSegErrors.h) once \p cancel is set (checked
/// every iteration).
MESHSEGALGORITHMS_EXPORT std::vector<Vec3> TrackVertices(const FloatImage3& fixed, const FloatImage3& moving,
                                                         const SurfaceMesh& mesh, const MotionTrackingSettings& settings,
                                                         const std::atomic<bool>* cancel = nullptr);

} // namespace meshseg
