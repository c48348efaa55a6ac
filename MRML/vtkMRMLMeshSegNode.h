#pragma once
// Base of every scene node. A node holds state only, never runs an algorithm.
// - Identity: a unique ID given by the scene, and a user-visible name.
// - Events: vtkCommand::ModifiedEvent plus the custom events of subclasses; between
//   StartModify() and EndModify() they are held back and fired once each at the end.
// - Serialisation: WriteXML/ReadXML write and read the node's attributes; bulk data (images,
//   meshes) is written beside the scene file by the storage functions (see vtkMeshSegScene).

#include "MeshSegMRMLExport.h"

#include <vtkCommand.h>
#include <vtkObject.h>

#include <set>
#include <string>
#include <vector>

class vtkMeshSegScene;
class vtkXMLDataElement;

/// Paths and options a node needs while it is written to or read from a scene file.
struct MeshSegSceneFileContext
{
  std::string folder;    ///< folder of the scene file; data file names are relative to it
  std::string fileStem;  ///< scene file name without extension, prefixed to data file names
  /// Put between the node ID and the extension of the data file names: a save over an existing
  /// scene writes its data under new names, so the old scene file stays complete until the new
  /// one replaces it.
  std::string generation;

  /// The path of a data file named in a scene file. Throws DataError unless the name is relative
  /// and, with symbolic links resolved, stays inside the scene's folder: a scene file never makes
  /// the program read (or say whether there is) a file elsewhere.
  std::string DataFile(const char* fileName, const std::string& element) const;
};

class MESHSEGMRML_EXPORT vtkMRMLMeshSegNode : public vtkObject
{
public:
  vtkTypeMacro(vtkMRMLMeshSegNode, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Name of the XML element of this node class; also the prefix of generated IDs.
  virtual const char* GetNodeTagName() const = 0;
  /// A new empty node of the same class (used when a scene file is read).
  virtual vtkMRMLMeshSegNode* CreateNodeInstance() const = 0;

  const std::string& GetID() const { return this->ID; }
  const std::string& GetName() const { return this->Name; }
  virtual void SetName(const std::string& name);
  vtkMeshSegScene* GetScene() const { return this->Scene; }

  /// Hold back events until the matching EndModify; returns the previous state for EndModify.
  bool StartModify();
  /// Restore the state StartModify returned; when events are no longer held, fire each pending
  /// event once.
  void EndModify(bool previouslyDisabled);
  void Modified() override;

  /// Fire a custom event now, or once at EndModify when events are held back.
  void InvokeCustomModifiedEvent(unsigned long eventId);

  /// IDs of nodes this node refers to; the scene refuses to remove a referenced node.
  virtual std::vector<std::string> GetReferencedNodeIDs() const { return {}; }
  /// Called when the scene renames a referenced node (an ID collision on import).
  virtual void UpdateReferenceID(const std::string& /*oldID*/, const std::string& /*newID*/) {}
  /// Called after all nodes of a scene file exist, so that references can be resolved.
  virtual void ResolveReferences(vtkMeshSegScene* /*scene*/) {}

  /// An operation in progress (a live drag) owns the node until Unlock(): the scene refuses to
  /// remove it, and a node that can be edited refuses edits from anyone else meanwhile.
  void Lock(const std::string& reason) { this->LockReason = reason; }
  void Unlock() { this->LockReason.clear(); }
  bool IsLocked() const { return !this->LockReason.empty(); }
  const std::string& GetLockReason() const { return this->LockReason; }

  /// Write attributes (and data files) of the node into an XML element.
  virtual void WriteXML(vtkXMLDataElement* element, const MeshSegSceneFileContext& context) const;
  /// Read attributes (and data files); throws DataError or FileError, leaving the node unchanged.
  virtual void ReadXML(const vtkXMLDataElement* element, const MeshSegSceneFileContext& context);

protected:
  /// Strict attribute readers for ReadXML: an absent attribute leaves \p value as it is; one that
  /// is present must be exactly that many finite numbers (an integer for the int form), otherwise
  /// DataError names the element and the attribute.
  static void ReadNumberAttribute(const vtkXMLDataElement* element, const char* name, double& value);
  static void ReadNumberAttribute(const vtkXMLDataElement* element, const char* name, int& value);
  static void ReadNumbersAttribute(const vtkXMLDataElement* element, const char* name, double* values, int count);

  vtkMRMLMeshSegNode() = default;
  ~vtkMRMLMeshSegNode() override = default;

private:
  friend class vtkMeshSegScene;
  std::string ID;
  std::string Name;
  vtkMeshSegScene* Scene = nullptr; // not owned: the scene owns its nodes
  bool ModifiedEventsDisabled = false;
  bool ModifiedEventPending = false;
  std::set<unsigned long> PendingCustomEvents;
  std::string LockReason;

  vtkMRMLMeshSegNode(const vtkMRMLMeshSegNode&) = delete;
  void operator=(const vtkMRMLMeshSegNode&) = delete;
};

/// RAII: holds back a node's events for the lifetime of the blocker.
class vtkMRMLMeshSegNodeModifyBlocker
{
public:
  explicit vtkMRMLMeshSegNodeModifyBlocker(vtkMRMLMeshSegNode* node)
    : Node(node), PreviouslyDisabled(node->StartModify()) {}
  ~vtkMRMLMeshSegNodeModifyBlocker() { this->Node->EndModify(this->PreviouslyDisabled); }
  vtkMRMLMeshSegNodeModifyBlocker(const vtkMRMLMeshSegNodeModifyBlocker&) = delete;
  vtkMRMLMeshSegNodeModifyBlocker& operator=(const vtkMRMLMeshSegNodeModifyBlocker&) = delete;

private:
  vtkMRMLMeshSegNode* Node;
  bool PreviouslyDisabled;
};
