#include "MeshSegDeformation.h"

#include <cmath>
#include <stdexcept>

namespace meshseg {

namespace {

/// Rodrigues' rotation of v about the unit axis u by angle (radians).
Vec3 Rotate(const Vec3& v, const Vec3& u, double angle)
{
  const double c = std::cos(angle), s = std::sin(angle);
  return v * c + (u % v) * s + u * ((u | v) * (1.0 - c));
}

/// Do the rays c + s n_c and v + t n_v, seen in the plane orthogonal to u, cross at s, t > 0?
/// Then the surface between them is concave there (figure 4.8).
bool NormalRaysCross(const Vec3& c, const Vec3& nc, const Vec3& v, const Vec3& nv, const Vec3& u)
{
  auto inPlane = [&](const Vec3& x) { return x - u * (u | x); };
  const Vec3 a = inPlane(nc), b = inPlane(nv), w = inPlane(v - c);
  // Solve s a - t b = w in the plane: cross both sides with b and with a.
  const double denominator = ((a % b) | u);
  if (std::abs(denominator) < 1e-12 * (a.norm() * b.norm() + 1e-300))
    return false; // parallel normals
  const double s = ((w % b) | u) / denominator;
  const double t = ((w % a) | u) / denominator;
  return s > 0.0 && t > 0.0;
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
  frame.centreNormal = mesh.normal(mesh.from_vertex_handle(h)) + mesh.normal(mesh.to_vertex_handle(h));
  const double length = frame.centreNormal.norm();
  frame.centreNormal = length > 0.0 ? frame.centreNormal / length : Vec3(0, 0, 0);

  const std::vector<AreaVertex> area = finder.Find(mesh, centre.edge, settings.kernelSize);
  frame.vertices.reserve(area.size());
  frame.weights.reserve(area.size());
  frame.positions.reserve(area.size());
  frame.normals.reserve(area.size());
  for (const AreaVertex& a : area)
  {
    const SurfaceMesh::VertexHandle vh(a.vertex);
    frame.vertices.push_back(a.vertex);
    frame.weights.push_back(AttenuationWeight(settings.attenuation, a.distance, settings.kernelSize));
    frame.positions.push_back(mesh.point(vh));
    frame.normals.push_back(mesh.normal(vh));
  }
  return frame;
}

int ApplyDeformation(const DeformationFrame& frame, const Vec3& d, SurfaceMesh& mesh)
{
  const Vec3& nc = frame.centreNormal;
  const Vec3& u = frame.sliceNormal;
  // Eq. 4.3's rotation: the angle from the centre's normal to d, measured in the slice plane.
  bool useNormals = frame.settings.method == DeformationMethod::Normals;
  double angle = 0.0;
  const double length = d.norm();
  if (useNormals)
  {
    const Vec3 a = nc - u * (u | nc), b = d - u * (u | d);
    useNormals = a.norm() > 1e-9 && b.norm() > 1e-9;
    if (useNormals)
      angle = std::atan2(((a % b) | u), a | b);
  }
  int moved = 0;
  for (size_t i = 0; i < frame.vertices.size(); ++i)
  {
    const Vec3& v = frame.positions[i];
    const Vec3& nv = frame.normals[i];
    const double alignment = nv | nc; // omega_in of eq. 4.4
    Vec3 position = v;
    if (alignment > 0.0) // within 90 degrees of the centre's normal (sec. 4.7.1)
    {
      if (useNormals && !NormalRaysCross(frame.centre, nc, v, nv, u))
        position = v + Rotate(nv, u, angle) * (length * frame.weights[i] * alignment); // eq. 4.3
      else
        position = v + d * frame.weights[i]; // alg. 4.7
    }
    mesh.set_point(SurfaceMesh::VertexHandle(frame.vertices[i]), position);
    moved += position != v;
  }
  return moved;
}

} // namespace meshseg
