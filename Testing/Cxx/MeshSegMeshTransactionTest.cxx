// MeshTransaction on its own: the before-state it keeps, the undo step it makes, its checks, and a
// rollback that puts the mesh back bit for bit (the one commit path's "or changes nothing").

#include "MeshSegIcosphere.h"
#include "MeshSegMeshTransaction.h"
#include "MeshSegSelfIntersection.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

using namespace meshseg;

namespace {

std::vector<Vec3> Points(const SurfaceMesh& mesh)
{
  std::vector<Vec3> points;
  for (const auto vh : mesh.vertices())
    points.push_back(mesh.point(vh));
  return points;
}

void Move(SurfaceMesh& mesh, int vertex, const Vec3& by)
{
  const SurfaceMesh::VertexHandle vh(vertex);
  mesh.set_point(vh, mesh.point(vh) + by);
}

} // namespace

TEST(MeshTransaction, KeepsEachVertexsFirstPositionAndRollsBackBitForBit)
{
  SurfaceMesh mesh = MakeIcosphere({ 0, 0, 0 }, 10.0, 3);
  const std::vector<Vec3> original = Points(mesh);
  MeshTransaction transaction(mesh);
  EXPECT_TRUE(transaction.Empty());
  transaction.WillMove({ 0, 1, 2 });
  Move(mesh, 0, { 0.1, 0, 0 });
  Move(mesh, 1, { 0, 0.2, 0 });
  transaction.WillMove(0); // moved already: its first position stays the one kept
  Move(mesh, 0, { 0.3, 0, 0 });
  EXPECT_EQ(transaction.Moved(), (std::vector<int>{ 0, 1, 2 }));
  EXPECT_EQ(transaction.Before()[0], original[0]);
  EXPECT_FALSE(transaction.Empty());
  EXPECT_FALSE(transaction.ChangesTopology());

  const UndoStep step = transaction.MakeStep();
  EXPECT_EQ(step.vertices, (std::vector<int>{ 0, 1, 2 }));
  EXPECT_EQ(step.before[0], original[0]);
  EXPECT_EQ(step.after[0], mesh.point(SurfaceMesh::VertexHandle(0)));
  EXPECT_EQ(step.after[2], original[2]); // announced, not moved
  EXPECT_FALSE(step.ChangesTopology());

  transaction.Rollback();
  EXPECT_EQ(Points(mesh), original);
}

TEST(MeshTransaction, IsEmptyWhenEveryVertexIsBackWhereItWas)
{
  SurfaceMesh mesh = MakeIcosphere({ 0, 0, 0 }, 10.0, 2);
  MeshTransaction transaction(mesh);
  const Vec3 before = mesh.point(SurfaceMesh::VertexHandle(5));
  transaction.WillMove(5);
  Move(mesh, 5, { 1, 0, 0 });
  EXPECT_FALSE(transaction.Empty());
  mesh.set_point(SurfaceMesh::VertexHandle(5), before);
  EXPECT_TRUE(transaction.Empty());
}

TEST(MeshTransaction, KeepBeforeRecordsAVertexMovedElsewhereOnce)
{
  SurfaceMesh mesh = MakeIcosphere({ 0, 0, 0 }, 10.0, 2);
  MeshTransaction transaction(mesh);
  const Vec3 was = mesh.point(SurfaceMesh::VertexHandle(7));
  Move(mesh, 7, { 0, 0, 1 }); // a stage that moved it on its own (Sticky Edges does)
  transaction.KeepBefore(7, was);
  transaction.KeepBefore(7, Vec3(99, 99, 99)); // known: ignored
  ASSERT_EQ(transaction.Moved().size(), 1u);
  EXPECT_EQ(transaction.Before()[0], was);
  transaction.Rollback();
  EXPECT_EQ(mesh.point(SurfaceMesh::VertexHandle(7)), was);
}

TEST(MeshTransaction, VerifyRefusesANonFinitePosition)
{
  SurfaceMesh mesh = MakeIcosphere({ 0, 0, 0 }, 10.0, 2);
  MeshTransaction transaction(mesh);
  transaction.WillMove(3);
  Move(mesh, 3, { 0.5, 0, 0 });
  EXPECT_NO_THROW(transaction.Verify(nullptr));
  mesh.set_point(SurfaceMesh::VertexHandle(3), Vec3(std::numeric_limits<double>::quiet_NaN(), 0, 0));
  EXPECT_THROW(transaction.Verify(nullptr), std::runtime_error);
}

TEST(MeshTransaction, ATopologyChangeKeepsTheMeshBeforeAndIsChecked)
{
  SurfaceMesh mesh = MakeIcosphere({ 0, 0, 0 }, 10.0, 2);
  const std::vector<Vec3> original = Points(mesh);
  MeshTransaction transaction(mesh);
  // A position change first, then the topology change: the mesh before is the original one.
  transaction.WillMove(0);
  Move(mesh, 0, { 0.5, 0, 0 });
  transaction.ReplaceMesh(std::make_shared<SurfaceMesh>(MakeIcosphere({ 0, 0, 0 }, 10.0, 3)));
  EXPECT_TRUE(transaction.ChangesTopology());
  EXPECT_FALSE(transaction.Empty());
  EXPECT_EQ(transaction.Result().n_faces(), 1280u);
  EXPECT_NO_THROW(transaction.Verify(nullptr));
  const UndoStep step = transaction.MakeStep();
  ASSERT_TRUE(step.ChangesTopology());
  EXPECT_EQ(Points(*step.meshBefore), original);
  EXPECT_EQ(step.meshAfter->n_faces(), 1280u);

  // The same faces again is no change.
  MeshTransaction same(mesh);
  same.ReplaceMesh(std::make_shared<SurfaceMesh>(mesh));
  EXPECT_TRUE(same.Empty());

  // A closed mesh made open is refused; a rollback drops the change.
  auto open = std::make_shared<SurfaceMesh>(MakeIcosphere({ 0, 0, 0 }, 10.0, 2));
  open->request_face_status();
  open->request_edge_status();
  open->request_vertex_status();
  open->delete_face(open->face_handle(0), false);
  open->garbage_collection();
  MeshTransaction opening(mesh);
  opening.ReplaceMesh(open);
  EXPECT_THROW(opening.Verify(nullptr), std::runtime_error);
  opening.Rollback();
  EXPECT_FALSE(opening.ChangesTopology());
  EXPECT_EQ(mesh.n_faces(), 320u);
}

TEST(MeshTransaction, VerifyWithTheGuardRefusesMoreIntersectingTriangles)
{
  SurfaceMesh mesh = MakeIcosphere({ 0, 0, 0 }, 10.0, 2);
  auto folded = std::make_shared<SurfaceMesh>(mesh);
  // One vertex pushed through the sphere and out of the far side: its fan crosses the surface.
  folded->set_point(SurfaceMesh::VertexHandle(0), -1.5 * folded->point(SurfaceMesh::VertexHandle(0)));
  ASSERT_GT(CountSelfIntersections(*folded), 0u);
  SelfIntersectionFinder finder;
  MeshTransaction transaction(mesh);
  transaction.ReplaceMesh(folded);
  EXPECT_NO_THROW(transaction.Verify(nullptr)); // the guard off: not counted
  EXPECT_THROW(transaction.Verify(&finder), std::runtime_error);
}
