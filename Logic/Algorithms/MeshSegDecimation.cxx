#include "MeshSegDecimation.h"

#include <vtkMath.h>

#include <algorithm>
#include <array>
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

/// Garland and Heckbert's quadric of a set of planes n . x + d = 0, each weighted by its
/// triangle's area: the sum of squared distances is x^T A x + 2 b . x + c (A symmetric: xx, xy,
/// xz, yy, yz, zz).
struct Quadric
{
  std::array<double, 6> a{};
  Vec3 b{ 0, 0, 0 };
  double c = 0.0;

  void AddPlane(const Vec3& n, const Vec3& onPlane, double weight)
  {
    const double d = -(n | onPlane);
    const double m[6] = { n[0] * n[0], n[0] * n[1], n[0] * n[2], n[1] * n[1], n[1] * n[2], n[2] * n[2] };
    for (int i = 0; i < 6; ++i)
      this->a[i] += weight * m[i];
    this->b += n * (weight * d);
    this->c += weight * d * d;
  }
  Quadric& operator+=(const Quadric& other)
  {
    for (int i = 0; i < 6; ++i)
      this->a[i] += other.a[i];
    this->b += other.b;
    this->c += other.c;
    return *this;
  }
  Vec3 Times(const Vec3& x) const
  {
    return { a[0] * x[0] + a[1] * x[1] + a[2] * x[2], a[1] * x[0] + a[3] * x[1] + a[4] * x[2],
             a[2] * x[0] + a[4] * x[1] + a[5] * x[2] };
  }
  /// The minimum nearest to \p start: start moved along the eigenvectors of A whose eigenvalues
  /// are above 1e-5 of the largest; a flat or cylindrical neighbourhood leaves the other
  /// directions free, and the point stays where it was along them (on the benchmark's sphere,
  /// cut-offs of 1e-2, 1e-3 and 1e-5 gave Hausdorff distances of 0.084, 0.072 and 0.065 mm).
  Vec3 Minimum(const Vec3& start) const
  {
    double rows[3][3] = { { a[0], a[1], a[2] }, { a[1], a[3], a[4] }, { a[2], a[4], a[5] } };
    double vectors[3][3], values[3];
    double* rowPointers[3] = { rows[0], rows[1], rows[2] };
    double* vectorPointers[3] = { vectors[0], vectors[1], vectors[2] };
    if (!vtkMath::Jacobi(rowPointers, values, vectorPointers) || !(values[0] > 0.0))
      return start;
    const Vec3 gradient = this->Times(start) + this->b; // half the gradient at start
    Vec3 x = start;
    for (int k = 0; k < 3; ++k)
      if (values[k] > 1e-5 * values[0])
      {
        const Vec3 e(vectors[0][k], vectors[1][k], vectors[2][k]);
        x -= e * ((gradient | e) / values[k]);
      }
    return x;
  }
};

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
    , Quadrics(mesh.n_vertices())
  {
    for (const auto fh : mesh.faces())
    {
      this->UpdateFace(fh);
      for (const auto vh : mesh.fv_range(fh))
        this->Quadrics[vh.idx()].AddPlane(this->Normal[fh.idx()], mesh.point(vh), this->Area[fh.idx()]);
    }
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
      const Vec3 placed = this->Placement(h);
      this->Mesh.collapse(h);
      this->Mesh.set_point(to, placed);
      this->Quadrics[to.idx()] += this->Quadrics[from.idx()];
      ++replaced;
      this->Best[from.idx()].halfedge = -1;
      this->Removed[from.idx()] = 1;
      this->Mark(to);
      ForEachOutgoingHalfedge(this->Mesh, to, [&](HH g) {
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
    ForEachOutgoingHalfedge(this->Mesh, vh, [&](HH h) {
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
    ForEachOutgoingHalfedge(this->Mesh, from, [&](HH g) { this->Ring[this->Mesh.to_vertex_handle(g).idx()] = this->RingStamp; });
    int shared = 0;
    ForEachOutgoingHalfedge(this->Mesh, to, [&](HH g) { shared += this->Ring[this->Mesh.to_vertex_handle(g).idx()] == this->RingStamp; });
    return shared == 2;
  }

  int Valence(VH vh) const
  {
    int valence = 0;
    ForEachOutgoingHalfedge(this->Mesh, vh, [&](HH) { ++valence; });
    return valence;
  }

  /// Eq. 4.19, 4.20.
  double VisualImportance(VH vh) const
  {
    Vec3 weighted(0, 0, 0);
    double area = 0.0;
    ForEachOutgoingHalfedge(this->Mesh, vh, [&](HH h) {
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
    ForEachOutgoingHalfedge(this->Mesh, vh, [&](HH g) {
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

  /// Where the kept vertex of the collapse along h (from -> to) goes: the minimum of the two
  /// vertices' quadrics, which keeps the surface on the planes of the triangles they replaced
  /// (Garland and Heckbert; the thesis keeps the neighbour where it is, which on curved parts cuts
  /// the chord: docs/performance.md), unless there a triangle around either vertex would turn
  /// over or collapse, or the point is farther from the kept vertex than the removed one is, or the
  /// kept vertex is on a border; then the kept vertex' own position, which the cost has checked.
  Vec3 Placement(HH h) const
  {
    const VH from = this->Mesh.from_vertex_handle(h), to = this->Mesh.to_vertex_handle(h);
    const Vec3& kept = this->Mesh.point(to);
    if (this->Mesh.is_boundary(to))
      return kept; // a border stays where it is
    Quadric both = this->Quadrics[from.idx()];
    both += this->Quadrics[to.idx()];
    const Vec3 placed = both.Minimum(kept);
    if (!IsFinite(placed) || (placed - kept).norm() > (this->Mesh.point(from) - kept).norm())
      return kept;
    bool allowed = true;
    for (const VH centre : { from, to })
      ForEachOutgoingHalfedge(this->Mesh, centre, [&](HH g) {
        const VH x = this->Mesh.to_vertex_handle(g);
        const VH y = this->Mesh.to_vertex_handle(this->Mesh.next_halfedge_handle(g));
        if (!allowed || x == from || x == to || y == from || y == to)
          return; // the collapsed edge's two triangles disappear
        const int t = this->Mesh.face_handle(g).idx();
        double area;
        Vec3 normal;
        Triangle(placed, this->Mesh.point(x), this->Mesh.point(y), area, normal);
        allowed = area > 1e-12 * this->Area[t] && (normal | this->Normal[t]) > 0.0;
      });
    return allowed ? placed : kept;
  }

  /// Does the vertex or its one-ring touch a region changed in this round?
  bool Touched(VH vh) const
  {
    bool touched = this->Locked[vh.idx()] == this->Stamp;
    ForEachOutgoingHalfedge(this->Mesh, vh, [&](HH g) { touched = touched || this->Locked[this->Mesh.to_vertex_handle(g).idx()] == this->Stamp; });
    return touched;
  }

  SurfaceMesh& Mesh;
  std::vector<double> Area;
  std::vector<Vec3> Normal;
  std::vector<Candidate> Best, Queue;
  std::vector<char> Dirty, Removed;
  std::vector<uint32_t> Locked, Ring;
  uint32_t Stamp = 0, RingStamp = 0;
  std::vector<Quadric> Quadrics; // of the input's triangles around each vertex, summed over collapses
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
