#include "MeshSegStickyEdges.h"

#include "MeshSegTransforms.h"
#include "vtkMRMLEdgeMapNode.h"
#include "vtkMRMLVolumeNode.h"

#include <cmath>
#include <limits>

namespace meshseg {

namespace {

/// Edge look-up by physical position (the voxel whose centre is nearest).
class EdgeLookup
{
public:
  EdgeLookup(const vtkMRMLEdgeMapNode& edges, const vtkMRMLVolumeNode& volume) : Edges(edges), Volume(volume)
  {
    const auto d = volume.GetDimensions();
    this->Dimensions = { static_cast<int64_t>(d[0]), static_cast<int64_t>(d[1]), static_cast<int64_t>(d[2]) };
    const auto s = volume.GetSpacing();
    this->Step = 0.25 * std::min({ s[0], s[1], s[2] });
    // index = (direction * spacing)^-1 (p - origin); the direction is a rotation, so the inverse
    // is its transpose with rows divided by the spacing.
    const auto m = volume.GetDirection();
    const auto o = volume.GetOrigin();
    for (int r = 0; r < 3; ++r)
    {
      this->Origin[r] = o[r];
      for (int c = 0; c < 3; ++c)
        this->ToIndex[r][c] = m[c][r] / s[r];
    }
  }
  std::array<double, 3> IndexOf(const Vec3& p) const
  {
    const double q[3] = { p[0] - this->Origin[0], p[1] - this->Origin[1], p[2] - this->Origin[2] };
    std::array<double, 3> index;
    for (int r = 0; r < 3; ++r)
      index[r] = this->ToIndex[r][0] * q[0] + this->ToIndex[r][1] * q[1] + this->ToIndex[r][2] * q[2];
    return index;
  }
  /// The edge voxel at p (nullptr when none), with its voxel index.
  const vtkMRMLEdgeMapNode::EdgeVoxel* At(const Vec3& p, uint64_t* voxelOut = nullptr) const
  {
    const auto c = this->IndexOf(p);
    int64_t index[3];
    for (int a = 0; a < 3; ++a)
    {
      index[a] = static_cast<int64_t>(std::lround(c[a]));
      if (index[a] < 0 || index[a] >= this->Dimensions[a])
        return nullptr;
    }
    const uint64_t voxel = static_cast<uint64_t>((index[2] * this->Dimensions[1] + index[1]) * this->Dimensions[0] + index[0]);
    if (voxelOut)
      *voxelOut = voxel;
    return this->Edges.Find(voxel);
  }
  Vec3 CentreOf(uint64_t voxel) const
  {
    const int64_t nx = this->Dimensions[0], ny = this->Dimensions[1];
    const auto p = this->Volume.IndexToPhysical(
      { static_cast<double>(voxel % nx), static_cast<double>((voxel / nx) % ny), static_cast<double>(voxel / (nx * ny)) });
    return Vec3(p[0], p[1], p[2]);
  }
  /// The edge voxel nearest to p among the voxel of p and its 26 neighbours: an edge is one voxel
  /// thick and the boundary it marks lies anywhere within a voxel of its centre.
  const vtkMRMLEdgeMapNode::EdgeVoxel* Near(const Vec3& p) const
  {
    const vtkMRMLEdgeMapNode::EdgeVoxel* best = nullptr;
    double bestDistance = std::numeric_limits<double>::infinity();
    const auto c = this->IndexOf(p);
    for (int dk = -1; dk <= 1; ++dk)
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di)
        {
          const int64_t i = std::lround(c[0]) + di, j = std::lround(c[1]) + dj, k = std::lround(c[2]) + dk;
          if (i < 0 || j < 0 || k < 0 || i >= this->Dimensions[0] || j >= this->Dimensions[1] || k >= this->Dimensions[2])
            continue;
          const uint64_t voxel = static_cast<uint64_t>((k * this->Dimensions[1] + j) * this->Dimensions[0] + i);
          const auto* edge = this->Edges.Find(voxel);
          const double d = edge ? (this->CentreOf(voxel) - p).norm() : bestDistance;
          if (edge && d < bestDistance)
          {
            best = edge;
            bestDistance = d;
          }
        }
    return best;
  }
  /// Walk from `from` along the unit direction up to `length`; the first edge voxel accepted by
  /// `accept`, with its distance along the ray.
  template <typename Accept>
  const vtkMRMLEdgeMapNode::EdgeVoxel* Walk(const Vec3& from, const Vec3& direction, double length, Accept accept,
                                            double& distance) const
  {
    uint64_t last = UINT64_MAX;
    for (double t = 0.0; t <= length; t += this->Step)
    {
      uint64_t voxel = 0;
      const auto* edge = this->At(from + direction * t, &voxel);
      if (voxel == last)
        continue;
      last = voxel;
      if (edge && accept(*edge))
      {
        distance = t;
        return edge;
      }
    }
    return nullptr;
  }

private:
  const vtkMRMLEdgeMapNode& Edges;
  const vtkMRMLVolumeNode& Volume;
  std::array<int64_t, 3> Dimensions;
  double Step;
  std::array<double, 3> Origin;
  double ToIndex[3][3];
};

} // namespace

StickyEdgesResult ApplyStickyEdges(SurfaceMesh& mesh, const DeformationFrame& frame, const Vec3& dropped,
                                   const vtkMRMLEdgeMapNode& edges, const vtkMRMLVolumeNode& volume,
                                   DeformationAreaFinder& finder, double u)
{
  StickyEdgesResult result;
  const EdgeLookup lookup(edges, volume);

  // 1. The class of the edge at the dropped centre (within a voxel of it), or of the first edge
  // back towards the old centre that passes the delta test of eq. 4.9.
  const vtkMRMLEdgeMapNode::EdgeVoxel* centreEdge = lookup.Near(dropped);
  if (!centreEdge)
  {
    const Vec3 back = frame.centre - dropped;
    const double length = back.norm();
    double distance = 0.0;
    const auto* first = length > 0.0 ? lookup.Walk(dropped, back / length, length, [](const auto&) { return true; }, distance)
                                      : nullptr;
    if (first)
    {
      const Vec3 e = lookup.CentreOf(first->voxel);
      const Vec3 extent = MeshExtent(mesh);
      double dsum = 0.0, weighted = 0.0;
      for (int a = 0; a < 3; ++a)
      {
        const double d = std::abs(dropped[a] - e[a]);
        dsum += d;
        weighted += extent[a] * d;
      }
      const double delta = dsum > 0.0 ? weighted / dsum / u : 0.0; // eq. 4.9, 4.10
      if (delta > (e - dropped).norm())
        centreEdge = first;
    }
  }
  if (!centreEdge)
    return result;
  result.centreClass = static_cast<int>(centreEdge->edgeClass);
  const auto g = vtkMRMLEdgeMapNode::DecodeDirection(centreEdge->direction);
  result.gradientDirection = Vec3(g[0], g[1], g[2]);

  // 2. Snap the area's vertices, nearest to the centre first.
  std::vector<char> touched(mesh.n_vertices(), 0);
  auto remember = [&](int v) {
    if (!touched[v])
    {
      touched[v] = 1;
      result.moved.push_back(v);
      result.before.push_back(mesh.point(SurfaceMesh::VertexHandle(v)));
    }
  };
  const uint32_t centreClass = centreEdge->edgeClass;
  std::vector<AreaVertex> around;
  auto sameClass = [&](const vtkMRMLEdgeMapNode::EdgeVoxel& e) { return e.edgeClass == centreClass; };
  for (size_t i = 0; i < frame.vertices.size(); ++i)
  {
    const int v = frame.vertices[i];
    const SurfaceMesh::VertexHandle vh(v);
    const Vec3 p = mesh.point(vh);
    const Vec3 motion = p - frame.positions[i];
    const double length = motion.norm();
    if (length <= 0.0)
      continue;
    const Vec3 direction = motion / length;
    double forward = 0.0, backward = 0.0;
    const auto* ahead = lookup.Walk(p, direction, length, sameClass, forward);
    const auto* behind = lookup.Walk(p, -direction, length, sameClass, backward);
    const auto* edge = ahead && (!behind || forward <= backward) ? ahead : behind;
    if (!edge)
      continue;
    const Vec3 target = lookup.CentreOf(edge->voxel);
    const Vec3 move = target - p;
    const double distance = move.norm();
    if (distance <= 0.0)
    {
      result.snapped.emplace_back(v, edge->voxel);
      continue;
    }
    // The simple deformation centred on the vertex, kernel twice the distance (sec. 4.8).
    DeformSimpleAroundVertex(mesh, v, move, 2.0 * distance, finder, around, remember);
    mesh.set_point(vh, target); // exactly onto the edge, without rounding
    result.snapped.emplace_back(v, edge->voxel);
  }
  return result;
}

} // namespace meshseg
