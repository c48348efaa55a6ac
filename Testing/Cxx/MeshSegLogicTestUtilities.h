#pragma once
// A scene with a volume and an icosphere made active in a logic, for the tests of the logic.

#include "MeshSegIcosphere.h"
#include "MeshSegNodeAdapters.h"
#include "MeshSegSceneLoading.h"
#include "vtkMRMLMeshNode.h"
#include "vtkMRMLMeshSegVolumeNode.h"
#include "vtkMeshSegScene.h"
#include "vtkSlicerMeshSegmentationLogic.h"

#include <itkImage.h>
#include <vtkNew.h>

namespace meshseg::testing {

struct LogicFixture
{
  /// A 64^3 volume centred on the origin (voxel i along an axis is at (i - 31.5) * spacing) and an
  /// icosphere of the given level and radius at the origin, active in the logic.
  explicit LogicFixture(int level = 4, double radius = 20.0, std::array<double, 3> spacing = { 1.0, 1.0, 1.0 })
  {
    auto image = FloatImage3::New();
    FloatImage3::RegionType region;
    region.SetSize({ { 64, 64, 64 } });
    image->SetRegions(region);
    image->SetSpacing(spacing.data());
    const double origin[3] = { -31.5 * spacing[0], -31.5 * spacing[1], -31.5 * spacing[2] };
    image->SetOrigin(origin);
    image->Allocate(true);
    volume = vtkSmartPointer<vtkMRMLMeshSegVolumeNode>::New();
    volume->SetName("volume");
    volume->SetImage(image);
    scene->AddNode(volume);
    mesh = AddIcosphere(scene, { 0.0, 0.0, 0.0 }, radius, level);
    logic->SetScene(scene);
    logic->SetActive(mesh, volume);
  }
  std::vector<OpenMesh::Vec3d> Positions() const
  {
    std::vector<OpenMesh::Vec3d> positions;
    for (const auto vh : mesh->GetMesh().vertices())
      positions.push_back(mesh->GetMesh().point(vh));
    return positions;
  }
  vtkNew<vtkMeshSegScene> scene;
  vtkSmartPointer<vtkMRMLMeshSegVolumeNode> volume;
  vtkMRMLMeshNode* mesh = nullptr;
  vtkNew<vtkSlicerMeshSegmentationLogic> logic;
};

} // namespace meshseg::testing
