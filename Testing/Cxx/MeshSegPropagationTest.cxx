// 4D propagation (sec. 4.14, 4.15.2): the Gaussian weighting, Set Mesh, and the propagation of
// recorded operations to the other items of a beating-ventricle phantom: results independent of
// the thread count, a Cancel that changes nothing, one undo step, replay onto another topology.
#include "MeshSegIcosphere.h"
#include "MeshSegMeshInvariants.h"
#include "MeshSegNodeAdapters.h"
#include "MeshSegPhantoms.h"
#include "MeshSegPropagation.h"
#include "MeshSegSelfIntersection.h"
#include "MeshSegTransforms.h"
#include "vtkMRMLEdgeMapNode.h"
#include "vtkMRMLMeshNode.h"
#include "vtkMRMLMeshSegVolumeNode.h"
#include "vtkMRMLVolumeSequenceNode.h"
#include "vtkMeshSegScene.h"
#include "vtkSlicerMeshSegmentationLogic.h"

#include <gtest/gtest.h>
#include <itkImage.h>
#include <vtkNew.h>

#include <algorithm>
#include <cmath>

using namespace meshseg;

namespace {

std::vector<OpenMesh::Vec3d> Points(const vtkMRMLMeshNode* node)
{
  std::vector<OpenMesh::Vec3d> points;
  for (const auto vh : node->GetMesh().vertices())
    points.push_back(node->GetMesh().point(vh));
  return points;
}

/// A beating-ventricle sequence of \p items time points with a start sphere in the cavity of
/// item 0, active on item 0 (every item gets a copy).
struct SequenceFixture
{
  explicit SequenceFixture(int items = 6)
  {
    phantom = MakeBeatingVentriclePhantom(items);
    sequence = AddPhantomSequence(scene, phantom);
    const SurfaceMesh& cavity = phantom.frames[0].structures[0].surface;
    const Vec3 centre = MeshCentre(cavity), extent = MeshExtent(cavity);
    start = AddIcosphere(scene, { centre[0], centre[1], centre[2] }, 0.3 * std::min(extent[0], extent[1]), 4, "start");
    logic->SetScene(scene);
    logic->SetActive(start, sequence, 0);
    axialSlice = static_cast<int>(std::lround(sequence->GetVolume(0)->PhysicalToIndex({ centre[0], centre[1], centre[2] })[2]));
  }

  /// Record a few operations on item 0: drags of the outline outwards and a translation.
  std::vector<OperationRecord> RecordSomeWork()
  {
    logic->StartRecording();
    DeformationSettings settings;
    settings.kernelSize = 12.0;
    for (int d = 0; d < 4; ++d)
    {
      const SliceCut cut = logic->CutSlice(2, axialSlice);
      const Vec3 c = MeshCentre(start->GetMesh());
      const double angle = d * M_PI / 2.0;
      const Vec3 direction(std::cos(angle), std::sin(angle), 0.0);
      int best = 0;
      for (size_t p = 0; p < cut.points.size(); ++p)
        if (((cut.points[p].position - c) | direction) > ((cut.points[best].position - c) | direction))
          best = static_cast<int>(p);
      const Vec3 press = cut.points[static_cast<size_t>(best)].position;
      logic->Deform(2, axialSlice, press, press + direction * 3.0, settings);
    }
    logic->Translate(Vec3(1.5, -1.0, 0.0));
    return logic->StopRecording();
  }

  Phantom phantom;
  vtkNew<vtkMeshSegScene> scene;
  vtkMRMLVolumeSequenceNode* sequence = nullptr;
  vtkNew<vtkSlicerMeshSegmentationLogic> logic;
  vtkMRMLMeshNode* start = nullptr;
  int axialSlice = 0;
};

} // namespace

TEST(MeshSegPropagation, WeightIsTheNormalisedGaussianOfTheItemDistance)
{
  EXPECT_DOUBLE_EQ(PropagationWeight(0, 2.0), 1.0);
  EXPECT_NEAR(PropagationWeight(2, 2.0), std::exp(-0.5), 1e-15);
  EXPECT_NEAR(PropagationWeight(-3, 1.5), std::exp(-2.0), 1e-15);
  EXPECT_DOUBLE_EQ(DefaultPropagationSigma(24), 8.0);
  EXPECT_THROW(PropagationWeight(1, 0.0), std::invalid_argument);
  EXPECT_THROW(PropagationWeight(1, NAN), std::invalid_argument);

  OperationRecord translate;
  translate.kind = OperationKind::Translate;
  translate.vector = OperationRecord::Point{ 2, -4, 6 };
  EXPECT_EQ(*WeightOperation(translate, 0.5).vector, (OperationRecord::Point{ 1, -2, 3 }));
  OperationRecord rotate;
  rotate.kind = OperationKind::Rotate;
  rotate.angleDegrees = 30;
  EXPECT_DOUBLE_EQ(WeightOperation(rotate, 0.25).angleDegrees, 7.5);
  OperationRecord scale;
  scale.kind = OperationKind::Scale;
  scale.factor = 1.4;
  EXPECT_DOUBLE_EQ(WeightOperation(scale, 0.5).factor, 1.2);
  OperationRecord deform;
  deform.kind = OperationKind::Deform;
  deform.center = OperationRecord::Point{ 10, 0, 0 };
  deform.press = OperationRecord::Point{ 10.4, 0, 0 };
  deform.release = OperationRecord::Point{ 14, 2, 0 };
  deform.kernelSize = 20;
  const OperationRecord weighted = WeightOperation(deform, 0.5);
  EXPECT_EQ(*weighted.release, (OperationRecord::Point{ 12, 1, 0 })); // half the vector from the centre
  EXPECT_DOUBLE_EQ(weighted.kernelSize, 10.0);
  EXPECT_THROW(WeightOperation(deform, 1.5), std::invalid_argument);
}

TEST(MeshSegPropagation, SetMeshCopiesTheActiveMeshAndUndoesInOneStep)
{
  SequenceFixture f(5);
  f.logic->Translate(Vec3(2, 0, 0));
  const auto item2 = Points(f.logic->MeshOf(2)), item3 = Points(f.logic->MeshOf(3));
  EXPECT_NE(item2, Points(f.start));
  const size_t steps = f.logic->GetHistoryLabels().size();
  f.logic->SetMeshTo({ 2, 3 });
  EXPECT_EQ(Points(f.logic->MeshOf(2)), Points(f.start));
  EXPECT_EQ(Points(f.logic->MeshOf(3)), Points(f.start));
  EXPECT_EQ(f.logic->GetHistoryLabels().size(), steps + 1);
  f.logic->Undo();
  EXPECT_EQ(Points(f.logic->MeshOf(2)), item2);
  EXPECT_EQ(Points(f.logic->MeshOf(3)), item3);
  f.logic->Redo();
  EXPECT_EQ(Points(f.logic->MeshOf(3)), Points(f.start));
  // The items share the active mesh without a copy; editing it later leaves them as they were.
  const auto copied = Points(f.start);
  f.logic->Translate(Vec3(0, 3, 0));
  EXPECT_NE(Points(f.start), copied);
  EXPECT_EQ(Points(f.logic->MeshOf(2)), copied);
  EXPECT_EQ(Points(f.logic->MeshOf(3)), copied);
  f.logic->Undo();
  EXPECT_EQ(Points(f.start), copied);
  // Refused before anything changes.
  EXPECT_THROW(f.logic->SetMeshTo({ 0 }), std::invalid_argument) << "the active item";
  EXPECT_THROW(f.logic->SetMeshTo({ 2, 2 }), std::invalid_argument);
  EXPECT_THROW(f.logic->SetMeshTo({ 7 }), std::out_of_range);
  EXPECT_THROW(f.logic->SetMeshTo({}), std::invalid_argument);
}

TEST(MeshSegPropagation, TheHistoryCountsAMeshThatItemsShareOnce)
{
  // After a first Set Mesh the items share one mesh; after a translation the active item has
  // its own. A second Set Mesh then holds that shared mesh as every item's before-state and the
  // active mesh as every item's after-state: one new mesh, whatever the number of items.
  auto growth = [](const std::vector<int>& items) {
    SequenceFixture f(6);
    f.logic->SetMeshTo({ 1, 2, 3, 4, 5 });
    f.logic->Translate(Vec3(2, 0, 0));
    const size_t before = f.logic->GetUndoHistory().GetMemoryUsed();
    f.logic->SetMeshTo(items);
    const size_t after = f.logic->GetUndoHistory().GetMemoryUsed();
    // Undoing keeps the step for redo; dropping the mesh's history gives back what it counted.
    f.logic->Undo();
    EXPECT_EQ(f.logic->GetUndoHistory().GetMemoryUsed(), after);
    f.logic->GetUndoHistory().DropMesh(f.logic->MeshOf(items.back())->GetID());
    EXPECT_LT(f.logic->GetUndoHistory().GetMemoryUsed(), before);
    return after - before;
  };
  const size_t one = growth({ 1 }), five = growth({ 1, 2, 3, 4, 5 });
  EXPECT_GT(one, 100000u) << "a 2562-vertex mesh";
  EXPECT_LT(five, one + 4 * 2000) << "a part's own record, not another two meshes per item";
}

TEST(MeshSegPropagation, UnweightedTransformsGiveEveryItemTheRecordedResult)
{
  SequenceFixture f(5);
  f.logic->StartRecording();
  f.logic->Translate(Vec3(1, 2, -1));
  f.logic->Scale(1.2);
  const auto ops = f.logic->StopRecording();
  ASSERT_EQ(ops.size(), 2u);
  EXPECT_EQ(ops[0].item, 0);
  const auto result = f.logic->Propagate(ops, {}, /*weighted=*/false);
  EXPECT_EQ(result.items, (std::vector<int>{ 1, 2, 3, 4 }));
  for (int item = 1; item < 5; ++item)
  {
    const auto a = Points(f.logic->MeshOf(item)), b = Points(f.start);
    ASSERT_EQ(a.size(), b.size());
    for (size_t i = 0; i < a.size(); ++i)
      ASSERT_LT((a[i] - b[i]).norm(), 1e-9) << "item " << item;
  }
}

TEST(MeshSegPropagation, WeightedTranslationFallsOffWithTheItemDistance)
{
  SequenceFixture f(7);
  f.logic->StartRecording();
  f.logic->Translate(Vec3(4, 0, 0));
  const auto ops = f.logic->StopRecording();
  std::vector<Vec3> before;
  for (int item = 0; item < 7; ++item)
    before.push_back(MeshCentre(f.logic->MeshOf(item)->GetMesh()));
  f.logic->Propagate(ops, { 1, 2, 3, 6 }, true, 2.0);
  for (int item : { 1, 2, 3, 6 })
  {
    const double moved = (MeshCentre(f.logic->MeshOf(item)->GetMesh()) - before[static_cast<size_t>(item)])[0];
    const double w = std::exp(-item * item / 8.0);
    if (w < MinimumPropagationWeight)
      EXPECT_NEAR(moved, 0.0, 1e-12) << "item " << item << " is beyond the Gaussian's tail";
    else
      EXPECT_NEAR(moved, 4.0 * w, 1e-9) << "item " << item;
  }
  EXPECT_EQ(MeshCentre(f.logic->MeshOf(4)->GetMesh()), before[4]) << "not a target";
}

TEST(MeshSegPropagation, OneAndTwoThreadsGiveIdenticalMeshes)
{
  SequenceFixture one(6), two(6);
  const auto ops = one.RecordSomeWork();
  two.RecordSomeWork();
  ASSERT_EQ(Points(one.start), Points(two.start));
  const auto item5 = Points(one.logic->MeshOf(5));
  const auto a = one.logic->Propagate(ops, {}, true, std::nullopt, 1);
  const auto b = two.logic->Propagate(ops, {}, true, std::nullopt, 2);
  EXPECT_EQ(a.applied, b.applied);
  int moved = 0;
  for (int item = 1; item < 6; ++item)
  {
    EXPECT_EQ(Points(one.logic->MeshOf(item)), Points(two.logic->MeshOf(item))) << "item " << item;
    moved += Points(one.logic->MeshOf(item)) != Points(one.sequence->GetMesh(0)) ? 0 : 1;
    const SurfaceMesh& mesh = one.logic->MeshOf(item)->GetMesh();
    EXPECT_EQ(MeshInvariantViolation(mesh, true), "") << "item " << item;
    EXPECT_EQ(CountSelfIntersections(mesh), 0u) << "item " << item;
  }
  EXPECT_EQ(moved, 0) << "no item's result equals item 0's: each used its own edges and weight";
  // Each item its drags reached got its own edges for Sticky Edges; item 5 is beyond the
  // Gaussian's tail (sigma 2: w = 0.044) and was left alone.
  EXPECT_EQ(a.skipped.back(), static_cast<int>(ops.size()));
  EXPECT_EQ(Points(one.logic->MeshOf(5)), item5);
  EXPECT_EQ(one.scene->GetNodesByClass("vtkMRMLEdgeMapNode").size(), 5u);
}

TEST(MeshSegPropagation, ACancelLeavesEveryTargetAsItWas)
{
  SequenceFixture f(6);
  const auto ops = f.RecordSomeWork();
  std::vector<std::vector<OpenMesh::Vec3d>> before;
  for (int item = 0; item < 6; ++item)
    before.push_back(Points(f.logic->MeshOf(item)));
  const size_t nodes = f.scene->GetNumberOfNodes(), steps = f.logic->GetHistoryLabels().size();
  int calls = 0;
  f.logic->SetStageCallback([&](const std::string& stage) {
    if (stage == "propagation" && ++calls == 1) // the first progress report, however fast the items run
      throw std::runtime_error("Cancelled");
  });
  EXPECT_THROW(f.logic->Propagate(ops), std::runtime_error);
  f.logic->SetStageCallback({});
  for (int item = 0; item < 6; ++item)
    EXPECT_EQ(Points(f.logic->MeshOf(item)), before[static_cast<size_t>(item)]) << "item " << item;
  EXPECT_EQ(f.scene->GetNumberOfNodes(), nodes);
  EXPECT_EQ(f.logic->GetHistoryLabels().size(), steps);
}

TEST(MeshSegPropagation, OneUndoStepRestoresEveryTarget)
{
  SequenceFixture f(5);
  const auto ops = f.RecordSomeWork();
  std::vector<std::vector<OpenMesh::Vec3d>> before;
  for (int item = 0; item < 5; ++item)
    before.push_back(Points(f.logic->MeshOf(item)));
  const auto result = f.logic->Propagate(ops);
  EXPECT_EQ(f.logic->GetHistoryLabels().back(), result.label);
  f.logic->Undo();
  for (int item = 0; item < 5; ++item)
    EXPECT_EQ(Points(f.logic->MeshOf(item)), before[static_cast<size_t>(item)]) << "item " << item;
}

namespace {

/// The 4D commits take the normals of the meshes they hand over as they are: they must equal a
/// recomputation, or the next drag on the item would read stale normals.
::testing::AssertionResult NormalsAreUpToDate(const SurfaceMesh& mesh)
{
  SurfaceMesh recomputed = mesh;
  recomputed.update_normals();
  for (const auto fh : mesh.faces())
    if (mesh.normal(fh) != recomputed.normal(fh))
      return ::testing::AssertionFailure() << "face " << fh.idx() << " has a stale normal";
  for (const auto vh : mesh.vertices())
    if (mesh.normal(vh) != recomputed.normal(vh))
      return ::testing::AssertionFailure() << "vertex " << vh.idx() << " has a stale normal";
  return ::testing::AssertionSuccess();
}

} // namespace

TEST(MeshSegPropagation, EveryMeshHandedOverHasItsNormalsUpToDate)
{
  SequenceFixture f(4);
  const auto ops = f.RecordSomeWork();
  f.logic->Propagate(ops, {}, false);
  for (int item = 1; item < 4; ++item)
  {
    EXPECT_NE(Points(f.logic->MeshOf(item)), Points(f.start)) << "item " << item;
    EXPECT_TRUE(NormalsAreUpToDate(f.logic->MeshOf(item)->GetMesh())) << "item " << item << ", propagated";
  }
  f.logic->SetMeshTo({ 1, 2 });
  EXPECT_TRUE(NormalsAreUpToDate(f.logic->MeshOf(1)->GetMesh())) << "Set Mesh";
  // A topology change in the recording (subdivision) replayed on an item.
  f.logic->StartRecording();
  f.logic->Subdivide({}, true);
  f.logic->Translate(Vec3(0.5, 0.0, 0.0));
  const auto refine = f.logic->StopRecording();
  f.logic->Propagate(refine, { 3 }, false);
  EXPECT_EQ(f.logic->MeshOf(3)->GetMesh().n_faces(), f.start->GetMesh().n_faces());
  EXPECT_TRUE(NormalsAreUpToDate(f.logic->MeshOf(3)->GetMesh())) << "subdivided and moved";
}

namespace {

/// Distance from \p p to the segment ab.
double DistanceToSegment(const Vec3& p, const Vec3& a, const Vec3& b)
{
  const Vec3 ab = b - a;
  const double t = std::clamp(((p - a) | ab) / std::max(ab.sqrnorm(), 1e-300), 0.0, 1.0);
  return (p - (a + ab * t)).norm();
}

} // namespace

TEST(MeshSegPropagation, AnItemsFirstEditAfterAPropagationLeavesItsUndoStepsAndFollowsTheOutline)
{
  // The propagation's undo step shares the items' meshes with their nodes; the first edit of an
  // item then works on a copy, and the outline the logic cuts follows that copy.
  SequenceFixture f(4);
  const auto ops = f.RecordSomeWork();
  const auto before = Points(f.logic->MeshOf(2));
  f.logic->Propagate(ops, {}, false);
  const auto propagated = Points(f.logic->MeshOf(2));
  ASSERT_NE(propagated, before);
  f.logic->SetActive(f.logic->MeshOf(2), f.sequence, 2);
  SliceCut cut = f.logic->CutSlice(2, f.axialSlice); // indexes the shared mesh
  ASSERT_FALSE(cut.points.empty());
  const Vec3 centre = MeshCentre(f.logic->MeshOf(2)->GetMesh());
  const Vec3 press = cut.points[0].position;
  Vec3 outwards = press - centre;
  outwards[2] = 0.0;
  DeformationSettings settings;
  settings.kernelSize = 10.0;
  ASSERT_GT(f.logic->Deform(2, f.axialSlice, press, press + outwards.normalized() * 2.0, settings).moved, 0);
  const auto dragged = Points(f.logic->MeshOf(2));
  ASSERT_NE(dragged, propagated);

  cut = f.logic->CutSlice(2, f.axialSlice);
  ASSERT_FALSE(cut.points.empty());
  const SurfaceMesh& mesh = f.logic->MeshOf(2)->GetMesh();
  for (const CutPoint& point : cut.points)
  {
    const auto heh = mesh.halfedge_handle(SurfaceMesh::EdgeHandle(point.edge), 0);
    EXPECT_LT(DistanceToSegment(point.position, mesh.point(mesh.from_vertex_handle(heh)),
                                mesh.point(mesh.to_vertex_handle(heh))),
              1e-9)
      << "a cut point off the dragged mesh's edge " << point.edge;
  }

  f.logic->Undo();
  EXPECT_EQ(Points(f.logic->MeshOf(2)), propagated) << "the drag undone";
  f.logic->Undo();
  EXPECT_EQ(Points(f.logic->MeshOf(2)), before) << "the propagation undone";
  f.logic->Redo();
  EXPECT_EQ(Points(f.logic->MeshOf(2)), propagated);
  f.logic->Redo();
  EXPECT_EQ(Points(f.logic->MeshOf(2)), dragged);
}

TEST(MeshSegPropagation, ReplayWorksOnAnotherTessellation)
{
  SequenceFixture f(4);
  // Item 2's mesh is subdivided before the propagation (a finer tessellation than item 0's).
  f.logic->SetActive(f.logic->MeshOf(2), f.sequence, 2);
  f.logic->Subdivide({}, true);
  const auto subdivided = Points(f.logic->MeshOf(2));
  f.logic->SetActive(f.logic->MeshOf(0), f.sequence, 0);
  const auto ops = f.RecordSomeWork();
  const auto result = f.logic->Propagate(ops, { 2 }, false);
  ASSERT_EQ(result.applied.size(), 1u);
  EXPECT_EQ(result.applied[0], static_cast<int>(ops.size())) << "every drag found the item's own cut";
  const SurfaceMesh& mesh = f.logic->MeshOf(2)->GetMesh();
  EXPECT_EQ(mesh.n_vertices(), subdivided.size());
  EXPECT_NE(Points(f.logic->MeshOf(2)), subdivided);
  EXPECT_EQ(MeshInvariantViolation(mesh, true), "");
  EXPECT_EQ(CountSelfIntersections(mesh), 0u);
}

TEST(MeshSegPropagation, BadArgumentsAreRefusedBeforeAnythingChanges)
{
  SequenceFixture f(4);
  const auto ops = f.RecordSomeWork();
  const auto before = Points(f.logic->MeshOf(1));
  EXPECT_THROW(f.logic->Propagate({}), std::invalid_argument);
  EXPECT_THROW(f.logic->Propagate(ops, { 9 }), std::out_of_range);
  EXPECT_THROW(f.logic->Propagate(ops, { 1, 1 }), std::invalid_argument);
  EXPECT_THROW(f.logic->Propagate(ops, {}, true, 0.0), std::invalid_argument);
  EXPECT_THROW(f.logic->Propagate(ops, {}, true, std::nullopt, -1), std::invalid_argument);
  auto unknown = ops;
  unknown[0].kind = static_cast<OperationKind>(99); // no such kind
  EXPECT_THROW(f.logic->Propagate(unknown), std::invalid_argument);
  EXPECT_EQ(Points(f.logic->MeshOf(1)), before);
  vtkNew<vtkSlicerMeshSegmentationLogic> threeD;
  threeD->SetScene(f.scene);
  threeD->SetActive(f.start, f.sequence->GetVolume(0));
  EXPECT_THROW(threeD->Propagate(ops), std::logic_error) << "no 4D data set";
  EXPECT_THROW(threeD->MeshOf(0), std::logic_error);
}
