#pragma once
// A drag in a slice view (sec. 5.4.3): the press picks the cut point nearest to it as the
// deformation centre (within the pick tolerance max(k, 2 in-plane voxels)) and finds the
// deformation area there; each move is the deformation from the centre to the release projected
// onto the slice, recomputed from the mesh as it was at the press.

#include "MeshSegAlgorithmsExport.h"
#include "MeshSegDeformation.h"
#include "MeshSegImageForward.h"
#include "MeshSegSliceCut.h"
#include "MeshSegSlicePlane.h"

namespace meshseg {

/// Throws std::invalid_argument for a kernel size that is not positive and finite, automatic
/// smoothing without a positive curvature threshold or a pass, or a press that is not finite.
MESHSEGALGORITHMS_EXPORT void CheckDragArguments(const DeformationSettings& settings, const Vec3& press);

/// The cut point nearest to \p onPlane on slice (axis, index); throws std::invalid_argument when
/// the mesh does not cross the slice or the point is beyond the pick tolerance.
MESHSEGALGORITHMS_EXPORT CutPoint PickCutPoint(const SliceCut& cut, const SlicePlane& plane, const Vec3& onPlane,
                                               double kernelSize, int axis, int index);

/// The longest drag accepted from \p centre: its distance to the image's centre plus the image's
/// diagonal (anything farther is outside every slice view, and a huge vector would only overflow
/// the later stages). Costs nothing in the mesh's size (the mesh's extent, used before, was a tenth
/// of a press at 1.3 M triangles).
MESHSEGALGORITHMS_EXPORT double DragReach(const Vec3& centre, const FloatImage3& image);

struct DragPress
{
  SlicePlane plane;
  Vec3 press;   ///< projected onto the slice
  double reach = 0.0;
  DeformationFrame frame; ///< the centre, the area and its positions at the press
};
/// The press on slice (axis, index) of \p image, with its \p plane (PlaneOfSlice) and the mesh's
/// \p cutter for it. Throws as PickCutPoint does.
MESHSEGALGORITHMS_EXPORT DragPress PressOnSlice(const SurfaceMesh& mesh, const FloatImage3& image, const SlicePlane& plane,
                                                SliceCutter& cutter, int axis, int index, const Vec3& press,
                                                const DeformationSettings& settings, DeformationAreaFinder& areaFinder);

/// How many of the area's vertices are away from where they were at the press (0: the drop
/// changed nothing, and is no operation).
MESHSEGALGORITHMS_EXPORT int MovedSincePress(const SurfaceMesh& mesh, const DeformationFrame& frame);

/// The deformation vector of a release (sec. 5.4.3: from the centre to the release projected onto
/// the slice); throws std::invalid_argument for a release that is not finite or beyond the reach.
/// \p onPlane receives the projected release.
MESHSEGALGORITHMS_EXPORT Vec3 DropVector(const DragPress& press, const Vec3& release, Vec3& onPlane);

} // namespace meshseg
