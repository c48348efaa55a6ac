// Self-intersection count: none on a clean sphere, some when the surface passes through itself.
#include "MeshSegIcosphere.h"
#include "MeshSegSelfIntersection.h"

#include <gtest/gtest.h>

#include <array>
#include <random>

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

namespace {

/// Every pair of faces that share no vertex, by TrianglesIntersect alone (no grid): the pairs with
/// at least one face marked in \p counted.
size_t BruteForceCount(const SurfaceMesh& mesh, const std::vector<char>& counted)
{
  std::vector<std::array<int, 3>> corners;
  for (const auto fh : mesh.faces())
  {
    std::array<int, 3> c{};
    int i = 0;
    for (const auto vh : mesh.fv_range(fh))
      c[i++] = vh.idx();
    corners.push_back(c);
  }
  size_t count = 0;
  for (size_t f = 0; f < corners.size(); ++f)
    for (size_t g = f + 1; g < corners.size(); ++g)
    {
      if (!counted[f] && !counted[g])
        continue;
      bool shared = false;
      for (int u : corners[f])
        for (int v : corners[g])
          shared = shared || u == v;
      if (shared)
        continue;
      OpenMesh::Vec3d t[3], u[3];
      for (int c = 0; c < 3; ++c)
      {
        t[c] = mesh.point(SurfaceMesh::VertexHandle(corners[f][c]));
        u[c] = mesh.point(SurfaceMesh::VertexHandle(corners[g][c]));
      }
      count += TrianglesIntersect(t, u);
    }
  return count;
}

} // namespace

TEST(MeshSegSelfIntersection, GridSearchFindsExactlyThePairsOfABruteForceSearch)
{
  // A crumpled sphere: every vertex moved at random by up to a few edge lengths, so that faces of
  // all sizes cross each other in many places.
  SurfaceMesh mesh = MakeIcosphere({ 0, 0, 0 }, 10.0, 3);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> offset(-3.0, 3.0);
  for (const auto vh : mesh.vertices())
    mesh.set_point(vh, mesh.point(vh) + OpenMesh::Vec3d(offset(random), offset(random), offset(random)));
  SelfIntersectionFinder finder;
  const size_t all = BruteForceCount(mesh, std::vector<char>(mesh.n_faces(), 1));
  ASSERT_GT(all, 100u);
  EXPECT_EQ(finder.CountAll(mesh), all);
  // Changed subsets: a patch around one vertex and a random scatter; the same finder reused.
  for (int trial = 0; trial < 4; ++trial)
  {
    std::vector<int> changed;
    std::vector<char> marked(mesh.n_faces(), 0);
    if (trial % 2 == 0)
      changed = FacesAroundVertices(mesh, { trial * 50, trial * 50 + 1, trial * 50 + 2 });
    else
      for (int f = trial; f < static_cast<int>(mesh.n_faces()); f += 7)
        changed.push_back(f);
    for (int f : changed)
      marked[f] = 1;
    EXPECT_EQ(finder.CountChanged(mesh, changed), BruteForceCount(mesh, marked)) << "trial " << trial;
    EXPECT_EQ(finder.CountChanged(mesh, changed, 1), std::min<size_t>(1, BruteForceCount(mesh, marked)));
  }
}

TEST(MeshSegSelfIntersection, TheLocalCountAgreesWithABruteForceCount)
{
  // Random bumps pushed through a sphere; every changed set is compared with all pairs tested.
  std::mt19937 random(3);
  for (int trial = 0; trial < 5; ++trial)
  {
    SurfaceMesh mesh = MakeIcosphere({ 0, 0, 0 }, 5.0, 3);
    std::vector<int> moved;
    for (int i = 0; i < 30; ++i)
    {
      const int v = static_cast<int>(random() % mesh.n_vertices());
      mesh.set_point(SurfaceMesh::VertexHandle(v), mesh.point(SurfaceMesh::VertexHandle(v)) * -0.8);
      moved.push_back(v);
    }
    const std::vector<int> faces = FacesAroundVertices(mesh, moved);
    std::vector<char> changed(mesh.n_faces(), 0);
    for (int f : faces)
      changed[f] = 1;
    const size_t brute = BruteForceCount(mesh, changed);
    SelfIntersectionFinder finder;
    EXPECT_EQ(finder.CountChanged(mesh, faces), brute) << "trial " << trial;
    EXPECT_GT(brute, 0u);
  }
}
