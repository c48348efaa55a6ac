#pragma once
// The edges of one volume near a mesh (sec. 4.4, 4.5, 5.3): a sparse list of edge voxels
// (MeshSegEdgeVoxels.h), each with its quantised gradient direction and its edge class, sorted by
// voxel for fast look-up.
//
// The map remembers the geometry of the volume it was computed on, the index box it covers and
// the mesh extent and centre at that time (for the recompute criteria of sec. 4.15.1). It is
// saved beside the scene file (binary .edges, sec. 5.3: edges are stored so that loading again
// saves the computation) and refused on load when the volume's geometry differs.

#include "MeshSegEdgeVoxels.h"
#include "vtkMRMLMeshSegNode.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

class vtkMRMLMeshSegVolumeNode;

class MESHSEGMRML_EXPORT vtkMRMLEdgeMapNode : public vtkMRMLMeshSegNode
{
public:
  static vtkMRMLEdgeMapNode* New();
  vtkTypeMacro(vtkMRMLEdgeMapNode, vtkMRMLMeshSegNode);
  const char* GetNodeTagName() const override { return "EdgeMap"; }
  vtkMRMLMeshSegNode* CreateNodeInstance() const override { return vtkMRMLEdgeMapNode::New(); }

  using EdgeVoxel = meshseg::EdgeVoxel;
  /// Geometry of the volume the map belongs to.
  struct Geometry
  {
    std::array<uint64_t, 3> dimensions{};
    std::array<double, 3> spacing{}, origin{};
    std::array<double, 9> direction{};
  };

  /// Replace the contents. Edge voxels are sorted by voxel; a voxel given twice is a DataError.
  void SetEdges(std::vector<EdgeVoxel> edges, const Geometry& geometry, const std::array<int64_t, 6>& box);
  const std::vector<EdgeVoxel>& GetEdges() const { return this->Edges; }
  const Geometry& GetGeometry() const { return this->VolumeGeometry; }
  /// Index box (i0, i1, j0, j1, k0, k1), inclusive, that the detection covered.
  const std::array<int64_t, 6>& GetBox() const { return this->Box; }
  uint32_t GetNumberOfClasses() const { return this->NumberOfClasses; }


  static Geometry GeometryOf(const vtkMRMLMeshSegVolumeNode* volume);
  /// Does the map belong to a volume of this geometry? The difference in \p why.
  bool Matches(const Geometry& geometry, std::string* why = nullptr) const;

  /// The volume and mesh it was computed for, and the mesh's extent and centre then.
  void SetVolumeID(const std::string& id) { this->VolumeID = id; }
  const std::string& GetVolumeID() const { return this->VolumeID; }
  void SetMeshReference(const std::array<double, 3>& extent, const std::array<double, 3>& centre);
  const std::array<double, 3>& GetMeshExtent() const { return this->MeshExtent; }
  const std::array<double, 3>& GetMeshCentre() const { return this->MeshCentre; }
  /// How the edges were found, e.g. "log kernel=7 sigma=2.3 zc=0.05" (shown to the user).
  void SetDescription(const std::string& description) { this->Description = description; }
  const std::string& GetDescription() const { return this->Description; }

  /// Binary file: header (magic, version, geometry, box, mesh reference), then the edge voxels.
  void WriteFile(const std::string& path) const;
  /// Throws FileError or DataError (corrupt, truncated); the node is unchanged then.
  void ReadFile(const std::string& path);

  void WriteXML(vtkXMLDataElement* element, const MeshSegSceneFileContext& context) const override;
  void ReadXML(const vtkXMLDataElement* element, const MeshSegSceneFileContext& context) override;
  std::vector<std::string> GetReferencedNodeIDs() const override;
  void UpdateReferenceID(const std::string& oldID, const std::string& newID) override;
  /// A map whose volume has another geometry is refused here (the scene then leaves it out).
  void ResolveReferences(vtkMeshSegScene* scene) override;

protected:
  vtkMRMLEdgeMapNode() = default;
  ~vtkMRMLEdgeMapNode() override = default;

private:
  std::vector<EdgeVoxel> Edges;
  Geometry VolumeGeometry;
  std::array<int64_t, 6> Box{};
  uint32_t NumberOfClasses = 0;
  std::string VolumeID;
  std::array<double, 3> MeshExtent{}, MeshCentre{};
  std::string Description;
};
