// Icosphere start mesh: counts, closedness (Euler characteristic 2), radius, orientation.
#include "MeshSegIcosphere.h"
#include "MeshSegMeshBuilder.h"
#include "MeshSegTestUtilities.h"

#include <gtest/gtest.h>

using namespace meshseg;

class IcosphereLevel : public ::testing::TestWithParam<int>
{
};

TEST_P(IcosphereLevel, CountsClosednessRadiusAndOutwardNormals)
{
  const int level = GetParam();
  const std::array<double, 3> centre{ 10.0, -20.0, 30.5 };
  const SurfaceMesh mesh = MakeIcosphere(centre, 50.0, level);
  const size_t power = size_t(1) << (2 * level);
  EXPECT_EQ(mesh.n_faces(), 20 * power);
  EXPECT_EQ(mesh.n_vertices(), 10 * power + 2);
  const MeshCheckReport report = CheckSurfaceMesh(mesh);
  EXPECT_TRUE(report.closed);
  EXPECT_TRUE(report.manifold);
  EXPECT_EQ(report.eulerCharacteristic, 2);
  EXPECT_EQ(report.numberOfZeroAreaFaces, 0u);
  const OpenMesh::Vec3d c(centre[0], centre[1], centre[2]);
  for (const auto vh : mesh.vertices())
    ASSERT_NEAR((mesh.point(vh) - c).norm(), 50.0, 1e-10);
  for (const auto fh : mesh.faces())
  {
    auto it = mesh.cfv_iter(fh);
    const auto a = mesh.point(*it);
    ASSERT_GT(mesh.normal(fh) | (a - c), 0.0) << "face normals point outwards";
  }
  // The enclosed volume approaches the sphere's from below as the level grows.
  const double sphere = 4.0 / 3.0 * M_PI * 50.0 * 50.0 * 50.0;
  const double volume = meshseg::testing::EnclosedVolume(mesh);
  EXPECT_LT(volume, sphere);
  EXPECT_GT(volume, sphere * (level >= 5 ? 0.999 : 0.6));
}

INSTANTIATE_TEST_SUITE_P(Levels, IcosphereLevel, ::testing::Values(0, 1, 2, 3, 4, 5, 6));

TEST(MeshSegIcosphere, LevelFiveIsTheThesisStartSphere)
{
  const SurfaceMesh mesh = MakeIcosphere({ 0, 0, 0 }, 1.0, 5);
  EXPECT_EQ(mesh.n_faces(), 20480u);
  EXPECT_EQ(mesh.n_vertices(), 10242u);
}

TEST(MeshSegIcosphere, BadParametersThrow)
{
  EXPECT_THROW(MakeIcosphere({ 0, 0, 0 }, 0.0, 3), std::invalid_argument);
  EXPECT_THROW(MakeIcosphere({ 0, 0, 0 }, -2.0, 3), std::invalid_argument);
  EXPECT_THROW(MakeIcosphere({ 0, 0, 0 }, NAN, 3), std::invalid_argument);
  EXPECT_THROW(MakeIcosphere({ 0, 0, 0 }, 1.0, -1), std::invalid_argument);
  EXPECT_THROW(MakeIcosphere({ 0, 0, 0 }, 1.0, 9), std::invalid_argument);
  EXPECT_THROW(MakeIcosphere({ 0, INFINITY, 0 }, 1.0, 2), std::invalid_argument);
}
