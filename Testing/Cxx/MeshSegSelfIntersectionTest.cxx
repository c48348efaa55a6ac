// Self-intersection count: none on a clean sphere, some when the surface passes through itself.
#include "MeshSegIcosphere.h"
#include "MeshSegSelfIntersection.h"

#include <gtest/gtest.h>

using namespace meshseg;

TEST(MeshSegSelfIntersection, CleanSphereHasNone)
{
  EXPECT_EQ(CountSelfIntersections(MakeIcosphere({ 0, 0, 0 }, 20.0, 4)), 0u);
}

TEST(MeshSegSelfIntersection, VertexPushedThroughTheOppositeSideIsFound)
{
  SurfaceMesh mesh = MakeIcosphere({ 0, 0, 0 }, 20.0, 3);
  const auto vh = SurfaceMesh::VertexHandle(0);
  mesh.set_point(vh, -1.5 * mesh.point(vh)); // through the centre and out of the far side
  EXPECT_GT(CountSelfIntersections(mesh), 0u);
}

TEST(MeshSegSelfIntersection, TwoOverlappingSpheresInOneMeshIntersect)
{
  SurfaceMesh mesh = MakeIcosphere({ 0, 0, 0 }, 10.0, 2);
  const SurfaceMesh other = MakeIcosphere({ 12, 0.3, 0.2 }, 10.0, 2); // off the mirror plane: crossings in general position
  std::vector<SurfaceMesh::VertexHandle> handles;
  for (const auto vh : other.vertices())
    handles.push_back(mesh.add_vertex(other.point(vh)));
  for (const auto fh : other.faces())
  {
    std::vector<SurfaceMesh::VertexHandle> corners;
    for (const auto vh : other.fv_range(fh))
      corners.push_back(handles[vh.idx()]);
    mesh.add_face(corners);
  }
  EXPECT_GT(CountSelfIntersections(mesh), 10u);
  // Apart, they do not intersect.
  for (const auto& h : handles)
    mesh.set_point(h, mesh.point(h) + SurfaceMesh::Point(30, 0, 0));
  EXPECT_EQ(CountSelfIntersections(mesh), 0u);
}

TEST(MeshSegSelfIntersection, TrianglePairsCrossTouchOrStayApart)
{
  using V = OpenMesh::Vec3d;
  const V t[3] = { V(0, 0, 0), V(2, 0, 0), V(0, 2, 0) };
  const V crossing[3] = { V(0.5, 0.5, -1), V(0.5, 0.5, 1), V(1.5, 1.5, 1) };
  const V touching[3] = { V(0.5, 0.5, 0), V(0.5, 0.5, 1), V(1.5, 1.5, 1) }; // a corner on t
  const V through[3] = { V(0.5, 0.5, -0.01), V(0.5, 0.5, 1), V(1.5, 1.5, 1) }; // a corner just through
  const V above[3] = { V(0.5, 0.5, 0.1), V(0.5, 0.5, 1), V(1.5, 1.5, 1) };
  const V coplanarOverlap[3] = { V(0.5, 0.5, 0), V(3, 0.5, 0), V(0.5, 3, 0) };
  const V coplanarApart[3] = { V(3, 3, 0), V(5, 3, 0), V(3, 5, 0) };
  const V coplanarInside[3] = { V(0.2, 0.2, 0), V(0.4, 0.2, 0), V(0.2, 0.4, 0) };
  EXPECT_TRUE(TrianglesIntersect(t, crossing));
  EXPECT_TRUE(TrianglesIntersect(crossing, t));
  EXPECT_FALSE(TrianglesIntersect(t, touching)) << "touching within rounding is not crossing";
  EXPECT_FALSE(TrianglesIntersect(t, above));
  EXPECT_TRUE(TrianglesIntersect(t, through));
  EXPECT_TRUE(TrianglesIntersect(t, coplanarOverlap));
  EXPECT_FALSE(TrianglesIntersect(t, coplanarApart));
  EXPECT_TRUE(TrianglesIntersect(t, coplanarInside));
  EXPECT_TRUE(TrianglesIntersect(coplanarInside, t));
}
