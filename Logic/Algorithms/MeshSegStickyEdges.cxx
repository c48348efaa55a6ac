#include "MeshSegStickyEdges.h"

#include "MeshSegSelfIntersection.h"
#include "MeshSegTransforms.h"

#include <itkImage.h>

#include <array>
#include <cmath>
#include <limits>

namespace meshseg {

namespace {

/// Edge look-up by physical position (the voxel whose centre is nearest).
class EdgeLookup
{
public:
  EdgeLookup(const std::vector<EdgeVoxel>& edges, const FloatImage3& image) : Edges(edges), Image(image)
  {
    const auto d = image.GetLargestPossibleRegion().GetSize();
    this->Dimensions = { static_cast<int64_t>(d[0]), static_cast<int64_t>(d[1]), static_cast<int64_t>(d[2]) };
    const auto& s = image.GetSpacing();
    this->Step = 0.25 * std::min({ s[0], s[1], s[2] });
    // index = (direction * spacing)^-1 (p - origin); the direction is a rotation, so the inverse
    // is its transpose with rows divided by the spacing.
    const auto& m = image.GetDirection();
    const auto& o = image.GetOrigin();
    for (int r = 0; r < 3; ++r)
    {
      this->Origin[r] = o[r];
      for (int c = 0; c < 3; ++c)
        this->ToIndex[r][c] = m(c, r) / s[r];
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
  const EdgeVoxel* At(const Vec3& p, uint64_t* voxelOut = nullptr) const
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
    return FindEdgeVoxel(this->Edges, voxel);
  }
  Vec3 CentreOf(uint64_t voxel) const
  {
    const int64_t nx = this->Dimensions[0], ny = this->Dimensions[1];
    itk::ContinuousIndex<double, 3> index;
    index[0] = static_cast<double>(voxel % nx);
    index[1] = static_cast<double>((voxel / nx) % ny);
    index[2] = static_cast<double>(voxel / (nx * ny));
    itk::Point<double, 3> p;
    this->Image.TransformContinuousIndexToPhysicalPoint(index, p);
    return Vec3(p[0], p[1], p[2]);
  }
  /// The edge voxel nearest to p among the voxel of p and its 26 neighbours: an edge is one voxel
  /// thick and the boundary it marks lies anywhere within a voxel of its centre.
  const EdgeVoxel* Near(const Vec3& p) const
  {
    const EdgeVoxel* best = nullptr;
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
          const auto* edge = FindEdgeVoxel(this->Edges, voxel);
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
  const EdgeVoxel* Walk(const Vec3& from, const Vec3& direction, double length, Accept accept,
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
  const std::vector<EdgeVoxel>& Edges;
  const FloatImage3& Image;
  std::array<int64_t, 3> Dimensions;
  double Step;
  std::array<double, 3> Origin;
  double ToIndex[3][3];
};

} // namespace

StickyEdgesResult ApplyStickyEdges(SurfaceMesh& mesh, const DeformationFrame& frame, const Vec3& dropped,
                                   const std::vector<EdgeVoxel>& edges, const FloatImage3& image, double u)
{
  StickyEdgesResult result;
  const EdgeLookup lookup(edges, image);

  // 1. The class of the edge at the dropped centre (within a voxel of it), or of the first edge
  // back towards the old centre that passes the delta test of eq. 4.9.
  const EdgeVoxel* centreEdge = lookup.Near(dropped);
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
  const auto g = DecodeEdgeDirection(centreEdge->direction);
  result.gradientDirection = Vec3(g[0], g[1], g[2]);

  // 2. Each area vertex's snap along its own motion, to an edge voxel of the centre's class whose
  // gradient (signed as at the centre) agrees with the vertex' normal.
  const uint32_t centreClass = centreEdge->edgeClass;
  const double sign = (result.gradientDirection.value() | frame.centreNormal) >= 0.0 ? 1.0 : -1.0;
  const double agreement = std::cos(45.0 * M_PI / 180.0);
  const double reach = 0.5 * frame.settings.kernelSize;
  const double centreMotion = (dropped - frame.centre).norm();
  const size_t n = frame.vertices.size();
  std::vector<Vec3> snaps(n, Vec3(0, 0, 0));
  std::vector<double> confidence(n, 0.0);
  for (size_t i = 0; i < n; ++i)
  {
    const SurfaceMesh::VertexHandle vh(frame.vertices[i]);
    const Vec3 p = mesh.point(vh);
    const Vec3 motion = p - frame.positions[i];
    // Along the vertex' own motion, as far as the centre moved (at most k / 2): the thesis
    // searches only as far as the vertex itself moved, which leaves the area's outer vertices,
    // that moved little, short of the edge the centre was dropped on.
    const double length = std::min(centreMotion, reach);
    if (!(motion.norm() > 1e-3 * centreMotion) || !(length > 0.0))
      continue;
    const Vec3 direction = motion / motion.norm();
    const Vec3 normal = mesh.normal(vh);
    double fit = 0.0;
    auto accept = [&](const EdgeVoxel& e) {
      if (e.edgeClass != centreClass)
        return false;
      const auto g = DecodeEdgeDirection(e.direction);
      fit = sign * (g[0] * normal[0] + g[1] * normal[1] + g[2] * normal[2]);
      return fit >= agreement;
    };
    double forward = 0.0, backward = 0.0;
    const auto* ahead = lookup.Walk(p, direction, length, accept, forward);
    const double aheadFit = fit;
    const auto* behind = lookup.Walk(p, -direction, length, accept, backward);
    const bool useAhead = ahead && (!behind || forward <= backward);
    const auto* edge = useAhead ? ahead : behind;
    if (!edge)
      continue;
    // The point of the ray nearest the voxel's centre.
    const double along = (lookup.CentreOf(edge->voxel) - p) | direction;
    snaps[i] = direction * along;
    confidence[i] = useAhead ? aheadFit : fit;
    result.snapped.emplace_back(frame.vertices[i], edge->voxel);
  }
  if (result.snapped.empty())
    return result;

  // 3. One smooth displacement of the area (Jacobi sweeps), zero on the area's border.
  const std::vector<int>& start = frame.neighbourStart;
  const std::vector<int>& neighbours = frame.neighbours;
  const double lambda = 0.1;
  std::vector<char> border(n, 0);
  std::vector<Vec3> pull(n);     // the snap weighted by its confidence
  std::vector<double> weight(n); // the equation's diagonal
  for (size_t i = 0; i < n; ++i)
  {
    const int count = start[i + 1] - start[i];
    border[i] = static_cast<unsigned>(count) < mesh.valence(SurfaceMesh::VertexHandle(frame.vertices[i]));
    pull[i] = snaps[i] * confidence[i];
    weight[i] = confidence[i] + lambda * count;
  }
  std::vector<Vec3> field(snaps), next(n);
  for (int sweep = 0; sweep < 150; ++sweep)
  {
    for (size_t i = 0; i < n; ++i)
    {
      if (border[i])
      {
        next[i] = Vec3(0, 0, 0);
        continue;
      }
      Vec3 sum = pull[i];
      for (int e = start[i]; e < start[i + 1]; ++e)
        sum += field[static_cast<size_t>(neighbours[static_cast<size_t>(e)])] * lambda;
      next[i] = sum / weight[i];
    }
    field.swap(next);
  }
  // 4. No triangle around the area turned over: the snaps of neighbours can differ by
  // millimetres where one finds an edge and the other none. A face must keep at least a quarter
  // of its normal's length in the old direction.
  std::vector<int> slot(mesh.n_vertices(), -1);
  for (size_t i = 0; i < n; ++i)
    slot[frame.vertices[i]] = static_cast<int>(i);
  struct Corners
  {
    std::array<int, 3> vertices;
    Vec3 normal; // before the field, unnormalised
  };
  std::vector<Corners> faces;
  for (const int f : FacesAroundVertices(mesh, frame.vertices))
  {
    Corners corners{};
    int c = 0;
    for (const auto vh : mesh.fv_range(SurfaceMesh::FaceHandle(f)))
      corners.vertices[c++] = vh.idx();
    const auto& v = corners.vertices;
    corners.normal = (mesh.point(SurfaceMesh::VertexHandle(v[1])) - mesh.point(SurfaceMesh::VertexHandle(v[0]))) %
      (mesh.point(SurfaceMesh::VertexHandle(v[2])) - mesh.point(SurfaceMesh::VertexHandle(v[0])));
    faces.push_back(corners);
  }
  auto moved = [&](int v) {
    const Vec3 p = mesh.point(SurfaceMesh::VertexHandle(v));
    return slot[v] >= 0 ? p + field[slot[v]] : p;
  };
  // The field is halved at the corners of each face that would turn over, until none does (at
  // most 8 rounds; then nothing moves).
  auto halveAtTurnedFaces = [&]() {
    bool turned = false;
    for (const auto& [f, before] : faces)
    {
      const Vec3 after = (moved(f[1]) - moved(f[0])) % (moved(f[2]) - moved(f[0]));
      if ((after | before) >= 0.25 * before.sqrnorm())
        continue;
      turned = true;
      for (int v : f)
        if (slot[v] >= 0)
          field[slot[v]] *= 0.5;
    }
    return turned;
  };
  int rounds = 0;
  while (halveAtTurnedFaces())
    if (++rounds == 8)
    {
      std::fill(field.begin(), field.end(), Vec3(0, 0, 0));
      break;
    }
  for (size_t i = 0; i < n; ++i)
  {
    if (field[i].sqrnorm() == 0.0)
      continue;
    const SurfaceMesh::VertexHandle vh(frame.vertices[i]);
    result.moved.push_back(frame.vertices[i]);
    result.before.push_back(mesh.point(vh));
    mesh.set_point(vh, mesh.point(vh) + field[i]);
  }
  return result;
}

} // namespace meshseg
