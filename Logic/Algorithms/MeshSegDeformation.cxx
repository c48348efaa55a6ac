#include "MeshSegDeformation.h"

#include "MeshSegAreaDiffusion.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace meshseg {

namespace {

/// Rodrigues' rotation of v about the unit axis u by angle (radians).
Vec3 Rotate(const Vec3& v, const Vec3& u, double angle)
{
  const double c = std::cos(angle), s = std::sin(angle);
  return v * c + (u % v) * s + u * ((u | v) * (1.0 - c));
}

/// Where the rays c + s n_c and v + t n_v, seen in the plane orthogonal to u, cross: the
/// distance along the second from v (mm, in the plane), or infinity when they do not cross in
/// front of both (s, t > 0). Rays that cross in front converge: the surface between them is
/// concave there (figure 4.8), or convex and pushed inwards.
double RayCrossingDistance(const Vec3& c, const Vec3& nc, const Vec3& v, const Vec3& nv, const Vec3& u)
{
  auto inPlane = [&](const Vec3& x) { return x - u * (u | x); };
  const Vec3 a = inPlane(nc), b = inPlane(nv), w = inPlane(v - c);
  // Solve s a - t b = w in the plane: cross both sides with b and with a.
  const double denominator = ((a % b) | u);
  if (std::abs(denominator) < 1e-12 * (a.norm() * b.norm() + 1e-300))
    return std::numeric_limits<double>::infinity(); // parallel normals
  const double s = ((w % b) | u) / denominator;
  const double t = ((w % a) | u) / denominator;
  return s > 0.0 && t > 0.0 ? t * b.norm() : std::numeric_limits<double>::infinity();
}

} // namespace

DeformationMethod DeformationMethodFromName(const std::string& name)
{
  if (name == "simple")
    return DeformationMethod::Simple;
  if (name == "normals")
    return DeformationMethod::Normals;
  throw std::invalid_argument("The deformation method must be 'simple' or 'normals', got '" + name + "'");
}

const char* DeformationMethodName(DeformationMethod method)
{
  return method == DeformationMethod::Simple ? "simple" : "normals";
}

void CollectAreaEdges(const SurfaceMesh& mesh, const VertexIndex& positions, DeformationFrame& frame)
{
  const size_t n = frame.vertices.size();
  frame.edges.clear();
  // The one-ring in the order of OpenMesh's vertex-vertex circulator (a sorted lookup and the
  // circulator took 8 ms of a 33 ms press at 1.3 M triangles).
  for (size_t i = 0; i < n; ++i)
  {
    const int v = frame.vertices[i];
    ForEachOutgoingHalfedge(mesh, SurfaceMesh::VertexHandle(v), [&](SurfaceMesh::HalfedgeHandle h) {
      const int w = mesh.to_vertex_handle(h).idx();
      if (w <= v)
        return; // each edge once, from its lower vertex index
      const int position = positions.Find(w);
      if (position >= 0)
        frame.edges.emplace_back(static_cast<int>(i), position);
    });
  }
  frame.neighbourStart.assign(n + 1, 0);
  for (const auto& [a, b] : frame.edges)
  {
    ++frame.neighbourStart[static_cast<size_t>(a) + 1];
    ++frame.neighbourStart[static_cast<size_t>(b) + 1];
  }
  std::partial_sum(frame.neighbourStart.begin(), frame.neighbourStart.end(), frame.neighbourStart.begin());
  frame.neighbours.resize(2 * frame.edges.size());
  std::vector<int> fill(frame.neighbourStart.begin(), frame.neighbourStart.end() - 1);
  for (const auto& [a, b] : frame.edges)
  {
    frame.neighbours[static_cast<size_t>(fill[a]++)] = b;
    frame.neighbours[static_cast<size_t>(fill[b]++)] = a;
  }
}

int DeformationSubSteps(const DeformationSettings& settings, double length, double fieldSlope)
{
  if (!(length > 0.0))
    return 0;
  const double slope = 1.0 / InjectiveStepLength(settings.attenuation, settings.kernelSize) + fieldSlope;
  return static_cast<int>(std::min(128.0, std::ceil(length * slope / 0.75)));
}

namespace {
double Smoothstep(double x)
{
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}

/// The thesis' 90 degree rule made continuous: 1 for normals within 60 degrees of the centre's,
/// 0 at 90 and beyond, a smoothstep between.
double NormalFade(double alignment)
{
  return Smoothstep(alignment / 0.5);
}

/// Jacobi sweeps of the normals method's direction field: its turned normals and the fallback to
/// the simple direction differ between neighbours, and a vertex keeps its direction over the whole
/// drag, so neighbours that differ shear past each other; 100 sweeps (a reach of some 7 edges)
/// made the method as fold-free as the simple one on the real-MRI evaluation (docs/deformation.md).
constexpr int DirectionSmoothingSweeps = 100;

/// 1 in the inner half of the area, falling to 0 at its border (edge-path distance k).
double BorderTaper(double distance, double k)
{
  return Smoothstep((k - distance) / (0.5 * k));
}
} // namespace

DeformationFrame PrepareDeformation(const SurfaceMesh& mesh, const CutPoint& centre, const Vec3& sliceNormal,
                                    const DeformationSettings& settings, DeformationAreaFinder& finder)
{
  if (centre.edge < 0 || centre.edge >= static_cast<int>(mesh.n_edges()))
    throw std::invalid_argument("The deformation centre is not on an edge of the mesh");
  DeformationFrame frame;
  frame.settings = settings;
  frame.centre = centre.position;
  frame.centreEdge = centre.edge;
  frame.sliceNormal = sliceNormal;
  const auto h = mesh.halfedge_handle(SurfaceMesh::EdgeHandle(centre.edge), 0);
  const int ends[2] = { mesh.from_vertex_handle(h).idx(), mesh.to_vertex_handle(h).idx() };
  const Vec3 a = mesh.point(SurfaceMesh::VertexHandle(ends[0])), b = mesh.point(SurfaceMesh::VertexHandle(ends[1]));
  const double edgeLength2 = (b - a).sqrnorm();
  frame.centreT = edgeLength2 > 0.0 ? std::clamp(((centre.position - a) | (b - a)) / edgeLength2, 0.0, 1.0) : 0.0;
  frame.centreNormal = mesh.normal(SurfaceMesh::VertexHandle(ends[0])) + mesh.normal(SurfaceMesh::VertexHandle(ends[1]));
  const double length = frame.centreNormal.norm();
  frame.centreNormal = length > 0.0 ? frame.centreNormal / length : Vec3(0, 0, 0);

  const std::vector<AreaVertex> area = finder.Find(mesh, centre.edge, centre.position, settings.kernelSize);
  const size_t n = area.size();
  frame.vertices.reserve(n);
  frame.distances.reserve(n);
  frame.positions.reserve(n);
  frame.normals.reserve(n);
  frame.motions.reserve(n);
  frame.alignments.reserve(n);
  frame.tapers.reserve(n);
  const bool normals = settings.method == DeformationMethod::Normals;
  for (const AreaVertex& av : area)
  {
    const SurfaceMesh::VertexHandle vh(av.vertex);
    const Vec3 p = mesh.point(vh), nv = mesh.normal(vh);
    if (av.vertex == ends[0] || av.vertex == ends[1])
      frame.centreEnds[av.vertex == ends[0] ? 0 : 1] = static_cast<int>(frame.vertices.size());
    frame.vertices.push_back(av.vertex);
    frame.distances.push_back(av.distance);
    frame.positions.push_back(p);
    frame.normals.push_back(nv);
    const double alignment = nv | frame.centreNormal;
    frame.motions.push_back(normals && alignment > 0.0 ? VertexMotion::Normals : VertexMotion::Simple);
    frame.alignments.push_back(alignment);
    frame.tapers.push_back(BorderTaper(av.distance, settings.kernelSize));
  }
  CollectAreaEdges(mesh, finder.LastArea(), frame);
  return frame;
}

double MedianAreaEdgeLength(const DeformationFrame& frame)
{
  std::vector<double> spans;
  spans.reserve(frame.edges.size());
  for (const auto& [a, b] : frame.edges)
    spans.push_back((frame.positions[a] - frame.positions[b]).norm());
  if (spans.empty())
    return 0.0;
  std::nth_element(spans.begin(), spans.begin() + spans.size() / 2, spans.end());
  return spans[spans.size() / 2];
}

int ApplyDeformation(const DeformationFrame& frame, const Vec3& d, SurfaceMesh& mesh)
{
  const size_t n = frame.vertices.size();
  auto point = [&](size_t i) -> OpenMesh::Vec3d& { return mesh.point(SurfaceMesh::VertexHandle(frame.vertices[i])); };
  for (size_t i = 0; i < n; ++i)
    point(i) = frame.positions[i];
  const double length = d.norm();
  if (!(length > 0.0))
    return 0;
  const Vec3 direction = d / length;

  // Eq. 4.3: the direction each Normals vertex moves in, |d| (n_v . n_c) R n_v / |d|; R turns by
  // the angle from the centre's normal to d, measured in the slice plane (the same for every step).
  const Vec3& nc = frame.centreNormal;
  const Vec3& u = frame.sliceNormal;
  const Vec3 inPlaneNormal = nc - u * (u | nc), inPlaneVector = d - u * (u | d);
  const bool rotate = inPlaneNormal.norm() > 1e-9 && inPlaneVector.norm() > 1e-9;
  const double angle = rotate ? std::atan2(((inPlaneNormal % inPlaneVector) | u), inPlaneNormal | inPlaneVector) : 0.0;
  // A vertex whose turned normal ray crosses the centre's path in front of the surface converges
  // with it (a concave part pulled outwards, figure 4.8, or a convex one pushed inwards); where
  // they would meet within the drag's length it falls back to the simple direction (a smoothstep
  // between the drag's length and twice that). Alg. 4.8 moves the centre by d itself: eq. 4.3
  // gives it R n_c, which differs from d by n_c's part along u; every normals vertex gets that
  // difference too, so that its field joins the simple direction continuously.
  std::vector<Vec3> directions(n, direction);
  const Vec3 centrePath = rotate ? Rotate(nc, u, angle) : nc;
  const Vec3 centreCorrection = direction - centrePath;
  for (size_t i = 0; i < n; ++i)
    if (frame.motions[i] == VertexMotion::Normals)
    {
      const Vec3 turned = rotate ? Rotate(frame.normals[i], u, angle) : frame.normals[i];
      const double crossing = RayCrossingDistance(frame.centre, centrePath, frame.positions[i], turned, u);
      const double along = Smoothstep((crossing - length) / length);
      directions[i] = (turned * frame.alignments[i] + centreCorrection) * along + direction * (1.0 - along);
    }
  if (frame.settings.method == DeformationMethod::Normals)
    LazyAverageSweeps(frame.neighbourStart, frame.neighbours, DirectionSmoothingSweeps, directions);
  // Each vertex' fixed factor: the border taper, and the 90 degree rule of sec. 4.7.1 (continuous,
  // NormalFade) for the vertices behind the centre along d (a smoothstep over k / 4): the back
  // wall of a thin part stays while the front one is pulled away from it (figure 4.7), but no
  // vertex ahead of the centre is held back for the dragged surface to run over (pleats).
  std::vector<double> factors(n);
  for (size_t i = 0; i < n; ++i)
  {
    const double behind = -((frame.positions[i] - frame.centre) | direction);
    const double rule = Smoothstep(behind / (0.25 * frame.settings.kernelSize));
    factors[i] = frame.tapers[i] * (1.0 - rule * (1.0 - NormalFade(frame.alignments[i])));
  }
  // The slope of the unit field f = factor x direction along the area's edges (1/mm).
  double fieldSlope = 0.0;
  for (const auto& [a, b] : frame.edges)
  {
    const double change = (directions[a] * factors[a] - directions[b] * factors[b]).norm();
    const double span = (frame.positions[a] - frame.positions[b]).norm();
    if (change > 0.0 && span > 0.0)
      fieldSlope = std::max(fieldSlope, change / span);
  }
  const int steps = DeformationSubSteps(frame.settings, length, fieldSlope);
  const Vec3 step = d / steps;
  const double stepLength = length / steps;

  const double k = frame.settings.kernelSize;
  const Attenuation attenuation = frame.settings.attenuation;
  std::vector<double> weights(n);
  Vec3 centre = frame.centre;
  for (int s = 0; s < steps; ++s)
  {
    for (size_t i = 0; i < n; ++i)
      weights[i] = factors[i] > 0.0 ? factors[i] * AttenuationWeight(attenuation, (point(i) - centre).norm(), k) : 0.0;
    // The centre is the point (1 - t) a + t b of its edge; it moves by the same blend of the ends'
    // motions. The residual makes it move by exactly one step.
    Vec3 centreMotion(0, 0, 0);
    double centreWeight = 0.0;
    for (int e = 0; e < 2; ++e)
    {
      const int i = frame.centreEnds[e];
      const double blend = e == 0 ? 1.0 - frame.centreT : frame.centreT;
      if (i < 0)
        continue;
      centreMotion += directions[i] * (stepLength * weights[i] * blend);
      centreWeight += weights[i] * blend;
    }
    if (!(centreWeight > 0.0))
      break; // the centre's edge does not move: neither does anything else
    const Vec3 residual = (step - centreMotion) / centreWeight;
    for (size_t i = 0; i < n; ++i)
      if (weights[i] > 0.0)
        point(i) += (directions[i] * stepLength + residual) * weights[i];
    centre += step;
  }
  int moved = 0;
  for (size_t i = 0; i < n; ++i)
    moved += point(i) != frame.positions[i];
  return moved;
}

} // namespace meshseg
