#include "MeshSegOutlineEdit.h"

#include "MeshSegDeformationRecord.h"
#include "MeshSegFormat.h"
#include "MeshSegKernelSize.h"
#include "MeshSegOutlineDeformation.h"

namespace meshseg {

OutlineEditResult OutlineEdit(MeshTransaction& transaction, const SliceCut& cut, const SlicePlane& plane,
                              OperationRecord& record, DeformationAreaFinder& finder)
{
  std::vector<Vec3> points;
  points.reserve(record.outline.size());
  for (const OperationRecord::Point& p : record.outline)
    points.push_back(VecOf(p));
  const OutlineMatch match = MatchOutline(cut, plane, points, record.closed);
  SurfaceMesh& mesh = transaction.Mesh();
  if (!(record.kernelSize > 0.0))
    record.kernelSize = AutoOutlineKernelSize(mesh, match.largestMove);
  OutlineSpreadSettings settings;
  settings.kernelSize = record.kernelSize;
  settings.attenuation = AttenuationFromName(record.attenuation);
  settings.strength = record.strength;
  const OutlineField field = SpreadOutlineMotion(mesh, cut, match, settings, finder);
  transaction.WillMove(field.vertices);
  for (size_t i = 0; i < field.vertices.size(); ++i)
  {
    const SurfaceMesh::VertexHandle vh(field.vertices[i]);
    mesh.set_point(vh, mesh.point(vh) + field.displacements[i]);
  }
  record.label = std::string("Outline (") + (record.closed ? "closed, " : "open, ") + std::to_string(record.outline.size()) +
                 " points, k=" + Format("%.3g", record.kernelSize) + " mm) at " + SliceOrientationName({ plane.normal[0], plane.normal[1], plane.normal[2] }) +
                 " slice " + std::to_string(record.sliceIndex);
  OutlineEditResult result;
  result.matched = match.matched;
  result.constrained = field.constrained;
  result.moved = static_cast<int>(field.vertices.size());
  result.largestMove = match.largestMove;
  return result;
}

} // namespace meshseg
