#include "MeshSegUndoHistory.h"

#include <stdexcept>

namespace meshseg {

namespace {
/// Points, normals and status per vertex; connectivity and status per halfedge, edge and face.
size_t MeshBytes(const SurfaceMesh* mesh)
{
  if (!mesh)
    return 0;
  return mesh->n_vertices() * (2 * sizeof(OpenMesh::Vec3d) + 8) + mesh->n_halfedges() * 20 + mesh->n_edges() * 8 +
    mesh->n_faces() * (sizeof(OpenMesh::Vec3d) + 8);
}
} // namespace

size_t UndoStep::Bytes() const
{
  size_t bytes = sizeof(UndoStep) + this->vertices.size() * sizeof(int) +
    (this->before.size() + this->after.size()) * sizeof(OpenMesh::Vec3d) + this->record.label.size() +
    MeshBytes(this->meshBefore.get()) + MeshBytes(this->meshAfter.get());
  for (const UndoStep& part : this->parts)
    bytes += part.Bytes();
  return bytes;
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

void UndoHistory::Push(UndoStep step)
{
  for (const UndoStep& undone : this->Undone)
    this->MemoryUsed -= undone.Bytes();
  this->Undone.clear();
  this->MemoryUsed += step.Bytes();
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
}

void UndoHistory::DropMesh(const std::string& meshID)
{
  auto drop = [&](auto& steps) {
    for (auto it = steps.begin(); it != steps.end();)
      if (it->Touches(meshID))
      {
        this->MemoryUsed -= it->Bytes();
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
    this->MemoryUsed -= this->Done.front().Bytes();
    this->Done.pop_front();
  }
}

} // namespace meshseg
