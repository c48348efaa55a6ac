#include "MeshSegIcosphere.h"

#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace meshseg {

SurfaceMesh MakeIcosphere(const std::array<double, 3>& center, double radius, int subdivisions)
{
  if (!std::isfinite(radius) || radius <= 0.0)
    throw std::invalid_argument("Icosphere radius must be positive and finite");
  if (subdivisions < 0 || subdivisions > 8)
    throw std::invalid_argument("Icosphere subdivisions must be in [0, 8], got " + std::to_string(subdivisions));
  for (double c : center)
    if (!std::isfinite(c))
      throw std::invalid_argument("Icosphere centre must be finite");

  using Vec = OpenMesh::Vec3d;
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vec> directions{ { -1, t, 0 }, { 1, t, 0 }, { -1, -t, 0 }, { 1, -t, 0 },
                               { 0, -1, t }, { 0, 1, t }, { 0, -1, -t }, { 0, 1, -t },
                               { t, 0, -1 }, { t, 0, 1 }, { -t, 0, -1 }, { -t, 0, 1 } };
  for (Vec& d : directions)
    d.normalize();
  // Counter-clockwise seen from outside, so that face normals point outwards.
  std::vector<std::array<int, 3>> triangles{ { 0, 11, 5 }, { 0, 5, 1 },  { 0, 1, 7 },   { 0, 7, 10 }, { 0, 10, 11 },
                                             { 1, 5, 9 },  { 5, 11, 4 }, { 11, 10, 2 }, { 10, 7, 6 }, { 7, 1, 8 },
                                             { 3, 9, 4 },  { 3, 4, 2 },  { 3, 2, 6 },   { 3, 6, 8 },  { 3, 8, 9 },
                                             { 4, 9, 5 },  { 2, 4, 11 }, { 6, 2, 10 },  { 8, 6, 7 },  { 9, 8, 1 } };

  for (int level = 0; level < subdivisions; ++level)
  {
    std::map<std::pair<int, int>, int> midpoints;
    auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      const auto found = midpoints.find(key);
      if (found != midpoints.end())
        return found->second;
      directions.push_back((directions[a] + directions[b]).normalize());
      const int index = static_cast<int>(directions.size()) - 1;
      midpoints.emplace(key, index);
      return index;
    };
    std::vector<std::array<int, 3>> finer;
    finer.reserve(4 * triangles.size());
    for (const auto& [a, b, c] : triangles)
    {
      const int ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
      finer.push_back({ a, ab, ca });
      finer.push_back({ b, bc, ab });
      finer.push_back({ c, ca, bc });
      finer.push_back({ ab, bc, ca });
    }
    triangles = std::move(finer);
  }

  SurfaceMesh mesh;
  mesh.reserve(directions.size(), directions.size() + triangles.size(), triangles.size());
  const Vec centre(center[0], center[1], center[2]);
  std::vector<SurfaceMesh::VertexHandle> handles;
  handles.reserve(directions.size());
  for (const Vec& d : directions)
    handles.push_back(mesh.add_vertex(centre + radius * d));
  for (const auto& [a, b, c] : triangles)
    mesh.add_face(handles[a], handles[b], handles[c]);
  mesh.update_normals();
  return mesh;
}

} // namespace meshseg
