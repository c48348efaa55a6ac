#pragma once
// A 4D data set: an ordered list of volumes of one geometry (sec. 1.4, 4.15.1), either time
// points (3D+T) or modalities (3D+M), each with an index value ("0.4" s, "PET"), and one mesh per
// item (a 4D segmentation is one mesh per volume). The thesis assumes registered volumes: adding
// a volume whose voxel grid differs from the first item's is a DataError.
// Items refer to volume and mesh nodes of the same scene by ID; the scene refuses to remove a
// node that a sequence refers to.

#include "vtkMRMLMeshSegNode.h"

#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkMRMLMeshNode;
class vtkMRMLMeshSegVolumeNode;

class MESHSEGMRML_EXPORT vtkMRMLVolumeSequenceNode : public vtkMRMLMeshSegNode
{
public:
  static vtkMRMLVolumeSequenceNode* New();
  vtkTypeMacro(vtkMRMLVolumeSequenceNode, vtkMRMLMeshSegNode);
  const char* GetNodeTagName() const override { return "VolumeSequence"; }
  vtkMRMLMeshSegNode* CreateNodeInstance() const override { return vtkMRMLVolumeSequenceNode::New(); }

  enum class Kind { Time, Modality };
  static const char* KindName(Kind kind); ///< "time" or "modality"
  /// "time" or "modality"; throws std::invalid_argument otherwise.
  static Kind KindFromName(const std::string& name);

  enum : unsigned long
  {
    CurrentItemChangedEvent = vtkCommand::UserEvent + 300,
  };

  void SetKind(Kind kind);
  Kind GetKind() const { return this->SequenceKind; }

  /// Append a volume (it must be in a scene before the sequence is saved). Throws
  /// std::invalid_argument for a null volume or one without image, DataError when its geometry
  /// differs from the first item's. The sequence is unchanged when it throws.
  void AddItem(vtkMRMLMeshSegVolumeNode* volume, const std::string& indexValue);
  /// Remove item i (its volume and mesh stay in the scene).
  void RemoveItem(int item);
  int GetNumberOfItems() const { return static_cast<int>(this->Items.size()); }
  vtkMRMLMeshSegVolumeNode* GetVolume(int item) const;
  const std::string& GetIndexValue(int item) const;

  /// The mesh of item i (nullptr when the item has none yet).
  vtkMRMLMeshNode* GetMesh(int item) const;
  void SetMesh(int item, vtkMRMLMeshNode* mesh);

  void SetCurrentItem(int item);
  int GetCurrentItem() const { return this->CurrentItem; }

  std::vector<std::string> GetReferencedNodeIDs() const override;
  void UpdateReferenceID(const std::string& oldID, const std::string& newID) override;
  void ResolveReferences(vtkMeshSegScene* scene) override;
  void WriteXML(vtkXMLDataElement* element, const MeshSegSceneFileContext& context) const override;
  void ReadXML(const vtkXMLDataElement* element, const MeshSegSceneFileContext& context) override;

protected:
  vtkMRMLVolumeSequenceNode() = default;
  ~vtkMRMLVolumeSequenceNode() override = default;

private:
  struct Item
  {
    vtkSmartPointer<vtkMRMLMeshSegVolumeNode> volume;
    vtkSmartPointer<vtkMRMLMeshNode> mesh;
    std::string indexValue;
    std::string volumeID; // set when read from a file, until ResolveReferences
    std::string meshID;
  };
  void CheckItem(int item, const char* what) const;

  Kind SequenceKind = Kind::Time;
  std::vector<Item> Items;
  int CurrentItem = 0;
};
