#include "MeshSegQualityMetrics.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace meshseg {

namespace {

using Vec3 = OpenMesh::Vec3d;

double Angle(const Vec3& apex, const Vec3& a, const Vec3& b)
{
  const Vec3 u = a - apex, v = b - apex;
  return std::atan2((u % v).norm(), u | v);
}

double Cotangent(const Vec3& apex, const Vec3& a, const Vec3& b)
{
  const Vec3 u = a - apex, v = b - apex;
  const double sine = (u % v).norm();
  return sine > 0.0 ? (u | v) / sine : 0.0; // a degenerate triangle adds nothing
}

/// Meyer et al.'s mixed area of vertex p in triangle (p, q, r).
double MixedArea(const Vec3& p, const Vec3& q, const Vec3& r)
{
  const double area = 0.5 * ((q - p) % (r - p)).norm();
  if (area <= 0.0)
    return 0.0;
  const double anglePi = Angle(p, q, r), angleQ = Angle(q, r, p), angleR = Angle(r, p, q);
  if (anglePi > M_PI / 2)
    return area / 2.0;
  if (angleQ > M_PI / 2 || angleR > M_PI / 2)
    return area / 4.0;
  return ((r - p).sqrnorm() * Cotangent(q, r, p) + (q - p).sqrnorm() * Cotangent(r, p, q)) / 8.0;
}

struct VertexGeometry
{
  double angleSum = 0.0, mixedArea = 0.0;
  Vec3 meanCurvatureNormal{ 0, 0, 0 };
};

VertexGeometry Geometry(const SurfaceMesh& mesh, SurfaceMesh::VertexHandle vh)
{
  VertexGeometry g;
  const Vec3& p = mesh.point(vh);
  Vec3 cotSum(0, 0, 0);
  for (const auto h : mesh.voh_range(vh))
  {
    const Vec3& q = mesh.point(mesh.to_vertex_handle(h));
    const Vec3& r = mesh.point(mesh.to_vertex_handle(mesh.next_halfedge_handle(h)));
    const Vec3& s = mesh.point(mesh.to_vertex_handle(mesh.next_halfedge_handle(mesh.opposite_halfedge_handle(h))));
    g.angleSum += Angle(p, q, r);
    g.mixedArea += MixedArea(p, q, r);
    cotSum += (p - q) * (Cotangent(r, p, q) + Cotangent(s, p, q));
  }
  g.meanCurvatureNormal = g.mixedArea > 0.0 ? cotSum / (2.0 * g.mixedArea) : Vec3(0, 0, 0);
  return g;
}

bool Interior(const SurfaceMesh& mesh, SurfaceMesh::VertexHandle vh)
{
  return !mesh.is_boundary(vh) && !mesh.is_isolated(vh);
}

} // namespace

Summary Summarise(std::vector<double> values)
{
  Summary s;
  s.count = values.size();
  if (values.empty())
    return s;
  std::sort(values.begin(), values.end());
  auto quantile = [&](double q) {
    const double rank = q * (values.size() - 1);
    const size_t below = static_cast<size_t>(std::floor(rank));
    const size_t above = std::min(below + 1, values.size() - 1);
    return values[below] + (rank - below) * (values[above] - values[below]);
  };
  s.median = quantile(0.5);
  s.p95 = quantile(0.95);
  s.max = values.back();
  s.mean = std::accumulate(values.begin(), values.end(), 0.0) / values.size();
  return s;
}

std::vector<double> VertexSmoothness(const SurfaceMesh& mesh)
{
  std::vector<double> values;
  for (const auto vh : mesh.vertices())
  {
    if (!Interior(mesh, vh))
      continue;
    Vec3 centroid(0, 0, 0);
    int n = 0;
    for (const auto wh : mesh.vv_range(vh))
    {
      centroid += mesh.point(wh);
      ++n;
    }
    values.push_back((centroid / n - mesh.point(vh)).norm());
  }
  return values;
}

std::vector<double> GaussianCurvatures(const SurfaceMesh& mesh)
{
  std::vector<double> values;
  for (const auto vh : mesh.vertices())
    if (Interior(mesh, vh))
    {
      const VertexGeometry g = Geometry(mesh, vh);
      values.push_back(g.mixedArea > 0.0 ? (2.0 * M_PI - g.angleSum) / g.mixedArea : 0.0);
    }
  return values;
}

std::vector<double> MeanCurvatures(const SurfaceMesh& mesh)
{
  std::vector<double> values;
  for (const auto vh : mesh.vertices())
    if (Interior(mesh, vh))
      values.push_back(0.5 * (Geometry(mesh, vh).meanCurvatureNormal | mesh.normal(vh)));
  return values;
}

std::vector<double> MinimumAnglesDegrees(const SurfaceMesh& mesh)
{
  std::vector<double> values;
  values.reserve(mesh.n_faces());
  for (const auto fh : mesh.faces())
  {
    auto it = mesh.cfv_iter(fh);
    const Vec3 a = mesh.point(*it), b = mesh.point(*++it), c = mesh.point(*++it);
    const bool degenerate = ((b - a) % (c - a)).norm() <= 0.0;
    values.push_back(degenerate ? 0.0 : std::min({ Angle(a, b, c), Angle(b, c, a), Angle(c, a, b) }) * 180.0 / M_PI);
  }
  return values;
}

MeshQuality MeasureQuality(const SurfaceMesh& mesh)
{
  MeshQuality q;
  q.smoothness = Summarise(VertexSmoothness(mesh));
  q.gaussianCurvature = Summarise(GaussianCurvatures(mesh));
  q.meanCurvature = Summarise(MeanCurvatures(mesh));
  q.minAngleDegrees = Summarise(MinimumAnglesDegrees(mesh));
  return q;
}

} // namespace meshseg
