// The facade's outline deformation (MeshSegOutlineEdit.h) through the one commit path.
#include "vtkSlicerMeshSegmentationLogic.h"
#include "vtkSlicerMeshSegmentationLogicInternal.h"

#include "MeshSegDeformationRecord.h"
#include "MeshSegOutlineEdit.h"
#include "vtkMRMLMeshNode.h"
#include "vtkMRMLMeshSegVolumeNode.h"

#include <stdexcept>

using meshseg::EditSession;
using meshseg::OperationRecord;

vtkSlicerMeshSegmentationLogic::OutlineResult vtkSlicerMeshSegmentationLogic::DeformToOutline(
  int axis, int index, const std::vector<Vec3>& points, bool closed, std::optional<double> kernelSize,
  meshseg::Attenuation attenuation, double strength)
{
  vtkInternal& d = *this->Internal;
  if (kernelSize && !(*kernelSize > 0.0 && std::isfinite(*kernelSize)))
    throw std::invalid_argument("The outline's kernel size must be a positive number of mm");
  vtkMRMLMeshNode* mesh = d.RequireEditableMesh("An outline");
  const meshseg::SlicePlane plane = d.PlaneOf(axis, index);
  EditSession::Edit edit;
  edit.mesh = mesh;
  edit.record.kind = meshseg::OperationKind::DeformToOutline;
  edit.record.sliceAxis = axis;
  edit.record.sliceIndex = index;
  for (const Vec3& p : points)
    edit.record.outline.push_back(meshseg::PointOf(p));
  edit.record.closed = closed;
  edit.record.kernelSize = kernelSize ? *kernelSize : 0.0;
  edit.record.attenuation = meshseg::AttenuationName(attenuation);
  edit.record.strength = strength;
  edit.guarding = EditSession::Guarding::MovedVertices;
  OutlineResult result;
  edit.compute = [&](meshseg::MeshTransaction& transaction, OperationRecord& record) {
    const meshseg::SliceCut cut = this->CutSlice(axis, index);
    const meshseg::OutlineEditResult done = meshseg::OutlineEdit(transaction, cut, plane, record, d.AreaFinder);
    result.matched = done.matched;
    result.constrained = done.constrained;
    result.moved = done.moved;
    result.largestMove = done.largestMove;
    result.kernelSize = record.kernelSize;
  };
  const EditSession::Outcome outcome = d.Commit(std::move(edit), &result.edgesRecomputed);
  result.label = outcome.label;
  result.selfIntersectionsPrevented = outcome.selfIntersectionsPrevented;
  result.scaledTo = outcome.scaledTo;
  if (!outcome.committed)
    result.moved = 0;
  return result;
}
