#include "MeshSegNodeAdapters.h"

#include "MeshSegEdgeBox.h"
#include "MeshSegIcosphere.h"
#include "MeshSegLabelmap.h"
#include "MeshSegSceneLoading.h"
#include "vtkMRMLEdgeMapNode.h"
#include "vtkMRMLMeshSegVolumeNode.h"

#include <itkImage.h>

#include <stdexcept>

namespace meshseg {

vtkMRMLMeshNode* AddIcosphere(vtkMeshSegScene* scene, const std::array<double, 3>& center, double radius,
                              int subdivisions, const std::string& name)
{
  if (!scene)
    throw std::invalid_argument("No scene");
  return AddMesh(scene, MakeIcosphere(center, radius, subdivisions), name);
}

std::array<int64_t, 6> EdgeDetectionBox(const SurfaceMesh& mesh, const vtkMRMLMeshSegVolumeNode* volume, double factor)
{
  volume->RequireImage("EdgeDetectionBox");
  return EdgeDetectionBox(mesh, *volume->GetImage(), factor);
}

StickyEdgesResult ApplyStickyEdges(SurfaceMesh& mesh, const DeformationFrame& frame, const Vec3& droppedCentre,
                                   const vtkMRMLEdgeMapNode& edges, const vtkMRMLMeshSegVolumeNode& volume, double u)
{
  volume.RequireImage("ApplyStickyEdges");
  return ApplyStickyEdges(mesh, frame, droppedCentre, edges.GetEdges(), *volume.GetImage(), u);
}

std::vector<Vec3> TrackVertices(const vtkMRMLMeshSegVolumeNode& fixed, const vtkMRMLMeshSegVolumeNode& moving,
                                const SurfaceMesh& mesh, const MotionTrackingSettings& settings,
                                const std::atomic<bool>* cancel)
{
  fixed.RequireImage("TrackVertices");
  moving.RequireImage("TrackVertices");
  return TrackVertices(*fixed.GetImage(), *moving.GetImage(), mesh, settings, cancel);
}

FloatImage3Pointer MeshToLabelmap(const SurfaceMesh& mesh, const vtkMRMLMeshSegVolumeNode& reference)
{
  if (!reference.HasImage())
    throw std::invalid_argument("MeshToLabelmap: the reference volume has no image");
  return MeshToLabelmap(mesh, *reference.GetImage());
}

} // namespace meshseg
