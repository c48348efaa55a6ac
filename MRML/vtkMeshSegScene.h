#pragma once
// The MeshSegmentation scene: the single source of truth. It owns the nodes, gives them unique
// IDs, answers look-ups by ID, name and class, and fires events when nodes are added, removed or
// modified, and around batches of changes. It reads and writes the XML scene file; each node
// writes its bulk data (images, meshes) into a file beside it.
//
// This is our own scene, not 3D Slicer's vtkMRMLScene.

#include "MeshSegMRMLExport.h"

#include <vtkCommand.h>
#include <vtkObject.h>
#include <vtkSmartPointer.h>

#include <functional>
#include <map>
#include <string>
#include <vector>

class vtkMRMLMeshSegNode;

class MESHSEGMRML_EXPORT vtkMeshSegScene : public vtkObject
{
public:
  static vtkMeshSegScene* New();
  vtkTypeMacro(vtkMeshSegScene, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Events; the call data is the node concerned (nullptr for batch events).
  enum SceneEventType : unsigned long
  {
    NodeAddedEvent = vtkCommand::UserEvent + 100,
    NodeRemovedEvent,
    NodeModifiedEvent,
    StartBatchProcessEvent,
    EndBatchProcessEvent,
  };

  /// Add a node and take a reference to it. It gets a unique ID (its own if it has one that is
  /// free, otherwise "<Tag><n>"). Throws std::invalid_argument for a null node or one already in a
  /// scene. Returns the node.
  vtkMRMLMeshSegNode* AddNode(vtkMRMLMeshSegNode* node);
  /// Remove a node. Throws std::invalid_argument when it is not in this scene or when another
  /// node refers to it (the scene is unchanged then).
  void RemoveNode(vtkMRMLMeshSegNode* node);
  /// Remove every node.
  void Clear();

  vtkMRMLMeshSegNode* GetNodeByID(const std::string& id) const;
  std::vector<vtkMRMLMeshSegNode*> GetNodesByName(const std::string& name) const;
  /// Nodes that are of the class or derive from it (vtkObject::IsA), in the order added.
  std::vector<vtkMRMLMeshSegNode*> GetNodesByClass(const std::string& className) const;
  std::vector<vtkMRMLMeshSegNode*> GetNodes() const;
  size_t GetNumberOfNodes() const { return this->Nodes.size(); }
  /// IDs of the nodes that refer to the given node.
  std::vector<std::string> GetReferencingNodeIDs(const std::string& id) const;

  /// Batch: StartBatchProcessEvent at the outermost start, EndBatchProcessEvent at its end.
  void StartBatch();
  void EndBatch();
  bool IsBatchProcessing() const { return this->BatchDepth > 0; }

  /// Write the scene file (XML) and the data files beside it, each through a temporary file.
  void Save(const std::string& sceneFile) const;
  /// Read a scene file and add its nodes (IDs that collide are renamed, references follow).
  /// All data are read before anything is added: on any error (FileError/DataError) the scene
  /// is left as it was.
  void Import(const std::string& sceneFile);
  /// What the last Import left out (derived data that no longer matched, e.g. an edge map of a
  /// volume whose geometry changed).
  const std::vector<std::string>& GetImportWarnings() const { return this->ImportWarnings; }

  /// Make a node class known to Import, by its XML tag. The built-in classes are registered.
  static void RegisterNodeClass(vtkMRMLMeshSegNode* prototype);

protected:
  vtkMeshSegScene() = default;
  ~vtkMeshSegScene() override;

private:
  std::string GenerateUniqueID(const std::string& tag);
  void OnNodeModified(vtkObject* caller, unsigned long, void*);

  std::vector<vtkSmartPointer<vtkMRMLMeshSegNode>> Nodes;
  std::map<std::string, vtkMRMLMeshSegNode*> NodesByID;
  std::map<vtkMRMLMeshSegNode*, unsigned long> ObserverTags;
  std::map<std::string, int> NextIDNumber;
  int BatchDepth = 0;
  std::vector<std::string> ImportWarnings;

  vtkMeshSegScene(const vtkMeshSegScene&) = delete;
  void operator=(const vtkMeshSegScene&) = delete;
};

/// RAII batch on a scene.
class vtkMeshSegSceneBatch
{
public:
  explicit vtkMeshSegSceneBatch(vtkMeshSegScene* scene) : Scene(scene) { scene->StartBatch(); }
  ~vtkMeshSegSceneBatch() { this->Scene->EndBatch(); }
  vtkMeshSegSceneBatch(const vtkMeshSegSceneBatch&) = delete;
  vtkMeshSegSceneBatch& operator=(const vtkMeshSegSceneBatch&) = delete;

private:
  vtkMeshSegScene* Scene;
};
