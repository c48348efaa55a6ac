// The three smoothing operators of sec. 4.12 and the automatic smoothing of sec. 4.15.1.
#include "MeshSegAutoSmoothing.h"
#include "MeshSegCurvature.h"
#include "MeshSegDeformationArea.h"
#include "MeshSegIcosphere.h"
#include "MeshSegMeshInvariants.h"
#include "MeshSegSmoothing.h"
#include "MeshSegTestUtilities.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <numeric>
#include <random>

using namespace meshseg;
using namespace meshseg::testing;

namespace {

const double Radius = 10.0;

SurfaceMesh NoisySphere(double amplitude, unsigned seed = 7)
{
  SurfaceMesh sphere = MakeIcosphere({ 0, 0, 0 }, Radius, 4);
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> noise(-amplitude, amplitude);
  for (const auto vh : sphere.vertices())
  {
    const OpenMesh::Vec3d p = sphere.point(vh);
    sphere.set_point(vh, p * (1.0 + noise(random) / Radius));
  }
  sphere.update_normals();
  return sphere;
}

/// Noise: the standard deviation of the vertices' distances from the centre.
double RadialSpread(const SurfaceMesh& mesh)
{
  double sum = 0.0, squares = 0.0;
  for (const auto vh : mesh.vertices())
  {
    const double r = mesh.point(vh).norm();
    sum += r;
    squares += r * r;
  }
  const double n = mesh.n_vertices();
  return std::sqrt(std::max(0.0, squares / n - (sum / n) * (sum / n)));
}

} // namespace

TEST(MeshSegSmoothing, MethodNames)
{
  for (auto method : { SmoothingMethod::Umbrella, SmoothingMethod::RecursiveUmbrella, SmoothingMethod::Barycentre })
    EXPECT_EQ(SmoothingMethodFromName(SmoothingMethodName(method)), method);
  EXPECT_THROW(SmoothingMethodFromName("taubin"), std::invalid_argument);
}

TEST(MeshSegSmoothing, RecursiveUmbrellaLosesTheLeastVolumeOver100Iterations)
{
  // Figure 4.16: after 100 iterations the recursive umbrella keeps the shape best.
  const SurfaceMesh noisy = NoisySphere(0.4);
  const double volume = EnclosedVolume(noisy), spread = RadialSpread(noisy);
  std::map<SmoothingMethod, double> loss, remaining;
  for (auto method : { SmoothingMethod::Umbrella, SmoothingMethod::RecursiveUmbrella, SmoothingMethod::Barycentre })
  {
    SurfaceMesh mesh = noisy;
    SmoothMesh(mesh, method, 100);
    loss[method] = 1.0 - EnclosedVolume(mesh) / volume;
    remaining[method] = RadialSpread(mesh) / spread;
    EXPECT_TRUE(MeshInvariantViolation(mesh, true).empty());
  }
  EXPECT_LT(loss[SmoothingMethod::RecursiveUmbrella], loss[SmoothingMethod::Barycentre]);
  EXPECT_LT(loss[SmoothingMethod::Barycentre], loss[SmoothingMethod::Umbrella]);
  EXPECT_LT(loss[SmoothingMethod::RecursiveUmbrella], 0.01) << "under 1 % of the volume (measured: 0.2 %)";
  EXPECT_LT(remaining[SmoothingMethod::RecursiveUmbrella], 0.2) << "measured: 0.14";
  for (const auto& [method, ratio] : remaining)
    EXPECT_LT(ratio, 0.5) << SmoothingMethodName(method) << " must remove most of the noise";
}

TEST(MeshSegSmoothing, OneIterationFollowsTheEquations)
{
  SurfaceMesh mesh = NoisySphere(0.5, 3);
  const SurfaceMesh before = mesh;
  const SurfaceMesh::VertexHandle v(17);
  auto umbrella = [&](SurfaceMesh::VertexHandle x) {
    OpenMesh::Vec3d sum(0, 0, 0);
    int n = 0;
    for (const auto w : before.vv_range(x))
    {
      sum += before.point(w);
      ++n;
    }
    return sum / n - before.point(x);
  };
  SurfaceMesh umbrellaMesh = before, barycentreMesh = before, recursiveMesh = before;
  SmoothMesh(umbrellaMesh, SmoothingMethod::Umbrella, 1);
  SmoothMesh(barycentreMesh, SmoothingMethod::Barycentre, 1);
  SmoothMesh(recursiveMesh, SmoothingMethod::RecursiveUmbrella, 1);
  EXPECT_LT((umbrellaMesh.point(v) - (before.point(v) + umbrella(v))).norm(), 1e-12);                 // eq. 4.25
  EXPECT_LT((barycentreMesh.point(v) - (before.point(v) + umbrella(v) * 0.15)).norm(), 1e-12);        // eq. 4.29
  OpenMesh::Vec3d mean(0, 0, 0);
  double inverseValences = 0.0;
  int n = 0;
  for (const auto w : before.vv_range(v))
  {
    mean += umbrella(w);
    inverseValences += 1.0 / before.valence(w);
    ++n;
  }
  const OpenMesh::Vec3d squared = mean / n - umbrella(v);                                            // eq. 4.26
  const double diagonal = 1.0 + inverseValences / before.valence(v);                                 // eq. 4.28
  EXPECT_LT((recursiveMesh.point(v) - (before.point(v) - squared / diagonal)).norm(), 1e-12);        // eq. 4.27
}

TEST(MeshSegSmoothing, AVertexSetMovesOnlyItsVerticesAndDoesNotDependOnTheirOrder)
{
  const SurfaceMesh noisy = NoisySphere(0.5);
  std::vector<int> set;
  for (int v = 0; v < 200; v += 3)
    set.push_back(v);
  std::vector<int> reversed(set.rbegin(), set.rend());
  SurfaceMesh a = noisy, b = noisy;
  EXPECT_EQ(SmoothMesh(a, SmoothingMethod::RecursiveUmbrella, 3, set).size(), set.size());
  SmoothMesh(b, SmoothingMethod::RecursiveUmbrella, 3, reversed);
  std::vector<char> inSet(noisy.n_vertices(), 0);
  for (int v : set)
    inSet[v] = 1;
  for (const auto vh : noisy.vertices())
  {
    EXPECT_EQ(a.point(vh), b.point(vh));
    if (!inSet[vh.idx()])
      EXPECT_EQ(a.point(vh), noisy.point(vh));
    else
      EXPECT_NE(a.point(vh), noisy.point(vh));
  }
}

TEST(MeshSegSmoothing, BorderVerticesStayAndAPlaneStaysFlat)
{
  SurfaceMesh grid = MakeFlatGrid(8, 1.0);
  std::mt19937 random(1);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  for (const auto vh : grid.vertices())
    if (!grid.is_boundary(vh))
      grid.set_point(vh, grid.point(vh) + OpenMesh::Vec3d(jitter(random), jitter(random), 0.0));
  const SurfaceMesh before = grid;
  SmoothMesh(grid, SmoothingMethod::RecursiveUmbrella, 20);
  for (const auto vh : grid.vertices())
  {
    EXPECT_EQ(grid.point(vh)[2], 0.0);
    if (grid.is_boundary(vh))
      EXPECT_EQ(grid.point(vh), before.point(vh));
  }
}

TEST(MeshSegSmoothing, BadArguments)
{
  SurfaceMesh mesh = MakeIcosphere({ 0, 0, 0 }, 5.0, 1);
  const SurfaceMesh before = mesh;
  EXPECT_THROW(SmoothMesh(mesh, SmoothingMethod::Umbrella, 0), std::out_of_range);
  EXPECT_THROW(SmoothMesh(mesh, SmoothingMethod::Umbrella, 1, { 0, 42 }), std::out_of_range);
  EXPECT_THROW(SmoothMesh(mesh, SmoothingMethod::Umbrella, 1, { -1 }), std::out_of_range);
  for (const auto vh : mesh.vertices())
    EXPECT_EQ(mesh.point(vh), before.point(vh));
}

TEST(MeshSegAutoSmoothing, RemovesASpikeWithinThePassLimit)
{
  SurfaceMesh mesh = MakeIcosphere({ 0, 0, 0 }, 10.0, 5); // edges of about 0.37 mm
  const SurfaceMesh::VertexHandle tip(100);
  const OpenMesh::Vec3d outward = mesh.point(tip).normalized();
  mesh.set_point(tip, mesh.point(tip) + outward * 1.5); // a spike four edges high
  mesh.update_normals();
  DeformationAreaFinder finder;
  std::vector<AreaVertex> around;
  finder.FindAroundVertex(mesh, tip.idx(), 3.0, around);
  std::vector<int> area;
  for (const AreaVertex& a : around)
    area.push_back(a.vertex);
  std::vector<double> curvature;
  CurvatureNormalMagnitudes(mesh, area, curvature);
  ASSERT_GT(*std::max_element(curvature.begin(), curvature.end()), 0.3);

  MeshSmoother smoother;
  const AutoSmoothingResult result = SmoothSharpVertices(mesh, area, AutoSmoothingSettings(), smoother);
  EXPECT_GE(result.passes, 1);
  EXPECT_LE(result.passes, 10);
  CurvatureNormalMagnitudes(mesh, area, curvature);
  EXPECT_LE(*std::max_element(curvature.begin(), curvature.end()), 0.3);
  EXPECT_LT(mesh.point(tip).norm() - 10.0, 0.3) << "the spike is gone: under a fifth of its height";
  EXPECT_TRUE(MeshInvariantViolation(mesh, true).empty());
  for (int v : result.moved)
    EXPECT_NE(std::find(area.begin(), area.end(), v), area.end()) << "only the area is smoothed";
}

TEST(MeshSegAutoSmoothing, LeavesASmoothAreaAlone)
{
  SurfaceMesh mesh = MakeIcosphere({ 0, 0, 0 }, 10.0, 5);
  std::vector<int> area(100);
  std::iota(area.begin(), area.end(), 0);
  MeshSmoother smoother;
  const AutoSmoothingResult result = SmoothSharpVertices(mesh, area, AutoSmoothingSettings(), smoother);
  EXPECT_EQ(result.passes, 0);
  EXPECT_TRUE(result.moved.empty());
  AutoSmoothingSettings bad;
  bad.curvatureThreshold = 0.0;
  EXPECT_THROW(SmoothSharpVertices(mesh, area, bad, smoother), std::invalid_argument);
  bad = AutoSmoothingSettings();
  bad.maxPasses = 0;
  EXPECT_THROW(SmoothSharpVertices(mesh, area, bad, smoother), std::invalid_argument);
}
