#pragma once
// One 4D item's mesh, edited by recorded operations with no scene and no facade (sec. 4.14,
// alg. 4.17, 4.19): what a propagation task runs on its copy of the item's mesh. The operations go
// through the commit path's stages (ComputeGuardVerify, MeshSegEditSession.h) and the drop's stages
// (MeshSegDropStages.h) as the logic's do, on the item's image and edges, so that an item ends as
// the same operations made in the logic would leave it, bit for bit; nothing is recorded and
// there is no undo (the caller commits the result as one part of its step).
//
// The replay's rules on an item: a deformation's centre is the point of the item's own cut on the
// recorded slice closest to the recorded centre; a rotation or scaling is about the item's own mesh
// centre; an optimisation only where its vertex and face numbers exist in the item's mesh.
// Sticky Edges uses the item's edges, detected with the given settings when it has none, and
// recomputed when the mesh outgrows them (sec. 4.15.1). What cannot be applied throws.

#include "MeshSegDeformation.h"
#include "MeshSegEdgeDetection.h"
#include "MeshSegEditSession.h"
#include "MeshSegImageForward.h"
#include "MeshSegLocalNormals.h"
#include "MeshSegLogicExport.h"
#include "MeshSegMeshEdges.h"
#include "MeshSegOperation.h"
#include "MeshSegSelfIntersection.h"
#include "MeshSegSliceCut.h"
#include "MeshSegSlicePlane.h"
#include "MeshSegSmoothing.h"
#include "MeshSegTransformRecords.h"

#include <array>
#include <atomic>
#include <memory>
#include <optional>

namespace meshseg {

class MESHSEGLOGIC_EXPORT ItemEditor final : public OperationTarget
{
public:
  /// A copy of \p mesh (with its normals) on \p image (read only), with the item's \p edges if it
  /// has them. Every stage throws OperationCancelled once \p cancel is set.
  ItemEditor(const SurfaceMesh& mesh, const FloatImage3& image, std::optional<MeshEdges> edges,
             const EdgeDetectionSettings& edgeSettings, const std::atomic<bool>& cancel);
  ~ItemEditor() override;

  std::string Deform(const OperationRecord& record) override;
  std::string Translate(const Point& vector) override;
  std::string Rotate(const Point& axis, double angleDegrees, const std::optional<Point>& centre) override;
  std::string Scale(double factor, const std::optional<Point>& centre) override;
  std::string Smooth(const std::string& method, int iterations, const std::vector<int>& vertices) override;
  std::string Subdivide(const std::vector<int>& faces, bool uniform) override;
  std::string Decimate(double threshold) override;
  std::string Interpolate(int vertex, const std::vector<int>& samplingVertices) override;
  std::string DeformToOutline(const OperationRecord& record) override;

  std::shared_ptr<const SurfaceMesh> Mesh() const { return this->Current; }
  /// The item's edges, and whether the editor detected or recomputed them.
  const std::optional<MeshEdges>& Edges() const { return this->ItemEdges; }
  bool EdgesChanged() const { return this->EdgesDetected; }

private:
  struct AxisCutter;
  void Stage(const char* name) const;
  SliceCutter& CutterFor(int axis, const SlicePlane& plane);
  /// The mesh's normals and the in-sync cutters, where vertices moved.
  void VerticesMoved(const std::vector<int>& vertices);
  /// The commit path's stages on the item's mesh, then the result kept (and the edges
  /// recomputed when the mesh outgrew them). \p begun: a drag's transaction, already applied.
  std::string Run(OperationRecord record, const std::function<void(MeshTransaction&, OperationRecord&)>& compute,
                  Guarding guarding, std::unique_ptr<MeshTransaction> begun = nullptr);
  std::string Drag(int axis, int index, const Vec3& press, const Vec3& release, const DeformationSettings& settings);
  std::string Transform(const MeshTransformation& transformation);
  const MeshEdges& EdgesForStickyEdges();
  void DetectItemEdges();
  void RequireVertices(const std::vector<int>& vertices) const;

  std::shared_ptr<SurfaceMesh> Current;
  LocalNormalUpdater Normals;
  unsigned long Topology = 1;
  std::array<std::unique_ptr<AxisCutter>, 3> Cutters;
  const FloatImage3& Image;
  std::optional<MeshEdges> ItemEdges;
  bool EdgesDetected = false;
  EdgeDetectionSettings EdgeSettings;
  const std::atomic<bool>& Cancel;
  DeformationAreaFinder AreaFinder;
  MeshSmoother Smoother;
  SelfIntersectionFinder Finder;
};

} // namespace meshseg
