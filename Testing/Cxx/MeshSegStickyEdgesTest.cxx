// Sticky Edges: a drop on the true boundary pulls the deformation area onto it; snaps stay in the
// centre's edge class; the edge map round-trips with the scene and a mismatched one is refused.
#include "MeshSegEdgeDetection.h"
#include "MeshSegEdgesTestUtilities.h"
#include "MeshSegErrors.h"
#include "MeshSegIcosphere.h"
#include "MeshSegNodeAdapters.h"
#include "MeshSegSceneLoading.h"
#include "MeshSegStickyEdges.h"
#include "MeshSegTestUtilities.h"
#include "MeshSegVolumeIO.h"
#include "vtkMRMLEdgeMapNode.h"
#include "vtkMRMLMeshNode.h"
#include "vtkMRMLMeshSegVolumeNode.h"
#include "vtkMeshSegScene.h"
#include "vtkSlicerMeshSegmentationLogic.h"

#include <gtest/gtest.h>
#include <vtkNew.h>

#include <cstring>

using namespace meshseg;
using meshseg::testing::Ball;
using meshseg::testing::MakeBallsVolume;

namespace {

const Ball TrueSphere{ { 0.0, 0.0, 0.0 }, 15.0 };

/// The 15 mm ball phantom, a 12 mm icosphere inside it, active in a logic with its edges found.
struct StickyFixture
{
  StickyFixture()
  {
    volume = vtkSmartPointer<vtkMRMLMeshSegVolumeNode>::New();
    volume->SetName("balls");
    volume->SetImage(MakeBallsVolume({ TrueSphere }, 5.0));
    scene->AddNode(volume);
    mesh = AddIcosphere(scene, { 0.0, 0.0, 0.0 }, 12.0, 5);
    logic->SetScene(scene);
    logic->SetActive(mesh, volume);
    logic->DetectEdges(EdgeDetectionSettings());
  }
  double MeanDistanceToTruth(const std::vector<int>& vertices) const
  {
    double sum = 0.0;
    for (int v : vertices)
      sum += std::abs(mesh->GetMesh().point(SurfaceMesh::VertexHandle(v)).norm() - TrueSphere.radius);
    return sum / vertices.size();
  }
  vtkNew<vtkMeshSegScene> scene;
  vtkSmartPointer<vtkMRMLMeshSegVolumeNode> volume;
  vtkMRMLMeshNode* mesh = nullptr;
  vtkNew<vtkSlicerMeshSegmentationLogic> logic;
};

// Axial slice 32 is z = 0.5 mm; the drop lies on the true boundary in that plane.
const Vec3 Press(12.0, 0.0, 0.5);
const Vec3 Drop(std::sqrt(15.0 * 15.0 - 0.25), 0.0, 0.5);

} // namespace

TEST(MeshSegStickyEdges, DropOnTheBoundaryPullsTheAreaOntoIt)
{
  double mean[2];
  std::vector<int> area;
  for (const bool sticky : { false, true })
  {
    StickyFixture f;
    DeformationSettings settings;
    settings.stickyEdges = false; // the deformation alone unless a test turns them on
    settings.autoSmooth = false;
    settings.kernelSize = 10.0;
    settings.stickyEdges = sticky;
    f.logic->BeginDrag(2, 32, Press, settings);
    area = f.logic->GetDragArea();
    f.logic->UpdateDrag(Drop);
    const auto result = f.logic->EndDrag();
    if (sticky)
    {
      EXPECT_GT(result.snapped, 10);
      ASSERT_FALSE(f.logic->GetHistoryLabels().empty());
    }
    mean[sticky] = f.MeanDistanceToTruth(area);
  }
  RecordProperty("mean_distance_off_mm", std::to_string(mean[0]));
  RecordProperty("mean_distance_on_mm", std::to_string(mean[1]));
  EXPECT_LE(mean[1], 0.5 * mean[0]) << "off " << mean[0] << " mm, on " << mean[1] << " mm";
}

TEST(MeshSegStickyEdges, SnapsOnlyToTheCentresEdgeClass)
{
  // A dark hole in the ball just inside the mesh, under the drag: its edges have gradients that
  // point away from it, another class than the ball's surface.
  vtkNew<vtkMeshSegScene> scene;
  auto volume = vtkSmartPointer<vtkMRMLMeshSegVolumeNode>::New();
  volume->SetImage(MakeBallsVolume({ TrueSphere, { { 0.0, 10.0, 0.5 }, 2.5, 100.0 } }, 5.0));
  scene->AddNode(volume);
  vtkMRMLMeshNode* mesh = AddIcosphere(scene, { 0.0, 0.0, 0.0 }, 12.0, 5);
  vtkNew<vtkSlicerMeshSegmentationLogic> logic;
  logic->SetScene(scene);
  logic->SetActive(mesh, volume);
  logic->DetectEdges(EdgeDetectionSettings());
  const vtkMRMLEdgeMapNode* map = logic->GetEdgeMap();
  ASSERT_NE(map, nullptr);
  EXPECT_GT(map->GetNumberOfClasses(), 1u);

  const SliceCut cut = logic->CutSlice(2, 32);
  DeformationSettings settings;
  settings.stickyEdges = false; // the deformation alone unless a test turns them on
  settings.autoSmooth = false;
  settings.kernelSize = 12.0;
  DeformationAreaFinder finder;
  const DeformationFrame frame =
    PrepareDeformation(mesh->GetMesh(), cut.points[cut.FindNearest(Vec3(0.0, 12.0, 0.5))], Vec3(0, 0, 1), settings, finder);
  const Vec3 drop(0.0, std::sqrt(15.0 * 15.0 - 0.25), 0.5);
  ApplyDeformation(frame, drop - frame.centre, mesh->GetMutableMesh());
  mesh->PointsModified();
  const StickyEdgesResult result = ApplyStickyEdges(mesh->GetMutableMesh(), frame, drop, *map, *volume);
  ASSERT_GE(result.centreClass, 0);
  ASSERT_TRUE(result.gradientDirection.has_value());
  EXPECT_LT((*result.gradientDirection)[1], -0.9) << "the gradient at the drop points into the ball (-y)";
  EXPECT_GT(result.snapped.size(), 10u);
  for (const auto& [vertex, voxel] : result.snapped)
  {
    const auto* edge = FindEdgeVoxel(map->GetEdges(), voxel);
    ASSERT_NE(edge, nullptr);
    EXPECT_EQ(static_cast<int>(edge->edgeClass), result.centreClass) << "vertex " << vertex;
  }
}

TEST(MeshSegStickyEdges, NoEdgeNearTheDropMeansNoSnap)
{
  StickyFixture f;
  const auto before = f.mesh->GetMesh().point(SurfaceMesh::VertexHandle(0));
  DeformationSettings settings;
  settings.stickyEdges = false; // the deformation alone unless a test turns them on
  settings.autoSmooth = false;
  settings.kernelSize = 6.0;
  settings.stickyEdges = true;
  // A small pull inwards, far from the ball's boundary and with no edge on the way back.
  const auto result = f.logic->Deform(2, 32, Press, Vec3(10.0, 0.0, 0.5), settings);
  EXPECT_EQ(result.snapped, 0);
  EXPECT_EQ(f.mesh->GetMesh().point(SurfaceMesh::VertexHandle(0)), before);
}

TEST(vtkMRMLEdgeMapNode, RoundTripsWithTheSceneAndAMismatchIsRefused)
{
  meshseg::testing::ScratchFolder folder("EdgeMapRoundTrip");
  StickyFixture f;
  const vtkMRMLEdgeMapNode* map = f.logic->GetEdgeMap();
  ASSERT_NE(map, nullptr);
  ASSERT_GT(map->GetEdges().size(), 1000u);
  f.scene->Save(folder.File("s.mseg"));
  vtkNew<vtkMeshSegScene> loaded;
  loaded->Import(folder.File("s.mseg"));
  EXPECT_TRUE(loaded->GetImportWarnings().empty());
  auto* copy = vtkMRMLEdgeMapNode::SafeDownCast(loaded->GetNodeByID(map->GetID()));
  ASSERT_NE(copy, nullptr);
  ASSERT_EQ(copy->GetEdges().size(), map->GetEdges().size());
  for (size_t e = 0; e < map->GetEdges().size(); ++e)
    ASSERT_EQ(std::memcmp(&copy->GetEdges()[e], &map->GetEdges()[e], sizeof(vtkMRMLEdgeMapNode::EdgeVoxel)), 0);
  EXPECT_EQ(copy->GetBox(), map->GetBox());
  EXPECT_EQ(copy->GetMeshExtent(), map->GetMeshExtent());

  // The volume changes its spacing on disk: the map no longer fits and is left out.
  auto image = f.volume->GetImage();
  FloatImage3::SpacingType spacing;
  spacing.Fill(1.5);
  image->SetSpacing(spacing);
  WriteVolume(image, "float", folder.File("s." + f.volume->GetID() + ".nrrd"));
  vtkNew<vtkMeshSegScene> mismatched;
  mismatched->Import(folder.File("s.mseg"));
  EXPECT_EQ(mismatched->GetNodesByClass("vtkMRMLEdgeMapNode").size(), 0u);
  ASSERT_EQ(mismatched->GetImportWarnings().size(), 1u);
  EXPECT_NE(mismatched->GetImportWarnings()[0].find("spacings differ"), std::string::npos);
  EXPECT_EQ(mismatched->GetNumberOfNodes(), f.scene->GetNumberOfNodes() - 1);

  // A truncated file is a clear error.
  const std::string edges = folder.File("s." + map->GetID() + ".edges");
  const std::string bytes = meshseg::testing::ReadBytes(edges);
  meshseg::testing::WriteText(edges, bytes.substr(0, bytes.size() - 7));
  vtkNew<vtkMRMLEdgeMapNode> reader;
  EXPECT_THROW(reader->ReadFile(edges), DataError);
}

TEST(vtkSlicerMeshSegmentationLogic, EdgesOfAMeshOutsideTheVolumeAreRefused)
{
  StickyFixture f;
  f.logic->Translate(Vec3(500.0, 0.0, 0.0));
  EXPECT_THROW(f.logic->DetectEdges(EdgeDetectionSettings()), std::invalid_argument);
  EdgeDetectionSettings bad;
  bad.sigma = -1.0;
  f.logic->Undo();
  EXPECT_THROW(f.logic->DetectEdges(bad), std::invalid_argument);
}

TEST(vtkSlicerMeshSegmentationLogic, TheCallerCanBringTheEdgesUpToDate)
{
  // Two logics on the same phantom: one updates the edges inside its operations (the default),
  // the other leaves that to its caller (MeshStudio, on a worker thread); the edges they end with
  // are the same.
  struct Setup
  {
    vtkNew<vtkMeshSegScene> scene;
    vtkNew<vtkSlicerMeshSegmentationLogic> logic;
    vtkMRMLMeshNode* mesh = nullptr;
    Setup()
    {
      auto volume = vtkSmartPointer<vtkMRMLMeshSegVolumeNode>::New();
      volume->SetImage(MakeBallsVolume({ TrueSphere }, 5.0));
      scene->AddNode(volume);
      mesh = AddIcosphere(scene, { 0.0, 0.0, 0.0 }, 12.0, 4);
      logic->SetScene(scene);
      logic->SetActive(mesh, volume);
    }
  } itself, caller;
  caller.logic->SetUpdatesEdgesItself(false);
  for (Setup* s : { &itself, &caller })
  {
    EXPECT_TRUE(s->logic->EdgesNeedUpdate()); // no edge map yet
    EXPECT_TRUE(s->logic->UpdateEdges());
    EXPECT_FALSE(s->logic->EdgesNeedUpdate());
    EXPECT_FALSE(s->logic->UpdateEdges()); // nothing to do
  }
  const auto boxBefore = caller.logic->GetEdgeMap()->GetBox();

  // A translation past the recompute criteria (sec. 4.15.1): the first logic finds the edges
  // again at once, the second leaves them and says they need it.
  for (Setup* s : { &itself, &caller })
    s->logic->Translate(Vec3(0.0, 4.0, 0.0));
  EXPECT_FALSE(itself.logic->EdgesNeedUpdate());
  EXPECT_NE(itself.logic->GetEdgeMap()->GetBox(), boxBefore);
  EXPECT_TRUE(caller.logic->EdgesNeedUpdate());
  EXPECT_EQ(caller.logic->GetEdgeMap()->GetBox(), boxBefore);
  EXPECT_TRUE(caller.logic->UpdateEdges());
  const vtkMRMLEdgeMapNode* a = itself.logic->GetEdgeMap();
  const vtkMRMLEdgeMapNode* b = caller.logic->GetEdgeMap();
  EXPECT_EQ(a->GetBox(), b->GetBox());
  ASSERT_EQ(a->GetEdges().size(), b->GetEdges().size());
  for (size_t e = 0; e < a->GetEdges().size(); ++e)
    ASSERT_EQ(std::memcmp(&a->GetEdges()[e], &b->GetEdges()[e], sizeof(vtkMRMLEdgeMapNode::EdgeVoxel)), 0);

  // A mesh outside the volume has no edges to find: nothing done, no error.
  caller.logic->Translate(Vec3(500.0, 0.0, 0.0));
  EXPECT_TRUE(caller.logic->EdgesNeedUpdate());
  EXPECT_FALSE(caller.logic->UpdateEdges());
}
