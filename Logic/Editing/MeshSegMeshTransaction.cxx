#include "MeshSegMeshTransaction.h"

#include "MeshSegMeshBuilder.h"
#include "MeshSegMeshInvariants.h"

#include <cmath>
#include <stdexcept>

namespace meshseg {

MeshTransaction::MeshTransaction(SurfaceMesh& mesh) : Target(&mesh), Seen(mesh.n_vertices(), 0) {}

void MeshTransaction::WillMove(int vertex)
{
  this->KeepBefore(vertex, this->Target->point(SurfaceMesh::VertexHandle(vertex)));
}

void MeshTransaction::KeepBefore(int vertex, const Vec3& before)
{
  if (this->Seen[vertex])
    return;
  this->Seen[vertex] = 1;
  this->Vertices.push_back(vertex);
  this->Positions.push_back(before);
}

void MeshTransaction::WillMove(const std::vector<int>& vertices)
{
  for (int v : vertices)
    this->WillMove(v);
}

void MeshTransaction::ReplaceMesh(std::shared_ptr<SurfaceMesh> changed)
{
  if (!this->MeshBefore)
  {
    auto before = std::make_shared<SurfaceMesh>(*this->Target);
    for (size_t i = 0; i < this->Vertices.size(); ++i) // as it was before the positions changed
      before->set_point(SurfaceMesh::VertexHandle(this->Vertices[i]), this->Positions[i]);
    if (!this->Vertices.empty())
      before->update_normals();
    this->MeshBefore = std::move(before);
  }
  changed->update_normals(); // the commit and the undo steps hand it to the node as it is
  this->After = std::move(changed);
}

bool MeshTransaction::Empty() const
{
  if (this->After)
    return this->After->n_vertices() == this->MeshBefore->n_vertices() &&
      this->After->n_faces() == this->MeshBefore->n_faces() && this->After->n_edges() == this->MeshBefore->n_edges();
  for (size_t i = 0; i < this->Vertices.size(); ++i)
    if (this->Target->point(SurfaceMesh::VertexHandle(this->Vertices[i])) != this->Positions[i])
      return false;
  return true;
}

void MeshTransaction::Verify(SelfIntersectionFinder* finder) const
{
  if (this->After)
  {
    const bool closed = CheckSurfaceMesh(*this->MeshBefore).closed;
    const std::string broken = MeshInvariantViolation(*this->After, closed);
    if (!broken.empty())
      throw std::runtime_error("The operation would break the mesh (" + broken + "); nothing was changed");
    if (!finder)
      return;
    const size_t before = finder->CountAll(*this->MeshBefore), after = finder->CountAll(*this->After);
    if (after > before)
      throw std::runtime_error("The operation would make " + std::to_string(after - before) +
                               " more pairs of triangles intersect; nothing was changed");
    return;
  }
  for (int v : this->Vertices)
  {
    const auto& p = this->Target->point(SurfaceMesh::VertexHandle(v));
    if (!IsFinite(p))
      throw std::runtime_error("The operation would move vertex " + std::to_string(v) +
                               " to a non-finite position; nothing was changed");
  }
}

UndoStep MeshTransaction::MakeStep() const
{
  UndoStep step;
  if (this->After)
  {
    step.meshBefore = this->MeshBefore;
    step.meshAfter = this->After;
    return step;
  }
  step.vertices = this->Vertices;
  step.before = this->Positions;
  step.after.reserve(this->Vertices.size());
  for (int v : this->Vertices)
    step.after.push_back(this->Target->point(SurfaceMesh::VertexHandle(v)));
  return step;
}

void MeshTransaction::Rollback()
{
  for (size_t i = 0; i < this->Vertices.size(); ++i)
    this->Target->set_point(SurfaceMesh::VertexHandle(this->Vertices[i]), this->Positions[i]);
  this->After.reset();
}

IntersectionGuardResult GuardSelfIntersections(SurfaceMesh& mesh, const std::vector<int>& vertices,
                                               const std::function<void(double)>& apply, SelfIntersectionFinder& finder)
{
  IntersectionGuardResult result;
  const std::vector<int> faces = FacesAroundVertices(mesh, vertices);
  if (finder.CountChanged(mesh, faces, 1) == 0)
    return result;
  apply(0.0);
  const size_t before = finder.CountChanged(mesh, faces);
  apply(1.0);
  if (finder.CountChanged(mesh, faces, before + 1) <= before)
    return result; // no worse than before (a mesh that already intersected itself)
  double good = 0.0, bad = 1.0;
  for (int halving = 0; halving < 8; ++halving)
  {
    const double s = 0.5 * (good + bad);
    apply(s);
    (finder.CountChanged(mesh, faces, before + 1) <= before ? good : bad) = s;
  }
  apply(good);
  result.prevented = true;
  result.scaledTo = good;
  return result;
}

IntersectionGuardResult GuardMovedVertices(SurfaceMesh& mesh, const std::vector<int>& vertices,
                                           const std::vector<Vec3>& before, SelfIntersectionFinder& finder)
{
  std::vector<Vec3> after(vertices.size());
  for (size_t i = 0; i < vertices.size(); ++i)
    after[i] = mesh.point(SurfaceMesh::VertexHandle(vertices[i]));
  return GuardSelfIntersections(
    mesh, vertices,
    [&](double s) {
      for (size_t i = 0; i < vertices.size(); ++i)
        mesh.set_point(SurfaceMesh::VertexHandle(vertices[i]), before[i] + (after[i] - before[i]) * s);
    },
    finder);
}

} // namespace meshseg
