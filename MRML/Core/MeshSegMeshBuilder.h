#pragma once
// Building a surface mesh from a list of triangles, and checking a mesh.
//
// In:  points (N x 3, mm) and triangles (M x 3 indices into points).
// Out: a SurfaceMesh with normals; a report of what was found.
// Errors (DataError): a non-finite coordinate, an index out of range, no triangle left, an edge
// shared by more than two triangles or triangles of inconsistent orientation (non-manifold).
// Warnings (in the report, the mesh is still built): triangles with a repeated vertex (dropped),
// triangles of zero area (kept), vertices used by no triangle (dropped), an open mesh.

#include "MeshSegCoreExport.h"
#include "MeshSegSurfaceMesh.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace meshseg {

struct MeshCheckReport
{
  size_t numberOfVertices = 0;
  size_t numberOfFaces = 0;
  size_t numberOfBoundaryEdges = 0;
  size_t numberOfNonManifoldVertices = 0;
  size_t numberOfZeroAreaFaces = 0;
  size_t numberOfDroppedDegenerateFaces = 0;
  size_t numberOfDroppedUnusedVertices = 0;
  bool closed = false;
  bool manifold = false;
  int eulerCharacteristic = 0;
  std::vector<std::string> warnings;
};

/// Check a built mesh (closed, manifold, zero-area faces, finite coordinates). Never throws.
MESHSEGCORE_EXPORT MeshCheckReport CheckSurfaceMesh(const SurfaceMesh& mesh);

/// Build a validated mesh from points and triangles (see the header comment). \p origin names the
/// data in error messages (usually the file name).
MESHSEGCORE_EXPORT SurfaceMesh BuildSurfaceMesh(const std::vector<std::array<double, 3>>& points,
                                                const std::vector<std::array<int64_t, 3>>& triangles,
                                                const std::string& origin, MeshCheckReport* report = nullptr);

} // namespace meshseg
