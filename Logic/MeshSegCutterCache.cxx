#include "MeshSegCutterCache.h"

#include "vtkMRMLMeshNode.h"

namespace meshseg {

struct CutterCache::Entry
{
  std::string meshID;
  OpenMesh::Vec3d normal;
  double binWidth = 0.0;
  unsigned long topologyVersion = 0, pointsVersion = 0;
  std::unique_ptr<SliceCutter> cutter;
};

CutterCache::CutterCache() = default;
CutterCache::~CutterCache() = default;

void CutterCache::Clear()
{
  for (auto& entry : this->Entries)
    entry.reset();
}

SliceCutter& CutterCache::CutterFor(vtkMRMLMeshNode* mesh, int axis, const SlicePlane& plane)
{
  std::unique_ptr<Entry>& entry = this->Entries[axis];
  if (!entry || entry->meshID != mesh->GetID() || entry->topologyVersion != mesh->GetTopologyVersion() ||
      entry->normal != plane.normal || entry->binWidth != plane.binWidth)
  {
    entry = std::make_unique<Entry>();
    entry->meshID = mesh->GetID();
    entry->normal = plane.normal;
    entry->binWidth = plane.binWidth;
    entry->cutter = std::make_unique<SliceCutter>(mesh->GetMesh(), plane.normal, plane.binWidth);
  }
  else
  {
    entry->cutter->Rebind(mesh->GetMesh()); // the node's copy of a mesh it shared
    if (entry->pointsVersion != mesh->GetPointsVersion())
      entry->cutter->Rebuild(); // moved by someone else than this logic
  }
  entry->topologyVersion = mesh->GetTopologyVersion();
  entry->pointsVersion = mesh->GetPointsVersion();
  return *entry->cutter;
}

void CutterCache::VerticesMoved(vtkMRMLMeshNode* mesh, const std::vector<int>& vertices)
{
  this->PatchBuilder.Build(mesh->GetMesh(), vertices, this->Patch);
  this->VerticesMoved(mesh, this->Patch);
}

void CutterCache::VerticesMoved(vtkMRMLMeshNode* mesh, const VertexPatch& patch)
{
  const unsigned long before = mesh->GetPointsVersion();
  mesh->PointsModified(patch);
  for (auto& entry : this->Entries)
    if (entry && entry->meshID == mesh->GetID() && entry->pointsVersion == before &&
        entry->topologyVersion == mesh->GetTopologyVersion())
    {
      entry->cutter->Rebind(mesh->GetMesh()); // the node's copy of a mesh it shared
      entry->cutter->VerticesMoved(patch);
      entry->pointsVersion = mesh->GetPointsVersion();
    }
}

} // namespace meshseg
