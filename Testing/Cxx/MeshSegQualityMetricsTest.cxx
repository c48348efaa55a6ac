// The quality figures of sec. 6.2.3 against values computed by hand.
#include "MeshSegIcosphere.h"
#include "MeshSegQualityMetrics.h"
#include "MeshSegTestUtilities.h"

#include <gtest/gtest.h>

using namespace meshseg;
using namespace meshseg::testing;

TEST(MeshSegQualityMetrics, SummaryStatistics)
{
  const Summary s = Summarise({ 4.0, 1.0, 3.0, 2.0 });
  EXPECT_EQ(s.count, 4u);
  EXPECT_DOUBLE_EQ(s.median, 2.5);
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_DOUBLE_EQ(s.p95, 3.85); // rank 0.95 * 3 = 2.85 between 3 and 4
  EXPECT_DOUBLE_EQ(s.max, 4.0);
  const Summary empty = Summarise({});
  EXPECT_EQ(empty.count, 0u);
  EXPECT_EQ(empty.max, 0.0);
}

TEST(MeshSegQualityMetrics, RegularTetrahedron)
{
  // Vertices at distance r from the centre: edge a = r sqrt(8/3), triangle area A = (2/sqrt 3) r^2.
  // Each vertex' mixed area is A (a third of each of its three equilateral triangles);
  // K = (2 pi - 3 * 60 degrees) / A = pi / A; the cotangent sum is (2/sqrt 3) * 4 x, so
  // H = (1/2) (8 / sqrt 3) r / (2 A) = 1 / r; the one-ring centroid is at -x/3: smoothness 4r/3.
  const double r = 2.5;
  const SurfaceMesh tetrahedron = MakeRegularTetrahedron(r);
  const double area = 2.0 / std::sqrt(3.0) * r * r;
  const MeshQuality q = MeasureQuality(tetrahedron);
  EXPECT_NEAR(q.gaussianCurvature.median, M_PI / area, 1e-12);
  EXPECT_NEAR(q.gaussianCurvature.max, M_PI / area, 1e-12);
  EXPECT_NEAR(q.meanCurvature.mean, 1.0 / r, 1e-12);
  EXPECT_NEAR(q.smoothness.max, 4.0 * r / 3.0, 1e-12);
  EXPECT_NEAR(q.minAngleDegrees.median, 60.0, 1e-9);
  EXPECT_EQ(q.smoothness.count, 4u);
  EXPECT_EQ(q.minAngleDegrees.count, 4u);
}

TEST(MeshSegQualityMetrics, FlatGrid)
{
  const SurfaceMesh grid = MakeFlatGrid(5, 2.0);
  const MeshQuality q = MeasureQuality(grid);
  EXPECT_EQ(q.gaussianCurvature.count, 16u) << "the 4 x 4 inner vertices; the border is left out";
  EXPECT_NEAR(q.gaussianCurvature.max, 0.0, 1e-12);
  EXPECT_NEAR(q.gaussianCurvature.median, 0.0, 1e-12);
  EXPECT_NEAR(q.meanCurvature.max, 0.0, 1e-12);
  EXPECT_NEAR(q.smoothness.max, 0.0, 1e-12);
  EXPECT_NEAR(q.minAngleDegrees.max, 45.0, 1e-9);
  EXPECT_NEAR(q.minAngleDegrees.median, 45.0, 1e-9);
  EXPECT_EQ(q.minAngleDegrees.count, 50u);
}

TEST(MeshSegQualityMetrics, SphereOfKnownCurvature)
{
  const double radius = 12.0;
  const SurfaceMesh sphere = MakeIcosphere({ 0, 0, 0 }, radius, 5);
  const MeshQuality q = MeasureQuality(sphere);
  EXPECT_NEAR(q.gaussianCurvature.median, 1.0 / (radius * radius), 0.02 / (radius * radius));
  EXPECT_NEAR(q.gaussianCurvature.mean, 1.0 / (radius * radius), 0.02 / (radius * radius));
  EXPECT_NEAR(q.meanCurvature.median, 1.0 / radius, 0.02 / radius);
  EXPECT_NEAR(q.meanCurvature.p95, 1.0 / radius, 0.03 / radius);
  EXPECT_GT(q.minAngleDegrees.median, 50.0);
  EXPECT_LE(q.minAngleDegrees.max, 60.0 + 1e-9);
}

TEST(MeshSegQualityMetrics, ADegenerateTriangleHasMinimumAngleZero)
{
  const SurfaceMesh flat = BuildSurfaceMesh({ { 0, 0, 0 }, { 1, 0, 0 }, { 2, 0, 0 } }, { { 0, 1, 2 } }, "needle");
  EXPECT_EQ(MinimumAnglesDegrees(flat), std::vector<double>{ 0.0 });
}
