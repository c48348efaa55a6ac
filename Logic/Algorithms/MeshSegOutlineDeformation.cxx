#include "MeshSegOutlineDeformation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace meshseg {

namespace {

/// A polyline parametrised by normalised arc length t in [0, 1] (closed: t wraps around).
class ArcLength
{
public:
  ArcLength(std::vector<Vec3> points, bool closed) : Points(std::move(points)), Closed(closed)
  {
    this->Cumulative.push_back(0.0);
    const size_t segments = this->Closed ? this->Points.size() : this->Points.size() - 1;
    for (size_t i = 0; i < segments; ++i)
      this->Cumulative.push_back(this->Cumulative.back() +
                                 (this->Points[(i + 1) % this->Points.size()] - this->Points[i]).norm());
  }
  double Length() const { return this->Cumulative.back(); }
  /// The normalised arc length of each point.
  double ParameterOf(size_t i) const { return this->Cumulative[i] / this->Length(); }
  Vec3 At(double t) const
  {
    if (this->Closed)
      t -= std::floor(t);
    const double s = std::clamp(t, 0.0, 1.0) * this->Length();
    const size_t i = static_cast<size_t>(
      std::max<std::ptrdiff_t>(0, std::upper_bound(this->Cumulative.begin(), this->Cumulative.end(), s) - this->Cumulative.begin() - 1));
    if (i + 1 >= this->Cumulative.size())
      return this->Closed ? this->Points.front() : this->Points.back();
    const double span = this->Cumulative[i + 1] - this->Cumulative[i];
    const double u = span > 0.0 ? (s - this->Cumulative[i]) / span : 0.0;
    return this->Points[i] * (1.0 - u) + this->Points[(i + 1) % this->Points.size()] * u;
  }

private:
  std::vector<Vec3> Points;
  bool Closed;
  std::vector<double> Cumulative;
};

/// Twice the signed area of a closed polyline in the plane with normal n.
double SignedArea(const std::vector<Vec3>& points, const Vec3& n)
{
  Vec3 sum(0.0, 0.0, 0.0);
  for (size_t i = 0; i < points.size(); ++i)
    sum += points[i] % points[(i + 1) % points.size()];
  return sum | n;
}

double NearestDistance(const std::vector<Vec3>& points, const Vec3& p, size_t* index = nullptr)
{
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < points.size(); ++i)
  {
    const double d = (points[i] - p).sqrnorm();
    if (d < best)
    {
      best = d;
      if (index)
        *index = i;
    }
  }
  return std::sqrt(best);
}

std::vector<Vec3> DrawnLine(const SlicePlane& plane, const std::vector<Vec3>& outline, bool closed)
{
  if (outline.size() < (closed ? 3u : 2u))
    throw std::invalid_argument(std::string("An outline needs at least ") + (closed ? "3 points (closed)" : "2 points"));
  std::vector<Vec3> line;
  for (const Vec3& p : outline)
  {
    if (!(std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2])))
      throw std::invalid_argument("The outline's points must be finite");
    const Vec3 q = plane.Project(p);
    if (line.empty() || (q - line.back()).norm() > 1e-9)
      line.push_back(q);
  }
  if (closed && line.size() > 1 && (line.back() - line.front()).norm() <= 1e-9)
    line.pop_back();
  if (line.size() < (closed ? 3u : 2u))
    throw std::invalid_argument("The outline has no length");
  return line;
}

} // namespace

OutlineMatch MatchOutline(const SliceCut& cut, const SlicePlane& plane, const std::vector<Vec3>& outline, bool closed)
{
  const std::vector<Vec3> line = DrawnLine(plane, outline, closed);
  const ArcLength drawn(line, closed);
  // The loop nearest to the line: the mean distance of the line's samples to its points.
  constexpr int Samples = 64;
  OutlineMatch match;
  double nearest = std::numeric_limits<double>::infinity();
  std::vector<Vec3> loop;
  for (size_t p = 0; p < cut.polylines.size(); ++p)
  {
    if (cut.polylines[p].size < 3 || !cut.polylines[p].closed)
      continue;
    const std::vector<Vec3> positions = cut.PolylinePositions(static_cast<int>(p));
    double sum = 0.0;
    for (int s = 0; s < Samples; ++s)
      sum += NearestDistance(positions, drawn.At(s / double(closed ? Samples : Samples - 1)));
    if (sum < nearest)
    {
      nearest = sum;
      match.polyline = static_cast<int>(p);
      loop = positions;
    }
  }
  if (match.polyline < 0)
    throw std::invalid_argument("The mesh does not cross this slice in a closed outline: there is nothing to move to the line");
  // The loop's cut point indices in order.
  std::vector<int> order;
  for (int i = cut.polylines[match.polyline].first, n = 0; n < cut.polylines[match.polyline].size; ++n)
  {
    order.push_back(i);
    i = cut.points[static_cast<size_t>(i)].next;
  }
  match.displacement.assign(cut.points.size(), Vec3(0.0, 0.0, 0.0));
  auto move = [&](size_t k, const Vec3& target) {
    const Vec3 d = target - loop[k];
    match.displacement[static_cast<size_t>(order[k])] = d;
    match.largestMove = std::max(match.largestMove, d.norm());
    ++match.matched;
  };
  const size_t n = loop.size();
  if (closed)
  {
    // The same orientation, then the cyclic shift of least squared distance. (Measured against
    // moving each point along its in-plane normal to the line: on the real MRI's structures the
    // normals' first outline lowered the Dice where arc length raised it, 0.55 -> 0.54 against
    // 0.55 -> 0.72 on inia19_98.)
    std::vector<Vec3> oriented = line;
    if ((SignedArea(oriented, plane.normal) > 0.0) != (SignedArea(loop, plane.normal) > 0.0))
      std::reverse(oriented.begin(), oriented.end());
    const ArcLength target(oriented, true);
    const ArcLength source(loop, true);
    constexpr int Shifts = 256;
    int best = 0;
    double bestCost = std::numeric_limits<double>::infinity();
    for (int shift = 0; shift < Shifts; ++shift)
    {
      double cost = 0.0;
      for (size_t k = 0; k < n && cost < bestCost; ++k)
        cost += (target.At(source.ParameterOf(k) + shift / double(Shifts)) - loop[k]).sqrnorm();
      if (cost < bestCost)
      {
        bestCost = cost;
        best = shift;
      }
    }
    for (size_t k = 0; k < n; ++k)
      move(k, target.At(source.ParameterOf(k) + best / double(Shifts)));
    return match;
  }
  // An open line: the arc between the loop's points nearest to its ends, the nearer of the two,
  // by arc length.
  size_t from = 0, to = 0;
  NearestDistance(loop, line.front(), &from);
  NearestDistance(loop, line.back(), &to);
  if (from == to)
    throw std::invalid_argument("Both ends of the line meet the outline at the same point: draw across the part to "
                                "change, or close the line");
  auto arc = [&](size_t step) {
    std::vector<size_t> indices{ from };
    while (indices.back() != to)
      indices.push_back((indices.back() + step) % n);
    return indices;
  };
  auto fit = [&](const std::vector<size_t>& indices, std::vector<double>& t) {
    std::vector<Vec3> points;
    for (size_t k : indices)
      points.push_back(loop[k]);
    const ArcLength along(points, false);
    t.resize(indices.size());
    double cost = 0.0;
    for (size_t i = 0; i < indices.size(); ++i)
    {
      t[i] = along.Length() > 0.0 ? along.ParameterOf(i) : 0.0;
      cost += (drawn.At(t[i]) - loop[indices[i]]).norm();
    }
    return cost / static_cast<double>(indices.size());
  };
  const std::vector<size_t> forward = arc(1), backward = arc(n - 1);
  std::vector<double> tForward, tBackward;
  const bool useForward = fit(forward, tForward) <= fit(backward, tBackward);
  const std::vector<size_t>& chosen = useForward ? forward : backward;
  const std::vector<double>& t = useForward ? tForward : tBackward;
  for (size_t i = 0; i < chosen.size(); ++i)
    move(chosen[i], drawn.At(t[i]));
  return match;
}

namespace {

/// Conjugate gradients on the area's graph Laplacian for one component: the free vertices'
/// values given the constrained ones.
void SolveMembrane(const std::vector<std::vector<int>>& neighbours, const std::vector<char>& fixed,
                  std::vector<double>& x)
{
  const size_t n = x.size();
  std::vector<double> b(n, 0.0), r(n, 0.0), p(n, 0.0), ap(n, 0.0);
  auto apply = [&](const std::vector<double>& v, std::vector<double>& out) { // free rows of L, free columns
    for (size_t i = 0; i < n; ++i)
    {
      if (fixed[i])
      {
        out[i] = 0.0;
        continue;
      }
      double sum = static_cast<double>(neighbours[i].size()) * v[i];
      for (int j : neighbours[i])
        if (!fixed[static_cast<size_t>(j)])
          sum -= v[static_cast<size_t>(j)];
      out[i] = sum;
    }
  };
  double bNorm = 0.0;
  for (size_t i = 0; i < n; ++i)
    if (!fixed[i])
    {
      for (int j : neighbours[i])
        if (fixed[static_cast<size_t>(j)])
          b[i] += x[static_cast<size_t>(j)];
      bNorm += b[i] * b[i];
      x[i] = 0.0;
    }
  if (bNorm == 0.0)
    return;
  r = b;
  p = r;
  double rr = bNorm;
  const int limit = static_cast<int>(std::min<size_t>(4 * n + 10, 2000));
  int iteration = 0;
  while (iteration < limit && rr > 1e-20 * bNorm)
  {
    apply(p, ap);
    double pap = 0.0;
    for (size_t i = 0; i < n; ++i)
      pap += p[i] * ap[i];
    if (!(pap > 0.0))
      break;
    const double alpha = rr / pap;
    double next = 0.0;
    for (size_t i = 0; i < n; ++i)
      if (!fixed[i])
      {
        x[i] += alpha * p[i];
        r[i] -= alpha * ap[i];
        next += r[i] * r[i];
      }
    const double beta = next / rr;
    rr = next;
    for (size_t i = 0; i < n; ++i)
      p[i] = fixed[i] ? 0.0 : r[i] + beta * p[i];
    ++iteration;
  }
}

} // namespace

OutlineField SpreadOutlineMotion(const SurfaceMesh& mesh, const SliceCut& cut, const OutlineMatch& match,
                                 const OutlineSpreadSettings& settings, DeformationAreaFinder& finder)
{
  if (!(settings.kernelSize > 0.0) || !std::isfinite(settings.kernelSize))
    throw std::invalid_argument("The outline's kernel size must be positive");
  if (!(settings.strength >= 0.0 && settings.strength <= 1.0))
    throw std::invalid_argument("The outline's strength must lie in [0, 1]");
  if (match.displacement.size() != cut.points.size())
    throw std::invalid_argument("The outline's match is not of this cut");
  // Constraints: the ends of each cut point's edge (or its vertex), the mean where several meet.
  std::unordered_map<int, std::pair<Vec3, int>> held;
  for (size_t i = 0; i < cut.points.size(); ++i)
  {
    const CutPoint& point = cut.points[i];
    auto hold = [&](int v) {
      auto& entry = held.try_emplace(v, Vec3(0.0, 0.0, 0.0), 0).first->second;
      entry.first += match.displacement[i];
      ++entry.second;
    };
    if (point.vertex >= 0)
      hold(point.vertex);
    else
    {
      const auto h = mesh.halfedge_handle(SurfaceMesh::EdgeHandle(point.edge), 0);
      hold(mesh.from_vertex_handle(h).idx());
      hold(mesh.to_vertex_handle(h).idx());
    }
  }
  std::vector<AreaVertex> seeds;
  for (auto& [v, entry] : held)
  {
    entry.first /= static_cast<double>(entry.second);
    if (entry.first.norm() > 0.0)
      seeds.push_back({ v, 0.0 });
  }
  OutlineField field;
  if (seeds.empty())
    return field;
  std::sort(seeds.begin(), seeds.end(), [](const AreaVertex& a, const AreaVertex& b) { return a.vertex < b.vertex; });
  std::vector<AreaVertex> area;
  finder.FindAroundVertices(mesh, seeds, settings.kernelSize, area);

  // The membrane over the area: its vertices numbered, their neighbours in it.
  std::unordered_map<int, int> local;
  local.reserve(area.size() * 2);
  for (size_t i = 0; i < area.size(); ++i)
    local.emplace(area[i].vertex, static_cast<int>(i));
  std::vector<std::vector<int>> neighbours(area.size());
  std::vector<char> fixed(area.size(), 0);
  std::vector<double> values[3];
  for (auto& v : values)
    v.assign(area.size(), 0.0);
  for (size_t i = 0; i < area.size(); ++i)
  {
    const SurfaceMesh::VertexHandle vh(area[i].vertex);
    for (const auto w : mesh.vv_range(vh))
    {
      const auto it = local.find(w.idx());
      if (it != local.end())
        neighbours[i].push_back(it->second);
    }
    const auto h = held.find(area[i].vertex);
    if (h != held.end())
    {
      fixed[i] = 1;
      ++field.constrained;
      for (int c = 0; c < 3; ++c)
        values[c][i] = h->second.first[c];
    }
  }
  for (auto& v : values)
    SolveMembrane(neighbours, fixed, v);
  for (size_t i = 0; i < area.size(); ++i)
  {
    const double w = settings.strength * AttenuationWeight(settings.attenuation, area[i].distance, settings.kernelSize);
    const Vec3 d = Vec3(values[0][i], values[1][i], values[2][i]) * (fixed[i] ? settings.strength : w);
    if (d.norm() > 0.0)
    {
      field.vertices.push_back(area[i].vertex);
      field.displacements.push_back(d);
    }
  }
  return field;
}

} // namespace meshseg
