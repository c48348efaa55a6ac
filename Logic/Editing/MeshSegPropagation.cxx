#include "MeshSegPropagation.h"

#include "MeshSegDeformationRecord.h"
#include "MeshSegErrors.h"
#include "MeshSegLogicReplay.h"
#include "MeshSegSceneLoading.h"
#include "MeshSegTransforms.h"
#include "vtkMRMLEdgeMapNode.h"
#include "vtkMRMLMeshNode.h"
#include "vtkMRMLMeshSegVolumeNode.h"
#include "vtkMeshSegScene.h"
#include "vtkSlicerMeshSegmentationLogic.h"

#include <itkImage.h>
#include <vtkNew.h>

#include <cmath>

namespace meshseg {

double DefaultPropagationSigma(int items)
{
  return std::max(1, items) / 3.0;
}

double PropagationWeight(int itemDistance, double sigma)
{
  if (!(sigma > 0.0) || !std::isfinite(sigma))
    throw std::invalid_argument("The propagation sigma must be positive, got " + std::to_string(sigma));
  const double n = static_cast<double>(itemDistance);
  return std::exp(-n * n / (2.0 * sigma * sigma));
}

int RecordedItemOf(const std::vector<OperationRecord>& operations, const std::array<size_t, 3>& dimensions, int items,
                   int activeItem)
{
  int recordedItem = activeItem;
  for (size_t i = 0; i < operations.size(); ++i)
  {
    const OperationRecord& op = operations[i];
    try
    {
      ValidateOperation(op);
    }
    catch (const std::invalid_argument& error)
    {
      throw std::invalid_argument("Propagate: operation " + std::to_string(i) + ": " + error.what());
    }
    // The items share one geometry: a slice beyond it is wrong for every item.
    if (op.kind == OperationKind::Deform && static_cast<size_t>(op.sliceIndex) >= dimensions[static_cast<size_t>(op.sliceAxis)])
      throw std::invalid_argument("Propagate: operation " + std::to_string(i) + " drags in slice " +
                                  std::to_string(op.sliceIndex) + " of axis " + std::to_string(op.sliceAxis) +
                                  ", beyond the volumes");
    if (op.item >= 0)
      recordedItem = op.item;
  }
  if (recordedItem < 0 || recordedItem >= items)
    throw std::out_of_range("Propagate: the operations were recorded on item " + std::to_string(recordedItem) +
                            ", which this data set does not have");
  return recordedItem;
}

namespace {

bool IndicesExist(const std::vector<int>& indices, size_t count)
{
  for (int i : indices)
    if (i < 0 || static_cast<size_t>(i) >= count)
      return false;
  return true;
}

Vec3 ToVec(const OperationRecord::Point& p) { return Vec3(p[0], p[1], p[2]); }

/// A copy of an edge map node, for the private scene.
vtkSmartPointer<vtkMRMLEdgeMapNode> CopyEdges(const vtkMRMLEdgeMapNode* edges)
{
  auto copy = vtkSmartPointer<vtkMRMLEdgeMapNode>::New();
  copy->SetName(edges->GetName());
  copy->SetEdges(edges->GetEdges(), edges->GetGeometry(), edges->GetBox());
  copy->SetMeshReference(edges->GetMeshExtent(), edges->GetMeshCentre());
  copy->SetDescription(edges->GetDescription());
  return copy;
}

/// The replay on one item (sec. 4.14, alg. 4.17): a deformation from the point of the item's own
/// cut nearest to the recorded centre, a rotation or scaling about the item's own mesh centre, an
/// optimisation only where its vertex and face numbers exist in the item's mesh. What cannot be
/// applied on this item throws, and the caller skips it.
class ItemReplay final : public LogicReplay
{
public:
  ItemReplay(vtkSlicerMeshSegmentationLogic& logic, vtkMRMLMeshNode& mesh) : LogicReplay(logic), Mesh(mesh) {}

  std::string Deform(const OperationRecord& op) override
  {
    if (!op.release || !(op.press || op.center) || op.sliceAxis < 0)
      throw std::invalid_argument("the record has no slice, press or release");
    const Vec3 recordedCentre = ToVec(op.center ? *op.center : *op.press);
    const SliceCut cut = this->Logic.CutSlice(op.sliceAxis, op.sliceIndex);
    const int nearest = cut.FindNearest(recordedCentre);
    if (nearest < 0)
      throw std::invalid_argument("the mesh does not cross the recorded slice");
    const Vec3 centre = cut.points[static_cast<size_t>(nearest)].position;
    const Vec3 vector = ToVec(*op.release) - recordedCentre;
    return this->Logic.Deform(op.sliceAxis, op.sliceIndex, centre, centre + vector, DeformationSettingsOf(op)).label;
  }
  std::string Rotate(const Point& axis, double angleDegrees, const std::optional<Point>&) override
  {
    return this->LogicReplay::Rotate(axis, angleDegrees, this->OwnCentre());
  }
  std::string Scale(double factor, const std::optional<Point>&) override
  {
    return this->LogicReplay::Scale(factor, this->OwnCentre());
  }
  std::string Smooth(const std::string& method, int iterations, const std::vector<int>& vertices) override
  {
    this->RequireVertices(vertices);
    return this->LogicReplay::Smooth(method, iterations, vertices);
  }
  std::string Subdivide(const std::vector<int>& faces, bool uniform) override
  {
    if (!IndicesExist(faces, this->Mesh.GetMesh().n_faces()))
      throw std::invalid_argument(Missing);
    return this->LogicReplay::Subdivide(faces, uniform);
  }
  std::string Interpolate(int vertex, const std::vector<int>& samplingVertices) override
  {
    this->RequireVertices(samplingVertices);
    this->RequireVertices({ vertex });
    return this->LogicReplay::Interpolate(vertex, samplingVertices);
  }

private:
  static constexpr const char* Missing = "its vertex or face numbers do not exist in this mesh";
  void RequireVertices(const std::vector<int>& vertices) const
  {
    if (!IndicesExist(vertices, this->Mesh.GetMesh().n_vertices()))
      throw std::invalid_argument(Missing);
  }
  Point OwnCentre() const
  {
    const Vec3 c = MeshCentre(this->Mesh.GetMesh());
    return { c[0], c[1], c[2] };
  }
  vtkMRMLMeshNode& Mesh;
};

} // namespace

PropagationOutcome PropagateToItem(const PropagationTarget& target, const std::vector<OperationRecord>& operations,
                                   int recordedItem, bool weight, double sigma,
                                   const EdgeDetectionSettings& edgeSettings, const std::atomic<bool>& cancel)
{
  if (!target.volume || !target.volume->HasImage())
    throw std::invalid_argument("PropagateToItem: the item has no volume");
  // The private scene: the item's voxels shared (read only), its mesh and edges copied.
  vtkNew<vtkMeshSegScene> scene;
  auto volume = vtkSmartPointer<vtkMRMLMeshSegVolumeNode>::New();
  volume->SetName(target.volume->GetName());
  volume->SetImage(target.volume->GetImage());
  scene->AddNode(volume);
  vtkMRMLMeshNode* mesh = AddMesh(scene, SurfaceMesh(), "item mesh");
  mesh->SetMeshWithCurrentNormals(*target.mesh); // a copy of the item's node
  vtkMRMLEdgeMapNode* edges = nullptr;
  if (target.edges)
  {
    vtkSmartPointer<vtkMRMLEdgeMapNode> copy = CopyEdges(target.edges);
    copy->SetVolumeID(volume->GetID());
    scene->AddNode(copy);
    edges = copy;
  }
  const unsigned long edgesVersion = edges ? edges->GetMTime() : 0;
  vtkNew<vtkSlicerMeshSegmentationLogic> logic;
  logic->SetScene(scene);
  logic->SetActive(mesh, volume);
  logic->SetEdgeDetectionSettings(edgeSettings);
  logic->SetStageCallback([&cancel](const std::string&) {
    if (cancel)
      throw OperationCancelled();
  });

  ItemReplay item(*logic, *mesh);
  PropagationOutcome outcome;
  auto skip = [&](const OperationRecord& op, const std::string& why) {
    ++outcome.skipped;
    outcome.skippedWhy.push_back(std::string(OperationName(op.kind)) + ": " + why);
  };
  for (const OperationRecord& recorded : operations)
  {
    if (cancel)
      throw OperationCancelled();
    const double w = weight ? PropagationWeight(std::abs(target.item - recordedItem), sigma) : 1.0;
    const bool motion = IsMotion(recorded.kind);
    if (motion && w < MinimumPropagationWeight)
    {
      skip(recorded, "weight below the minimum");
      continue;
    }
    const OperationRecord op = motion ? WeightOperation(recorded, w) : recorded;
    try
    {
      ReplayOperation(op, item);
      ++outcome.applied;
    }
    catch (const OperationCancelled&)
    {
      throw;
    }
    catch (const std::bad_optional_access&)
    {
      skip(op, "the record lacks its numbers");
    }
    catch (const std::exception& e)
    {
      skip(op, e.what()); // e.g. the guard refused the result on this item
    }
  }
  outcome.mesh = mesh->ShareMesh(); // the private node goes with the task: no copy
  vtkMRMLEdgeMapNode* after = logic->GetEdgeMap();
  if (after && (after != edges || after->GetMTime() != edgesVersion))
  {
    outcome.edges = CopyEdges(after);
    outcome.edges->SetVolumeID(target.volume->GetID());
  }
  return outcome;
}

} // namespace meshseg
