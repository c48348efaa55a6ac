#include "MeshSegSliceCut.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace meshseg {

int SliceCut::FindByEdge(int edge) const
{
  const auto it = std::lower_bound(this->PointByEdge.begin(), this->PointByEdge.end(), std::make_pair(edge, -1));
  return it != this->PointByEdge.end() && it->first == edge ? it->second : -1;
}

int SliceCut::FindNearest(const Vec3& position, double* distance) const
{
  int nearest = -1;
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < this->points.size(); ++i)
  {
    const double d = (this->points[i].position - position).sqrnorm();
    if (d < best)
    {
      best = d;
      nearest = static_cast<int>(i);
    }
  }
  if (distance)
    *distance = std::sqrt(best);
  return nearest;
}

std::vector<Vec3> SliceCut::PolylinePositions(int polyline) const
{
  const CutPolyline& line = this->polylines.at(polyline);
  std::vector<Vec3> positions;
  positions.reserve(line.size);
  for (int p = line.first, n = 0; n < line.size; p = this->points[p].next, ++n)
    positions.push_back(this->points[p].position);
  return positions;
}

SliceCutter::SliceCutter(const SurfaceMesh& mesh, const Vec3& normal, double binWidth)
  : Mesh(&mesh), Normal(normal), BinWidth(binWidth)
{
  if (!(binWidth > 0.0) || !std::isfinite(binWidth))
    throw std::invalid_argument("SliceCutter: the bin width must be positive");
  if (std::abs(normal.norm() - 1.0) > 1e-9)
    throw std::invalid_argument("SliceCutter: the plane normal must be a unit vector");
  this->Rebuild();
}

void SliceCutter::Rebind(const SurfaceMesh& copy)
{
  if (&copy == this->Mesh)
    return;
  if (copy.n_faces() != this->FaceStamp.size() || copy.n_edges() != this->EdgeStamp.size()) // as indexed
    throw std::logic_error("SliceCutter::Rebind: not a copy of the indexed mesh");
  this->Mesh = &copy;
}

long long SliceCutter::BinOf(double s) const
{
  return static_cast<long long>(std::floor((s - this->Base) / this->BinWidth));
}

void SliceCutter::Rebuild()
{
  double lower = std::numeric_limits<double>::infinity(), upper = -lower;
  for (const auto vh : this->Mesh->vertices())
  {
    const double s = this->Normal | this->Mesh->point(vh);
    lower = std::min(lower, s);
    upper = std::max(upper, s);
  }
  if (this->Mesh->n_vertices() == 0)
    lower = upper = 0.0;
  // A margin of a quarter of the extent on both sides, so that moving vertices rarely leave it.
  const double margin = 0.25 * (upper - lower) + this->BinWidth;
  this->Base = lower - margin;
  const auto count = static_cast<size_t>(std::ceil((upper - lower + 2 * margin) / this->BinWidth)) + 1;
  this->Bins.assign(count, {});
  this->BinStale.assign(count, 0);
  this->FaceStamp.assign(this->Mesh->n_faces(), 0);
  this->FaceRange.assign(this->Mesh->n_faces(), { 0, -1 });
  for (const auto fh : this->Mesh->faces())
  {
    std::array<int, 3> corners;
    auto h = this->Mesh->halfedge_handle(fh);
    for (int c = 0; c < 3; ++c, h = this->Mesh->next_halfedge_handle(h))
      corners[c] = this->Mesh->to_vertex_handle(h).idx();
    long long first, last;
    this->FaceBins(corners, first, last); // inside: the range covers every vertex
    this->AddEntries(fh.idx(), first, last);
  }
  this->EdgeStamp.assign(this->Mesh->n_edges(), 0);
  this->EdgePoint.assign(this->Mesh->n_edges(), -1);
  this->CutStamp = 0;
}

bool SliceCutter::FaceBins(const std::array<int, 3>& corners, long long& first, long long& last) const
{
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  const OpenMesh::Vec3d* points = this->Mesh->points();
  for (int v : corners)
  {
    const double s = this->Normal | points[v];
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  }
  first = this->BinOf(lo);
  last = this->BinOf(hi);
  return first >= 0 && last < static_cast<long long>(this->Bins.size());
}

void SliceCutter::AddEntries(int face, long long first, long long last)
{
  const uint32_t stamp = this->FaceStamp[face];
  for (long long b = first; b <= last; ++b)
    this->Bins[b].push_back({ face, stamp });
  this->FaceRange[face] = { static_cast<int>(first), static_cast<int>(last) };
}

void SliceCutter::VerticesMoved(const std::vector<int>& vertices)
{
  this->PatchBuilder.Build(*this->Mesh, vertices, this->Patch);
  this->VerticesMoved(this->Patch);
}

void SliceCutter::VerticesMoved(const VertexPatch& patch)
{
  if (this->FaceStamp.size() != this->Mesh->n_faces() || this->EdgeStamp.size() != this->Mesh->n_edges())
    return this->Rebuild(); // the topology changed
  std::vector<int> touchedBins;
  for (size_t i = 0; i < patch.faces.size(); ++i)
  {
    const int f = patch.faces[i];
    long long first, last;
    if (!this->FaceBins(patch.corners[i], first, last))
      return this->Rebuild(); // a vertex left the indexed range
    const auto [oldFirst, oldLast] = this->FaceRange[f];
    if (first == oldFirst && last == oldLast)
      continue; // still in the same bins: its entries stay valid
    // The old entries become stale; they are dropped when they outnumber a bin's live ones.
    for (int b = oldFirst; b <= oldLast; ++b)
    {
      ++this->BinStale[b];
      touchedBins.push_back(b);
    }
    ++this->FaceStamp[f];
    this->AddEntries(f, first, last);
  }
  for (int b : touchedBins)
  {
    std::vector<Entry>& bin = this->Bins[b];
    if (2 * this->BinStale[b] <= bin.size())
      continue;
    bin.erase(std::remove_if(bin.begin(), bin.end(), [&](const Entry& e) { return e.stamp != this->FaceStamp[e.face]; }),
              bin.end());
    this->BinStale[b] = 0;
  }
}

SliceCut SliceCutter::Cut(double offset) const
{
  SliceCut cut;
  const long long bin = this->BinOf(offset);
  if (bin < 0 || bin >= static_cast<long long>(this->Bins.size()))
    return cut; // every face lies inside the indexed range
  if (++this->CutStamp == 0)
  {
    std::fill(this->EdgeStamp.begin(), this->EdgeStamp.end(), 0);
    this->CutStamp = 1;
  }

  // 1. One point per crossed edge; each crossed face links the point where its boundary goes from
  // below to above the plane to the point where it goes from above to below. Across an edge the
  // neighbouring face sees the opposite direction, so the links chain consistently.
  struct RawPoint
  {
    Vec3 position;
    int edge, vertex;
    int next = -1, previous = -1;
  };
  std::vector<RawPoint> raw;
  raw.reserve(this->Bins[bin].size());
  const SurfaceMesh& mesh = *this->Mesh;
  auto side = [&](SurfaceMesh::VertexHandle v) { return this->Normal | mesh.point(v); };
  auto pointOf = [&](SurfaceMesh::HalfedgeHandle h, double sFrom, double sTo) {
    const int edge = mesh.edge_handle(h).idx();
    if (this->EdgeStamp[edge] == this->CutStamp)
      return this->EdgePoint[edge];
    // Interpolate from the upper end, so that an upper end on the plane is returned exactly.
    auto from = mesh.from_vertex_handle(h), to = mesh.to_vertex_handle(h);
    double sUpper = sFrom, sLower = sTo;
    if (sFrom < offset)
    {
      std::swap(from, to);
      std::swap(sUpper, sLower);
    }
    RawPoint point;
    point.edge = edge;
    point.vertex = sUpper == offset ? from.idx() : -1;
    const double t = (sUpper - offset) / (sUpper - sLower);
    point.position = point.vertex >= 0 ? mesh.point(from) : mesh.point(from) + (mesh.point(to) - mesh.point(from)) * t;
    raw.push_back(point);
    this->EdgeStamp[edge] = this->CutStamp;
    this->EdgePoint[edge] = static_cast<int>(raw.size()) - 1;
    return this->EdgePoint[edge];
  };
  for (const Entry& entry : this->Bins[bin])
  {
    if (entry.stamp != this->FaceStamp[entry.face])
      continue;
    SurfaceMesh::HalfedgeHandle h[3];
    double s[3];
    h[0] = mesh.halfedge_handle(SurfaceMesh::FaceHandle(entry.face));
    h[1] = mesh.next_halfedge_handle(h[0]);
    h[2] = mesh.next_halfedge_handle(h[1]);
    for (int i = 0; i < 3; ++i)
      s[i] = side(mesh.from_vertex_handle(h[i]));
    int upward = -1, downward = -1;
    for (int i = 0; i < 3; ++i)
    {
      const bool fromBelow = s[i] < offset, toBelow = s[(i + 1) % 3] < offset;
      if (fromBelow && !toBelow)
        upward = i;
      else if (!fromBelow && toBelow)
        downward = i;
    }
    if (upward < 0)
      continue;
    const int a = pointOf(h[upward], s[upward], s[(upward + 1) % 3]);
    const int b = pointOf(h[downward], s[downward], s[(downward + 1) % 3]);
    raw[a].next = b;
    raw[b].previous = a;
  }

  // 2. Walk the chains: open ones from their first point, then the loops. Consecutive points at
  // the same on-plane vertex become one cut point; every edge of the run maps to it.
  std::vector<char> visited(raw.size(), 0);
  std::vector<std::pair<int, int>>& byEdge = cut.PointByEdge;
  byEdge.reserve(raw.size());
  auto emit = [&](int start, bool closed) {
    const int first = static_cast<int>(cut.points.size());
    const size_t firstPair = byEdge.size();
    for (int p = start; p >= 0 && !visited[p]; p = raw[p].next)
    {
      visited[p] = 1;
      const int vertex = raw[p].vertex;
      if (static_cast<int>(cut.points.size()) > first && vertex >= 0 && vertex == cut.points.back().vertex)
      {
        byEdge.emplace_back(raw[p].edge, static_cast<int>(cut.points.size()) - 1);
        continue;
      }
      CutPoint point;
      point.position = raw[p].position;
      point.edge = raw[p].edge;
      point.vertex = vertex;
      cut.points.push_back(point);
      byEdge.emplace_back(raw[p].edge, static_cast<int>(cut.points.size()) - 1);
    }
    int n = static_cast<int>(cut.points.size()) - first;
    if (closed && n > 1 && cut.points.back().vertex >= 0 && cut.points.back().vertex == cut.points[first].vertex)
    {
      const int last = first + n - 1;
      for (size_t i = firstPair; i < byEdge.size(); ++i)
        if (byEdge[i].second == last)
          byEdge[i].second = first;
      cut.points.pop_back();
      --n;
    }
    if (n < (closed ? 3 : 2))
    {
      cut.points.resize(first); // a touching point or a slit, as case (a) of figure 4.5
      byEdge.resize(firstPair);
      return;
    }
    const int polyline = static_cast<int>(cut.polylines.size());
    for (int i = 0; i < n; ++i)
    {
      CutPoint& point = cut.points[first + i];
      point.polyline = polyline;
      point.previous = i > 0 ? first + i - 1 : (closed ? first + n - 1 : -1);
      point.next = i + 1 < n ? first + i + 1 : (closed ? first : -1);
    }
    cut.polylines.push_back({ first, n, closed });
  };
  for (size_t p = 0; p < raw.size(); ++p)
    if (raw[p].previous < 0 && !visited[p])
      emit(static_cast<int>(p), false);
  for (size_t p = 0; p < raw.size(); ++p)
    if (!visited[p])
      emit(static_cast<int>(p), true);
  std::sort(byEdge.begin(), byEdge.end());
  return cut;
}

} // namespace meshseg
