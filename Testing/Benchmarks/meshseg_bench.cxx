// meshseg_bench: speed of the interactive core, side by side with VTK's way of doing the same.
//
//   BM_SliceCut/<triangles>            our 2D cut (sec. 4.6) of an icosphere (radius 50 mm) through
//                                      its middle, with the face index built beforehand
//   BM_SliceCutIndexBuild/<triangles>  building that index (once per mesh and axis)
//   BM_SliceCut_vtkCutter/<triangles>  vtkCutter + vtkStripper on the same mesh as vtkPolyData
//   BM_DragUpdate/<triangles>          one mouse move of a drag, k = 20 mm: the deformation, the
//                                      normals and index around it, and the three cuts the slice
//                                      view shows (the slice and two slices above and below)
//   BM_DragPressAndMove/<triangles>    the same plus the press: the cut that finds the centre and
//                                      the deformation area (Dijkstra), then undoing the move
//
// Compare ratios of medians: run with --benchmark_repetitions=9 --benchmark_report_aggregates_only.

#include "MeshSegIcosphere.h"
#include "MeshSegPolyDataConversion.h"
#include "MeshSegSceneLoading.h"
#include "MeshSegSliceCut.h"
#include "vtkMRMLMeshNode.h"
#include "vtkMRMLVolumeNode.h"
#include "vtkMeshSegScene.h"
#include "vtkSlicerMeshSegmentationLogic.h"

#include <benchmark/benchmark.h>
#include <itkImage.h>
#include <vtkCutter.h>
#include <vtkNew.h>
#include <vtkPlane.h>
#include <vtkPolyData.h>
#include <vtkStripper.h>

#include <cmath>
#include <map>
#include <memory>

using namespace meshseg;

namespace {

int LevelFor(int64_t triangles) { return static_cast<int>(std::lround(std::log(triangles / 20.0) / std::log(4.0))); }

const SurfaceMesh& Sphere(int64_t triangles)
{
  static std::map<int64_t, std::unique_ptr<SurfaceMesh>> cache;
  auto& mesh = cache[triangles];
  if (!mesh)
    mesh = std::make_unique<SurfaceMesh>(MakeIcosphere({ 0.0, 0.0, 0.0 }, 50.0, LevelFor(triangles)));
  return *mesh;
}

constexpr double CutHeight = 0.5; // mm: the plane through the middle (a voxel centre of 1 mm voxels)

void BM_SliceCut(benchmark::State& state)
{
  const SurfaceMesh& mesh = Sphere(state.range(0));
  const SliceCutter cutter(mesh, Vec3(0, 0, 1), 1.0);
  size_t points = 0;
  for (auto _ : state)
  {
    SliceCut cut = cutter.Cut(CutHeight);
    points = cut.points.size();
    benchmark::DoNotOptimize(cut);
  }
  state.counters["cut_points"] = static_cast<double>(points);
}

void BM_SliceCutIndexBuild(benchmark::State& state)
{
  const SurfaceMesh& mesh = Sphere(state.range(0));
  for (auto _ : state)
  {
    SliceCutter cutter(mesh, Vec3(0, 0, 1), 1.0);
    benchmark::DoNotOptimize(cutter);
  }
}

void BM_SliceCut_vtkCutter(benchmark::State& state)
{
  vtkSmartPointer<vtkPolyData> polyData = SurfaceMeshToPolyData(Sphere(state.range(0)));
  vtkNew<vtkPlane> plane;
  plane->SetOrigin(0.0, 0.0, CutHeight);
  plane->SetNormal(0.0, 0.0, 1.0);
  vtkNew<vtkCutter> cutter;
  cutter->SetInputData(polyData);
  cutter->SetCutFunction(plane);
  vtkNew<vtkStripper> stripper;
  stripper->SetInputConnection(cutter->GetOutputPort());
  stripper->JoinContiguousSegmentsOn();
  vtkIdType points = 0;
  for (auto _ : state)
  {
    cutter->Modified();
    stripper->Update();
    points = stripper->GetOutput()->GetNumberOfPoints();
  }
  state.counters["cut_points"] = static_cast<double>(points);
}

/// A scene with a 128^3 volume of 1 mm voxels (centred) and the sphere, active in a logic.
struct DragScene
{
  explicit DragScene(int64_t triangles)
  {
    auto image = FloatImage3::New();
    FloatImage3::RegionType region;
    region.SetSize({ { 128, 128, 128 } });
    image->SetRegions(region);
    const double origin[3] = { -63.5, -63.5, -63.5 };
    image->SetOrigin(origin);
    image->Allocate(true);
    auto volume = vtkSmartPointer<vtkMRMLVolumeNode>::New();
    volume->SetImage(image);
    scene->AddNode(volume);
    mesh = AddMesh(scene, Sphere(triangles), "sphere");
    logic->SetScene(scene);
    logic->SetActive(mesh, volume);
  }
  vtkNew<vtkMeshSegScene> scene;
  vtkMRMLMeshNode* mesh = nullptr;
  vtkNew<vtkSlicerMeshSegmentationLogic> logic;
  const int slice = 64; // z = 0.5 mm
  const Vec3 press{ 50.0, 0.0, 0.5 };
  const Vec3 releases[2] = { Vec3(56.0, 2.0, 0.5), Vec3(55.0, -1.0, 0.5) };
};

void DragSettings(DeformationSettings& settings) { settings.kernelSize = 20.0; }

void BM_DragUpdate(benchmark::State& state)
{
  DragScene drag(state.range(0));
  DeformationSettings settings;
  DragSettings(settings);
  drag.logic->BeginDrag(2, drag.slice, drag.press, settings);
  int move = 0;
  for (auto _ : state)
  {
    benchmark::DoNotOptimize(drag.logic->UpdateDrag(drag.releases[move++ % 2]));
    for (int offset : { -2, 0, 2 })
      benchmark::DoNotOptimize(drag.logic->CutSlice(2, drag.slice + offset));
  }
  state.counters["area_vertices"] = static_cast<double>(drag.logic->GetDragArea().size());
  drag.logic->CancelDrag();
}

void BM_DragPressAndMove(benchmark::State& state)
{
  DragScene drag(state.range(0));
  DeformationSettings settings;
  DragSettings(settings);
  int move = 0;
  for (auto _ : state)
  {
    drag.logic->BeginDrag(2, drag.slice, drag.press, settings);
    benchmark::DoNotOptimize(drag.logic->UpdateDrag(drag.releases[move++ % 2]));
    for (int offset : { -2, 0, 2 })
      benchmark::DoNotOptimize(drag.logic->CutSlice(2, drag.slice + offset));
    drag.logic->CancelDrag();
  }
}

void Sizes(benchmark::internal::Benchmark* b)
{
  for (int64_t triangles : { 20480, 81920, 327680, 1310720 })
    b->Arg(triangles);
  b->Unit(benchmark::kMicrosecond);
}

} // namespace

BENCHMARK(BM_SliceCut)->Apply(Sizes);
BENCHMARK(BM_SliceCut_vtkCutter)->Apply(Sizes);
BENCHMARK(BM_SliceCutIndexBuild)->Apply(Sizes);
BENCHMARK(BM_DragUpdate)->Apply(Sizes);
BENCHMARK(BM_DragPressAndMove)->Apply(Sizes);

BENCHMARK_MAIN();
