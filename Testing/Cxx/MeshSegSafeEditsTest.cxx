// Edits that never damage the mesh: random drags on a phantom and on the real MRI stay closed,
// manifold, finite and free of self-intersections and undo back to the start exactly; the guard
// stops a wall pushed through another; a failure at any stage of a drop changes nothing; edits
// from outside are refused during a live drag; every operation is recorded and replays.
#include "MeshSegAreaRefinement.h"
#include "MeshSegEdgesTestUtilities.h"
#include "MeshSegIcosphere.h"
#include "MeshSegLogicTestUtilities.h"
#include "MeshSegMeshInvariants.h"
#include "MeshSegNodeAdapters.h"
#include "MeshSegSelfIntersection.h"

#include <gtest/gtest.h>

#include <iostream>
#include <map>
#include <random>

using namespace meshseg;
using namespace meshseg::testing;

namespace {

struct Snapshot
{
  std::vector<OpenMesh::Vec3d> points;
  std::vector<std::array<int, 3>> faces;
  bool operator==(const Snapshot& other) const { return points == other.points && faces == other.faces; }
};

Snapshot Take(const SurfaceMesh& mesh)
{
  Snapshot s;
  for (const auto vh : mesh.vertices())
    s.points.push_back(mesh.point(vh));
  for (const auto fh : mesh.faces())
  {
    std::array<int, 3> f;
    int c = 0;
    for (const auto vh : mesh.fv_range(fh))
      f[c++] = vh.idx();
    s.faces.push_back(f);
  }
  return s;
}

/// The mesh's extent along a volume index axis, as slice indices.
std::pair<int, int> SliceRange(const vtkMRMLMeshSegVolumeNode& volume, const SurfaceMesh& mesh, int axis)
{
  double lo = 1e300, hi = -1e300;
  for (const auto vh : mesh.vertices())
  {
    const auto& p = mesh.point(vh);
    const double index = volume.PhysicalToIndex({ p[0], p[1], p[2] })[axis];
    lo = std::min(lo, index);
    hi = std::max(hi, index);
  }
  const int last = static_cast<int>(volume.GetDimensions()[axis]) - 1;
  return { std::clamp(static_cast<int>(std::ceil(lo)), 0, last), std::clamp(static_cast<int>(std::floor(hi)), 0, last) };
}

/// Random drags (lengths 1 to 15 mm, kernels 2 to 12 mm, both methods and attenuations, Sticky
/// Edges, smoothing and resolution keeping on), each checked; then everything undone.
void RandomDrags(vtkSlicerMeshSegmentationLogic* logic, vtkMRMLMeshNode* mesh, vtkMRMLMeshSegVolumeNode* volume, int drags,
                 unsigned seed)
{
  logic->GetUndoHistory().SetMemoryLimit(size_t(8) << 30); // keep every step: all are undone below
  const Snapshot start = Take(mesh->GetMesh());
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int done = 0, attempts = 0, prevented = 0;
  while (done < drags && attempts < 4 * drags)
  {
    ++attempts;
    const int axis = static_cast<int>(random() % 3);
    const auto [first, last] = SliceRange(*volume, mesh->GetMesh(), axis);
    const int index = first + static_cast<int>(random() % (last - first + 1));
    const SliceCut cut = logic->CutSlice(axis, index);
    if (cut.points.empty())
      continue;
    const Vec3 press = cut.points[random() % cut.points.size()].position;
    const auto d = volume->GetDirection();
    const Vec3 normal(d[0][axis], d[1][axis], d[2][axis]);
    Vec3 direction(unit(random) - 0.5, unit(random) - 0.5, unit(random) - 0.5);
    direction -= normal * (direction | normal);
    if (direction.norm() < 1e-3)
      continue;
    direction.normalize();
    DeformationSettings settings;
    settings.kernelSize = 2.0 + 10.0 * unit(random);
    settings.method = random() % 2 ? DeformationMethod::Simple : DeformationMethod::Normals;
    settings.attenuation = random() % 2 ? Attenuation::Gauss : Attenuation::Cubic;
    const double length = 1.0 + 14.0 * unit(random);
    const auto result = logic->Deform(axis, index, press, press + direction * length, settings);
    if (result.label.empty())
      continue;
    ++done;
    prevented += result.selfIntersectionsPrevented;
    const SurfaceMesh& m = mesh->GetMesh();
    ASSERT_EQ(MeshInvariantViolation(m, true), "") << "after drag " << done;
    ASSERT_EQ(CountSelfIntersections(m), 0u) << "after drag " << done << " (" << result.label << "; guard "
                                             << result.selfIntersectionsPrevented << ", scaled to " << result.scaledTo
                                             << ", splits " << result.refinementSplits << ", snapped " << result.snapped
                                             << ", smoothing passes " << result.smoothingPasses << ")";
  }
  ASSERT_EQ(done, drags);
  ::testing::Test::RecordProperty("guard_interventions", prevented);
  ::testing::Test::RecordProperty("faces_at_the_end", static_cast<int>(mesh->GetMesh().n_faces()));
  std::cout << "guard interventions " << prevented << ", faces at the end " << mesh->GetMesh().n_faces() << "\n";
  while (logic->CanUndo())
    logic->Undo();
  EXPECT_TRUE(Take(mesh->GetMesh()) == start) << "undoing every drag restores the start exactly";
}

/// A 15 mm bright ball in noise and a start sphere of the given radius inside it, active.
struct BallScene
{
  explicit BallScene(double radius)
  {
    volume->SetImage(MakeBallsVolume({ { { 0.0, 0.0, 0.0 }, 15.0 } }, 5.0));
    scene->AddNode(volume);
    mesh = AddIcosphere(scene, { 0.0, 0.0, 0.0 }, radius, 5);
    logic->SetScene(scene);
    logic->SetActive(mesh, volume);
  }
  vtkNew<vtkMeshSegScene> scene;
  vtkSmartPointer<vtkMRMLMeshSegVolumeNode> volume = vtkSmartPointer<vtkMRMLMeshSegVolumeNode>::New();
  vtkMRMLMeshNode* mesh = nullptr;
  vtkNew<vtkSlicerMeshSegmentationLogic> logic;
};

} // namespace

TEST(MeshSegSafeEdits, TwoHundredRandomDragsOnAPhantomStayValidAndUndoExactly)
{
  BallScene ball(10.0);
  RandomDrags(ball.logic, ball.mesh, ball.volume, 200, 11);
}

TEST(MeshSegSafeEdits, TwoHundredRandomDragsOnTheRealMriStayValidAndUndoExactly)
{
  vtkNew<vtkMeshSegScene> scene;
  vtkMRMLMeshSegVolumeNode* volume = AddVolumeFromFile(scene, MESHSEG_REAL_DATA_DIR "/inia19_98_t1.nrrd");
  vtkMRMLMeshSegVolumeNode* label = AddVolumeFromFile(scene, MESHSEG_REAL_DATA_DIR "/inia19_98_label.nrrd");
  // The structure's centroid (it is compact) as the start sphere's centre.
  std::array<double, 3> centre{ 0.0, 0.0, 0.0 };
  size_t count = 0;
  const auto dims = label->GetDimensions();
  const float* labels = label->GetImage()->GetBufferPointer();
  for (size_t k = 0; k < dims[2]; ++k)
    for (size_t j = 0; j < dims[1]; ++j)
      for (size_t i = 0; i < dims[0]; ++i)
        if (labels[(k * dims[1] + j) * dims[0] + i] == 1.0f)
        {
          const auto p = label->IndexToPhysical({ double(i), double(j), double(k) });
          for (int a = 0; a < 3; ++a)
            centre[a] += p[a];
          ++count;
        }
  ASSERT_GT(count, 1000u);
  for (double& c : centre)
    c /= count;
  vtkMRMLMeshNode* mesh = AddIcosphere(scene, centre, 3.0, 5);
  vtkNew<vtkSlicerMeshSegmentationLogic> logic;
  logic->SetScene(scene);
  logic->SetActive(mesh, volume);
  RandomDrags(logic, mesh, volume, 200, 23);
}

TEST(MeshSegSafeEdits, TheGuardStopsAWallPushedThroughTheOther)
{
  // A thin slab: the unit sphere's icosphere flattened to 2 mm thickness, 24 mm wide.
  for (const bool guard : { true, false })
  {
    LogicFixture f(5, 12.0);
    SurfaceMesh slab = f.mesh->GetMesh();
    for (const auto vh : slab.vertices())
    {
      auto p = slab.point(vh);
      p[2] *= 1.0 / 12.0;
      slab.set_point(vh, p);
    }
    f.mesh->SetMesh(slab);
    f.logic->SetSelfIntersectionGuard(guard);
    DeformationSettings settings;
    settings.kernelSize = 6.0;
    settings.stickyEdges = false;
    // Coronal slice through the slab's middle (y = 0.5); press the top wall at x = 0.5 and push it
    // 4 mm down, through the bottom wall 2 mm below.
    const auto result = f.logic->Deform(1, 32, Vec3(0.5, 0.5, 1.0), Vec3(0.5, 0.5, -3.0), settings);
    ASSERT_FALSE(result.label.empty());
    const size_t intersections = CountSelfIntersections(f.mesh->GetMesh());
    if (guard)
    {
      EXPECT_TRUE(result.selfIntersectionsPrevented);
      EXPECT_LT(result.scaledTo, 0.6) << "the top wall may not pass the bottom one";
      EXPECT_GT(result.scaledTo, 0.2) << "it moves as far as it can";
      EXPECT_EQ(intersections, 0u);
    }
    else
    {
      EXPECT_FALSE(result.selfIntersectionsPrevented);
      EXPECT_GT(intersections, 10u) << "without the guard the same drag intersects";
    }
  }
}

TEST(MeshSegSafeEdits, AFailureAtAnyStageOfADropChangesNothing)
{
  for (const std::string failing : { "guard", "refinement", "edge detection", "sticky edges", "smoothing", "verify" })
  {
    BallScene ball(12.0);
    vtkSlicerMeshSegmentationLogic* logic = ball.logic;
    vtkMRMLMeshNode* mesh = ball.mesh;
    DeformationSettings settings;
    settings.kernelSize = 3.0; // a long drag with a small kernel: every stage runs
    settings.keepResolution = true;
    logic->Translate(Vec3(0.2, 0.0, 0.0));
    logic->StartRecording();
    const Snapshot before = Take(mesh->GetMesh());
    const auto labels = logic->GetHistoryLabels();
    std::vector<std::string> seen;
    logic->SetStageCallback([&](const std::string& stage) {
      seen.push_back(stage);
      if (stage == failing)
        throw std::runtime_error("injected failure at " + stage);
    });
    EXPECT_THROW(logic->Deform(2, 32, Vec3(12.2, 0.0, 0.5), Vec3(17.0, 0.0, 0.5), settings), std::runtime_error)
      << failing;
    EXPECT_NE(std::find(seen.begin(), seen.end(), failing), seen.end()) << failing << " ran";
    EXPECT_TRUE(Take(mesh->GetMesh()) == before) << "the mesh is unchanged after a failure at " << failing;
    EXPECT_EQ(logic->GetHistoryLabels(), labels) << failing;
    EXPECT_FALSE(mesh->IsLocked()) << failing;
    EXPECT_FALSE(logic->IsDragging());
    logic->SetStageCallback(nullptr);
    EXPECT_TRUE(logic->StopRecording().empty()) << "nothing recorded after a failure at " << failing;
    // The logic works on afterwards.
    logic->StartRecording();
    EXPECT_FALSE(logic->Deform(2, 32, Vec3(12.2, 0.0, 0.5), Vec3(17.0, 0.0, 0.5), settings).label.empty());
    EXPECT_EQ(logic->StopRecording().size(), 1u);
  }
}

TEST(MeshSegSafeEdits, OutsideEditsAreRefusedDuringALiveDrag)
{
  LogicFixture f(5, 12.0);
  const Snapshot start = Take(f.mesh->GetMesh());
  DeformationSettings settings;
  settings.kernelSize = 6.0;
  settings.stickyEdges = false;
  f.logic->BeginDrag(2, 32, Vec3(12.0, 0.0, 0.5), settings);
  f.logic->UpdateDrag(Vec3(15.0, 0.0, 0.5));
  std::vector<OpenMesh::Vec3d> points(f.mesh->GetMesh().n_vertices(), OpenMesh::Vec3d(0, 0, 0));
  EXPECT_THROW(f.mesh->SetPoints(points), std::logic_error);
  EXPECT_THROW(f.mesh->SetMesh(f.mesh->GetMesh()), std::logic_error);
  EXPECT_THROW(f.scene->RemoveNode(f.mesh), std::logic_error);
  EXPECT_THROW(f.logic->Translate(Vec3(1, 0, 0)), std::logic_error);
  EXPECT_THROW(f.logic->Smooth(SmoothingMethod::Umbrella, 1), std::logic_error);
  EXPECT_THROW(f.logic->Undo(), std::logic_error);
  f.logic->EndDrag();
  f.logic->Undo();
  EXPECT_TRUE(Take(f.mesh->GetMesh()) == start) << "every vertex is back after the drop and an undo";
  // After the drag the node takes edits again; an outside edit makes the old history inapplicable.
  f.logic->Redo();
  f.mesh->SetPoints(start.points);
  EXPECT_THROW(f.logic->Undo(), std::logic_error);
}

TEST(MeshSegSafeEdits, EveryOperationIsRecordedAndReplays)
{
  LogicFixture recorded(4, 12.0), replayed(4, 12.0);
  recorded.logic->StartRecording();
  recorded.logic->Smooth(SmoothingMethod::RecursiveUmbrella, 2);
  recorded.logic->Subdivide({ 10, 11, 12 });
  recorded.logic->Translate(Vec3(1.0, 0.5, 0.0));
  recorded.logic->Interpolate(5, { 0, 1, 2 });
  recorded.logic->Decimate();
  const auto operations = recorded.logic->StopRecording();
  ASSERT_EQ(operations.size(), 5u);
  for (const OperationRecord& operation : operations)
    replayed.logic->ApplyRecorded(OperationFromJson(OperationToJson(operation)));
  EXPECT_TRUE(Take(replayed.mesh->GetMesh()) == Take(recorded.mesh->GetMesh())) << "the replay does what was recorded";
}

TEST(MeshSegSafeEdits, TheNormalsMethodTakesTheCentreToTheDropPoint)
{
  for (const DeformationMethod method : { DeformationMethod::Simple, DeformationMethod::Normals })
  {
    LogicFixture f(5, 12.0);
    DeformationSettings settings;
    settings.kernelSize = 6.0;
    settings.method = method;
    settings.stickyEdges = false;
    settings.autoSmooth = false;
    settings.keepResolution = false;
    // Axial slice 36 is z = 4.5 mm: 4.5 mm off the equator, where the normals tilt out of the plane.
    const SliceCut cut = f.logic->CutSlice(2, 36);
    const CutPoint centre = cut.points[cut.FindNearest(Vec3(11.2, 0.0, 4.5))];
    const Vec3 drop = centre.position + Vec3(2.0, 1.0, 0.0);
    const auto before = f.Positions();
    f.logic->Deform(2, 36, centre.position, drop, settings);
    const SurfaceMesh& m = f.mesh->GetMesh();
    const auto h = m.halfedge_handle(SurfaceMesh::EdgeHandle(centre.edge), 0);
    const auto a = m.from_vertex_handle(h), b = m.to_vertex_handle(h);
    const Vec3 ab = before[b.idx()] - before[a.idx()];
    const double t = ((centre.position - before[a.idx()]) | ab) / ab.sqrnorm();
    const Vec3 landed = m.point(a) * (1.0 - t) + m.point(b) * t;
    EXPECT_LT((landed - drop).norm(), 1e-9) << DeformationMethodName(method);
  }
}

TEST(MeshSegAreaRefinement, SplitsStretchedEdgesWithoutChangingTheSurfaceAtThePress)
{
  LogicFixture f(5, 10.0);
  const SliceCut cut = f.logic->CutSlice(2, 32);
  const CutPoint centre = cut.points[cut.FindNearest(Vec3(10.0, 0.0, 0.5))];
  DeformationSettings settings;
  settings.kernelSize = 4.0;
  SurfaceMesh mesh = f.mesh->GetMesh();
  DeformationAreaFinder finder;
  DeformationFrame frame = PrepareDeformation(mesh, centre, Vec3(0, 0, 1), settings, finder);
  const double pressEdgeLength = MedianAreaEdgeLength(frame);
  const size_t vertices = mesh.n_vertices();
  const Vec3 d(0.0, 8.0, 0.0); // tangential and long: it stretches the area
  const int splits = RefineDeformationArea(mesh, frame, d, pressEdgeLength);
  EXPECT_GT(splits, 10);
  EXPECT_EQ(mesh.n_vertices(), vertices + splits);
  EXPECT_EQ(MeshInvariantViolation(mesh, true), "");
  // The deformed area's edges are now within the band, or were too short to split.
  for (const auto& [a, b] : frame.edges)
  {
    const double now = (mesh.point(SurfaceMesh::VertexHandle(frame.vertices[a])) -
                        mesh.point(SurfaceMesh::VertexHandle(frame.vertices[b]))).norm();
    EXPECT_LT(now, 4.0 * pressEdgeLength);
  }
  // At the press the refined mesh is the same surface: clean, and every new vertex on a sphere.
  ApplyDeformation(frame, Vec3(0, 0, 0), mesh);
  EXPECT_EQ(CountSelfIntersections(mesh), 0u);
  for (size_t v = vertices; v < mesh.n_vertices(); ++v)
    EXPECT_LE(mesh.point(SurfaceMesh::VertexHandle(static_cast<int>(v))).norm(), 10.0 + 1e-9);
}

TEST(MeshSegSafeEdits, ALogicDestroyedOrGivenAnotherSceneDuringADragLeavesTheMeshAsItWas)
{
  for (const bool destroy : { true, false })
  {
    LogicFixture f(4, 12.0);
    const Snapshot start = Take(f.mesh->GetMesh());
    auto logic = vtkSmartPointer<vtkSlicerMeshSegmentationLogic>::New();
    logic->SetScene(f.scene);
    logic->SetActive(f.mesh, f.volume);
    DeformationSettings settings;
    settings.kernelSize = 6.0;
    logic->BeginDrag(2, 32, Vec3(12.0, 0.0, 0.5), settings);
    logic->UpdateDrag(Vec3(15.0, 0.0, 0.5));
    EXPECT_TRUE(f.mesh->IsLocked());
    if (destroy)
      logic = nullptr;
    else
      logic->SetScene(nullptr);
    EXPECT_FALSE(f.mesh->IsLocked());
    EXPECT_TRUE(Take(f.mesh->GetMesh()) == start);
  }
}
