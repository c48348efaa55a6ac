#pragma once
// The normals of a mesh after some vertices moved: the faces around each moved vertex and the
// vertices of those faces, each updated once, instead of the whole mesh. The result equals
// OpenMesh's update_normals() there (the same formulas, the faces summed in the same order).
//
// What a move changes is a VertexPatch: built once for a set of vertices (a drag's area at the
// press) and used at every move, so that a mouse move reads flat arrays instead of circulating
// the mesh again (docs/performance.md: at 1.3 M triangles the circulation was most of a move).

#include "MeshSegCoreExport.h"
#include "MeshSegSurfaceMesh.h"

#include <array>
#include <vector>

namespace meshseg {

struct VertexPatch
{
  std::vector<int> movedVertices;
  /// The faces around the moved vertices, each once, in the order their vertex-face circulators
  /// meet them, and each face's vertices in face-vertex order.
  std::vector<int> faces;
  std::vector<std::array<int, 3>> corners;
  /// The vertices of those faces (whose normals change), and each one's faces in vertex-face
  /// order: vertex normalVertices[i]'s faces are vertexFaces[vertexFaceStart[i]] up to
  /// vertexFaces[vertexFaceStart[i + 1]] (exclusive).
  std::vector<int> normalVertices;
  std::vector<int> vertexFaceStart, vertexFaces;
};

/// Builds patches; keeps its scratch (marks sized to the mesh) between calls, so that a call costs
/// time in proportion to the patch.
class MESHSEGCORE_EXPORT VertexPatchBuilder
{
public:
  /// \pre the mesh is triangular (SurfaceMesh).
  void Build(const SurfaceMesh& mesh, const std::vector<int>& movedVertices, VertexPatch& patch);

private:
  std::vector<unsigned> FaceStamp, VertexStamp;
  unsigned Stamp = 0;
};

/// The normals of the patch's faces and vertices from the mesh's current positions.
MESHSEGCORE_EXPORT void UpdatePatchNormals(SurfaceMesh& mesh, const VertexPatch& patch);

class MESHSEGCORE_EXPORT LocalNormalUpdater
{
public:
  void Update(SurfaceMesh& mesh, const std::vector<int>& movedVertices);

private:
  VertexPatchBuilder Builder;
  VertexPatch Patch;
};

} // namespace meshseg
