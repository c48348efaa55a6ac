// The tools of fewer interactions (MeshSegKernelSize.h, MeshSegRegionGrowing.h,
// MeshSegOutlineDeformation.h) and the facade's operations on them: the automatic kernel follows
// the mesh's size, a region grown from a click becomes a valid start mesh, and an outline drawn
// on a slice moves the cut onto it as one undo step.

#include "MeshSegIcosphere.h"
#include "MeshSegKernelSize.h"
#include "MeshSegLabelmapSurface.h"
#include "MeshSegLogicTestUtilities.h"
#include "MeshSegMeshInvariants.h"
#include "MeshSegOutlineDeformation.h"
#include "MeshSegRegionGrowing.h"
#include "MeshSegSelfIntersection.h"
#include "MeshSegSliceCut.h"
#include "vtkMRMLMeshNode.h"
#include "vtkMRMLMeshSegVolumeNode.h"

#include <itkImage.h>
#include <itkImageRegionIteratorWithIndex.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace meshseg;
using meshseg::testing::LogicFixture;

namespace {

/// The smallest distance from p to the polyline's segments (closed).
double DistanceToPolyline(const Vec3& p, const std::vector<Vec3>& line)
{
  double best = 1e300;
  for (size_t i = 0; i < line.size(); ++i)
  {
    const Vec3 a = line[i], b = line[(i + 1) % line.size()];
    const double t = std::clamp(((p - a) | (b - a)) / (b - a).sqrnorm(), 0.0, 1.0);
    best = std::min(best, (a + (b - a) * t - p).norm());
  }
  return best;
}

std::vector<Vec3> Ellipse(double a, double b, double z, int points)
{
  std::vector<Vec3> line;
  for (int i = 0; i < points; ++i)
    line.emplace_back(a * std::cos(2.0 * M_PI * i / points), b * std::sin(2.0 * M_PI * i / points), z);
  return line;
}

/// A 64^3 image of 1 mm voxels centred on the origin: a ball of radius 10 mm at 100 in noise of
/// standard deviation 5 around 20 (a bright structure, as contrast-enhanced CT shows one).
FloatImage3Pointer BallImage(double radius = 10.0)
{
  auto image = FloatImage3::New();
  FloatImage3::RegionType region;
  region.SetSize({ { 64, 64, 64 } });
  image->SetRegions(region);
  const double origin[3] = { -31.5, -31.5, -31.5 };
  image->SetOrigin(origin);
  image->Allocate();
  std::mt19937 random(7);
  std::normal_distribution<float> noise(0.0f, 5.0f);
  for (itk::ImageRegionIteratorWithIndex<FloatImage3> it(image, region); !it.IsAtEnd(); ++it)
  {
    FloatImage3::PointType p;
    image->TransformIndexToPhysicalPoint(it.GetIndex(), p);
    const double r = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    it.Set((r <= radius ? 100.0f : 20.0f) + noise(random));
  }
  return image;
}

} // namespace

TEST(MeshSegKernelSize, FollowsTheMeshsThicknessScaleAndTheDrag)
{
  const SurfaceMesh sphere = MakeIcosphere({ 0.0, 0.0, 0.0 }, 10.0, 4);
  const MeshSizeScale size = MeasureMeshSizeScale(sphere);
  EXPECT_NEAR(size.thickness, 10.0, 0.1) << "3V/A of a sphere is its radius";
  EXPECT_NEAR(AutoKernelSize(sphere), 0.5 * size.thickness, 1e-9) << "no drag: half R";
  EXPECT_NEAR(AutoKernelSize(sphere, 2.0), 5.0, 1e-9) << "2.5 times the drag";
  EXPECT_NEAR(AutoKernelSize(sphere, 0.1), 0.35 * size.thickness, 1e-9) << "at least 0.35 R";
  EXPECT_NEAR(AutoKernelSize(sphere, 50.0), size.thickness, 1e-9) << "at most R";
  EXPECT_NEAR(AutoOutlineKernelSize(sphere, 50.0), 2.0 * size.thickness, 1e-9) << "an outline reaches 2 R";
  EXPECT_NEAR(AutoOutlineKernelSize(sphere, 6.0), 12.0, 1e-9) << "twice the outline's move";

  // A flat box 40 x 40 x 4 mm (an icosphere squashed): R follows its thickness, not its extent.
  SurfaceMesh slab = sphere;
  for (const auto vh : slab.vertices())
  {
    const Vec3 p = slab.point(vh);
    slab.set_point(vh, Vec3(2.0 * p[0], 2.0 * p[1], 0.2 * p[2]));
  }
  EXPECT_LT(MeasureMeshSizeScale(slab).thickness, 4.0);
  EXPECT_GT(MeasureMeshSizeScale(slab).thickness, 2.0);

  // A tiny kernel is never below three edges; a mesh that encloses nothing has no kernel.
  const SurfaceMesh coarse = MakeIcosphere({ 0.0, 0.0, 0.0 }, 10.0, 1);
  EXPECT_GE(AutoKernelSize(coarse, 0.0), 3.0 * MeasureMeshSizeScale(coarse).medianEdge - 1e-9);
  SurfaceMesh flipped;
  for (const auto vh : sphere.vertices())
    flipped.add_vertex(sphere.point(vh));
  for (const auto fh : sphere.faces())
  {
    std::vector<SurfaceMesh::VertexHandle> corners(sphere.cfv_begin(fh), sphere.cfv_end(fh));
    flipped.add_face(corners[0], corners[2], corners[1]);
  }
  EXPECT_THROW(MeasureMeshSizeScale(flipped), std::invalid_argument) << "inside out";
  EXPECT_THROW(MeasureMeshSizeScale(SurfaceMesh()), std::invalid_argument) << "no faces";
  EXPECT_THROW(AutoKernelSize(sphere, -1.0), std::invalid_argument);
  EXPECT_THROW(AutoKernelSize(sphere, std::nan("")), std::invalid_argument);
}

TEST(MeshSegRegionGrowing, GrowsTheBrightBallFromItsCentreAndRefusesALeak)
{
  const FloatImage3Pointer image = BallImage();
  const GrownRegion region = GrowRegion(*image, Vec3(1.0, -2.0, 0.5));
  // The ball holds 4/3 pi 10^3 = 4189 voxels of 1 mm^3.
  EXPECT_NEAR(static_cast<double>(region.voxels), 4189.0, 0.05 * 4189.0);
  EXPECT_EQ(region.radius, SmallestGrowingBox * 2.0) << "10 mm holds only the ball's inside: the box grew once";
  const LabelmapSurface surface = LabelmapToMesh(*region.labelmap, 1.0);
  EXPECT_EQ(MeshInvariantViolation(surface.mesh, true), "");
  EXPECT_EQ(CountSelfIntersections(surface.mesh), 0u);
  EXPECT_NEAR(MeasureMeshSizeScale(surface.mesh).thickness, 10.0, 1.0);

  // From the noise outside, the region fills every box: a leak, said as one.
  try
  {
    GrowRegion(*image, Vec3(-25.0, -25.0, -25.0));
    ADD_FAILURE() << "a region that leaks was accepted";
  }
  catch (const std::runtime_error& error)
  {
    EXPECT_NE(std::string(error.what()).find("leaks past its box"), std::string::npos) << error.what();
  }
  RegionGrowingSettings small;
  small.radius = 5.0;
  EXPECT_THROW(GrowRegion(*image, Vec3(0.0, 0.0, 0.0), small), std::runtime_error) << "the ball is larger than the box";
  EXPECT_THROW(GrowRegion(*image, Vec3(100.0, 0.0, 0.0)), std::invalid_argument) << "outside the image";
  EXPECT_THROW(GrowRegion(*image, Vec3(std::nan(""), 0.0, 0.0)), std::invalid_argument);
  small.radius = -1.0;
  EXPECT_THROW(GrowRegion(*image, Vec3(0.0, 0.0, 0.0), small), std::invalid_argument);
}

TEST(MeshSegRegionGrowing, AGeodesicContourFromTheClickStopsAtTheBallsEdge)
{
  const FloatImage3Pointer image = BallImage();
  RegionGrowingSettings settings;
  settings.method = GrowingMethod::GeodesicActiveContour;
  const GrownRegion region = GrowRegion(*image, Vec3(1.0, -2.0, 0.5), settings);
  EXPECT_NEAR(static_cast<double>(region.voxels), 4189.0, 0.1 * 4189.0);
  EXPECT_EQ(MeshInvariantViolation(LabelmapToMesh(*region.labelmap, 1.0).mesh, true), "");
  EXPECT_EQ(GrowingMethodFromName("geodesic"), GrowingMethod::GeodesicActiveContour);
  EXPECT_THROW(GrowingMethodFromName("watershed"), std::invalid_argument);
}

TEST(MeshSegRegionGrowing, FillsTheCavitiesOfTheRegion)
{
  // A dark core of radius 4 mm inside the ball: the region is the whole ball, no inner surface.
  const FloatImage3Pointer image = BallImage();
  for (itk::ImageRegionIteratorWithIndex<FloatImage3> it(image, image->GetLargestPossibleRegion()); !it.IsAtEnd(); ++it)
  {
    FloatImage3::PointType p;
    image->TransformIndexToPhysicalPoint(it.GetIndex(), p);
    if (std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]) < 4.0)
      it.Set(20.0f);
  }
  const GrownRegion region = GrowRegion(*image, Vec3(7.0, 0.0, 0.0));
  EXPECT_NEAR(static_cast<double>(region.voxels), 4189.0, 0.05 * 4189.0);
  EXPECT_EQ(LabelmapToMesh(*region.labelmap, 1.0).components, 1);
}

TEST(MeshSegOutlineDeformation, TheCutFollowsAClosedOutlineAndTheRestOfTheMeshStaysValid)
{
  const SurfaceMesh sphere = MakeIcosphere({ 0.0, 0.0, 0.0 }, 20.0, 4);
  const SlicePlane plane{ Vec3(0.0, 0.0, 1.0), 0.5, 1.0, 1.0 };
  SliceCutter cutter(sphere, plane.normal, plane.binWidth);
  const SliceCut cut = cutter.Cut(plane.offset);
  const std::vector<Vec3> ellipse = Ellipse(24.0, 17.0, 0.5, 48);
  const OutlineMatch match = MatchOutline(cut, plane, ellipse, true);
  EXPECT_EQ(match.matched, static_cast<int>(cut.points.size()));
  EXPECT_NEAR(match.largestMove, 4.0, 0.5);
  DeformationAreaFinder finder;
  OutlineSpreadSettings settings;
  settings.kernelSize = 10.0;
  const OutlineField field = SpreadOutlineMotion(sphere, cut, match, settings, finder);
  EXPECT_GT(field.constrained, 0);
  SurfaceMesh moved = sphere;
  for (size_t i = 0; i < field.vertices.size(); ++i)
  {
    const SurfaceMesh::VertexHandle vh(field.vertices[i]);
    moved.set_point(vh, moved.point(vh) + field.displacements[i]);
    // Beyond the kernel from the slice nothing moves.
    EXPECT_LT(std::abs(sphere.point(vh)[2] - plane.offset), settings.kernelSize + 2.0);
  }
  SliceCutter after(moved, plane.normal, plane.binWidth);
  const SliceCut cutAfter = after.Cut(plane.offset);
  ASSERT_EQ(cutAfter.polylines.size(), 1u);
  double largest = 0.0;
  for (const CutPoint& p : cutAfter.points)
    largest = std::max(largest, DistanceToPolyline(p.position, ellipse));
  EXPECT_LT(largest, 0.15) << "the new cut lies on the drawn outline";
  EXPECT_EQ(MeshInvariantViolation(moved, true), "");
  EXPECT_EQ(CountSelfIntersections(moved), 0u);
  // Half the strength moves half the way.
  settings.strength = 0.5;
  const OutlineField half = SpreadOutlineMotion(sphere, cut, match, settings, finder);
  ASSERT_EQ(half.vertices, field.vertices);
  for (size_t i = 0; i < half.vertices.size(); ++i)
    EXPECT_LT((half.displacements[i] * 2.0 - field.displacements[i]).norm(), 1e-9);
}

TEST(MeshSegOutlineDeformation, AnOpenLineMovesOnlyItsPartOfTheCut)
{
  const SurfaceMesh sphere = MakeIcosphere({ 0.0, 0.0, 0.0 }, 20.0, 4);
  const SlicePlane plane{ Vec3(0.0, 0.0, 1.0), 0.5, 1.0, 1.0 };
  SliceCutter cutter(sphere, plane.normal, plane.binWidth);
  const SliceCut cut = cutter.Cut(plane.offset);
  // A bulge on the +x side: from (20 cos 40deg, -20 sin 40deg) out to x = 24 and back.
  std::vector<Vec3> line;
  for (int i = 0; i <= 16; ++i)
  {
    const double a = -40.0 + 80.0 * i / 16.0;
    const double r = 20.0 + 4.0 * std::sin(M_PI * i / 16.0);
    line.emplace_back(r * std::cos(a * M_PI / 180.0), r * std::sin(a * M_PI / 180.0), 0.5);
  }
  const OutlineMatch match = MatchOutline(cut, plane, line, false);
  for (size_t i = 0; i < cut.points.size(); ++i)
    if (cut.points[i].position[0] < 0.0)
      EXPECT_EQ(match.displacement[i].norm(), 0.0) << "the far side of the cut stays";
  EXPECT_GT(match.matched, 10);
  EXPECT_LT(match.matched, static_cast<int>(cut.points.size()) / 2);
  EXPECT_NEAR(match.largestMove, 4.0, 0.3);
  // Bad lines are refused with what is wrong.
  EXPECT_THROW(MatchOutline(cut, plane, { Vec3(0, 0, 0.5) }, false), std::invalid_argument);
  EXPECT_THROW(MatchOutline(cut, plane, { Vec3(0, 0, 0.5), Vec3(1, 0, 0.5) }, true), std::invalid_argument);
  EXPECT_THROW(MatchOutline(cut, plane, { Vec3(0, 0, 0.5), Vec3(std::nan(""), 0, 0.5) }, false), std::invalid_argument);
  EXPECT_THROW(MatchOutline(cut, plane, { Vec3(19, 0, 0.5), Vec3(19.01, 0, 0.5) }, false), std::invalid_argument)
    << "both ends at the same cut point";
  const SlicePlane above{ Vec3(0.0, 0.0, 1.0), 30.5, 1.0, 1.0 };
  EXPECT_THROW(MatchOutline(cutter.Cut(above.offset), above, line, false), std::invalid_argument) << "no cut there";
}

TEST(MeshSegLogicOutline, IsOneUndoStepThatRefusesBadInputAndChangesNothing)
{
  LogicFixture f;
  const std::vector<Vec3> before = f.Positions();
  EXPECT_THROW(f.logic->DeformToOutline(2, 32, { Vec3(0, 0, 0.5), Vec3(1, 0, 0.5) }, true), std::invalid_argument);
  EXPECT_THROW(f.logic->DeformToOutline(2, 5, Ellipse(24.0, 17.0, 0.5, 24)), std::invalid_argument)
    << "slice 5 (z = -26.5) misses the sphere";
  EXPECT_THROW(f.logic->DeformToOutline(2, 32, Ellipse(24.0, 17.0, 0.5, 24), true, -2.0), std::invalid_argument);
  EXPECT_EQ(f.Positions(), before);
  EXPECT_FALSE(f.logic->CanUndo());

  const auto result = f.logic->DeformToOutline(2, 32, Ellipse(24.0, 17.0, 0.5, 24));
  EXPECT_GT(result.moved, 0);
  EXPECT_NEAR(result.kernelSize, std::min(2.0 * result.largestMove, 2.0 * 20.0), 0.5) << "the automatic kernel";
  EXPECT_EQ(f.logic->GetHistoryLabels().size(), 1u);
  EXPECT_NE(result.label.find("Outline (closed, 24 points"), std::string::npos) << result.label;
  EXPECT_EQ(CountSelfIntersections(f.mesh->GetMesh()), 0u);
  f.logic->Undo();
  EXPECT_EQ(f.Positions(), before) << "undo restores the mesh bit for bit";
}

TEST(MeshSegLogicGrow, ABareStartGetsAGrownMeshAndAnActiveMeshIsReplacedAsOneStep)
{
  vtkNew<vtkMeshSegScene> scene;
  auto volume = vtkSmartPointer<vtkMRMLMeshSegVolumeNode>::New();
  volume->SetName("ball");
  volume->SetImage(BallImage());
  scene->AddNode(volume);
  vtkNew<vtkSlicerMeshSegmentationLogic> logic;
  logic->SetScene(scene);
  EXPECT_THROW(logic->GrowFromClick(Vec3(0, 0, 0)), std::logic_error) << "no active volume";
  logic->SetActiveVolume(volume);
  const int nodes = scene->GetNumberOfNodes();
  EXPECT_THROW(logic->GrowFromClick(Vec3(-25, -25, -25)), std::runtime_error) << "a leak";
  EXPECT_EQ(scene->GetNumberOfNodes(), nodes) << "a refused grow adds nothing";
  vtkMRMLMeshNode* grown = logic->GrowFromClick(Vec3(2, 1, 0));
  ASSERT_NE(grown, nullptr);
  EXPECT_EQ(logic->GetActiveMesh(), grown);
  EXPECT_EQ(std::string(grown->GetName()), "Grown");
  EXPECT_EQ(MeshInvariantViolation(grown->GetMesh(), true), "");

  // On an active mesh (a sphere placed first), the grow replaces it: one step, undone whole.
  vtkMRMLMeshNode* sphere = AddIcosphere(scene, { 0.0, 0.0, 0.0 }, 4.0, 3);
  logic->SetActive(sphere, volume);
  const size_t sphereFaces = sphere->GetMesh().n_faces();
  EXPECT_EQ(logic->GrowFromClick(Vec3(0, 0, 0), 15.0), sphere);
  EXPECT_NE(sphere->GetMesh().n_faces(), sphereFaces);
  ASSERT_EQ(logic->GetHistoryLabels().size(), 1u);
  EXPECT_NE(logic->GetHistoryLabels()[0].find("Grow from click"), std::string::npos);
  EXPECT_NEAR(MeasureMeshSizeScale(sphere->GetMesh()).thickness, 10.0, 1.0);
  logic->Undo();
  EXPECT_EQ(sphere->GetMesh().n_faces(), sphereFaces);
}
