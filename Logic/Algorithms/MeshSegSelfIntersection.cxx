#include "MeshSegSelfIntersection.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace meshseg {

namespace {

bool BoxesOverlap(const std::array<double, 6>& a, const std::array<double, 6>& b)
{
  return a[0] <= b[3] && b[0] <= a[3] && a[1] <= b[4] && b[1] <= a[4] && a[2] <= b[5] && b[2] <= a[5];
}

using P = OpenMesh::Vec3d;

/// Six times the signed volume of tetrahedron (a, b, c, d).
double Orient(const P& a, const P& b, const P& c, const P& d)
{
  return ((b - a) % (c - a)) | (d - a);
}

/// Does segment pq properly cross triangle abc? Every orientation must be clear of zero by more
/// than \p eps (a relative rounding bound): a configuration that only touches within rounding (a
/// vertex on the other triangle's plane, or on the line of one of its edges) is not a crossing.
/// Midpoint splits make such configurations exactly, and inclusive tests then disagree with
/// themselves from one rounding to the next.
bool SegmentCrossesTriangle(const P& p, const P& q, const P& a, const P& b, const P& c, double eps)
{
  const double dp = Orient(a, b, c, p), dq = Orient(a, b, c, q);
  if (!((dp > eps && dq < -eps) || (dp < -eps && dq > eps)))
    return false;
  const double s1 = Orient(p, q, a, b), s2 = Orient(p, q, b, c), s3 = Orient(p, q, c, a);
  return (s1 > eps && s2 > eps && s3 > eps) || (s1 < -eps && s2 < -eps && s3 < -eps);
}

/// Do two coplanar triangles overlap with some area? Tested in the plane of the normal's dominant
/// axis: an edge of one properly crosses an edge of the other, or a corner lies inside the other.
bool CoplanarTrianglesOverlap(const P t[3], const P u[3], const P& normal, double eps)
{
  int drop = 0;
  for (int d = 1; d < 3; ++d)
    if (std::abs(normal[d]) > std::abs(normal[drop]))
      drop = d;
  const int x = (drop + 1) % 3, y = (drop + 2) % 3;
  auto cross = [&](const P& o, const P& a, const P& b) { return (a[x] - o[x]) * (b[y] - o[y]) - (a[y] - o[y]) * (b[x] - o[x]); };
  auto segmentsCross = [&](const P& a, const P& b, const P& c, const P& d) {
    const double d1 = cross(c, d, a), d2 = cross(c, d, b), d3 = cross(a, b, c), d4 = cross(a, b, d);
    return ((d1 > eps && d2 < -eps) || (d1 < -eps && d2 > eps)) && ((d3 > eps && d4 < -eps) || (d3 < -eps && d4 > eps));
  };
  auto inside = [&](const P& p, const P tri[3]) {
    const double a = cross(tri[0], tri[1], p), b = cross(tri[1], tri[2], p), c = cross(tri[2], tri[0], p);
    return (a > eps && b > eps && c > eps) || (a < -eps && b < -eps && c < -eps);
  };
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (segmentsCross(t[i], t[(i + 1) % 3], u[j], u[(j + 1) % 3]))
        return true;
  for (int i = 0; i < 3; ++i)
    if (inside(t[i], u) || inside(u[i], t))
      return true;
  return false;
}

bool ShareVertex(const std::array<int, 3>& a, const std::array<int, 3>& b)
{
  for (int u : a)
    for (int v : b)
      if (u == v)
        return true;
  return false;
}

} // namespace

bool TrianglesIntersect(const OpenMesh::Vec3d t[3], const OpenMesh::Vec3d u[3])
{
  const P normal = (t[1] - t[0]) % (t[2] - t[0]);
  double scale = 0.0;
  for (int i = 0; i < 3; ++i)
    scale = std::max({ scale, (t[i] - t[(i + 1) % 3]).norm(), (u[i] - u[(i + 1) % 3]).norm() });
  const double eps = 1e-12 * scale * scale * scale; // volumes: relative to the size cubed
  bool coplanar = true;
  for (int i = 0; i < 3; ++i)
    coplanar = coplanar && std::abs(Orient(t[0], t[1], t[2], u[i])) <= eps;
  if (coplanar)
    return normal.sqrnorm() > 0.0 && CoplanarTrianglesOverlap(t, u, normal, 1e-12 * scale * scale);
  for (int i = 0; i < 3; ++i)
    if (SegmentCrossesTriangle(t[i], t[(i + 1) % 3], u[0], u[1], u[2], eps) ||
        SegmentCrossesTriangle(u[i], u[(i + 1) % 3], t[0], t[1], t[2], eps))
      return true;
  return false;
}

size_t SelfIntersectionFinder::CountChanged(const SurfaceMesh& mesh, const std::vector<int>& changedFaces, size_t limit)
{
  return this->Find(mesh, changedFaces, limit, nullptr);
}

std::vector<std::array<int, 2>> SelfIntersectionFinder::IntersectingPairs(const SurfaceMesh& mesh,
                                                                          const std::vector<int>& changedFaces)
{
  std::vector<std::array<int, 2>> pairs;
  this->Find(mesh, changedFaces, std::numeric_limits<size_t>::max(), &pairs);
  return pairs;
}

size_t SelfIntersectionFinder::Find(const SurfaceMesh& mesh, const std::vector<int>& changedFaces, size_t limit,
                                    std::vector<std::array<int, 2>>* pairs)
{
  const size_t faceCount = mesh.n_faces();
  if (faceCount < 2 || changedFaces.empty() || limit == 0)
    return 0;
  if (this->Changed.size() != faceCount)
  {
    this->Changed.assign(faceCount, 0);
    this->Stamp = 0;
  }
  if (++this->Stamp == 0)
  {
    std::fill(this->Changed.begin(), this->Changed.end(), 0);
    this->Stamp = 1;
  }
  const uint32_t changedStamp = this->Stamp;

  // Corners of every face, by plain halfedge steps; boxes only where needed.
  this->Corners.resize(faceCount);
  this->Boxes.resize(faceCount);
  for (size_t f = 0; f < faceCount; ++f)
  {
    auto h = mesh.halfedge_handle(SurfaceMesh::FaceHandle(static_cast<int>(f)));
    for (int c = 0; c < 3; ++c, h = mesh.next_halfedge_handle(h))
      this->Corners[f][c] = mesh.to_vertex_handle(h).idx();
  }
  const OpenMesh::Vec3d* points = mesh.points();
  auto computeBox = [&](int f) {
    auto& box = this->Boxes[f];
    box = { INFINITY, INFINITY, INFINITY, -INFINITY, -INFINITY, -INFINITY };
    for (int corner : this->Corners[f])
      for (int d = 0; d < 3; ++d)
      {
        box[d] = std::min(box[d], points[corner][d]);
        box[d + 3] = std::max(box[d + 3], points[corner][d]);
      }
  };

  // The region: the changed faces' box; the cell: their mean extent.
  std::array<double, 6> region = { INFINITY, INFINITY, INFINITY, -INFINITY, -INFINITY, -INFINITY };
  double extentSum = 0.0;
  for (int f : changedFaces)
  {
    this->Changed[f] = changedStamp;
    computeBox(f);
    const auto& box = this->Boxes[f];
    for (int d = 0; d < 3; ++d)
    {
      region[d] = std::min(region[d], box[d]);
      region[d + 3] = std::max(region[d + 3], box[d + 3]);
      extentSum += box[d + 3] - box[d];
    }
  }
  if (!std::isfinite(extentSum))
    return 0; // non-finite coordinates are refused elsewhere; nothing here is comparable
  // The members: a face's box misses the region exactly when all its corners lie beyond one of
  // the region's sides (one bit per side and vertex).
  this->Outside.resize(mesh.n_vertices());
  for (size_t v = 0; v < this->Outside.size(); ++v)
  {
    uint8_t bits = 0;
    for (int d = 0; d < 3; ++d)
      bits |= static_cast<uint8_t>((points[v][d] < region[d] ? 1 : 0) << d | (points[v][d] > region[d + 3] ? 1 : 0) << (d + 3));
    this->Outside[v] = bits;
  }
  this->Members.clear();
  for (size_t f = 0; f < faceCount; ++f)
  {
    const auto& corners = this->Corners[f];
    if (this->Changed[f] == changedStamp)
      this->Members.push_back(static_cast<int>(f));
    else if ((this->Outside[corners[0]] & this->Outside[corners[1]] & this->Outside[corners[2]]) == 0)
    {
      computeBox(static_cast<int>(f));
      this->Members.push_back(static_cast<int>(f));
    }
  }

  double cell = std::max(extentSum / (3.0 * changedFaces.size()), 1e-9);
  std::array<long long, 3> cells;
  for (;;) // at most about four cells per member face
  {
    double total = 1.0;
    for (int d = 0; d < 3; ++d)
      total *= std::max(1.0, std::ceil((region[d + 3] - region[d]) / cell));
    if (total <= 4.0 * static_cast<double>(this->Members.size()) + 64.0)
      break;
    cell *= 1.5;
  }
  for (int d = 0; d < 3; ++d)
    cells[d] = std::max(1LL, static_cast<long long>(std::ceil((region[d + 3] - region[d]) / cell)));
  auto range = [&](const std::array<double, 6>& box, std::array<long long, 6>& r) {
    for (int d = 0; d < 3; ++d)
    {
      r[d] = std::clamp(static_cast<long long>(std::floor((box[d] - region[d]) / cell)), 0LL, cells[d] - 1);
      r[d + 3] = std::clamp(static_cast<long long>(std::floor((box[d + 3] - region[d]) / cell)), 0LL, cells[d] - 1);
    }
  };
  auto forEachCell = [&](const std::array<long long, 6>& r, auto&& visit) {
    for (long long k = r[2]; k <= r[5]; ++k)
      for (long long j = r[1]; j <= r[4]; ++j)
        for (long long i = r[0]; i <= r[3]; ++i)
          visit(static_cast<size_t>((k * cells[1] + j) * cells[0] + i));
  };
  // Compressed rows: count, prefix sum, fill.
  const size_t cellCount = static_cast<size_t>(cells[0] * cells[1] * cells[2]);
  this->CellStart.assign(cellCount + 1, 0);
  std::array<long long, 6> r;
  for (int f : this->Members)
  {
    range(this->Boxes[f], r);
    forEachCell(r, [&](size_t c) { ++this->CellStart[c + 1]; });
  }
  std::partial_sum(this->CellStart.begin(), this->CellStart.end(), this->CellStart.begin());
  this->Entries.resize(static_cast<size_t>(this->CellStart.back()));
  std::vector<int> fill(this->CellStart.begin(), this->CellStart.end() - 1);
  for (int f : this->Members)
  {
    range(this->Boxes[f], r);
    const CellEntry entry{ this->Boxes[f], this->Corners[f],
                           { static_cast<int>(r[0]), static_cast<int>(r[1]), static_cast<int>(r[2]) }, f,
                           this->Changed[f] == changedStamp };
    forEachCell(r, [&](size_t c) { this->Entries[static_cast<size_t>(fill[c]++)] = entry; });
  }

  // The pairs of each cell with a changed face, each pair in the one cell that holds the lower
  // corner of its boxes' overlap.
  size_t intersections = 0;
  for (int k = 0; k < cells[2]; ++k)
    for (int j = 0; j < cells[1]; ++j)
      for (int i = 0; i < cells[0]; ++i)
      {
        const size_t c = static_cast<size_t>((k * cells[1] + j) * cells[0] + i);
        const CellEntry* first = this->Entries.data() + this->CellStart[c];
        const size_t count = static_cast<size_t>(this->CellStart[c + 1] - this->CellStart[c]);
        if (count < 2)
          continue;
        // Per entry: the axes along which its box starts in this cell (bits 0 to 2), and whether
        // its face changed (bit 3). The overlap's lower corner lies in this cell when, along each
        // axis, one of the two boxes starts here; a pair counts when one of its faces changed.
        this->Keys.resize(count);
        for (size_t e = 0; e < count; ++e)
          this->Keys[e] = static_cast<uint8_t>((first[e].firstCell[0] == i ? 1 : 0) | (first[e].firstCell[1] == j ? 2 : 0) |
                                               (first[e].firstCell[2] == k ? 4 : 0) | (first[e].changed ? 8 : 0));
        for (size_t ea = 0; ea < count; ++ea)
          for (size_t eb = ea + 1; eb < count; ++eb)
          {
            if ((this->Keys[ea] | this->Keys[eb]) != 15)
              continue;
            const CellEntry* a = first + ea;
            const CellEntry* b = first + eb;
            if (!BoxesOverlap(a->box, b->box) || ShareVertex(a->corners, b->corners))
              continue;
            const P t[3] = { points[a->corners[0]], points[a->corners[1]], points[a->corners[2]] };
            const P u[3] = { points[b->corners[0]], points[b->corners[1]], points[b->corners[2]] };
            if (!TrianglesIntersect(t, u))
              continue;
            if (pairs)
              pairs->push_back({ std::min(a->face, b->face), std::max(a->face, b->face) });
            if (++intersections >= limit)
              return intersections;
          }
      }
  return intersections;
}

size_t SelfIntersectionFinder::CountAll(const SurfaceMesh& mesh)
{
  std::vector<int> all(mesh.n_faces());
  std::iota(all.begin(), all.end(), 0);
  return this->CountChanged(mesh, all);
}

size_t CountSelfIntersections(const SurfaceMesh& mesh)
{
  SelfIntersectionFinder finder;
  return finder.CountAll(mesh);
}

std::vector<int> FacesAroundVertices(const SurfaceMesh& mesh, const std::vector<int>& vertices)
{
  std::vector<char> seen(mesh.n_faces(), 0);
  std::vector<int> faces;
  for (int v : vertices)
    for (const auto fh : mesh.vf_range(SurfaceMesh::VertexHandle(v)))
      if (!seen[fh.idx()])
      {
        seen[fh.idx()] = 1;
        faces.push_back(fh.idx());
      }
  return faces;
}

} // namespace meshseg
