#include "MeshSegTransforms.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace meshseg {

void MeshBounds(const SurfaceMesh& mesh, Vec3& lower, Vec3& upper)
{
  const double inf = std::numeric_limits<double>::infinity();
  lower = Vec3(inf, inf, inf);
  upper = -lower;
  for (const auto vh : mesh.vertices())
  {
    lower.minimize(mesh.point(vh));
    upper.maximize(mesh.point(vh));
  }
}

Vec3 MeshCentre(const SurfaceMesh& mesh)
{
  Vec3 lower, upper;
  MeshBounds(mesh, lower, upper);
  return (lower + upper) * 0.5;
}

Vec3 MeshExtent(const SurfaceMesh& mesh)
{
  Vec3 lower, upper;
  MeshBounds(mesh, lower, upper);
  return upper - lower;
}

void TranslateMesh(SurfaceMesh& mesh, const Vec3& translation)
{
  if (!IsFinite(translation))
    throw std::invalid_argument("The translation must be finite");
  for (const auto vh : mesh.vertices())
    mesh.set_point(vh, mesh.point(vh) + translation);
}

void RotateMesh(SurfaceMesh& mesh, const Vec3& axis, double angleDegrees, const Vec3& centre)
{
  if (!IsFinite(axis) || !IsFinite(centre) || !std::isfinite(angleDegrees))
    throw std::invalid_argument("The rotation axis, angle and centre must be finite");
  const double length = axis.norm();
  if (length < 1e-12)
    throw std::invalid_argument("The rotation axis must not be zero");
  const Vec3 u = axis / length;
  const double angle = angleDegrees * M_PI / 180.0, c = std::cos(angle), s = std::sin(angle);
  for (const auto vh : mesh.vertices())
  {
    const Vec3 v = mesh.point(vh) - centre;
    mesh.set_point(vh, centre + v * c + (u % v) * s + u * ((u | v) * (1.0 - c)));
  }
}

void ScaleMesh(SurfaceMesh& mesh, double factor, const Vec3& centre)
{
  if (!(factor > 0.0) || !std::isfinite(factor) || !IsFinite(centre))
    throw std::invalid_argument("The scale factor must be positive and finite, got " + std::to_string(factor));
  for (const auto vh : mesh.vertices())
    mesh.set_point(vh, centre + (mesh.point(vh) - centre) * factor);
}

Vec3 TranslationFromMouse(const Vec3& press, const Vec3& current) { return current - press; }

double RotationFromMouse(const Vec3& centre, const Vec3& press, const Vec3& current, const Vec3& viewNormal, Vec3& axis)
{
  // The rotation turns about the view's normal (sec. 5.4.2): the vectors from the centre are
  // projected onto the view plane first, so that a centre off the slice plane tilts nothing.
  if (!(viewNormal.norm() > 0.0))
    throw std::invalid_argument("The view normal must not be zero");
  const Vec3 n = viewNormal.normalized();
  Vec3 a = press - centre, b = current - centre;
  a -= n * (a | n);
  b -= n * (b | n);
  if (a.norm() < 1e-12 || b.norm() < 1e-12)
    throw std::invalid_argument("The press and the current position must differ from the mesh centre in the view plane");
  const double turn = (a % b) | n;
  axis = turn >= 0.0 ? n : Vec3(0, 0, 0) - n; // 0 - n: no negative zeros in the labels
  return std::atan2(std::abs(turn), a | b) * 180.0 / M_PI;
}

double ScaleFactorFromMouse(const Vec3& extent, const Vec3& press, const Vec3& current)
{
  const Vec3 difference = current - press;
  int axis = 0;
  for (int d = 1; d < 3; ++d)
    if (std::abs(difference[d]) > std::abs(difference[axis]))
      axis = d;
  if (!(extent[axis] > 0.0))
    throw std::invalid_argument("The mesh has no extent along the axis of the mouse motion");
  const double factor = 1.0 + difference[axis] / extent[axis];
  if (!(factor > 0.0))
    throw std::invalid_argument("The mouse motion would scale the mesh to nothing");
  return factor;
}

} // namespace meshseg
