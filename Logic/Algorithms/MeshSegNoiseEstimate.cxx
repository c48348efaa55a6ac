#include "MeshSegNoiseEstimate.h"

#include <itkImage.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace meshseg {

double IntensityRange(const FloatImage3* image)
{
  const size_t n = image->GetLargestPossibleRegion().GetNumberOfPixels();
  const size_t stride = std::max<size_t>(1, n / 1000000);
  std::vector<float> sample;
  sample.reserve(n / stride + 1);
  for (size_t v = 0; v < n; v += stride)
    sample.push_back(image->GetBufferPointer()[v]);
  const size_t low = sample.size() / 100, high = sample.size() - 1 - sample.size() / 100;
  std::nth_element(sample.begin(), sample.begin() + low, sample.end());
  const float p1 = sample[low];
  std::nth_element(sample.begin(), sample.begin() + high, sample.end());
  return static_cast<double>(sample[high]) - p1;
}

double EstimateNoise(const FloatImage3* image)
{
  const auto size = image->GetLargestPossibleRegion().GetSize();
  const float* voxels = image->GetBufferPointer();
  auto at = [&](size_t i, size_t j, size_t k) { return voxels[(k * size[1] + j) * size[0] + i]; };
  double sum = 0.0;
  size_t count = 0;
  for (size_t k = 0; k < size[2]; ++k)
    for (int s = 0; s < 10; ++s)
    {
      // Ten places spread over the slice, on a diagonal so that rows and columns differ.
      const size_t i = std::min(size[0] - 1, static_cast<size_t>((s + 0.5) / 10.0 * size[0]));
      const size_t j = std::min(size[1] - 1, static_cast<size_t>((s + 0.5) / 10.0 * size[1]));
      if (i + 1 < size[0])
      {
        sum += std::abs(at(i + 1, j, k) - at(i, j, k));
        ++count;
      }
      if (j + 1 < size[1])
      {
        sum += std::abs(at(i, j + 1, k) - at(i, j, k));
        ++count;
      }
    }
  const double range = IntensityRange(image);
  return count == 0 || range <= 0.0 ? 0.0 : sum / count / range;
}

} // namespace meshseg
