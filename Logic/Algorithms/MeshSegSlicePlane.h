#pragma once
// The plane of a slice view (sec. 5.4.3): slice (axis, index) of a volume is the plane through the
// centres of that slice's voxels, its normal the volume's direction along the axis.

#include "MeshSegAlgorithmsExport.h"
#include "MeshSegImageForward.h"
#include "MeshSegSurfaceMesh.h"

namespace meshseg {

struct SlicePlane
{
  OpenMesh::Vec3d normal;
  double offset = 0.0;      ///< normal . p for the points p of the plane
  double binWidth = 0.0;    ///< the spacing along the axis (the cutter's bins)
  double pickSpacing = 0.0; ///< the smallest in-plane voxel spacing
  /// p projected onto the plane along the normal.
  OpenMesh::Vec3d Project(const OpenMesh::Vec3d& p) const { return p - this->normal * ((this->normal | p) - this->offset); }
};

/// Throws std::out_of_range for an axis other than 0 to 2 or an index beyond the volume.
MESHSEGALGORITHMS_EXPORT SlicePlane PlaneOfSlice(const FloatImage3& image, int axis, int index);

} // namespace meshseg
