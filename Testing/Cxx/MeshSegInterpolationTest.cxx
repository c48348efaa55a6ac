// Interpolation between slices (sec. 4.9): the weights of eq. 4.12 and the lifted valley.
#include "MeshSegInterpolation.h"
#include "MeshSegTestUtilities.h"

#include <gtest/gtest.h>

using namespace meshseg;
using namespace meshseg::testing;
using VH = SurfaceMesh::VertexHandle;

namespace {
int GridVertex(int n, int i, int j) { return j * (n + 1) + i; }
} // namespace

TEST(MeshSegInterpolation, LiftsAnArtificialValley)
{
  // A flat sheet with a valley along x = 10 between two "slices" at x = 6 and x = 14.
  const int n = 20;
  SurfaceMesh grid = MakeFlatGrid(n, 1.0);
  for (const auto vh : grid.vertices())
  {
    const double dx = std::abs(grid.point(vh)[0] - 10.0);
    if (dx < 4.0)
      grid.set_point(vh, grid.point(vh) - OpenMesh::Vec3d(0, 0, 3.0 * std::cos(dx / 4.0 * M_PI / 2)));
  }
  grid.update_normals();
  const int bottom = GridVertex(n, 10, 10);
  const std::vector<int> samples{ GridVertex(n, 6, 10), GridVertex(n, 14, 10), GridVertex(n, 10, 6),
                                  GridVertex(n, 10, 14) };
  // The samples at (10, 6) and (10, 14) lie in the valley, nearer than the two on the slices.
  const double before = grid.point(VH(bottom))[2];
  const double neighbourBefore = grid.point(VH(GridVertex(n, 10, 11)))[2];
  ASSERT_NEAR(before, -3.0, 1e-12);
  DeformationAreaFinder finder;
  const SurfaceMesh valley = grid;
  const InterpolationResult result = InterpolateVertex(grid, bottom, samples, finder);
  double total = 0.0;
  const OpenMesh::Vec3d p0(10, 10, -3);
  std::vector<double> squared;
  for (int s : samples)
  {
    squared.push_back((valley.point(VH(s)) - p0).sqrnorm());
    total += squared.back();
  }
  OpenMesh::Vec3d expected(0, 0, 0);
  for (size_t i = 0; i < samples.size(); ++i)
    expected += valley.point(VH(samples[i])) * ((total - squared[i]) / (total * 3.0)); // eq. 4.12
  EXPECT_LT((grid.point(VH(bottom)) - expected).norm(), 1e-9) << "the vertex lands on the eq. 4.11 position";
  EXPECT_GT(grid.point(VH(bottom))[2], before + 1.0) << "the valley is lifted";
  EXPECT_GT(grid.point(VH(GridVertex(n, 10, 11)))[2], neighbourBefore + 0.5) << "its neighbours follow";
  EXPECT_NEAR(result.kernelSize, std::sqrt(*std::max_element(squared.begin(), squared.end())), 1e-12);
  EXPECT_EQ(result.moved.size(), result.before.size());
  EXPECT_NE(std::find(result.moved.begin(), result.moved.end(), bottom), result.moved.end());
}

TEST(MeshSegInterpolation, WeightsOfEq4_12)
{
  // Samples at distances 1 and 3 from the vertex: S = 10, w = 9/10 and 1/10.
  SurfaceMesh grid = MakeFlatGrid(8, 1.0);
  grid.update_normals();
  const int v = GridVertex(8, 4, 4), a = GridVertex(8, 5, 4), b = GridVertex(8, 4, 1);
  DeformationAreaFinder finder;
  const OpenMesh::Vec3d pv = grid.point(VH(v)), pa = grid.point(VH(a)), pb = grid.point(VH(b));
  const InterpolationResult result = InterpolateVertex(grid, v, { a, b, a }, finder);
  const OpenMesh::Vec3d expected = pa * 0.9 + pb * 0.1 - pv;
  EXPECT_LT((result.deformationVector - expected).norm(), 1e-12);
  EXPECT_DOUBLE_EQ(result.kernelSize, 3.0);
}

TEST(MeshSegInterpolation, BadArgumentsChangeNothing)
{
  SurfaceMesh grid = MakeFlatGrid(4, 1.0);
  grid.update_normals();
  const SurfaceMesh before = grid;
  DeformationAreaFinder finder;
  EXPECT_THROW(InterpolateVertex(grid, 6, { 7 }, finder), std::invalid_argument);
  EXPECT_THROW(InterpolateVertex(grid, 6, { 7, 7 }, finder), std::invalid_argument);
  EXPECT_THROW(InterpolateVertex(grid, 6, { 6, 7, 8 }, finder), std::invalid_argument);
  EXPECT_THROW(InterpolateVertex(grid, 6, { 7, 99 }, finder), std::out_of_range);
  EXPECT_THROW(InterpolateVertex(grid, -1, { 7, 8 }, finder), std::out_of_range);
  for (const auto vh : grid.vertices())
    EXPECT_EQ(grid.point(vh), before.point(vh));
}
