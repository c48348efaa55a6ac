// The logic facade: cuts of the active mesh, drags, transformations, recording, undo/redo and
// the errors that leave everything unchanged.
#include "MeshSegLogicTestUtilities.h"
#include "MeshSegOperation.h"
#include "MeshSegMeshInvariants.h"
#include "MeshSegTransforms.h"
#include "vtkMRMLVolumeSequenceNode.h"

#include <gtest/gtest.h>

#include <random>

using namespace meshseg;
using meshseg::testing::LogicFixture;

TEST(vtkSlicerMeshSegmentationLogic, CutOfTheActiveMeshIsInThePlaneOfTheSlice)
{
  LogicFixture f(4, 20.0, { 0.8, 0.9, 2.0 });
  const SliceCut cut = f.logic->CutSlice(2, 35); // z = (35 - 31.5) * 2 = 7
  ASSERT_EQ(cut.polylines.size(), 1u);
  for (const CutPoint& p : cut.points)
    EXPECT_NEAR(p.position[2], 7.0, 1e-9);
  const SliceCut sagittal = f.logic->CutSlice(0, 40); // x = 8.5 * 0.8 = 6.8
  for (const CutPoint& p : sagittal.points)
    EXPECT_NEAR(p.position[0], 6.8, 1e-9);
}

TEST(vtkSlicerMeshSegmentationLogic, BadParametersChangeNothing)
{
  LogicFixture f(3);
  const auto before = f.Positions();
  DeformationSettings settings;
  const Vec3 press(19.5, 0.0, 0.5), release(25.0, 0.0, 0.5);
  settings.kernelSize = 0.0;
  EXPECT_THROW(f.logic->Deform(2, 32, press, release, settings), std::invalid_argument);
  settings.kernelSize = -3.0;
  EXPECT_THROW(f.logic->Deform(2, 32, press, release, settings), std::invalid_argument);
  settings.kernelSize = 10.0;
  EXPECT_THROW(f.logic->Deform(2, 64, press, release, settings), std::out_of_range);
  EXPECT_THROW(f.logic->Deform(3, 10, press, release, settings), std::out_of_range);
  EXPECT_THROW(f.logic->Deform(2, 32, Vec3(0.0, 0.0, 0.5), release, settings), std::invalid_argument)
    << "20 mm from the outline, beyond k";
  EXPECT_THROW(f.logic->Deform(2, 0, press, release, settings), std::invalid_argument) << "the slice misses the mesh";
  EXPECT_THROW(f.logic->Deform(2, 32, press, Vec3(NAN, 0, 0), settings), std::invalid_argument);
  EXPECT_THROW(f.logic->Scale(0.0), std::invalid_argument);
  EXPECT_THROW(f.logic->Rotate(Vec3(0, 0, 0), 10.0), std::invalid_argument);
  EXPECT_THROW(f.logic->Translate(Vec3(INFINITY, 0, 0)), std::invalid_argument);
  EXPECT_THROW(f.logic->TransformFromMouse("shear", press, release), std::invalid_argument);
  EXPECT_EQ(f.Positions(), before);
  EXPECT_FALSE(f.logic->CanUndo());
  EXPECT_FALSE(f.logic->IsDragging());

  vtkNew<vtkSlicerMeshSegmentationLogic> noActive;
  noActive->SetScene(f.scene);
  EXPECT_THROW(noActive->Deform(2, 32, press, release, settings), std::logic_error);
  EXPECT_THROW(noActive->CutSlice(2, 32), std::logic_error);
  EXPECT_THROW(noActive->Translate(Vec3(1, 0, 0)), std::logic_error);
  EXPECT_THROW(noActive->Undo(), std::logic_error);
}

TEST(vtkSlicerMeshSegmentationLogic, OperationsAreLabelledUndoSteps)
{
  LogicFixture f(3);
  DeformationSettings settings;
  settings.kernelSize = 20.0;
  f.logic->Deform(2, 41, Vec3(12.0, 12.0, 9.5), Vec3(15.0, 15.0, 9.5), settings);
  f.logic->Translate(Vec3(1.0, 2.0, 0.0));
  f.logic->Rotate(Vec3(0, 0, 2), 15.0);
  f.logic->Scale(1.1);
  const auto labels = f.logic->GetHistoryLabels();
  ASSERT_EQ(labels.size(), 4u);
  EXPECT_EQ(labels[0], "Deform (simple, k=20 mm) at axial slice 41");
  EXPECT_EQ(labels[1], "Translate by (1, 2, 0) mm");
  EXPECT_EQ(labels[2], "Rotate 15 degrees about (0, 0, 1)");
  EXPECT_EQ(labels[3], "Scale by 1.1");
}

TEST(vtkSlicerMeshSegmentationLogic, TransformationsFromTheMouseFollowSection5_4_2)
{
  LogicFixture f(3, 20.0);
  const Vec3 centre = MeshCentre(f.mesh->GetMesh());
  const Vec3 extent = MeshExtent(f.mesh->GetMesh());
  // Translation: current - press.
  auto before = f.Positions();
  f.logic->TransformFromMouse("translate", Vec3(1, 1, 1), Vec3(4, -1, 1));
  EXPECT_NEAR((f.mesh->GetMesh().point(SurfaceMesh::VertexHandle(0)) - before[0] - Vec3(3, -2, 0)).norm(), 0.0, 1e-12);
  // Rotation: the angle between centre->press and centre->current (90 degrees here).
  const Vec3 c = MeshCentre(f.mesh->GetMesh());
  before = f.Positions();
  f.logic->TransformFromMouse("rotate", c + Vec3(10, 0, 0), c + Vec3(0, 10, 0));
  const Vec3 q = before[5] - c, expected = c + Vec3(-q[1], q[0], q[2]);
  EXPECT_NEAR((f.mesh->GetMesh().point(SurfaceMesh::VertexHandle(5)) - expected).norm(), 0.0, 1e-9);
  // Scaling: 1 + the largest coordinate difference / the extent along it.
  f.logic->TransformFromMouse("scale", Vec3(0, 0, 0), Vec3(4, 1, -2));
  EXPECT_NEAR(MeshExtent(f.mesh->GetMesh())[0], extent[0] * (1.0 + 4.0 / extent[0]), 1e-9);
  EXPECT_THROW(f.logic->TransformFromMouse("scale", Vec3(0, 0, 0), Vec3(-1000, 0, 0)), std::invalid_argument);
  (void)centre;
}

TEST(vtkSlicerMeshSegmentationLogic, RotationFromASliceTurnsAboutTheViewNormal)
{
  // A slice view's plane seldom passes through the mesh centre: the rotation still turns about
  // the view's normal (sec. 5.4.2), not about the tilted normal of the two 3D vectors.
  LogicFixture f(3, 20.0);
  const Vec3 c = MeshCentre(f.mesh->GetMesh());
  const Vec3 press = c + Vec3(10, 0, 6), current = c + Vec3(0, 10, 6); // a slice 6 mm above the centre
  const auto before = f.Positions();
  const std::string label = f.logic->TransformFromMouse("rotate", press, current, Vec3(0, 0, 1));
  EXPECT_EQ(label, "Rotate 90 degrees about (0, 0, 1)");
  const Vec3 q = before[5] - c, expected = c + Vec3(-q[1], q[0], q[2]);
  EXPECT_NEAR((f.mesh->GetMesh().point(SurfaceMesh::VertexHandle(5)) - expected).norm(), 0.0, 1e-9);
  // Turning the other way gives the opposite axis, the same angle.
  EXPECT_EQ(f.logic->TransformFromMouse("rotate", current, press, Vec3(0, 0, 1)), "Rotate 90 degrees about (0, 0, -1)");
  // A press straight above the centre has no direction in the view plane.
  EXPECT_THROW(f.logic->TransformFromMouse("rotate", c + Vec3(0, 0, 6), current, Vec3(0, 0, 1)), std::invalid_argument);
}

TEST(vtkSlicerMeshSegmentationLogic, LiveTransformCommitsWhatTransformFromMouseDoes)
{
  // Sec. 5.4.2: the mesh transforms with the mouse; the release is one step, equal to the
  // one-shot transformation from the press to the last position.
  for (const char* mode : { "translate", "rotate", "scale" })
  {
    LogicFixture live(3, 20.0), once(3, 20.0);
    const auto before = live.Positions();
    const Vec3 c = MeshCentre(live.mesh->GetMesh());
    const Vec3 press = c + Vec3(10, 0, 0), last = c + Vec3(7, 6, 0);
    live.logic->BeginTransform(mode, press, Vec3(0, 0, 1));
    EXPECT_TRUE(live.logic->IsTransforming());
    EXPECT_TRUE(live.mesh->IsLocked());
    EXPECT_THROW(live.logic->Translate(Vec3(1, 0, 0)), std::logic_error) << "the mesh is in use";
    live.logic->UpdateTransform(c + Vec3(12, 3, 0));
    EXPECT_NE(live.Positions(), before) << mode << ": the mesh follows the mouse";
    live.logic->UpdateTransform(last);
    const std::string label = live.logic->EndTransform();
    const std::string expected = once.logic->TransformFromMouse(mode, press, last, Vec3(0, 0, 1));
    EXPECT_EQ(label, expected);
    EXPECT_EQ(live.Positions(), once.Positions()) << mode;
    EXPECT_EQ(live.logic->GetHistoryLabels(), std::vector<std::string>{ expected });
    EXPECT_FALSE(live.mesh->IsLocked());
    live.logic->Undo();
    EXPECT_EQ(live.Positions(), before) << mode;
  }
}

TEST(vtkSlicerMeshSegmentationLogic, CancelledOrMotionlessLiveTransformChangesNothing)
{
  LogicFixture f(3, 20.0);
  const auto before = f.Positions();
  f.logic->BeginTransform("rotate", Vec3(20, 0, 0), Vec3(0, 0, 1));
  f.logic->UpdateTransform(Vec3(0, 20, 0));
  f.logic->CancelTransform();
  EXPECT_EQ(f.Positions(), before);
  EXPECT_FALSE(f.mesh->IsLocked());
  f.logic->BeginTransform("translate", Vec3(20, 0, 0), Vec3(0, 0, 1));
  EXPECT_EQ(f.logic->EndTransform(), "");
  EXPECT_FALSE(f.logic->CanUndo());
  EXPECT_THROW(f.logic->BeginTransform("shear", Vec3(0, 0, 0)), std::invalid_argument);
  EXPECT_THROW(f.logic->BeginTransform("scale", Vec3(NAN, 0, 0)), std::invalid_argument);
  EXPECT_THROW(f.logic->UpdateTransform(Vec3(1, 0, 0)), std::logic_error);
  // A scale drag whose factor would be <= 0 keeps the last valid state.
  f.logic->BeginTransform("scale", Vec3(0, 0, 0), Vec3(0, 0, 1));
  f.logic->UpdateTransform(Vec3(4, 0, 0));
  const auto scaled = f.Positions();
  EXPECT_THROW(f.logic->UpdateTransform(Vec3(-1000, 0, 0)), std::invalid_argument);
  EXPECT_EQ(f.Positions(), scaled);
  f.logic->EndTransform();
  EXPECT_EQ(f.Positions(), scaled);
}

TEST(vtkSlicerMeshSegmentationLogic, DragAreaPreviewIsTheAreaTheDragUses)
{
  LogicFixture f(4, 20.0);
  DeformationSettings settings;
  settings.kernelSize = 8.0;
  const Vec3 press(19.5, 0.0, 0.5);
  const auto before = f.Positions();
  const auto preview = f.logic->PreviewDragArea(2, 32, press, settings);
  EXPECT_EQ(f.Positions(), before);
  EXPECT_FALSE(f.logic->CanUndo());
  EXPECT_NEAR(preview.centre[2], 0.5, 1e-9); // on the slice plane
  f.logic->BeginDrag(2, 32, press, settings);
  EXPECT_EQ(preview.vertices, f.logic->GetDragArea());
  f.logic->CancelDrag();
  settings.kernelSize = 16.0;
  EXPECT_GT(f.logic->PreviewDragArea(2, 32, press, settings).vertices.size(), preview.vertices.size());
  EXPECT_THROW(f.logic->PreviewDragArea(2, 32, Vec3(0, 0, 0.5), settings), std::invalid_argument) << "too far from the cut";
  settings.kernelSize = 0.0;
  EXPECT_THROW(f.logic->PreviewDragArea(2, 32, press, settings), std::invalid_argument);
}

TEST(vtkSlicerMeshSegmentationLogic, ARemovedMeshTakesItsHistoryWithIt)
{
  // A scene file read later may bring a node with the same ID: the old steps must not apply to it.
  LogicFixture f(3);
  f.logic->Translate(Vec3(1, 0, 0));
  ASSERT_TRUE(f.logic->CanUndo());
  vtkSmartPointer<vtkMRMLMeshNode> keep = f.mesh;
  f.scene->RemoveNode(f.mesh);
  EXPECT_FALSE(f.logic->CanUndo());
  EXPECT_TRUE(f.logic->GetHistoryLabels().empty());
}

TEST(vtkSlicerMeshSegmentationLogic, RedoLabelsListTheUndoneStepsNextFirst)
{
  LogicFixture f(3);
  f.logic->Translate(Vec3(1, 0, 0));
  f.logic->Translate(Vec3(2, 0, 0));
  f.logic->Translate(Vec3(3, 0, 0));
  f.logic->Undo();
  f.logic->Undo();
  EXPECT_EQ(f.logic->GetHistoryLabels(), std::vector<std::string>{ "Translate by (1, 0, 0) mm" });
  EXPECT_EQ(f.logic->GetRedoLabels(), (std::vector<std::string>{ "Translate by (2, 0, 0) mm", "Translate by (3, 0, 0) mm" }));
}

namespace {
/// The fixture's volume with a bright ball where the sphere is, so that there are edges to find.
void FillBall(LogicFixture& f)
{
  FloatImage3* image = f.volume->GetImage();
  float* voxels = image->GetBufferPointer();
  for (size_t i = 0; i < 64 * 64 * 64; ++i)
  {
    const double x = double(i % 64) - 31.5, y = double((i / 64) % 64) - 31.5, z = double(i / 4096) - 31.5;
    voxels[i] = x * x + y * y + z * z < 18.0 * 18.0 ? 100.0f : 0.0f;
  }
}
} // namespace

TEST(vtkSlicerMeshSegmentationLogic, EdgeDetectionCancelledFromItsStagesAddsNothing)
{
  for (const char* stage : { "edge detection", "edge classification" })
  {
    LogicFixture f(3);
    FillBall(f);
    const size_t nodes = f.scene->GetNumberOfNodes();
    std::vector<std::string> heard;
    f.logic->SetStageCallback([&](const std::string& name) {
      heard.push_back(name);
      if (name == stage)
        throw std::runtime_error("Cancelled");
    });
    EXPECT_THROW(f.logic->DetectEdges(EdgeDetectionSettings()), std::runtime_error);
    EXPECT_EQ(f.scene->GetNumberOfNodes(), nodes) << stage;
    EXPECT_EQ(f.logic->GetEdgeMap(), nullptr);
    EXPECT_EQ(heard.back(), stage);
  }
  LogicFixture f(3);
  FillBall(f);
  std::vector<std::string> heard;
  f.logic->SetStageCallback([&](const std::string& name) { heard.push_back(name); });
  f.logic->DetectEdges(EdgeDetectionSettings());
  ASSERT_GE(heard.size(), 3u); // before the detection, before each slab, before the classification
  EXPECT_EQ(heard.front(), "edge detection");
  EXPECT_EQ(heard.back(), "edge classification");
  EXPECT_NE(f.logic->GetEdgeMap(), nullptr);
}

TEST(vtkSlicerMeshSegmentationLogic, ThousandRandomOperationsUndoBitForBit)
{
  LogicFixture f(4, 20.0);
  const auto original = f.Positions();
  std::mt19937 random(2024);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int done = 0, attempts = 0;
  while (done < 1000 && attempts < 5000)
  {
    ++attempts;
    const int kind = static_cast<int>(random() % 6);
    try
    {
      if (kind < 3)
      {
        const int axis = static_cast<int>(random() % 3);
        const int index = 32 + static_cast<int>(random() % 21) - 10;
        const SliceCut cut = f.logic->CutSlice(axis, index);
        if (cut.points.empty())
          continue;
        const Vec3 press = cut.points[random() % cut.points.size()].position;
        Vec3 move(unit(random), unit(random), unit(random));
        move[axis] = 0.0;
        DeformationSettings settings;
        settings.kernelSize = 4.0 + 16.0 * (unit(random) + 1.0) / 2.0;
        settings.method = random() % 2 ? DeformationMethod::Simple : DeformationMethod::Normals;
        settings.attenuation = random() % 2 ? Attenuation::Gauss : Attenuation::Cubic;
        if (f.logic->Deform(axis, index, press, press + move * 4.0, settings).label.empty())
          continue;
      }
      else if (kind == 3)
        f.logic->Translate(Vec3(unit(random), unit(random), unit(random)) * 0.5);
      else if (kind == 4)
        f.logic->Rotate(Vec3(unit(random), unit(random), unit(random)), 5.0 * unit(random));
      else
        f.logic->Scale(1.0 + 0.02 * unit(random));
      ++done;
    }
    catch (const std::invalid_argument&)
    {
      // e.g. a slice the drifting mesh no longer crosses; nothing changed
    }
  }
  ASSERT_EQ(done, 1000);
  ASSERT_EQ(f.logic->GetHistoryLabels().size(), 1000u);
  const auto final = f.Positions();
  for (int i = 0; i < 1000; ++i)
    f.logic->Undo();
  EXPECT_FALSE(f.logic->CanUndo());
  EXPECT_EQ(f.Positions(), original) << "bit for bit";
  for (int i = 0; i < 1000; ++i)
    f.logic->Redo();
  EXPECT_EQ(f.Positions(), final);
  // The cuts follow undo and redo: the cut equals that of a fresh logic on the same mesh.
  vtkNew<vtkSlicerMeshSegmentationLogic> fresh;
  fresh->SetScene(f.scene);
  fresh->SetActive(f.mesh, f.volume);
  EXPECT_EQ(f.logic->CutSlice(2, 30).points.size(), fresh->CutSlice(2, 30).points.size());
}

TEST(vtkSlicerMeshSegmentationLogic, HistoryMemoryIsCapped)
{
  LogicFixture f(3);
  const size_t perTranslation = [&] {
    f.logic->Translate(Vec3(0.1, 0, 0));
    return f.logic->GetUndoHistory().GetMemoryUsed();
  }();
  f.logic->GetUndoHistory().SetMemoryLimit(5 * perTranslation);
  for (int i = 0; i < 20; ++i)
    f.logic->Translate(Vec3(0.1, 0, 0));
  EXPECT_EQ(f.logic->GetHistoryLabels().size(), 5u);
  EXPECT_LE(f.logic->GetUndoHistory().GetMemoryUsed(), 5 * perTranslation);
}

TEST(vtkSlicerMeshSegmentationLogic, RecordedOperationsRoundTripThroughJson)
{
  LogicFixture f(3);
  f.logic->StartRecording();
  DeformationSettings settings;
  settings.kernelSize = 15.0;
  settings.method = DeformationMethod::Normals;
  settings.attenuation = Attenuation::Cubic;
  f.logic->Deform(1, 33, Vec3(0.5, 1.5, 19.0), Vec3(0.5, 1.5, 23.0), settings);
  f.logic->TransformFromMouse("translate", Vec3(0, 0, 0), Vec3(1, 0, 0));
  const auto records = f.logic->StopRecording();
  ASSERT_EQ(records.size(), 2u);
  const OperationRecord& deform = records[0];
  EXPECT_EQ(deform.kind, OperationKind::Deform);
  EXPECT_EQ(deform.sliceAxis, 1);
  EXPECT_EQ(deform.sliceIndex, 33);
  EXPECT_EQ(deform.method, "normals");
  EXPECT_EQ(deform.attenuation, "cubic");
  EXPECT_EQ(deform.kernelSize, 15.0);
  ASSERT_TRUE(deform.press && deform.release);
  EXPECT_NEAR((*deform.release)[2], 23.0, 1e-12);
  EXPECT_EQ(deform.label, "Deform (normals, k=15 mm) at coronal slice 33");
  EXPECT_TRUE(records[1].press.has_value());
  for (const OperationRecord& r : records)
  {
    const OperationRecord back = OperationFromJson(OperationToJson(r));
    EXPECT_EQ(OperationToJson(back), OperationToJson(r));
  }
  EXPECT_THROW(OperationFromJson("{\"type\": \"explode\"}"), std::invalid_argument);
  EXPECT_THROW(OperationFromJson("not json"), std::invalid_argument);
  EXPECT_THROW(f.logic->StopRecording(), std::logic_error);
}

TEST(vtkSlicerMeshSegmentationLogic, ActiveItemOfASequenceGetsTheMeshAndOthersACopy)
{
  LogicFixture f(3);
  vtkNew<vtkMRMLVolumeSequenceNode> sequence;
  std::vector<vtkSmartPointer<vtkMRMLMeshSegVolumeNode>> volumes;
  for (int i = 0; i < 3; ++i)
  {
    auto volume = vtkSmartPointer<vtkMRMLMeshSegVolumeNode>::New();
    volume->SetImage(f.volume->GetImage());
    f.scene->AddNode(volume);
    sequence->AddItem(volume, std::to_string(i));
  }
  f.scene->AddNode(sequence);
  f.logic->SetActive(f.mesh, sequence, 1);
  EXPECT_EQ(sequence->GetMesh(1), f.mesh);
  EXPECT_NE(sequence->GetMesh(0), nullptr);
  EXPECT_NE(sequence->GetMesh(0), f.mesh);
  EXPECT_EQ(f.logic->GetActiveVolume(), sequence->GetVolume(1));
  EXPECT_THROW(f.logic->SetActive(f.mesh, sequence, 3), std::out_of_range);
}

namespace {

/// Every vertex position and every face, to compare meshes bit for bit.
struct MeshSnapshot
{
  std::vector<OpenMesh::Vec3d> points;
  std::vector<std::array<int, 3>> faces;
  explicit MeshSnapshot(const SurfaceMesh& mesh)
  {
    for (const auto vh : mesh.vertices())
      points.push_back(mesh.point(vh));
    for (const auto fh : mesh.faces())
    {
      std::array<int, 3> f{};
      int i = 0;
      for (const auto vh : mesh.fv_range(fh))
        f[i++] = vh.idx();
      faces.push_back(f);
    }
  }
  bool operator==(const MeshSnapshot& other) const { return points == other.points && faces == other.faces; }
};

} // namespace

TEST(vtkSlicerMeshSegmentationLogic, OptimisationOperationsAreLabelledUndoSteps)
{
  LogicFixture f(3, 20.0);
  std::vector<MeshSnapshot> states{ MeshSnapshot(f.mesh->GetMesh()) };
  const auto smoothed = f.logic->Smooth(SmoothingMethod::Barycentre, 2, { 0, 1, 2, 3 });
  EXPECT_EQ(smoothed.moved, 4);
  states.emplace_back(f.mesh->GetMesh());
  const auto subdivided = f.logic->Subdivide({ 10, 11 });
  EXPECT_GT(subdivided.facesAfter, subdivided.facesBefore);
  EXPECT_EQ(f.mesh->GetMesh().n_faces(), subdivided.facesAfter);
  states.emplace_back(f.mesh->GetMesh());
  const auto uniform = f.logic->Subdivide({}, true);
  EXPECT_EQ(uniform.facesAfter, 3 * uniform.facesBefore);
  states.emplace_back(f.mesh->GetMesh());
  const auto decimated = f.logic->Decimate(0.01);
  EXPECT_LT(decimated.verticesAfter, decimated.verticesBefore);
  states.emplace_back(f.mesh->GetMesh());
  const auto interpolated = f.logic->Interpolate(5, { 0, 1, 2 });
  EXPECT_GT(interpolated.moved, 0);
  states.emplace_back(f.mesh->GetMesh());
  f.logic->Smooth(SmoothingMethod::RecursiveUmbrella, 1);
  states.emplace_back(f.mesh->GetMesh());

  const auto labels = f.logic->GetHistoryLabels();
  ASSERT_EQ(labels.size(), 6u);
  EXPECT_EQ(labels[0], "Smooth (barycentre, 2 iterations, 4 vertices)");
  EXPECT_EQ(labels[1], "Subdivide (sqrt(3), 2 marked faces): 1280 -> " + std::to_string(subdivided.facesAfter) + " triangles");
  EXPECT_EQ(labels[2].rfind("Subdivide (sqrt(3), uniform)", 0), 0u);
  EXPECT_EQ(labels[3].rfind("Decimate (threshold 0.01)", 0), 0u);
  EXPECT_EQ(labels[4], "Interpolate vertex 5 from 3 sampling vertices");
  EXPECT_EQ(labels[5], "Smooth (recursive_umbrella, 1 iteration)");
  for (int i = 5; i >= 0; --i)
  {
    f.logic->Undo();
    EXPECT_TRUE(MeshSnapshot(f.mesh->GetMesh()) == states[i]) << "undo to state " << i;
  }
  for (int i = 1; i <= 6; ++i)
  {
    f.logic->Redo();
    EXPECT_TRUE(MeshSnapshot(f.mesh->GetMesh()) == states[i]) << "redo to state " << i;
  }
  EXPECT_TRUE(MeshInvariantViolation(f.mesh->GetMesh(), true).empty());
}

TEST(vtkSlicerMeshSegmentationLogic, BadOptimisationArgumentsChangeNothing)
{
  LogicFixture f(3, 20.0);
  const MeshSnapshot before(f.mesh->GetMesh());
  EXPECT_THROW(f.logic->Smooth(SmoothingMethod::Umbrella, 0), std::out_of_range);
  EXPECT_THROW(f.logic->Smooth(SmoothingMethod::Umbrella, 1, { 99999 }), std::out_of_range);
  EXPECT_THROW(f.logic->Subdivide({ 0, 5000 }), std::out_of_range);
  EXPECT_THROW(f.logic->Subdivide({ 1 }, true), std::invalid_argument);
  EXPECT_THROW(f.logic->Decimate(0.0), std::invalid_argument);
  EXPECT_THROW(f.logic->Interpolate(3, { 4 }), std::invalid_argument);
  EXPECT_THROW(f.logic->Interpolate(3, { 3, 4 }), std::invalid_argument);
  DeformationSettings settings;
  settings.kernelSize = 10.0;
  f.logic->BeginDrag(2, 32, Vec3(20.0, 0.0, 0.5), settings);
  EXPECT_THROW(f.logic->Smooth(SmoothingMethod::Umbrella, 1), std::logic_error);
  EXPECT_THROW(f.logic->Decimate(), std::logic_error);
  f.logic->CancelDrag();
  EXPECT_TRUE(MeshSnapshot(f.mesh->GetMesh()) == before);
  EXPECT_FALSE(f.logic->CanUndo());
  settings.autoSmooth = true;
  settings.smoothing.curvatureThreshold = -1.0;
  EXPECT_THROW(f.logic->BeginDrag(2, 32, Vec3(20.0, 0.0, 0.5), settings), std::invalid_argument);
}

TEST(vtkSlicerMeshSegmentationLogic, AutomaticSmoothingRemovesTheSpikeOfASmallKernelDrag)
{
  // A 10 mm sphere of 20480 triangles (edges of 0.37 mm), pulled 2 mm out with k = 1 mm: a spike.
  double height[2];
  int passes[2];
  for (int smooth = 0; smooth < 2; ++smooth)
  {
    LogicFixture f(5, 10.0);
    const MeshSnapshot before(f.mesh->GetMesh());
    DeformationSettings settings;
    settings.kernelSize = 1.0;
    settings.autoSmooth = smooth == 1;
    const auto result = f.logic->Deform(2, 32, Vec3(10.0, 0.0, 0.5), Vec3(12.0, 0.0, 0.5), settings);
    passes[smooth] = result.smoothingPasses;
    height[smooth] = 0.0;
    for (const auto vh : f.mesh->GetMesh().vertices())
      height[smooth] = std::max(height[smooth], f.mesh->GetMesh().point(vh).norm() - 10.0);
    ASSERT_EQ(f.logic->GetHistoryLabels().size(), 1u) << "the smoothing is part of the deformation's step";
    f.logic->Undo();
    EXPECT_TRUE(MeshSnapshot(f.mesh->GetMesh()) == before);
  }
  EXPECT_EQ(passes[0], 0);
  EXPECT_GE(passes[1], 1);
  EXPECT_LE(passes[1], 10);
  EXPECT_GT(height[0], 1.5);
  EXPECT_LT(height[1], 0.5 * height[0]) << "without smoothing " << height[0] << " mm, with " << height[1];
}
