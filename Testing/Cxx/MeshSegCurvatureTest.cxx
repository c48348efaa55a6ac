// The curvature normal of eq. 4.32: its scale on a sphere (the unit of the smoothing threshold),
// zero on flat one-rings, and finite values on obtuse and collapsed triangles.
#include "MeshSegCurvature.h"
#include "MeshSegIcosphere.h"
#include "MeshSegTestUtilities.h"

#include <gtest/gtest.h>

#include <algorithm>

using namespace meshseg;
using meshseg::testing::MakeFlatGrid;

TEST(MeshSegCurvature, OnASphereItIsOneThirdOfTheMeanCurvature)
{
  for (double radius : { 5.0, 20.0 })
  {
    const SurfaceMesh sphere = MakeIcosphere({ 1.0, 2.0, 3.0 }, radius, 4);
    std::vector<double> ratios;
    for (const auto vh : sphere.vertices())
    {
      const OpenMesh::Vec3d kn = CurvatureNormal(sphere, vh);
      ratios.push_back(kn.norm() * 3.0 * radius);
      // As eq. 4.32 is written (with its minus sign) it points out of the sphere.
      EXPECT_GT(kn | (sphere.point(vh) - OpenMesh::Vec3d(1.0, 2.0, 3.0)), 0.0);
      // The twelve valence-5 vertices of the icosahedron read about 15 % high.
      EXPECT_NEAR(ratios.back(), 1.0, sphere.valence(vh) == 6 ? 0.03 : 0.16) << "vertex " << vh.idx();
    }
    std::nth_element(ratios.begin(), ratios.begin() + ratios.size() / 2, ratios.end());
    EXPECT_NEAR(ratios[ratios.size() / 2], 1.0, 0.01);
  }
}

TEST(MeshSegCurvature, IsZeroOnAFlatOneRingWhereverTheVertexLies)
{
  SurfaceMesh grid = MakeFlatGrid(6, 1.0);
  const SurfaceMesh::VertexHandle v(3 * 7 + 3);
  grid.set_point(v, OpenMesh::Vec3d(3.3, 2.8, 0.0)); // off the one-ring's centre, in the plane
  EXPECT_LT(CurvatureNormal(grid, v).norm(), 1e-12);
  EXPECT_EQ(CurvatureNormal(grid, SurfaceMesh::VertexHandle(0)).norm(), 0.0) << "a border vertex gets 0";
}

TEST(MeshSegCurvature, StaysFiniteOnObtuseAndCollapsedTriangles)
{
  SurfaceMesh grid = MakeFlatGrid(6, 1.0);
  const SurfaceMesh::VertexHandle v(3 * 7 + 3), neighbour(3 * 7 + 4);
  // Nearly onto a neighbour: needle and obtuse (near 180 degree) triangles.
  grid.set_point(v, OpenMesh::Vec3d(3.999999, 3.0, 0.0));
  const double planar = CurvatureNormal(grid, v).norm();
  EXPECT_TRUE(std::isfinite(planar));
  EXPECT_LT(planar, 0.3) << "a flat one-ring stays below the smoothing threshold, however bad its triangles";
  // On a 0.5 mm grid, lifted out of the plane by half an edge: a spike above the threshold.
  SurfaceMesh fine = MakeFlatGrid(6, 0.5);
  fine.set_point(v, OpenMesh::Vec3d(1.5, 1.5, 0.25));
  EXPECT_GT(CurvatureNormal(fine, v).norm(), 0.3);
  // Exactly onto the neighbour: every triangle of one side has zero area.
  grid.set_point(v, grid.point(neighbour) + OpenMesh::Vec3d(0, 0, 1e-9));
  const double collapsed = CurvatureNormal(grid, v).norm();
  EXPECT_TRUE(std::isfinite(collapsed));
  std::vector<double> magnitudes;
  CurvatureNormalMagnitudes(grid, { v.idx(), 0, 10 }, magnitudes);
  ASSERT_EQ(magnitudes.size(), 3u);
  EXPECT_EQ(magnitudes[0], collapsed);
}

TEST(MeshSegCurvature, ClampsCotangents)
{
  const double bound = 1.0 / std::tan(3.0 * M_PI / 180.0);
  EXPECT_NEAR(ClampedCotangent({ 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }), 0.0, 1e-15);
  EXPECT_NEAR(ClampedCotangent({ 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }), 1.0, 1e-15);
  EXPECT_EQ(ClampedCotangent({ 0, 0, 0 }, { 1, 0, 0 }, { 1, 1e-9, 0 }), bound);
  EXPECT_EQ(ClampedCotangent({ 0, 0, 0 }, { 1, 0, 0 }, { -1, 1e-9, 0 }), -bound);
  EXPECT_EQ(ClampedCotangent({ 0, 0, 0 }, { 0, 0, 0 }, { 1, 0, 0 }), bound) << "a zero-length side";
}
