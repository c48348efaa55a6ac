#pragma once
// The algorithms (Logic/Algorithms) know no scene: they take meshes and ITK images. These thin
// adapters apply them to the scene's nodes, for the facade, the bindings, the command and the
// tests.

#include "MeshSegLogicExport.h"
#include "MeshSegMotionTracking.h"
#include "MeshSegStickyEdges.h"
#include "MeshSegSurfaceMesh.h"

#include <array>
#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

class vtkMeshSegScene;
class vtkMRMLEdgeMapNode;
class vtkMRMLMeshNode;
class vtkMRMLMeshSegVolumeNode;

namespace meshseg {

/// An icosphere start mesh (MeshSegIcosphere.h) added to the scene with its display node.
MESHSEGLOGIC_EXPORT vtkMRMLMeshNode* AddIcosphere(vtkMeshSegScene* scene, const std::array<double, 3>& center,
                                                  double radius, int subdivisions, const std::string& name = "Sphere");

/// EdgeDetectionBox (MeshSegEdgeBox.h) on the volume's image; throws std::logic_error for a volume
/// without one.
MESHSEGLOGIC_EXPORT std::array<int64_t, 6> EdgeDetectionBox(const SurfaceMesh& mesh, const vtkMRMLMeshSegVolumeNode* volume,
                                                            double factor = 1.5);

/// ApplyStickyEdges (MeshSegStickyEdges.h) with the edge map node's voxels, found on \p volume.
MESHSEGLOGIC_EXPORT StickyEdgesResult ApplyStickyEdges(SurfaceMesh& mesh, const DeformationFrame& frame,
                                                       const Vec3& droppedCentre, const vtkMRMLEdgeMapNode& edges,
                                                       const vtkMRMLMeshSegVolumeNode& volume, double u = 5.0);

/// TrackVertices (MeshSegMotionTracking.h) between two volumes' images.
MESHSEGLOGIC_EXPORT std::vector<Vec3> TrackVertices(const vtkMRMLMeshSegVolumeNode& fixed,
                                                    const vtkMRMLMeshSegVolumeNode& moving, const SurfaceMesh& mesh,
                                                    const MotionTrackingSettings& settings,
                                                    const std::atomic<bool>* cancel = nullptr);

/// MeshToLabelmap (MeshSegLabelmap.h) on the reference volume's grid; throws
/// std::invalid_argument for a reference without an image.
MESHSEGLOGIC_EXPORT FloatImage3Pointer MeshToLabelmap(const SurfaceMesh& mesh, const vtkMRMLMeshSegVolumeNode& reference);

} // namespace meshseg
