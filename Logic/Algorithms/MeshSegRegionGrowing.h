#pragma once
// A start grown from one click (beyond the thesis, whose start is a sphere, sec. 6.1.2; 3D
// Slicer's Grow from seeds is the anchor): the region of the image connected to the clicked voxel
// whose intensities are like the seed's, within a box around it.
//
// 1. The box: the voxels within `radius` mm of the seed along each index axis, clipped to the
//    image.
// 2. ITK's confidence-connected growing (itk::ConfidenceConnectedImageFilter): the seed's
//    neighbourhood gives a mean and a standard deviation; the voxels connected to the seed within
//    mean +- multiplier * deviation form the region; its own statistics give the next interval,
//    `iterations` times. Or a geodesic active contour from the click (MeshSegGeodesicContour.h).
// 3. The region's cavities filled (background not connected to the box's faces becomes inside),
//    so that noise inside a structure leaves no inner surface.
// 4. A region that reaches the box's faces (the image's border included: a region that fills a crop
//    cannot be told from a leak) has leaked into its surroundings, or the structure is
//    larger than the box. Without a radius the box grows (10, 20, 40 mm) until the region stays
//    inside it; a region that still reaches the faces, or one that reaches the faces of a box the
//    caller gave, is an error that says so.
//
// In:  an image, the seed (LPS, mm), settings. Out: a labelmap of the box (1 inside, 0 outside)
// with the image's geometry, for LabelmapToMesh (MeshSegLabelmapSurface.h).

#include "MeshSegAlgorithmsExport.h"
#include "MeshSegImageForward.h"
#include "MeshSegSurfaceMesh.h"

#include <cstddef>
#include <optional>
#include <string>

namespace meshseg {

enum class GrowingMethod
{
  ConfidenceConnected,   ///< step 2 above (the default)
  GeodesicActiveContour, ///< a snake from the click instead (MeshSegGeodesicContour.h)
};

/// "confidence" or "geodesic"; throws std::invalid_argument otherwise.
MESHSEGALGORITHMS_EXPORT GrowingMethod GrowingMethodFromName(const std::string& name);

struct RegionGrowingSettings
{
  GrowingMethod method = GrowingMethod::ConfidenceConnected;
  std::optional<double> radius; ///< mm, the box's half size; none: 10, 20, 40 mm until it holds the region
  double multiplier = 2.5;      ///< of the standard deviation (ITK's default)
  int iterations = 4;
  int neighbourhoodRadius = 1;  ///< voxels around the seed for the first statistics
};

struct GrownRegion
{
  FloatImage3Pointer labelmap; ///< the box: 1 inside, 0 outside
  size_t voxels = 0;
  double radius = 0.0;         ///< mm, of the box it was grown in
};

/// The smallest automatic box and the largest, mm.
constexpr double SmallestGrowingBox = 10.0, LargestGrowingBox = 40.0;

/// Throws std::invalid_argument for a seed outside the image, a radius or multiplier <= 0 or not
/// finite, iterations < 0, and std::runtime_error when the region leaks past its box (the message
/// names the box) or holds only the seed's neighbourhood.
MESHSEGALGORITHMS_EXPORT GrownRegion GrowRegion(const FloatImage3& image, const Vec3& seed,
                                                const RegionGrowingSettings& settings = {});

} // namespace meshseg
