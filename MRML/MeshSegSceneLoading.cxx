#include "MeshSegSceneLoading.h"

#include "MeshSegErrors.h"
#include "MeshSegFileUtilities.h"
#include "MeshSegMeshIO.h"
#include "MeshSegVolumeIO.h"
#include "vtkMRMLMeshDisplayNode.h"
#include "vtkMRMLMeshNode.h"
#include "vtkMRMLVolumeNode.h"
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

vtkSmartPointer<vtkMRMLVolumeNode> MakeVolumeNode(const LoadedVolume& loaded, const std::string& name)
{
  auto volume = vtkSmartPointer<vtkMRMLVolumeNode>::New();
  volume->SetName(name);
  volume->SetImage(loaded.image);
  volume->SetOriginalComponentType(loaded.componentType);
  return volume;
}

/// Build the sequence off-scene (this checks the geometry), then add volumes and sequence.
vtkMRMLVolumeSequenceNode* AddSequence(vtkMeshSegScene* scene, const std::vector<vtkSmartPointer<vtkMRMLVolumeNode>>& volumes,
                                       const std::vector<std::string>& indexValues, const std::string& kind,
                                       const std::string& name)
{
  auto sequence = vtkSmartPointer<vtkMRMLVolumeSequenceNode>::New();
  sequence->SetName(name);
  sequence->SetKind(vtkMRMLVolumeSequenceNode::KindFromName(kind));
  for (size_t i = 0; i < volumes.size(); ++i)
    sequence->AddItem(volumes[i], indexValues[i]);
  vtkMeshSegSceneBatch batch(scene);
  for (const auto& volume : volumes)
    scene->AddNode(volume);
  scene->AddNode(sequence);
  return sequence;
}

} // namespace

vtkMRMLVolumeNode* AddVolumeFromFile(vtkMeshSegScene* scene, const std::string& path, const std::string& name)
{
  RequireScene(scene);
  vtkSmartPointer<vtkMRMLVolumeNode> volume = MakeVolumeNode(ReadVolume(path), DefaultName(path, name));
  scene->AddNode(volume);
  return volume;
}

vtkMRMLVolumeSequenceNode* AddVolumeSequenceFromFiles(vtkMeshSegScene* scene, const std::vector<std::string>& paths,
                                                      const std::string& kind, const std::string& name)
{
  RequireScene(scene);
  vtkMRMLVolumeSequenceNode::KindFromName(kind);
  if (paths.empty())
    throw std::invalid_argument("A volume sequence needs at least one file");
  std::vector<vtkSmartPointer<vtkMRMLVolumeNode>> volumes;
  std::vector<std::string> indexValues;
  for (size_t i = 0; i < paths.size(); ++i)
  {
    volumes.push_back(MakeVolumeNode(ReadVolume(paths[i]), DefaultName(paths[i], "")));
    indexValues.push_back(kind == "time" ? std::to_string(i) : volumes.back()->GetName());
  }
  return AddSequence(scene, volumes, indexValues, kind, name.empty() ? DefaultName(paths.front(), "") + "_sequence" : name);
}

vtkMRMLVolumeSequenceNode* AddVolumeSequenceFromFile(vtkMeshSegScene* scene, const std::string& path,
                                                     const std::string& kind, const std::string& name)
{
  RequireScene(scene);
  vtkMRMLVolumeSequenceNode::KindFromName(kind);
  const std::vector<LoadedVolume> loaded = ReadVolumeSeries(path);
  const std::string base = DefaultName(path, name);
  std::vector<vtkSmartPointer<vtkMRMLVolumeNode>> volumes;
  std::vector<std::string> indexValues;
  for (size_t i = 0; i < loaded.size(); ++i)
  {
    volumes.push_back(MakeVolumeNode(loaded[i], base + "_" + std::to_string(i)));
    indexValues.push_back(std::to_string(i));
  }
  return AddSequence(scene, volumes, indexValues, kind, base);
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
  vtkMRMLNodeModifyBlocker blocker(sequence);
  sequence->SetMesh(item, mesh);
  for (int i = 0; i < sequence->GetNumberOfItems(); ++i)
    if (!sequence->GetMesh(i))
      sequence->SetMesh(i, AddMesh(scene, mesh->GetMesh(), mesh->GetName() + " [" + sequence->GetIndexValue(i) + "]"));
}

} // namespace meshseg
