#pragma once
// A surface mesh in the scene (sec. 4.2, 5.3). Holds the OpenMesh triangle mesh and refers to its
// display node. Whoever changes the mesh calls PointsModified() (positions only) or
// TopologyModified() (vertices or faces added or removed); both fire MeshModifiedEvent, and the
// rendering polydata follows: rebuilt after a topology change, points rewritten in place otherwise.
// The mesh can be shared without a copy (undo steps, 4D tasks): the node copies a shared mesh
// before it changes it, so a shared mesh never changes.

#include "MeshSegLocalNormals.h"
#include "MeshSegSurfaceMesh.h"
#include "vtkMRMLMeshSegNode.h"

#include <vtkSmartPointer.h>

#include <memory>
#include <vector>

class vtkMRMLMeshDisplayNode;
class vtkPolyData;

class MESHSEGMRML_EXPORT vtkMRMLMeshNode : public vtkMRMLMeshSegNode
{
public:
  static vtkMRMLMeshNode* New();
  vtkTypeMacro(vtkMRMLMeshNode, vtkMRMLMeshSegNode);
  const char* GetNodeTagName() const override { return "Mesh"; }
  vtkMRMLMeshSegNode* CreateNodeInstance() const override { return vtkMRMLMeshNode::New(); }

  enum : unsigned long
  {
    MeshModifiedEvent = vtkCommand::UserEvent + 200,
  };

  const meshseg::SurfaceMesh& GetMesh() const { return *this->Mesh; }
  /// For in-place edits by the operation that owns the node; call PointsModified() or
  /// TopologyModified() afterwards. While ShareMesh() has handed the mesh out, the node first
  /// makes its own copy (copy on write): a reference from GetMesh() taken before then still
  /// shows the shared state, not the edit.
  meshseg::SurfaceMesh& GetMutableMesh() { return this->Own(); }
  /// Replace the mesh (a topology change) by a copy of \p mesh (OpenMesh's meshes have no move:
  /// one assignment, reusing the node's buffers). Normals are recomputed. Throws std::logic_error
  /// while the node is locked (vtkMRMLMeshSegNode::Lock).
  void SetMesh(const meshseg::SurfaceMesh& mesh);
  /// The same for a mesh whose normals are up to date (one another node held, or one whose
  /// normals the operation updated): they are copied, not recomputed, which is most of
  /// SetMesh's cost (3 ms of 3.5 at 20480 triangles).
  void SetMeshWithCurrentNormals(const meshseg::SurfaceMesh& mesh);
  /// The same without copying: the node shares \p mesh (normals up to date) with whoever holds
  /// it, and copies it before its first change (an undo step's after-state, a task's result).
  void AdoptMesh(std::shared_ptr<const meshseg::SurfaceMesh> mesh);
  /// The mesh as it is now, without copying it: it never changes afterwards, since the node
  /// copies it before its next change, so undo steps keep it and tasks on other threads read it.
  /// Throws std::logic_error while the node is locked (a live drag edits it in place).
  std::shared_ptr<const meshseg::SurfaceMesh> ShareMesh() const;
  /// Replace every vertex position (one per vertex, finite). Throws std::invalid_argument for a
  /// wrong count or a non-finite coordinate and std::logic_error while the node is locked; the
  /// mesh is then unchanged.
  void SetPoints(const std::vector<meshseg::SurfaceMesh::Point>& points);

  /// Vertex positions changed: recompute normals, fire MeshModifiedEvent.
  void PointsModified();
  /// Only these vertices moved: recompute the normals around them (the cost of a mouse move is
  /// then proportional to the moved region, not to the mesh), fire MeshModifiedEvent.
  void PointsModified(const std::vector<int>& movedVertices);
  /// Recompute the normals around these vertices only, without an event: for an operation's
  /// intermediate states, which it commits with one PointsModified at the end.
  void UpdateNormals(const std::vector<int>& movedVertices);
  /// Vertices or faces changed: recompute normals, fire MeshModifiedEvent.
  void TopologyModified();
  /// Increases with every topology change; the points version with every change.
  unsigned long GetTopologyVersion() const { return this->TopologyVersion; }
  unsigned long GetPointsVersion() const { return this->PointsVersion; }

  /// The mesh as polydata for rendering and VTK filters, kept up to date lazily.
  vtkPolyData* GetPolyData();

  void SetDisplayNodeID(const std::string& id);
  const std::string& GetDisplayNodeID() const { return this->DisplayNodeID; }
  /// The display node, looked up in the scene (nullptr when there is none).
  vtkMRMLMeshDisplayNode* GetDisplayNode() const;

  std::vector<std::string> GetReferencedNodeIDs() const override;
  /// A scene file's displayNodeID must name a mesh display node.
  void ResolveReferences(vtkMeshSegScene* scene) override;
  void UpdateReferenceID(const std::string& oldID, const std::string& newID) override;
  /// Writes the mesh beside the scene file as VTK XML polydata (exact doubles, LPS).
  void WriteXML(vtkXMLDataElement* element, const MeshSegSceneFileContext& context) const override;
  void ReadXML(const vtkXMLDataElement* element, const MeshSegSceneFileContext& context) override;

protected:
  vtkMRMLMeshNode();
  ~vtkMRMLMeshNode() override;

private:
  /// Throws std::logic_error while the node is locked (vtkMRMLMeshSegNode::Lock).
  void RequireUnlocked() const;
  /// The points version and the events after any change (the normals already updated).
  void MeshChanged();
  /// This node made its mesh and no one else holds it: it may change it in place.
  bool SoleOwner() const;
  /// The mesh to change in place: copied first unless SoleOwner().
  meshseg::SurfaceMesh& Own();
  /// Copy \p mesh into the node's own mesh (its buffers reused when SoleOwner()).
  void Store(const meshseg::SurfaceMesh& mesh);
  /// Make a new mesh of the node's own from \p mesh.
  void StoreCopy(const meshseg::SurfaceMesh& mesh);

  // Never null. Writable is the same object while the node made it itself (not adopted): a
  // const-made object is never changed; the node changes it only while no one shares it.
  std::shared_ptr<const meshseg::SurfaceMesh> Mesh;
  meshseg::SurfaceMesh* Writable = nullptr;
  std::string DisplayNodeID;
  unsigned long TopologyVersion = 1;
  unsigned long PointsVersion = 1;
  vtkSmartPointer<vtkPolyData> PolyData;
  unsigned long PolyDataTopologyVersion = 0;
  unsigned long PolyDataPointsVersion = 0;
  // The normals after PointsModified(movedVertices) and UpdateNormals, around what moved.
  meshseg::LocalNormalUpdater Normals;
};
