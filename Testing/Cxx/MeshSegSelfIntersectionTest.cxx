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
  const SurfaceMesh other = MakeIcosphere({ 12, 0, 0 }, 10.0, 2);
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
