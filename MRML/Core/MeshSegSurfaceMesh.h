#pragma once
// The surface mesh every layer works on (sec. 4.2, 5.3): an OpenMesh half-edge triangle mesh with
// double-precision points in physical millimetres (ITK/LPS space of the volume), vertex and face
// normals and status flags. The half-edge structure gives the one-ring, edge and face adjacency
// that the thesis' data structure (Tobler and Maierhofer) gave.

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <cmath>

namespace meshseg {

struct SurfaceMeshTraits : public OpenMesh::DefaultTraits
{
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
  VertexAttributes(OpenMesh::Attributes::Normal | OpenMesh::Attributes::Status);
  FaceAttributes(OpenMesh::Attributes::Normal | OpenMesh::Attributes::Status);
  EdgeAttributes(OpenMesh::Attributes::Status);
  HalfedgeAttributes(OpenMesh::Attributes::PrevHalfedge);
};

using SurfaceMesh = OpenMesh::TriMesh_ArrayKernelT<SurfaceMeshTraits>;
using Vec3 = OpenMesh::Vec3d;

/// All three coordinates are finite (no NaN, no infinity).
inline bool IsFinite(const Vec3& v) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }

/// Calls f(h) for each halfedge going out of vertex v, clockwise as OpenMesh's vertex circulators
/// go, by plain halfedge steps: the circulators check every handle, which in the hot loops (the
/// deformation area, the normals of a move, decimation) took about half the time.
template <typename F> void ForEachOutgoingHalfedge(const SurfaceMesh& mesh, SurfaceMesh::VertexHandle v, F&& f)
{
  const auto first = mesh.halfedge_handle(v);
  if (!first.is_valid())
    return;
  auto h = first;
  do
  {
    f(h);
    h = mesh.next_halfedge_handle(mesh.opposite_halfedge_handle(h));
  } while (h != first);
}

} // namespace meshseg
