// meshseg_bench: speed of the interactive core, side by side with VTK's way of doing the same.
//
//   BM_SliceCut/<triangles>            our 2D cut (sec. 4.6) of an icosphere (radius 50 mm) through
//                                      its middle, with the face index built beforehand
//   BM_SliceCutIndexBuild/<triangles>  building that index (once per mesh and axis)
//   BM_SliceCut_vtkCutter/<triangles>  vtkCutter + vtkStripper on the same mesh as vtkPolyData
//   BM_SliceCut_vtkPlaneCutter/<triangles>
//                                      VTK's indexed cutter (its sphere tree built once, as our
//                                      index): the cut segments alone, unmerged, per thread piece
//   BM_SliceCut_vtkPlaneCutterStripped/<triangles>
//                                      the same joined into polylines as ours (merged points,
//                                      vtkCleanPolyData + vtkStripper)
//   BM_SliceCutFirst/<triangles>, BM_SliceCutFirst_vtkPlaneCutter/<triangles>
//                                      the first cut of a mesh: ours with its index build, VTK's
//                                      with its tree build
//   BM_DragUpdate/<triangles>          one mouse move of a drag, k = 20 mm: the deformation, the
//                                      normals and index around it, and the three cuts the slice
//                                      view shows (the slice and two slices above and below)
//   BM_DragPressAndMove/<triangles>    the same plus the press: the cut that finds the centre and
//                                      the deformation area (Dijkstra), then undoing the move
//   BM_EdgesLoG/eighth|whole, BM_EdgesCanny/eighth|whole
//                                      edge detection plus classification on a 512 x 512 x 414
//                                      volume (the size of the thesis' data set 2): the box of a mesh
//                                      covering an eighth of it, and the whole volume; counter
//                                      peak_rss_mb is the process's peak resident memory during it
//                                      (the 434 MB float volume included)
//   BM_StickyEdges/20480               the Sticky Edges step after one drag (k = 10 mm) of a 20480-
//                                      triangle sphere onto a ball's boundary
//   BM_PostDrop/20480                  the logic's EndDrag of that drag: Sticky Edges, the automatic
//                                      smoothing (sec. 4.15.1), the guard's check, the commit; counter passes
//   BM_Sqrt3Uniform/<triangles>        one uniform sqrt(3) step (sec. 4.10.1) of an icosphere
//   BM_Sqrt3Uniform_OpenMesh/<t>       OpenMesh's Sqrt3T, one step, on the same mesh
//   BM_Decimate/10242                  our decimation (sec. 4.11) of the 10242-vertex sphere
//   BM_Decimate_OpenMesh/10242         OpenMesh's DecimaterT with ModQuadricT to the same face count
//   BM_Decimate_vtkQuadric/10242       vtkQuadricDecimation to the same face count; all three report
//                                      faces and hausdorff_mm (to the input, vertex-to-surface both ways)
//   BM_SmoothRecursiveUmbrella/<t>     10 iterations of the recursive umbrella (eq. 4.27) on the
//                                      whole sphere
//   BM_Smooth_OpenMeshJacobiLaplace/<t> 10 iterations of OpenMesh's JacobiLaplaceSmootherT, C1 (the
//                                      bi-Laplacian, like the recursive umbrella), tangential and normal
//   BM_Smooth_vtkWindowedSinc/<t>      vtkWindowedSincPolyDataFilter, 10 iterations
//
// Compare ratios of medians: run with --benchmark_repetitions=9 --benchmark_report_aggregates_only.
// The rows run with glibc's default allocator settings, as the library and the module do; some
// rows depend on the rows before them through them (docs/performance.md).

#include "MeshSegAutoSmoothing.h"
#include "MeshSegDecimation.h"
#include "MeshSegEdgeClassification.h"
#include "MeshSegEdgeDetection.h"
#include "MeshSegEdgesTestUtilities.h"
#include "MeshSegIcosphere.h"
#include "MeshSegMeshTransaction.h"
#include "MeshSegNodeAdapters.h"
#include "MeshSegSelfIntersection.h"
#include "MeshSegStickyEdges.h"
#include "vtkMRMLEdgeMapNode.h"
#include "MeshSegPolyDataConversion.h"
#include "MeshSegPhantoms.h"
#include "MeshSegSceneLoading.h"
#include "MeshSegTransforms.h"
#include "vtkMRMLVolumeSequenceNode.h"
#include "MeshSegSliceCut.h"
#include "MeshSegSmoothing.h"
#include "MeshSegSqrt3Subdivision.h"
#include "MeshSegSurfaceDistance.h"
#include "vtkMRMLMeshNode.h"
#include "vtkMRMLMeshSegVolumeNode.h"
#include "vtkMeshSegScene.h"
#include "vtkSlicerMeshSegmentationLogic.h"

#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>
#include <OpenMesh/Tools/Smoother/JacobiLaplaceSmootherT.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/Sqrt3T.hh>
#include <benchmark/benchmark.h>
#include <itkImage.h>
#include <vtkAppendPolyData.h>
#include <vtkCleanPolyData.h>
#include <vtkCompositeDataIterator.h>
#include <vtkCutter.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkPlaneCutter.h>
#include <vtkNew.h>
#include <vtkPlane.h>
#include <vtkPolyData.h>
#include <vtkQuadricDecimation.h>
#include <vtkStripper.h>
#include <vtkWindowedSincPolyDataFilter.h>

#include <cmath>
#include <fstream>
#include <malloc.h>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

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

/// The cut plane of the benchmarks, for VTK's filters.
vtkSmartPointer<vtkPlane> CutPlane()
{
  auto plane = vtkSmartPointer<vtkPlane>::New();
  plane->SetOrigin(0.0, 0.0, CutHeight);
  plane->SetNormal(0.0, 0.0, 1.0);
  return plane;
}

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
  const auto plane = CutPlane();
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

/// vtkPlaneCutter on the mesh, building its sphere tree at the first Update.
vtkSmartPointer<vtkPlaneCutter> NewPlaneCutter(vtkPolyData* polyData, vtkPlane* plane)
{
  auto cutter = vtkSmartPointer<vtkPlaneCutter>::New();
  cutter->SetInputData(polyData);
  cutter->SetPlane(plane);
  cutter->BuildTreeOn();
  cutter->InterpolateAttributesOff();
  return cutter;
}

/// The pieces of vtkPlaneCutter's output (one per thread).
std::vector<vtkPolyData*> PlaneCutterPieces(vtkPlaneCutter* cutter)
{
  std::vector<vtkPolyData*> pieces;
  auto* output = vtkCompositeDataSet::SafeDownCast(cutter->GetOutputDataObject(0));
  vtkSmartPointer<vtkCompositeDataIterator> it;
  it.TakeReference(output->NewIterator());
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    if (auto* piece = vtkPolyData::SafeDownCast(it->GetCurrentDataObject()))
      pieces.push_back(piece);
  return pieces;
}

vtkIdType PlaneCutterPoints(vtkPlaneCutter* cutter)
{
  vtkIdType points = 0;
  for (vtkPolyData* piece : PlaneCutterPieces(cutter))
    points += piece->GetNumberOfPoints();
  return points;
}

void BM_SliceCut_vtkPlaneCutter(benchmark::State& state)
{
  vtkSmartPointer<vtkPolyData> polyData = SurfaceMeshToPolyData(Sphere(state.range(0)));
  const auto plane = CutPlane();
  const auto cutter = NewPlaneCutter(polyData, plane);
  cutter->Update(); // builds the sphere tree, as our index is built before BM_SliceCut
  vtkIdType points = 0;
  for (auto _ : state)
  {
    plane->Modified();
    cutter->Update();
    points = PlaneCutterPoints(cutter);
  }
  state.counters["cut_points"] = static_cast<double>(points);
}

void BM_SliceCut_vtkPlaneCutterStripped(benchmark::State& state)
{
  vtkSmartPointer<vtkPolyData> polyData = SurfaceMeshToPolyData(Sphere(state.range(0)));
  const auto plane = CutPlane();
  const auto cutter = NewPlaneCutter(polyData, plane);
  cutter->Update();
  vtkIdType points = 0;
  for (auto _ : state)
  {
    plane->Modified();
    cutter->Update();
    vtkNew<vtkAppendPolyData> append;
    for (vtkPolyData* piece : PlaneCutterPieces(cutter))
      append->AddInputData(piece);
    vtkNew<vtkCleanPolyData> clean;
    clean->SetInputConnection(append->GetOutputPort());
    vtkNew<vtkStripper> stripper;
    stripper->SetInputConnection(clean->GetOutputPort());
    stripper->JoinContiguousSegmentsOn();
    stripper->Update();
    points = stripper->GetOutput()->GetNumberOfPoints();
  }
  state.counters["cut_points"] = static_cast<double>(points);
}

void BM_SliceCutFirst(benchmark::State& state)
{
  const SurfaceMesh& mesh = Sphere(state.range(0));
  size_t points = 0;
  for (auto _ : state)
  {
    const SliceCutter cutter(mesh, Vec3(0, 0, 1), 1.0);
    SliceCut cut = cutter.Cut(CutHeight);
    points = cut.points.size();
    benchmark::DoNotOptimize(cut);
  }
  state.counters["cut_points"] = static_cast<double>(points);
}

void BM_SliceCutFirst_vtkPlaneCutter(benchmark::State& state)
{
  vtkSmartPointer<vtkPolyData> polyData = SurfaceMeshToPolyData(Sphere(state.range(0)));
  const auto plane = CutPlane();
  vtkIdType points = 0;
  for (auto _ : state)
  {
    const auto cutter = NewPlaneCutter(polyData, plane);
    cutter->Update();
    points = PlaneCutterPoints(cutter);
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
    auto volume = vtkSmartPointer<vtkMRMLMeshSegVolumeNode>::New();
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

void BM_DragUpdate(benchmark::State& state, DeformationMethod method)
{
  DragScene drag(state.range(0));
  DeformationSettings settings;
  DragSettings(settings);
  settings.method = method;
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

/// Peak resident memory (VmHWM), MB; ResetPeakMemory starts a new peak (Linux clear_refs 5).
double PeakMemoryMB()
{
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmHWM:", 0) == 0)
      return std::stod(line.substr(6)) / 1024.0;
  return 0.0;
}

void ResetPeakMemory() { std::ofstream("/proc/self/clear_refs") << "5"; }

/// 512 x 512 x 414 voxels (0.7 x 0.7 x 1 mm) with bright ellipsoids of different brightness on a
/// dark background and Gaussian noise: something like a CT of the thorax, with many edges.
const FloatImage3* LargeVolume()
{
  static FloatImage3Pointer image;
  if (image)
    return image;
  image = FloatImage3::New();
  FloatImage3::RegionType region;
  region.SetSize({ { 512, 512, 414 } });
  image->SetRegions(region);
  const double spacing[3] = { 0.7, 0.7, 1.0 };
  image->SetSpacing(spacing);
  image->Allocate();
  std::mt19937 random(11);
  std::normal_distribution<float> noise(0.0f, 20.0f);
  struct Blob
  {
    double c[3], r[3];
    float value;
  };
  const Blob blobs[] = { { { 180, 180, 200 }, { 90, 70, 120 }, 400 }, { { 180, 180, 200 }, { 30, 30, 40 }, 900 },
                         { { 0, 0, 0 }, { 40, 40, 60 }, 700 } };
  float* v = image->GetBufferPointer();
  for (int k = 0; k < 414; ++k)
    for (int j = 0; j < 512; ++j)
      for (int i = 0; i < 512; ++i)
      {
        const double p[3] = { 0.7 * i, 0.7 * j, 1.0 * k };
        float value = 100.0f;
        for (const Blob& b : blobs)
        {
          double s = 0.0;
          for (int d = 0; d < 3; ++d)
          {
            const double centre = b.c[d] ? b.c[d] : (d == 2 ? 300.0 : 260.0);
            s += (p[d] - centre) * (p[d] - centre) / (b.r[d] * b.r[d]);
          }
          if (s < 1.0)
            value = b.value;
        }
        *v++ = value + noise(random);
      }
  return image;
}

void Edges(benchmark::State& state, const std::string& method, bool whole)
{
  const FloatImage3* image = LargeVolume();
  const std::array<int64_t, 6> box = whole ? std::array<int64_t, 6>{ 0, 511, 0, 511, 0, 413 }
                                           : std::array<int64_t, 6>{ 128, 383, 128, 383, 103, 309 };
  EdgeDetectionSettings settings;
  settings.method = method;
  malloc_trim(0); // give back what earlier rows freed, so the peak is this row's
  ResetPeakMemory();
  size_t edges = 0, classes = 0;
  for (auto _ : state)
  {
    const DetectedEdges detected = DetectEdges(image, box, settings);
    const std::vector<uint32_t> labels = ClassifyEdges(detected, { 512, 512, 414 });
    edges = detected.voxels.size();
    classes = labels.empty() ? 0 : *std::max_element(labels.begin(), labels.end()) + 1;
  }
  state.counters["peak_rss_mb"] = PeakMemoryMB();
  state.counters["edge_voxels"] = static_cast<double>(edges);
  state.counters["classes"] = static_cast<double>(classes);
}

void BM_EdgesLoG(benchmark::State& state, bool whole) { Edges(state, "log", whole); }
void BM_EdgesCanny(benchmark::State& state, bool whole) { Edges(state, "canny", whole); }

/// The 64^3 ball phantom of the Sticky Edges tests (a 15 mm ball) and a 12 mm sphere dragged
/// onto its boundary (k = 10 mm): the mesh as pressed, the drag's frame and where it is dropped.
struct DropScene
{
  explicit DropScene(int64_t triangles)
  {
    const FloatImage3Pointer image = meshseg::testing::MakeBallsVolume({ { { 0.0, 0.0, 0.0 }, 15.0 } }, 5.0);
    volume = vtkSmartPointer<vtkMRMLMeshSegVolumeNode>::New();
    volume->SetImage(image);
    scene->AddNode(volume);
    vtkMRMLMeshNode* mesh = AddIcosphere(scene, { 0.0, 0.0, 0.0 }, 12.0, LevelFor(triangles));
    logic->SetScene(scene);
    logic->SetActive(mesh, volume);
    logic->DetectEdges(EdgeDetectionSettings());
    const SliceCut cut = logic->CutSlice(2, 32);
    DeformationSettings settings;
    settings.kernelSize = 10.0;
    frame = PrepareDeformation(mesh->GetMesh(), cut.points[cut.FindNearest(Vec3(12.0, 0.0, 0.5))], Vec3(0, 0, 1),
                               settings, finder);
    pressed = mesh->GetMesh();
  }
  /// The mesh as dropped, normals up to date.
  SurfaceMesh Dropped() const
  {
    SurfaceMesh dragged = pressed;
    ApplyDeformation(frame, drop - frame.centre, dragged);
    dragged.update_normals();
    return dragged;
  }
  vtkNew<vtkMeshSegScene> scene;
  vtkSmartPointer<vtkMRMLMeshSegVolumeNode> volume;
  vtkNew<vtkSlicerMeshSegmentationLogic> logic;
  DeformationAreaFinder finder;
  DeformationFrame frame;
  SurfaceMesh pressed;
  const Vec3 drop{ std::sqrt(224.75), 0.0, 0.5 };
};

void BM_StickyEdges(benchmark::State& state)
{
  DropScene drop(state.range(0));
  size_t snapped = 0;
  // One mesh whose positions are reset between iterations (untimed): a mesh copied per iteration
  // would time the allocator's page faults too.
  SurfaceMesh dragged = drop.Dropped();
  const std::vector<Vec3> dropped(dragged.points(), dragged.points() + dragged.n_vertices());
  for (auto _ : state)
  {
    state.PauseTiming();
    for (const auto vh : dragged.vertices())
      dragged.set_point(vh, dropped[static_cast<size_t>(vh.idx())]);
    state.ResumeTiming();
    snapped = ApplyStickyEdges(dragged, drop.frame, drop.drop, *drop.logic->GetEdgeMap(), *drop.volume)
                .snapped.size();
  }
  state.counters["snapped"] = static_cast<double>(snapped);
}

/// What the logic runs at the release of that drag (EndDrag: Sticky Edges, the smoothing, the
/// self-intersection check and the commit with its undo step); the press and the live drag are
/// untimed, and the drop is undone after each iteration (untimed).
void BM_PostDrop(benchmark::State& state)
{
  DropScene drop(state.range(0));
  DeformationSettings settings; // Sticky Edges and the smoothing on, as the defaults are
  settings.kernelSize = 10.0;
  int passes = 0;
  for (auto _ : state)
  {
    state.PauseTiming();
    drop.logic->BeginDrag(2, 32, drop.frame.centre, settings);
    drop.logic->UpdateDrag(drop.drop);
    state.ResumeTiming();
    passes = drop.logic->EndDrag().smoothingPasses;
    state.PauseTiming();
    drop.logic->Undo();
    state.ResumeTiming();
  }
  state.counters["passes"] = passes;
}

/// The guard's check after a typical (clean) drop: the area's faces against the rest.
void BM_SelfIntersectionGuard(benchmark::State& state)
{
  DropScene drop(state.range(0));
  SurfaceMesh dragged = drop.Dropped();
  SelfIntersectionFinder finder;
  const Vec3 vector = drop.drop - drop.frame.centre;
  IntersectionGuardResult result;
  for (auto _ : state)
    result = GuardSelfIntersections(
      dragged, drop.frame.vertices, [&](double s) { ApplyDeformation(drop.frame, vector * s, dragged); }, finder);
  state.counters["scaled_to"] = result.scaledTo;
  state.counters["area_vertices"] = static_cast<double>(drop.frame.vertices.size());
}

/// The whole mesh's count, for comparison (metrics.self_intersections).
void BM_CountSelfIntersections(benchmark::State& state)
{
  DropScene drop(state.range(0));
  const SurfaceMesh dragged = drop.Dropped();
  SelfIntersectionFinder finder;
  size_t count = 0;
  for (auto _ : state)
    count = finder.CountAll(dragged);
  state.counters["pairs"] = static_cast<double>(count);
}

void BM_Sqrt3Uniform(benchmark::State& state)
{
  for (auto _ : state)
  {
    state.PauseTiming();
    SurfaceMesh mesh = Sphere(state.range(0));
    state.ResumeTiming();
    SubdivideSqrt3Uniform(mesh);
    benchmark::DoNotOptimize(mesh.n_faces());
  }
}

void BM_Sqrt3Uniform_OpenMesh(benchmark::State& state)
{
  for (auto _ : state)
  {
    state.PauseTiming();
    SurfaceMesh mesh = Sphere(state.range(0));
    state.ResumeTiming();
    OpenMesh::Subdivider::Uniform::Sqrt3T<SurfaceMesh> sqrt3;
    sqrt3.attach(mesh);
    sqrt3(1);
    sqrt3.detach();
    benchmark::DoNotOptimize(mesh.n_faces());
  }
}

/// The face count our decimation reaches on the sphere: the target of the baselines.
size_t DecimatedFaceCount(int64_t triangles)
{
  SurfaceMesh mesh = Sphere(triangles);
  DecimateMesh(mesh);
  return mesh.n_faces();
}

void ReportDecimation(benchmark::State& state, const SurfaceMesh& result)
{
  state.counters["faces"] = static_cast<double>(result.n_faces());
  state.counters["hausdorff_mm"] = MeasureSurfaceDistance(result, Sphere(20480)).hausdorff;
}

void BM_Decimate(benchmark::State& state)
{
  SurfaceMesh mesh;
  for (auto _ : state)
  {
    state.PauseTiming();
    mesh = Sphere(20480);
    state.ResumeTiming();
    DecimateMesh(mesh);
  }
  ReportDecimation(state, mesh);
}

void BM_Decimate_OpenMesh(benchmark::State& state)
{
  const size_t target = DecimatedFaceCount(20480);
  SurfaceMesh mesh;
  for (auto _ : state)
  {
    state.PauseTiming();
    mesh = Sphere(20480);
    state.ResumeTiming();
    OpenMesh::Decimater::DecimaterT<SurfaceMesh> decimater(mesh);
    OpenMesh::Decimater::ModQuadricT<SurfaceMesh>::Handle quadric;
    decimater.add(quadric);
    decimater.initialize();
    decimater.decimate_to_faces(0, target);
    mesh.garbage_collection();
  }
  ReportDecimation(state, mesh);
}

void BM_Decimate_vtkQuadric(benchmark::State& state)
{
  const size_t target = DecimatedFaceCount(20480);
  const vtkSmartPointer<vtkPolyData> input = SurfaceMeshToPolyData(Sphere(20480));
  vtkSmartPointer<vtkPolyData> output;
  for (auto _ : state)
  {
    vtkNew<vtkQuadricDecimation> decimation;
    decimation->SetInputData(input);
    decimation->SetTargetReduction(1.0 - double(target) / input->GetNumberOfPolys());
    decimation->Update();
    output = decimation->GetOutput();
  }
  ReportDecimation(state, PolyDataToSurfaceMesh(output, "vtkQuadricDecimation"));
}

constexpr int SmoothingIterations = 10;

void BM_SmoothRecursiveUmbrella(benchmark::State& state)
{
  MeshSmoother smoother;
  for (auto _ : state)
  {
    state.PauseTiming();
    SurfaceMesh mesh = Sphere(state.range(0));
    state.ResumeTiming();
    smoother.Smooth(mesh, SmoothingMethod::RecursiveUmbrella, SmoothingIterations);
  }
}

void BM_Smooth_OpenMeshJacobiLaplace(benchmark::State& state)
{
  for (auto _ : state)
  {
    state.PauseTiming();
    SurfaceMesh mesh = Sphere(state.range(0));
    state.ResumeTiming();
    OpenMesh::Smoother::JacobiLaplaceSmootherT<SurfaceMesh> smoother(mesh);
    smoother.initialize(OpenMesh::Smoother::SmootherT<SurfaceMesh>::Tangential_and_Normal,
                        OpenMesh::Smoother::SmootherT<SurfaceMesh>::C1);
    smoother.smooth(SmoothingIterations);
  }
}

void BM_Smooth_vtkWindowedSinc(benchmark::State& state)
{
  const vtkSmartPointer<vtkPolyData> input = SurfaceMeshToPolyData(Sphere(state.range(0)));
  for (auto _ : state)
  {
    vtkNew<vtkWindowedSincPolyDataFilter> smoother;
    smoother->SetInputData(input);
    smoother->SetNumberOfIterations(SmoothingIterations);
    smoother->Update();
    benchmark::DoNotOptimize(smoother->GetOutput()->GetNumberOfPoints());
  }
}

/// Issue 11: 50 drags recorded on item 0 of a 25-item beating-ventricle phantom, Sticky Edges on,
/// every item's edges computed beforehand; the timed step is their propagation to the 24 other
/// items (unweighted, so that every drag runs on every item) on range(0) threads. Each iteration
/// is undone, untimed.
struct PropagationScene
{
  Phantom phantom = MakeBeatingVentriclePhantom(25);
  vtkNew<vtkMeshSegScene> scene;
  vtkMRMLVolumeSequenceNode* sequence = nullptr;
  vtkNew<vtkSlicerMeshSegmentationLogic> logic;
  std::vector<OperationRecord> operations;

  PropagationScene()
  {
    sequence = AddPhantomSequence(scene, phantom);
    const SurfaceMesh& cavity = phantom.frames[0].structures[0].surface;
    const Vec3 centre = MeshCentre(cavity), extent = MeshExtent(cavity);
    vtkMRMLMeshNode* start = AddIcosphere(scene, { centre[0], centre[1], centre[2] },
                                          0.35 * std::min(extent[0], extent[1]), 5, "start");
    logic->SetScene(scene);
    logic->SetActive(start, sequence, 0);
    for (int item = sequence->GetNumberOfItems() - 1; item >= 0; --item)
    {
      logic->SetActive(sequence->GetMesh(item), sequence, item);
      logic->DetectEdges(EdgeDetectionSettings());
    }
    const auto index = sequence->GetVolume(0)->PhysicalToIndex({ centre[0], centre[1], centre[2] });
    DeformationSettings settings;
    settings.kernelSize = 10.0;
    logic->StartRecording();
    for (int d = 0; d < 50; ++d)
    {
      // Axial drags on the middle slice, sagittal and coronal ones on slices near the middle.
      const int axis = (d % 3 == 0) ? 2 : (d % 3 == 1 ? 0 : 1);
      const int slice = static_cast<int>(std::lround(index[axis])) + (axis == 2 ? 0 : (d / 3) % 3 - 1);
      const SliceCut cut = logic->CutSlice(axis, slice);
      if (cut.points.empty())
        throw std::runtime_error("BM_Propagate: a recorded slice misses the mesh");
      const auto dir = sequence->GetVolume(0)->GetDirection();
      const Vec3 normal(dir[0][axis], dir[1][axis], dir[2][axis]);
      // A direction in the slice plane, turning from drag to drag.
      const Vec3 a = (std::abs(normal[0]) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0)) % normal, b = normal % a;
      const double angle = d * 2.0 * M_PI * 7.0 / 50.0;
      const Vec3 direction = (a.normalized() * std::cos(angle) + b.normalized() * std::sin(angle)).normalized();
      const Vec3 c = MeshCentre(start->GetMesh());
      size_t best = 0;
      for (size_t p = 0; p < cut.points.size(); ++p)
        if (((cut.points[p].position - c) | direction) > ((cut.points[best].position - c) | direction))
          best = p;
      const Vec3 press = cut.points[best].position;
      logic->Deform(axis, slice, press, press + direction * 1.5, settings);
    }
    operations = logic->StopRecording();
  }
};

void BM_Propagate(benchmark::State& state)
{
  static PropagationScene propagation;
  for (auto _ : state)
  {
    const auto result = propagation.logic->Propagate(propagation.operations, {}, false, std::nullopt,
                                                     static_cast<int>(state.range(0)));
    state.PauseTiming();
    benchmark::DoNotOptimize(result.applied.data());
    propagation.logic->Undo();
    state.ResumeTiming();
  }
  state.counters["drags"] = static_cast<double>(propagation.operations.size());
  state.counters["items"] = 24;
}

/// Track Mesh: item 0's 20480-triangle start mesh of the same phantom carried to the 24 other
/// time points along the image motion, on N threads; undone between iterations (untimed).
void BM_TrackMesh(benchmark::State& state)
{
  static PropagationScene tracking;
  tracking.logic->SetActive(tracking.sequence->GetMesh(0), tracking.sequence, 0);
  for (auto _ : state)
  {
    const auto result = tracking.logic->TrackMesh({}, {}, static_cast<int>(state.range(0)));
    state.PauseTiming();
    benchmark::DoNotOptimize(result.largestMove.data());
    tracking.logic->Undo();
    state.ResumeTiming();
  }
  state.counters["items"] = 24;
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
BENCHMARK(BM_SliceCut_vtkPlaneCutter)->Apply(Sizes);
BENCHMARK(BM_SliceCut_vtkPlaneCutterStripped)->Apply(Sizes);
BENCHMARK(BM_SliceCutIndexBuild)->Apply(Sizes);
BENCHMARK(BM_SliceCutFirst)->Apply(Sizes);
BENCHMARK(BM_SliceCutFirst_vtkPlaneCutter)->Apply(Sizes);
BENCHMARK_CAPTURE(BM_DragUpdate, simple, DeformationMethod::Simple)->Apply(Sizes);
BENCHMARK_CAPTURE(BM_DragUpdate, normals, DeformationMethod::Normals)->Apply(Sizes);
BENCHMARK(BM_DragPressAndMove)->Apply(Sizes);

BENCHMARK_CAPTURE(BM_EdgesLoG, eighth, false)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3);
BENCHMARK_CAPTURE(BM_EdgesLoG, whole, true)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3);
BENCHMARK_CAPTURE(BM_EdgesCanny, eighth, false)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3);
BENCHMARK_CAPTURE(BM_EdgesCanny, whole, true)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3);
BENCHMARK(BM_StickyEdges)->Arg(20480)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PostDrop)->Arg(20480)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SelfIntersectionGuard)->Arg(20480)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CountSelfIntersections)->Arg(20480)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Propagate)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_TrackMesh)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();

void OptimisationSizes(benchmark::internal::Benchmark* b)
{
  for (int64_t triangles : { 20480, 81920, 327680 })
    b->Arg(triangles);
  b->Unit(benchmark::kMillisecond);
}
BENCHMARK(BM_Sqrt3Uniform)->Apply(OptimisationSizes);
BENCHMARK(BM_Sqrt3Uniform_OpenMesh)->Apply(OptimisationSizes);
BENCHMARK(BM_Decimate)->Arg(10242)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Decimate_OpenMesh)->Arg(10242)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Decimate_vtkQuadric)->Arg(10242)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SmoothRecursiveUmbrella)->Apply(OptimisationSizes);
BENCHMARK(BM_Smooth_OpenMeshJacobiLaplace)->Apply(OptimisationSizes);
BENCHMARK(BM_Smooth_vtkWindowedSinc)->Apply(OptimisationSizes);

int main(int argc, char** argv)
{
  // glibc's default allocator settings, as the library and the module run with: a setting only
  // the benchmark had would not be a speed-up users get (docs/performance.md).
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv))
    return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
