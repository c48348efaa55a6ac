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
