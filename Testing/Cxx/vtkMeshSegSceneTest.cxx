// The scene: IDs, look-ups, events, batches, references, and the XML scene file round trip.
#include "MeshSegErrors.h"
#include "MeshSegFileUtilities.h"
#include "MeshSegTestUtilities.h"
#include "vtkMRMLMeshDisplayNode.h"
#include "vtkMRMLMeshNode.h"
#include "vtkMRMLMeshSegVolumeNode.h"
#include "vtkMRMLVolumeSequenceNode.h"
#include "vtkMeshSegScene.h"

#include <gtest/gtest.h>
#include <itkImage.h>
#include <vtkCallbackCommand.h>
#include <vtkNew.h>

#include <fstream>
#include <regex>

using meshseg::FloatImage3;
using meshseg::SurfaceMesh;
using meshseg::testing::MakeTestCube;
using meshseg::testing::ScratchFolder;

namespace {

/// Records the events a scene fires, with the node each concerns.
struct SceneEventLog
{
  explicit SceneEventLog(vtkMeshSegScene* scene)
  {
    this->Callback->SetClientData(this);
    this->Callback->SetCallback([](vtkObject*, unsigned long event, void* self, void* callData) {
      auto* log = static_cast<SceneEventLog*>(self);
      auto* node = static_cast<vtkMRMLMeshSegNode*>(callData);
      log->Events.emplace_back(event, node ? node->GetID() : "");
    });
    for (unsigned long event : { vtkMeshSegScene::NodeAddedEvent, vtkMeshSegScene::NodeRemovedEvent,
                                 vtkMeshSegScene::NodeModifiedEvent, vtkMeshSegScene::StartBatchProcessEvent,
                                 vtkMeshSegScene::EndBatchProcessEvent })
      scene->AddObserver(event, this->Callback);
  }
  size_t CountOf(unsigned long event) const
  {
    return std::count_if(this->Events.begin(), this->Events.end(), [&](const auto& e) { return e.first == event; });
  }
  std::vector<std::pair<unsigned long, std::string>> Events;
  vtkNew<vtkCallbackCommand> Callback;
};

vtkSmartPointer<vtkMRMLMeshSegVolumeNode> MakeVolume(const std::string& name, float value, double spacingZ = 2.0)
{
  auto image = FloatImage3::New();
  FloatImage3::RegionType region;
  region.SetSize({ { 5, 4, 3 } });
  image->SetRegions(region);
  const double spacing[3] = { 0.9, 0.9, spacingZ };
  const double origin[3] = { -10.0, 5.5, 2.25 };
  image->SetSpacing(spacing);
  image->SetOrigin(origin);
  image->Allocate();
  for (size_t v = 0; v < region.GetNumberOfPixels(); ++v)
    image->GetBufferPointer()[v] = value + static_cast<float>(v);
  auto volume = vtkSmartPointer<vtkMRMLMeshSegVolumeNode>::New();
  volume->SetName(name);
  volume->SetImage(image);
  volume->SetOriginalComponentType("short");
  return volume;
}

vtkSmartPointer<vtkMRMLMeshNode> MakeMeshWithDisplay(vtkMeshSegScene* scene, const std::string& name, double size)
{
  auto display = vtkSmartPointer<vtkMRMLMeshDisplayNode>::New();
  scene->AddNode(display);
  auto mesh = vtkSmartPointer<vtkMRMLMeshNode>::New();
  mesh->SetName(name);
  mesh->SetMesh(MakeTestCube(size));
  mesh->SetDisplayNodeID(display->GetID());
  scene->AddNode(mesh);
  return mesh;
}

/// A scene with a volume, a mesh, and a 3-item sequence whose items have meshes.
void FillScene(vtkMeshSegScene* scene)
{
  scene->AddNode(MakeVolume("mr", 100.0f));
  auto mesh = MakeMeshWithDisplay(scene, "tumour", 10.0);
  mesh->GetDisplayNode()->SetColor({ 0.25, 0.5, 0.75 });
  mesh->GetDisplayNode()->SetOpacity(0.4);
  mesh->GetDisplayNode()->SetVisibility2D(false);
  mesh->GetDisplayNode()->SetSliceIntersectionThickness(3.5);
  auto sequence = vtkSmartPointer<vtkMRMLVolumeSequenceNode>::New();
  sequence->SetName("cine");
  sequence->SetKind(vtkMRMLVolumeSequenceNode::Kind::Modality);
  for (int i = 0; i < 3; ++i)
  {
    auto volume = MakeVolume("item" + std::to_string(i), 10.0f * i);
    scene->AddNode(volume);
    sequence->AddItem(volume, i == 0 ? "CT" : i == 1 ? "MR" : "PET");
    sequence->SetMesh(i, MakeMeshWithDisplay(scene, "lv" + std::to_string(i), 5.0 + i));
  }
  sequence->SetCurrentItem(1);
  scene->AddNode(sequence);
}

} // namespace

TEST(vtkMeshSegScene, NodesGetUniqueIDsAndCanBeLookedUp)
{
  vtkNew<vtkMeshSegScene> scene;
  vtkNew<vtkMRMLMeshNode> a, b;
  vtkNew<vtkMRMLMeshDisplayNode> display;
  a->SetName("liver");
  b->SetName("liver");
  scene->AddNode(a);
  scene->AddNode(b);
  scene->AddNode(display);
  EXPECT_EQ(a->GetID(), "Mesh1");
  EXPECT_EQ(b->GetID(), "Mesh2");
  EXPECT_EQ(display->GetID(), "MeshDisplay1");
  EXPECT_EQ(scene->GetNodeByID("Mesh2"), b.GetPointer());
  EXPECT_EQ(scene->GetNodeByID("Mesh9"), nullptr);
  EXPECT_EQ(scene->GetNodesByName("liver").size(), 2u);
  EXPECT_EQ(scene->GetNodesByClass("vtkMRMLMeshNode").size(), 2u);
  EXPECT_EQ(scene->GetNodesByClass("vtkMRMLMeshSegNode").size(), 3u) << "look-up by class includes subclasses";
  EXPECT_EQ(a->GetScene(), scene.GetPointer());
  EXPECT_THROW(scene->AddNode(a), std::invalid_argument) << "already in a scene";
  EXPECT_THROW(scene->AddNode(nullptr), std::invalid_argument);
  EXPECT_EQ(scene->GetNumberOfNodes(), 3u);
}

TEST(vtkMeshSegScene, AddRemoveAndModifiedEventsCarryTheNode)
{
  vtkNew<vtkMeshSegScene> scene;
  SceneEventLog log(scene);
  vtkNew<vtkMRMLMeshNode> mesh;
  scene->AddNode(mesh);
  mesh->SetName("renamed");
  mesh->SetName("renamed"); // no change, no event
  scene->RemoveNode(mesh);
  mesh->SetName("after removal"); // no longer observed
  ASSERT_EQ(log.Events.size(), 3u);
  EXPECT_EQ(log.Events[0], std::make_pair(static_cast<unsigned long>(vtkMeshSegScene::NodeAddedEvent), std::string("Mesh1")));
  EXPECT_EQ(log.Events[1].first, vtkMeshSegScene::NodeModifiedEvent);
  EXPECT_EQ(log.Events[2].first, vtkMeshSegScene::NodeRemovedEvent);
  EXPECT_EQ(mesh->GetScene(), nullptr);
  EXPECT_THROW(scene->RemoveNode(mesh), std::invalid_argument);
}

TEST(vtkMeshSegScene, BatchesNestAndFireOnce)
{
  vtkNew<vtkMeshSegScene> scene;
  SceneEventLog log(scene);
  {
    vtkMeshSegSceneBatch outer(scene);
    vtkMeshSegSceneBatch inner(scene);
    EXPECT_TRUE(scene->IsBatchProcessing());
  }
  EXPECT_FALSE(scene->IsBatchProcessing());
  EXPECT_EQ(log.CountOf(vtkMeshSegScene::StartBatchProcessEvent), 1u);
  EXPECT_EQ(log.CountOf(vtkMeshSegScene::EndBatchProcessEvent), 1u);
  EXPECT_THROW(scene->EndBatch(), std::logic_error);
}

TEST(vtkMeshSegScene, ModifyBlockerGivesOneNodeModifiedEvent)
{
  vtkNew<vtkMeshSegScene> scene;
  auto mesh = MakeMeshWithDisplay(scene, "m", 1.0);
  SceneEventLog log(scene);
  {
    vtkMRMLMeshSegNodeModifyBlocker blocker(mesh);
    for (int i = 0; i < 5; ++i)
      mesh->SetName("n" + std::to_string(i));
  }
  EXPECT_EQ(log.CountOf(vtkMeshSegScene::NodeModifiedEvent), 1u);
}

TEST(vtkMeshSegScene, ReferencedNodesCannotBeRemoved)
{
  vtkNew<vtkMeshSegScene> scene;
  auto mesh = MakeMeshWithDisplay(scene, "m", 1.0);
  vtkMRMLMeshSegNode* display = mesh->GetDisplayNode();
  EXPECT_THROW(scene->RemoveNode(display), std::invalid_argument);
  EXPECT_EQ(scene->GetNumberOfNodes(), 2u);
  EXPECT_EQ(scene->GetReferencingNodeIDs(display->GetID()), std::vector<std::string>{ mesh->GetID() });
  FillScene(scene);
  scene->Clear();
  EXPECT_EQ(scene->GetNumberOfNodes(), 0u);
}

TEST(vtkMeshSegScene, SaveThenLoadGivesTheSameScene)
{
  ScratchFolder folder("SceneRoundTrip");
  vtkNew<vtkMeshSegScene> scene;
  FillScene(scene);
  const std::string file = folder.File("study.mseg");
  scene->Save(file);
  EXPECT_EQ(folder.NumberOfEntries(), 1u + 4u + 4u) << "scene file, 4 volumes, 4 meshes; no temporary files";

  vtkNew<vtkMeshSegScene> loaded;
  SceneEventLog log(loaded);
  loaded->Import(file);
  EXPECT_EQ(log.CountOf(vtkMeshSegScene::StartBatchProcessEvent), 1u);
  ASSERT_EQ(loaded->GetNumberOfNodes(), scene->GetNumberOfNodes());
  for (vtkMRMLMeshSegNode* original : scene->GetNodes())
  {
    vtkMRMLMeshSegNode* copy = loaded->GetNodeByID(original->GetID());
    ASSERT_NE(copy, nullptr) << original->GetID();
    EXPECT_STREQ(copy->GetClassName(), original->GetClassName());
    EXPECT_EQ(copy->GetName(), original->GetName());
    if (auto* mesh = vtkMRMLMeshNode::SafeDownCast(original))
    {
      const SurfaceMesh& a = mesh->GetMesh();
      const SurfaceMesh& b = vtkMRMLMeshNode::SafeDownCast(copy)->GetMesh();
      ASSERT_EQ(a.n_vertices(), b.n_vertices());
      ASSERT_EQ(a.n_faces(), b.n_faces());
      for (const auto vh : a.vertices())
        EXPECT_EQ(a.point(vh), b.point(vh));
      EXPECT_EQ(vtkMRMLMeshNode::SafeDownCast(copy)->GetDisplayNodeID(), mesh->GetDisplayNodeID());
    }
    if (auto* display = vtkMRMLMeshDisplayNode::SafeDownCast(original))
    {
      auto* other = vtkMRMLMeshDisplayNode::SafeDownCast(copy);
      EXPECT_EQ(other->GetColor(), display->GetColor());
      EXPECT_EQ(other->GetOpacity(), display->GetOpacity());
      EXPECT_EQ(other->GetVisibility2D(), display->GetVisibility2D());
      EXPECT_EQ(other->GetVisibility3D(), display->GetVisibility3D());
      EXPECT_EQ(other->GetSliceIntersectionThickness(), display->GetSliceIntersectionThickness());
    }
    if (auto* volume = vtkMRMLMeshSegVolumeNode::SafeDownCast(original))
    {
      auto* other = vtkMRMLMeshSegVolumeNode::SafeDownCast(copy);
      EXPECT_EQ(other->GetOriginalComponentType(), "short");
      EXPECT_TRUE(volume->HasSameGeometry(other));
      const size_t n = volume->GetImage()->GetLargestPossibleRegion().GetNumberOfPixels();
      EXPECT_TRUE(std::equal(volume->GetImage()->GetBufferPointer(), volume->GetImage()->GetBufferPointer() + n,
                             other->GetImage()->GetBufferPointer()));
    }
    if (auto* sequence = vtkMRMLVolumeSequenceNode::SafeDownCast(original))
    {
      auto* other = vtkMRMLVolumeSequenceNode::SafeDownCast(copy);
      EXPECT_EQ(other->GetKind(), sequence->GetKind());
      EXPECT_EQ(other->GetCurrentItem(), 1);
      ASSERT_EQ(other->GetNumberOfItems(), 3);
      for (int i = 0; i < 3; ++i)
      {
        EXPECT_EQ(other->GetIndexValue(i), sequence->GetIndexValue(i));
        EXPECT_EQ(other->GetVolume(i), loaded->GetNodeByID(sequence->GetVolume(i)->GetID()));
        EXPECT_EQ(other->GetMesh(i), loaded->GetNodeByID(sequence->GetMesh(i)->GetID()));
      }
    }
  }
}

TEST(vtkMeshSegScene, ImportIntoANonEmptySceneRenamesCollidingIDs)
{
  ScratchFolder folder("SceneImportTwice");
  vtkNew<vtkMeshSegScene> scene;
  FillScene(scene);
  scene->Save(folder.File("a.mseg"));
  const size_t n = scene->GetNumberOfNodes();
  scene->Import(folder.File("a.mseg"));
  ASSERT_EQ(scene->GetNumberOfNodes(), 2 * n);
  auto sequences = scene->GetNodesByClass("vtkMRMLVolumeSequenceNode");
  ASSERT_EQ(sequences.size(), 2u);
  auto* imported = vtkMRMLVolumeSequenceNode::SafeDownCast(sequences[1]);
  auto* original = vtkMRMLVolumeSequenceNode::SafeDownCast(sequences[0]);
  for (int i = 0; i < 3; ++i)
  {
    EXPECT_NE(imported->GetVolume(i), original->GetVolume(i));
    EXPECT_EQ(imported->GetVolume(i)->GetScene(), scene.GetPointer());
    EXPECT_EQ(imported->GetMesh(i)->GetName(), original->GetMesh(i)->GetName());
    EXPECT_NE(imported->GetMesh(i)->GetDisplayNode(), original->GetMesh(i)->GetDisplayNode());
    EXPECT_NE(imported->GetMesh(i)->GetDisplayNode(), nullptr);
  }
}

TEST(vtkMeshSegScene, BadSceneFilesLeaveTheSceneAsItWas)
{
  ScratchFolder folder("SceneBadFiles");
  vtkNew<vtkMeshSegScene> source;
  FillScene(source);
  const std::string good = folder.File("good.mseg");
  source->Save(good);
  const std::string text = meshseg::testing::ReadBytes(good);

  auto variant = [&](const std::string& name, const std::string& from, const std::string& to) {
    const std::string path = folder.File(name);
    meshseg::testing::WriteText(path, std::regex_replace(text, std::regex(from), to, std::regex_constants::format_first_only));
    return path;
  };
  const std::vector<std::string> bad{
    variant("missing-data.mseg", "good\\.Volume1\\.nrrd", "nowhere.nrrd"),
    variant("dangling.mseg", "displayNodeID=\"MeshDisplay1\"", "displayNodeID=\"MeshDisplay99\""),
    variant("unknown-node.mseg", "<MeshDisplay ", "<Banana "),
  };
  meshseg::testing::WriteText(folder.File("truncated.mseg"), text.substr(0, text.size() / 2));
  meshseg::testing::WriteText(folder.File("not-xml.mseg"), "hello");

  vtkNew<vtkMeshSegScene> scene;
  scene->AddNode(MakeVolume("existing", 0.0f));
  SceneEventLog log(scene);
  for (const std::string& path :
       { bad[0], bad[1], bad[2], folder.File("truncated.mseg"), folder.File("not-xml.mseg") })
  {
    EXPECT_THROW(scene->Import(path), std::runtime_error) << path;
    EXPECT_EQ(scene->GetNumberOfNodes(), 1u) << path;
  }
  EXPECT_THROW(scene->Import(folder.File("absent.mseg")), meshseg::FileError);
  EXPECT_TRUE(log.Events.empty()) << "no node was added or removed";
}

TEST(vtkMeshSegScene, SequenceOfMismatchedGeometryInAFileIsRefused)
{
  ScratchFolder folder("SceneMismatch");
  vtkNew<vtkMeshSegScene> source;
  FillScene(source);
  auto odd = MakeVolume("odd", 1.0f, 7.0);
  source->AddNode(odd);
  source->Save(folder.File("s.mseg"));
  // Point the sequence's second item at the odd volume.
  std::string text = meshseg::testing::ReadBytes(folder.File("s.mseg"));
  const auto item = text.find("volumeID=\"Volume3\"");
  ASSERT_NE(item, std::string::npos);
  text.replace(item, std::string("volumeID=\"Volume3\"").size(), "volumeID=\"" + odd->GetID() + "\"");
  meshseg::testing::WriteText(folder.File("s.mseg"), text);
  vtkNew<vtkMeshSegScene> scene;
  try
  {
    scene->Import(folder.File("s.mseg"));
    FAIL();
  }
  catch (const meshseg::DataError& error)
  {
    EXPECT_NE(std::string(error.what()).find("geometry"), std::string::npos) << error.what();
  }
  EXPECT_EQ(scene->GetNumberOfNodes(), 0u);
}

TEST(vtkMeshSegScene, AFailedWriteKeepsTheLastGoodFile)
{
  ScratchFolder folder("AtomicWrite");
  const std::string target = folder.File("scene.mseg");
  meshseg::testing::WriteText(target, "last good");
  EXPECT_THROW(meshseg::WriteAtomically(target, [](const std::string& temporary) {
                 std::ofstream(temporary) << "half written";
                 throw std::runtime_error("crash while writing");
               }),
               std::runtime_error);
  EXPECT_EQ(meshseg::testing::ReadBytes(target), "last good");
  EXPECT_EQ(folder.NumberOfEntries(), 1u);
}
