#include "MeshSegEdgeDetection.h"

#include "MeshSegNoiseEstimate.h"

#include <itkCannyEdgeDetectionImageFilter.h>
#include <itkCurvatureAnisotropicDiffusionImageFilter.h>
#include <itkDiscreteGaussianImageFilter.h>
#include <itkImage.h>
#include <itkLaplacianImageFilter.h>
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

FloatImage3::Pointer Smooth(FloatImage3* input, const EdgeDetectionSettings& settings)
{
  FloatImage3::Pointer source = input;
  if (settings.edgePreservingSmoothing)
  {
    auto diffusion = itk::CurvatureAnisotropicDiffusionImageFilter<FloatImage3, FloatImage3>::New();
    diffusion->SetInput(source);
    diffusion->SetNumberOfIterations(5);
    diffusion->SetTimeStep(0.0625 * *std::min_element(input->GetSpacing().Begin(), input->GetSpacing().End()));
    diffusion->SetConductanceParameter(3.0);
    diffusion->Update();
    source = diffusion->GetOutput();
    source->DisconnectPipeline();
  }
  auto gaussian = itk::DiscreteGaussianImageFilter<FloatImage3, FloatImage3>::New();
  gaussian->SetInput(source);
  gaussian->SetVariance(settings.sigma * settings.sigma);
  gaussian->SetMaximumKernelWidth(settings.kernelSize);
  gaussian->SetUseImageSpacing(true);
  // Truncating the kernel to the thesis' kernel size is intended; ITK warns about it every time.
  const bool warnings = itk::Object::GetGlobalWarningDisplay();
  itk::Object::SetGlobalWarningDisplay(false);
  gaussian->Update();
  itk::Object::SetGlobalWarningDisplay(warnings);
  FloatImage3::Pointer smoothed = gaussian->GetOutput();
  smoothed->DisconnectPipeline();
  return smoothed;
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

  // The box's intensity range scales the thresholds; the noise estimate picks the method.
  auto boxFilter = itk::RegionOfInterestImageFilter<FloatImage3, FloatImage3>::New();
  DetectedEdges edges;
  double range = 0.0;
  {
    boxFilter->SetInput(image);
    boxFilter->SetRegionOfInterest(RegionOf(box[0], box[1], box[2], box[3], box[4], box[5]));
    boxFilter->Update();
    FloatImage3::Pointer boxImage = boxFilter->GetOutput();
    range = IntensityRange(boxImage);
    edges.method = settings.method == "auto" ? (EstimateNoise(boxImage) > NoisyVolumeThreshold ? "canny" : "log")
                                             : settings.method;
    boxFilter = nullptr; // release the copy before the slabs
  }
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
  for (int64_t k0 = box[4]; k0 <= box[5]; k0 += slabSlices)
  {
    if (beforeSlab)
      beforeSlab(static_cast<int>((k0 - box[4]) / slabSlices), slabs);
    const int64_t k1 = std::min(box[5], k0 + slabSlices - 1);
    // The slab with its margins, clipped to the volume.
    const int64_t r[6] = { std::max<int64_t>(0, box[0] - margin), std::min<int64_t>(size[0] - 1, box[1] + margin),
                           std::max<int64_t>(0, box[2] - margin), std::min<int64_t>(size[1] - 1, box[3] + margin),
                           std::max<int64_t>(0, k0 - margin),     std::min<int64_t>(size[2] - 1, k1 + margin) };
    auto roi = itk::RegionOfInterestImageFilter<FloatImage3, FloatImage3>::New();
    roi->SetInput(image);
    roi->SetRegionOfInterest(RegionOf(r[0], r[1], r[2], r[3], r[4], r[5]));
    roi->Update();
    FloatImage3::Pointer slab = roi->GetOutput();
    slab->DisconnectPipeline();
    roi = nullptr;
    FloatImage3::Pointer smoothed = Smooth(slab, settings);
    slab = nullptr;

    const int64_t nx = r[1] - r[0] + 1, ny = r[3] - r[2] + 1, nz = r[5] - r[4] + 1;
    auto local = [&](int64_t i, int64_t j, int64_t k) { return ((k - r[4]) * ny + (j - r[2])) * nx + (i - r[0]); };
    FloatImage3::Pointer response; // Laplacian, or Canny's edge image
    if (edges.method == "log")
    {
      auto laplacian = itk::LaplacianImageFilter<FloatImage3, FloatImage3>::New();
      laplacian->SetInput(smoothed);
      laplacian->SetUseImageSpacing(true);
      laplacian->Update();
      response = laplacian->GetOutput();
    }
    else
    {
      auto canny = itk::CannyEdgeDetectionImageFilter<FloatImage3, FloatImage3>::New();
      canny->SetInput(smoothed);
      canny->SetVariance(0.0); // smoothed already, with the kernel size
      canny->SetUpperThreshold(static_cast<float>(upper));
      canny->SetLowerThreshold(static_cast<float>(lower));
      canny->Update();
      response = canny->GetOutput();
    }
    const float* L = response->GetBufferPointer();
    const float* S = smoothed->GetBufferPointer();
    const int64_t steps[3] = { 1, nx, nx * ny };
    const int64_t extents[3] = { nx, ny, nz };

    for (int64_t k = k0; k <= k1; ++k)
      for (int64_t j = box[2]; j <= box[3]; ++j)
        for (int64_t i = box[0]; i <= box[1]; ++i)
        {
          const int64_t v = local(i, j, k);
          const int64_t at[3] = { i - r[0], j - r[2], k - r[4] };
          bool edge = false;
          if (edges.method == "log")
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
