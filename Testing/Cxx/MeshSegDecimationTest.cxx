// Decimation after Hussain et al. (sec. 4.11): flat regions lose vertices, sharp features stay,
// the surface stays close, closed and manifold, and no triangle turns over.
#include "MeshSegDecimation.h"
#include "MeshSegIcosphere.h"
#include "MeshSegMeshInvariants.h"
#include "MeshSegSurfaceDistance.h"
#include "MeshSegTestUtilities.h"

#include <gtest/gtest.h>

using namespace meshseg;
using namespace meshseg::testing;

TEST(MeshSegDecimation, FlatFacesOfACubeLoseTheirInnerVerticesAndTheEdgesStay)
{
  const double size = 10.0;
  const SurfaceMesh before = MakeGridCube(8, size);
  SurfaceMesh mesh = before;
  const DecimationResult result = DecimateMesh(mesh);
  EXPECT_GT(result.collapses, 0u);
  EXPECT_LT(mesh.n_vertices(), before.n_vertices() / 2);
  EXPECT_EQ(result.verticesAfter, mesh.n_vertices());
  EXPECT_TRUE(MeshInvariantViolation(mesh, true).empty());
  // The cube is the same: volume, every vertex on its surface, all 8 corners kept.
  EXPECT_NEAR(EnclosedVolume(mesh), size * size * size, 1e-9);
  int corners = 0;
  for (const auto vh : mesh.vertices())
  {
    const auto& p = mesh.point(vh);
    const double largest = std::max({ std::abs(p[0]), std::abs(p[1]), std::abs(p[2]) });
    EXPECT_NEAR(largest, size / 2, 1e-9);
    corners += std::abs(std::abs(p[0]) - 5) < 1e-9 && std::abs(std::abs(p[1]) - 5) < 1e-9 &&
      std::abs(std::abs(p[2]) - 5) < 1e-9;
  }
  EXPECT_EQ(corners, 8);
  EXPECT_LT(MeasureSurfaceDistance(mesh, before).hausdorff, 1e-9);
}

TEST(MeshSegDecimation, ASphereStaysCloseClosedManifoldAndUnflipped)
{
  const double radius = 10.0;
  const SurfaceMesh before = MakeIcosphere({ 0, 0, 0 }, radius, 5);
  SurfaceMesh mesh = before;
  const DecimationResult result = DecimateMesh(mesh);
  EXPECT_LT(mesh.n_vertices(), before.n_vertices() * 9 / 10) << "the fine sphere is nearly flat per one-ring";
  EXPECT_GT(mesh.n_vertices(), 500u);
  EXPECT_GT(result.rounds, 0);
  EXPECT_TRUE(MeshInvariantViolation(mesh, true).empty());
  EXPECT_EQ(static_cast<int>(mesh.n_vertices()) - static_cast<int>(mesh.n_edges()) + static_cast<int>(mesh.n_faces()), 2);
  // The stated bound: the Hausdorff distance to the input stays under 1 % of the radius.
  const SurfaceDistance distance = MeasureSurfaceDistance(mesh, before);
  EXPECT_LT(distance.hausdorff, 0.01 * radius);
  for (const auto fh : mesh.faces())
  {
    auto it = mesh.cfv_iter(fh);
    const auto a = mesh.point(*it), b = mesh.point(*++it), c = mesh.point(*++it);
    EXPECT_GT(((b - a) % (c - a)) | (a + b + c), 0.0) << "face " << fh.idx() << " turned over";
  }
}

TEST(MeshSegDecimation, SharpFeaturesAreNotDecimated)
{
  SurfaceMesh coarse = MakeIcosphere({ 0, 0, 0 }, 10.0, 1); // one-rings spread by about 20 degrees
  const size_t vertices = coarse.n_vertices();
  const DecimationResult result = DecimateMesh(coarse);
  EXPECT_EQ(result.collapses, 0u);
  EXPECT_EQ(coarse.n_vertices(), vertices);
}

TEST(MeshSegDecimation, BadThreshold)
{
  SurfaceMesh mesh = MakeIcosphere({ 0, 0, 0 }, 10.0, 2);
  EXPECT_THROW(DecimateMesh(mesh, 0.0), std::invalid_argument);
  EXPECT_THROW(DecimateMesh(mesh, 1.5), std::invalid_argument);
  EXPECT_THROW(DecimateMesh(mesh, NAN), std::invalid_argument);
  EXPECT_EQ(mesh.n_vertices(), 162u);
}

TEST(MeshSegDecimation, AnOpenSheetKeepsItsBorderAndArea)
{
  const SurfaceMesh before = MakeFlatGrid(10, 1.0);
  SurfaceMesh mesh = before;
  DecimateMesh(mesh);
  EXPECT_LT(mesh.n_vertices(), before.n_vertices() / 2);
  EXPECT_TRUE(MeshInvariantViolation(mesh, false).empty());
  size_t border = 0;
  double area = 0.0;
  for (const auto eh : mesh.edges())
    border += mesh.is_boundary(eh);
  for (const auto fh : mesh.faces())
  {
    auto it = mesh.cfv_iter(fh);
    const auto a = mesh.point(*it), b = mesh.point(*++it), c = mesh.point(*++it);
    const auto n = (b - a) % (c - a);
    EXPECT_GT(n[2], 0.0) << "no face turned over";
    area += 0.5 * n.norm();
  }
  EXPECT_EQ(border, 40u) << "the border vertices stay, and so does the outline";
  EXPECT_NEAR(area, 100.0, 1e-9) << "no hole";
  for (const auto vh : mesh.vertices())
    EXPECT_EQ(mesh.point(vh)[2], 0.0);
}
