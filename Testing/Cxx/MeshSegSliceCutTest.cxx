// The 2D cut: circles on spheres, on-plane vertices and edges, several loops, open meshes, and
// the face index after vertices move.
#include "MeshSegIcosphere.h"
#include "MeshSegMeshBuilder.h"
#include "MeshSegSliceCut.h"
#include "MeshSegTestUtilities.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

using namespace meshseg;

namespace {

/// Checks the linked structure: next/previous agree, edges map back, no point repeats.
void ExpectConsistent(const SliceCut& cut)
{
  for (size_t i = 0; i < cut.points.size(); ++i)
  {
    const CutPoint& p = cut.points[i];
    if (p.next >= 0)
      EXPECT_EQ(cut.points[p.next].previous, static_cast<int>(i));
    if (p.previous >= 0)
      EXPECT_EQ(cut.points[p.previous].next, static_cast<int>(i));
    EXPECT_EQ(cut.FindByEdge(p.edge), static_cast<int>(i));
    if (p.next < 0 || p.previous < 0)
      EXPECT_FALSE(cut.polylines[p.polyline].closed) << "only open polylines have ends";
  }
  for (size_t line = 0; line < cut.polylines.size(); ++line)
  {
    const auto positions = cut.PolylinePositions(static_cast<int>(line));
    std::set<std::array<double, 3>> distinct;
    for (const Vec3& q : positions)
      distinct.insert({ q[0], q[1], q[2] });
    EXPECT_EQ(distinct.size(), positions.size()) << "a point repeats in polyline " << line;
  }
}

/// A torus about the z axis: major radius R, minor radius r.
SurfaceMesh MakeTorus(double R, double r, int around, int tube)
{
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<int64_t, 3>> triangles;
  for (int i = 0; i < around; ++i)
    for (int j = 0; j < tube; ++j)
    {
      const double u = 2 * M_PI * i / around, v = 2 * M_PI * (j + 0.5) / tube;
      points.push_back({ (R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v) });
    }
  auto index = [&](int i, int j) { return static_cast<int64_t>(((i + around) % around) * tube + (j + tube) % tube); };
  for (int i = 0; i < around; ++i)
    for (int j = 0; j < tube; ++j)
    {
      triangles.push_back({ index(i, j), index(i + 1, j), index(i + 1, j + 1) });
      triangles.push_back({ index(i, j), index(i + 1, j + 1), index(i, j + 1) });
    }
  return BuildSurfaceMesh(points, triangles, "torus");
}

} // namespace

TEST(MeshSegSliceCut, SphereCutIsACircleOfTheRightRadius)
{
  const SurfaceMesh sphere = MakeIcosphere({ 1.0, -2.0, 3.0 }, 50.0, 5);
  const SliceCutter cutter(sphere, Vec3(0, 0, 1), 1.0);
  const double height = 12.3;
  const SliceCut cut = cutter.Cut(3.0 + height);
  ASSERT_EQ(cut.polylines.size(), 1u);
  EXPECT_TRUE(cut.polylines[0].closed);
  EXPECT_GT(cut.polylines[0].size, 100);
  const double radius = std::sqrt(50.0 * 50.0 - height * height);
  for (const CutPoint& p : cut.points)
  {
    EXPECT_NEAR(p.position[2], 3.0 + height, 1e-9);
    // Points lie on the mesh's flat triangles, inside the sphere by at most an edge's sagitta.
    const double r = std::hypot(p.position[0] - 1.0, p.position[1] + 2.0);
    EXPECT_LE(r, radius + 1e-9);
    EXPECT_GT(r, radius - 0.02);
  }
  ExpectConsistent(cut);
}

TEST(MeshSegSliceCut, VerticesAndEdgesOnThePlaneKeepTheLoopClosedWithoutDuplicates)
{
  // The icosphere's equator is made of vertices and edges that lie exactly on z = 0.
  const SurfaceMesh sphere = MakeIcosphere({ 0, 0, 0 }, 10.0, 4);
  size_t onPlane = 0;
  for (const auto vh : sphere.vertices())
    onPlane += sphere.point(vh)[2] == 0.0;
  ASSERT_GT(onPlane, 20u);
  const SliceCut cut = SliceCutter(sphere, Vec3(0, 0, 1), 0.5).Cut(0.0);
  ASSERT_EQ(cut.polylines.size(), 1u);
  EXPECT_TRUE(cut.polylines[0].closed);
  size_t vertexPoints = 0;
  for (const CutPoint& p : cut.points)
  {
    EXPECT_EQ(p.position[2], 0.0);
    vertexPoints += p.vertex >= 0;
  }
  EXPECT_EQ(vertexPoints, onPlane) << "every equator vertex is one cut point";
  ExpectConsistent(cut);
}

TEST(MeshSegSliceCut, CubeCutAtItsTopFaceIsItsFourCorners)
{
  const SurfaceMesh cube = meshseg::testing::MakeTestCube(10.0);
  const double top = M_PI + 10.0;
  const SliceCut cut = SliceCutter(cube, Vec3(0, 0, 1), 1.0).Cut(top);
  ASSERT_EQ(cut.polylines.size(), 1u);
  EXPECT_TRUE(cut.polylines[0].closed);
  EXPECT_EQ(cut.polylines[0].size, 4);
  ExpectConsistent(cut);
  // Touching from above (the bottom face lies in the plane) gives nothing, as case (a).
  EXPECT_TRUE(SliceCutter(cube, Vec3(0, 0, 1), 1.0).Cut(M_PI).points.empty());
}

TEST(MeshSegSliceCut, TorusGivesTwoLoops)
{
  const SurfaceMesh torus = MakeTorus(30.0, 10.0, 96, 48);
  for (const Vec3& normal : { Vec3(0, 0, 1), Vec3(1, 0, 0) })
  {
    const SliceCut cut = SliceCutter(torus, normal, 1.0).Cut(0.25);
    ASSERT_EQ(cut.polylines.size(), 2u);
    EXPECT_TRUE(cut.polylines[0].closed);
    EXPECT_TRUE(cut.polylines[1].closed);
    ExpectConsistent(cut);
  }
}

TEST(MeshSegSliceCut, OpenMeshGivesOpenPolylines)
{
  SurfaceMesh hemisphere = MakeIcosphere({ 0, 0, 0 }, 10.0, 4);
  hemisphere.request_vertex_status();
  for (const auto fh : hemisphere.faces())
    if (hemisphere.calc_face_centroid(fh)[2] < 0.0)
      hemisphere.delete_face(fh, true);
  hemisphere.garbage_collection();
  const SliceCut cut = SliceCutter(hemisphere, Vec3(1, 0, 0), 1.0).Cut(0.3);
  ASSERT_EQ(cut.polylines.size(), 1u);
  EXPECT_FALSE(cut.polylines[0].closed);
  const CutPolyline& line = cut.polylines[0];
  EXPECT_EQ(cut.points[line.first].previous, -1);
  int last = line.first;
  for (int n = 1; n < line.size; ++n)
    last = cut.points[last].next;
  EXPECT_EQ(cut.points[last].next, -1);
  EXPECT_NEAR(cut.points[line.first].position[2], 0.0, 0.5) << "the ends lie on the border";
  ExpectConsistent(cut);
}

TEST(MeshSegSliceCut, IndexFollowsMovedVertices)
{
  SurfaceMesh sphere = MakeIcosphere({ 0, 0, 0 }, 20.0, 4);
  SliceCutter cutter(sphere, Vec3(0, 0, 1), 1.0);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> shift(-6.0, 6.0);
  for (int round = 0; round < 20; ++round)
  {
    std::vector<int> moved;
    for (int i = 0; i < 50; ++i)
    {
      const int v = static_cast<int>(random() % sphere.n_vertices());
      sphere.set_point(SurfaceMesh::VertexHandle(v), sphere.point(SurfaceMesh::VertexHandle(v)) + Vec3(0, 0, shift(random)));
      moved.push_back(v);
    }
    cutter.VerticesMoved(moved);
    for (double offset : { -15.5, -3.25, 0.0, 7.75, 18.0 })
    {
      const SliceCut incremental = cutter.Cut(offset);
      const SliceCut fresh = SliceCutter(sphere, Vec3(0, 0, 1), 1.0).Cut(offset);
      ASSERT_EQ(incremental.points.size(), fresh.points.size()) << "round " << round << " offset " << offset;
      ASSERT_EQ(incremental.polylines.size(), fresh.polylines.size());
      for (const CutPoint& p : fresh.points)
      {
        const int same = incremental.FindByEdge(p.edge);
        ASSERT_GE(same, 0);
        EXPECT_EQ(incremental.points[same].position, p.position);
      }
    }
  }
}

TEST(MeshSegSliceCut, APatchBuiltOnceKeepsTheIndexAndTheNormalsAsOpenMeshWould)
{
  // A drag builds the patch of its area at the press and moves those vertices again and again.
  SurfaceMesh sphere = MakeIcosphere({ 0, 0, 0 }, 20.0, 4);
  sphere.update_normals();
  SliceCutter cutter(sphere, Vec3(0, 0, 1), 1.0);
  std::vector<int> area;
  for (const auto vh : sphere.vertices())
    if ((sphere.point(vh) - Vec3(20, 0, 0)).norm() < 9.0)
      area.push_back(vh.idx());
  VertexPatchBuilder builder;
  VertexPatch patch;
  builder.Build(sphere, area, patch);
  EXPECT_EQ(patch.movedVertices, area);
  EXPECT_GT(patch.normalVertices.size(), area.size()) << "the ring around the area changes its normals too";
  const std::vector<Vec3> before = [&] {
    std::vector<Vec3> p;
    for (const auto vh : sphere.vertices())
      p.push_back(sphere.point(vh));
    return p;
  }();
  std::mt19937 random(3);
  std::uniform_real_distribution<double> shift(-4.0, 4.0);
  for (int move = 0; move < 10; ++move)
  {
    const Vec3 d(shift(random), shift(random), shift(random));
    for (int v : area) // from the press positions, as a drag's moves are
    {
      const double w = std::exp(-(before[v] - Vec3(20, 0, 0)).sqrnorm() / 20.0);
      sphere.set_point(SurfaceMesh::VertexHandle(v), before[v] + d * w);
    }
    UpdatePatchNormals(sphere, patch);
    cutter.VerticesMoved(patch);
    SurfaceMesh reference = sphere;
    reference.update_normals();
    for (const auto vh : sphere.vertices())
      ASSERT_EQ(sphere.normal(vh), reference.normal(vh)) << "vertex " << vh.idx() << ", move " << move;
    for (const auto fh : sphere.faces())
      ASSERT_EQ(sphere.normal(fh), reference.normal(fh)) << "face " << fh.idx() << ", move " << move;
    for (double offset : { -3.25, 0.0, 4.5 })
    {
      const SliceCut incremental = cutter.Cut(offset);
      const SliceCut fresh = SliceCutter(sphere, Vec3(0, 0, 1), 1.0).Cut(offset);
      ASSERT_EQ(incremental.points.size(), fresh.points.size()) << "move " << move << " offset " << offset;
      for (const CutPoint& p : fresh.points)
        ASSERT_GE(incremental.FindByEdge(p.edge), 0);
    }
  }
}

TEST(MeshSegSliceCut, BadParametersThrow)
{
  const SurfaceMesh sphere = MakeIcosphere({ 0, 0, 0 }, 10.0, 1);
  EXPECT_THROW(SliceCutter(sphere, Vec3(0, 0, 2), 1.0), std::invalid_argument);
  EXPECT_THROW(SliceCutter(sphere, Vec3(0, 0, 1), 0.0), std::invalid_argument);
  EXPECT_TRUE(SliceCutter(sphere, Vec3(0, 0, 1), 1.0).Cut(500.0).points.empty());
}
