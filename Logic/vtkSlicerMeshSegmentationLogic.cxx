#include "vtkSlicerMeshSegmentationLogic.h"

#include "MeshSegAreaRefinement.h"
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
#include <numeric>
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
  double reach = 0.0; ///< the longest drag accepted (DragReach at the press)
  meshseg::DeformationFrame frame;
  std::unique_ptr<meshseg::MeshTransaction> transaction; // the drag is an operation in progress
};

struct vtkSlicerMeshSegmentationLogic::TransformState
{
  std::string meshID;
  std::string mode;
  Vec3 press, current, viewNormal;
  Vec3 centre, extent;                    // of the mesh at the press
  std::vector<SurfaceMesh::Point> before; // every vertex at the press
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

vtkSlicerMeshSegmentationLogic::~vtkSlicerMeshSegmentationLogic()
{
  this->CancelDrag(); // the mesh outlives the logic: leave it as it was, and unlocked
  this->CancelTransform();
  if (this->Scene)
    this->Scene->RemoveObserver(this->RemovalObserver);
}

void vtkSlicerMeshSegmentationLogic::SetScene(vtkMeshSegScene* scene)
{
  this->CancelDrag();
  this->CancelTransform();
  if (this->Scene)
    this->Scene->RemoveObserver(this->RemovalObserver);
  this->Scene = scene;
  if (scene)
    this->RemovalObserver =
      scene->AddObserver(vtkMeshSegScene::NodeRemovedEvent, this, &vtkSlicerMeshSegmentationLogic::OnNodeRemoved);
  this->ActiveMeshID.clear();
  this->ActiveVolumeID.clear();
  this->ActiveSequenceID.clear();
  this->ActiveItem = -1;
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
  if (this->Drag || this->LiveTransform)
    throw std::logic_error("SetActive: a drag is in progress");
  this->ActiveMeshID = mesh->GetID();
  this->ActiveVolumeID = volume->GetID();
  this->ActiveSequenceID.clear();
  this->ActiveItem = -1;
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
  this->ActiveSequenceID = sequence->GetID();
  this->ActiveItem = item;
}

void vtkSlicerMeshSegmentationLogic::SetActiveVolume(vtkMRMLVolumeNode* volume)
{
  if (!this->Scene)
    throw std::logic_error("The logic has no scene");
  if (!volume || volume->GetScene() != this->Scene)
    throw std::invalid_argument("SetActiveVolume: the volume must be a node of the logic's scene");
  if (this->Drag || this->LiveTransform)
    throw std::logic_error("SetActiveVolume: a drag is in progress");
  this->ActiveMeshID.clear();
  this->ActiveVolumeID = volume->GetID();
  this->ActiveSequenceID.clear();
  this->ActiveItem = -1;
}

vtkMRMLVolumeSequenceNode* vtkSlicerMeshSegmentationLogic::GetActiveSequence() const
{
  return this->Scene ? vtkMRMLVolumeSequenceNode::SafeDownCast(this->Scene->GetNodeByID(this->ActiveSequenceID)) : nullptr;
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
  else
  {
    cache->cutter->Rebind(mesh->GetMesh()); // the node's copy of a mesh it shared
    if (cache->pointsVersion != mesh->GetPointsVersion())
      cache->cutter->Rebuild(); // moved by someone else than this logic
  }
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
      cache->cutter->Rebind(mesh->GetMesh()); // the node's copy of a mesh it shared
      cache->cutter->VerticesMoved(vertices);
      cache->pointsVersion = mesh->GetPointsVersion();
    }
}

meshseg::SliceCut vtkSlicerMeshSegmentationLogic::CutSlice(int axis, int index)
{
  const SlicePlane plane = this->PlaneOf(axis, index);
  return this->CutterFor(axis, plane).Cut(plane.offset);
}

vtkMRMLMeshNode* vtkSlicerMeshSegmentationLogic::RequireEditableMesh(const char* what) const
{
  vtkMRMLMeshNode* mesh = this->RequireActiveMesh();
  if (this->Drag)
    throw std::logic_error(std::string(what) + " cannot start during a drag; end or cancel the drag first");
  if (mesh->IsLocked())
    throw std::logic_error(std::string(what) + ": the mesh is in use (" + mesh->GetLockReason() + ")");
  return mesh;
}

void vtkSlicerMeshSegmentationLogic::Stage(const char* name) const
{
  if (this->StageCallback)
    this->StageCallback(name);
}

void vtkSlicerMeshSegmentationLogic::RememberVersion(vtkMRMLMeshNode* mesh)
{
  this->KnownVersions[mesh->GetID()] = { mesh->GetTopologyVersion(), mesh->GetPointsVersion() };
}

void vtkSlicerMeshSegmentationLogic::OnNodeRemoved(vtkObject*, unsigned long, void* node)
{
  auto* mesh = vtkMRMLMeshNode::SafeDownCast(static_cast<vtkObject*>(node));
  if (!mesh)
    return;
  this->History.DropMesh(mesh->GetID());
  this->KnownVersions.erase(mesh->GetID());
}

bool vtkSlicerMeshSegmentationLogic::ChangedOutside(vtkMRMLMeshNode* mesh) const
{
  const auto known = this->KnownVersions.find(mesh->GetID());
  return known != this->KnownVersions.end() &&
    known->second != std::make_pair(mesh->GetTopologyVersion(), mesh->GetPointsVersion());
}

void vtkSlicerMeshSegmentationLogic::CheckUnchangedOutside(vtkMRMLMeshNode* mesh) const
{
  if (this->ChangedOutside(mesh))
    throw std::logic_error("The mesh '" + mesh->GetName() +
                           "' was changed outside the logic since its last operation; its undo history no longer applies");
}

meshseg::IntersectionGuardResult vtkSlicerMeshSegmentationLogic::GuardChange(SurfaceMesh& mesh,
                                                                            const std::vector<int>& vertices,
                                                                            const std::vector<Vec3>& before)
{
  if (!this->GuardOn || vertices.empty())
    return {};
  this->Stage("guard");
  return meshseg::GuardMovedVertices(mesh, vertices, before, this->IntersectionFinder);
}

void vtkSlicerMeshSegmentationLogic::Commit(vtkMRMLMeshNode* mesh, meshseg::MeshTransaction& transaction,
                                            OperationRecord record)
{
  record.meshID = mesh->GetID();
  if (this->GetActiveSequence())
    record.item = this->ActiveItem;
  meshseg::UndoStep step = transaction.MakeStep();
  step.meshID = mesh->GetID();
  step.record = record;
  if (transaction.ChangesTopology())
    mesh->SetMeshWithCurrentNormals(transaction.Result()); // copied into the mesh the transaction refers to
  else
    this->VerticesMoved(mesh, transaction.Moved()); // the one event
  this->RememberVersion(mesh);
  if (this->Recording)
    this->Recorded.push_back(record);
  this->History.Push(std::move(step));
}

vtkSlicerMeshSegmentationLogic::OptimisationResult vtkSlicerMeshSegmentationLogic::Run(
  OperationRecord record, const std::function<void(meshseg::MeshTransaction&, meshseg::OperationRecord&)>& compute,
  bool guard)
{
  vtkMRMLMeshNode* mesh = this->RequireEditableMesh(record.type.c_str());
  if (this->ChangedOutside(mesh))
    this->History.DropMesh(mesh->GetID()); // its older steps would restore a mixed state
  SurfaceMesh& m = mesh->GetMutableMesh();
  meshseg::MeshTransaction transaction(m);
  OptimisationResult result;
  result.verticesBefore = m.n_vertices();
  result.facesBefore = m.n_faces();
  try
  {
    this->Stage(record.type.c_str());
    compute(transaction, record);
    result.label = record.label;
    if (guard && !transaction.Empty() && !transaction.ChangesTopology())
    {
      const auto guarded = this->GuardChange(m, transaction.Moved(), transaction.Before());
      result.selfIntersectionsPrevented = guarded.prevented;
      result.scaledTo = guarded.scaledTo;
    }
    if (transaction.Empty()) // nothing changed, or the guard took all of it back: not an operation
    {
      transaction.Rollback();
      mesh->UpdateNormals(transaction.Moved());
      result.label.clear();
      result.verticesAfter = result.verticesBefore;
      result.facesAfter = result.facesBefore;
      return result;
    }
    this->Stage("verify");
    transaction.Verify(this->GuardOn ? &this->IntersectionFinder : nullptr);
    result.verticesAfter = transaction.Result().n_vertices();
    result.facesAfter = transaction.Result().n_faces();
    this->Commit(mesh, transaction, record);
  }
  catch (...)
  {
    transaction.Rollback();
    mesh->UpdateNormals(transaction.Moved());
    throw;
  }
  this->RecomputeEdgesIfNeeded();
  return result;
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
  vtkMRMLMeshNode* mesh = this->RequireEditableMesh("A drag");
  const SlicePlane plane = this->PlaneOf(axis, index);
  const Vec3 onPlane = press - plane.normal * ((plane.normal | press) - plane.offset);
  const meshseg::CutPoint centre = this->PickCentre(axis, index, plane, onPlane, settings.kernelSize);
  auto drag = std::make_unique<DragState>();
  drag->meshID = mesh->GetID();
  drag->axis = axis;
  drag->index = index;
  drag->plane = plane;
  drag->press = onPlane;
  drag->release = centre.position;
  drag->reach = this->DragReach(mesh->GetMesh());
  drag->frame = meshseg::PrepareDeformation(mesh->GetMesh(), centre, plane.normal, settings, this->AreaFinder);
  if (this->ChangedOutside(mesh))
    this->History.DropMesh(mesh->GetID());
  drag->transaction = std::make_unique<meshseg::MeshTransaction>(mesh->GetMutableMesh());
  drag->transaction->WillMove(drag->frame.vertices);
  mesh->Lock("a drag in progress");
  this->Drag = std::move(drag);
}

meshseg::CutPoint vtkSlicerMeshSegmentationLogic::PickCentre(int axis, int index, const SlicePlane& plane,
                                                            const Vec3& onPlane, double kernelSize)
{
  const meshseg::SliceCut cut = this->CutterFor(axis, plane).Cut(plane.offset);
  double distance = 0.0;
  const int nearest = cut.FindNearest(onPlane, &distance);
  const double tolerance = std::max(kernelSize, 2.0 * plane.pickSpacing);
  if (nearest < 0)
    throw std::invalid_argument("The mesh does not cross slice " + std::to_string(index) + " of axis " +
                                std::to_string(axis));
  if (distance > tolerance)
    throw std::invalid_argument(Format("The press is %.3g mm from the mesh outline; it must be within %.3g mm", distance,
                                       tolerance));
  return cut.points[nearest];
}

vtkSlicerMeshSegmentationLogic::AreaPreview vtkSlicerMeshSegmentationLogic::PreviewDragArea(
  int axis, int index, const Vec3& press, const meshseg::DeformationSettings& settings)
{
  if (!(settings.kernelSize > 0.0) || !std::isfinite(settings.kernelSize))
    throw std::invalid_argument("The kernel size must be positive, got " + std::to_string(settings.kernelSize));
  if (!Finite(press))
    throw std::invalid_argument("The press position must be finite");
  vtkMRMLMeshNode* mesh = this->RequireActiveMesh();
  const SlicePlane plane = this->PlaneOf(axis, index);
  const Vec3 onPlane = press - plane.normal * ((plane.normal | press) - plane.offset);
  const meshseg::CutPoint centre = this->PickCentre(axis, index, plane, onPlane, settings.kernelSize);
  // The area exactly as the drag will find it.
  const meshseg::DeformationFrame frame =
    meshseg::PrepareDeformation(mesh->GetMesh(), centre, plane.normal, settings, this->AreaFinder);
  return { centre.position, frame.vertices };
}

int vtkSlicerMeshSegmentationLogic::UpdateDrag(const Vec3& release)
{
  const int moved = this->MoveDrag(release);
  this->VerticesMoved(vtkMRMLMeshNode::SafeDownCast(this->Scene->GetNodeByID(this->Drag->meshID)),
                      this->Drag->frame.vertices);
  return moved;
}

int vtkSlicerMeshSegmentationLogic::MoveDrag(const Vec3& release)
{
  if (!this->Drag)
    throw std::logic_error("UpdateDrag: no drag in progress");
  if (!Finite(release))
    throw std::invalid_argument("The release position must be finite");
  const SlicePlane& plane = this->Drag->plane;
  const Vec3 onPlane = release - plane.normal * ((plane.normal | release) - plane.offset);
  if (!Finite(onPlane))
    throw std::invalid_argument("The release position is too far away to be used");
  vtkMRMLMeshNode* mesh = vtkMRMLMeshNode::SafeDownCast(this->Scene->GetNodeByID(this->Drag->meshID));
  // The deformation vector points from the centre to where it is dropped (sec. 5.4.3).
  const Vec3 vector = onPlane - this->Drag->frame.centre;
  const double reach = this->Drag->reach; // computed once at the press, not per mouse move
  if (vector.norm() > reach)
    throw std::invalid_argument(Format("The drop is %.3g mm from the centre; a drag reaches at most %.3g mm (the "
                                       "volume's and the mesh's diagonals)", vector.norm(), reach));
  this->Drag->release = onPlane;
  return meshseg::ApplyDeformation(this->Drag->frame, vector, mesh->GetMutableMesh());
}

bool vtkSlicerMeshSegmentationLogic::RefinementShowsAFold(SurfaceMesh& refined, const meshseg::DeformationFrame& frame,
                                                          const Vec3& vector)
{
  // Splitting an edge keeps the surface's shape, but a fold between neighbouring triangles, which
  // no test of pairs that share a vertex sees, becomes an intersection of triangles that no longer
  // share one. The refined area is tested as it was at the press; the drag is then restored.
  meshseg::ApplyDeformation(frame, Vec3(0.0, 0.0, 0.0), refined);
  const bool fold = this->IntersectionFinder.CountChanged(refined, meshseg::FacesAroundVertices(refined, frame.vertices), 1) > 0;
  meshseg::ApplyDeformation(frame, vector, refined);
  return fold;
}

double vtkSlicerMeshSegmentationLogic::DragReach(const SurfaceMesh& mesh) const
{
  double reach = meshseg::MeshExtent(mesh).norm();
  if (const vtkMRMLVolumeNode* volume = this->GetActiveVolume())
  {
    const auto dimensions = volume->GetDimensions();
    const auto first = volume->IndexToPhysical({ 0.0, 0.0, 0.0 });
    const auto last = volume->IndexToPhysical({ static_cast<double>(dimensions[0]), static_cast<double>(dimensions[1]),
                                                static_cast<double>(dimensions[2]) });
    reach += (Vec3(last[0], last[1], last[2]) - Vec3(first[0], first[1], first[2])).norm();
  }
  return reach;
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
  mesh->Unlock();
  meshseg::MeshTransaction& transaction = *drag->transaction;
  SurfaceMesh& m = mesh->GetMutableMesh();
  meshseg::DeformationFrame& frame = drag->frame;
  const meshseg::DeformationSettings& settings = frame.settings;
  DeformResult result;
  result.centre = frame.centre;
  for (size_t i = 0; i < frame.vertices.size(); ++i)
    result.moved += m.point(SurfaceMesh::VertexHandle(frame.vertices[i])) != frame.positions[i];
  if (result.moved == 0)
  {
    this->RememberVersion(mesh);
    return result; // nothing moved: not an operation
  }
  OperationRecord record;
  try
  {
    Vec3 vector = drag->release - frame.centre;
    // The drop's stages run on the node's mesh, or on a refined copy of it (a topology change).
    std::unique_ptr<SurfaceMesh> refined;
    SurfaceMesh* work = &m;
    if (settings.keepResolution && frame.medianEdgeLength > 0.0)
    {
      this->Stage("refinement");
      // The area's edge length at the press, but not finer than k / 8: the next area of this size
      // then holds some hundred vertices, without refining a fine start mesh further and further.
      auto copy = std::make_unique<SurfaceMesh>(m);
      meshseg::DeformationFrame refinedFrame = frame;
      const int splits = meshseg::RefineDeformationArea(
        *copy, refinedFrame, vector, std::max(frame.medianEdgeLength, settings.kernelSize / 8.0));
      if (splits > 0 && (!this->GuardOn || !this->RefinementShowsAFold(*copy, refinedFrame, vector)))
      {
        result.refinementSplits = splits;
        frame = std::move(refinedFrame);
        refined = std::move(copy);
        work = refined.get();
      }
    }
    // Normals of the moved region for Sticky Edges, the one stage that reads them (the smoothing
    // and the guard read positions; the commit updates the normals of everything moved). A
    // refined copy is not the node's mesh, so it is updated whole (once per drop).
    auto updateNormals = [&](const std::vector<int>& moved) {
      if (refined)
        refined->update_normals();
      else
        mesh->UpdateNormals(moved);
    };
    // The stages after the drop: Sticky Edges, then the smoothing. With guardEachStage the drag
    // and each stage pass the guard on their own; without, they run unguarded and return what
    // they moved, for one check of the end result.
    const Vec3 fullVector = vector;
    auto runStages = [&](bool guardEachStage) {
      std::vector<int> changed = frame.vertices;
      if (guardEachStage)
      {
        this->Stage("guard");
        const auto guarded = meshseg::GuardSelfIntersections(
          *work, frame.vertices, [&](double s) { meshseg::ApplyDeformation(frame, fullVector * s, *work); },
          this->IntersectionFinder);
        result.selfIntersectionsPrevented = guarded.prevented;
        result.scaledTo = guarded.scaledTo;
        vector = fullVector * guarded.scaledTo;
      }
      if (settings.stickyEdges)
      {
        updateNormals(frame.vertices);
        if (!this->GetEdgeMap())
        {
          this->Stage("edge detection");
          this->DetectEdges(this->EdgeSettings);
        }
        this->Stage("sticky edges");
        const meshseg::StickyEdgesResult sticky = meshseg::ApplyStickyEdges(
          *work, frame, frame.centre + vector, *this->GetEdgeMap(), *this->GetActiveVolume());
        if (!refined) // a refined drop keeps the whole meshes instead
          for (size_t i = 0; i < sticky.moved.size(); ++i)
            transaction.KeepBefore(sticky.moved[i], sticky.before[i]);
        if (guardEachStage)
          result.selfIntersectionsPrevented |= this->GuardChange(*work, sticky.moved, sticky.before).prevented;
        changed.insert(changed.end(), sticky.moved.begin(), sticky.moved.end());
        result.snapped = static_cast<int>(sticky.snapped.size());
        if (sticky.gradientDirection)
          record.gradientDirection = ToPoint(*sticky.gradientDirection);
      }
      if (settings.autoSmooth) // sec. 4.15.1, alg. 4.18: only the area's vertices, all in the step already
      {
        this->Stage("smoothing");
        std::vector<Vec3> before(frame.vertices.size());
        for (size_t i = 0; i < before.size(); ++i)
          before[i] = work->point(SurfaceMesh::VertexHandle(frame.vertices[i]));
        const meshseg::AutoSmoothingResult smoothing =
          meshseg::SmoothSharpVertices(*work, frame.vertices, settings.smoothing, this->Smoother);
        result.smoothingPasses = smoothing.passes;
        if (guardEachStage)
          result.selfIntersectionsPrevented |= this->GuardChange(*work, frame.vertices, before).prevented;
      }
      return changed;
    };
    if (!this->GuardOn)
      runStages(false);
    else
    {
      // Most drops intersect nothing: run the stages and check the end result once (one search
      // instead of three). Only when it intersects are the stages redone from the dropped drag,
      // each guarded on its own, as a person would want: first the drag, then each stage scaled
      // back as far as needed.
      this->Stage("guard");
      const std::vector<int> changed = runStages(false);
      if (this->IntersectionFinder.CountChanged(*work, meshseg::FacesAroundVertices(*work, changed), 1) > 0)
      {
        meshseg::ApplyDeformation(frame, fullVector, *work); // the area as dropped (the snaps stay in it)
        record.gradientDirection.reset();
        runStages(true);
      }
    }
    if (refined)
      transaction.ReplaceMesh(std::move(refined));
    if (transaction.Empty())
    {
      // The guard took the whole drag back and nothing else moved: not an operation (no undo
      // step that would change nothing).
      transaction.Rollback();
      this->VerticesMoved(mesh, transaction.Moved()); // the live drag had shown its state
      this->RememberVersion(mesh);
      result.moved = 0;
      result.label.clear();
      return result;
    }
    this->Stage("verify");
    transaction.Verify(nullptr);

    const vtkMRMLVolumeNode* volume = this->GetActiveVolume();
    const auto direction = volume->GetDirection();
    const std::array<double, 3> normal{ direction[0][drag->axis], direction[1][drag->axis], direction[2][drag->axis] };
    record.type = "deform";
    record.sliceAxis = drag->axis;
    record.sliceIndex = drag->index;
    record.press = ToPoint(drag->press);
    record.release = ToPoint(drag->release);
    record.center = ToPoint(frame.centre); // the cut point the press picked: the vector starts there
    record.method = meshseg::DeformationMethodName(settings.method);
    record.attenuation = meshseg::AttenuationName(settings.attenuation);
    record.kernelSize = settings.kernelSize;
    record.stickyEdges = settings.stickyEdges;
    record.autoSmooth = settings.autoSmooth;
    record.keepResolution = settings.keepResolution;
    record.label = "Deform (" + record.method + ", k=" + Format("%g", settings.kernelSize) + " mm) at " +
      meshseg::SliceOrientationName(normal) + " slice " + std::to_string(drag->index);
    result.label = record.label;
    this->Commit(mesh, transaction, record);
  }
  catch (...)
  {
    transaction.Rollback();
    this->VerticesMoved(mesh, transaction.Moved()); // the live drag had shown its state
    this->RememberVersion(mesh);
    throw;
  }
  result.edgesRecomputed = this->RecomputeEdgesIfNeeded();
  return result;
}

void vtkSlicerMeshSegmentationLogic::CancelDrag()
{
  if (!this->Drag)
    return;
  std::unique_ptr<DragState> drag = std::move(this->Drag);
  vtkMRMLMeshNode* mesh = vtkMRMLMeshNode::SafeDownCast(this->Scene->GetNodeByID(drag->meshID));
  mesh->Unlock();
  drag->transaction->Rollback();
  this->VerticesMoved(mesh, drag->transaction->Moved());
  this->RememberVersion(mesh);
}

vtkSlicerMeshSegmentationLogic::DeformResult vtkSlicerMeshSegmentationLogic::Deform(
  int axis, int index, const Vec3& press, const Vec3& release, const meshseg::DeformationSettings& settings)
{
  if (!Finite(release))
    throw std::invalid_argument("The release position must be finite");
  this->BeginDrag(axis, index, press, settings);
  try
  {
    this->MoveDrag(release); // nothing shows the drag in between: the drop's commit tells the node and the cutters
  }
  catch (...)
  {
    this->CancelDrag();
    throw;
  }
  return this->EndDrag();
}

std::string vtkSlicerMeshSegmentationLogic::TransformMesh(OperationRecord record,
                                                          const std::function<void(SurfaceMesh&)>& apply)
{
  // Rigid motions and uniform scaling cannot make a mesh intersect itself: no guard.
  return this
    ->Run(
      std::move(record),
      [&](meshseg::MeshTransaction& transaction, OperationRecord&) {
        std::vector<int> all(transaction.Mesh().n_vertices());
        std::iota(all.begin(), all.end(), 0);
        transaction.WillMove(all);
        apply(transaction.Mesh()); // validates its numbers before it moves anything
      },
      false)
    .label;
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

void vtkSlicerMeshSegmentationLogic::BeginTransform(const std::string& mode, const Vec3& press, const Vec3& viewNormal)
{
  if (this->LiveTransform)
    throw std::logic_error("BeginTransform: a transformation is already in progress");
  if (mode != "translate" && mode != "rotate" && mode != "scale")
    throw std::invalid_argument("The transformation mode must be 'translate', 'rotate' or 'scale', got '" + mode + "'");
  if (!Finite(press) || !Finite(viewNormal) || viewNormal.norm() == 0.0)
    throw std::invalid_argument("The press position and the view normal must be finite (and the normal not zero)");
  vtkMRMLMeshNode* mesh = this->RequireEditableMesh("A transformation");
  auto state = std::make_unique<TransformState>();
  state->meshID = mesh->GetID();
  state->mode = mode;
  state->press = state->current = press;
  state->viewNormal = viewNormal;
  for (const auto vh : mesh->GetMesh().vertices())
    state->before.push_back(mesh->GetMesh().point(vh));
  state->centre = meshseg::MeshCentre(mesh->GetMesh());
  state->extent = meshseg::MeshExtent(mesh->GetMesh());
  mesh->Lock("a transformation in progress");
  this->LiveTransform = std::move(state);
}

void vtkSlicerMeshSegmentationLogic::UpdateTransform(const Vec3& current)
{
  if (!this->LiveTransform)
    throw std::logic_error("UpdateTransform: no transformation in progress");
  if (!Finite(current))
    throw std::invalid_argument("The mouse position must be finite");
  TransformState& state = *this->LiveTransform;
  vtkMRMLMeshNode* node = vtkMRMLMeshNode::SafeDownCast(this->Scene->GetNodeByID(state.meshID));
  // From the press state every time, as TransformFromMouse will compute it at the end. The
  // numbers first: a drag that would scale by a factor <= 0 throws here and keeps the last state.
  Vec3 axis(0, 0, 1);
  double amount = 0.0;
  if (state.mode == "rotate")
    amount = meshseg::RotationFromMouse(state.centre, state.press, current, state.viewNormal, axis);
  else if (state.mode == "scale")
    amount = meshseg::ScaleFactorFromMouse(state.extent, state.press, current);
  SurfaceMesh& mesh = node->GetMutableMesh();
  for (const auto vh : mesh.vertices())
    mesh.set_point(vh, state.before[static_cast<size_t>(vh.idx())]);
  if (state.mode == "translate")
    meshseg::TranslateMesh(mesh, meshseg::TranslationFromMouse(state.press, current));
  else if (state.mode == "rotate")
    meshseg::RotateMesh(mesh, axis, amount, state.centre);
  else
    meshseg::ScaleMesh(mesh, amount, state.centre);
  state.current = current;
  node->PointsModified();
  this->RememberVersion(node);
}

std::string vtkSlicerMeshSegmentationLogic::EndTransform()
{
  if (!this->LiveTransform)
    throw std::logic_error("EndTransform: no transformation in progress");
  const TransformState state = *this->LiveTransform;
  this->CancelTransform(); // back to the press state, unlocked; then one commit from there
  if (state.current == state.press)
    return std::string();
  return this->TransformFromMouse(state.mode, state.press, state.current, state.viewNormal);
}

void vtkSlicerMeshSegmentationLogic::CancelTransform()
{
  if (!this->LiveTransform)
    return;
  std::unique_ptr<TransformState> state = std::move(this->LiveTransform);
  vtkMRMLMeshNode* node = vtkMRMLMeshNode::SafeDownCast(this->Scene->GetNodeByID(state->meshID));
  node->Unlock();
  SurfaceMesh& mesh = node->GetMutableMesh();
  for (const auto vh : mesh.vertices())
    mesh.set_point(vh, state->before[static_cast<size_t>(vh.idx())]);
  node->PointsModified();
  this->RememberVersion(node);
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
    settings.keepResolution = record.keepResolution;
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
  if (record.type == "smooth")
    return this->Smooth(meshseg::SmoothingMethodFromName(record.smoothing), record.iterations, record.vertices).label;
  if (record.type == "subdivide")
    return this->Subdivide(record.faces, record.uniform).label;
  if (record.type == "decimate")
    return this->Decimate(record.threshold).label;
  if (record.type == "interpolate")
    return this->Interpolate(record.vertex, record.vertices).label;
  throw std::invalid_argument("Unknown operation type '" + record.type + "'");
}

vtkSlicerMeshSegmentationLogic::OptimisationResult vtkSlicerMeshSegmentationLogic::Smooth(
  meshseg::SmoothingMethod method, int iterations, const std::vector<int>& vertices)
{
  OperationRecord record;
  record.type = "smooth";
  record.smoothing = meshseg::SmoothingMethodName(method);
  record.iterations = iterations;
  record.vertices = vertices;
  int movedCount = 0;
  OptimisationResult result = this->Run(record, [&](meshseg::MeshTransaction& transaction, OperationRecord& r) {
    std::vector<Vec3> before;
    const std::vector<int> moved = this->Smoother.Smooth(transaction.Mesh(), method, iterations, vertices, &before);
    for (size_t i = 0; i < moved.size(); ++i)
      transaction.KeepBefore(moved[i], before[i]);
    movedCount = static_cast<int>(moved.size());
    r.label = std::string("Smooth (") + r.smoothing + ", " + std::to_string(iterations) +
      (iterations == 1 ? " iteration" : " iterations") +
      (vertices.empty() ? ")" : ", " + std::to_string(moved.size()) + " vertices)");
  });
  result.moved = result.label.empty() ? 0 : movedCount;
  return result;
}

vtkSlicerMeshSegmentationLogic::OptimisationResult vtkSlicerMeshSegmentationLogic::Subdivide(
  const std::vector<int>& faces, bool uniform)
{
  if (uniform && !faces.empty())
    throw std::invalid_argument("Subdivide: a uniform step takes no faces");
  OperationRecord record;
  record.type = "subdivide";
  record.faces = faces;
  record.uniform = uniform;
  const std::string label = uniform ? "Subdivide (sqrt(3), uniform)"
    : faces.empty() ? "Subdivide (sqrt(3), sharp edges)" : "Subdivide (sqrt(3), " + std::to_string(faces.size()) + " marked faces)";
  int steps = 0;
  OptimisationResult result = this->Run(record, [&](meshseg::MeshTransaction& transaction, OperationRecord& r) {
    auto changed = std::make_shared<SurfaceMesh>(transaction.Mesh());
    steps = uniform ? meshseg::SubdivideSqrt3Uniform(*changed).steps
      : faces.empty() ? meshseg::SubdivideSqrt3WholeMesh(*changed).steps
                      : meshseg::SubdivideSqrt3Adaptive(*changed, meshseg::EdgesOfFaces(*changed, faces)).steps;
    r.label = label + ": " + std::to_string(transaction.Mesh().n_faces()) + " -> " + std::to_string(changed->n_faces()) +
      " triangles";
    transaction.ReplaceMesh(std::move(changed));
  });
  result.steps = steps;
  return result;
}

vtkSlicerMeshSegmentationLogic::OptimisationResult vtkSlicerMeshSegmentationLogic::Decimate(double threshold)
{
  OperationRecord record;
  record.type = "decimate";
  record.threshold = threshold;
  int rounds = 0;
  OptimisationResult result = this->Run(record, [&](meshseg::MeshTransaction& transaction, OperationRecord& r) {
    auto changed = std::make_shared<SurfaceMesh>(transaction.Mesh());
    rounds = meshseg::DecimateMesh(*changed, threshold).rounds;
    r.label = Format("Decimate (threshold %g)", threshold) + ": " + std::to_string(transaction.Mesh().n_faces()) +
      " -> " + std::to_string(changed->n_faces()) + " triangles";
    transaction.ReplaceMesh(std::move(changed));
  });
  result.steps = rounds;
  return result;
}

vtkSlicerMeshSegmentationLogic::OptimisationResult vtkSlicerMeshSegmentationLogic::Interpolate(
  int vertex, const std::vector<int>& samplingVertices)
{
  OperationRecord record;
  record.type = "interpolate";
  record.vertex = vertex;
  record.vertices = samplingVertices;
  int moved = 0;
  OptimisationResult result = this->Run(record, [&](meshseg::MeshTransaction& transaction, OperationRecord& r) {
    const meshseg::InterpolationResult interpolation =
      meshseg::InterpolateVertex(transaction.Mesh(), vertex, samplingVertices, this->AreaFinder);
    for (size_t i = 0; i < interpolation.moved.size(); ++i)
      transaction.KeepBefore(interpolation.moved[i], interpolation.before[i]);
    moved = static_cast<int>(interpolation.moved.size());
    r.label = "Interpolate vertex " + std::to_string(vertex) + " from " + std::to_string(samplingVertices.size()) +
      " sampling vertices";
  });
  result.moved = moved;
  return result;
}

void vtkSlicerMeshSegmentationLogic::Restore(const meshseg::UndoStep& step, bool forward)
{
  if (step.IsGroup())
  {
    // Parts forward in order, backward in reverse; one scene batch.
    vtkMeshSegSceneBatch batch(this->Scene);
    if (forward)
      for (const meshseg::UndoStep& part : step.parts)
        this->Restore(part, true);
    else
      for (auto part = step.parts.rbegin(); part != step.parts.rend(); ++part)
        this->Restore(*part, false);
    return;
  }
  vtkMRMLMeshNode* mesh = this->Scene ? vtkMRMLMeshNode::SafeDownCast(this->Scene->GetNodeByID(step.meshID)) : nullptr;
  if (step.ChangesTopology())
    mesh->AdoptMesh(forward ? step.meshAfter : step.meshBefore); // their normals are up to date
  else
  {
    const auto& positions = forward ? step.after : step.before;
    SurfaceMesh& m = mesh->GetMutableMesh();
    for (size_t i = 0; i < step.vertices.size(); ++i)
      m.set_point(SurfaceMesh::VertexHandle(step.vertices[i]), positions[i]);
    this->VerticesMoved(mesh, step.vertices);
  }
  this->RememberVersion(mesh);
}

void vtkSlicerMeshSegmentationLogic::Undo()
{
  if (this->Drag)
    throw std::logic_error("Undo: a drag is in progress; end or cancel it first");
  if (!this->History.CanUndo())
    throw std::logic_error("Nothing to undo");
  this->CheckRestorable(this->History.LastStep());
  this->Restore(this->History.Undo(), false);
}

void vtkSlicerMeshSegmentationLogic::Redo()
{
  if (this->Drag)
    throw std::logic_error("Redo: a drag is in progress; end or cancel it first");
  if (!this->History.CanRedo())
    throw std::logic_error("Nothing to redo");
  this->CheckRestorable(this->History.NextStep());
  this->Restore(this->History.Redo(), true);
}

void vtkSlicerMeshSegmentationLogic::CheckRestorable(const meshseg::UndoStep& step) const
{
  if (step.IsGroup())
  {
    for (const meshseg::UndoStep& part : step.parts)
      this->CheckRestorable(part);
    return;
  }
  vtkMRMLMeshNode* mesh = this->Scene ? vtkMRMLMeshNode::SafeDownCast(this->Scene->GetNodeByID(step.meshID)) : nullptr;
  if (!mesh)
    throw std::logic_error("The mesh of '" + step.record.label + "' is no longer in the scene");
  if (mesh->IsLocked())
    throw std::logic_error("The mesh of '" + step.record.label + "' is in use (" + mesh->GetLockReason() + ")");
  this->CheckUnchangedOutside(mesh);
  if (!step.ChangesTopology())
    for (int v : step.vertices)
      if (v >= static_cast<int>(mesh->GetMesh().n_vertices()))
        throw std::logic_error("The mesh of '" + step.record.label + "' has changed its vertices since; it cannot be restored");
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
  this->Stage("edge detection");
  const meshseg::DetectedEdges detected = meshseg::DetectEdges(volume->GetImage(), result.box, settings,
                                                               [this](int, int) { this->Stage("edge detection"); });
  this->Stage("edge classification");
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

bool vtkSlicerMeshSegmentationLogic::EdgesNeedUpdate() const
{
  const vtkMRMLMeshNode* mesh = this->GetActiveMesh();
  if (!mesh || !this->GetActiveVolume())
    return false;
  const vtkMRMLEdgeMapNode* map = this->GetEdgeMap();
  return !map || meshseg::EdgesNeedRecompute(map->GetMeshExtent(), map->GetMeshCentre(), mesh->GetMesh());
}

bool vtkSlicerMeshSegmentationLogic::UpdateEdges()
{
  if (!this->EdgesNeedUpdate())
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

bool vtkSlicerMeshSegmentationLogic::RecomputeEdgesIfNeeded()
{
  return this->UpdatesEdgesItself && this->GetEdgeMap() && this->UpdateEdges();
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
