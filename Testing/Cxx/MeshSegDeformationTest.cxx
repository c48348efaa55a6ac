// Deformation core: attenuation weights, the deformation area, both methods, drags, and the
// properties the thesis relies on (centre follows the vector, nothing beyond k moves, thin
// structures keep their back side, the normals method keeps a convex cap's shape).
#include "MeshSegAreaDiffusion.h"
#include "MeshSegAttenuation.h"
#include "MeshSegDeformation.h"
#include "MeshSegDeformationArea.h"
#include "MeshSegIcosphere.h"
#include "MeshSegLogicTestUtilities.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

using namespace meshseg;
using meshseg::testing::LogicFixture;

namespace {

/// Largest curvature (turning angle per mm) of the outline through a point, within radius of
/// it, measured on the outline resampled every 1 mm (so that nearly coincident cut points do not
/// make noise).
double PeakCurvature(const SliceCut& cut, const Vec3& around, double radius)
{
  const int line = cut.points[cut.FindNearest(around)].polyline;
  const std::vector<Vec3> outline = cut.PolylinePositions(line);
  std::vector<Vec3> samples;
  double carried = 0.0;
  for (size_t i = 0; i < outline.size(); ++i)
  {
    const Vec3 a = outline[i], b = outline[(i + 1) % outline.size()];
    const double length = (b - a).norm();
    for (double t = carried; t < length; t += 1.0)
      samples.push_back(a + (b - a) * (t / length));
    carried = std::fmod(carried - length, 1.0);
    if (carried < 0.0)
      carried += 1.0;
  }
  double peak = 0.0;
  for (size_t i = 0; i < samples.size(); ++i)
  {
    const Vec3& p = samples[i];
    if ((p - around).norm() > radius)
      continue;
    const Vec3 a = p - samples[(i + samples.size() - 1) % samples.size()], b = samples[(i + 1) % samples.size()] - p;
    peak = std::max(peak, std::acos(std::clamp((a | b) / (a.norm() * b.norm()), -1.0, 1.0)));
  }
  return peak; // radians per 1 mm step
}

} // namespace

TEST(MeshSegAttenuation, WeightsFollowEquations4_5To4_8)
{
  const double k = 12.0;
  for (double x : { 0.0, 1.0, 2.5, 4.0, 6.0, 9.0, 11.9 })
  {
    const double sigma = k / 3.0;
    const double gauss = [&](double t) {
      return 1.0 / (sigma * std::sqrt(2.0 * M_PI)) * std::exp(-t * t / (2.0 * sigma * sigma)); // eq. 4.6
    }(x) / (1.0 / (sigma * std::sqrt(2.0 * M_PI)));                                              // eq. 4.5
    EXPECT_NEAR(AttenuationWeight(Attenuation::Gauss, x, k), gauss, 1e-15) << x;
    const double u = x / k;
    EXPECT_NEAR(AttenuationWeight(Attenuation::Cubic, x, k), 2 * u * u * u - 3 * u * u + 1, 1e-15) << x; // eq. 4.7, 4.8
  }
  EXPECT_EQ(AttenuationWeight(Attenuation::Gauss, 0.0, k), 1.0);
  EXPECT_NEAR(AttenuationWeight(Attenuation::Gauss, k / 3.0, k), std::exp(-0.5), 1e-15);
  EXPECT_EQ(AttenuationWeight(Attenuation::Cubic, k / 2.0, k), 0.5);
  EXPECT_EQ(AttenuationWeight(Attenuation::Gauss, k, k), 0.0) << "outside the area";
  EXPECT_EQ(AttenuationWeight(Attenuation::Cubic, 2 * k, k), 0.0);
  EXPECT_THROW(AttenuationFromName("linear"), std::invalid_argument);
}

TEST(MeshSegDeformationArea, IsTheVerticesWithinKAlongEdgePaths)
{
  const SurfaceMesh sphere = MakeIcosphere({ 0, 0, 0 }, 20.0, 4);
  DeformationAreaFinder finder;
  const int edge = 123;
  const double k = 8.0;
  const auto h = sphere.halfedge_handle(SurfaceMesh::EdgeHandle(edge), 0);
  const Vec3 a = sphere.point(sphere.from_vertex_handle(h)), b = sphere.point(sphere.to_vertex_handle(h));
  const Vec3 centrePoint = 0.7 * a + 0.3 * b; // a point of the edge, as a cut point is
  const auto area = finder.Find(sphere, edge, centrePoint, k);
  std::set<int> inArea;
  for (const AreaVertex& v : area)
  {
    inArea.insert(v.vertex);
    EXPECT_LT(v.distance, k);
    // A path from the centre point is never shorter than the straight line from it.
    const Vec3 p = sphere.point(SurfaceMesh::VertexHandle(v.vertex));
    EXPECT_GE(v.distance + 1e-12, (p - centrePoint).norm());
  }
  for (const AreaVertex& v : area) // the ends start at their distance from the centre point
    if (sphere.point(SurfaceMesh::VertexHandle(v.vertex)) == a)
      EXPECT_NEAR(v.distance, (a - centrePoint).norm(), 1e-12);
  EXPECT_EQ(area.size(), inArea.size()) << "each vertex once";
  // Dijkstra's condition: no vertex outside is reachable within k through a vertex inside.
  std::map<int, double> distance;
  for (const AreaVertex& v : area)
    distance[v.vertex] = v.distance;
  for (const AreaVertex& v : area)
    for (const auto w : sphere.vv_range(SurfaceMesh::VertexHandle(v.vertex)))
    {
      const double through = v.distance + (sphere.point(w) - sphere.point(SurfaceMesh::VertexHandle(v.vertex))).norm();
      if (inArea.count(w.idx()))
        EXPECT_LE(distance[w.idx()], through + 1e-12);
      else
        EXPECT_GE(through, k);
    }
  EXPECT_THROW(finder.Find(sphere, edge, centrePoint, 0.0), std::invalid_argument);
  EXPECT_THROW(finder.Find(sphere, -1, centrePoint, 5.0), std::invalid_argument);
}

TEST(MeshSegAreaDiffusion, EqualsTheLazyAverageSweepsItReplaces)
{
  // The sweeps written out here, f <- (f + mean of the neighbours) / 2, against the expansion.
  const SurfaceMesh sphere = MakeIcosphere({ 0, 0, 0 }, 20.0, 4);
  std::vector<int> start{ 0 }, neighbours;
  for (const auto vh : sphere.vertices())
  {
    if (vh.idx() == 17)
    {
      start.push_back(start.back()); // a vertex without neighbours keeps its value
      continue;
    }
    for (const auto w : sphere.vv_range(vh))
      if (w.idx() != 17)
        neighbours.push_back(w.idx());
    start.push_back(static_cast<int>(neighbours.size()));
  }
  std::mt19937 random(5);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  std::vector<Vec3> rough(sphere.n_vertices()), smooth(sphere.n_vertices());
  for (const auto vh : sphere.vertices())
  {
    rough[vh.idx()] = Vec3(value(random), value(random), value(random));
    smooth[vh.idx()] = sphere.point(vh) / 20.0 + Vec3(1, 0, 0);
  }
  for (int sweeps : { 1, 2, 7, 100, 150 })
    for (const std::vector<Vec3>* field : { &rough, &smooth })
    {
      std::vector<Vec3> expected = *field, next(expected.size());
      for (int s = 0; s < sweeps; ++s)
      {
        for (size_t i = 0; i < expected.size(); ++i)
        {
          Vec3 sum(0, 0, 0);
          for (int e = start[i]; e < start[i + 1]; ++e)
            sum += expected[static_cast<size_t>(neighbours[static_cast<size_t>(e)])];
          const int count = start[i + 1] - start[i];
          next[i] = count ? 0.5 * (expected[i] + sum / count) : expected[i];
        }
        expected.swap(next);
      }
      std::vector<Vec3> expanded = *field;
      LazyAverageSweeps(start, neighbours, sweeps, expanded);
      double largest = 0.0;
      for (size_t i = 0; i < expanded.size(); ++i)
        largest = std::max(largest, (expanded[i] - expected[i]).norm());
      EXPECT_LT(largest, 1e-6) << sweeps << " sweeps";
      EXPECT_LT((expanded[17] - (*field)[17]).norm(), 1e-12) << "kept, to rounding";
    }
}

TEST(MeshSegDeformation, CentreMovesExactlyByTheVectorAndNothingBeyondKMoves)
{
  LogicFixture f(4, 20.0);
  const auto before = f.Positions();
  const Vec3 press(19.0, 0.7, 0.5);  // near the outline of axial slice 32 (z = 0.5)
  const Vec3 release(25.0, 2.0, 0.5);
  DeformationSettings settings;
  settings.stickyEdges = false; // the deformation alone unless a test turns them on
  settings.autoSmooth = false;
  settings.kernelSize = 10.0;
  const SliceCut cut = f.logic->CutSlice(2, 32);
  const int nearest = cut.FindNearest(press);
  const CutPoint centre = cut.points[nearest];
  const auto result = f.logic->Deform(2, 32, press, release, settings);
  EXPECT_GT(result.moved, 10);
  EXPECT_EQ(result.centre, centre.position);
  const Vec3 d = release - centre.position;
  const SurfaceMesh& mesh = f.mesh->GetMesh();
  // The centre, the same blend of its edge's ends as at the press, lands on the drop point.
  const auto h = mesh.halfedge_handle(SurfaceMesh::EdgeHandle(centre.edge), 0);
  const auto a = mesh.from_vertex_handle(h), b = mesh.to_vertex_handle(h);
  const double t = ((centre.position - before[a.idx()]) | (before[b.idx()] - before[a.idx()])) /
    (before[b.idx()] - before[a.idx()]).sqrnorm();
  const Vec3 landed = mesh.point(a) * (1.0 - t) + mesh.point(b) * t;
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(landed[c], release[c], 1e-9) << "the centre moves by the full vector";
  EXPECT_GT(DeformationSubSteps(settings, d.norm(), 0.0), 1) << "a drag longer than one injective step";
  // Vertices farther than k along the surface (and so at least k in a straight line) stay.
  size_t far = 0;
  for (const auto vh : mesh.vertices())
    if ((before[vh.idx()] - centre.position).norm() > settings.kernelSize + 1.5)
    {
      ++far;
      EXPECT_EQ(mesh.point(vh), before[vh.idx()]);
    }
  EXPECT_GT(far, mesh.n_vertices() / 2);
}

TEST(MeshSegDeformation, BackSideOfAThinStructureDoesNotMove)
{
  // A thin plate: 50 x 50 x 2 mm semi-axes; its top and bottom are 4 mm apart, k = 30 mm takes both.
  LogicFixture f(5, 1.0, { 2.0, 2.0, 0.25 });
  SurfaceMesh& mesh = f.mesh->GetMutableMesh();
  for (const auto vh : mesh.vertices())
  {
    const Vec3 p = mesh.point(vh);
    mesh.set_point(vh, Vec3(50.0 * p[0], 50.0 * p[1], 2.0 * p[2]));
  }
  f.mesh->PointsModified();
  const auto before = f.Positions();
  // Sagittal slice through x = 1 (index 32 at 0.5 * 2 mm), press on the top side, pull up.
  const double x = 1.0;
  DeformationSettings settings;
  settings.stickyEdges = false; // the deformation alone unless a test turns them on
  settings.autoSmooth = false;
  settings.kernelSize = 30.0;
  f.logic->Deform(0, 32, Vec3(x, 0.0, 2.5), Vec3(x, 0.0, 6.0), settings);
  size_t bottom = 0, topMoved = 0;
  for (const auto vh : mesh.vertices())
  {
    if (before[vh.idx()][2] < -0.5)
    {
      ++bottom;
      EXPECT_EQ(mesh.point(vh), before[vh.idx()]) << "vertex " << vh.idx() << " on the back side moved";
    }
    else if (mesh.point(vh) != before[vh.idx()])
      ++topMoved;
  }
  EXPECT_GT(bottom, 1000u);
  EXPECT_GT(topMoved, 100u);
}

TEST(MeshSegDeformation, NormalsMethodKeepsAConvexCapsShapeBetter)
{
  // Pull the cap of a 20 mm sphere outwards by 6 mm (k = 15 mm) and look at the outline in the
  // slice of the drag: the simple method adds a Gaussian bump and peaks the cap; moving along the
  // normals inflates it and keeps it round. Shape measure: the outline's largest curvature near
  // the centre, against the sphere's 1/20 mm^-1.
  double peak[2] = { 0.0, 0.0 };
  for (const DeformationMethod method : { DeformationMethod::Simple, DeformationMethod::Normals })
  {
    LogicFixture f(6, 20.0);
    DeformationSettings settings;
    settings.stickyEdges = false; // the deformation alone unless a test turns them on
    settings.autoSmooth = false;
    settings.kernelSize = 15.0;
    settings.method = method;
    const SliceCut cut = f.logic->CutSlice(2, 32);
    const Vec3 centre = cut.points[cut.FindNearest(Vec3(20.0, 0.0, 0.5))].position;
    EXPECT_LT(PeakCurvature(cut, centre, 10.0), 0.06);
    const Vec3 outwards = Vec3(centre[0], centre[1], 0.0).normalized();
    f.logic->Deform(2, 32, centre, centre + outwards * 6.0, settings);
    peak[method == DeformationMethod::Normals] = PeakCurvature(f.logic->CutSlice(2, 32), centre + outwards * 6.0, 10.0);
  }
  RecordProperty("peak_curvature_simple", std::to_string(peak[0]));
  RecordProperty("peak_curvature_normals", std::to_string(peak[1]));
  EXPECT_LT(peak[1], 0.8 * peak[0]) << "simple " << peak[0] << " /mm, normals " << peak[1] << " /mm";
}

TEST(MeshSegDeformation, ADragOf50MovesEqualsAOneShotDeformation)
{
  for (const DeformationMethod method : { DeformationMethod::Simple, DeformationMethod::Normals })
  {
    LogicFixture dragged(4), oneShot(4);
    DeformationSettings settings;
    settings.stickyEdges = false; // the deformation alone unless a test turns them on
    settings.autoSmooth = false;
    settings.kernelSize = 12.0;
    settings.method = method;
    const Vec3 press(0.3, 19.5, 0.5), release(4.0, 26.0, 0.5);
    dragged.logic->BeginDrag(2, 32, press, settings);
    for (int i = 1; i <= 50; ++i)
    {
      const double t = i / 50.0;
      dragged.logic->UpdateDrag(press + (release - press) * t + Vec3(std::sin(7.0 * t), std::cos(5.0 * t), 0.0) * (1 - t));
    }
    dragged.logic->EndDrag();
    oneShot.logic->Deform(2, 32, press, release, settings);
    EXPECT_EQ(dragged.Positions(), oneShot.Positions()) << DeformationMethodName(method);
    EXPECT_EQ(dragged.logic->GetHistoryLabels().size(), 1u) << "a drag is one undo step";
  }
}
