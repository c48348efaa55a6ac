#pragma once
// Synthetic volumes for the edge tests: bright spheres on a dark background with Gaussian noise.

#include "MeshSegImageForward.h"

#include <itkImage.h>

#include <array>
#include <random>
#include <vector>

namespace meshseg::testing {

struct Ball
{
  std::array<double, 3> centre;
  double radius;
  double value = 500.0;
};

/// n^3 voxels of 1 mm centred on the origin; voxels inside a ball have its value (the last ball
/// that contains them), others 100, plus noise.
inline FloatImage3Pointer MakeBallsVolume(const std::vector<Ball>& balls, double noiseSigma, int n = 64, unsigned seed = 5)
{
  auto image = FloatImage3::New();
  FloatImage3::RegionType region;
  region.SetSize({ { static_cast<size_t>(n), static_cast<size_t>(n), static_cast<size_t>(n) } });
  image->SetRegions(region);
  const double origin[3] = { -0.5 * (n - 1), -0.5 * (n - 1), -0.5 * (n - 1) };
  image->SetOrigin(origin);
  image->Allocate();
  std::mt19937 random(seed);
  std::normal_distribution<double> noise(0.0, noiseSigma > 0.0 ? noiseSigma : 1.0);
  float* v = image->GetBufferPointer();
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
      {
        const double p[3] = { origin[0] + i, origin[1] + j, origin[2] + k };
        double value = 100.0;
        for (const Ball& b : balls)
        {
          const double dx = p[0] - b.centre[0], dy = p[1] - b.centre[1], dz = p[2] - b.centre[2];
          if (dx * dx + dy * dy + dz * dz < b.radius * b.radius)
            value = b.value;
        }
        *v++ = static_cast<float>(value + (noiseSigma > 0.0 ? noise(random) : 0.0));
      }
  return image;
}

} // namespace meshseg::testing
