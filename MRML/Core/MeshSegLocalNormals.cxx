#include "MeshSegLocalNormals.h"

#include <algorithm>

namespace meshseg {

void LocalNormalUpdater::Update(SurfaceMesh& mesh, const std::vector<int>& movedVertices)
{
  if (movedVertices.empty())
    return;
  if (this->FaceStamp.size() != mesh.n_faces() || this->VertexStamp.size() != mesh.n_vertices())
  {
    this->FaceStamp.assign(mesh.n_faces(), 0);
    this->VertexStamp.assign(mesh.n_vertices(), 0);
    this->Stamp = 0;
  }
  if (++this->Stamp == 0)
  {
    std::fill(this->FaceStamp.begin(), this->FaceStamp.end(), 0);
    std::fill(this->VertexStamp.begin(), this->VertexStamp.end(), 0);
    this->Stamp = 1;
  }
  std::vector<SurfaceMesh::VertexHandle> around;
  for (int v : movedVertices)
    for (const auto fh : mesh.vf_range(SurfaceMesh::VertexHandle(v)))
    {
      if (this->FaceStamp[fh.idx()] == this->Stamp)
        continue;
      this->FaceStamp[fh.idx()] = this->Stamp;
      mesh.set_normal(fh, mesh.calc_face_normal(fh));
      for (const auto vh : mesh.fv_range(fh))
        if (this->VertexStamp[vh.idx()] != this->Stamp)
        {
          this->VertexStamp[vh.idx()] = this->Stamp;
          around.push_back(vh);
        }
    }
  for (const auto vh : around)
    mesh.set_normal(vh, mesh.calc_vertex_normal(vh));
}

} // namespace meshseg
