// Track Mesh (MeshSegMotionTracking.h): a mesh carried along the image motion between time points.
// The displacement of a blob that moved (also across three thick slices), the beating
// ventricle's contraction followed closer than a copy, identical results on one and two threads,
// one undo step, a Cancel that changes nothing, and the refusals (a multimodal set, bad settings
// and items).
#include "MeshSegIcosphere.h"
#include "MeshSegMeshInvariants.h"
#include "MeshSegMotionTracking.h"
#include "MeshSegNodeAdapters.h"
#include "MeshSegPhantoms.h"
#include "MeshSegSelfIntersection.h"
#include "MeshSegSurfaceDistance.h"
#include "MeshSegTransforms.h"
#include "vtkMRMLMeshNode.h"
#include "vtkMRMLMeshSegVolumeNode.h"
#include "vtkMRMLVolumeSequenceNode.h"
#include "vtkMeshSegScene.h"
#include "vtkSlicerMeshSegmentationLogic.h"

#include <gtest/gtest.h>
#include <itkImage.h>
#include <itkImageRegionIteratorWithIndex.h>
#include <vtkNew.h>

#include <cmath>

using namespace meshseg;

namespace {

/// A 1 mm grid of 48^3 voxels centred on the origin with a ball of radius 10 mm at \p centre,
/// its edge a smooth sigmoid 1 mm wide (what a scanner's blur gives); or \p slices slices of
/// \p thickness mm along k.
FloatImage3::Pointer BallImage(const Vec3& centre, unsigned slices = 48, double thickness = 1.0)
{
  auto image = FloatImage3::New();
  FloatImage3::SizeType size;
  size.Fill(48);
  size[2] = slices;
  image->SetRegions(FloatImage3::RegionType(size));
  FloatImage3::PointType origin;
  origin.Fill(-23.5);
  origin[2] = -0.5 * (slices - 1) * thickness;
  image->SetOrigin(origin);
  FloatImage3::SpacingType spacing;
  spacing.Fill(1.0);
  spacing[2] = thickness;
  image->SetSpacing(spacing);
  image->Allocate();
  for (itk::ImageRegionIteratorWithIndex<FloatImage3> it(image, image->GetLargestPossibleRegion()); !it.IsAtEnd(); ++it)
  {
    FloatImage3::PointType p;
    image->TransformIndexToPhysicalPoint(it.GetIndex(), p);
    const double r = (Vec3(p[0], p[1], p[2]) - centre).norm();
    it.Set(static_cast<float>(100.0 / (1.0 + std::exp(r - 10.0))));
  }
  return image;
}

vtkSmartPointer<vtkMRMLMeshSegVolumeNode> Volume(const FloatImage3::Pointer& image)
{
  auto volume = vtkSmartPointer<vtkMRMLMeshSegVolumeNode>::New();
  volume->SetImage(image);
  return volume;
}

vtkSmartPointer<vtkMRMLMeshSegVolumeNode> Ball(const Vec3& centre) { return Volume(BallImage(centre)); }

std::vector<Vec3> Points(const vtkMRMLMeshNode* node)
{
  std::vector<Vec3> points;
  for (const auto vh : node->GetMesh().vertices())
    points.push_back(node->GetMesh().point(vh));
  return points;
}

/// The beating ventricle over \p items time points, active on item 0 with item 0's true cavity
/// surface as its mesh (every other item gets a copy of it).
struct CineFixture
{
  explicit CineFixture(int items)
  {
    phantom = MakeBeatingVentriclePhantom(items);
    sequence = AddPhantomSequence(scene, phantom);
    const SurfaceMesh& cavity = phantom.frames[0].structures[0].surface;
    const Vec3 centre = MeshCentre(cavity), extent = MeshExtent(cavity);
    // A sphere of the cavity's in-plane size: Track Mesh carries whatever mesh it is given.
    mesh = AddIcosphere(scene, { centre[0], centre[1], centre[2] }, 0.45 * std::min(extent[0], extent[1]), 4, "cavity");
    logic->SetScene(scene);
    logic->SetActive(mesh, sequence, 0);
  }

  Phantom phantom;
  vtkNew<vtkMeshSegScene> scene;
  vtkMRMLVolumeSequenceNode* sequence = nullptr;
  vtkNew<vtkSlicerMeshSegmentationLogic> logic;
  vtkMRMLMeshNode* mesh = nullptr;
};

} // namespace

TEST(MeshSegMotionTracking, TheVerticesFollowABallThatMoved)
{
  const Vec3 shift(2.0, -1.5, 1.0);
  const auto before = Ball(Vec3(0, 0, 0)), after = Ball(shift);
  const SurfaceMesh mesh = MakeIcosphere({ 0, 0, 0 }, 10.0, 3);
  const std::vector<Vec3> moved = TrackVertices(*before, *after, mesh, {});
  ASSERT_EQ(moved.size(), mesh.n_vertices());
  Vec3 mean(0, 0, 0);
  for (const Vec3& d : moved)
    mean += d / static_cast<double>(moved.size());
  EXPECT_NEAR(mean[0], shift[0], 0.3);
  EXPECT_NEAR(mean[1], shift[1], 0.3);
  EXPECT_NEAR(mean[2], shift[2], 0.3);
  // Where nothing moved, nothing does.
  double largest = 0.0;
  for (const Vec3& d : TrackVertices(*before, *before, mesh, {}))
    largest = std::max(largest, d.norm());
  EXPECT_LT(largest, 1e-3);
}

TEST(MeshSegMotionTracking, AVolumeOfThreeThickSlicesIsTracked)
{
  // Three 8 mm slices: fewer than the four voxels the recursive Gaussian needs along an axis, so
  // ITK's own smoothing operator smooths there; the in-plane motion is still found.
  const Vec3 shift(2.0, -1.5, 0.0);
  const auto before = Volume(BallImage(Vec3(0, 0, 0), 3, 8.0)), after = Volume(BallImage(shift, 3, 8.0));
  const SurfaceMesh mesh = MakeIcosphere({ 0, 0, 0 }, 10.0, 3);
  const std::vector<Vec3> moved = TrackVertices(*before, *after, mesh, {});
  Vec3 mean(0, 0, 0);
  for (const Vec3& d : moved)
    mean += d / static_cast<double>(moved.size());
  EXPECT_NEAR(mean[0], shift[0], 0.5);
  EXPECT_NEAR(mean[1], shift[1], 0.5);
  EXPECT_NEAR(mean[2], 0.0, 0.5);
}

TEST(MeshSegMotionTracking, SettingsAndGeometryAreChecked)
{
  const auto image = Ball(Vec3(0, 0, 0));
  const SurfaceMesh mesh = MakeIcosphere({ 0, 0, 0 }, 10.0, 2);
  MotionTrackingSettings bad;
  bad.iterations = 0;
  EXPECT_THROW(TrackVertices(*image, *image, mesh, bad), std::invalid_argument);
  bad = {};
  bad.smoothing = NAN;
  EXPECT_THROW(TrackVertices(*image, *image, mesh, bad), std::invalid_argument);
  bad = {};
  bad.margin = -1.0;
  EXPECT_THROW(TrackVertices(*image, *image, mesh, bad), std::invalid_argument);
  for (double updateSmoothing : { -1.0, 10.5, double(NAN) })
  {
    bad = {};
    bad.updateSmoothing = updateSmoothing;
    EXPECT_THROW(TrackVertices(*image, *image, mesh, bad), std::invalid_argument) << updateSmoothing;
  }
  auto otherImage = BallImage(Vec3(0, 0, 0));
  auto spacing = otherImage->GetSpacing();
  spacing[2] = 2.0;
  otherImage->SetSpacing(spacing);
  const auto other = Volume(otherImage);
  EXPECT_THROW(TrackVertices(*image, *other, mesh, {}), std::invalid_argument) << "another geometry";
  EXPECT_THROW(TrackVertices(*image, *image, MakeIcosphere({ 500, 0, 0 }, 5.0, 2), {}), std::invalid_argument)
    << "a mesh outside the volume";
}

TEST(MeshSegMotionTracking, TrackMeshFollowsTheContractionCloserThanACopy)
{
  CineFixture f(8); // item 4 is end-systole: the cavity 25% narrower
  const auto start = Points(f.mesh);
  const size_t steps = f.logic->GetHistoryLabels().size();
  const auto result = f.logic->TrackMesh();
  EXPECT_EQ(result.items, (std::vector<int>{ 1, 2, 3, 4, 5, 6, 7 }));
  EXPECT_EQ(f.logic->GetHistoryLabels().size(), steps + 1);
  EXPECT_EQ(f.logic->GetHistoryLabels().back(), result.label);
  for (int item = 1; item < 8; ++item)
  {
    const SurfaceMesh& tracked = f.logic->MeshOf(item)->GetMesh();
    EXPECT_EQ(MeshInvariantViolation(tracked, true), "") << "item " << item;
    EXPECT_EQ(CountSelfIntersections(tracked), 0u) << "item " << item;
    const SurfaceMesh& truth = f.phantom.frames[static_cast<size_t>(item)].structures[0].surface;
    const SurfaceMesh& truth0 = f.phantom.frames[0].structures[0].surface;
    // The sphere sits inside item 0's cavity; a copy keeps its distance to item 0's wall, the
    // tracked mesh should keep it to this item's: compare how much each changed that distance.
    const double start0 = MeasureSurfaceDistance(f.mesh->GetMesh(), truth0).mean;
    const double copyError = std::abs(MeasureSurfaceDistance(f.mesh->GetMesh(), truth).mean - start0);
    const double trackedError = std::abs(MeasureSurfaceDistance(tracked, truth).mean - start0);
    if (item >= 2 && item <= 6) // the items that moved more than a voxel
      EXPECT_LT(trackedError, 0.5 * copyError) << "item " << item;
  }
  f.logic->Undo();
  for (int item = 1; item < 8; ++item)
    EXPECT_EQ(Points(f.logic->MeshOf(item)), start) << "item " << item << ": one undo step restores the copy";
}

TEST(MeshSegMotionTracking, OneAndTwoThreadsGiveIdenticalMeshes)
{
  CineFixture one(6), two(6);
  one.logic->TrackMesh({}, {}, 1);
  two.logic->TrackMesh({}, {}, 2);
  for (int item = 1; item < 6; ++item)
    EXPECT_EQ(Points(one.logic->MeshOf(item)), Points(two.logic->MeshOf(item))) << "item " << item;
}

TEST(MeshSegMotionTracking, ACancelLeavesEveryTargetAsItWas)
{
  CineFixture f(6);
  const auto start = Points(f.mesh);
  const size_t steps = f.logic->GetHistoryLabels().size();
  f.logic->SetStageCallback([](const std::string& stage) {
    if (stage == "tracking")
      throw std::runtime_error("Cancelled");
  });
  EXPECT_THROW(f.logic->TrackMesh(), std::runtime_error);
  f.logic->SetStageCallback({});
  for (int item = 1; item < 6; ++item)
    EXPECT_EQ(Points(f.logic->MeshOf(item)), start) << "item " << item;
  EXPECT_EQ(f.logic->GetHistoryLabels().size(), steps);
}

TEST(MeshSegMotionTracking, BadArgumentsAndMultimodalSetsAreRefused)
{
  CineFixture f(4);
  EXPECT_THROW(f.logic->TrackMesh({ 0 }), std::invalid_argument) << "the active item";
  EXPECT_THROW(f.logic->TrackMesh({ 2, 2 }), std::invalid_argument);
  EXPECT_THROW(f.logic->TrackMesh({ 9 }), std::out_of_range);
  EXPECT_THROW(f.logic->TrackMesh({}, {}, -1), std::invalid_argument);
  MotionTrackingSettings bad;
  bad.iterations = 5000;
  EXPECT_THROW(f.logic->TrackMesh({}, bad), std::invalid_argument);

  vtkNew<vtkMeshSegScene> scene;
  const Phantom multimodal = MakeMultiModalPhantom();
  vtkMRMLVolumeSequenceNode* modalities = AddPhantomSequence(scene, multimodal);
  const Vec3 centre = MeshCentre(multimodal.frames[0].structures[0].surface);
  vtkMRMLMeshNode* mesh = AddIcosphere(scene, { centre[0], centre[1], centre[2] }, 5.0, 3, "mesh");
  vtkNew<vtkSlicerMeshSegmentationLogic> logic;
  logic->SetScene(scene);
  logic->SetActive(mesh, modalities, 0);
  EXPECT_THROW(logic->TrackMesh(), std::invalid_argument) << "modalities do not move";
}
