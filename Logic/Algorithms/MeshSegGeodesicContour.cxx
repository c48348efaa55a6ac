#include "MeshSegGeodesicContour.h"

#include <itkBinaryThresholdImageFilter.h>
#include <itkGeodesicActiveContourLevelSetImageFilter.h>
#include <itkGradientMagnitudeRecursiveGaussianImageFilter.h>
#include <itkImage.h>
#include <itkImageRegionIteratorWithIndex.h>
#include <itkSigmoidImageFilter.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace meshseg {

namespace {
constexpr double SeedRadiusVoxels = 4.0;
constexpr double EdgePercentile = 0.9;
constexpr unsigned IterationsPerVoxel = 10; // of the box's largest size: time to cross it several times
} // namespace

FloatImage3Pointer GeodesicContourRegion(const FloatImage3& box, const itk::Index<3>& seed)
{
  const auto spacing = box.GetSpacing();
  const double voxel = std::min({ spacing[0], spacing[1], spacing[2] });
  auto gradient = itk::GradientMagnitudeRecursiveGaussianImageFilter<FloatImage3, FloatImage3>::New();
  gradient->SetInput(&box);
  gradient->SetSigma(voxel);
  gradient->Update();
  const FloatImage3* magnitude = gradient->GetOutput();

  // The sigmoid's parameters from the seed's neighbourhood and the box.
  const auto region = box.GetLargestPossibleRegion();
  std::vector<float> all(magnitude->GetBufferPointer(), magnitude->GetBufferPointer() + region.GetNumberOfPixels());
  std::vector<float> nearSeed;
  for (itk::ImageRegionConstIteratorWithIndex<FloatImage3> it(magnitude, region); !it.IsAtEnd(); ++it)
  {
    bool inside = true;
    for (unsigned a = 0; a < 3; ++a)
      inside = inside && std::abs(it.GetIndex()[a] - seed[a]) <= 2;
    if (inside)
      nearSeed.push_back(it.Get());
  }
  std::nth_element(nearSeed.begin(), nearSeed.begin() + nearSeed.size() / 2, nearSeed.end());
  const auto edgeRank = all.begin() + static_cast<std::ptrdiff_t>(EdgePercentile * (all.size() - 1));
  std::nth_element(all.begin(), edgeRank, all.end());
  const double seedGradient = nearSeed[nearSeed.size() / 2], edgeGradient = *edgeRank;
  auto sigmoid = itk::SigmoidImageFilter<FloatImage3, FloatImage3>::New();
  sigmoid->SetInput(magnitude);
  sigmoid->SetOutputMinimum(0.0f);
  sigmoid->SetOutputMaximum(1.0f);
  sigmoid->SetBeta(0.5 * (seedGradient + edgeGradient));
  sigmoid->SetAlpha(-std::max(1e-6, (edgeGradient - seedGradient) / 6.0));

  // The front: a sphere of two voxels about the seed.
  auto initial = FloatImage3::New();
  initial->CopyInformation(&box);
  initial->SetRegions(region);
  initial->Allocate();
  FloatImage3::PointType centre;
  box.TransformIndexToPhysicalPoint(seed, centre);
  for (itk::ImageRegionIteratorWithIndex<FloatImage3> it(initial, region); !it.IsAtEnd(); ++it)
  {
    FloatImage3::PointType p;
    initial->TransformIndexToPhysicalPoint(it.GetIndex(), p);
    it.Set(static_cast<float>(p.EuclideanDistanceTo(centre) - SeedRadiusVoxels * voxel));
  }

  auto contour = itk::GeodesicActiveContourLevelSetImageFilter<FloatImage3, FloatImage3>::New();
  contour->SetInput(initial);
  contour->SetFeatureImage(sigmoid->GetOutput());
  contour->SetPropagationScaling(1.0);
  contour->SetCurvatureScaling(0.5);
  contour->SetAdvectionScaling(1.0);
  contour->SetMaximumRMSError(0.002);
  const auto size = region.GetSize();
  contour->SetNumberOfIterations(static_cast<unsigned>(IterationsPerVoxel * std::max({ size[0], size[1], size[2] })));
  auto inside = itk::BinaryThresholdImageFilter<FloatImage3, FloatImage3>::New();
  inside->SetInput(contour->GetOutput());
  inside->SetLowerThreshold(-1e30f);
  inside->SetUpperThreshold(0.0f);
  inside->SetInsideValue(1.0f);
  inside->SetOutsideValue(0.0f);
  inside->Update();
  FloatImage3Pointer result = inside->GetOutput();
  result->DisconnectPipeline();
  return result;
}

} // namespace meshseg
