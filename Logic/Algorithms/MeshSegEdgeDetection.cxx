#include "MeshSegEdgeDetection.h"

#include "MeshSegEdgeFilters.h"
#include "MeshSegNoiseEstimate.h"

#include <itkCurvatureAnisotropicDiffusionImageFilter.h>
#include <itkImage.h>
#include <itkRegionOfInterestImageFilter.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace meshseg {

namespace {

FloatImage3::RegionType RegionOf(int64_t i0, int64_t i1, int64_t j0, int64_t j1, int64_t k0, int64_t k1)
{
  FloatImage3::RegionType region;
  region.SetIndex({ { i0, j0, k0 } });
  region.SetSize({ { static_cast<size_t>(i1 - i0 + 1), static_cast<size_t>(j1 - j0 + 1), static_cast<size_t>(k1 - k0 + 1) } });
  return region;
}

/// The edge-preserving pre-smoothing (off by default): ITK's curvature anisotropic diffusion, in
/// place, on an image over the slab's values.
void DiffuseInPlace(std::vector<float>& values, const VoxelBlock& block)
{
  FloatImage3::Pointer slab = FloatImage3::New();
  FloatImage3::RegionType region;
  region.SetSize({ { static_cast<size_t>(block.size[0]), static_cast<size_t>(block.size[1]),
                     static_cast<size_t>(block.size[2]) } });
  slab->SetRegions(region);
  slab->SetSpacing(block.spacing.data());
  slab->GetPixelContainer()->SetImportPointer(values.data(), values.size(), false);
  auto diffusion = itk::CurvatureAnisotropicDiffusionImageFilter<FloatImage3, FloatImage3>::New();
  diffusion->SetInput(slab);
  diffusion->SetNumberOfIterations(5);
  diffusion->SetTimeStep(0.0625 * *std::min_element(block.spacing.begin(), block.spacing.end()));
  diffusion->SetConductanceParameter(3.0);
  diffusion->Update();
  const float* diffused = diffusion->GetOutput()->GetBufferPointer();
  std::copy(diffused, diffused + block.Count(), values.begin());
}

} // namespace

void ValidateEdgeDetectionSettings(const EdgeDetectionSettings& s)
{
  if (s.method != "log" && s.method != "canny" && s.method != "auto")
    throw std::invalid_argument("The edge method must be 'log', 'canny' or 'auto', got '" + s.method + "'");
  if (!(s.sigma > 0.0) || !std::isfinite(s.sigma))
    throw std::invalid_argument("sigma must be positive, got " + std::to_string(s.sigma));
  if (s.kernelSize < 3 || s.kernelSize > 99)
    throw std::invalid_argument("The kernel size must be in [3, 99] voxels, got " + std::to_string(s.kernelSize));
  if (!(s.zeroCrossingThreshold >= 0.0) || !std::isfinite(s.zeroCrossingThreshold))
    throw std::invalid_argument("The zero-crossing threshold must be >= 0");
  for (const auto& t : { s.cannyUpper, s.cannyLower })
    if (t && !(*t > 0.0 && std::isfinite(*t)))
      throw std::invalid_argument("The Canny thresholds must be positive");
  if (s.cannyUpper && s.cannyLower && *s.cannyLower > *s.cannyUpper)
    throw std::invalid_argument("The lower Canny threshold T2 must not exceed the upper T1");
  if (s.slabVoxels < 4096)
    throw std::invalid_argument("The slab size is too small");
}

DetectedEdges DetectEdges(const FloatImage3* image, const std::array<int64_t, 6>& box, const EdgeDetectionSettings& settings,
                          const std::function<void(int slab, int slabs)>& beforeSlab)
{
  ValidateEdgeDetectionSettings(settings);
  const auto size = image->GetLargestPossibleRegion().GetSize();
  for (int d = 0; d < 3; ++d)
    if (box[2 * d] < 0 || box[2 * d] > box[2 * d + 1] || box[2 * d + 1] >= static_cast<int64_t>(size[d]))
      throw std::invalid_argument("The edge box lies outside the volume");
  const auto spacing = image->GetSpacing();
  const auto& direction = image->GetDirection();

  // The box's intensity range scales the thresholds; the noise estimate picks the method. A box
  // that is the whole volume is read in place (a copy of 434 MB at 512 x 512 x 414).
  DetectedEdges edges;
  double range = 0.0;
  {
    const auto boxRegion = RegionOf(box[0], box[1], box[2], box[3], box[4], box[5]);
    FloatImage3::ConstPointer boxImage = image;
    if (boxRegion != image->GetLargestPossibleRegion())
    {
      auto boxFilter = itk::RegionOfInterestImageFilter<FloatImage3, FloatImage3>::New();
      boxFilter->SetInput(image);
      boxFilter->SetRegionOfInterest(boxRegion);
      boxFilter->Update();
      boxImage = boxFilter->GetOutput();
    }
    range = IntensityRange(boxImage);
    edges.method = settings.method == "auto" ? (EstimateNoise(boxImage) > NoisyVolumeThreshold ? "canny" : "log")
                                             : settings.method;
  } // the copy released before the slabs
  const bool laplacianOfGaussian = edges.method == "log";
  if (range <= 0.0)
    return edges; // a constant box has no edges

  const double minSpacing = std::min({ spacing[0], spacing[1], spacing[2] });
  const double sigmaVoxels = settings.sigma / minSpacing;
  const double zeroCrossingJump = settings.zeroCrossingThreshold * range / (settings.sigma * settings.sigma);
  const double upper = settings.cannyUpper ? *settings.cannyUpper : 0.3 * range / (sigmaVoxels * std::sqrt(2.0 * M_PI));
  const double lower = settings.cannyLower ? *settings.cannyLower : 0.5 * upper;

  // Smoothing (kernel / 2), the Laplacian, the neighbour test and the gradient each reach one step
  // further: with this margin a slab finds exactly the edges one pass over the box would.
  const int64_t margin = settings.kernelSize + 3;
  const int64_t sliceVoxels = (box[1] - box[0] + 1 + 2 * margin) * (box[3] - box[2] + 1 + 2 * margin);
  const int64_t slabSlices = std::max<int64_t>(1, static_cast<int64_t>(settings.slabVoxels) / sliceVoxels - 2 * margin);
  const int slabs = static_cast<int>((box[5] - box[4] + slabSlices) / slabSlices);
  std::vector<float> slabValues, smoothedValues, responseValues, scratch;
  for (int64_t k0 = box[4]; k0 <= box[5]; k0 += slabSlices)
  {
    if (beforeSlab)
      beforeSlab(static_cast<int>((k0 - box[4]) / slabSlices), slabs);
    const int64_t k1 = std::min(box[5], k0 + slabSlices - 1);
    // The slab with its margins, clipped to the volume.
    const int64_t r[6] = { std::max<int64_t>(0, box[0] - margin), std::min<int64_t>(size[0] - 1, box[1] + margin),
                           std::max<int64_t>(0, box[2] - margin), std::min<int64_t>(size[1] - 1, box[3] + margin),
                           std::max<int64_t>(0, k0 - margin),     std::min<int64_t>(size[2] - 1, k1 + margin) };
    // The slab copied into buffers kept from slab to slab (fresh images for every slab made the
    // wall time two and a half times the CPU time: page faults).
    const int64_t nx = r[1] - r[0] + 1, ny = r[3] - r[2] + 1, nz = r[5] - r[4] + 1;
    VoxelBlock block;
    block.size = { { nx, ny, nz } };
    block.spacing = { { spacing[0], spacing[1], spacing[2] } };
    slabValues.resize(static_cast<size_t>(block.Count()));
    for (int64_t k = 0; k < nz; ++k)
      for (int64_t j = 0; j < ny; ++j)
      {
        const float* row = image->GetBufferPointer() + ((r[4] + k) * static_cast<int64_t>(size[1]) + r[2] + j) * static_cast<int64_t>(size[0]) + r[0];
        std::copy(row, row + nx, slabValues.begin() + (k * ny + j) * nx);
      }
    if (settings.edgePreservingSmoothing)
      DiffuseInPlace(slabValues, block);
    smoothedValues.resize(slabValues.size());
    SmoothAsDiscreteGaussian(slabValues.data(), block, settings.sigma * settings.sigma, settings.kernelSize,
                             smoothedValues.data(), scratch);

    auto local = [&](int64_t i, int64_t j, int64_t k) { return ((k - r[4]) * ny + (j - r[2])) * nx + (i - r[0]); };
    responseValues.resize(slabValues.size()); // the Laplacian, or Canny's edge image
    if (laplacianOfGaussian)
      LaplacianAsITK(smoothedValues.data(), block, responseValues.data());
    else
      CannyAsITK(smoothedValues.data(), block, static_cast<float>(upper), static_cast<float>(lower), responseValues.data(),
                 scratch);
    const float* L = responseValues.data();
    const float* S = smoothedValues.data();
    const int64_t steps[3] = { 1, nx, nx * ny };
    const int64_t extents[3] = { nx, ny, nz };

    for (int64_t k = k0; k <= k1; ++k)
      for (int64_t j = box[2]; j <= box[3]; ++j)
        for (int64_t i = box[0]; i <= box[1]; ++i)
        {
          const int64_t v = local(i, j, k);
          const int64_t at[3] = { i - r[0], j - r[2], k - r[4] };
          bool edge = false;
          if (laplacianOfGaussian)
          {
            for (int d = 0; d < 3 && !edge; ++d)
              for (int side : { -1, 1 })
              {
                if (at[d] + side < 0 || at[d] + side >= extents[d])
                  continue;
                const int64_t n = v + side * steps[d];
                if (!((L[v] < 0.0f && L[n] > 0.0f) || (L[v] > 0.0f && L[n] < 0.0f)))
                  continue;
                if (std::abs(L[v] - L[n]) < zeroCrossingJump)
                  continue;
                const float a = std::abs(L[v]), b = std::abs(L[n]);
                if (a < b || (a == b && side > 0))
                {
                  edge = true;
                  break;
                }
              }
          }
          else
            edge = L[v] > 0.0f;
          if (!edge)
            continue;
          // Gradient of the smoothed image: central differences per index axis, in mm, then
          // turned into LPS by the direction matrix.
          double g[3];
          for (int d = 0; d < 3; ++d)
          {
            const int64_t minus = at[d] > 0 ? v - steps[d] : v, plus = at[d] + 1 < extents[d] ? v + steps[d] : v;
            const double h = (plus - minus) / steps[d] * spacing[d];
            g[d] = h > 0.0 ? (S[plus] - S[minus]) / h : 0.0;
          }
          std::array<float, 3> physical;
          double length = 0.0;
          for (int row = 0; row < 3; ++row)
          {
            double sum = 0.0;
            for (int c = 0; c < 3; ++c)
              sum += direction(row, c) * g[c];
            physical[row] = static_cast<float>(sum);
            length += sum * sum;
          }
          length = std::sqrt(length);
          if (length <= 0.0)
            continue; // no direction: not an edge anyone can snap to
          for (float& c : physical)
            c = static_cast<float>(c / length);
          edges.voxels.push_back(static_cast<uint64_t>((k * size[1] + j) * size[0] + i));
          edges.gradients.push_back(physical);
        }
  }
  return edges;
}

} // namespace meshseg
