#include "MeshSegUndoHistory.h"

#include <stdexcept>

namespace meshseg {

namespace {
/// Points, normals and status per vertex; connectivity and status per halfedge, edge and face.
size_t MeshBytes(const SurfaceMesh* mesh)
{
  return mesh->n_vertices() * (2 * sizeof(OpenMesh::Vec3d) + 8) + mesh->n_halfedges() * 20 + mesh->n_edges() * 8 +
    mesh->n_faces() * (sizeof(OpenMesh::Vec3d) + 8);
}
} // namespace

size_t UndoStep::BytesBesidesMeshes() const
{
  size_t bytes = sizeof(UndoStep) + this->vertices.size() * sizeof(int) +
    (this->before.size() + this->after.size()) * sizeof(OpenMesh::Vec3d) + this->record.label.size();
  for (const UndoStep& part : this->parts)
    bytes += part.BytesBesidesMeshes();
  return bytes;
}

void UndoStep::ForEachMesh(const std::function<void(const SurfaceMesh*)>& visit) const
{
  for (const SurfaceMesh* mesh : { this->meshBefore.get(), this->meshAfter.get() })
    if (mesh)
      visit(mesh);
  for (const UndoStep& part : this->parts)
    part.ForEachMesh(visit);
}

bool UndoStep::Touches(const std::string& mesh) const
{
  if (this->meshID == mesh)
    return true;
  for (const UndoStep& part : this->parts)
    if (part.Touches(mesh))
      return true;
  return false;
}

void UndoHistory::Count(const UndoStep& step)
{
  this->MemoryUsed += step.BytesBesidesMeshes();
  step.ForEachMesh([this](const SurfaceMesh* mesh) {
    if (this->MeshUses[mesh]++ == 0)
      this->MemoryUsed += MeshBytes(mesh);
  });
}

void UndoHistory::Uncount(const UndoStep& step)
{
  this->MemoryUsed -= step.BytesBesidesMeshes();
  step.ForEachMesh([this](const SurfaceMesh* mesh) {
    const auto uses = this->MeshUses.find(mesh);
    if (--uses->second == 0)
    {
      this->MemoryUsed -= MeshBytes(mesh);
      this->MeshUses.erase(uses);
    }
  });
}

void UndoHistory::Push(UndoStep step)
{
  for (const UndoStep& undone : this->Undone)
    this->Uncount(undone);
  this->Undone.clear();
  this->Count(step);
  this->Done.push_back(std::move(step));
  this->Trim();
}

const UndoStep& UndoHistory::Undo()
{
  if (this->Done.empty())
    throw std::logic_error("Nothing to undo");
  this->Undone.push_back(std::move(this->Done.back()));
  this->Done.pop_back();
  return this->Undone.back();
}

const UndoStep& UndoHistory::Redo()
{
  if (this->Undone.empty())
    throw std::logic_error("Nothing to redo");
  this->Done.push_back(std::move(this->Undone.back()));
  this->Undone.pop_back();
  return this->Done.back();
}

std::vector<std::string> UndoHistory::Labels() const
{
  std::vector<std::string> labels;
  for (const UndoStep& step : this->Done)
    labels.push_back(step.record.label);
  return labels;
}

std::vector<std::string> UndoHistory::RedoLabels() const
{
  std::vector<std::string> labels;
  for (auto step = this->Undone.rbegin(); step != this->Undone.rend(); ++step)
    labels.push_back(step->record.label);
  return labels;
}

void UndoHistory::Clear()
{
  this->Done.clear();
  this->Undone.clear();
  this->MemoryUsed = 0;
  this->MeshUses.clear();
}

void UndoHistory::DropMesh(const std::string& meshID)
{
  auto drop = [&](auto& steps) {
    for (auto it = steps.begin(); it != steps.end();)
      if (it->Touches(meshID))
      {
        this->Uncount(*it);
        it = steps.erase(it);
      }
      else
        ++it;
  };
  drop(this->Done);
  drop(this->Undone);
}

void UndoHistory::SetMemoryLimit(size_t bytes)
{
  this->MemoryLimit = bytes;
  this->Trim();
}

void UndoHistory::Trim()
{
  while (this->MemoryUsed > this->MemoryLimit && this->Done.size() > 1)
  {
    this->Uncount(this->Done.front());
    this->Done.pop_front();
  }
}

} // namespace meshseg
