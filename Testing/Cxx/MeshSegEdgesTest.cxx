// Edges: both detectors find a sphere's surface, the noise estimate orders volumes by noise, the
// classification separates touching structures, the box follows sec. 4.3, bad settings throw.
#include "MeshSegEdgeBox.h"
#include "MeshSegEdgeClassification.h"
#include "MeshSegEdgeDetection.h"
#include "MeshSegEdgeFilters.h"
#include "MeshSegEdgesTestUtilities.h"
#include "MeshSegIcosphere.h"
#include "MeshSegNodeAdapters.h"
#include "MeshSegNoiseEstimate.h"
#include "vtkMRMLEdgeMapNode.h"
#include "vtkMRMLMeshSegVolumeNode.h"

#include <gtest/gtest.h>
#include <itkCannyEdgeDetectionImageFilter.h>
#include <itkDiscreteGaussianImageFilter.h>
#include <itkImageRegionIteratorWithIndex.h>
#include <itkLaplacianImageFilter.h>
#include <vtkNew.h>

#include <algorithm>
#include <map>
#include <numeric>
#include <random>
#include <set>

using namespace meshseg;
using meshseg::testing::Ball;
using meshseg::testing::MakeBallsVolume;

namespace {

const std::array<int64_t, 6> WholeBox{ 0, 63, 0, 63, 0, 63 };

std::array<double, 3> VoxelCentre(uint64_t voxel, int n = 64)
{
  const double o = -0.5 * (n - 1);
  return { o + voxel % n, o + (voxel / n) % n, o + voxel / (n * n) };
}

double FractionNearSphere(const DetectedEdges& edges, const Ball& ball, double tolerance)
{
  size_t near = 0;
  for (uint64_t v : edges.voxels)
  {
    const auto p = VoxelCentre(v);
    const double r = std::hypot(p[0] - ball.centre[0], p[1] - ball.centre[1], p[2] - ball.centre[2]);
    near += std::abs(r - ball.radius) <= tolerance;
  }
  return static_cast<double>(near) / edges.voxels.size();
}

} // namespace

class EdgeDetector : public ::testing::TestWithParam<std::string>
{
};

TEST_P(EdgeDetector, FindsASphereWithinOneVoxel)
{
  const Ball ball{ { 0.3, -0.2, 0.1 }, 15.0 };
  const auto image = MakeBallsVolume({ ball }, 10.0);
  EdgeDetectionSettings settings;
  settings.method = GetParam();
  const DetectedEdges edges = DetectEdges(image, WholeBox, settings);
  EXPECT_EQ(edges.method, GetParam());
  // About one voxel per mm^2 of the sphere's 2827 mm^2.
  EXPECT_GT(edges.voxels.size(), 2000u);
  EXPECT_LT(edges.voxels.size(), 12000u);
  const double fraction = FractionNearSphere(edges, ball, 1.0);
  RecordProperty("fraction_within_one_voxel", std::to_string(fraction));
  EXPECT_GE(fraction, 0.95) << GetParam();
  // Gradients point into the bright sphere.
  size_t inwards = 0;
  for (size_t e = 0; e < edges.voxels.size(); ++e)
  {
    const auto p = VoxelCentre(edges.voxels[e]);
    const double radial[3] = { p[0] - ball.centre[0], p[1] - ball.centre[1], p[2] - ball.centre[2] };
    inwards += edges.gradients[e][0] * radial[0] + edges.gradients[e][1] * radial[1] + edges.gradients[e][2] * radial[2] < 0.0;
  }
  EXPECT_GE(static_cast<double>(inwards) / edges.voxels.size(), 0.95);
}

INSTANTIATE_TEST_SUITE_P(Both, EdgeDetector, ::testing::Values("log", "canny"));

TEST(MeshSegEdges, BufferFiltersGiveITKsGaussianLaplacianAndCannyBitForBit)
{
  // An anisotropic block, a bright ball with noise, so that every boundary row and every rounding
  // shows and Canny has an edge to find.
  FloatImage3::Pointer image = FloatImage3::New();
  FloatImage3::RegionType region;
  region.SetSize({ { 23, 17, 11 } });
  image->SetRegions(region);
  const double spacing[3] = { 0.7, 0.9, 1.3 };
  image->SetSpacing(spacing);
  image->Allocate();
  std::mt19937 random(9);
  std::normal_distribution<float> noise(0.0f, 10.0f);
  for (itk::ImageRegionIteratorWithIndex<FloatImage3> it(image, region); !it.IsAtEnd(); ++it)
  {
    const auto index = it.GetIndex();
    const double x = 0.7 * (index[0] - 11.0), y = 0.9 * (index[1] - 8.0), z = 1.3 * (index[2] - 5.0);
    it.Set((x * x + y * y + z * z < 25.0 ? 300.0f : 100.0f) + noise(random));
  }
  VoxelBlock block;
  block.size = { { 23, 17, 11 } };
  block.spacing = { { 0.7, 0.9, 1.3 } };
  for (const auto& [sigma, width] : { std::pair<double, int>{ 2.3, 7 }, { 0.8, 3 }, { 1.5, 9 } })
  {
    auto gaussian = itk::DiscreteGaussianImageFilter<FloatImage3, FloatImage3>::New();
    gaussian->SetInput(image);
    gaussian->SetVariance(sigma * sigma);
    gaussian->SetMaximumKernelWidth(width);
    gaussian->SetUseImageSpacing(true);
    const bool warnings = itk::Object::GetGlobalWarningDisplay();
    itk::Object::SetGlobalWarningDisplay(false);
    gaussian->Update();
    itk::Object::SetGlobalWarningDisplay(warnings);
    auto laplacian = itk::LaplacianImageFilter<FloatImage3, FloatImage3>::New();
    laplacian->SetInput(gaussian->GetOutput());
    laplacian->SetUseImageSpacing(true);
    laplacian->Update();

    std::vector<float> smoothed(static_cast<size_t>(block.Count())), response(smoothed.size()), scratch;
    SmoothAsDiscreteGaussian(image->GetBufferPointer(), block, sigma * sigma, width, smoothed.data(), scratch);
    LaplacianAsITK(smoothed.data(), block, response.data());
    const float* itkSmoothed = gaussian->GetOutput()->GetBufferPointer();
    const float* itkLaplacian = laplacian->GetOutput()->GetBufferPointer();
    for (size_t v = 0; v < smoothed.size(); ++v)
    {
      ASSERT_EQ(smoothed[v], itkSmoothed[v]) << "voxel " << v << ", sigma " << sigma;
      ASSERT_EQ(response[v], itkLaplacian[v]) << "voxel " << v << ", sigma " << sigma;
    }
    // Canny on the smoothed image, at thresholds that keep some edges and drop others.
    for (const auto& [upper, lower] : { std::pair<float, float>{ 28.0f, 14.0f }, { 20.0f, 5.0f }, { 24.0f, 24.0f } })
    {
      auto canny = itk::CannyEdgeDetectionImageFilter<FloatImage3, FloatImage3>::New();
      canny->SetInput(gaussian->GetOutput());
      canny->SetVariance(0.0);
      canny->SetUpperThreshold(upper);
      canny->SetLowerThreshold(lower);
      canny->Update();
      std::vector<float> edges(smoothed.size());
      CannyAsITK(smoothed.data(), block, upper, lower, edges.data(), scratch);
      const float* itkEdges = canny->GetOutput()->GetBufferPointer();
      size_t count = 0;
      for (size_t v = 0; v < edges.size(); ++v)
      {
        ASSERT_EQ(edges[v], itkEdges[v]) << "voxel " << v << ", sigma " << sigma << ", thresholds " << upper;
        count += edges[v] > 0.0f;
      }
      EXPECT_GT(count, 0u) << "sigma " << sigma << ", thresholds " << upper;
      EXPECT_LT(count, edges.size() / 2) << "sigma " << sigma << ", thresholds " << upper;
    }
  }
}

TEST(MeshSegEdges, NoiseEstimateOrdersVolumesByNoise)
{
  const Ball ball{ { 0.0, 0.0, 0.0 }, 15.0 };
  const double clean = EstimateNoise(MakeBallsVolume({ ball }, 0.0));
  const double some = EstimateNoise(MakeBallsVolume({ ball }, 10.0));
  const double much = EstimateNoise(MakeBallsVolume({ ball }, 60.0));
  EXPECT_LT(clean, some);
  EXPECT_LT(some, much);
  EXPECT_LT(some, NoisyVolumeThreshold);
  EXPECT_GT(much, NoisyVolumeThreshold);
  EdgeDetectionSettings settings;
  settings.method = "auto";
  EXPECT_EQ(DetectEdges(MakeBallsVolume({ ball }, 10.0), WholeBox, settings).method, "log");
  EXPECT_EQ(DetectEdges(MakeBallsVolume({ ball }, 60.0), WholeBox, settings).method, "canny");
}

TEST(MeshSegEdges, ClassificationSeparatesTouchingStructures)
{
  // Two bright balls 2 mm apart: their facing sides lie within each other's 5 x 5 x 5
  // neighbourhood but their gradients point opposite ways.
  const Ball left{ { -11.0, 0.0, 0.0 }, 10.0 }, right{ { 11.0, 0.0, 0.0 }, 10.0 };
  const auto image = MakeBallsVolume({ left, right }, 5.0);
  const DetectedEdges edges = DetectEdges(image, WholeBox, EdgeDetectionSettings());
  const std::vector<uint32_t> classes = ClassifyEdges(edges, { 64, 64, 64 });
  std::map<uint32_t, size_t> leftClasses, rightClasses;
  for (size_t e = 0; e < edges.voxels.size(); ++e)
    (VoxelCentre(edges.voxels[e])[0] < 0.0 ? leftClasses : rightClasses)[classes[e]]++;
  for (const auto& [c, count] : leftClasses)
    EXPECT_EQ(rightClasses.count(c), 0u) << "class " << c << " spans both balls";
  // Each ball is mostly one class.
  auto largest = [](const std::map<uint32_t, size_t>& m) {
    size_t best = 0, total = 0;
    for (const auto& [c, count] : m)
    {
      best = std::max(best, count);
      total += count;
    }
    return static_cast<double>(best) / total;
  };
  EXPECT_GT(largest(leftClasses), 0.8);
  EXPECT_GT(largest(rightClasses), 0.8);

  // The partition does not depend on the order of the voxels.
  DetectedEdges shuffled;
  std::vector<size_t> order(edges.voxels.size());
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), std::mt19937(3));
  for (size_t i : order)
  {
    shuffled.voxels.push_back(edges.voxels[i]);
    shuffled.gradients.push_back(edges.gradients[i]);
  }
  const std::vector<uint32_t> again = ClassifyEdges(shuffled, { 64, 64, 64 });
  std::map<uint32_t, uint32_t> mapping, reverse;
  for (size_t k = 0; k < order.size(); ++k)
  {
    const uint32_t a = classes[order[k]], b = again[k];
    EXPECT_EQ(mapping.emplace(a, b).first->second, b);
    EXPECT_EQ(reverse.emplace(b, a).first->second, a);
  }
}

TEST(MeshSegEdges, BoxIsOneAndAHalfTimesTheMeshClippedToTheVolume)
{
  const auto image = MakeBallsVolume({}, 0.0);
  vtkNew<vtkMRMLMeshSegVolumeNode> volume;
  volume->SetImage(image);
  // A 20 mm sphere at the origin: the box spans +-15 mm, indices 31.5 -+ 15.
  const auto box = EdgeDetectionBox(MakeIcosphere({ 0, 0, 0 }, 10.0, 3), volume);
  EXPECT_EQ(box[0], 16);
  EXPECT_EQ(box[1], 47);
  const auto clipped = EdgeDetectionBox(MakeIcosphere({ 30, 0, 0 }, 10.0, 3), volume);
  EXPECT_EQ(clipped[1], 63);
  EXPECT_THROW(EdgeDetectionBox(MakeIcosphere({ 500, 0, 0 }, 10.0, 3), volume), std::invalid_argument);
  // Recompute criteria (table 6.3): extent ratio 1.2, centre change 0.1.
  const SurfaceMesh sphere = MakeIcosphere({ 0, 0, 0 }, 10.0, 3);
  const std::array<double, 3> extent{ 20, 20, 20 }, centre{ 0, 0, 0 };
  EXPECT_FALSE(EdgesNeedRecompute(extent, centre, sphere));
  EXPECT_TRUE(EdgesNeedRecompute(extent, centre, MakeIcosphere({ 0, 0, 0 }, 12.5, 3)));
  EXPECT_TRUE(EdgesNeedRecompute(extent, centre, MakeIcosphere({ 0, 2.5, 0 }, 10.0, 3)));
  EXPECT_FALSE(EdgesNeedRecompute(extent, centre, MakeIcosphere({ 0, 1.5, 0 }, 10.0, 3)));
}

TEST(MeshSegEdges, BadSettingsThrow)
{
  const auto image = MakeBallsVolume({}, 0.0, 16);
  const std::array<int64_t, 6> box{ 0, 15, 0, 15, 0, 15 };
  EdgeDetectionSettings s;
  s.sigma = 0.0;
  EXPECT_THROW(DetectEdges(image, box, s), std::invalid_argument);
  s = EdgeDetectionSettings();
  s.kernelSize = 1;
  EXPECT_THROW(DetectEdges(image, box, s), std::invalid_argument);
  s = EdgeDetectionSettings();
  s.method = "canny";
  s.cannyUpper = 10.0;
  s.cannyLower = 20.0;
  EXPECT_THROW(DetectEdges(image, box, s), std::invalid_argument) << "T2 > T1";
  s = EdgeDetectionSettings();
  s.method = "sobel";
  EXPECT_THROW(DetectEdges(image, box, s), std::invalid_argument);
  EXPECT_THROW(DetectEdges(image, { 0, 16, 0, 15, 0, 15 }, EdgeDetectionSettings()), std::invalid_argument);
}

TEST(MeshSegEdges, SlabsGiveTheSameEdgesAsOnePass)
{
  const auto image = MakeBallsVolume({ { { 0.3, -0.2, 0.1 }, 15.0 } }, 10.0);
  EdgeDetectionSettings whole, slabs;
  slabs.slabVoxels = 64 * 64 * 20; // a few slices per slab
  EXPECT_EQ(DetectEdges(image, WholeBox, whole).voxels, DetectEdges(image, WholeBox, slabs).voxels);
}

TEST(vtkMRMLEdgeMapNode, DirectionsSurviveTheirSixteenBitEncoding)
{
  std::mt19937 random(1);
  std::normal_distribution<double> gauss;
  for (int i = 0; i < 1000; ++i)
  {
    std::array<double, 3> n{ gauss(random), gauss(random), gauss(random) };
    const double l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (double& c : n)
      c /= l;
    const auto code = EncodeEdgeDirection(n);
    const int16_t raw[2] = { code[0], code[1] };
    const auto back = DecodeEdgeDirection(raw);
    EXPECT_GT(n[0] * back[0] + n[1] * back[1] + n[2] * back[2], std::cos(0.01));
  }
}

TEST(MeshSegEdges, EdgePreservingPreSmoothingOnANoisyPhantom)
{
  // The thesis' future work (sec. 7.2): measured here, reported in docs/edges.md.
  const Ball ball{ { 0.3, -0.2, 0.1 }, 15.0 };
  const auto noisy = MakeBallsVolume({ ball }, 60.0);
  for (const std::string method : { "log", "canny" })
  {
    EdgeDetectionSettings plain, preserving;
    plain.method = preserving.method = method;
    preserving.edgePreservingSmoothing = true;
    const DetectedEdges a = DetectEdges(noisy, WholeBox, plain), b = DetectEdges(noisy, WholeBox, preserving);
    const double fa = FractionNearSphere(a, ball, 1.0), fb = FractionNearSphere(b, ball, 1.0);
    RecordProperty(method + "_plain", std::to_string(fa) + " of " + std::to_string(a.voxels.size()));
    RecordProperty(method + "_preserving", std::to_string(fb) + " of " + std::to_string(b.voxels.size()));
    EXPECT_GT(a.voxels.size(), 1000u);
    EXPECT_GT(b.voxels.size(), 1000u);
    EXPECT_NE(a.voxels, b.voxels) << "the option changes what is found";
    if (method == "log")
      EXPECT_GT(fb, fa) << "measured: pre-smoothing makes LoG's edges more precise on this phantom";
  }
}
