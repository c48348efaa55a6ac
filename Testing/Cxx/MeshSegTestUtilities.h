#pragma once
// Helpers shared by the C++ tests: scratch folders, and independent geometric measurements used
// to check meshes against labelmaps.

#include "MeshSegSurfaceMesh.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <unistd.h>

namespace meshseg::testing {

/// A fresh folder under the build tree's Testing/Temporary, removed with the object. The process
/// id is part of its name: CTest runs the tests of one executable in parallel processes.
class ScratchFolder
{
public:
  explicit ScratchFolder(const std::string& name)
    : Path(std::filesystem::path(MESHSEG_TEST_TEMPORARY_DIR) / (name + "-" + std::to_string(::getpid())))
  {
    std::filesystem::remove_all(this->Path);
    std::filesystem::create_directories(this->Path);
  }
  ~ScratchFolder() { std::filesystem::remove_all(this->Path); }
  std::string File(const std::string& name) const { return (this->Path / name).string(); }
  size_t NumberOfEntries() const
  {
    return std::distance(std::filesystem::directory_iterator(this->Path), std::filesystem::directory_iterator());
  }
  std::filesystem::path Path;
};

inline void WriteText(const std::string& path, const std::string& text)
{
  std::ofstream(path, std::ios::binary) << text;
}

inline std::string ReadBytes(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// Generalised winding number of a closed mesh at a point (1 inside, 0 outside), from the solid
/// angles of its triangles (Van Oosterom and Strackee).
inline double WindingNumber(const SurfaceMesh& mesh, const OpenMesh::Vec3d& point)
{
  double total = 0.0;
  for (const auto fh : mesh.faces())
  {
    auto it = mesh.cfv_iter(fh);
    const OpenMesh::Vec3d a = mesh.point(*it) - point, b = mesh.point(*++it) - point, c = mesh.point(*++it) - point;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double numerator = a | (b % c);
    const double denominator = la * lb * lc + (a | b) * lc + (b | c) * la + (c | a) * lb;
    total += 2.0 * std::atan2(numerator, denominator);
  }
  return total / (4.0 * M_PI);
}

/// Enclosed volume of a closed, outward-oriented mesh (divergence theorem), mm^3.
inline double EnclosedVolume(const SurfaceMesh& mesh)
{
  double volume = 0.0;
  for (const auto fh : mesh.faces())
  {
    auto it = mesh.cfv_iter(fh);
    const auto a = mesh.point(*it), b = mesh.point(*++it), c = mesh.point(*++it);
    volume += (a | (b % c)) / 6.0;
  }
  return volume;
}

} // namespace meshseg::testing

#include "MeshSegMeshBuilder.h"

namespace meshseg::testing {

/// A closed cube of 8 vertices and 12 outward triangles with coordinates that need all 17 digits.
inline SurfaceMesh MakeTestCube(double size = 10.0)
{
  std::vector<std::array<double, 3>> points;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i)
        points.push_back({ i * size + 0.1234567890123457, j * size - 1.0 / 3.0, k * size + M_PI });
  const std::vector<std::array<int64_t, 3>> triangles{
    { 0, 2, 1 }, { 1, 2, 3 }, { 4, 5, 6 }, { 5, 7, 6 }, { 0, 1, 4 }, { 1, 5, 4 },
    { 2, 6, 3 }, { 3, 6, 7 }, { 0, 4, 2 }, { 2, 4, 6 }, { 1, 3, 5 }, { 3, 7, 5 } };
  return BuildSurfaceMesh(points, triangles, "test cube");
}

} // namespace meshseg::testing

#include <map>

namespace meshseg::testing {

/// A closed cube of side \p size centred at the origin whose faces are n x n grids of squares,
/// each cut into two triangles; outward orientation.
inline SurfaceMesh MakeGridCube(int n, double size)
{
  std::map<std::array<int, 3>, int64_t> index;
  std::vector<std::array<double, 3>> points;
  auto vertex = [&](std::array<int, 3> lattice) {
    auto [it, added] = index.emplace(lattice, static_cast<int64_t>(points.size()));
    if (added)
      points.push_back({ (lattice[0] / double(n) - 0.5) * size, (lattice[1] / double(n) - 0.5) * size,
                         (lattice[2] / double(n) - 0.5) * size });
    return it->second;
  };
  std::vector<std::array<int64_t, 3>> triangles;
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side)
      for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b)
        {
          auto at = [&](int da, int db) {
            std::array<int, 3> l{};
            l[axis] = side * n;
            l[(axis + 1) % 3] = a + da;
            l[(axis + 2) % 3] = b + db;
            return vertex(l);
          };
          const int64_t p00 = at(0, 0), p10 = at(1, 0), p11 = at(1, 1), p01 = at(0, 1);
          // (axis+1, axis+2) is right-handed about +axis: counter-clockwise seen from outside on side 1.
          if (side == 1)
          {
            triangles.push_back({ p00, p10, p11 });
            triangles.push_back({ p00, p11, p01 });
          }
          else
          {
            triangles.push_back({ p00, p11, p10 });
            triangles.push_back({ p00, p01, p11 });
          }
        }
  return BuildSurfaceMesh(points, triangles, "grid cube");
}

/// An open flat square grid in the z = 0 plane: n x n squares of side h, each cut into two
/// right isosceles triangles (normals +z).
inline SurfaceMesh MakeFlatGrid(int n, double h)
{
  std::vector<std::array<double, 3>> points;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      points.push_back({ i * h, j * h, 0.0 });
  std::vector<std::array<int64_t, 3>> triangles;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
    {
      const int64_t p = j * (n + 1) + i;
      triangles.push_back({ p, p + 1, p + n + 2 });
      triangles.push_back({ p, p + n + 2, p + n + 1 });
    }
  return BuildSurfaceMesh(points, triangles, "flat grid");
}

/// A regular tetrahedron centred at the origin with vertices at distance \p r from it.
inline SurfaceMesh MakeRegularTetrahedron(double r)
{
  const double s = r / std::sqrt(3.0);
  const std::vector<std::array<double, 3>> points{ { s, s, s }, { s, -s, -s }, { -s, s, -s }, { -s, -s, s } };
  const std::vector<std::array<int64_t, 3>> triangles{ { 0, 1, 2 }, { 0, 3, 1 }, { 0, 2, 3 }, { 1, 3, 2 } };
  SurfaceMesh mesh = BuildSurfaceMesh(points, triangles, "tetrahedron");
  if (EnclosedVolume(mesh) < 0.0)
    throw std::logic_error("MakeRegularTetrahedron: inward orientation");
  return mesh;
}

} // namespace meshseg::testing
