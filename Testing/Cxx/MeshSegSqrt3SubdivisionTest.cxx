// Sqrt(3) subdivision (sec. 4.10): uniform, adaptive over marked faces with feature edges kept,
// the whole-mesh criterion of sec. 4.15.3, and borders.
#include "MeshSegIcosphere.h"
#include "MeshSegMeshInvariants.h"
#include "MeshSegSqrt3Subdivision.h"
#include "MeshSegTestUtilities.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <set>

using namespace meshseg;
using namespace meshseg::testing;
using VH = SurfaceMesh::VertexHandle;

namespace {

std::array<int, 3> SortedCorners(const SurfaceMesh& mesh, SurfaceMesh::FaceHandle fh)
{
  std::array<int, 3> corners{};
  int i = 0;
  for (const auto vh : mesh.fv_range(fh))
    corners[i++] = vh.idx();
  std::sort(corners.begin(), corners.end());
  return corners;
}

/// The sum of length x dihedral angle (degrees) over the edges sharper than 40 degrees.
double Sharpness(const SurfaceMesh& mesh)
{
  double total = 0.0;
  for (const auto eh : mesh.edges())
  {
    if (mesh.is_boundary(eh))
      continue;
    const auto n0 = mesh.calc_face_normal(mesh.face_handle(mesh.halfedge_handle(eh, 0)));
    const auto n1 = mesh.calc_face_normal(mesh.face_handle(mesh.halfedge_handle(eh, 1)));
    const double angle = std::acos(std::clamp(n0 | n1, -1.0, 1.0)) * 180.0 / M_PI;
    if (angle > 40.0)
      total += angle * mesh.calc_edge_length(eh);
  }
  return total;
}

/// Total length of the edges whose faces meet at more than 60 degrees, and whether all of them
/// lie on the cube's edges (two coordinates at +-half).
double FeatureLength(const SurfaceMesh& mesh, double half, bool& onCubeEdges)
{
  onCubeEdges = true;
  double length = 0.0;
  for (const auto eh : mesh.edges())
  {
    const auto n0 = mesh.calc_face_normal(mesh.face_handle(mesh.halfedge_handle(eh, 0)));
    const auto n1 = mesh.calc_face_normal(mesh.face_handle(mesh.halfedge_handle(eh, 1)));
    if ((n0 | n1) > 0.5)
      continue;
    const auto h = mesh.halfedge_handle(eh, 0);
    for (const auto vh : { mesh.from_vertex_handle(h), mesh.to_vertex_handle(h) })
    {
      int atFace = 0;
      for (int d = 0; d < 3; ++d)
        atFace += std::abs(std::abs(mesh.point(vh)[d]) - half) < 1e-9;
      onCubeEdges = onCubeEdges && atFace >= 2;
    }
    length += mesh.calc_edge_length(eh);
  }
  return length;
}

bool OnCubeSurface(const SurfaceMesh& mesh, double half)
{
  for (const auto vh : mesh.vertices())
  {
    const auto& p = mesh.point(vh);
    const double largest = std::max({ std::abs(p[0]), std::abs(p[1]), std::abs(p[2]) });
    if (std::abs(largest - half) > 1e-9)
      return false;
  }
  return true;
}

} // namespace

TEST(MeshSegSqrt3Subdivision, UniformTriplesTheFacesAndPlacesVerticesByEq4_14To4_16)
{
  const SurfaceMesh before = MakeIcosphere({ 1, 2, 3 }, 10.0, 2);
  SurfaceMesh mesh = before;
  const SubdivisionResult result = SubdivideSqrt3Uniform(mesh);
  EXPECT_EQ(mesh.n_faces(), 3 * before.n_faces());
  EXPECT_EQ(mesh.n_vertices(), before.n_vertices() + before.n_faces());
  EXPECT_EQ(mesh.n_edges(), 3 * before.n_edges());
  EXPECT_EQ(result.splitFaces, before.n_faces());
  EXPECT_EQ(result.flippedEdges, before.n_edges());
  EXPECT_TRUE(MeshInvariantViolation(mesh, true).empty());
  // Old vertices keep their index and move by eq. 4.15, 4.16.
  for (const auto vh : before.vertices())
  {
    OpenMesh::Vec3d sum(0, 0, 0);
    const double n = before.valence(vh);
    for (const auto wh : before.vv_range(vh))
      sum += before.point(wh);
    const double alpha = (4.0 - 2.0 * std::cos(2.0 * M_PI / n)) / 9.0;
    const OpenMesh::Vec3d expected = before.point(vh) * (1.0 - alpha) + sum * (alpha / n);
    EXPECT_LT((mesh.point(vh) - expected).norm(), 1e-12);
  }
  // New vertex n_v + f sits at the centre of old face f (eq. 4.14) and, after the flips, has
  // valence 6: the old face's three corners and the three neighbouring centres.
  for (const auto fh : before.faces())
  {
    const VH centre(static_cast<int>(before.n_vertices()) + fh.idx());
    OpenMesh::Vec3d sum(0, 0, 0);
    for (const auto vh : before.fv_range(fh))
      sum += before.point(vh);
    EXPECT_LT((mesh.point(centre) - sum / 3.0).norm(), 1e-12);
    EXPECT_EQ(mesh.valence(centre), 6u);
  }
}

TEST(MeshSegSqrt3Subdivision, AdaptiveChangesOnlyTheMarkedFacesAndTheirNeighbours)
{
  const SurfaceMesh before = MakeIcosphere({ 0, 0, 0 }, 10.0, 3);
  SurfaceMesh mesh = before;
  const std::vector<int> marked{ 5, 6, 7, 100 };
  std::set<int> touched; // vertices of the marked faces and of their edge neighbours
  for (int f : marked)
    for (const auto fh : before.ff_range(SurfaceMesh::FaceHandle(f)))
      for (const auto vh : before.fv_range(fh))
        touched.insert(vh.idx());
  const SubdivisionResult result = SubdivideSqrt3Adaptive(mesh, EdgesOfFaces(before, marked));
  EXPECT_GT(result.splitFaces, marked.size());
  EXPECT_EQ(mesh.n_faces(), before.n_faces() + 2 * result.splitFaces);
  EXPECT_TRUE(MeshInvariantViolation(mesh, true).empty());
  std::set<std::array<int, 3>> after;
  for (const auto fh : mesh.faces())
    after.insert(SortedCorners(mesh, fh));
  size_t unchangedFaces = 0;
  for (const auto fh : before.faces())
  {
    const auto corners = SortedCorners(before, fh);
    const bool far = std::none_of(corners.begin(), corners.end(), [&](int v) { return touched.count(v) > 0; });
    if (!far)
      continue;
    ++unchangedFaces;
    EXPECT_TRUE(after.count(corners)) << "face " << fh.idx() << " shares no vertex with the split faces";
    for (int v : corners)
      EXPECT_EQ(mesh.point(VH(v)), before.point(VH(v)));
  }
  EXPECT_GT(unchangedFaces, before.n_faces() - 100);
}

TEST(MeshSegSqrt3Subdivision, KeepsTheFeatureEdgesOfACube)
{
  const double size = 10.0;
  SurfaceMesh mesh = MakeGridCube(2, size);
  bool onEdges = false;
  ASSERT_NEAR(FeatureLength(mesh, size / 2, onEdges), 12 * size, 1e-9);
  std::vector<int> all(mesh.n_faces());
  std::iota(all.begin(), all.end(), 0);
  size_t thirds = 0;
  for (int step = 0; step < 3; ++step)
  {
    std::vector<int> faces(mesh.n_faces());
    std::iota(faces.begin(), faces.end(), 0);
    thirds += SubdivideSqrt3Adaptive(mesh, EdgesOfFaces(mesh, faces)).splitEdges;
    mesh.update_normals();
    EXPECT_TRUE(MeshInvariantViolation(mesh, true).empty());
    EXPECT_TRUE(OnCubeSurface(mesh, size / 2)) << "step " << step;
    EXPECT_NEAR(FeatureLength(mesh, size / 2, onEdges), 12 * size, 1e-9) << "step " << step;
    EXPECT_TRUE(onEdges);
  }
  EXPECT_EQ(thirds, 24u) << "each of the 24 cube-edge segments is split at its thirds, at the second step only";
}

TEST(MeshSegSqrt3Subdivision, WholeMeshCriterionRoundsSharpEdgesInAtMostFiveSteps)
{
  SurfaceMesh cube = MakeGridCube(3, 10.0);
  const double before = Sharpness(cube);
  ASSERT_NEAR(before, 12 * 10.0 * 90.0, 1e-6);
  const SubdivisionResult result = SubdivideSqrt3WholeMesh(cube);
  EXPECT_GE(result.steps, 1);
  EXPECT_LE(result.steps, 5);
  EXPECT_TRUE(MeshInvariantViolation(cube, true).empty());
  EXPECT_LT(Sharpness(cube), 0.2 * before) << "the cube's edges are rounded";

  SurfaceMesh sphere = MakeIcosphere({ 0, 0, 0 }, 10.0, 3);
  const SurfaceMesh smooth = sphere;
  EXPECT_EQ(SubdivideSqrt3WholeMesh(sphere).steps, 0) << "no edge above 40 degrees";
  EXPECT_EQ(sphere.n_faces(), smooth.n_faces());
}

TEST(MeshSegSqrt3Subdivision, BorderEdgesAreSplitAtTheSecondStep)
{
  SurfaceMesh grid = MakeFlatGrid(3, 1.0);
  const SurfaceMesh before = grid;
  size_t borderEdges = 0;
  for (const auto eh : before.edges())
    borderEdges += before.is_boundary(eh);
  SubdivideSqrt3Uniform(grid);
  size_t afterFirst = 0;
  for (const auto eh : grid.edges())
    afterFirst += grid.is_boundary(eh);
  EXPECT_EQ(afterFirst, borderEdges);
  SubdivideSqrt3Uniform(grid);
  size_t afterSecond = 0;
  for (const auto eh : grid.edges())
    afterSecond += grid.is_boundary(eh);
  EXPECT_EQ(afterSecond, 3 * borderEdges);
  for (const auto vh : before.vertices())
    if (before.is_boundary(vh))
      EXPECT_EQ(grid.point(vh), before.point(vh));
  for (const auto vh : grid.vertices())
    EXPECT_EQ(grid.point(vh)[2], 0.0);
  EXPECT_TRUE(MeshInvariantViolation(grid, false).empty());
}

TEST(MeshSegSqrt3Subdivision, BadArgumentsChangeNothing)
{
  SurfaceMesh mesh = MakeIcosphere({ 0, 0, 0 }, 10.0, 1);
  const size_t faces = mesh.n_faces();
  EXPECT_THROW(SubdivideSqrt3Adaptive(mesh, {}), std::invalid_argument);
  EXPECT_THROW(SubdivideSqrt3Adaptive(mesh, { 0, int(mesh.n_edges()) }), std::out_of_range);
  EXPECT_THROW(EdgesOfFaces(mesh, { -1 }), std::out_of_range);
  EXPECT_THROW(EdgesOfFaces(mesh, {}), std::invalid_argument);
  EXPECT_THROW(SubdivideSqrt3WholeMesh(mesh, 0.0), std::invalid_argument);
  EXPECT_THROW(SubdivideSqrt3WholeMesh(mesh, 40.0, 0), std::invalid_argument);
  EXPECT_EQ(mesh.n_faces(), faces);
}
