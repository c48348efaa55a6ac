#pragma once
// The second way to grow a start from one click (MeshSegRegionGrowing.h): a geodesic active
// contour (Caselles, Kimmel and Sapiro; ITK's itk::GeodesicActiveContourLevelSetImageFilter)
// seeded at the click, as ITK-SNAP's snake is, in the same box.
//
// 1. The speed: the image's gradient magnitude (recursive Gaussian, sigma one voxel) through a
//    sigmoid that falls from 1 at the seed's gradient to 0 at the box's edges: beta halfway
//    between the seed neighbourhood's median gradient and the box's 90th percentile, alpha a sixth
//    of their difference (negative: a high gradient stops the front).
// 2. The front starts as a sphere of four voxels about the seed (phi = distance - radius; a
//    smaller one vanished under the curvature term) and moves with propagation 1, curvature 0.5
//    and advection 1 until it settles (RMS change 0.002) or for ten times as many iterations as
//    the box is voxels across (a front that meets no edge reaches the box's faces: a leak).
// 3. The region is phi < 0.
//
// In: the box (a crop of the image), the seed's index in it. Out: a labelmap of the box, 1 inside.

#include "MeshSegAlgorithmsExport.h"
#include "MeshSegImageForward.h"

#include <itkIndex.h>

namespace meshseg {

MESHSEGALGORITHMS_EXPORT FloatImage3Pointer GeodesicContourRegion(const FloatImage3& box, const itk::Index<3>& seed);

} // namespace meshseg
