#include "MeshSegEdgeMaps.h"

#include "vtkMRMLEdgeMapNode.h"
#include "vtkMRMLMeshSegVolumeNode.h"
#include "vtkMeshSegScene.h"


namespace meshseg {

vtkMRMLEdgeMapNode* EdgeMapOf(vtkMeshSegScene* scene, const std::string& volumeID)
{
  if (!scene || volumeID.empty())
    return nullptr;
  for (vtkMRMLMeshSegNode* node : scene->GetNodesByClass("vtkMRMLEdgeMapNode"))
  {
    auto* map = vtkMRMLEdgeMapNode::SafeDownCast(node);
    if (map->GetVolumeID() == volumeID)
      return map;
  }
  return nullptr;
}

EdgeMapDetection DetectEdgesIntoMap(vtkMeshSegScene* scene, vtkMRMLMeshSegVolumeNode* volume, const SurfaceMesh& mesh,
                                    const EdgeDetectionSettings& settings, const std::function<void(const char*)>& stage)
{
  volume->RequireImage("DetectEdgesIntoMap");
  MeshEdges edges = DetectMeshEdges(*volume->GetImage(), mesh, settings, stage);
  EdgeMapDetection result;
  result.box = edges.box;
  result.method = edges.method;
  vtkSmartPointer<vtkMRMLEdgeMapNode> map = EdgeMapOf(scene, volume->GetID());
  const bool created = !map;
  if (created)
  {
    map = vtkSmartPointer<vtkMRMLEdgeMapNode>::New();
    map->SetName(volume->GetName() + " edges");
    map->SetVolumeID(volume->GetID());
  }
  SetEdgeMap(map, std::move(edges), volume);
  if (created)
    scene->AddNode(map);
  result.map = map;
  return result;
}

void SetEdgeMap(vtkMRMLEdgeMapNode* map, MeshEdges edges, const vtkMRMLMeshSegVolumeNode* volume)
{
  vtkMRMLMeshSegNodeModifyBlocker blocker(map);
  map->SetEdges(std::move(edges.voxels), vtkMRMLEdgeMapNode::GeometryOf(volume), edges.box);
  map->SetMeshReference(edges.meshExtent, edges.meshCentre);
  map->SetDescription(edges.description);
}

} // namespace meshseg
