#include "MeshSegTransformRecords.h"

#include "MeshSegDeformationRecord.h"
#include "MeshSegFormat.h"
#include "MeshSegTransforms.h"

#include <stdexcept>

namespace meshseg {

MeshTransformation Translation(const Vec3& vector)
{
  MeshTransformation t;
  t.record.kind = OperationKind::Translate;
  t.record.vector = PointOf(vector);
  t.record.label = Format("Translate by (%.3g, %.3g, %.3g) mm", vector[0], vector[1], vector[2]);
  t.apply = [vector](SurfaceMesh& m) { TranslateMesh(m, vector); };
  return t;
}

MeshTransformation Rotation(const Vec3& axis, double angleDegrees, const Vec3& centre)
{
  MeshTransformation t;
  t.record.kind = OperationKind::Rotate;
  t.record.axis = PointOf(axis);
  t.record.angleDegrees = angleDegrees;
  t.record.center = PointOf(centre);
  const double length = axis.norm();
  const Vec3 u = length > 0.0 ? axis / length : axis;
  t.record.label = Format("Rotate %.3g degrees about ", angleDegrees) + Format("(%.2g, %.2g, %.2g)", u[0], u[1], u[2]);
  t.apply = [=](SurfaceMesh& m) { RotateMesh(m, axis, angleDegrees, centre); };
  return t;
}

MeshTransformation Scaling(double factor, const Vec3& centre)
{
  MeshTransformation t;
  t.record.kind = OperationKind::Scale;
  t.record.factor = factor;
  t.record.center = PointOf(centre);
  t.record.label = Format("Scale by %.4g", factor);
  t.apply = [=](SurfaceMesh& m) { ScaleMesh(m, factor, centre); };
  return t;
}

MeshTransformation TransformationFromMouse(const std::string& mode, const Vec3& centre, const Vec3& extent,
                                           const Vec3& press, const Vec3& current, const Vec3& viewNormal)
{
  MeshTransformation t;
  if (mode == "translate")
    t = Translation(TranslationFromMouse(press, current));
  else if (mode == "rotate")
  {
    Vec3 axis;
    const double angle = RotationFromMouse(centre, press, current, viewNormal, axis);
    t = Rotation(axis, angle, centre);
  }
  else if (mode == "scale")
    t = Scaling(ScaleFactorFromMouse(extent, press, current), centre);
  else
    throw std::invalid_argument("The transformation mode must be 'translate', 'rotate' or 'scale', got '" + mode + "'");
  t.record.press = PointOf(press); // the mouse positions are part of the record (sec. 4.15.2)
  t.record.release = PointOf(current);
  return t;
}

} // namespace meshseg
