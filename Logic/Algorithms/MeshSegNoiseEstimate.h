#pragma once
// Noise estimate of a volume (sec. 4.4.3, after Zambal): in every slice, the absolute grey-value
// difference of a voxel to its next neighbour, measured at 10 places horizontally and 10
// vertically; summed and normalised by the number of measurements and the volume's intensity
// range (the 1st to 99th percentile), so that it does not depend on the intensity unit.
// Used by the "auto" edge method: Canny on noisy volumes, LoG otherwise.

#include "MeshSegImageForward.h"
#include "MeshSegAlgorithmsExport.h"

namespace meshseg {

/// In [0, 1]-ish: 0 for a noise-free piecewise-constant volume.
MESHSEGALGORITHMS_EXPORT double EstimateNoise(const FloatImage3* image);

/// Intensity range of an image: the 99th minus the 1st percentile of (a sample of) its voxels.
MESHSEGALGORITHMS_EXPORT double IntensityRange(const FloatImage3* image);

/// Above this estimate the "auto" method chooses Canny.
constexpr double NoisyVolumeThreshold = 0.1;

} // namespace meshseg
