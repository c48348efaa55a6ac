// The facade's start grown from one click (MeshSegRegionGrowing.h): a region of the active volume
// turned into a mesh, through the one commit path when it replaces the active mesh.
#include "vtkSlicerMeshSegmentationLogic.h"
#include "vtkSlicerMeshSegmentationLogicInternal.h"

#include "MeshSegFormat.h"
#include "MeshSegLabelmapSurface.h"
#include "MeshSegRegionGrowing.h"
#include "MeshSegSceneLoading.h"
#include "vtkMRMLMeshNode.h"
#include "vtkMRMLMeshSegVolumeNode.h"

#include <itkImage.h>

#include <stdexcept>

using meshseg::EditSession;
using meshseg::OperationRecord;
using meshseg::SurfaceMesh;

vtkMRMLMeshNode* vtkSlicerMeshSegmentationLogic::GrowFromClick(const Vec3& point, std::optional<double> radius,
                                                               meshseg::GrowingMethod method)
{
  vtkInternal& d = *this->Internal;
  vtkMRMLMeshSegVolumeNode* volume = d.ActiveVolume();
  if (!volume)
    throw std::logic_error("Grow from click: no active volume");
  if (d.Drag || d.LiveTransform)
    throw std::logic_error("Grow from click: a drag is in progress");
  volume->RequireImage("Grow from click");
  vtkMRMLMeshNode* mesh = d.ActiveMesh();
  if (mesh)
    d.RequireEditableMesh("Grow from click");
  d.Stage("grow from click");
  meshseg::RegionGrowingSettings growing;
  growing.radius = radius;
  growing.method = method;
  const meshseg::GrownRegion region = meshseg::GrowRegion(*volume->GetImage(), point, growing);
  d.Stage("labelmap to mesh");
  meshseg::LabelmapSurface surface = meshseg::LabelmapToMesh(*region.labelmap, 1.0);
  const std::string label = "Grow from click at " + meshseg::Format("(%.1f, %.1f, %.1f)", point[0], point[1], point[2]) +
                            " (" + std::to_string(region.voxels) + " voxels, box " + meshseg::Format("%g", region.radius) +
                            " mm, " + std::to_string(surface.mesh.n_faces()) + " triangles)";
  if (!mesh)
  {
    vtkMRMLMeshNode* grown = meshseg::AddMesh(d.Scene, surface.mesh, "Grown");
    this->SetActive(grown, volume);
    return grown;
  }
  EditSession::Edit edit;
  edit.mesh = mesh;
  edit.record.kind = meshseg::OperationKind::GrowFromClick;
  edit.guarding = EditSession::Guarding::NotNeeded; // LabelmapToMesh hands back no self-intersection
  edit.compute = [&](meshseg::MeshTransaction& transaction, OperationRecord& record) {
    record.label = label;
    transaction.ReplaceMesh(std::make_shared<SurfaceMesh>(std::move(surface.mesh)));
  };
  d.Commit(std::move(edit));
  return mesh;
}
