#include "MeshSegSceneLoading.h"

#include "MeshSegErrors.h"
#include "MeshSegFileUtilities.h"
#include "MeshSegMeshIO.h"
#include "MeshSegVolumeIO.h"
#include "vtkMRMLMeshDisplayNode.h"
#include "vtkMRMLMeshNode.h"
#include "vtkMRMLMeshSegVolumeNode.h"
#include "vtkMRMLVolumeSequenceNode.h"
#include "vtkMeshSegScene.h"

#include <itkImage.h>
#include <vtkNew.h>

#include <filesystem>
#include <stdexcept>

namespace meshseg {

namespace {

void RequireScene(vtkMeshSegScene* scene)
{
  if (!scene)
    throw std::invalid_argument("No scene");
}

std::string DefaultName(const std::string& path, const std::string& name)
{
  if (!name.empty())
    return name;
  std::string stem = std::filesystem::path(path).filename().string();
  const std::string extension = FileExtension(path);
  return stem.substr(0, stem.size() - extension.size());
}

vtkSmartPointer<vtkMRMLMeshSegVolumeNode> MakeVolumeNode(const LoadedVolume& loaded, const std::string& name)
{
  auto volume = vtkSmartPointer<vtkMRMLMeshSegVolumeNode>::New();
  volume->SetName(name);
  volume->SetImage(loaded.image);
  volume->SetOriginalComponentType(loaded.componentType);
  return volume;
}

/// The sequence of the volumes, built off-scene (this checks their geometry).
LoadedVolumeSet MakeSequence(std::vector<vtkSmartPointer<vtkMRMLMeshSegVolumeNode>> volumes,
                             const std::vector<std::string>& indexValues, const std::string& kind, const std::string& name)
{
  LoadedVolumeSet set;
  set.sequence = vtkSmartPointer<vtkMRMLVolumeSequenceNode>::New();
  set.sequence->SetName(name);
  set.sequence->SetKind(vtkMRMLVolumeSequenceNode::KindFromName(kind));
  for (size_t i = 0; i < volumes.size(); ++i)
    set.sequence->AddItem(volumes[i], indexValues[i]);
  set.volumes = std::move(volumes);
  return set;
}

LoadedVolumeSet ReadSequenceFiles(const std::vector<std::string>& paths, const std::string& kind, const std::string& name)
{
  vtkMRMLVolumeSequenceNode::KindFromName(kind);
  if (paths.empty())
    throw std::invalid_argument("A volume sequence needs at least one file");
  std::vector<vtkSmartPointer<vtkMRMLMeshSegVolumeNode>> volumes;
  std::vector<std::string> indexValues;
  for (size_t i = 0; i < paths.size(); ++i)
  {
    volumes.push_back(MakeVolumeNode(ReadVolume(paths[i]), DefaultName(paths[i], "")));
    indexValues.push_back(kind == "time" ? std::to_string(i) : volumes.back()->GetName());
  }
  return MakeSequence(std::move(volumes), indexValues, kind, name.empty() ? DefaultName(paths.front(), "") + "_sequence" : name);
}

LoadedVolumeSet ReadSequenceFile(const std::string& path, const std::string& kind, const std::string& name)
{
  vtkMRMLVolumeSequenceNode::KindFromName(kind);
  const std::vector<LoadedVolume> loaded = ReadVolumeSeries(path);
  const std::string base = DefaultName(path, name);
  std::vector<vtkSmartPointer<vtkMRMLMeshSegVolumeNode>> volumes;
  std::vector<std::string> indexValues;
  for (size_t i = 0; i < loaded.size(); ++i)
  {
    volumes.push_back(MakeVolumeNode(loaded[i], base + "_" + std::to_string(i)));
    indexValues.push_back(std::to_string(i));
  }
  return MakeSequence(std::move(volumes), indexValues, kind, base);
}

} // namespace

LoadedVolumeSet ReadVolumeFiles(const std::vector<std::string>& paths, const std::string& kind)
{
  if (paths.size() > 1)
    return ReadSequenceFiles(paths, kind, "");
  if (paths.empty())
    throw std::invalid_argument("No volume file given");
  // A 4D file becomes a sequence of its volumes, a 3D file a volume (the header tells which).
  if (CountVolumesInFile(paths[0]) > 1)
    return ReadSequenceFile(paths[0], kind, "");
  LoadedVolumeSet set;
  set.volumes.push_back(MakeVolumeNode(ReadVolume(paths[0]), DefaultName(paths[0], "")));
  return set;
}

vtkMRMLMeshSegNode* AddVolumeSet(vtkMeshSegScene* scene, const LoadedVolumeSet& set)
{
  RequireScene(scene);
  if (set.volumes.empty() || (!set.sequence && set.volumes.size() != 1))
    throw std::invalid_argument("AddVolumeSet: one volume, or the volumes of a sequence");
  vtkMeshSegSceneBatch batch(scene);
  for (const auto& volume : set.volumes)
    scene->AddNode(volume);
  if (!set.sequence)
    return set.volumes.front();
  scene->AddNode(set.sequence);
  return set.sequence;
}

vtkMRMLMeshSegVolumeNode* AddVolumeFromFile(vtkMeshSegScene* scene, const std::string& path, const std::string& name)
{
  RequireScene(scene);
  vtkSmartPointer<vtkMRMLMeshSegVolumeNode> volume = MakeVolumeNode(ReadVolume(path), DefaultName(path, name));
  scene->AddNode(volume);
  return volume;
}

vtkMRMLVolumeSequenceNode* AddVolumeSequenceFromFiles(vtkMeshSegScene* scene, const std::vector<std::string>& paths,
                                                      const std::string& kind, const std::string& name)
{
  RequireScene(scene);
  return vtkMRMLVolumeSequenceNode::SafeDownCast(AddVolumeSet(scene, ReadSequenceFiles(paths, kind, name)));
}

vtkMRMLVolumeSequenceNode* AddVolumeSequenceFromFile(vtkMeshSegScene* scene, const std::string& path,
                                                     const std::string& kind, const std::string& name)
{
  RequireScene(scene);
  return vtkMRMLVolumeSequenceNode::SafeDownCast(AddVolumeSet(scene, ReadSequenceFile(path, kind, name)));
}

vtkMRMLMeshNode* AddMesh(vtkMeshSegScene* scene, const SurfaceMesh& mesh, const std::string& name)
{
  RequireScene(scene);
  auto display = vtkSmartPointer<vtkMRMLMeshDisplayNode>::New();
  display->SetName(name + " display");
  auto node = vtkSmartPointer<vtkMRMLMeshNode>::New();
  node->SetName(name);
  node->SetMesh(mesh);
  vtkMeshSegSceneBatch batch(scene);
  scene->AddNode(display);
  node->SetDisplayNodeID(display->GetID());
  scene->AddNode(node);
  return node;
}

vtkMRMLMeshNode* AddMeshFromFile(vtkMeshSegScene* scene, const std::string& path, MeshCheckReport* report,
                                 const std::string& name)
{
  RequireScene(scene);
  return AddMesh(scene, ReadSurfaceMesh(path, report), DefaultName(path, name));
}

void AssignMeshToSequence(vtkMeshSegScene* scene, vtkMRMLVolumeSequenceNode* sequence, vtkMRMLMeshNode* mesh, int item)
{
  RequireScene(scene);
  if (!sequence || sequence->GetScene() != scene || !mesh || mesh->GetScene() != scene)
    throw std::invalid_argument("AssignMeshToSequence: the sequence and the mesh must be in the scene");
  if (item < 0 || item >= sequence->GetNumberOfItems())
    throw std::out_of_range("AssignMeshToSequence: item " + std::to_string(item) + " is out of range");
  vtkMeshSegSceneBatch batch(scene);
  vtkMRMLMeshSegNodeModifyBlocker blocker(sequence);
  sequence->SetMesh(item, mesh);
  for (int i = 0; i < sequence->GetNumberOfItems(); ++i)
    if (!sequence->GetMesh(i))
      sequence->SetMesh(i, AddMesh(scene, mesh->GetMesh(), mesh->GetName() + " [" + sequence->GetIndexValue(i) + "]"));
}

} // namespace meshseg
