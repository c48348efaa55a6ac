#pragma once
// 3D edge detection in a box of a volume (sec. 4.4), with the gradient direction of every edge
// voxel. Both detectors first smooth as ITK's DiscreteGaussianImageFilter does: variance sigma^2 in
// physical units (mm^2, so anisotropic voxels are smoothed alike in millimetres), kernel no wider
// than the thesis' kernel size (MaximumKernelWidth); the same values, computed on buffers reused
// from slab to slab (MeshSegEdgeFilters.h).
//
// - LoG / Marr-Hildreth (sec. 4.4.2): the Laplacian of the smoothed image (as ITK's
//   LaplacianImageFilter computes it, MeshSegEdgeFilters.h); a voxel
//   is an edge when the Laplacian changes sign towards a face neighbour, the voxel is the one of
//   the pair nearer to zero, and the jump across the pair is at least
//       zero_crossing_threshold * (intensity range) / sigma^2,
//   the thesis' threshold scaled by what a step of the whole intensity range gives (the range is
//   the 1st to 99th percentile of the box).
// - Canny (sec. 4.4.1): ITK's CannyEdgeDetectionImageFilter on the smoothed image (its own
//   smoothing off), upper threshold T1 and lower threshold T2 on the gradient magnitude
//   (intensity per voxel). Defaults: T1 = 0.3 * range / (sigma_voxels sqrt(2 pi)), the share of the
//   steepest gradient of a full-range step, and T2 = T1 / 2.
// - Edge-preserving pre-smoothing (the thesis' future work, sec. 7.2), off by default: ITK's
//   CurvatureAnisotropicDiffusionImageFilter before the Gaussian.
// The box is processed in slabs along k with overlapping margins, so memory stays bounded for a
// whole 512 x 512 x 414 volume; Canny's hysteresis therefore does not follow an edge across more
// than a margin into the next slab.

#include "MeshSegImageForward.h"
#include "MeshSegAlgorithmsExport.h"

#include <array>
#include <functional>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace meshseg {

struct EdgeDetectionSettings
{
  std::string method = "log"; ///< "log", "canny" or "auto" (noise estimate, sec. 4.4.3)
  int kernelSize = 7;         ///< voxels, odd, >= 3
  double sigma = 2.3;         ///< mm, > 0
  double zeroCrossingThreshold = 0.05;
  std::optional<double> cannyUpper, cannyLower; ///< T1 >= T2 > 0
  bool edgePreservingSmoothing = false;
  size_t slabVoxels = size_t(24) << 20; ///< voxels per slab, margins included
};

struct DetectedEdges
{
  std::string method;                         ///< "log" or "canny" (what "auto" chose)
  std::vector<uint64_t> voxels;               ///< linear indices in the volume, increasing
  std::vector<std::array<float, 3>> gradients; ///< unit gradient directions (LPS), per voxel
};

/// Throws std::invalid_argument for bad settings (sigma <= 0, kernel size < 3, T2 > T1, ...).
MESHSEGALGORITHMS_EXPORT void ValidateEdgeDetectionSettings(const EdgeDetectionSettings& settings);

/// Edges in the index box (i0, i1, j0, j1, k0, k1; inclusive) of the image. \p beforeSlab, when
/// given, is called before each slab with (slab, number of slabs): for progress, and an exception
/// thrown from it (a Cancel) ends the detection.
MESHSEGALGORITHMS_EXPORT DetectedEdges DetectEdges(const FloatImage3* image, const std::array<int64_t, 6>& box,
                                                   const EdgeDetectionSettings& settings,
                                                   const std::function<void(int slab, int slabs)>& beforeSlab = {});

} // namespace meshseg
