#pragma once
// The edge detection's filters (sec. 4.4) on plain buffers: the Gaussian smoothing, the Laplacian
// (4.4.2) and Canny's edges (4.4.1) with the same results, bit for bit, as ITK's
// DiscreteGaussianImageFilter, LaplacianImageFilter and CannyEdgeDetectionImageFilter compute
// them (ITK's own operators' kernels, the same arithmetic in the same order and precision, the
// zero-flux boundary), but as passes over rows and planes on ITK's threads, into buffers the
// caller reuses from slab to slab. Measured at 512 x 512 x 414 voxels (docs/performance.md): ITK's
// neighbourhood iterators were most of the 21 s of BM_EdgesLoG/whole and of the 37 s of
// BM_EdgesCanny/whole, and the slabs' images allocated afresh much of the rest.

#include "MeshSegAlgorithmsExport.h"

#include <array>
#include <cstdint>
#include <vector>

namespace meshseg {

/// A block of voxels, i fastest.
struct VoxelBlock
{
  std::array<int64_t, 3> size{ { 0, 0, 0 } };
  std::array<double, 3> spacing{ { 1.0, 1.0, 1.0 } };
  int64_t Count() const { return size[0] * size[1] * size[2]; }
};

/// DiscreteGaussianImageFilter with UseImageSpacing on: \p variance in mm^2, kernels of at most
/// \p maximumKernelWidth voxels, maximum error 0.01; the passes along k, j, then i. \p in and
/// \p out hold block.Count() values and may not overlap; \p scratch is resized as needed.
MESHSEGALGORITHMS_EXPORT void SmoothAsDiscreteGaussian(const float* in, const VoxelBlock& block, double variance,
                                                       int maximumKernelWidth, float* out, std::vector<float>& scratch);

/// LaplacianImageFilter with UseImageSpacing on.
MESHSEGALGORITHMS_EXPORT void LaplacianAsITK(const float* in, const VoxelBlock& block, float* out);

/// CannyEdgeDetectionImageFilter with variance 0 (an image smoothed already) and these thresholds:
/// 1 at the edges, 0 elsewhere. The directional second derivative along the gradient, its zero
/// crossings where the third is not positive, times the gradient's magnitude, then hysteresis:
/// the voxels above \p lower 26-connected to one above \p upper. \p scratch is resized as needed.
MESHSEGALGORITHMS_EXPORT void CannyAsITK(const float* in, const VoxelBlock& block, float upper, float lower, float* out,
                                         std::vector<float>& scratch);

} // namespace meshseg
