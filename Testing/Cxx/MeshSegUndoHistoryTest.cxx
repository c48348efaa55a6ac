// UndoHistory on its own: the order of undo and redo, their labels, the memory limit, whole meshes
// shared by several steps counted once, and the steps a changed mesh takes with it.

#include "MeshSegIcosphere.h"
#include "MeshSegUndoHistory.h"

#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>

using namespace meshseg;

namespace {

UndoStep Step(const std::string& label, const std::string& mesh = "mesh1", size_t vertices = 3)
{
  UndoStep step;
  step.record.label = label;
  step.meshID = mesh;
  for (size_t v = 0; v < vertices; ++v)
  {
    step.vertices.push_back(static_cast<int>(v));
    step.before.emplace_back(0.0, 0.0, static_cast<double>(v));
    step.after.emplace_back(1.0, 0.0, static_cast<double>(v));
  }
  return step;
}

using Labels = std::vector<std::string>;

} // namespace

TEST(UndoHistory, UndoAndRedoTakeTheStepsInOrder)
{
  UndoHistory history;
  EXPECT_FALSE(history.CanUndo());
  EXPECT_FALSE(history.CanRedo());
  EXPECT_THROW(history.Undo(), std::logic_error);
  EXPECT_THROW(history.Redo(), std::logic_error);
  for (const char* label : { "A", "B", "C" })
    history.Push(Step(label));
  EXPECT_EQ(history.Labels(), (Labels{ "A", "B", "C" }));
  EXPECT_EQ(history.LastStep().record.label, "C");

  EXPECT_EQ(history.Undo().record.label, "C");
  EXPECT_EQ(history.Undo().record.label, "B");
  EXPECT_EQ(history.Labels(), (Labels{ "A" }));
  EXPECT_EQ(history.RedoLabels(), (Labels{ "B", "C" })); // the one Redo takes first
  EXPECT_EQ(history.NextStep().record.label, "B");
  EXPECT_EQ(history.Redo().record.label, "B");
  EXPECT_EQ(history.RedoLabels(), (Labels{ "C" }));

  // A new step after an undo: the undone ones cannot be redone any more.
  history.Push(Step("D"));
  EXPECT_FALSE(history.CanRedo());
  EXPECT_EQ(history.Labels(), (Labels{ "A", "B", "D" }));
  EXPECT_THROW(history.Redo(), std::logic_error);
}

TEST(UndoHistory, AStepKeepsItsPositionsThroughUndoAndRedo)
{
  UndoHistory history;
  history.Push(Step("A", "mesh1", 5));
  const UndoStep& undone = history.Undo();
  ASSERT_EQ(undone.vertices.size(), 5u);
  EXPECT_EQ(undone.before[4], OpenMesh::Vec3d(0.0, 0.0, 4.0));
  EXPECT_EQ(undone.after[4], OpenMesh::Vec3d(1.0, 0.0, 4.0));
  const UndoStep& redone = history.Redo();
  EXPECT_EQ(redone.after[4], OpenMesh::Vec3d(1.0, 0.0, 4.0));
}

TEST(UndoHistory, TheMemoryLimitDropsTheOldestStepsButKeepsTheNewest)
{
  UndoHistory history;
  const size_t one = Step("x", "mesh1", 1000).BytesBesidesMeshes();
  history.SetMemoryLimit(3 * one + one / 2); // room for three such steps
  for (const char* label : { "A", "B", "C", "D", "E" })
    history.Push(Step(label, "mesh1", 1000));
  EXPECT_EQ(history.Labels(), (Labels{ "C", "D", "E" }));
  EXPECT_EQ(history.GetMemoryUsed(), 3 * one);
  EXPECT_LE(history.GetMemoryUsed(), history.GetMemoryLimit());

  // A lower limit trims at once; a single step above the limit is still kept.
  history.SetMemoryLimit(one / 10);
  EXPECT_EQ(history.Labels(), (Labels{ "E" }));
  EXPECT_EQ(history.GetMemoryUsed(), one);

  // Undone steps count until a new step clears them.
  history.SetMemoryLimit(size_t(1) << 30);
  history.Push(Step("F", "mesh1", 1000));
  history.Undo();
  EXPECT_EQ(history.GetMemoryUsed(), 2 * one);
  history.Push(Step("G", "mesh1", 1000));
  EXPECT_EQ(history.GetMemoryUsed(), 2 * one);
  history.Clear();
  EXPECT_EQ(history.GetMemoryUsed(), 0u);
  EXPECT_FALSE(history.CanUndo());
}

TEST(UndoHistory, AWholeMeshThatStepsShareIsCountedOnce)
{
  const auto mesh = std::make_shared<const SurfaceMesh>(MakeIcosphere({ 0, 0, 0 }, 10.0, 3));
  const auto copy = std::make_shared<const SurfaceMesh>(*mesh);
  auto topologyStep = [](const std::string& label, std::shared_ptr<const SurfaceMesh> before) {
    UndoStep step = Step(label, "mesh1", 0);
    step.meshBefore = std::move(before);
    step.meshAfter = step.meshBefore;
    return step;
  };
  UndoHistory shared, distinct;
  shared.Push(topologyStep("A", mesh));
  const size_t oneMesh = shared.GetMemoryUsed();
  shared.Push(topologyStep("B", mesh));
  distinct.Push(topologyStep("A", mesh));
  distinct.Push(topologyStep("B", copy));
  const size_t besides = topologyStep("B", mesh).BytesBesidesMeshes();
  EXPECT_EQ(shared.GetMemoryUsed(), oneMesh + besides);
  EXPECT_GT(distinct.GetMemoryUsed(), shared.GetMemoryUsed() + oneMesh / 2);

  // The mesh stays counted while one step still holds it.
  shared.SetMemoryLimit(oneMesh + besides / 2);
  EXPECT_EQ(shared.Labels(), (Labels{ "B" }));
  EXPECT_EQ(shared.GetMemoryUsed(), oneMesh);
}

TEST(UndoHistory, AMeshChangedOutsideTakesItsStepsAndTheGroupsItIsPartOf)
{
  UndoHistory history;
  history.Push(Step("A on mesh1", "mesh1"));
  history.Push(Step("B on mesh2", "mesh2"));
  UndoStep group = Step("Propagate", "", 0);
  group.parts = { Step("part", "mesh3"), Step("part", "mesh1") };
  EXPECT_TRUE(group.IsGroup());
  EXPECT_TRUE(group.Touches("mesh1"));
  EXPECT_FALSE(group.Touches("mesh2"));
  history.Push(std::move(group));
  history.Push(Step("C on mesh1", "mesh1"));
  history.Undo(); // "C" on the redo list
  const size_t mesh2Only = Step("B on mesh2", "mesh2").BytesBesidesMeshes();

  history.DropMesh("mesh1");
  EXPECT_EQ(history.Labels(), (Labels{ "B on mesh2" }));
  EXPECT_FALSE(history.CanRedo());
  EXPECT_EQ(history.GetMemoryUsed(), mesh2Only);
}
