// Loading into a scene: volumes, sequences (4D file or a list of files), meshes, the mesh of a
// 4D data set; failures leave the scene as it was.
#include "MeshSegErrors.h"
#include "MeshSegIcosphere.h"
#include "MeshSegMeshIO.h"
#include "MeshSegNodeAdapters.h"
#include "MeshSegPhantoms.h"
#include "MeshSegSceneLoading.h"
#include "MeshSegTestUtilities.h"
#include "MeshSegVolumeIO.h"
#include "vtkMRMLMeshNode.h"
#include "vtkMRMLMeshSegVolumeNode.h"
#include "vtkMRMLVolumeSequenceNode.h"
#include "vtkMeshSegScene.h"

#include <gtest/gtest.h>
#include <itkImage.h>
#include <vtkNew.h>

using namespace meshseg;
using meshseg::testing::ScratchFolder;

namespace {

/// Files of a 3-time-point ventricle and the brain phantom, written once for all tests here.
class SceneLoading : public ::testing::Test
{
protected:
  static void SetUpTestSuite()
  {
    Folder = std::make_unique<ScratchFolder>("SceneLoading");
    const Phantom cine = MakeBeatingVentriclePhantom(3);
    std::vector<const FloatImage3*> images;
    for (size_t t = 0; t < cine.frames.size(); ++t)
    {
      WriteVolume(cine.frames[t].image, "short", Folder->File("t" + std::to_string(t) + ".nrrd"));
      images.push_back(cine.frames[t].image);
    }
    WriteVolumeSeries(images, "short", Folder->File("cine4d.nii.gz"));
    WriteVolume(MakeBrainTumourPhantom().frames[0].image, "short", Folder->File("brain.nrrd"));
    WriteSurfaceMesh(MakeIcosphere({ 0, 0, 0 }, 20.0, 3), Folder->File("sphere.obj"));
  }
  static void TearDownTestSuite() { Folder.reset(); }
  static std::string File(const std::string& name) { return Folder->File(name); }
  static std::unique_ptr<ScratchFolder> Folder;
};
std::unique_ptr<ScratchFolder> SceneLoading::Folder;

} // namespace

TEST_F(SceneLoading, VolumeNodeIsNamedAfterTheFile)
{
  vtkNew<vtkMeshSegScene> scene;
  vtkMRMLMeshSegVolumeNode* volume = AddVolumeFromFile(scene, File("brain.nrrd"));
  EXPECT_EQ(volume->GetName(), "brain");
  EXPECT_EQ(volume->GetOriginalComponentType(), "short");
  EXPECT_EQ(volume->GetScene(), scene.GetPointer());
}

TEST_F(SceneLoading, SequenceFromFilesKeepsTheUsersOrder)
{
  vtkNew<vtkMeshSegScene> scene;
  vtkMRMLVolumeSequenceNode* sequence =
    AddVolumeSequenceFromFiles(scene, { File("t2.nrrd"), File("t0.nrrd"), File("t1.nrrd") }, "time");
  ASSERT_EQ(sequence->GetNumberOfItems(), 3);
  EXPECT_EQ(sequence->GetVolume(0)->GetName(), "t2");
  EXPECT_EQ(sequence->GetVolume(1)->GetName(), "t0");
  EXPECT_EQ(sequence->GetKind(), vtkMRMLVolumeSequenceNode::Kind::Time);
  EXPECT_EQ(scene->GetNumberOfNodes(), 4u);
}

TEST_F(SceneLoading, SequenceFromA4DFileMatchesTheSeparateFiles)
{
  vtkNew<vtkMeshSegScene> scene;
  vtkMRMLVolumeSequenceNode* sequence = AddVolumeSequenceFromFile(scene, File("cine4d.nii.gz"), "time");
  ASSERT_EQ(sequence->GetNumberOfItems(), 3);
  vtkMRMLMeshSegVolumeNode* separate = AddVolumeFromFile(scene, File("t1.nrrd"));
  std::string difference;
  EXPECT_TRUE(sequence->GetVolume(1)->HasSameGeometry(separate, &difference)) << difference;
  const size_t n = separate->GetImage()->GetLargestPossibleRegion().GetNumberOfPixels();
  EXPECT_TRUE(std::equal(separate->GetImage()->GetBufferPointer(), separate->GetImage()->GetBufferPointer() + n,
                         sequence->GetVolume(1)->GetImage()->GetBufferPointer()));
}

TEST_F(SceneLoading, FailuresLeaveTheSceneAsItWas)
{
  vtkNew<vtkMeshSegScene> scene;
  AddVolumeFromFile(scene, File("brain.nrrd"));
  EXPECT_THROW(AddVolumeSequenceFromFiles(scene, { File("t0.nrrd"), File("brain.nrrd") }, "time"), DataError);
  EXPECT_THROW(AddVolumeSequenceFromFiles(scene, { File("t0.nrrd"), File("absent.nrrd") }, "time"), FileError);
  EXPECT_THROW(AddVolumeSequenceFromFiles(scene, { File("t0.nrrd") }, "spatial"), std::invalid_argument);
  EXPECT_THROW(AddVolumeSequenceFromFiles(scene, {}, "time"), std::invalid_argument);
  EXPECT_THROW(AddVolumeFromFile(scene, File("cine4d.nii.gz")), DataError);
  meshseg::testing::WriteText(File("broken.obj"), "v 1 2\nf 1\n");
  EXPECT_THROW(AddMeshFromFile(scene, File("broken.obj")), DataError);
  EXPECT_THROW(AddIcosphere(scene, { 0, 0, 0 }, -1.0, 3), std::invalid_argument);
  EXPECT_EQ(scene->GetNumberOfNodes(), 1u);
}

TEST_F(SceneLoading, AMeshForA4DDataSetGoesIntoEveryVolume)
{
  vtkNew<vtkMeshSegScene> scene;
  vtkMRMLVolumeSequenceNode* sequence = AddVolumeSequenceFromFile(scene, File("cine4d.nii.gz"), "time");
  vtkMRMLMeshNode* mesh = AddMeshFromFile(scene, File("sphere.obj"));
  AssignMeshToSequence(scene, sequence, mesh, 1);
  EXPECT_EQ(sequence->GetMesh(1), mesh);
  for (int i : { 0, 2 })
  {
    vtkMRMLMeshNode* copy = sequence->GetMesh(i);
    ASSERT_NE(copy, nullptr);
    EXPECT_NE(copy, mesh) << "each volume gets its own mesh node";
    EXPECT_EQ(copy->GetMesh().n_vertices(), mesh->GetMesh().n_vertices());
    EXPECT_EQ(copy->GetMesh().point(SurfaceMesh::VertexHandle(5)), mesh->GetMesh().point(SurfaceMesh::VertexHandle(5)));
    EXPECT_NE(copy->GetDisplayNode(), nullptr);
  }
  EXPECT_THROW(AssignMeshToSequence(scene, sequence, mesh, 3), std::out_of_range);
}
