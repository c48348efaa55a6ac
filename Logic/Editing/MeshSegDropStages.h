#pragma once
// What follows a drop (sec. 4.15.1, 5.4.3), on the drag's transaction: the resolution keeping
// (MeshSegAreaRefinement.h, when asked for), Sticky Edges (sec. 4.13, alg. 4.15), the automatic
// smoothing of the area's sharp vertices (alg. 4.18) and the self-intersection guard. Most drops
// intersect nothing: the stages run and the end result is checked once. Only when it intersects
// are the stages redone from the dropped drag, each guarded on its own: first the drag, then each
// stage scaled back as far as needed.
//
// In:  the mesh as dropped (the drag's frame applied with the drop's vector), its transaction.
// Out: the mesh after the stages (or, with a refinement, the refined mesh in the transaction),
//      and what each stage did. Throws what a stage throws; the caller rolls back.

#include "MeshSegDeformation.h"
#include "MeshSegEdgeVoxels.h"
#include "MeshSegImageForward.h"
#include "MeshSegLogicExport.h"
#include "MeshSegMeshTransaction.h"
#include "MeshSegSmoothing.h"

#include <functional>
#include <optional>
#include <vector>

namespace meshseg {

/// The edges Sticky Edges snaps to, and the image they were found on.
struct EdgeSource
{
  const std::vector<EdgeVoxel>* voxels = nullptr;
  const FloatImage3* image = nullptr;
};

struct DropContext
{
  SelfIntersectionFinder& finder;
  MeshSmoother& smoother;
  bool guard = true;
  std::function<void(const char* stage)> stage;
  /// Bring the normals of the edited mesh up to date where these vertices moved.
  std::function<void(const std::vector<int>& moved)> updateNormals;
  /// The edges for Sticky Edges, detected first when there are none yet.
  std::function<EdgeSource()> edges;
};

struct DropStagesResult
{
  int snapped = 0;
  int smoothingPasses = 0;
  int refinementSplits = 0;
  bool selfIntersectionsPrevented = false;
  double scaledTo = 1.0; ///< the fraction of the drag vector the guard kept
  std::optional<Vec3> gradientDirection; ///< of the edge at the dropped centre (recorded)
};

/// \p frame is the drag's (replaced by the refined area's frame when the drop refines), \p vector
/// the drop's deformation vector; the frame's settings say which stages run.
MESHSEGLOGIC_EXPORT DropStagesResult RunDropStages(SurfaceMesh& mesh, MeshTransaction& transaction,
                                                   DeformationFrame& frame, const Vec3& vector,
                                                   const DropContext& context);

} // namespace meshseg
