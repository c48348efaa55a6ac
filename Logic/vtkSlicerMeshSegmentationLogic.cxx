#include "vtkSlicerMeshSegmentationLogic.h"

#include "MeshSegEdgeBox.h"
#include "MeshSegEdgeClassification.h"
#include "MeshSegInterpolation.h"
#include "MeshSegMeshInvariants.h"
#include "MeshSegSceneLoading.h"
#include "MeshSegStickyEdges.h"
#include "MeshSegTransforms.h"
#include "vtkMRMLEdgeMapNode.h"
#include "vtkMRMLMeshNode.h"
#include "vtkMRMLVolumeNode.h"
#include "vtkMRMLVolumeSequenceNode.h"
#include "vtkMeshSegScene.h"

#include <vtkObjectFactory.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <stdexcept>

vtkStandardNewMacro(vtkSlicerMeshSegmentationLogic);

using meshseg::OperationRecord;
using meshseg::SurfaceMesh;

struct vtkSlicerMeshSegmentationLogic::CutterCache
{
  std::string meshID;
  Vec3 normal;
  double binWidth = 0.0;
  unsigned long topologyVersion = 0, pointsVersion = 0;
  std::unique_ptr<meshseg::SliceCutter> cutter;
};

struct vtkSlicerMeshSegmentationLogic::DragState
{
  std::string meshID;
  int axis = 0, index = 0;
  SlicePlane plane;
  Vec3 press;
  Vec3 release;
  meshseg::DeformationFrame frame;
};

namespace {

OperationRecord::Point ToPoint(const meshseg::Vec3& v) { return { v[0], v[1], v[2] }; }

std::string Format(const char* format, double a, double b = 0.0, double c = 0.0)
{
  char text[160];
  std::snprintf(text, sizeof(text), format, a, b, c);
  return text;
}

bool Finite(const meshseg::Vec3& v) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }

} // namespace

vtkSlicerMeshSegmentationLogic::vtkSlicerMeshSegmentationLogic()
{
  this->Cutters.resize(3);
}

vtkSlicerMeshSegmentationLogic::~vtkSlicerMeshSegmentationLogic() = default;

void vtkSlicerMeshSegmentationLogic::SetScene(vtkMeshSegScene* scene)
{
  this->Scene = scene;
  this->ActiveMeshID.clear();
  this->ActiveVolumeID.clear();
  this->Drag.reset();
  this->History.Clear();
  for (auto& cache : this->Cutters)
    cache.reset();
}

void vtkSlicerMeshSegmentationLogic::SetActive(vtkMRMLMeshNode* mesh, vtkMRMLVolumeNode* volume)
{
  if (!this->Scene)
    throw std::logic_error("The logic has no scene");
  if (!mesh || mesh->GetScene() != this->Scene || !volume || volume->GetScene() != this->Scene)
    throw std::invalid_argument("SetActive: the mesh and the volume must be nodes of the logic's scene");
  if (this->Drag)
    throw std::logic_error("SetActive: a drag is in progress");
  this->ActiveMeshID = mesh->GetID();
  this->ActiveVolumeID = volume->GetID();
}

void vtkSlicerMeshSegmentationLogic::SetActive(vtkMRMLMeshNode* mesh, vtkMRMLVolumeSequenceNode* sequence, int item)
{
  if (!sequence || sequence->GetScene() != this->Scene)
    throw std::invalid_argument("SetActive: the sequence must be a node of the logic's scene");
  if (item < 0 || item >= sequence->GetNumberOfItems())
    throw std::out_of_range("SetActive: item " + std::to_string(item) + " is out of range (" +
                            std::to_string(sequence->GetNumberOfItems()) + " items)");
  vtkMRMLVolumeNode* volume = sequence->GetVolume(item);
  this->SetActive(mesh, volume); // checks everything else before the sequence changes
  meshseg::AssignMeshToSequence(this->Scene, sequence, mesh, item);
}

vtkMRMLMeshNode* vtkSlicerMeshSegmentationLogic::GetActiveMesh() const
{
  return this->Scene ? vtkMRMLMeshNode::SafeDownCast(this->Scene->GetNodeByID(this->ActiveMeshID)) : nullptr;
}

vtkMRMLVolumeNode* vtkSlicerMeshSegmentationLogic::GetActiveVolume() const
{
  return this->Scene ? vtkMRMLVolumeNode::SafeDownCast(this->Scene->GetNodeByID(this->ActiveVolumeID)) : nullptr;
}

vtkMRMLMeshNode* vtkSlicerMeshSegmentationLogic::RequireActiveMesh() const
{
  vtkMRMLMeshNode* mesh = this->GetActiveMesh();
  if (!mesh || !this->GetActiveVolume())
    throw std::logic_error("No active mesh: call SetActive(mesh, volume) first");
  return mesh;
}

vtkSlicerMeshSegmentationLogic::SlicePlane vtkSlicerMeshSegmentationLogic::PlaneOf(int axis, int index) const
{
  this->RequireActiveMesh();
  const vtkMRMLVolumeNode* volume = this->GetActiveVolume();
  if (axis < 0 || axis > 2)
    throw std::out_of_range("The slice axis must be 0, 1 or 2, got " + std::to_string(axis));
  const auto dimensions = volume->GetDimensions();
  if (index < 0 || index >= static_cast<int>(dimensions[axis]))
    throw std::out_of_range("Slice index " + std::to_string(index) + " is out of range [0, " +
                            std::to_string(dimensions[axis] - 1) + "] along axis " + std::to_string(axis));
  const auto direction = volume->GetDirection();
  const auto spacing = volume->GetSpacing();
  SlicePlane plane;
  plane.normal = Vec3(direction[0][axis], direction[1][axis], direction[2][axis]).normalized();
  std::array<double, 3> ijk{ 0.0, 0.0, 0.0 };
  ijk[axis] = index;
  const auto point = volume->IndexToPhysical(ijk);
  plane.offset = plane.normal | Vec3(point[0], point[1], point[2]);
  plane.binWidth = spacing[axis];
  plane.pickSpacing = std::min(spacing[(axis + 1) % 3], spacing[(axis + 2) % 3]);
  return plane;
}

meshseg::SliceCutter& vtkSlicerMeshSegmentationLogic::CutterFor(int axis, const SlicePlane& plane)
{
  vtkMRMLMeshNode* mesh = this->RequireActiveMesh();
  std::unique_ptr<CutterCache>& cache = this->Cutters[axis];
  if (!cache || cache->meshID != mesh->GetID() || cache->topologyVersion != mesh->GetTopologyVersion() ||
      cache->normal != plane.normal || cache->binWidth != plane.binWidth)
  {
    cache = std::make_unique<CutterCache>();
    cache->meshID = mesh->GetID();
    cache->normal = plane.normal;
    cache->binWidth = plane.binWidth;
    cache->cutter = std::make_unique<meshseg::SliceCutter>(mesh->GetMesh(), plane.normal, plane.binWidth);
  }
  else if (cache->pointsVersion != mesh->GetPointsVersion())
    cache->cutter->Rebuild(); // moved by someone else than this logic
  cache->topologyVersion = mesh->GetTopologyVersion();
  cache->pointsVersion = mesh->GetPointsVersion();
  return *cache->cutter;
}

void vtkSlicerMeshSegmentationLogic::VerticesMoved(vtkMRMLMeshNode* mesh, const std::vector<int>& vertices)
{
  const unsigned long before = mesh->GetPointsVersion();
  mesh->PointsModified(vertices);
  for (auto& cache : this->Cutters)
    if (cache && cache->meshID == mesh->GetID() && cache->pointsVersion == before &&
        cache->topologyVersion == mesh->GetTopologyVersion())
    {
      cache->cutter->VerticesMoved(vertices);
      cache->pointsVersion = mesh->GetPointsVersion();
    }
}

meshseg::SliceCut vtkSlicerMeshSegmentationLogic::CutSlice(int axis, int index)
{
  const SlicePlane plane = this->PlaneOf(axis, index);
  return this->CutterFor(axis, plane).Cut(plane.offset);
}

void vtkSlicerMeshSegmentationLogic::BeginDrag(int axis, int index, const Vec3& press,
                                               const meshseg::DeformationSettings& settings)
{
  if (this->Drag)
    throw std::logic_error("BeginDrag: a drag is already in progress");
  if (!(settings.kernelSize > 0.0) || !std::isfinite(settings.kernelSize))
    throw std::invalid_argument("The kernel size must be positive, got " + std::to_string(settings.kernelSize));
  if (settings.autoSmooth &&
      (!(settings.smoothing.curvatureThreshold > 0.0) || !std::isfinite(settings.smoothing.curvatureThreshold) ||
       settings.smoothing.maxPasses < 1))
    throw std::invalid_argument("Automatic smoothing needs a positive curvature threshold and at least one pass");
  if (!Finite(press))
    throw std::invalid_argument("The press position must be finite");
  vtkMRMLMeshNode* mesh = this->RequireActiveMesh();
  const SlicePlane plane = this->PlaneOf(axis, index);
  const Vec3 onPlane = press - plane.normal * ((plane.normal | press) - plane.offset);
  const meshseg::SliceCut cut = this->CutterFor(axis, plane).Cut(plane.offset);
  double distance = 0.0;
  const int nearest = cut.FindNearest(onPlane, &distance);
  const double tolerance = std::max(settings.kernelSize, 2.0 * plane.pickSpacing);
  if (nearest < 0)
    throw std::invalid_argument("The mesh does not cross slice " + std::to_string(index) + " of axis " +
                                std::to_string(axis));
  if (distance > tolerance)
    throw std::invalid_argument(Format("The press is %.3g mm from the mesh outline; it must be within %.3g mm", distance,
                                       tolerance));
  auto drag = std::make_unique<DragState>();
  drag->meshID = mesh->GetID();
  drag->axis = axis;
  drag->index = index;
  drag->plane = plane;
  drag->press = onPlane;
  drag->release = cut.points[nearest].position;
  drag->frame = meshseg::PrepareDeformation(mesh->GetMesh(), cut.points[nearest], plane.normal, settings, this->AreaFinder);
  this->Drag = std::move(drag);
}

int vtkSlicerMeshSegmentationLogic::UpdateDrag(const Vec3& release)
{
  if (!this->Drag)
    throw std::logic_error("UpdateDrag: no drag in progress");
  if (!Finite(release))
    throw std::invalid_argument("The release position must be finite");
  vtkMRMLMeshNode* mesh = vtkMRMLMeshNode::SafeDownCast(this->Scene->GetNodeByID(this->Drag->meshID));
  if (!mesh)
    throw std::logic_error("UpdateDrag: the mesh was removed during the drag");
  const SlicePlane& plane = this->Drag->plane;
  this->Drag->release = release - plane.normal * ((plane.normal | release) - plane.offset);
  // The deformation vector points from the centre to where it is dropped (sec. 5.4.3).
  const Vec3 vector = this->Drag->release - this->Drag->frame.centre;
  const int moved = meshseg::ApplyDeformation(this->Drag->frame, vector, mesh->GetMutableMesh());
  this->VerticesMoved(mesh, this->Drag->frame.vertices);
  return moved;
}

const std::vector<int>& vtkSlicerMeshSegmentationLogic::GetDragArea() const
{
  if (!this->Drag)
    throw std::logic_error("GetDragArea: no drag in progress");
  return this->Drag->frame.vertices;
}

vtkSlicerMeshSegmentationLogic::DeformResult vtkSlicerMeshSegmentationLogic::EndDrag()
{
  if (!this->Drag)
    throw std::logic_error("EndDrag: no drag in progress");
  std::unique_ptr<DragState> drag = std::move(this->Drag);
  vtkMRMLMeshNode* mesh = vtkMRMLMeshNode::SafeDownCast(this->Scene->GetNodeByID(drag->meshID));
  if (!mesh)
    throw std::logic_error("EndDrag: the mesh was removed during the drag");
  DeformResult result;
  result.centre = drag->frame.centre;
  meshseg::UndoStep step;
  step.meshID = drag->meshID;
  step.vertices = drag->frame.vertices;
  step.before = drag->frame.positions;
  for (size_t i = 0; i < step.vertices.size(); ++i)
    result.moved += mesh->GetMesh().point(SurfaceMesh::VertexHandle(step.vertices[i])) != step.before[i];
  if (result.moved == 0)
    return result; // nothing moved: not an operation

  const meshseg::DeformationSettings& settings = drag->frame.settings;
  OperationRecord& record = step.record;
  bool releaseMoved = false;
  if (settings.stickyEdges)
  {
    if (!this->GetEdgeMap())
      this->DetectEdges(this->EdgeSettings);
    meshseg::StickyEdgesResult sticky = meshseg::ApplyStickyEdges(
      mesh->GetMutableMesh(), drag->frame, drag->release, *this->GetEdgeMap(), *this->GetActiveVolume(), this->AreaFinder);
    releaseMoved = releaseMoved || !sticky.moved.empty();
    // Vertices outside the area that the snaps moved join the step with their press positions.
    std::vector<char> inStep(mesh->GetMesh().n_vertices(), 0);
    for (int v : step.vertices)
      inStep[v] = 1;
    for (size_t i = 0; i < sticky.moved.size(); ++i)
      if (!inStep[sticky.moved[i]])
      {
        step.vertices.push_back(sticky.moved[i]);
        step.before.push_back(sticky.before[i]);
      }
    result.snapped = static_cast<int>(sticky.snapped.size());
    if (sticky.gradientDirection)
      record.gradientDirection = ToPoint(*sticky.gradientDirection);
  }
  if (settings.autoSmooth) // sec. 4.15.1, alg. 4.18: only the area's vertices, all in the step already
  {
    const meshseg::AutoSmoothingResult smoothing =
      meshseg::SmoothSharpVertices(mesh->GetMutableMesh(), drag->frame.vertices, settings.smoothing, this->Smoother);
    releaseMoved = releaseMoved || !smoothing.moved.empty();
    result.smoothingPasses = smoothing.passes;
  }
  if (releaseMoved) // one update of normals and cut indices for both: the smoothing needs neither
    this->VerticesMoved(mesh, step.vertices);
  step.after.reserve(step.vertices.size());
  for (int v : step.vertices)
    step.after.push_back(mesh->GetMesh().point(SurfaceMesh::VertexHandle(v)));

  const vtkMRMLVolumeNode* volume = this->GetActiveVolume();
  const auto direction = volume->GetDirection();
  const std::array<double, 3> normal{ direction[0][drag->axis], direction[1][drag->axis], direction[2][drag->axis] };
  record.type = "deform";
  record.meshID = drag->meshID;
  record.sliceAxis = drag->axis;
  record.sliceIndex = drag->index;
  record.press = ToPoint(drag->press);
  record.release = ToPoint(drag->release);
  record.method = meshseg::DeformationMethodName(settings.method);
  record.attenuation = meshseg::AttenuationName(settings.attenuation);
  record.kernelSize = settings.kernelSize;
  record.stickyEdges = settings.stickyEdges;
  record.autoSmooth = settings.autoSmooth;
  record.label = "Deform (" + record.method + ", k=" + Format("%g", settings.kernelSize) + " mm) at " +
    meshseg::SliceOrientationName(normal) + " slice " + std::to_string(drag->index);
  if (this->Recording)
    this->Recorded.push_back(record);
  result.label = record.label;
  this->History.Push(std::move(step));
  result.edgesRecomputed = this->RecomputeEdgesIfNeeded();
  return result;
}

void vtkSlicerMeshSegmentationLogic::CancelDrag()
{
  if (!this->Drag)
    return;
  std::unique_ptr<DragState> drag = std::move(this->Drag);
  vtkMRMLMeshNode* mesh = vtkMRMLMeshNode::SafeDownCast(this->Scene->GetNodeByID(drag->meshID));
  if (!mesh)
    return;
  for (size_t i = 0; i < drag->frame.vertices.size(); ++i)
    mesh->GetMutableMesh().set_point(SurfaceMesh::VertexHandle(drag->frame.vertices[i]), drag->frame.positions[i]);
  this->VerticesMoved(mesh, drag->frame.vertices);
}

vtkSlicerMeshSegmentationLogic::DeformResult vtkSlicerMeshSegmentationLogic::Deform(
  int axis, int index, const Vec3& press, const Vec3& release, const meshseg::DeformationSettings& settings)
{
  if (!Finite(release))
    throw std::invalid_argument("The release position must be finite");
  this->BeginDrag(axis, index, press, settings);
  this->UpdateDrag(release);
  return this->EndDrag();
}

namespace {
std::vector<meshseg::Vec3> Positions(const SurfaceMesh& mesh)
{
  std::vector<meshseg::Vec3> positions;
  positions.reserve(mesh.n_vertices());
  for (const auto vh : mesh.vertices())
    positions.push_back(mesh.point(vh));
  return positions;
}
} // namespace

std::string vtkSlicerMeshSegmentationLogic::TransformMesh(OperationRecord record,
                                                          const std::function<void(SurfaceMesh&)>& apply)
{
  vtkMRMLMeshNode* mesh = this->RequireActiveMesh();
  if (this->Drag)
    throw std::logic_error("A transformation cannot start during a drag");
  meshseg::UndoStep step;
  step.before = Positions(mesh->GetMesh());
  apply(mesh->GetMutableMesh()); // validates its numbers before it moves anything
  mesh->PointsModified();
  step.meshID = mesh->GetID();
  step.vertices.resize(step.before.size());
  for (size_t v = 0; v < step.before.size(); ++v)
    step.vertices[v] = static_cast<int>(v);
  step.after = Positions(mesh->GetMesh());
  record.meshID = mesh->GetID();
  step.record = record;
  if (this->Recording)
    this->Recorded.push_back(record);
  this->History.Push(std::move(step));
  this->RecomputeEdgesIfNeeded();
  return record.label;
}

namespace {

OperationRecord TranslationRecord(const meshseg::Vec3& vector)
{
  OperationRecord record;
  record.type = "translate";
  record.vector = ToPoint(vector);
  record.label = Format("Translate by (%.3g, %.3g, %.3g) mm", vector[0], vector[1], vector[2]);
  return record;
}

OperationRecord RotationRecord(const meshseg::Vec3& axis, double angleDegrees, const meshseg::Vec3& centre)
{
  OperationRecord record;
  record.type = "rotate";
  record.axis = ToPoint(axis);
  record.angleDegrees = angleDegrees;
  record.center = ToPoint(centre);
  const double length = axis.norm();
  const meshseg::Vec3 u = length > 0.0 ? axis / length : axis;
  record.label = Format("Rotate %.3g degrees about ", angleDegrees) + Format("(%.2g, %.2g, %.2g)", u[0], u[1], u[2]);
  return record;
}

OperationRecord ScaleRecord(double factor, const meshseg::Vec3& centre)
{
  OperationRecord record;
  record.type = "scale";
  record.factor = factor;
  record.center = ToPoint(centre);
  record.label = Format("Scale by %.4g", factor);
  return record;
}

} // namespace

std::string vtkSlicerMeshSegmentationLogic::Translate(const Vec3& vector)
{
  return this->TransformMesh(TranslationRecord(vector), [&](SurfaceMesh& m) { meshseg::TranslateMesh(m, vector); });
}

std::string vtkSlicerMeshSegmentationLogic::Rotate(const Vec3& axis, double angleDegrees, const std::optional<Vec3>& centre)
{
  const Vec3 about = centre ? *centre : meshseg::MeshCentre(this->RequireActiveMesh()->GetMesh());
  return this->TransformMesh(RotationRecord(axis, angleDegrees, about),
                             [&](SurfaceMesh& m) { meshseg::RotateMesh(m, axis, angleDegrees, about); });
}

std::string vtkSlicerMeshSegmentationLogic::Scale(double factor, const std::optional<Vec3>& centre)
{
  const Vec3 about = centre ? *centre : meshseg::MeshCentre(this->RequireActiveMesh()->GetMesh());
  return this->TransformMesh(ScaleRecord(factor, about), [&](SurfaceMesh& m) { meshseg::ScaleMesh(m, factor, about); });
}

std::string vtkSlicerMeshSegmentationLogic::TransformFromMouse(const std::string& mode, const Vec3& press,
                                                               const Vec3& current, const Vec3& viewNormal)
{
  const SurfaceMesh& mesh = this->RequireActiveMesh()->GetMesh();
  if (!Finite(press) || !Finite(current))
    throw std::invalid_argument("The mouse positions must be finite");
  OperationRecord record;
  std::function<void(SurfaceMesh&)> apply;
  if (mode == "translate")
  {
    const Vec3 vector = meshseg::TranslationFromMouse(press, current);
    record = TranslationRecord(vector);
    apply = [vector](SurfaceMesh& m) { meshseg::TranslateMesh(m, vector); };
  }
  else if (mode == "rotate")
  {
    const Vec3 centre = meshseg::MeshCentre(mesh);
    Vec3 axis;
    const double angle = meshseg::RotationFromMouse(centre, press, current, viewNormal, axis);
    record = RotationRecord(axis, angle, centre);
    apply = [=](SurfaceMesh& m) { meshseg::RotateMesh(m, axis, angle, centre); };
  }
  else if (mode == "scale")
  {
    const Vec3 centre = meshseg::MeshCentre(mesh);
    const double factor = meshseg::ScaleFactorFromMouse(meshseg::MeshExtent(mesh), press, current);
    record = ScaleRecord(factor, centre);
    apply = [=](SurfaceMesh& m) { meshseg::ScaleMesh(m, factor, centre); };
  }
  else
    throw std::invalid_argument("The transformation mode must be 'translate', 'rotate' or 'scale', got '" + mode + "'");
  record.press = ToPoint(press); // the mouse positions are part of the record (sec. 4.15.2)
  record.release = ToPoint(current);
  return this->TransformMesh(record, apply);
}

std::string vtkSlicerMeshSegmentationLogic::ApplyRecorded(const OperationRecord& record)
{
  auto vec = [&](const std::optional<OperationRecord::Point>& p, const char* what) {
    if (!p)
      throw std::invalid_argument("The recorded " + record.type + " has no " + what);
    return Vec3((*p)[0], (*p)[1], (*p)[2]);
  };
  auto centre = [&]() -> std::optional<Vec3> {
    if (!record.center)
      return std::nullopt;
    return vec(record.center, "centre");
  };
  if (record.type == "deform")
  {
    meshseg::DeformationSettings settings;
    settings.kernelSize = record.kernelSize;
    settings.method = meshseg::DeformationMethodFromName(record.method);
    settings.attenuation = meshseg::AttenuationFromName(record.attenuation);
    settings.stickyEdges = record.stickyEdges;
    settings.autoSmooth = record.autoSmooth;
    return this->Deform(record.sliceAxis, record.sliceIndex, vec(record.press, "press position"),
                        vec(record.release, "release position"), settings)
      .label;
  }
  if (record.type == "translate")
    return this->Translate(vec(record.vector, "vector"));
  if (record.type == "rotate")
    return this->Rotate(vec(record.axis, "axis"), record.angleDegrees, centre());
  if (record.type == "scale")
    return this->Scale(record.factor, centre());
  throw std::invalid_argument("Unknown operation type '" + record.type + "'");
}

void vtkSlicerMeshSegmentationLogic::PushPositions(vtkMRMLMeshNode* mesh, const std::string& label,
                                                   std::vector<int> vertices, std::vector<Vec3> before)
{
  meshseg::UndoStep step;
  step.meshID = mesh->GetID();
  step.record.label = label;
  step.record.meshID = mesh->GetID();
  step.vertices = std::move(vertices);
  step.before = std::move(before);
  step.after.reserve(step.vertices.size());
  for (int v : step.vertices)
    step.after.push_back(mesh->GetMesh().point(SurfaceMesh::VertexHandle(v)));
  this->History.Push(std::move(step));
}

vtkSlicerMeshSegmentationLogic::OptimisationResult vtkSlicerMeshSegmentationLogic::Smooth(
  meshseg::SmoothingMethod method, int iterations, const std::vector<int>& vertices)
{
  vtkMRMLMeshNode* mesh = this->RequireActiveMesh();
  if (this->Drag)
    throw std::logic_error("Smoothing cannot start during a drag");
  OptimisationResult result;
  result.verticesBefore = result.verticesAfter = mesh->GetMesh().n_vertices();
  result.facesBefore = result.facesAfter = mesh->GetMesh().n_faces();
  std::vector<Vec3> before;
  std::vector<int> moved = this->Smoother.Smooth(mesh->GetMutableMesh(), method, iterations, vertices, &before);
  if (moved.empty())
    return result; // nothing free to move (only border vertices): not an operation
  this->VerticesMoved(mesh, moved);
  result.moved = static_cast<int>(moved.size());
  result.label = std::string("Smooth (") + meshseg::SmoothingMethodName(method) + ", " + std::to_string(iterations) +
    (iterations == 1 ? " iteration" : " iterations") + (vertices.empty() ? ")" : ", " + std::to_string(moved.size()) + " vertices)");
  this->PushPositions(mesh, result.label, std::move(moved), std::move(before));
  return result;
}

vtkSlicerMeshSegmentationLogic::OptimisationResult vtkSlicerMeshSegmentationLogic::ChangeTopology(
  const std::string& label, const std::function<int(SurfaceMesh&)>& apply)
{
  vtkMRMLMeshNode* mesh = this->RequireActiveMesh();
  if (this->Drag)
    throw std::logic_error("The mesh cannot change during a drag");
  auto before = std::make_shared<const SurfaceMesh>(mesh->GetMesh());
  [[maybe_unused]] const bool closed = meshseg::CheckSurfaceMesh(*before).closed;
  SurfaceMesh changed = *before;
  OptimisationResult result;
  result.steps = apply(changed); // throws on bad arguments before the node changes
  MESHSEG_DEBUG_CHECK_MESH(changed, closed);
  result.verticesBefore = before->n_vertices();
  result.facesBefore = before->n_faces();
  result.verticesAfter = changed.n_vertices();
  result.facesAfter = changed.n_faces();
  if (result.facesAfter == result.facesBefore && result.verticesAfter == result.verticesBefore)
    return result; // nothing changed: not an operation
  auto after = std::make_shared<const SurfaceMesh>(changed);
  mesh->SetMesh(std::move(changed));
  result.label = label + ": " + std::to_string(result.facesBefore) + " -> " + std::to_string(result.facesAfter) +
    " triangles";
  meshseg::UndoStep step;
  step.meshID = mesh->GetID();
  step.record.label = result.label;
  step.record.meshID = mesh->GetID();
  step.meshBefore = std::move(before);
  step.meshAfter = std::move(after);
  this->History.Push(std::move(step));
  this->RecomputeEdgesIfNeeded();
  return result;
}

vtkSlicerMeshSegmentationLogic::OptimisationResult vtkSlicerMeshSegmentationLogic::Subdivide(
  const std::vector<int>& faces, bool uniform)
{
  if (uniform && !faces.empty())
    throw std::invalid_argument("Subdivide: a uniform step takes no faces");
  const std::string label = uniform ? "Subdivide (sqrt(3), uniform)"
    : faces.empty() ? "Subdivide (sqrt(3), sharp edges)" : "Subdivide (sqrt(3), " + std::to_string(faces.size()) + " marked faces)";
  return this->ChangeTopology(label, [&](SurfaceMesh& m) {
    if (uniform)
      return meshseg::SubdivideSqrt3Uniform(m).steps;
    if (faces.empty())
      return meshseg::SubdivideSqrt3WholeMesh(m).steps;
    return meshseg::SubdivideSqrt3Adaptive(m, meshseg::EdgesOfFaces(m, faces)).steps;
  });
}

vtkSlicerMeshSegmentationLogic::OptimisationResult vtkSlicerMeshSegmentationLogic::Decimate(double threshold)
{
  return this->ChangeTopology(Format("Decimate (threshold %g)", threshold),
                              [&](SurfaceMesh& m) { return meshseg::DecimateMesh(m, threshold).rounds; });
}

vtkSlicerMeshSegmentationLogic::OptimisationResult vtkSlicerMeshSegmentationLogic::Interpolate(
  int vertex, const std::vector<int>& samplingVertices)
{
  vtkMRMLMeshNode* mesh = this->RequireActiveMesh();
  if (this->Drag)
    throw std::logic_error("Interpolation cannot start during a drag");
  meshseg::InterpolationResult interpolation =
    meshseg::InterpolateVertex(mesh->GetMutableMesh(), vertex, samplingVertices, this->AreaFinder);
  this->VerticesMoved(mesh, interpolation.moved);
  OptimisationResult result;
  result.verticesBefore = result.verticesAfter = mesh->GetMesh().n_vertices();
  result.facesBefore = result.facesAfter = mesh->GetMesh().n_faces();
  result.moved = static_cast<int>(interpolation.moved.size());
  result.label = "Interpolate vertex " + std::to_string(vertex) + " from " + std::to_string(samplingVertices.size()) +
    " sampling vertices";
  this->PushPositions(mesh, result.label, std::move(interpolation.moved), std::move(interpolation.before));
  return result;
}

void vtkSlicerMeshSegmentationLogic::Restore(const meshseg::UndoStep& step, bool forward)
{
  vtkMRMLMeshNode* mesh = this->Scene ? vtkMRMLMeshNode::SafeDownCast(this->Scene->GetNodeByID(step.meshID)) : nullptr;
  if (!mesh)
    throw std::logic_error("The mesh of '" + step.record.label + "' is no longer in the scene");
  if (step.ChangesTopology())
  {
    mesh->SetMesh(forward ? *step.meshAfter : *step.meshBefore);
    return;
  }
  const auto& positions = forward ? step.after : step.before;
  SurfaceMesh& m = mesh->GetMutableMesh();
  for (int v : step.vertices)
    if (v >= static_cast<int>(m.n_vertices()))
      throw std::logic_error("The mesh of '" + step.record.label + "' has changed its vertices since; it cannot be restored");
  for (size_t i = 0; i < step.vertices.size(); ++i)
    m.set_point(SurfaceMesh::VertexHandle(step.vertices[i]), positions[i]);
  if (step.vertices.size() == m.n_vertices())
    mesh->PointsModified();
  else
    this->VerticesMoved(mesh, step.vertices);
}

void vtkSlicerMeshSegmentationLogic::Undo()
{
  if (this->Drag)
    throw std::logic_error("Undo: a drag is in progress");
  if (!this->History.CanUndo())
    throw std::logic_error("Nothing to undo");
  this->Restore(this->History.Undo(), false);
}

void vtkSlicerMeshSegmentationLogic::Redo()
{
  if (this->Drag)
    throw std::logic_error("Redo: a drag is in progress");
  if (!this->History.CanRedo())
    throw std::logic_error("Nothing to redo");
  this->Restore(this->History.Redo(), true);
}

vtkMRMLEdgeMapNode* vtkSlicerMeshSegmentationLogic::GetEdgeMap() const
{
  if (!this->Scene || this->ActiveVolumeID.empty())
    return nullptr;
  for (vtkMRMLNode* node : this->Scene->GetNodesByClass("vtkMRMLEdgeMapNode"))
  {
    auto* map = vtkMRMLEdgeMapNode::SafeDownCast(node);
    if (map->GetVolumeID() == this->ActiveVolumeID)
      return map;
  }
  return nullptr;
}

vtkSlicerMeshSegmentationLogic::EdgeResult vtkSlicerMeshSegmentationLogic::DetectEdges(
  const meshseg::EdgeDetectionSettings& settings)
{
  vtkMRMLMeshNode* mesh = this->RequireActiveMesh();
  vtkMRMLVolumeNode* volume = this->GetActiveVolume();
  meshseg::ValidateEdgeDetectionSettings(settings);
  const auto start = std::chrono::steady_clock::now();
  EdgeResult result;
  result.box = meshseg::EdgeDetectionBox(mesh->GetMesh(), volume);
  const meshseg::DetectedEdges detected = meshseg::DetectEdges(volume->GetImage(), result.box, settings);
  const std::vector<uint32_t> classes = meshseg::ClassifyEdges(detected, volume->GetDimensions());
  std::vector<vtkMRMLEdgeMapNode::EdgeVoxel> voxels(detected.voxels.size());
  for (size_t e = 0; e < voxels.size(); ++e)
  {
    const auto& g = detected.gradients[e];
    const auto code = vtkMRMLEdgeMapNode::EncodeDirection({ g[0], g[1], g[2] });
    voxels[e] = { detected.voxels[e], { code[0], code[1] }, classes[e] };
  }
  vtkSmartPointer<vtkMRMLEdgeMapNode> map = this->GetEdgeMap();
  const bool created = !map;
  if (created)
  {
    map = vtkSmartPointer<vtkMRMLEdgeMapNode>::New();
    map->SetName(volume->GetName() + " edges");
    map->SetVolumeID(volume->GetID());
  }
  {
    vtkMRMLNodeModifyBlocker blocker(map);
    map->SetEdges(std::move(voxels), vtkMRMLEdgeMapNode::GeometryOf(volume), result.box);
    const Vec3 extent = meshseg::MeshExtent(mesh->GetMesh()), centre = meshseg::MeshCentre(mesh->GetMesh());
    map->SetMeshReference({ extent[0], extent[1], extent[2] }, { centre[0], centre[1], centre[2] });
    map->SetDescription(detected.method + Format(" kernel=%g sigma=%g", settings.kernelSize, settings.sigma) +
                        (detected.method == "log" ? Format(" zc=%g", settings.zeroCrossingThreshold) : std::string()));
  }
  if (created)
    this->Scene->AddNode(map);
  this->EdgeSettings = settings;
  result.edgeVoxels = map->GetEdges().size();
  result.classes = map->GetNumberOfClasses();
  result.method = detected.method;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

bool vtkSlicerMeshSegmentationLogic::RecomputeEdgesIfNeeded()
{
  vtkMRMLEdgeMapNode* map = this->GetEdgeMap();
  vtkMRMLMeshNode* mesh = this->GetActiveMesh();
  if (!map || !mesh || !meshseg::EdgesNeedRecompute(map->GetMeshExtent(), map->GetMeshCentre(), mesh->GetMesh()))
    return false;
  try
  {
    this->DetectEdges(this->EdgeSettings);
  }
  catch (const std::invalid_argument&)
  {
    return false; // the mesh left the volume: keep the edges it had; Sticky Edges finds none there
  }
  return true;
}

void vtkSlicerMeshSegmentationLogic::StartRecording()
{
  this->Recording = true;
  this->Recorded.clear();
}

std::vector<OperationRecord> vtkSlicerMeshSegmentationLogic::StopRecording()
{
  if (!this->Recording)
    throw std::logic_error("StopRecording: not recording");
  this->Recording = false;
  return std::move(this->Recorded);
}
