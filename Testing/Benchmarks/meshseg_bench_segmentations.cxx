// meshseg_bench's segmentation rows: labelmaps to meshes and back, side by side with the plain VTK
// pipelines they replace.
//
//   BM_LabelmapToMesh/structure        LabelmapToMesh (MeshSegLabelmapSurface.h, defaults) of one
//                                      ellipsoid of 9.8 cm^3 at 1 mm in a 64^3 grid; counters faces
//                                      and self_intersections (0: valid), not_manifold (VTK's)
//   BM_LabelmapToMesh_vtkPipeline/structure
//                                      vtkDiscreteFlyingEdges3D + vtkWindowedSincPolyDataFilter (20
//                                      iterations, pass band 0.01, as 3D Slicer's closed surfaces) +
//                                      vtkQuadricDecimation to the same face count; the same counters
//   BM_LabelmapToMesh/labels20, BM_LabelmapToMesh_vtkPipeline/labels20
//                                      the same (LabelmapToMeshes, the labelmap read once) for each of 20 labels (balls of 6 to 25 mm) of a
//                                      256^3 labelmap; the VTK pipeline contours each label on the
//                                      whole grid (vtkDiscreteFlyingEdges3D's input)
//   BM_MeshToLabelmap/20480            MeshToLabelmap of a 20480-triangle sphere (radius 50 mm) on a
//                                      256^3 grid of 0.5 mm: the stencil on the mesh's slab
//   BM_MeshToLabelmap_vtkWholeGrid/20480
//                                      vtkPolyDataToImageStencil over the whole grid, written into
//                                      the labelmap
//   BM_MeshesToLabelmap/20             20 spheres (20480 triangles each) into one labelmap
//   BM_LabelmapAllocation/256          the floor of the two: a zeroed 256^3 float image alone

#include "MeshSegIcosphere.h"
#include "MeshSegLabelmap.h"
#include "MeshSegLabelmapSurface.h"
#include "MeshSegPolyDataConversion.h"
#include "MeshSegSelfIntersection.h"

#include <benchmark/benchmark.h>
#include <itkImage.h>
#include <vtkDiscreteFlyingEdges3D.h>
#include <vtkImageData.h>
#include <vtkImageStencilData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkPolyDataToImageStencil.h>
#include <vtkQuadricDecimation.h>
#include <vtkWindowedSincPolyDataFilter.h>

#include <cmath>
#include <cstring>
#include <vector>

using namespace meshseg;

namespace {

struct Labelmaps
{
  FloatImage3Pointer image;
  std::vector<double> labels;
};

FloatImage3Pointer Grid(size_t n, double spacing)
{
  auto image = FloatImage3::New();
  FloatImage3::SizeType size;
  size.Fill(n);
  image->SetRegions(size);
  image->SetSpacing(spacing);
  image->Allocate(true);
  return image;
}

/// One ellipsoid of radii 15, 13 and 12 mm (9.8 cm^3) at 1 mm, or 20 balls in a 256^3 grid.
const Labelmaps& LabelmapCase(bool twenty)
{
  static Labelmaps cases[2];
  Labelmaps& c = cases[twenty];
  if (c.image)
    return c;
  const size_t n = twenty ? 256 : 64;
  c.image = Grid(n, 1.0);
  float* voxels = c.image->GetBufferPointer();
  const auto paint = [&](double cx, double cy, double cz, double rx, double ry, double rz, float value) {
    for (size_t k = 0; k < n; ++k)
      for (size_t j = 0; j < n; ++j)
        for (size_t i = 0; i < n; ++i)
        {
          const double x = (i - cx) / rx, y = (j - cy) / ry, z = (k - cz) / rz;
          if (x * x + y * y + z * z <= 1.0)
            voxels[(k * n + j) * n + i] = value;
        }
  };
  if (!twenty)
  {
    paint(32, 32, 32, 15, 13, 12, 1.0f);
    c.labels = { 1.0 };
    return c;
  }
  for (int l = 0; l < 20; ++l)
  {
    const double radius = 6.0 + l; // 6 to 25 mm
    paint(40 + 60 * (l % 4), 40 + 60 * ((l / 4) % 4), l < 16 ? 64 : 192, radius, radius, radius, float(l + 1));
    c.labels.push_back(l + 1.0);
  }
  return c;
}

void BM_LabelmapToMesh(benchmark::State& state, bool twenty)
{
  const Labelmaps& c = LabelmapCase(twenty);
  std::vector<std::pair<double, LabelmapSurface>> surfaces;
  for (auto _ : state)
    surfaces = LabelmapToMeshes(*c.image); // what labelmap.to_meshes runs
  size_t faces = 0, intersections = 0;
  for (const auto& [label, s] : surfaces)
  {
    faces += s.mesh.n_faces();
    intersections += CountSelfIntersections(s.mesh);
  }
  state.counters["faces"] = static_cast<double>(faces);
  state.counters["self_intersections"] = static_cast<double>(intersections);
}

/// vtkImageData of the labelmap (the same voxels; index space = physical, spacing 1, origin 0).
vtkSmartPointer<vtkImageData> ImageData(const FloatImage3& image)
{
  const auto size = image.GetLargestPossibleRegion().GetSize();
  auto data = vtkSmartPointer<vtkImageData>::New();
  data->SetDimensions(static_cast<int>(size[0]), static_cast<int>(size[1]), static_cast<int>(size[2]));
  data->AllocateScalars(VTK_FLOAT, 1);
  std::memcpy(data->GetScalarPointer(), image.GetBufferPointer(), sizeof(float) * image.GetLargestPossibleRegion().GetNumberOfPixels());
  return data;
}

void BM_LabelmapToMesh_vtkPipeline(benchmark::State& state, bool twenty)
{
  const Labelmaps& c = LabelmapCase(twenty);
  const vtkSmartPointer<vtkImageData> data = ImageData(*c.image); // given: the same voxels as ours
  std::vector<size_t> targets; // our face counts
  for (double label : c.labels)
    targets.push_back(LabelmapToMesh(*c.image, label).mesh.n_faces());
  std::vector<vtkSmartPointer<vtkPolyData>> outputs;
  for (auto _ : state)
  {
    outputs.clear();
    for (size_t l = 0; l < c.labels.size(); ++l)
    {
      vtkNew<vtkDiscreteFlyingEdges3D> contour;
      contour->SetInputData(data);
      contour->SetValue(0, c.labels[l]);
      contour->ComputeNormalsOff();
      contour->ComputeGradientsOff();
      contour->ComputeScalarsOff();
      vtkNew<vtkWindowedSincPolyDataFilter> smoother;
      smoother->SetInputConnection(contour->GetOutputPort());
      smoother->SetNumberOfIterations(20);
      smoother->SetPassBand(0.01);
      smoother->BoundarySmoothingOff();
      smoother->FeatureEdgeSmoothingOff();
      smoother->NonManifoldSmoothingOn();
      smoother->NormalizeCoordinatesOn();
      smoother->Update();
      vtkNew<vtkQuadricDecimation> decimation;
      decimation->SetInputConnection(smoother->GetOutputPort());
      decimation->SetTargetReduction(std::max(0.0, 1.0 - double(targets[l]) / smoother->GetOutput()->GetNumberOfPolys()));
      decimation->Update();
      outputs.push_back(decimation->GetOutput());
    }
  }
  size_t faces = 0, intersections = 0, notManifold = 0;
  for (const auto& output : outputs)
  {
    faces += static_cast<size_t>(output->GetNumberOfPolys());
    try
    {
      intersections += CountSelfIntersections(PolyDataToSurfaceMesh(output, "vtk pipeline"));
    }
    catch (const std::exception&) // not even a manifold surface
    {
      ++notManifold;
    }
  }
  state.counters["faces"] = static_cast<double>(faces);
  state.counters["self_intersections"] = static_cast<double>(intersections);
  state.counters["not_manifold"] = static_cast<double>(notManifold);
}

/// A 256^3 grid of 0.5 mm centred on the origin, and the spheres of the mesh rows.
const FloatImage3& Grid256()
{
  static FloatImage3Pointer grid;
  if (!grid)
  {
    grid = Grid(256, 0.5);
    FloatImage3::PointType origin;
    origin.Fill(-64.0);
    grid->SetOrigin(origin);
  }
  return *grid;
}

const std::vector<SurfaceMesh>& Spheres(size_t count)
{
  static std::vector<SurfaceMesh> spheres;
  while (spheres.size() < count)
  {
    const double s = static_cast<double>(spheres.size());
    const double radius = spheres.empty() ? 50.0 : 5.0 + s;
    spheres.push_back(MakeIcosphere({ std::fmod(s * 23.0, 80.0) - 40.0, std::fmod(s * 37.0, 80.0) - 40.0, 0.0 }, radius, 5));
  }
  return spheres;
}

void BM_MeshToLabelmap(benchmark::State& state)
{
  const SurfaceMesh& sphere = Spheres(1)[0];
  for (auto _ : state)
    benchmark::DoNotOptimize(MeshToLabelmap(sphere, Grid256()));
}

void BM_MeshToLabelmap_vtkWholeGrid(benchmark::State& state)
{
  const FloatImage3& grid = Grid256();
  vtkSmartPointer<vtkPolyData> polyData = SurfaceMeshToPolyData(Spheres(1)[0]);
  for (vtkIdType p = 0; p < polyData->GetNumberOfPoints(); ++p) // into the grid's index space, given
  {
    double x[3];
    polyData->GetPoint(p, x);
    polyData->GetPoints()->SetPoint(p, (x[0] + 64.0) / 0.5, (x[1] + 64.0) / 0.5, (x[2] + 64.0) / 0.5);
  }
  for (auto _ : state)
  {
    vtkNew<vtkPolyDataToImageStencil> stencil;
    stencil->SetInputData(polyData);
    stencil->SetOutputOrigin(0.0, 0.0, 0.0);
    stencil->SetOutputSpacing(1.0, 1.0, 1.0);
    stencil->SetOutputWholeExtent(0, 255, 0, 255, 0, 255);
    stencil->Update();
    auto image = FloatImage3::New();
    image->CopyInformation(&grid);
    image->SetRegions(grid.GetLargestPossibleRegion());
    image->Allocate(true);
    float* voxels = image->GetBufferPointer();
    for (int k = 0; k < 256; ++k)
      for (int j = 0; j < 256; ++j)
      {
        int iter = 0, r1 = 0, r2 = 0;
        while (stencil->GetOutput()->GetNextExtent(r1, r2, 0, 255, j, k, iter))
          std::fill(voxels + (size_t(k) * 256 + j) * 256 + r1, voxels + (size_t(k) * 256 + j) * 256 + r2 + 1, 1.0f);
      }
    benchmark::DoNotOptimize(image);
  }
}

void BM_MeshesToLabelmap(benchmark::State& state)
{
  const std::vector<SurfaceMesh>& spheres = Spheres(static_cast<size_t>(state.range(0)));
  std::vector<const SurfaceMesh*> meshes;
  std::vector<double> values;
  for (size_t i = 0; i < static_cast<size_t>(state.range(0)); ++i)
  {
    meshes.push_back(&spheres[i]);
    values.push_back(double(i + 1));
  }
  for (auto _ : state)
    benchmark::DoNotOptimize(MeshesToLabelmap(meshes, values, Grid256()));
}

void BM_LabelmapAllocation(benchmark::State& state)
{
  for (auto _ : state)
  {
    auto image = FloatImage3::New();
    image->CopyInformation(&Grid256());
    image->SetRegions(Grid256().GetLargestPossibleRegion());
    image->Allocate(true);
    benchmark::DoNotOptimize(image->GetBufferPointer());
  }
}

} // namespace

BENCHMARK_CAPTURE(BM_LabelmapToMesh, structure, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LabelmapToMesh_vtkPipeline, structure, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LabelmapToMesh, labels20, true)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_LabelmapToMesh_vtkPipeline, labels20, true)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_MeshToLabelmap)->Arg(20480)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MeshToLabelmap_vtkWholeGrid)->Arg(20480)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MeshesToLabelmap)->Arg(20)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LabelmapAllocation)->Arg(256)->Unit(benchmark::kMillisecond);
