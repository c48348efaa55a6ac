// Volume sequence node: items of one geometry, kinds, current item, meshes per item.
#include "MeshSegErrors.h"
#include "MeshSegTestUtilities.h"
#include "vtkMRMLMeshNode.h"
#include "vtkMRMLMeshSegVolumeNode.h"
#include "vtkMRMLVolumeSequenceNode.h"
#include "vtkMeshSegScene.h"

#include <gtest/gtest.h>
#include <itkImage.h>
#include <vtkCallbackCommand.h>
#include <vtkNew.h>

using meshseg::FloatImage3;

namespace {

vtkSmartPointer<vtkMRMLMeshSegVolumeNode> MakeVolume(const std::string& name, double spacingZ = 2.0)
{
  auto image = FloatImage3::New();
  FloatImage3::RegionType region;
  region.SetSize({ { 6, 5, 4 } });
  image->SetRegions(region);
  const double spacing[3] = { 1.0, 1.0, spacingZ };
  image->SetSpacing(spacing);
  image->Allocate(true);
  auto volume = vtkSmartPointer<vtkMRMLMeshSegVolumeNode>::New();
  volume->SetName(name);
  volume->SetImage(image);
  return volume;
}

} // namespace

TEST(vtkMRMLVolumeSequenceNode, ItemsMustShareTheFirstItemsGeometry)
{
  vtkNew<vtkMRMLVolumeSequenceNode> sequence;
  sequence->AddItem(MakeVolume("t0"), "0");
  sequence->AddItem(MakeVolume("t1"), "0.4");
  try
  {
    sequence->AddItem(MakeVolume("other", 3.0), "0.8");
    FAIL() << "no exception";
  }
  catch (const meshseg::DataError& error)
  {
    EXPECT_NE(std::string(error.what()).find("other"), std::string::npos);
    EXPECT_NE(std::string(error.what()).find("spacings differ"), std::string::npos);
  }
  EXPECT_EQ(sequence->GetNumberOfItems(), 2);
  EXPECT_EQ(sequence->GetIndexValue(1), "0.4");
  EXPECT_THROW(sequence->AddItem(nullptr, "x"), std::invalid_argument);
}

TEST(vtkMRMLVolumeSequenceNode, KindsCurrentItemAndMeshes)
{
  vtkNew<vtkMRMLVolumeSequenceNode> sequence;
  EXPECT_EQ(sequence->GetKind(), vtkMRMLVolumeSequenceNode::Kind::Time);
  sequence->SetKind(vtkMRMLVolumeSequenceNode::KindFromName("modality"));
  EXPECT_STREQ(vtkMRMLVolumeSequenceNode::KindName(sequence->GetKind()), "modality");
  EXPECT_THROW(vtkMRMLVolumeSequenceNode::KindFromName("space"), std::invalid_argument);
  for (const char* name : { "CT", "MR", "PET" })
    sequence->AddItem(MakeVolume(name), name);
  int changes = 0;
  vtkNew<vtkCallbackCommand> callback;
  callback->SetClientData(&changes);
  callback->SetCallback([](vtkObject*, unsigned long, void* count, void*) { ++*static_cast<int*>(count); });
  sequence->AddObserver(vtkMRMLVolumeSequenceNode::CurrentItemChangedEvent, callback);
  sequence->SetCurrentItem(2);
  EXPECT_EQ(changes, 1);
  EXPECT_THROW(sequence->SetCurrentItem(3), std::out_of_range);
  EXPECT_EQ(sequence->GetCurrentItem(), 2);
  EXPECT_EQ(sequence->GetMesh(0), nullptr);
  vtkNew<vtkMRMLMeshNode> mesh;
  sequence->SetMesh(1, mesh);
  EXPECT_EQ(sequence->GetMesh(1), mesh.GetPointer());
  sequence->RemoveItem(2);
  EXPECT_EQ(sequence->GetNumberOfItems(), 2);
  EXPECT_EQ(sequence->GetCurrentItem(), 1);
}

TEST(vtkMRMLVolumeSequenceNode, SceneRefusesToRemoveAnItemVolume)
{
  vtkNew<vtkMeshSegScene> scene;
  auto volume = MakeVolume("t0");
  scene->AddNode(volume);
  vtkNew<vtkMRMLVolumeSequenceNode> sequence;
  sequence->AddItem(volume, "0");
  scene->AddNode(sequence);
  EXPECT_THROW(scene->RemoveNode(volume), std::invalid_argument);
  EXPECT_EQ(scene->GetNumberOfNodes(), 2u);
  scene->RemoveNode(sequence);
  scene->RemoveNode(volume);
  EXPECT_EQ(scene->GetNumberOfNodes(), 0u);
}
