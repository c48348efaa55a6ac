#include "vtkSlicerMeshSegmentationLogic.h"
#include "vtkSlicerMeshSegmentationLogicInternal.h"

#include "MeshSegDeformationRecord.h"
#include "MeshSegDropStages.h"
#include "MeshSegFormat.h"
#include "MeshSegKernelSize.h"
#include "MeshSegLogicReplay.h"
#include "MeshSegOptimisationEdits.h"
#include "MeshSegSceneLoading.h"
#include "MeshSegTransforms.h"
#include "vtkMRMLEdgeMapNode.h"
#include "vtkMRMLMeshNode.h"
#include "vtkMRMLMeshSegVolumeNode.h"
#include "vtkMRMLVolumeSequenceNode.h"

#include <vtkObjectFactory.h>

#include <numeric>
#include <stdexcept>

vtkStandardNewMacro(vtkSlicerMeshSegmentationLogic);

using meshseg::EditSession;
using meshseg::OperationRecord;
using meshseg::SurfaceMesh;

// ---- the internal: active nodes, slices, the commit path ----

vtkSlicerMeshSegmentationLogic::vtkInternal::vtkInternal()
  : Session(this->IntersectionFinder,
            { [this](const char* stage) { this->Stage(stage); },
              [this](vtkMRMLMeshNode* mesh, const std::vector<int>& vertices) { this->Cutters.VerticesMoved(mesh, vertices); } })
{
}

vtkMRMLMeshNode* vtkSlicerMeshSegmentationLogic::vtkInternal::MeshNode(const std::string& id) const
{
  return this->Scene ? vtkMRMLMeshNode::SafeDownCast(this->Scene->GetNodeByID(id)) : nullptr;
}

vtkMRMLMeshNode* vtkSlicerMeshSegmentationLogic::vtkInternal::ActiveMesh() const { return this->MeshNode(this->ActiveMeshID); }

vtkMRMLMeshSegVolumeNode* vtkSlicerMeshSegmentationLogic::vtkInternal::ActiveVolume() const
{
  return this->Scene ? vtkMRMLMeshSegVolumeNode::SafeDownCast(this->Scene->GetNodeByID(this->ActiveVolumeID)) : nullptr;
}

vtkMRMLVolumeSequenceNode* vtkSlicerMeshSegmentationLogic::vtkInternal::ActiveSequence() const
{
  return this->Scene ? vtkMRMLVolumeSequenceNode::SafeDownCast(this->Scene->GetNodeByID(this->ActiveSequenceID)) : nullptr;
}

vtkMRMLMeshNode* vtkSlicerMeshSegmentationLogic::vtkInternal::RequireActiveMesh() const
{
  vtkMRMLMeshNode* mesh = this->ActiveMesh();
  if (!mesh || !this->ActiveVolume())
    throw std::logic_error("No active mesh: call SetActive(mesh, volume) first");
  return mesh;
}

vtkMRMLMeshNode* vtkSlicerMeshSegmentationLogic::vtkInternal::RequireEditableMesh(const char* what) const
{
  vtkMRMLMeshNode* mesh = this->RequireActiveMesh();
  if (this->Drag)
    throw std::logic_error(std::string(what) + " cannot start during a drag; end or cancel the drag first");
  if (mesh->IsLocked())
    throw std::logic_error(std::string(what) + ": the mesh is in use (" + mesh->GetLockReason() + ")");
  return mesh;
}

meshseg::SlicePlane vtkSlicerMeshSegmentationLogic::vtkInternal::PlaneOf(int axis, int index) const
{
  this->RequireActiveMesh();
  return meshseg::PlaneOfSlice(*this->ActiveVolume()->GetImage(), axis, index);
}

meshseg::DragPress vtkSlicerMeshSegmentationLogic::vtkInternal::Press(int axis, int index, const Vec3& press,
                                                                       const meshseg::DeformationSettings& settings)
{
  vtkMRMLMeshNode* mesh = this->RequireActiveMesh();
  const meshseg::SlicePlane plane = this->PlaneOf(axis, index);
  return meshseg::PressOnSlice(mesh->GetMesh(), *this->ActiveVolume()->GetImage(), plane,
                               this->Cutters.CutterFor(mesh, axis, plane), axis, index, press, settings, this->AreaFinder);
}

void vtkSlicerMeshSegmentationLogic::vtkInternal::Stage(const char* name) const
{
  if (this->StageCallback)
    this->StageCallback(name);
}

EditSession::Outcome vtkSlicerMeshSegmentationLogic::vtkInternal::Commit(EditSession::Edit edit, bool* edgesRecomputed)
{
  if (!edit.mesh)
    edit.mesh = this->RequireEditableMesh(meshseg::OperationName(edit.record.kind));
  if (this->ActiveSequence())
    edit.item = this->ActiveItem;
  const EditSession::Outcome outcome = this->Session.Commit(std::move(edit));
  const bool recomputed = outcome.committed && this->RecomputeEdgesIfNeeded();
  if (edgesRecomputed)
    *edgesRecomputed = recomputed;
  return outcome;
}

std::string vtkSlicerMeshSegmentationLogic::vtkInternal::Transform(const meshseg::MeshTransformation& transformation)
{
  EditSession::Edit edit;
  edit.record = transformation.record;
  edit.guarding = EditSession::Guarding::NotNeeded;
  edit.compute = [&](meshseg::MeshTransaction& transaction, OperationRecord&) {
    std::vector<int> all(transaction.Mesh().n_vertices());
    std::iota(all.begin(), all.end(), 0);
    transaction.WillMove(all);
    transformation.apply(transaction.Mesh()); // validates its numbers before it moves anything
  };
  return this->Commit(std::move(edit)).label;
}

void vtkSlicerMeshSegmentationLogic::vtkInternal::OnNodeRemoved(vtkObject*, unsigned long, void* node)
{
  if (auto* mesh = vtkMRMLMeshNode::SafeDownCast(static_cast<vtkObject*>(node)))
    this->Session.MeshRemoved(mesh->GetID());
}

// ---- scene and active nodes ----

vtkSlicerMeshSegmentationLogic::vtkSlicerMeshSegmentationLogic() : Internal(std::make_unique<vtkInternal>())
{
  this->Internal->Self = this;
}

vtkSlicerMeshSegmentationLogic::~vtkSlicerMeshSegmentationLogic()
{
  this->CancelDrag(); // the mesh outlives the logic: leave it as it was, and unlocked
  this->CancelTransform();
  if (this->Internal->Scene)
    this->Internal->Scene->RemoveObserver(this->Internal->RemovalObserver);
}

void vtkSlicerMeshSegmentationLogic::SetScene(vtkMeshSegScene* scene)
{
  this->CancelDrag();
  this->CancelTransform();
  vtkInternal& d = *this->Internal;
  if (d.Scene)
    d.Scene->RemoveObserver(d.RemovalObserver);
  d.Scene = scene;
  if (scene)
    d.RemovalObserver = scene->AddObserver(vtkMeshSegScene::NodeRemovedEvent, &d, &vtkInternal::OnNodeRemoved);
  d.ActiveMeshID.clear();
  d.ActiveVolumeID.clear();
  d.ActiveSequenceID.clear();
  d.ActiveItem = -1;
  d.Session.SetScene(scene);
  d.Cutters.Clear();
}

vtkMeshSegScene* vtkSlicerMeshSegmentationLogic::GetScene() const { return this->Internal->Scene; }

void vtkSlicerMeshSegmentationLogic::SetActive(vtkMRMLMeshNode* mesh, vtkMRMLMeshSegVolumeNode* volume)
{
  vtkInternal& d = *this->Internal;
  if (!d.Scene)
    throw std::logic_error("The logic has no scene");
  if (!mesh || mesh->GetScene() != d.Scene || !volume || volume->GetScene() != d.Scene)
    throw std::invalid_argument("SetActive: the mesh and the volume must be nodes of the logic's scene");
  if (d.Drag || d.LiveTransform)
    throw std::logic_error("SetActive: a drag is in progress");
  d.ActiveMeshID = mesh->GetID();
  d.ActiveVolumeID = volume->GetID();
  d.ActiveSequenceID.clear();
  d.ActiveItem = -1;
}

void vtkSlicerMeshSegmentationLogic::SetActive(vtkMRMLMeshNode* mesh, vtkMRMLVolumeSequenceNode* sequence, int item)
{
  if (!sequence || sequence->GetScene() != this->Internal->Scene)
    throw std::invalid_argument("SetActive: the sequence must be a node of the logic's scene");
  if (item < 0 || item >= sequence->GetNumberOfItems())
    throw std::out_of_range("SetActive: item " + std::to_string(item) + " is out of range (" +
                            std::to_string(sequence->GetNumberOfItems()) + " items)");
  this->SetActive(mesh, sequence->GetVolume(item)); // checks everything else before the sequence changes
  meshseg::AssignMeshToSequence(this->Internal->Scene, sequence, mesh, item);
  this->Internal->ActiveSequenceID = sequence->GetID();
  this->Internal->ActiveItem = item;
}

void vtkSlicerMeshSegmentationLogic::SetActiveVolume(vtkMRMLMeshSegVolumeNode* volume)
{
  vtkInternal& d = *this->Internal;
  if (!d.Scene)
    throw std::logic_error("The logic has no scene");
  if (!volume || volume->GetScene() != d.Scene)
    throw std::invalid_argument("SetActiveVolume: the volume must be a node of the logic's scene");
  if (d.Drag || d.LiveTransform)
    throw std::logic_error("SetActiveVolume: a drag is in progress");
  d.ActiveMeshID.clear();
  d.ActiveVolumeID = volume->GetID();
  d.ActiveSequenceID.clear();
  d.ActiveItem = -1;
}

vtkMRMLVolumeSequenceNode* vtkSlicerMeshSegmentationLogic::GetActiveSequence() const { return this->Internal->ActiveSequence(); }
vtkMRMLMeshNode* vtkSlicerMeshSegmentationLogic::GetActiveMesh() const { return this->Internal->ActiveMesh(); }
vtkMRMLMeshSegVolumeNode* vtkSlicerMeshSegmentationLogic::GetActiveVolume() const { return this->Internal->ActiveVolume(); }
int vtkSlicerMeshSegmentationLogic::GetActiveItem() const { return this->Internal->ActiveItem; }

meshseg::SliceCut vtkSlicerMeshSegmentationLogic::CutSlice(int axis, int index)
{
  const meshseg::SlicePlane plane = this->Internal->PlaneOf(axis, index);
  return this->Internal->Cutters.CutterFor(this->Internal->RequireActiveMesh(), axis, plane).Cut(plane.offset);
}

// ---- drags (sec. 5.4.3) ----

void vtkSlicerMeshSegmentationLogic::BeginDrag(int axis, int index, const Vec3& press,
                                               const meshseg::DeformationSettings& settings)
{
  vtkInternal& d = *this->Internal;
  if (d.Drag)
    throw std::logic_error("BeginDrag: a drag is already in progress");
  meshseg::CheckDragArguments(settings, press);
  vtkMRMLMeshNode* mesh = d.RequireEditableMesh("A drag");
  auto drag = std::make_unique<vtkInternal::DragState>();
  drag->meshID = mesh->GetID();
  drag->axis = axis;
  drag->index = index;
  drag->press = d.Press(axis, index, press, settings);
  drag->release = drag->press.frame.centre;
  d.Session.ForgetIfChangedOutside(mesh);
  drag->transaction = std::make_unique<meshseg::MeshTransaction>(mesh->GetMutableMesh());
  drag->transaction->WillMove(drag->press.frame.vertices);
  d.PatchBuilder.Build(mesh->GetMesh(), drag->press.frame.vertices, drag->patch);
  mesh->Lock("a drag in progress");
  d.Drag = std::move(drag);
}

vtkSlicerMeshSegmentationLogic::AreaPreview vtkSlicerMeshSegmentationLogic::PreviewDragArea(
  int axis, int index, const Vec3& press, const meshseg::DeformationSettings& settings)
{
  vtkInternal& d = *this->Internal;
  meshseg::CheckDragArguments(settings, press);
  const meshseg::DeformationFrame frame = d.Press(axis, index, press, settings).frame; // as the drag will find it
  return { frame.centre, frame.vertices };
}

int vtkSlicerMeshSegmentationLogic::UpdateDrag(const Vec3& release)
{
  const int moved = this->Internal->MoveDrag(release);
  this->Internal->Cutters.VerticesMoved(this->Internal->MeshNode(this->Internal->Drag->meshID), this->Internal->Drag->patch);
  return moved;
}

int vtkSlicerMeshSegmentationLogic::vtkInternal::MoveDrag(const Vec3& release)
{
  if (!this->Drag)
    throw std::logic_error("UpdateDrag: no drag in progress");
  const Vec3 vector = meshseg::DropVector(this->Drag->press, release, this->Drag->release);
  return meshseg::ApplyDeformation(this->Drag->press.frame, vector, this->MeshNode(this->Drag->meshID)->GetMutableMesh());
}

const std::vector<int>& vtkSlicerMeshSegmentationLogic::GetDragArea() const
{
  if (!this->Internal->Drag)
    throw std::logic_error("GetDragArea: no drag in progress");
  return this->Internal->Drag->press.frame.vertices;
}

bool vtkSlicerMeshSegmentationLogic::IsDragging() const { return this->Internal->Drag != nullptr; }

vtkSlicerMeshSegmentationLogic::DeformResult vtkSlicerMeshSegmentationLogic::EndDrag()
{
  vtkInternal& d = *this->Internal;
  if (!d.Drag)
    throw std::logic_error("EndDrag: no drag in progress");
  std::unique_ptr<vtkInternal::DragState> drag = std::move(d.Drag);
  vtkMRMLMeshNode* mesh = d.MeshNode(drag->meshID);
  mesh->Unlock();
  meshseg::DeformationFrame& frame = drag->press.frame;
  DeformResult result;
  result.centre = frame.centre;
  result.kernelSize = frame.settings.kernelSize;
  result.moved = meshseg::MovedSincePress(mesh->GetMesh(), frame);
  if (result.moved == 0)
  {
    d.Session.RememberVersion(mesh);
    return result; // nothing moved: not an operation
  }
  // The drop's stages (MeshSegDropStages.h) and the one commit path.
  EditSession::Edit edit;
  edit.mesh = mesh;
  edit.begun = std::move(drag->transaction);
  edit.guarding = EditSession::Guarding::ByTheStages;
  edit.compute = [&](meshseg::MeshTransaction& transaction, OperationRecord& record) {
    const meshseg::DropContext context{
      d.IntersectionFinder, d.Smoother, d.Session.GetGuard(), [&d](const char* stage) { d.Stage(stage); },
      [mesh](const std::vector<int>& moved) { mesh->UpdateNormals(moved); },
      [this, &d] {
        if (!this->GetEdgeMap())
        {
          d.Stage("edge detection");
          this->DetectEdges(d.EdgeSettings);
        }
        return meshseg::EdgeSource{ &this->GetEdgeMap()->GetEdges(), this->GetActiveVolume()->GetImage() };
      } };
    const meshseg::DropStagesResult stages =
      meshseg::RunDropStages(mesh->GetMutableMesh(), transaction, frame, drag->release - frame.centre, context);
    result.snapped = stages.snapped;
    result.smoothingPasses = stages.smoothingPasses;
    result.refinementSplits = stages.refinementSplits;
    result.selfIntersectionsPrevented = stages.selfIntersectionsPrevented;
    result.scaledTo = stages.scaledTo;
    const auto direction = d.ActiveVolume()->GetDirection();
    record = meshseg::DragRecord(drag->axis, drag->index, { direction[0][drag->axis], direction[1][drag->axis], direction[2][drag->axis] },
                                 drag->press.press, drag->release, frame, stages.gradientDirection);
  };
  const EditSession::Outcome outcome = d.Commit(std::move(edit), &result.edgesRecomputed);
  result.label = outcome.label;
  if (!outcome.committed) // the guard took the whole drag back and nothing else moved
    result.moved = 0;
  return result;
}

void vtkSlicerMeshSegmentationLogic::CancelDrag()
{
  vtkInternal& d = *this->Internal;
  if (!d.Drag)
    return;
  std::unique_ptr<vtkInternal::DragState> drag = std::move(d.Drag);
  vtkMRMLMeshNode* mesh = d.MeshNode(drag->meshID);
  mesh->Unlock();
  drag->transaction->Rollback();
  if (drag->transaction->Moved() == drag->patch.movedVertices) // nothing but the area moved
    d.Cutters.VerticesMoved(mesh, drag->patch);
  else
    d.Cutters.VerticesMoved(mesh, drag->transaction->Moved());
  d.Session.RememberVersion(mesh);
}

double vtkSlicerMeshSegmentationLogic::AutoKernelSize(std::optional<double> dragLength) const
{
  return meshseg::AutoKernelSize(this->Internal->RequireActiveMesh()->GetMesh(), dragLength);
}

vtkSlicerMeshSegmentationLogic::DeformResult vtkSlicerMeshSegmentationLogic::Deform(
  int axis, int index, const Vec3& press, const Vec3& release, const meshseg::DeformationSettings& settings)
{
  if (!meshseg::IsFinite(release))
    throw std::invalid_argument("The release position must be finite");
  this->BeginDrag(axis, index, press, settings);
  try
  {
    this->Internal->MoveDrag(release); // nothing shows the drag in between: the drop's commit tells the node and the cutters
  }
  catch (...)
  {
    this->CancelDrag();
    throw;
  }
  return this->EndDrag();
}

// ---- transformations (sec. 4.7, 5.4.2) ----

std::string vtkSlicerMeshSegmentationLogic::Translate(const Vec3& vector)
{
  return this->Internal->Transform(meshseg::Translation(vector));
}

std::string vtkSlicerMeshSegmentationLogic::Rotate(const Vec3& axis, double angleDegrees, const std::optional<Vec3>& centre)
{
  const Vec3 about = centre ? *centre : meshseg::MeshCentre(this->Internal->RequireActiveMesh()->GetMesh());
  return this->Internal->Transform(meshseg::Rotation(axis, angleDegrees, about));
}

std::string vtkSlicerMeshSegmentationLogic::Scale(double factor, const std::optional<Vec3>& centre)
{
  const Vec3 about = centre ? *centre : meshseg::MeshCentre(this->Internal->RequireActiveMesh()->GetMesh());
  return this->Internal->Transform(meshseg::Scaling(factor, about));
}

std::string vtkSlicerMeshSegmentationLogic::TransformFromMouse(const std::string& mode, const Vec3& press,
                                                               const Vec3& current, const Vec3& viewNormal)
{
  const SurfaceMesh& mesh = this->Internal->RequireActiveMesh()->GetMesh();
  if (!meshseg::IsFinite(press) || !meshseg::IsFinite(current))
    throw std::invalid_argument("The mouse positions must be finite");
  return this->Internal->Transform(meshseg::TransformationFromMouse(mode, meshseg::MeshCentre(mesh),
                                                                    meshseg::MeshExtent(mesh), press, current, viewNormal));
}

void vtkSlicerMeshSegmentationLogic::BeginTransform(const std::string& mode, const Vec3& press, const Vec3& viewNormal)
{
  vtkInternal& d = *this->Internal;
  if (d.LiveTransform)
    throw std::logic_error("BeginTransform: a transformation is already in progress");
  d.LiveTransform =
    std::make_unique<meshseg::LiveTransform>(d.RequireEditableMesh("A transformation"), mode, press, viewNormal);
}

void vtkSlicerMeshSegmentationLogic::UpdateTransform(const Vec3& current)
{
  vtkInternal& d = *this->Internal;
  if (!d.LiveTransform)
    throw std::logic_error("UpdateTransform: no transformation in progress");
  d.LiveTransform->Update(current);
  d.Session.RememberVersion(d.LiveTransform->Mesh());
}

std::string vtkSlicerMeshSegmentationLogic::EndTransform()
{
  vtkInternal& d = *this->Internal;
  if (!d.LiveTransform)
    throw std::logic_error("EndTransform: no transformation in progress");
  const meshseg::LiveTransform live = *d.LiveTransform;
  this->CancelTransform(); // back to the press state, unlocked; then one commit from there
  if (live.Current() == live.Press())
    return std::string();
  return this->TransformFromMouse(live.Mode(), live.Press(), live.Current(), live.ViewNormal());
}

void vtkSlicerMeshSegmentationLogic::CancelTransform()
{
  vtkInternal& d = *this->Internal;
  if (!d.LiveTransform)
    return;
  std::unique_ptr<meshseg::LiveTransform> live = std::move(d.LiveTransform);
  live->Cancel();
  d.Session.RememberVersion(live->Mesh());
}

bool vtkSlicerMeshSegmentationLogic::IsTransforming() const { return this->Internal->LiveTransform != nullptr; }

// ---- replay and optimisation (sec. 4.9 to 4.12) ----

std::string vtkSlicerMeshSegmentationLogic::ApplyRecorded(const OperationRecord& record)
{
  meshseg::LogicReplay target(*this);
  try
  {
    return meshseg::ReplayOperation(record, target);
  }
  catch (const std::bad_optional_access&)
  {
    throw std::invalid_argument(std::string("The recorded ") + meshseg::OperationName(record.kind) +
                                " lacks its positions or vector");
  }
}

vtkSlicerMeshSegmentationLogic::OptimisationResult vtkSlicerMeshSegmentationLogic::vtkInternal::Optimise(
  OperationRecord record, const std::function<meshseg::OptimisationEdit(meshseg::MeshTransaction&)>& optimise)
{
  EditSession::Edit edit;
  edit.record = std::move(record);
  meshseg::OptimisationEdit done;
  edit.compute = [&](meshseg::MeshTransaction& transaction, OperationRecord& r) {
    done = optimise(transaction);
    r.label = done.label;
  };
  const EditSession::Outcome outcome = this->Commit(std::move(edit));
  OptimisationResult result;
  result.label = outcome.label;
  result.verticesBefore = outcome.verticesBefore;
  result.verticesAfter = outcome.verticesAfter;
  result.facesBefore = outcome.facesBefore;
  result.facesAfter = outcome.facesAfter;
  result.selfIntersectionsPrevented = outcome.selfIntersectionsPrevented;
  result.scaledTo = outcome.scaledTo;
  result.moved = done.moved;
  result.steps = done.steps;
  return result;
}

vtkSlicerMeshSegmentationLogic::OptimisationResult vtkSlicerMeshSegmentationLogic::Smooth(
  meshseg::SmoothingMethod method, int iterations, const std::vector<int>& vertices)
{
  OptimisationResult result = this->Internal->Optimise(meshseg::SmoothRecord(method, iterations, vertices), [&](meshseg::MeshTransaction& transaction) {
    return meshseg::SmoothEdit(transaction, this->Internal->Smoother, method, iterations, vertices);
  });
  if (result.label.empty())
    result.moved = 0;
  return result;
}

vtkSlicerMeshSegmentationLogic::OptimisationResult vtkSlicerMeshSegmentationLogic::Subdivide(
  const std::vector<int>& faces, bool uniform)
{
  if (uniform && !faces.empty())
    throw std::invalid_argument("Subdivide: a uniform step takes no faces");
  return this->Internal->Optimise(
    meshseg::SubdivideRecord(faces, uniform), [&](meshseg::MeshTransaction& transaction) { return meshseg::SubdivideEdit(transaction, faces, uniform); });
}

vtkSlicerMeshSegmentationLogic::OptimisationResult vtkSlicerMeshSegmentationLogic::Decimate(double threshold)
{
  return this->Internal->Optimise(
    meshseg::DecimateRecord(threshold), [&](meshseg::MeshTransaction& transaction) { return meshseg::DecimateEdit(transaction, threshold); });
}

vtkSlicerMeshSegmentationLogic::OptimisationResult vtkSlicerMeshSegmentationLogic::Interpolate(
  int vertex, const std::vector<int>& samplingVertices)
{
  return this->Internal->Optimise(meshseg::InterpolateRecord(vertex, samplingVertices), [&](meshseg::MeshTransaction& transaction) {
    return meshseg::InterpolateEdit(transaction, this->Internal->AreaFinder, vertex, samplingVertices);
  });
}

std::string vtkSlicerMeshSegmentationLogic::SetMeshFromLabelmap(vtkMRMLMeshSegVolumeNode* labelmap, double label,
                                                                const meshseg::LabelmapSurfaceSettings& settings)
{
  if (!labelmap || !labelmap->GetImage())
    throw std::invalid_argument("SetMeshFromLabelmap: no labelmap given");
  EditSession::Edit edit;
  edit.record.kind = meshseg::OperationKind::MeshFromLabelmap;
  edit.guarding = EditSession::Guarding::NotNeeded; // LabelmapToMesh hands back no self-intersection
  edit.compute = [&](meshseg::MeshTransaction& transaction, OperationRecord& record) {
    meshseg::LabelmapSurface surface = meshseg::LabelmapToMesh(*labelmap->GetImage(), label, settings);
    record.label = "Mesh from label " + meshseg::Format("%g", label) + " of " + labelmap->GetName() + " (" +
                   std::to_string(surface.mesh.n_faces()) + " triangles)";
    transaction.ReplaceMesh(std::make_shared<SurfaceMesh>(std::move(surface.mesh)));
  };
  return this->Internal->Commit(std::move(edit)).label;
}

// ---- undo, recording, settings ----

void vtkSlicerMeshSegmentationLogic::Undo()
{
  if (this->Internal->Drag)
    throw std::logic_error("Undo: a drag is in progress; end or cancel it first");
  this->Internal->Session.Undo();
}

void vtkSlicerMeshSegmentationLogic::Redo()
{
  if (this->Internal->Drag)
    throw std::logic_error("Redo: a drag is in progress; end or cancel it first");
  this->Internal->Session.Redo();
}

bool vtkSlicerMeshSegmentationLogic::CanUndo() const { return this->Internal->Session.History().CanUndo(); }
bool vtkSlicerMeshSegmentationLogic::CanRedo() const { return this->Internal->Session.History().CanRedo(); }
std::vector<std::string> vtkSlicerMeshSegmentationLogic::GetHistoryLabels() const { return this->Internal->Session.History().Labels(); }
std::vector<std::string> vtkSlicerMeshSegmentationLogic::GetRedoLabels() const { return this->Internal->Session.History().RedoLabels(); }
meshseg::UndoHistory& vtkSlicerMeshSegmentationLogic::GetUndoHistory() { return this->Internal->Session.History(); }
void vtkSlicerMeshSegmentationLogic::StartRecording() { this->Internal->Session.StartRecording(); }
std::vector<OperationRecord> vtkSlicerMeshSegmentationLogic::StopRecording() { return this->Internal->Session.StopRecording(); }
bool vtkSlicerMeshSegmentationLogic::IsRecording() const { return this->Internal->Session.IsRecording(); }
void vtkSlicerMeshSegmentationLogic::SetSelfIntersectionGuard(bool on) { this->Internal->Session.SetGuard(on); }
bool vtkSlicerMeshSegmentationLogic::GetSelfIntersectionGuard() const { return this->Internal->Session.GetGuard(); }

void vtkSlicerMeshSegmentationLogic::SetStageCallback(std::function<void(const std::string&)> callback)
{
  this->Internal->StageCallback = std::move(callback);
}
