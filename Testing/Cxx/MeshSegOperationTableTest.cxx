// The operation table (MeshSegOperation.h): every row's name, validation and JSON, and every row
// replays what the logic recorded, bit for bit.

#include "MeshSegLogicTestUtilities.h"
#include "MeshSegOperation.h"

#include <gtest/gtest.h>

#include <set>

using namespace meshseg;
using meshseg::testing::LogicFixture;

namespace {

const OperationKind AllKinds[] = { OperationKind::Deform,    OperationKind::Translate, OperationKind::Rotate,
                                   OperationKind::Scale,     OperationKind::Smooth,    OperationKind::Subdivide,
                                   OperationKind::Decimate,  OperationKind::Interpolate, OperationKind::SetMesh,
                                   OperationKind::Propagate, OperationKind::TrackMesh, OperationKind::MeshFromLabelmap,
                                   OperationKind::GrowFromClick, OperationKind::DeformToOutline };

struct MeshState
{
  std::vector<OpenMesh::Vec3d> positions;
  size_t faces = 0;
  bool operator==(const MeshState& other) const { return positions == other.positions && faces == other.faces; }
};

MeshState StateOf(const LogicFixture& f) { return { f.Positions(), f.mesh->GetMesh().n_faces() }; }

} // namespace

TEST(MeshSegOperationTable, NamesRoundTripAndOnlyTheSingleMeshKindsReplay)
{
  std::set<std::string> names;
  for (OperationKind kind : AllKinds)
  {
    const std::string name = OperationName(kind);
    EXPECT_TRUE(names.insert(name).second) << name << " is the name of two kinds";
    EXPECT_EQ(OperationKindFromName(name), kind) << name;
  }
  EXPECT_THROW(OperationKindFromName("explode"), std::invalid_argument);
  EXPECT_THROW(OperationName(static_cast<OperationKind>(99)), std::invalid_argument);

  const std::vector<std::string> replayable{ "deform", "translate", "rotate", "scale",
                                             "smooth", "subdivide", "decimate", "interpolate", "deform_to_outline" };
  EXPECT_EQ(OperationTypes(), replayable);
  for (OperationKind kind :
       { OperationKind::SetMesh, OperationKind::Propagate, OperationKind::TrackMesh, OperationKind::MeshFromLabelmap,
         OperationKind::GrowFromClick })
  {
    EXPECT_FALSE(IsReplayable(kind)) << OperationName(kind);
    OperationRecord record;
    record.kind = kind;
    EXPECT_THROW(ValidateOperation(record), std::invalid_argument) << OperationName(kind);
  }
  for (OperationKind kind : AllKinds)
    EXPECT_EQ(IsMotion(kind), kind == OperationKind::Deform || kind == OperationKind::Translate ||
                                kind == OperationKind::Rotate || kind == OperationKind::Scale ||
                                kind == OperationKind::DeformToOutline)
      << OperationName(kind);
}

TEST(MeshSegOperationTable, JsonWithAnUnknownOrMultiMeshKindIsRefused)
{
  EXPECT_THROW(OperationFromJson(R"({"type": "explode"})"), std::invalid_argument);
  EXPECT_THROW(OperationFromJson(R"({"type": "set_mesh", "label": "Set the mesh"})"), std::invalid_argument);
  EXPECT_THROW(OperationsFromJson(R"([{"type": "translate", "vector": [1, 0, 0]}, {"type": "track_mesh"}])"),
               std::invalid_argument);
  EXPECT_THROW(OperationFromJson(R"({"vector": [1, 0, 0]})"), std::invalid_argument) << "no type";
  const OperationRecord translate = OperationFromJson(R"({"type": "translate", "vector": [1, 2, 3]})");
  EXPECT_EQ(translate.kind, OperationKind::Translate);
  EXPECT_EQ(*translate.vector, (OperationRecord::Point{ 1, 2, 3 }));
}

TEST(MeshSegOperationTable, EveryRowReplaysWhatTheLogicRecorded)
{
  LogicFixture recorded;
  DeformationSettings settings;
  settings.kernelSize = 8.0;
  settings.stickyEdges = false;
  recorded.logic->StartRecording();
  std::vector<MeshState> after;
  recorded.logic->Deform(2, 32, Vec3(20.0, 0.0, 0.5), Vec3(23.0, 1.0, 0.5), settings);
  after.push_back(StateOf(recorded));
  std::vector<Vec3> ellipse; // an outline on the same slice, with the automatic kernel
  for (int i = 0; i < 24; ++i)
    ellipse.emplace_back(22.0 * std::cos(i * M_PI / 12.0), 19.0 * std::sin(i * M_PI / 12.0), 0.5);
  recorded.logic->DeformToOutline(2, 32, ellipse);
  after.push_back(StateOf(recorded));
  recorded.logic->Translate(Vec3(0.5, -0.25, 1.0));
  after.push_back(StateOf(recorded));
  recorded.logic->Rotate(Vec3(0.0, 1.0, 1.0), 12.0);
  after.push_back(StateOf(recorded));
  recorded.logic->Scale(1.05);
  after.push_back(StateOf(recorded));
  recorded.logic->Smooth(SmoothingMethod::Umbrella, 2, { 0, 1, 2, 3, 4, 5, 6, 7 });
  after.push_back(StateOf(recorded));
  std::vector<int> ring; // interpolation from vertex 0's neighbours
  for (const auto vh : recorded.mesh->GetMesh().vv_range(SurfaceMesh::VertexHandle(0)))
    ring.push_back(vh.idx());
  recorded.logic->Interpolate(0, ring);
  after.push_back(StateOf(recorded));
  recorded.logic->Subdivide({ 0, 1, 2, 3 });
  after.push_back(StateOf(recorded));
  recorded.logic->Decimate();
  after.push_back(StateOf(recorded));
  const std::vector<OperationRecord> records = recorded.logic->StopRecording();
  ASSERT_EQ(records.size(), after.size());

  std::set<std::string> kinds;
  for (const OperationRecord& record : records)
    kinds.insert(OperationName(record.kind));
  EXPECT_EQ(kinds, std::set<std::string>(OperationTypes().begin(), OperationTypes().end()))
    << "the session records every replayable kind";

  // The same start mesh, each record read back from its JSON and replayed.
  LogicFixture replayed;
  ASSERT_EQ(StateOf(replayed), MeshState({ LogicFixture().Positions(), LogicFixture().mesh->GetMesh().n_faces() }));
  for (size_t i = 0; i < records.size(); ++i)
  {
    const OperationRecord record = OperationFromJson(OperationToJson(records[i]));
    EXPECT_EQ(replayed.logic->ApplyRecorded(record), records[i].label) << OperationName(record.kind);
    EXPECT_TRUE(StateOf(replayed) == after[i]) << OperationName(record.kind) << " did not replay bit for bit";
  }
}

TEST(MeshSegOperationTable, ReplayCallsTheTargetWithTheRecordedNumbers)
{
  struct Calls final : OperationTarget
  {
    std::vector<std::string> log;
    std::string Deform(const OperationRecord& r) override { return Log("deform k=" + std::to_string(r.kernelSize)); }
    std::string Translate(const Point& v) override { return Log("translate " + std::to_string(v[1])); }
    std::string Rotate(const Point& axis, double angle, const std::optional<Point>& centre) override
    {
      return Log("rotate " + std::to_string(axis[2]) + " " + std::to_string(angle) + (centre ? " about" : ""));
    }
    std::string Scale(double factor, const std::optional<Point>&) override { return Log("scale " + std::to_string(factor)); }
    std::string Smooth(const std::string& method, int iterations, const std::vector<int>& vertices) override
    {
      return Log("smooth " + method + " " + std::to_string(iterations) + " " + std::to_string(vertices.size()));
    }
    std::string Subdivide(const std::vector<int>& faces, bool uniform) override
    {
      return Log("subdivide " + std::to_string(faces.size()) + (uniform ? " uniform" : ""));
    }
    std::string Decimate(double threshold) override { return Log("decimate " + std::to_string(threshold)); }
    std::string Interpolate(int vertex, const std::vector<int>& sampling) override
    {
      return Log("interpolate " + std::to_string(vertex) + " " + std::to_string(sampling.size()));
    }
    std::string DeformToOutline(const OperationRecord& r) override
    {
      return Log("outline " + std::to_string(r.outline.size()) + (r.closed ? " closed" : " open") + " s=" +
                 std::to_string(r.strength));
    }
    std::string Log(const std::string& call)
    {
      this->log.push_back(call);
      return call;
    }
  } target;
  const char* json = R"([
    {"type": "deform", "slice_axis": 2, "slice_index": 3, "press": [0, 0, 0], "release": [1, 0, 0],
     "method": "simple", "attenuation": "gauss", "kernel_size": 6},
    {"type": "translate", "vector": [0, 2, 0]},
    {"type": "rotate", "axis": [0, 0, 1], "angle_degrees": 15, "center": [1, 1, 1]},
    {"type": "scale", "factor": 1.5},
    {"type": "smooth", "smoothing": "barycentre", "iterations": 3, "vertices": [4, 5]},
    {"type": "subdivide", "faces": [], "uniform": true},
    {"type": "decimate", "threshold": 0.25},
    {"type": "interpolate", "vertex": 7, "vertices": [1, 2, 3]},
    {"type": "deform_to_outline", "slice_axis": 2, "slice_index": 3, "outline": [[0, 0, 0], [1, 0, 0]],
     "closed": false, "strength": 0.5, "attenuation": "gauss", "kernel_size": 4}])";
  for (const OperationRecord& record : OperationsFromJson(json))
    ReplayOperation(record, target);
  const std::vector<std::string> expected{ "deform k=6.000000",     "translate 2.000000",
                                           "rotate 1.000000 15.000000 about", "scale 1.500000",
                                           "smooth barycentre 3 2", "subdivide 0 uniform",
                                           "decimate 0.250000",     "interpolate 7 3",
                                           "outline 2 open s=0.500000" };
  EXPECT_EQ(target.log, expected);
  OperationRecord multiMesh;
  multiMesh.kind = OperationKind::Propagate;
  EXPECT_THROW(ReplayOperation(multiMesh, target), std::invalid_argument);
}
