#include "MeshSegKernelSize.h"

#include "MeshSegSurfaceComparison.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace meshseg {

namespace {
constexpr double DragFactor = 2.5;       // the kernel per mm of drag
constexpr double SmallestShare = 0.35;   // of R
constexpr double TypicalDragShare = 0.2; // of R, when the drag is not known
constexpr double EdgesAcross = 3.0;      // the least kernel, in median edge lengths
constexpr double OutlineFactor = 2.0;    // the outline's kernel per mm of its largest move
constexpr double OutlineReach = 2.0;     // the largest outline kernel, in R
} // namespace

MeshSizeScale MeasureMeshSizeScale(const SurfaceMesh& mesh)
{
  if (mesh.n_faces() == 0)
    throw std::invalid_argument("The kernel size cannot follow a mesh without faces");
  MeshSizeScale size;
  size.volume = EnclosedVolume(mesh);
  for (const auto fh : mesh.faces())
  {
    auto corner = mesh.cfv_iter(fh);
    const Vec3 a = mesh.point(*corner), b = mesh.point(*++corner), c = mesh.point(*++corner);
    size.area += 0.5 * ((b - a) % (c - a)).norm();
  }
  std::vector<double> lengths;
  lengths.reserve(mesh.n_edges());
  for (const auto eh : mesh.edges())
    lengths.push_back(mesh.calc_edge_length(eh));
  std::nth_element(lengths.begin(), lengths.begin() + lengths.size() / 2, lengths.end());
  size.medianEdge = lengths[lengths.size() / 2];
  if (!(size.volume > 0.0) || !(size.area > 0.0) || !std::isfinite(size.volume))
    throw std::invalid_argument("The kernel size cannot follow a mesh that encloses no volume (open, inside out or flat)");
  size.thickness = 3.0 * size.volume / size.area;
  return size;
}

double AutoKernelSize(const MeshSizeScale& size, std::optional<double> dragLength)
{
  if (dragLength && !(*dragLength >= 0.0 && std::isfinite(*dragLength)))
    throw std::invalid_argument("The drag length for an automatic kernel must be finite and >= 0");
  const double r = size.thickness;
  const double drag = dragLength ? *dragLength : TypicalDragShare * r;
  const double kernel = std::clamp(DragFactor * drag, SmallestShare * r, r);
  return std::max(kernel, EdgesAcross * size.medianEdge);
}

double AutoKernelSize(const SurfaceMesh& mesh, std::optional<double> dragLength)
{
  return AutoKernelSize(MeasureMeshSizeScale(mesh), dragLength);
}

double AutoOutlineKernelSize(const SurfaceMesh& mesh, double largestMove)
{
  if (!(largestMove >= 0.0 && std::isfinite(largestMove)))
    throw std::invalid_argument("The outline's move for an automatic kernel must be finite and >= 0");
  const MeshSizeScale size = MeasureMeshSizeScale(mesh);
  const double r = size.thickness;
  return std::max(std::clamp(OutlineFactor * largestMove, SmallestShare * r, OutlineReach * r),
                  EdgesAcross * size.medianEdge);
}

} // namespace meshseg
