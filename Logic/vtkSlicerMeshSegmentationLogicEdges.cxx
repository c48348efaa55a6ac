// The logic facade's edges (sec. 4.3 to 4.5, 5.3): the active volume's edge map, an edge
// detection around the active mesh into it, and its recompute when the mesh outgrew the box the
// edges were found in (sec. 4.15.1). Not undo steps: edges are derived data.

#include "vtkSlicerMeshSegmentationLogic.h"
#include "vtkSlicerMeshSegmentationLogicInternal.h"

#include "MeshSegEdgeBox.h"
#include "MeshSegEdgeMaps.h"
#include "vtkMRMLEdgeMapNode.h"
#include "vtkMRMLMeshNode.h"

#include <chrono>
#include <stdexcept>

bool vtkSlicerMeshSegmentationLogic::vtkInternal::RecomputeEdgesIfNeeded()
{
  return this->UpdatesEdgesItself && this->Self->GetEdgeMap() && this->Self->UpdateEdges();
}

vtkMRMLEdgeMapNode* vtkSlicerMeshSegmentationLogic::GetEdgeMap() const
{
  return meshseg::EdgeMapOf(this->Internal->Scene, this->Internal->ActiveVolumeID);
}

vtkSlicerMeshSegmentationLogic::EdgeResult vtkSlicerMeshSegmentationLogic::DetectEdges(
  const meshseg::EdgeDetectionSettings& settings)
{
  vtkInternal& d = *this->Internal;
  vtkMRMLMeshNode* mesh = d.RequireActiveMesh();
  meshseg::ValidateEdgeDetectionSettings(settings);
  const auto start = std::chrono::steady_clock::now();
  const meshseg::EdgeMapDetection detected = meshseg::DetectEdgesIntoMap(
    d.Scene, d.ActiveVolume(), mesh->GetMesh(), settings, [&d](const char* stage) { d.Stage(stage); });
  d.EdgeSettings = settings;
  EdgeResult result;
  result.box = detected.box;
  result.edgeVoxels = detected.map->GetEdges().size();
  result.classes = detected.map->GetNumberOfClasses();
  result.method = detected.method;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

void vtkSlicerMeshSegmentationLogic::SetEdgeDetectionSettings(const meshseg::EdgeDetectionSettings& settings)
{
  meshseg::ValidateEdgeDetectionSettings(settings);
  this->Internal->EdgeSettings = settings;
}

const meshseg::EdgeDetectionSettings& vtkSlicerMeshSegmentationLogic::GetEdgeDetectionSettings() const
{
  return this->Internal->EdgeSettings;
}

void vtkSlicerMeshSegmentationLogic::SetUpdatesEdgesItself(bool itself) { this->Internal->UpdatesEdgesItself = itself; }

bool vtkSlicerMeshSegmentationLogic::EdgesNeedUpdate() const
{
  const vtkMRMLMeshNode* mesh = this->GetActiveMesh();
  if (!mesh || !this->GetActiveVolume())
    return false;
  const vtkMRMLEdgeMapNode* map = this->GetEdgeMap();
  return !map || meshseg::EdgesNeedRecompute(map->GetMeshExtent(), map->GetMeshCentre(), mesh->GetMesh());
}

bool vtkSlicerMeshSegmentationLogic::UpdateEdges()
{
  if (!this->EdgesNeedUpdate())
    return false;
  try
  {
    this->DetectEdges(this->Internal->EdgeSettings);
  }
  catch (const std::invalid_argument&)
  {
    return false; // the mesh left the volume: keep the edges it had; Sticky Edges finds none there
  }
  return true;
}
