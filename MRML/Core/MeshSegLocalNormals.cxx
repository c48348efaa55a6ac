#include "MeshSegLocalNormals.h"

#include <algorithm>

namespace meshseg {

void VertexPatchBuilder::Build(const SurfaceMesh& mesh, const std::vector<int>& movedVertices, VertexPatch& patch)
{
  patch.movedVertices = movedVertices;
  patch.faces.clear();
  patch.corners.clear();
  patch.normalVertices.clear();
  patch.vertexFaceStart.assign(1, 0);
  patch.vertexFaces.clear();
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
  // The circulators' orders (vertex-face: clockwise; face-vertex: the face's halfedge, then next),
  // by plain halfedge steps.
  auto aroundVertex = [&mesh](int v, auto&& visit) {
    ForEachOutgoingHalfedge(mesh, SurfaceMesh::VertexHandle(v), [&](SurfaceMesh::HalfedgeHandle h) {
      const auto f = mesh.face_handle(h);
      if (f.is_valid())
        visit(f.idx());
    });
  };
  for (int v : movedVertices)
    aroundVertex(v, [&](int f) {
      if (this->FaceStamp[f] == this->Stamp)
        return;
      this->FaceStamp[f] = this->Stamp;
      patch.faces.push_back(f);
      auto h = mesh.halfedge_handle(SurfaceMesh::FaceHandle(f));
      std::array<int, 3> corner;
      for (int c = 0; c < 3; ++c, h = mesh.next_halfedge_handle(h))
      {
        corner[c] = mesh.to_vertex_handle(h).idx();
        if (this->VertexStamp[corner[c]] != this->Stamp)
        {
          this->VertexStamp[corner[c]] = this->Stamp;
          patch.normalVertices.push_back(corner[c]);
        }
      }
      patch.corners.push_back(corner);
    });
  for (int v : patch.normalVertices)
  {
    aroundVertex(v, [&](int f) { patch.vertexFaces.push_back(f); });
    patch.vertexFaceStart.push_back(static_cast<int>(patch.vertexFaces.size()));
  }
}

void UpdatePatchNormals(SurfaceMesh& mesh, const VertexPatch& patch)
{
  const OpenMesh::Vec3d* points = mesh.points();
  const SurfaceMesh::PolyMesh& polygons = mesh; // its calc_face_normal from three points
  for (size_t i = 0; i < patch.faces.size(); ++i)
  {
    const auto& c = patch.corners[i];
    mesh.set_normal(SurfaceMesh::FaceHandle(patch.faces[i]),
                    polygons.calc_face_normal(points[c[0]], points[c[1]], points[c[2]]));
  }
  // OpenMesh's calc_vertex_normal: the sum of the face normals, scaled to unit length.
  for (size_t i = 0; i < patch.normalVertices.size(); ++i)
  {
    OpenMesh::Vec3d n(0, 0, 0);
    for (int e = patch.vertexFaceStart[i]; e < patch.vertexFaceStart[i + 1]; ++e)
      n += mesh.normal(SurfaceMesh::FaceHandle(patch.vertexFaces[static_cast<size_t>(e)]));
    const double length = n.norm();
    if (length != 0.0)
      n *= 1.0 / length;
    mesh.set_normal(SurfaceMesh::VertexHandle(patch.normalVertices[i]), n);
  }
}

void LocalNormalUpdater::Update(SurfaceMesh& mesh, const std::vector<int>& movedVertices)
{
  if (movedVertices.empty())
    return;
  this->Builder.Build(mesh, movedVertices, this->Patch);
  UpdatePatchNormals(mesh, this->Patch);
}

} // namespace meshseg
