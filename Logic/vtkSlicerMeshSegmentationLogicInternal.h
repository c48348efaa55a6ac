#pragma once
// The private implementation of vtkSlicerMeshSegmentationLogic (as 3D Slicer's
// vtkSlicerMarkupsLogic keeps its vtkInternal): the active nodes, the working objects of the
// algorithms, the drag and the transformation in progress, and the edit session that is the one
// commit path. Included by the facade's .cxx files only.

#include "vtkSlicerMeshSegmentationLogic.h"

#include "MeshSegCutterCache.h"
#include "MeshSegDeformationArea.h"
#include "MeshSegEditSession.h"
#include "MeshSegLiveTransform.h"
#include "MeshSegMeshTransaction.h"
#include "MeshSegOptimisationEdits.h"
#include "MeshSegSelfIntersection.h"
#include "MeshSegSliceDrag.h"
#include "MeshSegSmoothing.h"
#include "MeshSegTransformRecords.h"
#include "vtkMeshSegScene.h"

#include <vtkSmartPointer.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

class vtkMRMLMeshNode;
class vtkMRMLMeshSegVolumeNode;
class vtkMRMLVolumeSequenceNode;

struct vtkSlicerMeshSegmentationLogic::vtkInternal
{
  using Vec3 = meshseg::Vec3;
  vtkInternal();

  struct DragState
  {
    std::string meshID;
    int axis = 0, index = 0;
    meshseg::DragPress press; ///< the plane, the centre and the area, the reach
    Vec3 release;             ///< projected onto the slice
    meshseg::VertexPatch patch; ///< the faces and normals the area's moves change, built at the press
    std::unique_ptr<meshseg::MeshTransaction> transaction; // the drag is an operation in progress
  };

  vtkMRMLMeshNode* MeshNode(const std::string& id) const;
  vtkMRMLMeshNode* ActiveMesh() const;
  vtkMRMLMeshSegVolumeNode* ActiveVolume() const;
  vtkMRMLVolumeSequenceNode* ActiveSequence() const;
  vtkMRMLMeshNode* RequireActiveMesh() const;
  /// The active mesh, for an operation: refused during a drag or while another owner locks it.
  vtkMRMLMeshNode* RequireEditableMesh(const char* what) const;
  /// Slice (axis, index) of the active volume.
  meshseg::SlicePlane PlaneOf(int axis, int index) const;
  /// A press on slice (axis, index) of the active volume (MeshSegSliceDrag.h).
  meshseg::DragPress Press(int axis, int index, const Vec3& press, const meshseg::DeformationSettings& settings);
  void Stage(const char* name) const;
  /// The drag's move to \p release, without telling the mesh node and the cutters (the caller does).
  int MoveDrag(const Vec3& release);
  /// An operation on the active mesh through the one commit path; the edges are recomputed after
  /// it when the mesh outgrew them (sec. 4.15.1). Returns the outcome and, in \p edgesRecomputed,
  /// whether it did.
  meshseg::EditSession::Outcome Commit(meshseg::EditSession::Edit edit, bool* edgesRecomputed = nullptr);
  /// An optimisation (MeshSegOptimisationEdits.h) of the active mesh through the commit path.
  OptimisationResult Optimise(meshseg::OperationRecord record,
                              const std::function<meshseg::OptimisationEdit(meshseg::MeshTransaction&)>& optimise);
  /// A whole-mesh transformation from its record (no guard: it cannot make a mesh intersect itself).
  std::string Transform(const meshseg::MeshTransformation& transformation);
  /// Sec. 4.15.1: recompute the edges when the mesh outgrew the box they were found in (an
  /// operation's last stage, unless the caller updates the edges).
  bool RecomputeEdgesIfNeeded();
  /// A mesh removed from the scene takes its history with it (a node added later may get its ID).
  void OnNodeRemoved(vtkObject* scene, unsigned long event, void* node);

  vtkSlicerMeshSegmentationLogic* Self = nullptr;
  vtkSmartPointer<vtkMeshSegScene> Scene;
  unsigned long RemovalObserver = 0;
  std::string ActiveMeshID, ActiveVolumeID, ActiveSequenceID;
  int ActiveItem = -1;
  meshseg::CutterCache Cutters;
  meshseg::VertexPatchBuilder PatchBuilder;
  std::unique_ptr<DragState> Drag;
  std::unique_ptr<meshseg::LiveTransform> LiveTransform;
  meshseg::DeformationAreaFinder AreaFinder;
  meshseg::MeshSmoother Smoother;
  meshseg::SelfIntersectionFinder IntersectionFinder;
  std::function<void(const std::string&)> StageCallback;
  meshseg::EditSession Session;
  bool UpdatesEdgesItself = true;
  meshseg::EdgeDetectionSettings EdgeSettings;
};
