#include "MeshSegPropagation.h"

#include "MeshSegSceneLoading.h"
#include "MeshSegTransforms.h"
#include "vtkMRMLEdgeMapNode.h"
#include "vtkMRMLMeshNode.h"
#include "vtkMRMLVolumeNode.h"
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

OperationRecord WeightOperation(const OperationRecord& record, double weight)
{
  if (!(weight >= 0.0 && weight <= 1.0))
    throw std::invalid_argument("A propagation weight must be in [0, 1]");
  OperationRecord r = record;
  auto scaled = [weight](const OperationRecord::Point& p) {
    return OperationRecord::Point{ weight * p[0], weight * p[1], weight * p[2] };
  };
  if (r.type == "translate" && r.vector)
    r.vector = scaled(*r.vector);
  else if (r.type == "rotate")
    r.angleDegrees *= weight;
  else if (r.type == "scale")
    r.factor = 1.0 + weight * (r.factor - 1.0);
  else if (r.type == "deform" && r.release)
  {
    const OperationRecord::Point from = r.center ? *r.center : (r.press ? *r.press : *r.release);
    const OperationRecord::Point d{ (*r.release)[0] - from[0], (*r.release)[1] - from[1], (*r.release)[2] - from[2] };
    const OperationRecord::Point w = scaled(d);
    r.release = OperationRecord::Point{ from[0] + w[0], from[1] + w[1], from[2] + w[2] };
    r.kernelSize *= weight;
  }
  return r;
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

} // namespace

PropagationOutcome PropagateToItem(const PropagationTarget& target, const std::vector<OperationRecord>& operations,
                                   int recordedItem, bool weight, double sigma,
                                   const EdgeDetectionSettings& edgeSettings, const std::atomic<bool>& cancel)
{
  if (!target.volume || !target.volume->HasImage())
    throw std::invalid_argument("PropagateToItem: the item has no volume");
  // The private scene: the item's voxels shared (read only), its mesh and edges copied.
  vtkNew<vtkMeshSegScene> scene;
  auto volume = vtkSmartPointer<vtkMRMLVolumeNode>::New();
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
      throw PropagationCancelled();
  });

  PropagationOutcome outcome;
  auto skip = [&](const OperationRecord& op, const std::string& why) {
    ++outcome.skipped;
    outcome.skippedWhy.push_back(op.type + ": " + why);
  };
  for (const OperationRecord& recorded : operations)
  {
    if (cancel)
      throw PropagationCancelled();
    const double w = weight ? PropagationWeight(std::abs(target.item - recordedItem), sigma) : 1.0;
    const bool motion = recorded.type == "deform" || recorded.type == "translate" || recorded.type == "rotate" ||
                        recorded.type == "scale";
    if (motion && w < MinimumPropagationWeight)
    {
      skip(recorded, "weight below the minimum");
      continue;
    }
    const OperationRecord op = motion ? WeightOperation(recorded, w) : recorded;
    const SurfaceMesh& current = mesh->GetMesh();
    try
    {
      if (op.type == "deform")
      {
        if (!op.release || !(op.press || op.center) || op.sliceAxis < 0)
          throw std::invalid_argument("the record has no slice, press or release");
        // The centre: the point of this item's cut closest to the recorded centre.
        const Vec3 recordedCentre = ToVec(op.center ? *op.center : *op.press);
        const SliceCut cut = logic->CutSlice(op.sliceAxis, op.sliceIndex);
        const int nearest = cut.FindNearest(recordedCentre);
        if (nearest < 0)
        {
          skip(op, "the mesh does not cross the recorded slice");
          continue;
        }
        const Vec3 centre = cut.points[static_cast<size_t>(nearest)].position;
        const Vec3 vector = ToVec(*op.release) - recordedCentre;
        DeformationSettings settings;
        settings.kernelSize = op.kernelSize;
        settings.method = DeformationMethodFromName(op.method);
        settings.attenuation = AttenuationFromName(op.attenuation);
        settings.stickyEdges = op.stickyEdges;
        settings.autoSmooth = op.autoSmooth;
        settings.keepResolution = op.keepResolution;
        logic->Deform(op.sliceAxis, op.sliceIndex, centre, centre + vector, settings);
      }
      else if (op.type == "translate")
        logic->Translate(ToVec(op.vector.value()));
      else if (op.type == "rotate")
        logic->Rotate(ToVec(op.axis.value()), op.angleDegrees, MeshCentre(current));
      else if (op.type == "scale")
        logic->Scale(op.factor, MeshCentre(current));
      else if (!IndicesExist(op.vertices, current.n_vertices()) || !IndicesExist(op.faces, current.n_faces()) ||
               (op.type == "interpolate" && (op.vertex < 0 || static_cast<size_t>(op.vertex) >= current.n_vertices())))
      {
        skip(op, "its vertex or face numbers do not exist in this mesh");
        continue;
      }
      else
        logic->ApplyRecorded(op);
      ++outcome.applied;
    }
    catch (const PropagationCancelled&)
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
