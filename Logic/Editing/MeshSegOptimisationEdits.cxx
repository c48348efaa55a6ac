#include "MeshSegOptimisationEdits.h"

#include "MeshSegDecimation.h"
#include "MeshSegFormat.h"
#include "MeshSegInterpolation.h"
#include "MeshSegSqrt3Subdivision.h"

#include <memory>

namespace meshseg {

OptimisationEdit SmoothEdit(MeshTransaction& transaction, MeshSmoother& smoother, SmoothingMethod method, int iterations,
                            const std::vector<int>& vertices)
{
  std::vector<Vec3> before;
  const std::vector<int> moved = smoother.Smooth(transaction.Mesh(), method, iterations, vertices, &before);
  for (size_t i = 0; i < moved.size(); ++i)
    transaction.KeepBefore(moved[i], before[i]);
  OptimisationEdit edit;
  edit.moved = static_cast<int>(moved.size());
  edit.label = std::string("Smooth (") + SmoothingMethodName(method) + ", " + std::to_string(iterations) +
    (iterations == 1 ? " iteration" : " iterations") +
    (vertices.empty() ? ")" : ", " + std::to_string(moved.size()) + " vertices)");
  return edit;
}

OptimisationEdit SubdivideEdit(MeshTransaction& transaction, const std::vector<int>& faces, bool uniform)
{
  auto changed = std::make_shared<SurfaceMesh>(transaction.Mesh());
  OptimisationEdit edit;
  edit.steps = uniform ? SubdivideSqrt3Uniform(*changed).steps
    : faces.empty()    ? SubdivideSqrt3WholeMesh(*changed).steps
                       : SubdivideSqrt3Adaptive(*changed, EdgesOfFaces(*changed, faces)).steps;
  const std::string what = uniform ? "Subdivide (sqrt(3), uniform)"
    : faces.empty() ? "Subdivide (sqrt(3), sharp edges)" : "Subdivide (sqrt(3), " + std::to_string(faces.size()) + " marked faces)";
  edit.label = what + ": " + std::to_string(transaction.Mesh().n_faces()) + " -> " + std::to_string(changed->n_faces()) +
    " triangles";
  transaction.ReplaceMesh(std::move(changed));
  return edit;
}

OptimisationEdit DecimateEdit(MeshTransaction& transaction, double threshold)
{
  auto changed = std::make_shared<SurfaceMesh>(transaction.Mesh());
  OptimisationEdit edit;
  edit.steps = DecimateMesh(*changed, threshold).rounds;
  edit.label = Format("Decimate (threshold %g)", threshold) + ": " + std::to_string(transaction.Mesh().n_faces()) + " -> " +
    std::to_string(changed->n_faces()) + " triangles";
  transaction.ReplaceMesh(std::move(changed));
  return edit;
}

OptimisationEdit InterpolateEdit(MeshTransaction& transaction, DeformationAreaFinder& areaFinder, int vertex,
                                 const std::vector<int>& samplingVertices)
{
  const InterpolationResult interpolation = InterpolateVertex(transaction.Mesh(), vertex, samplingVertices, areaFinder);
  for (size_t i = 0; i < interpolation.moved.size(); ++i)
    transaction.KeepBefore(interpolation.moved[i], interpolation.before[i]);
  OptimisationEdit edit;
  edit.moved = static_cast<int>(interpolation.moved.size());
  edit.label = "Interpolate vertex " + std::to_string(vertex) + " from " + std::to_string(samplingVertices.size()) +
    " sampling vertices";
  return edit;
}

OperationRecord SmoothRecord(SmoothingMethod method, int iterations, const std::vector<int>& vertices)
{
  OperationRecord record;
  record.kind = OperationKind::Smooth;
  record.smoothing = SmoothingMethodName(method);
  record.iterations = iterations;
  record.vertices = vertices;
  return record;
}

OperationRecord SubdivideRecord(const std::vector<int>& faces, bool uniform)
{
  OperationRecord record;
  record.kind = OperationKind::Subdivide;
  record.faces = faces;
  record.uniform = uniform;
  return record;
}

OperationRecord DecimateRecord(double threshold)
{
  OperationRecord record;
  record.kind = OperationKind::Decimate;
  record.threshold = threshold;
  return record;
}

OperationRecord InterpolateRecord(int vertex, const std::vector<int>& samplingVertices)
{
  OperationRecord record;
  record.kind = OperationKind::Interpolate;
  record.vertex = vertex;
  record.vertices = samplingVertices;
  return record;
}

} // namespace meshseg
