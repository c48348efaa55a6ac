// The oracle of the optimisation tests: it must notice what it claims to check.
#include "MeshSegIcosphere.h"
#include "MeshSegMeshInvariants.h"
#include "MeshSegTestUtilities.h"

#include <gtest/gtest.h>

using namespace meshseg;

TEST(MeshSegMeshInvariants, HoldOnGoodMeshesAndNoticeEachBreak)
{
  const SurfaceMesh sphere = MakeIcosphere({ 0, 0, 0 }, 5.0, 2);
  EXPECT_EQ(MeshInvariantViolation(sphere, true), "");
  const SurfaceMesh grid = meshseg::testing::MakeFlatGrid(3, 1.0);
  EXPECT_EQ(MeshInvariantViolation(grid, false), "");
  EXPECT_NE(MeshInvariantViolation(grid, true).find("hole"), std::string::npos);

  SurfaceMesh nan = sphere;
  nan.set_point(SurfaceMesh::VertexHandle(7), OpenMesh::Vec3d(0, NAN, 0));
  EXPECT_NE(MeshInvariantViolation(nan, true).find("non-finite"), std::string::npos);

  SurfaceMesh relinked = sphere;
  const auto h = relinked.halfedge_handle(SurfaceMesh::FaceHandle(0));
  relinked.set_next_halfedge_handle(h, relinked.opposite_halfedge_handle(h));
  EXPECT_NE(MeshInvariantViolation(relinked, true).find("linked"), std::string::npos);

  SurfaceMesh outgoing = sphere;
  outgoing.set_halfedge_handle(SurfaceMesh::VertexHandle(3),
                               outgoing.opposite_halfedge_handle(outgoing.halfedge_handle(SurfaceMesh::VertexHandle(3))));
  EXPECT_NE(MeshInvariantViolation(outgoing, true).find("outgoing"), std::string::npos);
}
