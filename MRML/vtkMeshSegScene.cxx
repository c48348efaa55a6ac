#include "vtkMeshSegScene.h"

#include "MeshSegErrors.h"
#include "MeshSegFileUtilities.h"
#include "MeshSegVTKMessageCapture.h"
#include "vtkMRMLEdgeMapNode.h"
#include "vtkMRMLMeshDisplayNode.h"
#include "vtkMRMLMeshNode.h"
#include "vtkMRMLMeshSegNode.h"
#include "vtkMRMLMeshSegVolumeNode.h"
#include "vtkMRMLVolumeSequenceNode.h"

#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLParser.h>
#include <vtkXMLUtilities.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <filesystem>
#include <set>
#include <stdexcept>

namespace fs = std::filesystem;

vtkStandardNewMacro(vtkMeshSegScene);

namespace {

constexpr const char* SceneTag = "MeshSegScene";
constexpr int SceneFileVersion = 1;

std::map<std::string, vtkSmartPointer<vtkMRMLMeshSegNode>>& NodeClassRegistry()
{
  static std::map<std::string, vtkSmartPointer<vtkMRMLMeshSegNode>> registry = [] {
    std::map<std::string, vtkSmartPointer<vtkMRMLMeshSegNode>> builtIn;
    for (vtkSmartPointer<vtkMRMLMeshSegNode> prototype :
         { vtkSmartPointer<vtkMRMLMeshSegNode>::Take(vtkMRMLMeshNode::New()),
           vtkSmartPointer<vtkMRMLMeshSegNode>::Take(vtkMRMLMeshDisplayNode::New()),
           vtkSmartPointer<vtkMRMLMeshSegNode>::Take(vtkMRMLMeshSegVolumeNode::New()),
           vtkSmartPointer<vtkMRMLMeshSegNode>::Take(vtkMRMLVolumeSequenceNode::New()),
           vtkSmartPointer<vtkMRMLMeshSegNode>::Take(vtkMRMLEdgeMapNode::New()) })
      builtIn[prototype->GetNodeTagName()] = prototype;
    return builtIn;
  }();
  return registry;
}

/// A scene file holds a few elements per node, nested three deep; anything much bigger or deeper
/// is refused before VTK builds its element tree (whose recursive destructor overflows the stack
/// on a file nested 150,000 deep).
constexpr std::uintmax_t MaximumSceneFileBytes = 64u << 20;
constexpr int MaximumSceneDepth = 32;

/// A streaming pass over the file that only tracks how deep the elements nest.
class NestingDepthParser : public vtkXMLParser
{
public:
  static NestingDepthParser* New();
  vtkTypeMacro(NestingDepthParser, vtkXMLParser);
  bool TooDeep = false;

protected:
  void StartElement(const char*, const char**) override { this->TooDeep |= ++this->Depth > MaximumSceneDepth; }
  void EndElement(const char*) override { --this->Depth; }
  int ParsingComplete() override { return this->TooDeep; }

private:
  int Depth = 0;
};
vtkStandardNewMacro(NestingDepthParser);

void CheckSceneFileShape(const std::string& sceneFile)
{
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(sceneFile, ec);
  if (ec)
    throw meshseg::FileError(meshseg::FileError::Reason::Unreadable, "Cannot read '" + sceneFile + "': " + ec.message());
  if (size > MaximumSceneFileBytes)
    throw meshseg::DataError("'" + sceneFile + "' is " + std::to_string(size >> 20) +
                             " MB; a scene file is at most " + std::to_string(MaximumSceneFileBytes >> 20) + " MB");
  meshseg::VTKMessageCapture messages; // a syntax error is reported by the real parse below
  vtkNew<NestingDepthParser> parser;
  parser->SetFileName(sceneFile.c_str());
  parser->Parse();
  if (parser->TooDeep)
    throw meshseg::DataError("'" + sceneFile + "' nests its elements more than " + std::to_string(MaximumSceneDepth) +
                             " deep; it is not a MeshSegmentation scene file");
}

MeshSegSceneFileContext ContextFor(const std::string& sceneFile);

/// The data files an existing scene file names (those inside its folder); none when there is no
/// readable scene file there.
std::set<std::string> DataFilesOf(const std::string& sceneFile, const MeshSegSceneFileContext& context)
{
  std::set<std::string> files;
  std::error_code ec;
  if (!fs::is_regular_file(sceneFile, ec))
    return files;
  try
  {
    CheckSceneFileShape(sceneFile);
    meshseg::VTKMessageCapture messages;
    vtkSmartPointer<vtkXMLDataElement> root =
      vtkSmartPointer<vtkXMLDataElement>::Take(vtkXMLUtilities::ReadElementFromFile(sceneFile.c_str()));
    if (!root || !root->GetName() || std::string(root->GetName()) != SceneTag)
      return files;
    for (int i = 0; i < root->GetNumberOfNestedElements(); ++i)
      if (const char* fileName = root->GetNestedElement(i)->GetAttribute("fileName"))
      {
        context.DataFile(fileName, "scene file"); // only files inside the folder are ever removed
        files.insert(fileName);
      }
  }
  catch (const std::exception&)
  {
    files.clear(); // not a scene file we wrote: leave every file as it is
  }
  return files;
}

/// Whether a file name is one a save of this scene gives a data file of a later generation:
/// "<stem>.<node ID>.<generation digits>.<extension>".
bool IsGenerationDataFile(const std::string& name, const MeshSegSceneFileContext& context)
{
  const std::string prefix = context.fileStem + ".";
  if (name.compare(0, prefix.size(), prefix) != 0)
    return false;
  auto isWord = [](const std::string& text, bool digitsOnly) {
    return !text.empty() && std::all_of(text.begin(), text.end(), [&](unsigned char c) {
      return digitsOnly ? std::isdigit(c) != 0 : (std::isalnum(c) != 0 || c == '_');
    });
  };
  const std::string rest = name.substr(prefix.size());
  const auto first = rest.find('.'), second = first == std::string::npos ? first : rest.find('.', first + 1);
  return second != std::string::npos && isWord(rest.substr(0, first), false) &&
         isWord(rest.substr(first + 1, second - first - 1), true) && isWord(rest.substr(second + 1), false);
}

/// What saves of this scene killed half way left: data files of a generation no scene file names
/// (written before the scene file was replaced) and their temporary files.
void RemoveLeftoversOfKilledSaves(const MeshSegSceneFileContext& context, const std::set<std::string>& named)
{
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(context.folder, ec))
  {
    const std::string name = entry.path().filename().string();
    const std::string temporaryOf = meshseg::AbandonedTemporaryTarget(name);
    if ((!temporaryOf.empty() && IsGenerationDataFile(temporaryOf, context)) ||
        (IsGenerationDataFile(name, context) && !named.count(name) && entry.is_regular_file(ec)))
      fs::remove(entry.path(), ec);
  }
}

MeshSegSceneFileContext ContextFor(const std::string& sceneFile)
{
  const fs::path path(sceneFile);
  MeshSegSceneFileContext context;
  context.folder = path.parent_path().empty() ? "." : path.parent_path().string();
  context.fileStem = path.stem().string();
  return context;
}

} // namespace

vtkMeshSegScene::~vtkMeshSegScene()
{
  for (const auto& [node, tag] : this->ObserverTags)
  {
    node->RemoveObserver(tag);
    node->Scene = nullptr;
  }
}

void vtkMeshSegScene::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Nodes: " << this->Nodes.size() << "\n";
  for (const auto& node : this->Nodes)
    os << indent.GetNextIndent() << node->GetID() << " (" << node->GetClassName() << ") '"
       << node->GetName() << "'\n";
}

void vtkMeshSegScene::RegisterNodeClass(vtkMRMLMeshSegNode* prototype)
{
  if (!prototype)
    throw std::invalid_argument("RegisterNodeClass: null prototype");
  NodeClassRegistry()[prototype->GetNodeTagName()] = prototype;
}

std::string vtkMeshSegScene::GenerateUniqueID(const std::string& tag)
{
  int& next = this->NextIDNumber[tag];
  std::string id;
  do
  {
    id = tag + std::to_string(++next);
  } while (this->NodesByID.count(id));
  return id;
}

vtkMRMLMeshSegNode* vtkMeshSegScene::AddNode(vtkMRMLMeshSegNode* node)
{
  if (!node)
    throw std::invalid_argument("AddNode: the node is null");
  if (node->Scene)
    throw std::invalid_argument("AddNode: node '" + node->GetID() + "' is already in a scene");
  if (node->ID.empty() || this->NodesByID.count(node->ID))
    node->ID = this->GenerateUniqueID(node->GetNodeTagName());
  node->Scene = this;
  this->Nodes.emplace_back(node);
  this->NodesByID[node->ID] = node;
  this->ObserverTags[node] =
    node->AddObserver(vtkCommand::ModifiedEvent, this, &vtkMeshSegScene::OnNodeModified);
  this->InvokeEvent(NodeAddedEvent, node);
  this->Modified();
  return node;
}

std::vector<std::string> vtkMeshSegScene::GetReferencingNodeIDs(const std::string& id) const
{
  std::vector<std::string> referencing;
  for (const auto& node : this->Nodes)
  {
    const auto references = node->GetReferencedNodeIDs();
    if (std::find(references.begin(), references.end(), id) != references.end())
      referencing.push_back(node->GetID());
  }
  return referencing;
}

void vtkMeshSegScene::RemoveNode(vtkMRMLMeshSegNode* node)
{
  if (!node || node->Scene != this)
    throw std::invalid_argument("RemoveNode: the node is not in this scene");
  if (node->IsLocked())
    throw std::logic_error("RemoveNode: node '" + node->GetID() + "' is in use (" + node->GetLockReason() +
                           "); end that first");
  const auto referencing = this->GetReferencingNodeIDs(node->GetID());
  if (!referencing.empty())
    throw std::invalid_argument("RemoveNode: node '" + node->GetID() + "' is referenced by '" +
                                referencing.front() + "'; remove that node first");
  vtkSmartPointer<vtkMRMLMeshSegNode> keepAlive = node; // until the removed event has been handled
  node->RemoveObserver(this->ObserverTags[node]);
  this->ObserverTags.erase(node);
  this->NodesByID.erase(node->GetID());
  this->Nodes.erase(std::find(this->Nodes.begin(), this->Nodes.end(), keepAlive));
  node->Scene = nullptr;
  this->InvokeEvent(NodeRemovedEvent, node);
  this->Modified();
}

void vtkMeshSegScene::Clear()
{
  vtkMeshSegSceneBatch batch(this);
  // Remove referencing nodes first: walk from the newest node, which can only refer to older ones
  // or to nodes that are removed in a later round.
  while (!this->Nodes.empty())
  {
    bool removedAny = false;
    for (auto it = this->Nodes.rbegin(); it != this->Nodes.rend(); ++it)
    {
      if (this->GetReferencingNodeIDs((*it)->GetID()).empty())
      {
        this->RemoveNode(*it);
        removedAny = true;
        break;
      }
    }
    if (!removedAny)
      throw std::logic_error("Clear: nodes refer to each other in a cycle");
  }
}

vtkMRMLMeshSegNode* vtkMeshSegScene::GetNodeByID(const std::string& id) const
{
  const auto it = this->NodesByID.find(id);
  return it == this->NodesByID.end() ? nullptr : it->second;
}

std::vector<vtkMRMLMeshSegNode*> vtkMeshSegScene::GetNodesByName(const std::string& name) const
{
  std::vector<vtkMRMLMeshSegNode*> found;
  for (const auto& node : this->Nodes)
    if (node->GetName() == name)
      found.push_back(node);
  return found;
}

std::vector<vtkMRMLMeshSegNode*> vtkMeshSegScene::GetNodesByClass(const std::string& className) const
{
  std::vector<vtkMRMLMeshSegNode*> found;
  for (const auto& node : this->Nodes)
    if (node->IsA(className.c_str()))
      found.push_back(node);
  return found;
}

std::vector<vtkMRMLMeshSegNode*> vtkMeshSegScene::GetNodes() const
{
  std::vector<vtkMRMLMeshSegNode*> nodes;
  for (const auto& node : this->Nodes)
    nodes.push_back(node);
  return nodes;
}

void vtkMeshSegScene::StartBatch()
{
  if (this->BatchDepth++ == 0)
    this->InvokeEvent(StartBatchProcessEvent, nullptr);
}

void vtkMeshSegScene::EndBatch()
{
  if (this->BatchDepth == 0)
    throw std::logic_error("EndBatch without StartBatch");
  if (--this->BatchDepth == 0)
    this->InvokeEvent(EndBatchProcessEvent, nullptr);
}

void vtkMeshSegScene::OnNodeModified(vtkObject* caller, unsigned long, void*)
{
  this->InvokeEvent(NodeModifiedEvent, caller);
}

void vtkMeshSegScene::Save(const std::string& sceneFile) const
{
  for (const auto& node : this->Nodes)
    for (const auto& reference : node->GetReferencedNodeIDs())
      if (!this->GetNodeByID(reference))
        throw meshseg::DataError("Cannot save the scene: node '" + node->GetID() +
                                 "' refers to '" + reference + "', which is not in the scene");

  // Atomic as a whole: the data files are written under new names, then the scene file is
  // replaced (by rename), then the data files only the old scene file used are removed. At every
  // moment the scene file on disk names a complete set of data files.
  MeshSegSceneFileContext context = ContextFor(sceneFile);
  const std::set<std::string> previous = DataFilesOf(sceneFile, context);
  if (!previous.empty())
  {
    static std::atomic<unsigned> saves{ 0 };
    do
    {
      context.generation = "." + std::to_string(std::chrono::system_clock::now().time_since_epoch().count() % 1000000007) +
        std::to_string(saves++);
    } while (std::any_of(previous.begin(), previous.end(), [&](const std::string& file) {
      return file.find(context.generation + ".") != std::string::npos;
    }));
  }
  std::set<std::string> written;
  vtkNew<vtkXMLDataElement> root;
  root->SetName(SceneTag);
  root->SetIntAttribute("version", SceneFileVersion);
  try
  {
    for (const auto& node : this->Nodes)
    {
      vtkNew<vtkXMLDataElement> element;
      element->SetName(node->GetNodeTagName());
      node->WriteXML(element, context); // writes the node's data file, if it has one
      if (const char* fileName = element->GetAttribute("fileName"))
        written.insert(fileName);
      root->AddNestedElement(element);
    }
    meshseg::WriteAtomically(sceneFile, [&](const std::string& temporary) {
      if (!vtkXMLUtilities::WriteElementToFile(root, temporary.c_str(), nullptr))
        throw meshseg::FileError(meshseg::FileError::Reason::Unwritable, "Cannot write scene file '" + sceneFile + "'");
    });
  }
  catch (...)
  {
    std::error_code ignored;
    for (const std::string& file : written)
      if (!previous.count(file))
        fs::remove(fs::path(context.folder) / file, ignored);
    throw;
  }
  std::error_code ignored;
  for (const std::string& file : previous)
    if (!written.count(file))
      fs::remove(fs::path(context.folder) / file, ignored);
  RemoveLeftoversOfKilledSaves(context, written);
}

void vtkMeshSegScene::Import(const std::string& sceneFile)
{
  meshseg::RequireExistingPath(sceneFile);
  CheckSceneFileShape(sceneFile);
  vtkSmartPointer<vtkXMLDataElement> root;
  {
    meshseg::VTKMessageCapture messages; // a parse error becomes the exception below
    root = vtkSmartPointer<vtkXMLDataElement>::Take(vtkXMLUtilities::ReadElementFromFile(sceneFile.c_str()));
  }
  if (!root || !root->GetName() || std::string(root->GetName()) != SceneTag)
    throw meshseg::DataError("'" + sceneFile + "' is not a MeshSegmentation scene file");
  int version = 0;
  if (!root->GetScalarAttribute("version", version) || version > SceneFileVersion)
    throw meshseg::DataError("'" + sceneFile + "': unsupported scene file version");

  // 1. Create and read every node (with its data) without touching this scene.
  const MeshSegSceneFileContext context = ContextFor(sceneFile);
  std::vector<vtkSmartPointer<vtkMRMLMeshSegNode>> created;
  std::map<std::string, vtkMRMLMeshSegNode*> createdByID;
  for (int i = 0; i < root->GetNumberOfNestedElements(); ++i)
  {
    vtkXMLDataElement* element = root->GetNestedElement(i);
    const auto prototype = NodeClassRegistry().find(element->GetName());
    if (prototype == NodeClassRegistry().end())
      throw meshseg::DataError("'" + sceneFile + "': unknown node type '" + element->GetName() + "'");
    const char* id = element->GetAttribute("id");
    if (!id || !*id || createdByID.count(id))
      throw meshseg::DataError("'" + sceneFile + "': a " + std::string(element->GetName()) +
                               " element has a missing or duplicate id");
    auto node = vtkSmartPointer<vtkMRMLMeshSegNode>::Take(prototype->second->CreateNodeInstance());
    node->ReadXML(element, context);
    node->ID = id;
    createdByID[id] = node;
    created.push_back(node);
  }

  // 2. Rename IDs that collide with this scene's, and make references follow.
  std::set<std::string> taken;
  for (const auto& [id, node] : this->NodesByID)
    taken.insert(id);
  for (const auto& node : created)
    taken.insert(node->ID);
  for (const auto& node : created)
  {
    if (!this->NodesByID.count(node->ID))
      continue;
    const std::string oldID = node->ID;
    std::string newID;
    int& next = this->NextIDNumber[node->GetNodeTagName()];
    do
    {
      newID = node->GetNodeTagName() + std::to_string(++next);
    } while (taken.count(newID));
    taken.insert(newID);
    node->ID = newID;
    for (const auto& other : created)
      other->UpdateReferenceID(oldID, newID);
  }

  // 3. Resolve references among the new nodes (this checks e.g. a sequence's geometry) before
  // anything is added.
  vtkNew<vtkMeshSegScene> staging;
  for (const auto& node : created)
  {
    staging->Nodes.push_back(node);
    staging->NodesByID[node->ID] = node;
  }
  this->ImportWarnings.clear();
  for (auto it = created.begin(); it != created.end();)
  {
    try
    {
      (*it)->ResolveReferences(staging);
      ++it;
    }
    catch (const meshseg::StaleDataError& stale)
    {
      // Derived data that no longer fits (an edge map of a changed volume): leave it out.
      this->ImportWarnings.push_back(stale.what());
      staging->NodesByID.erase((*it)->ID);
      staging->Nodes.erase(std::find(staging->Nodes.begin(), staging->Nodes.end(), *it));
      it = created.erase(it);
    }
  }
  for (const auto& node : created)
    for (const auto& reference : node->GetReferencedNodeIDs())
      if (!staging->NodesByID.count(reference))
        throw meshseg::DataError("'" + sceneFile + "': node '" + node->ID + "' refers to missing node '" +
                                 reference + "'");
  staging->Nodes.clear();
  staging->NodesByID.clear();

  // 4. Add them all.
  vtkMeshSegSceneBatch batch(this);
  for (const auto& node : created)
    this->AddNode(node);
}
