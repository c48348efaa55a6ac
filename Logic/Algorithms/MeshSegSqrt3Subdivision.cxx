#include "MeshSegSqrt3Subdivision.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace meshseg {

namespace {

using Vec3 = OpenMesh::Vec3d;
using EH = SurfaceMesh::EdgeHandle;
using FH = SurfaceMesh::FaceHandle;
using VH = SurfaceMesh::VertexHandle;
using HH = SurfaceMesh::HalfedgeHandle;

const char* const CounterName = "meshseg.sqrt3_counter";

/// The kept-edge counters of step 3, an edge property of the mesh added at the first write (a
/// mesh without border or feature edges never gets one).
class EdgeCounters
{
public:
  explicit EdgeCounters(SurfaceMesh& mesh) : Mesh(mesh) { this->Present = mesh.get_property_handle(this->Handle, CounterName); }
  int Get(EH eh) const { return this->Present ? this->Mesh.property(this->Handle, eh) : 0; }
  void Set(EH eh, int value)
  {
    if (!this->Present)
    {
      this->Mesh.add_property(this->Handle, CounterName); // new values are 0
      this->Present = true;
    }
    this->Mesh.property(this->Handle, eh) = value;
  }

private:
  SurfaceMesh& Mesh;
  OpenMesh::EPropHandleT<int> Handle;
  bool Present = false;
};

Vec3 UnitFaceNormal(const SurfaceMesh& mesh, FH fh)
{
  auto it = mesh.cfv_iter(fh);
  const Vec3& a = mesh.point(*it);
  const Vec3& b = mesh.point(*++it);
  const Vec3& c = mesh.point(*++it);
  const Vec3 n = (b - a) % (c - a);
  const double length = n.norm();
  return length > 0.0 ? n / length : n;
}

// Triangle-specialised connectivity updates for the two operations of every step. OpenMesh's
// general split(FaceHandle, VertexHandle) and flip(EdgeHandle) do the same with a handle check at
// each step; these made the uniform step faster than OpenMesh's Sqrt3T instead of level with it
// (docs/performance.md).

/// Make halfedges x -> y -> z -> x the boundary of face f.
void LinkTriangle(SurfaceMesh& mesh, FH f, HH x, HH y, HH z)
{
  mesh.set_next_halfedge_handle(x, y);
  mesh.set_next_halfedge_handle(y, z);
  mesh.set_next_halfedge_handle(z, x);
  mesh.set_face_handle(x, f);
  mesh.set_face_handle(y, f);
  mesh.set_face_handle(z, f);
  mesh.set_halfedge_handle(f, x);
}

/// The 1-to-3 split of triangle fh at the new vertex centre: (a, b, c) becomes (a, b, centre),
/// (b, c, centre) and (c, a, centre); fh stays the first.
void SplitTriangle(SurfaceMesh& mesh, FH fh, VH centre)
{
  const HH h0 = mesh.halfedge_handle(fh), h1 = mesh.next_halfedge_handle(h0), h2 = mesh.next_halfedge_handle(h1);
  const VH a = mesh.from_vertex_handle(h0), b = mesh.to_vertex_handle(h0), c = mesh.to_vertex_handle(h1);
  const HH toA = mesh.new_edge(centre, a), fromA = mesh.opposite_halfedge_handle(toA); // centre -> a, a -> centre
  const HH toB = mesh.new_edge(centre, b), fromB = mesh.opposite_halfedge_handle(toB);
  const HH toC = mesh.new_edge(centre, c), fromC = mesh.opposite_halfedge_handle(toC);
  const FH f1 = mesh.new_face(), f2 = mesh.new_face();
  LinkTriangle(mesh, fh, h0, fromB, toA);
  LinkTriangle(mesh, f1, h1, fromC, toB);
  LinkTriangle(mesh, f2, h2, fromA, toC);
  mesh.set_halfedge_handle(centre, toA);
}

/// Turn the inner edge between triangles (a, b, c0) and (b, a, c1) into the edge (c0, c1).
void FlipEdge(SurfaceMesh& mesh, EH eh)
{
  const HH h = mesh.halfedge_handle(eh, 0), o = mesh.halfedge_handle(eh, 1); // a -> b, b -> a
  const HH hn = mesh.next_halfedge_handle(h), hp = mesh.next_halfedge_handle(hn); // b -> c0, c0 -> a
  const HH on = mesh.next_halfedge_handle(o), op = mesh.next_halfedge_handle(on); // a -> c1, c1 -> b
  const VH a = mesh.to_vertex_handle(o), b = mesh.to_vertex_handle(h);
  const VH c0 = mesh.to_vertex_handle(hn), c1 = mesh.to_vertex_handle(on);
  const FH f0 = mesh.face_handle(h), f1 = mesh.face_handle(o);
  if (mesh.halfedge_handle(a) == h)
    mesh.set_halfedge_handle(a, on);
  if (mesh.halfedge_handle(b) == o)
    mesh.set_halfedge_handle(b, hn);
  mesh.set_vertex_handle(h, c0); // now c1 -> c0
  mesh.set_vertex_handle(o, c1); // now c0 -> c1
  LinkTriangle(mesh, f0, h, hp, on); // (c1, c0, a)
  LinkTriangle(mesh, f1, o, op, hn); // (c0, c1, b)
}

/// The angle between the normals of the edge's two triangles (radians); 0 for a border edge.
double DihedralAngle(const SurfaceMesh& mesh, EH eh)
{
  if (mesh.is_boundary(eh))
    return 0.0;
  const Vec3 n0 = UnitFaceNormal(mesh, mesh.face_handle(mesh.halfedge_handle(eh, 0)));
  const Vec3 n1 = UnitFaceNormal(mesh, mesh.face_handle(mesh.halfedge_handle(eh, 1)));
  return std::acos(std::clamp(n0 | n1, -1.0, 1.0));
}

/// Eq. 4.16, and the (1 - a) and a/n of eq. 4.15 by valence.
struct RelaxationWeights
{
  std::vector<double> own, neighbour;
  void Ensure(size_t valence)
  {
    while (own.size() <= valence)
    {
      const double n = static_cast<double>(own.size());
      const double alpha = n > 0 ? (4.0 - 2.0 * std::cos(2.0 * M_PI / n)) / 9.0 : 0.0;
      own.push_back(1.0 - alpha);
      neighbour.push_back(n > 0 ? alpha / n : 0.0);
    }
  }
};

/// One step over the marked edges (all of them when edges is null), see the header.
SubdivisionResult Step(SurfaceMesh& mesh, const std::vector<int>* edges, double featureAngle)
{
  SubdivisionResult result;
  result.steps = 1;
  EdgeCounters counter(mesh);
  const size_t vertexCount = mesh.n_vertices(), edgeCount = mesh.n_edges(), faceCount = mesh.n_faces();
  const bool keepFeatures = featureAngle > 0.0 && featureAngle < M_PI;

  // Which edges are kept whole (border, feature), and which vertices therefore stay.
  std::vector<char> kept(edgeCount, 0), pinned(vertexCount, 0);
  for (const auto eh : mesh.edges())
  {
    const bool border = mesh.is_boundary(eh);
    if (border || (keepFeatures && DihedralAngle(mesh, eh) > featureAngle))
    {
      kept[eh.idx()] = 1;
      const auto h = mesh.halfedge_handle(eh, 0);
      pinned[mesh.from_vertex_handle(h).idx()] = pinned[mesh.to_vertex_handle(h).idx()] = 1;
    }
  }

  std::vector<char> splitFace(edges ? faceCount : 0, 0);
  if (edges)
    for (int e : *edges)
      for (int side = 0; side < 2; ++side)
      {
        const auto h = mesh.halfedge_handle(EH(e), side);
        if (!mesh.is_boundary(h))
          splitFace[mesh.face_handle(h).idx()] = 1;
      }
  // Only the old vertices inside the refined region move: all their triangles are split.
  auto inside = [&](VH vh) {
    if (!edges)
      return true;
    for (const auto fh : mesh.vf_range(vh))
      if (!splitFace[fh.idx()])
        return false;
    return true;
  };

  // Eq. 4.15, 4.16 from the positions before the step.
  RelaxationWeights weights;
  std::vector<std::pair<int, Vec3>> relaxed;
  for (const auto vh : mesh.vertices())
  {
    if (pinned[vh.idx()] || mesh.is_isolated(vh) || !inside(vh))
      continue;
    Vec3 sum(0, 0, 0);
    size_t valence = 0;
    const auto first = mesh.halfedge_handle(vh);
    auto h = first;
    do // the one-ring by plain halfedge steps (the circulators check every handle)
    {
      sum += mesh.point(mesh.to_vertex_handle(h));
      ++valence;
      h = mesh.next_halfedge_handle(mesh.opposite_halfedge_handle(h));
    } while (h != first);
    weights.Ensure(valence);
    relaxed.emplace_back(vh.idx(), mesh.point(vh) * weights.own[valence] + sum * weights.neighbour[valence]);
  }

  // 1-to-3 splits at the centres (eq. 4.14); each adds a vertex, three edges and two faces, and a
  // kept edge split at its thirds two vertices, four edges and two faces.
  const size_t splits = edges ? static_cast<size_t>(std::count(splitFace.begin(), splitFace.end(), 1)) : faceCount;
  size_t thirds = 0;
  auto dueForThirds = [&](int e) { return kept[e] && counter.Get(EH(e)) % 2 == 1; };
  if (edges)
    thirds = static_cast<size_t>(std::count_if(edges->begin(), edges->end(), dueForThirds));
  else
    for (size_t e = 0; e < edgeCount; ++e)
      thirds += dueForThirds(static_cast<int>(e));
  mesh.reserve(vertexCount + splits + 2 * thirds, edgeCount + 3 * splits + 4 * thirds, faceCount + 2 * splits + 2 * thirds);
  for (size_t f = 0; f < faceCount; ++f)
  {
    if (edges && !splitFace[f])
      continue;
    const FH fh(static_cast<int>(f));
    auto it = mesh.cfv_iter(fh);
    const Vec3& a = mesh.point(*it);
    const Vec3& b = mesh.point(*++it);
    const Vec3& c = mesh.point(*++it);
    const VH centre = mesh.add_vertex((a + b + c) / 3.0);
    SplitTriangle(mesh, fh, centre);
    ++result.splitFaces;
  }

  // Flip the edges of E; count, and split at the thirds, the kept ones (eq. 4.17, 4.18).
  auto visit = [&](int e) {
    const EH eh(e);
    if (!kept[e])
    {
      // Both its triangles were split: the flip joins their two new centres, unless an earlier
      // flip already did (two triangles sharing two edges, a degenerate "pillow").
      const VH c0 = mesh.to_vertex_handle(mesh.next_halfedge_handle(mesh.halfedge_handle(eh, 0)));
      const VH c1 = mesh.to_vertex_handle(mesh.next_halfedge_handle(mesh.halfedge_handle(eh, 1)));
      if (!mesh.find_halfedge(c0, c1).is_valid())
      {
        FlipEdge(mesh, eh);
        ++result.flippedEdges;
      }
      return;
    }
    const int count = counter.Get(eh);
    if (dueForThirds(e))
    {
      const auto h = mesh.halfedge_handle(eh, 0);
      const VH vi = mesh.from_vertex_handle(h), vj = mesh.to_vertex_handle(h);
      const Vec3 pi = mesh.point(vi), pj = mesh.point(vj);
      const VH nearI = mesh.add_vertex(pi * (2.0 / 3.0) + pj * (1.0 / 3.0)); // eq. 4.18
      const VH nearJ = mesh.add_vertex(pi * (1.0 / 3.0) + pj * (2.0 / 3.0)); // eq. 4.17
      mesh.split(eh, nearI); // (vi, nearI) and (nearI, vj), joined to the centres
      const auto rest = mesh.find_halfedge(nearI, vj);
      mesh.split(mesh.edge_handle(rest), nearJ);
      for (const VH end : { vi, vj })
        for (const VH mid : { nearI, nearJ })
        {
          const auto part = mesh.find_halfedge(mid, end);
          if (part.is_valid())
            counter.Set(mesh.edge_handle(part), count + 1);
        }
      counter.Set(mesh.edge_handle(mesh.find_halfedge(nearI, nearJ)), count + 1);
      ++result.splitEdges;
    }
    counter.Set(eh, count + 1);
  };
  if (edges)
    for (int e : *edges)
      visit(e);
  else
    for (size_t e = 0; e < edgeCount; ++e)
      visit(static_cast<int>(e));

  for (const auto& [v, position] : relaxed)
    mesh.set_point(VH(v), position);
  return result; // new edges (the spokes to the centres) got counter 0 when they were added
}

void Accumulate(SubdivisionResult& total, const SubdivisionResult& step)
{
  total.steps += step.steps;
  total.splitFaces += step.splitFaces;
  total.flippedEdges += step.flippedEdges;
  total.splitEdges += step.splitEdges;
}

} // namespace

SubdivisionResult SubdivideSqrt3Uniform(SurfaceMesh& mesh)
{
  if (mesh.n_faces() == 0)
    throw std::invalid_argument("Subdivision: the mesh has no faces");
  return Step(mesh, nullptr, 0.0);
}

SubdivisionResult SubdivideSqrt3Adaptive(SurfaceMesh& mesh, const std::vector<int>& edges, double featureAngleDegrees)
{
  if (edges.empty())
    throw std::invalid_argument("Adaptive subdivision needs at least one edge");
  std::vector<int> unique = edges;
  for (int e : unique)
    if (e < 0 || e >= static_cast<int>(mesh.n_edges()))
      throw std::out_of_range("Subdivision: edge " + std::to_string(e) + " is out of range [0, " +
                              std::to_string(mesh.n_edges() - 1) + "]");
  if (!std::isfinite(featureAngleDegrees))
    throw std::invalid_argument("Subdivision: the feature angle must be finite");
  std::sort(unique.begin(), unique.end());
  unique.erase(std::unique(unique.begin(), unique.end()), unique.end());
  return Step(mesh, &unique, featureAngleDegrees * M_PI / 180.0);
}

std::vector<int> EdgesOfFaces(const SurfaceMesh& mesh, const std::vector<int>& faces)
{
  if (faces.empty())
    throw std::invalid_argument("No faces are marked");
  std::vector<int> edges;
  edges.reserve(3 * faces.size());
  for (int f : faces)
  {
    if (f < 0 || f >= static_cast<int>(mesh.n_faces()))
      throw std::out_of_range("Face " + std::to_string(f) + " is out of range [0, " + std::to_string(mesh.n_faces() - 1) +
                              "]");
    for (const auto eh : mesh.fe_range(FH(f)))
      edges.push_back(eh.idx());
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

SubdivisionResult SubdivideSqrt3WholeMesh(SurfaceMesh& mesh, double dihedralAngleDegrees, int maxSteps)
{
  if (!(dihedralAngleDegrees > 0.0 && dihedralAngleDegrees < 180.0))
    throw std::invalid_argument("Subdivision: the dihedral angle must be in (0, 180) degrees");
  if (maxSteps < 1)
    throw std::invalid_argument("Subdivision: at least one step is needed");
  const double threshold = dihedralAngleDegrees * M_PI / 180.0;
  SubdivisionResult total;
  std::vector<int> edges;
  for (int step = 0; step < maxSteps; ++step)
  {
    const EdgeCounters counter(mesh);
    edges.clear();
    for (const auto eh : mesh.edges())
    {
      const bool due = mesh.is_boundary(eh) ? counter.Get(eh) % 2 == 1 : DihedralAngle(mesh, eh) > threshold;
      if (due)
        edges.push_back(eh.idx());
    }
    if (edges.empty())
      break;
    Accumulate(total, Step(mesh, &edges, 0.0));
  }
  return total;
}

int Sqrt3EdgeCounter(const SurfaceMesh& mesh, SurfaceMesh::EdgeHandle edge)
{
  return EdgeCounters(const_cast<SurfaceMesh&>(mesh)).Get(edge); // reads only
}

} // namespace meshseg
