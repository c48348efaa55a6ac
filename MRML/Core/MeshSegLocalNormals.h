#pragma once
// The normals of a mesh after some vertices moved: the faces around each moved vertex and the
// vertices of those faces, each updated once (stamps mark what a call has seen), instead of the
// whole mesh. The result equals OpenMesh's update_normals() there.

#include "MeshSegCoreExport.h"
#include "MeshSegSurfaceMesh.h"

#include <vector>

namespace meshseg {

class MESHSEGCORE_EXPORT LocalNormalUpdater
{
public:
  void Update(SurfaceMesh& mesh, const std::vector<int>& movedVertices);

private:
  std::vector<unsigned> FaceStamp, VertexStamp;
  unsigned Stamp = 0;
};

} // namespace meshseg
