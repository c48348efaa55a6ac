// Meshes to labelmaps (MeshSegLabelmap.h): the scanline rasteriser gives VTK's
// vtkPolyDataToImageStencil's voxels exactly (the even-odd rule it replaced), on an oblique,
// anisotropic grid, for spheres and for voxel surfaces whose vertices lie on the rows (the ties
// the top-left rule decides); several meshes take the last one's value where they overlap, or go
// into separate layers (3D Slicer's segmentation file). And
// the labelmap surface's self-intersection repair (MeshSegLabelmapSurface.h) on a real label.

#include "MeshSegIcosphere.h"
#include "MeshSegLabelmap.h"
#include "MeshSegLabelmapSurface.h"
#include "MeshSegMeshBuilder.h"
#include "MeshSegSelfIntersection.h"
#include "MeshSegVolumeIO.h"

#include <gtest/gtest.h>
#include <itkImage.h>
#include <vtkCellArray.h>
#include <vtkImageStencilData.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataToImageStencil.h>

#include <array>
#include <cmath>

using namespace meshseg;

namespace {

/// 60 x 50 x 24 voxels of 0.5 x 0.5 x 2 mm, turned by 25 degrees about the second axis.
FloatImage3Pointer ObliqueGrid()
{
  auto image = FloatImage3::New();
  FloatImage3::SizeType size = { { 60, 50, 24 } };
  image->SetRegions(size);
  const double spacing[3] = { 0.5, 0.5, 2.0 }, origin[3] = { -12.0, -9.0, -20.0 };
  image->SetSpacing(spacing);
  image->SetOrigin(origin);
  const double a = 25.0 * M_PI / 180.0;
  FloatImage3::DirectionType direction;
  direction.SetIdentity();
  direction[0][0] = std::cos(a);
  direction[0][2] = std::sin(a);
  direction[2][0] = -std::sin(a);
  direction[2][2] = std::cos(a);
  image->SetDirection(direction);
  image->Allocate(true);
  return image;
}

/// The voxels vtkPolyDataToImageStencil puts inside \p mesh on the grid of \p reference.
std::vector<float> StencilVoxels(const SurfaceMesh& mesh, const FloatImage3& reference)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (const auto vh : mesh.vertices())
  {
    itk::Point<double, 3> p;
    for (unsigned d = 0; d < 3; ++d)
      p[d] = mesh.point(vh)[d];
    itk::ContinuousIndex<double, 3> index;
    reference.TransformPhysicalPointToContinuousIndex(p, index);
    points->InsertNextPoint(index[0], index[1], index[2]);
  }
  vtkNew<vtkCellArray> triangles;
  for (const auto fh : mesh.faces())
  {
    vtkIdType ids[3];
    int c = 0;
    for (const auto vh : mesh.fv_range(fh))
      ids[c++] = vh.idx();
    triangles->InsertNextCell(3, ids);
  }
  vtkNew<vtkPolyData> polyData;
  polyData->SetPoints(points);
  polyData->SetPolys(triangles);
  const auto size = reference.GetLargestPossibleRegion().GetSize();
  vtkNew<vtkPolyDataToImageStencil> stencil;
  stencil->SetInputData(polyData);
  stencil->SetOutputOrigin(0.0, 0.0, 0.0);
  stencil->SetOutputSpacing(1.0, 1.0, 1.0);
  stencil->SetOutputWholeExtent(0, int(size[0]) - 1, 0, int(size[1]) - 1, 0, int(size[2]) - 1);
  stencil->SetTolerance(0.0);
  stencil->Update();
  std::vector<float> voxels(size[0] * size[1] * size[2], 0.0f);
  for (int k = 0; k < int(size[2]); ++k)
    for (int j = 0; j < int(size[1]); ++j)
    {
      int iter = 0, r1 = 0, r2 = 0;
      while (stencil->GetOutput()->GetNextExtent(r1, r2, 0, int(size[0]) - 1, j, k, iter))
        for (int i = r1; i <= r2; ++i)
          voxels[(size_t(k) * size[1] + j) * size[0] + i] = 1.0f;
    }
  return voxels;
}

size_t Differing(const FloatImage3& image, const std::vector<float>& voxels, size_t& inside)
{
  size_t differing = 0;
  inside = 0;
  for (size_t i = 0; i < voxels.size(); ++i)
  {
    differing += (image.GetBufferPointer()[i] != 0.0f) != (voxels[i] != 0.0f);
    inside += voxels[i] != 0.0f;
  }
  return differing;
}

} // namespace

TEST(MeshSegLabelmap, SpheresOnAnObliqueGridAreTheStencilsVoxels)
{
  const FloatImage3Pointer grid = ObliqueGrid();
  for (int level : { 2, 4, 5 })
    for (double radius : { 3.0, 7.7 })
    {
      const SurfaceMesh sphere = MakeIcosphere({ 0.3, 1.1, -0.7 }, radius, level);
      size_t inside = 0;
      EXPECT_EQ(Differing(*MeshToLabelmap(sphere, *grid), StencilVoxels(sphere, *grid), inside), 0u)
        << "level " << level << ", radius " << radius;
      EXPECT_GT(inside, 100u);
    }
}

TEST(MeshSegLabelmap, VoxelSurfacesWithVerticesOnTheRowsAreTheStencilsVoxels)
{
  // A voxel surface has its vertices halfway between voxel centres, on the rows of the other two
  // axes: every row through one is a tie between the triangles around it.
  const FloatImage3Pointer grid = ObliqueGrid();
  float* voxels = grid->GetBufferPointer();
  for (int k = 3; k < 20; ++k)
    for (int j = 5; j < 40; ++j)
      for (int i = 4; i < 50; ++i)
        if ((i - 27) * (i - 27) + (j - 22) * (j - 22) < 200 + 30 * (k % 3) && (i + 2 * j + k) % 11 != 0)
          voxels[(size_t(k) * 50 + j) * 60 + i] = 1.0f;
  LabelmapSurfaceSettings voxelSurface;
  voxelSurface.smoothingIterations = 0;
  voxelSurface.targetFaces = 0;
  const SurfaceMesh mesh = LabelmapToMesh(*grid, 1.0, voxelSurface).mesh;
  size_t inside = 0;
  const FloatImage3Pointer back = MeshToLabelmap(mesh, *grid);
  EXPECT_EQ(Differing(*back, StencilVoxels(mesh, *grid), inside), 0u);
  EXPECT_GT(inside, 5000u);
  size_t same = 0; // and the voxel surface gives its own voxels back
  for (size_t v = 0; v < 60 * 50 * 24; ++v)
    same += (voxels[v] != 0.0f) == (back->GetBufferPointer()[v] != 0.0f);
  EXPECT_EQ(same, size_t(60 * 50 * 24));
}

TEST(MeshSegLabelmap, SeveralMeshesTakeTheLastValueWhereTheyOverlap)
{
  const FloatImage3Pointer grid = ObliqueGrid();
  const SurfaceMesh a = MakeIcosphere({ -2.0, 0.0, 0.0 }, 4.0, 4), b = MakeIcosphere({ 2.0, 0.0, 0.0 }, 4.0, 4);
  const FloatImage3Pointer both = MeshesToLabelmap({ &a, &b }, { 3.0, 7.0 }, *grid);
  const FloatImage3Pointer onlyA = MeshToLabelmap(a, *grid), onlyB = MeshToLabelmap(b, *grid);
  size_t overlap = 0;
  for (size_t v = 0; v < 60 * 50 * 24; ++v)
  {
    const bool inA = onlyA->GetBufferPointer()[v] != 0.0f, inB = onlyB->GetBufferPointer()[v] != 0.0f;
    const float expected = inB ? 7.0f : inA ? 3.0f : 0.0f;
    ASSERT_EQ(both->GetBufferPointer()[v], expected) << v;
    overlap += inA && inB;
  }
  EXPECT_GT(overlap, 100u);
  EXPECT_THROW(MeshesToLabelmap({ &a, &b }, { 3.0 }, *grid), std::invalid_argument);
  EXPECT_THROW(MeshesToLabelmap({ &a }, { 0.0 }, *grid), std::invalid_argument);
  EXPECT_THROW(MeshesToLabelmap({ &a }, { std::nan("") }, *grid), std::invalid_argument);
}

TEST(MeshSegLabelmap, LayersKeepOverlappingMeshesAndSharedValuesApart)
{
  const FloatImage3Pointer grid = ObliqueGrid();
  const SurfaceMesh a = MakeIcosphere({ -2.0, 0.0, 0.0 }, 4.0, 4), b = MakeIcosphere({ 2.0, 0.0, 0.0 }, 4.0, 4);
  const SurfaceMesh far = MakeIcosphere({ 0.0, 0.0, 9.0 }, 2.0, 3), farther = MakeIcosphere({ 0.0, 0.0, -9.0 }, 2.0, 3);
  // b overlaps a: a second layer; far goes back into the first; farther shares a's value: not the first.
  const LayeredLabelmap layered = RunsToLayers({ InsideVoxelRuns(a, *grid), InsideVoxelRuns(b, *grid),
                                                 InsideVoxelRuns(far, *grid), InsideVoxelRuns(farther, *grid) },
                                               { 1.0, 2.0, 3.0, 1.0 }, *grid);
  ASSERT_EQ(layered.layers.size(), 2u);
  EXPECT_EQ(layered.layerOfMesh, (std::vector<int>{ 0, 1, 0, 1 }));
  const SurfaceMesh* meshes[] = { &a, &b, &far, &farther };
  const float values[] = { 1.0f, 2.0f, 3.0f, 1.0f };
  for (int m = 0; m < 4; ++m)
  {
    const FloatImage3Pointer alone = MeshToLabelmap(*meshes[m], *grid);
    const float* layer = layered.layers[layered.layerOfMesh[m]]->GetBufferPointer();
    std::array<int, 6> extent{ { 60, -1, 50, -1, 24, -1 } };
    for (int k = 0, v = 0; k < 24; ++k)
      for (int j = 0; j < 50; ++j)
        for (int i = 0; i < 60; ++i, ++v)
          if (alone->GetBufferPointer()[v] != 0.0f)
          {
            ASSERT_EQ(layer[v], values[m]) << m << " " << v; // every voxel of the mesh, with its value
            extent = { std::min(extent[0], i), std::max(extent[1], i), std::min(extent[2], j), std::max(extent[3], j),
                       std::min(extent[4], k), std::max(extent[5], k) };
          }
    ASSERT_GE(extent[1], 0) << m; // the mesh holds voxels of the grid
    EXPECT_EQ(layered.extentOfMesh[m], extent) << m;
  }
  // Runs outside the grid are refused.
  EXPECT_THROW(RunsToLayers({ { { 0, 0, 60 } } }, { 1.0 }, *grid), std::invalid_argument);
  EXPECT_THROW(RunsToLabelmap({ { { 50 * 24, 0, 1 } } }, { 1.0 }, *grid), std::invalid_argument);
}

TEST(MeshSegLabelmapSurface, TheRepairPullsBackWhereALooserSmoothingMakesTheSurfaceCrossItself)
{
  // Label 237 of the NeuroMaps atlas: 9758 voxels in 155 parts, many of them touching along an
  // edge or a corner. Held within 0.45 voxel, the smoothing makes some of their surfaces cross;
  // the repair draws those vertices back until none do (with the default 0.3 none do).
  const LoadedVolume labelmap = ReadVolume(MESHSEG_REAL_DATA_DIR "/inia19_237_parts_label.nrrd");
  LabelmapSurfaceSettings loose;
  loose.constraint = 0.45;
  loose.targetFaces = 0;
  const LabelmapSurface repaired = LabelmapToMesh(*labelmap.image, 1.0, loose);
  EXPECT_GT(repaired.verticesPulledBack, 0u);
  const MeshCheckReport report = CheckSurfaceMesh(repaired.mesh);
  EXPECT_TRUE(report.closed && report.manifold);
  EXPECT_EQ(CountSelfIntersections(repaired.mesh), 0u);
  EXPECT_EQ(repaired.voxels, 9758u);
  EXPECT_EQ(LabelmapToMesh(*labelmap.image, 1.0).verticesPulledBack, 0u);
}
