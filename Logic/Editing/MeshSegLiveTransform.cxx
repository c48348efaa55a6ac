#include "MeshSegLiveTransform.h"

#include "MeshSegTransformRecords.h"
#include "MeshSegTransforms.h"
#include "vtkMRMLMeshNode.h"

namespace meshseg {

LiveTransform::LiveTransform(vtkMRMLMeshNode* mesh, const std::string& mode, const Vec3& press, const Vec3& viewNormal)
  : Node(mesh), TransformMode(mode), PressPosition(press), CurrentPosition(press), Normal(viewNormal)
{
  if (mode != "translate" && mode != "rotate" && mode != "scale")
    throw std::invalid_argument("The transformation mode must be 'translate', 'rotate' or 'scale', got '" + mode + "'");
  if (!IsFinite(press) || !IsFinite(viewNormal) || viewNormal.norm() == 0.0)
    throw std::invalid_argument("The press position and the view normal must be finite (and the normal not zero)");
  for (const auto vh : mesh->GetMesh().vertices())
    this->Before.push_back(mesh->GetMesh().point(vh));
  this->Centre = MeshCentre(mesh->GetMesh());
  this->Extent = MeshExtent(mesh->GetMesh());
  mesh->Lock("a transformation in progress");
}

void LiveTransform::Update(const Vec3& current)
{
  if (!IsFinite(current))
    throw std::invalid_argument("The mouse position must be finite");
  // The numbers first: a drag that would scale by a factor <= 0 throws here and keeps the last state.
  const MeshTransformation transformation = TransformationFromMouse(this->TransformMode, this->Centre, this->Extent,
                                                                    this->PressPosition, current, this->Normal);
  this->RestorePressState();
  transformation.apply(this->Node->GetMutableMesh());
  this->CurrentPosition = current;
  this->Node->PointsModified();
}

void LiveTransform::Cancel()
{
  this->Node->Unlock();
  this->RestorePressState();
  this->Node->PointsModified();
}

void LiveTransform::RestorePressState()
{
  SurfaceMesh& mesh = this->Node->GetMutableMesh();
  for (const auto vh : mesh.vertices())
    mesh.set_point(vh, this->Before[static_cast<size_t>(vh.idx())]);
}

} // namespace meshseg
