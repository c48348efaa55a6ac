#include "MeshSegDecimation.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

namespace meshseg {

namespace {

using Vec3 = OpenMesh::Vec3d;
using VH = SurfaceMesh::VertexHandle;
using HH = SurfaceMesh::HalfedgeHandle;

struct Candidate
{
  double priority; // cost x visual importance
  double cost;
  int halfedge;    // from the vertex to replace, to the one that replaces it
  bool operator<(const Candidate& other) const
  {
    return std::tie(priority, cost, halfedge) < std::tie(other.priority, other.cost, other.halfedge);
  }
};

/// Calls f(h) for each halfedge going out of v (plain halfedge steps: OpenMesh's circulators
/// check every handle, which cost a tenth of the time here).
template <typename F> void ForEachOutgoing(const SurfaceMesh& mesh, VH v, F&& f)
{
  const HH first = mesh.halfedge_handle(v);
  if (!first.is_valid())
    return;
  HH h = first;
  do
  {
    f(h);
    h = mesh.next_halfedge_handle(mesh.opposite_halfedge_handle(h));
  } while (h != first);
}

/// Area and unit normal of triangle (a, b, c); area 0 and normal 0 when degenerate. Plain
/// scalars: this runs for every triangle of every candidate replacement.
inline void Triangle(const Vec3& a, const Vec3& b, const Vec3& c, double& area, Vec3& normal)
{
  const double ux = b[0] - a[0], uy = b[1] - a[1], uz = b[2] - a[2];
  const double vx = c[0] - a[0], vy = c[1] - a[1], vz = c[2] - a[2];
  const double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
  const double length = std::sqrt(nx * nx + ny * ny + nz * nz);
  area = 0.5 * length;
  const double inverse = length > 0.0 ? 1.0 / length : 0.0;
  normal = Vec3(nx * inverse, ny * inverse, nz * inverse);
}

/// Keeps each vertex' visual importance, cheapest replacement and its triangles' geometry between
/// rounds, and recomputes them only where the last round changed the mesh: a collapse changes
/// the triangles around the kept vertex, all of whose vertices it marks. The result is the same
/// as recomputing everything each round (alg. 4.13 step 1 and 2), as nothing else changed.
class Decimator
{
public:
  explicit Decimator(SurfaceMesh& mesh)
    : Mesh(mesh)
    , Area(mesh.n_faces(), 0.0)
    , Normal(mesh.n_faces(), Vec3(0, 0, 0))
    , Best(mesh.n_vertices())
    , Dirty(mesh.n_vertices(), 1)
    , Removed(mesh.n_vertices(), 0)
    , Locked(mesh.n_vertices(), 0)
    , Ring(mesh.n_vertices(), 0)
  {
    for (const auto fh : mesh.faces())
      this->UpdateFace(fh);
  }

  /// One round (steps 1 to 3); returns how many vertices it replaced.
  size_t Round(double threshold)
  {
    // Plain index loops: the mesh's own iterators look up the status property for every vertex.
    const int n = static_cast<int>(this->Best.size());
    this->Queue.clear();
    for (int v = 0; v < n; ++v)
    {
      if (this->Removed[v])
        continue;
      if (this->Dirty[v])
      {
        this->Dirty[v] = 0;
        this->Best[v] = this->Cheapest(VH(v), threshold);
      }
      if (this->Best[v].halfedge >= 0)
        this->Queue.push_back(this->Best[v]);
    }
    std::sort(this->Queue.begin(), this->Queue.end());

    ++this->Stamp;
    size_t replaced = 0;
    for (const Candidate& candidate : this->Queue)
    {
      const HH h(candidate.halfedge);
      const VH from = this->Mesh.from_vertex_handle(h), to = this->Mesh.to_vertex_handle(h);
      if (this->Touched(from) || this->Touched(to))
        continue;
      if (!this->CollapseAllowed(h)) // the neighbour's one-ring changed in an earlier round
      {
        this->Dirty[from.idx()] = 1;
        continue;
      }
      this->Mesh.collapse(h);
      ++replaced;
      this->Best[from.idx()].halfedge = -1;
      this->Removed[from.idx()] = 1;
      this->Mark(to);
      ForEachOutgoing(this->Mesh, to, [&](HH g) {
        this->Mark(this->Mesh.to_vertex_handle(g));
        if (!this->Mesh.is_boundary(g))
          this->UpdateFace(this->Mesh.face_handle(g));
      });
    }
    return replaced;
  }

private:
  void Mark(VH vh)
  {
    this->Locked[vh.idx()] = this->Stamp;
    this->Dirty[vh.idx()] = 1;
  }

  void UpdateFace(SurfaceMesh::FaceHandle fh)
  {
    auto it = this->Mesh.cfv_iter(fh);
    const Vec3& a = this->Mesh.point(*it);
    const Vec3& b = this->Mesh.point(*++it);
    const Vec3& c = this->Mesh.point(*++it);
    Triangle(a, b, c, this->Area[fh.idx()], this->Normal[fh.idx()]);
  }

  /// Steps 1 to 3 for one vertex: no candidate (halfedge -1) on a border, at or above the
  /// threshold, or when no replacement is allowed.
  Candidate Cheapest(VH vh, double threshold)
  {
    Candidate none{ 0.0, 0.0, -1 };
    if (this->Mesh.is_boundary(vh) || this->Mesh.is_isolated(vh))
      return none;
    const double importance = this->VisualImportance(vh);
    if (importance >= threshold)
      return none;
    // The cheapest allowed replacement; a cost stops adding up once it exceeds the best so far
    // (its terms are not negative).
    double best = std::numeric_limits<double>::infinity();
    int bestHalfedge = -1;
    ForEachOutgoing(this->Mesh, vh, [&](HH h) {
      const double cost = this->ReplacementCost(vh, this->Mesh.to_vertex_handle(h), best);
      if (cost < best && this->CollapseAllowed(h))
      {
        best = cost;
        bestHalfedge = h.idx();
      }
    });
    if (bestHalfedge < 0)
      return none;
    return { best * importance, best, bestHalfedge };
  }

  /// The link condition for collapsing an inner vertex along h (from -> to): the two one-rings
  /// share exactly the two vertices opposite the edge, and both of those keep at least three
  /// neighbours. It is what OpenMesh's is_collapse_ok checks for this case, without its
  /// allocations (which took 40 % of the time).
  bool CollapseAllowed(HH h)
  {
    const VH from = this->Mesh.from_vertex_handle(h), to = this->Mesh.to_vertex_handle(h);
    const VH left = this->Mesh.to_vertex_handle(this->Mesh.next_halfedge_handle(h));
    const VH right = this->Mesh.to_vertex_handle(this->Mesh.next_halfedge_handle(this->Mesh.opposite_halfedge_handle(h)));
    if (left == right || this->Valence(left) <= 3 || this->Valence(right) <= 3)
      return false;
    ++this->RingStamp;
    ForEachOutgoing(this->Mesh, from, [&](HH g) { this->Ring[this->Mesh.to_vertex_handle(g).idx()] = this->RingStamp; });
    int shared = 0;
    ForEachOutgoing(this->Mesh, to, [&](HH g) { shared += this->Ring[this->Mesh.to_vertex_handle(g).idx()] == this->RingStamp; });
    return shared == 2;
  }

  int Valence(VH vh) const
  {
    int valence = 0;
    ForEachOutgoing(this->Mesh, vh, [&](HH) { ++valence; });
    return valence;
  }

  /// Eq. 4.19, 4.20.
  double VisualImportance(VH vh) const
  {
    Vec3 weighted(0, 0, 0);
    double area = 0.0;
    ForEachOutgoing(this->Mesh, vh, [&](HH h) {
      const int f = this->Mesh.face_handle(h).idx();
      weighted += this->Normal[f] * this->Area[f];
      area += this->Area[f];
    });
    return area > 0.0 ? 1.0 - weighted.norm() / area : 1.0;
  }

  /// Eq. 4.21 for replacing vh by wh; infinite when a triangle would turn over or collapse, or
  /// as soon as the sum exceeds \p bound.
  double ReplacementCost(VH vh, VH wh, double bound) const
  {
    const Vec3& target = this->Mesh.point(wh);
    double cost = 0.0;
    bool allowed = true;
    ForEachOutgoing(this->Mesh, vh, [&](HH g) {
      const VH x = this->Mesh.to_vertex_handle(g);
      const VH y = this->Mesh.to_vertex_handle(this->Mesh.next_halfedge_handle(g));
      if (!allowed || x == wh || y == wh)
        return; // the two triangles of the collapsed edge disappear
      const int t = this->Mesh.face_handle(g).idx();
      double area;
      Vec3 normal;
      Triangle(target, this->Mesh.point(x), this->Mesh.point(y), area, normal);
      const double alignment = normal | this->Normal[t];
      cost += 0.5 * (this->Area[t] + area) * (1.0 - alignment);
      allowed = area > 1e-12 * this->Area[t] && alignment > 0.0 && cost <= bound;
    });
    return allowed ? cost : std::numeric_limits<double>::infinity();
  }

  /// Does the vertex or its one-ring touch a region changed in this round?
  bool Touched(VH vh) const
  {
    bool touched = this->Locked[vh.idx()] == this->Stamp;
    ForEachOutgoing(this->Mesh, vh, [&](HH g) { touched = touched || this->Locked[this->Mesh.to_vertex_handle(g).idx()] == this->Stamp; });
    return touched;
  }

  SurfaceMesh& Mesh;
  std::vector<double> Area;
  std::vector<Vec3> Normal;
  std::vector<Candidate> Best, Queue;
  std::vector<char> Dirty, Removed;
  std::vector<uint32_t> Locked, Ring;
  uint32_t Stamp = 0, RingStamp = 0;
};

} // namespace

DecimationResult DecimateMesh(SurfaceMesh& mesh, double threshold)
{
  if (!(threshold > 0.0 && threshold <= 1.0))
    throw std::invalid_argument("The decimation threshold (visual importance) must be in (0, 1], got " +
                                std::to_string(threshold));
  DecimationResult result;
  result.verticesBefore = mesh.n_vertices();
  result.facesBefore = mesh.n_faces();
  Decimator decimator(mesh);
  while (const size_t replaced = decimator.Round(threshold))
  {
    result.collapses += replaced;
    ++result.rounds;
  }
  mesh.garbage_collection();
  result.verticesAfter = mesh.n_vertices();
  result.facesAfter = mesh.n_faces();
  return result;
}

} // namespace meshseg
