#include "MeshSegItemEditor.h"

#include "MeshSegDeformationRecord.h"
#include "MeshSegDropStages.h"
#include "MeshSegEdgeBox.h"
#include "MeshSegErrors.h"
#include "MeshSegMeshTransaction.h"
#include "MeshSegOptimisationEdits.h"
#include "MeshSegOutlineEdit.h"
#include "MeshSegSliceDrag.h"
#include "MeshSegTransforms.h"

#include <cmath>
#include <numeric>
#include <stdexcept>

namespace meshseg {

namespace {

bool IndicesExist(const std::vector<int>& indices, size_t count)
{
  for (int i : indices)
    if (i < 0 || static_cast<size_t>(i) >= count)
      return false;
  return true;
}

constexpr const char* MissingNumbers = "its vertex or face numbers do not exist in this mesh";

} // namespace

/// The slice cutter of one axis, kept while the topology and the slice geometry stay the same and
/// told the moved vertices (as the logic's cutter cache, MeshSegCutterCache.h).
struct ItemEditor::AxisCutter
{
  Vec3 normal;
  double binWidth = 0.0;
  unsigned long topology = 0;
  std::unique_ptr<SliceCutter> cutter;
};

ItemEditor::ItemEditor(const SurfaceMesh& mesh, const FloatImage3& image, std::optional<MeshEdges> edges,
                       const EdgeDetectionSettings& edgeSettings, const std::atomic<bool>& cancel)
  : Current(std::make_shared<SurfaceMesh>(mesh)), Image(image), ItemEdges(std::move(edges)), EdgeSettings(edgeSettings),
    Cancel(cancel)
{
  ValidateEdgeDetectionSettings(edgeSettings);
}

ItemEditor::~ItemEditor() = default;

void ItemEditor::Stage(const char*) const
{
  if (this->Cancel)
    throw OperationCancelled();
}

SliceCutter& ItemEditor::CutterFor(int axis, const SlicePlane& plane)
{
  std::unique_ptr<AxisCutter>& entry = this->Cutters[axis];
  if (!entry || entry->topology != this->Topology || entry->normal != plane.normal || entry->binWidth != plane.binWidth)
  {
    entry = std::make_unique<AxisCutter>();
    entry->normal = plane.normal;
    entry->binWidth = plane.binWidth;
    entry->topology = this->Topology;
    entry->cutter = std::make_unique<SliceCutter>(*this->Current, plane.normal, plane.binWidth);
  }
  return *entry->cutter;
}

void ItemEditor::VerticesMoved(const std::vector<int>& vertices)
{
  this->Normals.Update(*this->Current, vertices);
  for (auto& entry : this->Cutters)
    if (entry && entry->topology == this->Topology)
      entry->cutter->VerticesMoved(vertices);
}

std::string ItemEditor::Run(OperationRecord record, const std::function<void(MeshTransaction&, OperationRecord&)>& compute,
                            Guarding guarding, std::unique_ptr<MeshTransaction> begun)
{
  const bool shown = begun != nullptr; // a drag moved the area already
  if (!shown)
    begun = std::make_unique<MeshTransaction>(*this->Current);
  MeshTransaction& transaction = *begun;
  auto rollback = [&] {
    transaction.Rollback();
    if (shown)
      this->VerticesMoved(transaction.Moved());
    else
      this->Normals.Update(*this->Current, transaction.Moved());
  };
  EditOutcome outcome;
  try
  {
    outcome = ComputeGuardVerify(transaction, record, compute, guarding, !shown, true, this->Finder,
                                 [this](const char* stage) { this->Stage(stage); });
    if (!outcome.committed)
    {
      rollback();
      return std::string();
    }
    if (transaction.ChangesTopology())
    {
      *this->Current = transaction.Result();
      ++this->Topology;
    }
    else
      this->VerticesMoved(transaction.Moved());
  }
  catch (...)
  {
    rollback();
    throw;
  }
  // Sec. 4.15.1: the edges recomputed when the mesh outgrew the box they were found in.
  if (this->ItemEdges && EdgesNeedRecompute(this->ItemEdges->meshExtent, this->ItemEdges->meshCentre, *this->Current))
    try
    {
      this->DetectItemEdges();
    }
    catch (const std::invalid_argument&)
    {
      // the mesh left the image: keep the edges it had; Sticky Edges finds none there
    }
  return outcome.label;
}

void ItemEditor::DetectItemEdges()
{
  ValidateEdgeDetectionSettings(this->EdgeSettings);
  this->ItemEdges = DetectMeshEdges(this->Image, *this->Current, this->EdgeSettings,
                                    [this](const char* stage) { this->Stage(stage); });
  this->EdgesDetected = true;
}

const MeshEdges& ItemEditor::EdgesForStickyEdges()
{
  if (!this->ItemEdges)
  {
    this->Stage("edge detection");
    this->DetectItemEdges();
  }
  return *this->ItemEdges;
}

std::string ItemEditor::Drag(int axis, int index, const Vec3& press, const Vec3& release, const DeformationSettings& settings)
{
  // The press, the one move and the drop of the logic's Deform (vtkSlicerMeshSegmentationLogic).
  if (!IsFinite(release))
    throw std::invalid_argument("The release position must be finite");
  CheckDragArguments(settings, press);
  SurfaceMesh& mesh = *this->Current;
  const SlicePlane plane = PlaneOfSlice(this->Image, axis, index);
  DragPress drag = PressOnSlice(mesh, this->Image, plane, this->CutterFor(axis, plane), axis, index, press, settings,
                                this->AreaFinder);
  auto transaction = std::make_unique<MeshTransaction>(mesh);
  transaction->WillMove(drag.frame.vertices);
  Vec3 dropped;
  try
  {
    ApplyDeformation(drag.frame, DropVector(drag, release, dropped), mesh);
  }
  catch (...)
  {
    transaction->Rollback();
    this->VerticesMoved(transaction->Moved());
    throw;
  }
  DeformationFrame& frame = drag.frame;
  if (MovedSincePress(mesh, frame) == 0)
    return std::string(); // nothing moved: not an operation
  OperationRecord record;
  record.kind = OperationKind::Deform;
  const DropContext context{ this->Finder,
                             this->Smoother,
                             true,
                             [this](const char* stage) { this->Stage(stage); },
                             [this](const std::vector<int>& vertices) { this->Normals.Update(*this->Current, vertices); },
                             [this] {
                               const MeshEdges& edges = this->EdgesForStickyEdges();
                               return EdgeSource{ &edges.voxels, &this->Image };
                             } };
  return this->Run(
    record,
    [&](MeshTransaction& t, OperationRecord& r) {
      RunDropStages(mesh, t, frame, dropped - frame.centre, context);
      r.label = "Deform";
    },
    Guarding::ByTheStages, std::move(transaction));
}

std::string ItemEditor::Deform(const OperationRecord& op)
{
  if (!op.release || !(op.press || op.center) || op.sliceAxis < 0)
    throw std::invalid_argument("the record has no slice, press or release");
  // The centre: the point of this item's cut closest to the recorded centre.
  const Vec3 recordedCentre = VecOf(op.center ? *op.center : *op.press);
  const SlicePlane plane = PlaneOfSlice(this->Image, op.sliceAxis, op.sliceIndex);
  const SliceCut cut = this->CutterFor(op.sliceAxis, plane).Cut(plane.offset);
  const int nearest = cut.FindNearest(recordedCentre);
  if (nearest < 0)
    throw std::invalid_argument("the mesh does not cross the recorded slice");
  const Vec3 centre = cut.points[static_cast<size_t>(nearest)].position;
  const Vec3 vector = VecOf(*op.release) - recordedCentre;
  return this->Drag(op.sliceAxis, op.sliceIndex, centre, centre + vector, DeformationSettingsOf(op));
}

std::string ItemEditor::Transform(const MeshTransformation& transformation)
{
  return this->Run(
    transformation.record,
    [&](MeshTransaction& transaction, OperationRecord&) {
      std::vector<int> all(transaction.Mesh().n_vertices());
      std::iota(all.begin(), all.end(), 0);
      transaction.WillMove(all);
      transformation.apply(transaction.Mesh());
    },
    Guarding::NotNeeded);
}

std::string ItemEditor::Translate(const Point& vector) { return this->Transform(Translation(VecOf(vector))); }

std::string ItemEditor::Rotate(const Point& axis, double angleDegrees, const std::optional<Point>&)
{
  return this->Transform(Rotation(VecOf(axis), angleDegrees, MeshCentre(*this->Current)));
}

std::string ItemEditor::Scale(double factor, const std::optional<Point>&)
{
  return this->Transform(Scaling(factor, MeshCentre(*this->Current)));
}

void ItemEditor::RequireVertices(const std::vector<int>& vertices) const
{
  if (!IndicesExist(vertices, this->Current->n_vertices()))
    throw std::invalid_argument(MissingNumbers);
}

std::string ItemEditor::Smooth(const std::string& method, int iterations, const std::vector<int>& vertices)
{
  this->RequireVertices(vertices);
  const SmoothingMethod smoothing = SmoothingMethodFromName(method);
  return this->Run(
    SmoothRecord(smoothing, iterations, vertices),
    [&](MeshTransaction& t, OperationRecord& r) { r.label = SmoothEdit(t, this->Smoother, smoothing, iterations, vertices).label; },
    Guarding::MovedVertices);
}

std::string ItemEditor::Subdivide(const std::vector<int>& faces, bool uniform)
{
  if (!IndicesExist(faces, this->Current->n_faces()))
    throw std::invalid_argument(MissingNumbers);
  if (uniform && !faces.empty())
    throw std::invalid_argument("Subdivide: a uniform step takes no faces");
  return this->Run(
    SubdivideRecord(faces, uniform), [&](MeshTransaction& t, OperationRecord& r) { r.label = SubdivideEdit(t, faces, uniform).label; },
    Guarding::MovedVertices);
}

std::string ItemEditor::Decimate(double threshold)
{
  return this->Run(
    DecimateRecord(threshold), [&](MeshTransaction& t, OperationRecord& r) { r.label = DecimateEdit(t, threshold).label; },
    Guarding::MovedVertices);
}

std::string ItemEditor::Interpolate(int vertex, const std::vector<int>& samplingVertices)
{
  this->RequireVertices(samplingVertices);
  this->RequireVertices({ vertex });
  return this->Run(
    InterpolateRecord(vertex, samplingVertices),
    [&](MeshTransaction& t, OperationRecord& r) {
      r.label = InterpolateEdit(t, this->AreaFinder, vertex, samplingVertices).label;
    },
    Guarding::MovedVertices);
}

std::string ItemEditor::DeformToOutline(const OperationRecord& op)
{
  // The same outline on the item's own cut of the recorded slice (MeshSegOutlineEdit.h).
  const SlicePlane plane = PlaneOfSlice(this->Image, op.sliceAxis, op.sliceIndex);
  const SliceCut cut = this->CutterFor(op.sliceAxis, plane).Cut(plane.offset);
  return this->Run(
    op, [&](MeshTransaction& t, OperationRecord& r) { OutlineEdit(t, cut, plane, r, this->AreaFinder); },
    Guarding::MovedVertices);
}

} // namespace meshseg
