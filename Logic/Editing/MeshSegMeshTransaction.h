#pragma once
// One operation's change of a mesh (docs/architecture.md, "one commit path"). While an operation
// computes, the transaction keeps the before-state: the position of each vertex before it first
// moves, or for a topology change the whole mesh before and the changed mesh. Verify() checks the
// result; the logic's commit then turns the transaction into one undo step. Rollback() puts the
// mesh back as it was, so an exception at any stage leaves the mesh unchanged.
//
// In:  the mesh being edited (in place for position changes).
// Out: the moved vertices with their positions before and after, or the meshes before and after.

#include "MeshSegLogicExport.h"
#include "MeshSegSelfIntersection.h"
#include "MeshSegSurfaceMesh.h"
#include "MeshSegUndoHistory.h"

#include <functional>
#include <memory>
#include <vector>

namespace meshseg {

using Vec3 = OpenMesh::Vec3d;

struct IntersectionGuardResult
{
  bool prevented = false; ///< the change would have made triangles intersect: it was scaled back
  double scaledTo = 1.0;  ///< the fraction of the change that was kept
};

class MESHSEGLOGIC_EXPORT MeshTransaction
{
public:
  explicit MeshTransaction(SurfaceMesh& mesh);

  SurfaceMesh& Mesh() { return *this->Target; }
  /// Call before these vertices' positions change; the first call for a vertex keeps its position.
  void WillMove(int vertex);
  void WillMove(const std::vector<int>& vertices);
  /// A vertex that has moved already, from \p before (kept unless the vertex is known).
  void KeepBefore(int vertex, const Vec3& before);
  const std::vector<int>& Moved() const { return this->Vertices; }
  const std::vector<Vec3>& Before() const { return this->Positions; }

  /// A topology change: \p changed replaces the mesh at the commit; the mesh before is kept (with
  /// the positions before any position change the transaction holds). Taken by pointer: OpenMesh's
  /// meshes have no move, and the undo step and the node share this very mesh, whose normals are
  /// brought up to date here (it is not changed afterwards).
  void ReplaceMesh(std::shared_ptr<SurfaceMesh> changed);
  bool ChangesTopology() const { return this->After != nullptr; }
  const SurfaceMesh& Result() const { return this->After ? *this->After : *this->Target; }
  /// Nothing changed.
  bool Empty() const;

  /// Throws std::runtime_error when a changed vertex is not finite, or when a topology change
  /// left a closed manifold mesh open or non-manifold, or made more triangles intersect.
  /// With no \p finder, intersections are not counted (the guard is off).
  void Verify(SelfIntersectionFinder* finder) const;
  /// The undo step of the change (positions before and after, or both meshes).
  UndoStep MakeStep() const;
  /// Put the positions back (a topology change is simply dropped).
  void Rollback();

private:
  SurfaceMesh* Target;
  std::vector<char> Seen;
  std::vector<int> Vertices;
  std::vector<Vec3> Positions;
  std::shared_ptr<const SurfaceMesh> MeshBefore;
  std::shared_ptr<SurfaceMesh> After;
};

/// The self-intersection guard for a position change (issue: fold-free edits). \pre the mesh
/// holds the whole change; \p apply(s) writes the change scaled to s in [0, 1] (0: as before).
/// When the faces around \p vertices intersect more triangles than before the change, the
/// largest s (by bisection, 1/256) that does not is found and written. Cost: one local test when
/// the change is clean.
MESHSEGLOGIC_EXPORT IntersectionGuardResult GuardSelfIntersections(SurfaceMesh& mesh, const std::vector<int>& vertices,
                                                                   const std::function<void(double)>& apply,
                                                                   SelfIntersectionFinder& finder);
/// The same for vertices moved from \p before to where they are now, scaled linearly.
MESHSEGLOGIC_EXPORT IntersectionGuardResult GuardMovedVertices(SurfaceMesh& mesh, const std::vector<int>& vertices,
                                                               const std::vector<Vec3>& before,
                                                               SelfIntersectionFinder& finder);

} // namespace meshseg
