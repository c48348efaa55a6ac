#pragma once
// What every mesh operation keeps: a consistent halfedge structure (linked halfedges, triangles,
// outgoing halfedges that leave their vertex), a manifold mesh (every vertex one fan of faces, no
// two edges joining the same two vertices), finite coordinates, and no hole if it had none. Topology-changing operations assert it in debug builds; the tests check it in every build.

#include "MeshSegAlgorithmsExport.h"
#include "MeshSegSurfaceMesh.h"

#include <cassert>
#include <string>

namespace meshseg {

/// Empty when the invariants hold, otherwise what is broken.
MESHSEGALGORITHMS_EXPORT std::string MeshInvariantViolation(const SurfaceMesh& mesh, bool mustBeClosed);

} // namespace meshseg

#ifdef NDEBUG
#define MESHSEG_DEBUG_CHECK_MESH(mesh, mustBeClosed) ((void)0)
#else
#define MESHSEG_DEBUG_CHECK_MESH(mesh, mustBeClosed) assert(meshseg::MeshInvariantViolation(mesh, mustBeClosed).empty())
#endif
