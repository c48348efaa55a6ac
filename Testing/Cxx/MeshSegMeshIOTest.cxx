// Mesh files: every format round-trips; bad files give clear errors.
#include "MeshSegErrors.h"
#include "MeshSegMeshIO.h"
#include "MeshSegTestUtilities.h"

#include <gtest/gtest.h>

#include <limits>

using namespace meshseg;
using meshseg::testing::MakeTestCube;
using meshseg::testing::ScratchFolder;
using meshseg::testing::WriteText;

namespace {

void ExpectSameMesh(const SurfaceMesh& a, const SurfaceMesh& b, double tolerance)
{
  ASSERT_EQ(a.n_vertices(), b.n_vertices());
  ASSERT_EQ(a.n_faces(), b.n_faces());
  for (const auto vh : a.vertices())
    for (int d = 0; d < 3; ++d)
    {
      if (tolerance == 0.0)
        EXPECT_EQ(a.point(vh)[d], b.point(SurfaceMesh::VertexHandle(vh.idx()))[d]);
      else
        EXPECT_NEAR(a.point(vh)[d], b.point(SurfaceMesh::VertexHandle(vh.idx()))[d], tolerance);
    }
  for (const auto fh : a.faces())
  {
    std::vector<int> fa, fb;
    for (const auto vh : a.fv_range(fh))
      fa.push_back(vh.idx());
    for (const auto vh : b.fv_range(SurfaceMesh::FaceHandle(fh.idx())))
      fb.push_back(vh.idx());
    // Same cyclic order (orientation), possibly starting at another corner.
    std::rotate(fb.begin(), std::find(fb.begin(), fb.end(), fa[0]), fb.end());
    EXPECT_EQ(fa, fb);
  }
}

/// STL stores single precision and no shared vertices: the points are merged again on reading,
/// in the order the triangles first use them.
void ExpectSameVertexSet(const SurfaceMesh& a, const SurfaceMesh& b, double tolerance)
{
  ASSERT_EQ(a.n_vertices(), b.n_vertices());
  ASSERT_EQ(a.n_faces(), b.n_faces());
  for (const auto va : a.vertices())
  {
    double nearest = INFINITY;
    for (const auto vb : b.vertices())
      nearest = std::min(nearest, (a.point(va) - b.point(vb)).norm());
    EXPECT_LT(nearest, tolerance);
  }
}

std::string ErrorOf(const std::function<void()>& f)
{
  try
  {
    f();
  }
  catch (const std::exception& error)
  {
    return error.what();
  }
  return "";
}

} // namespace

class MeshFormatRoundTrip : public ::testing::TestWithParam<std::string>
{
};

TEST_P(MeshFormatRoundTrip, WriteThenReadGivesTheSameMesh)
{
  ScratchFolder folder("MeshFormatRoundTrip" + GetParam().substr(1));
  const SurfaceMesh cube = MakeTestCube();
  const std::string path = folder.File("cube" + GetParam());
  WriteSurfaceMesh(cube, path);
  EXPECT_EQ(folder.NumberOfEntries(), 1u) << "the temporary file must be renamed, not left behind";
  MeshCheckReport report;
  const SurfaceMesh read = ReadSurfaceMesh(path, &report);
  if (GetParam() == ".stl")
    ExpectSameVertexSet(cube, read, 1e-5);
  else
    ExpectSameMesh(cube, read, 0.0);
  EXPECT_TRUE(report.closed);
  EXPECT_TRUE(report.manifold);
  EXPECT_EQ(report.eulerCharacteristic, 2);
  EXPECT_TRUE(report.warnings.empty());
}

INSTANTIATE_TEST_SUITE_P(AllFormats, MeshFormatRoundTrip,
                         ::testing::Values(".obj", ".stl", ".ply", ".off", ".vtk", ".vtp"),
                         [](const auto& info) { return info.param.substr(1); });

TEST(MeshSegMeshIO, PolygonsAreTriangulated)
{
  ScratchFolder folder("MeshIOPolygons");
  // A cube of six quads.
  WriteText(folder.File("quads.obj"), "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                                      "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n");
  MeshCheckReport report;
  const SurfaceMesh mesh = ReadSurfaceMesh(folder.File("quads.obj"), &report);
  EXPECT_EQ(mesh.n_vertices(), 8u);
  EXPECT_EQ(mesh.n_faces(), 12u);
  EXPECT_TRUE(report.closed);
  WriteText(folder.File("quads.off"), "OFF\n# a comment\n8 6 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
                                      "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n");
  EXPECT_EQ(ReadSurfaceMesh(folder.File("quads.off")).n_faces(), 12u);
}

TEST(MeshSegMeshIO, MissingFileIsAFileNotFoundError)
{
  try
  {
    ReadSurfaceMesh("/nonexistent/mesh.obj");
    FAIL() << "no exception";
  }
  catch (const FileError& error)
  {
    EXPECT_EQ(error.GetReason(), FileError::Reason::NotFound);
    EXPECT_NE(std::string(error.what()).find("/nonexistent/mesh.obj"), std::string::npos);
  }
}

TEST(MeshSegMeshIO, GarbageFilesAreDataErrors)
{
  ScratchFolder folder("MeshIOGarbage");
  WriteText(folder.File("garbage.obj"), "this is not\x01\x02 a mesh\n\xff\xfe\n");
  WriteText(folder.File("garbage.off"), "OFF\n3 1 0\n0 0 0\n1 0\n");
  WriteText(folder.File("garbage.vtp"), "<VTKFile type=\"PolyData\"><broken");
  WriteText(folder.File("garbage.ply"), "ply\nformat ascii 1.0\nelement vertex 3\nend_header\n0 0\n");
  WriteText(folder.File("short.ply"), "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
                                      "0 0 0\n1 0 0\n");
  WriteText(folder.File("garbage.stl"), "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0\n");
  // A binary PLY cut in the middle of its faces.
  WriteSurfaceMesh(MakeTestCube(), folder.File("cube.ply"));
  const std::string bytes = meshseg::testing::ReadBytes(folder.File("cube.ply"));
  WriteText(folder.File("truncated.ply"), bytes.substr(0, bytes.size() - 30));
  for (const char* name : { "garbage.obj", "garbage.off", "garbage.vtp", "garbage.ply", "short.ply", "truncated.ply", "garbage.stl" })
    EXPECT_THROW(ReadSurfaceMesh(folder.File(name)), DataError) << name;
}

TEST(MeshSegMeshIO, OutOfRangeFaceIndicesAreRefused)
{
  ScratchFolder folder("MeshIOIndices");
  WriteText(folder.File("range.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 7\n");
  WriteText(folder.File("range.off"), "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 5\n");
  WriteText(folder.File("negative.off"), "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n");
  for (const char* name : { "range.obj", "range.off", "negative.off" })
    EXPECT_THROW(ReadSurfaceMesh(folder.File(name)), DataError) << name;
  EXPECT_NE(ErrorOf([&] { ReadSurfaceMesh(folder.File("range.off")); }).find("refers to vertex 5"), std::string::npos);
}

TEST(MeshSegMeshIO, NonFiniteCoordinatesAreRefused)
{
  ScratchFolder folder("MeshIONaN");
  WriteText(folder.File("nan.off"), "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\nnan 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n");
  EXPECT_NE(ErrorOf([&] { ReadSurfaceMesh(folder.File("nan.off")); }).find("non-finite"), std::string::npos);
  SurfaceMesh cube = MakeTestCube();
  cube.set_point(SurfaceMesh::VertexHandle(3), SurfaceMesh::Point(std::numeric_limits<double>::quiet_NaN(), 0, 0));
  EXPECT_THROW(BuildSurfaceMesh({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, INFINITY, 0 } }, { { 0, 1, 2 } }, "inline"), DataError);
  // Writing a mesh with NaN is refused and keeps the last good file.
  const std::string path = folder.File("cube.obj");
  WriteSurfaceMesh(MakeTestCube(), path);
  const std::string before = meshseg::testing::ReadBytes(path);
  EXPECT_THROW(WriteSurfaceMesh(cube, path), DataError);
  EXPECT_EQ(meshseg::testing::ReadBytes(path), before);
  EXPECT_EQ(folder.NumberOfEntries(), 2u); // nan.off and cube.obj, no temporary file
}

TEST(MeshSegMeshIO, NonManifoldMeshesAreRefused)
{
  // Three triangles share the edge 0-1.
  EXPECT_THROW(BuildSurfaceMesh({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 } },
                                { { 0, 1, 2 }, { 1, 0, 3 }, { 0, 1, 4 } }, "fin"),
               DataError);
  // Two tetrahedra that touch at one vertex only.
  EXPECT_THROW(BuildSurfaceMesh({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { -1, 0, 0 }, { 0, -1, 0 }, { 0, 0, -1 } },
                                { { 0, 2, 1 }, { 0, 1, 3 }, { 1, 2, 3 }, { 0, 3, 2 },
                                  { 0, 4, 5 }, { 0, 6, 4 }, { 4, 6, 5 }, { 0, 5, 6 } },
                                "bow tie"),
               DataError);
}

TEST(MeshSegMeshIO, OpenAndDegenerateMeshesLoadWithWarnings)
{
  ScratchFolder folder("MeshIOWarnings");
  WriteText(folder.File("open.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nv 5 5 5\nf 1 2 3\nf 2 4 3\nf 1 1 2\n");
  MeshCheckReport report;
  const SurfaceMesh mesh = ReadSurfaceMesh(folder.File("open.obj"), &report);
  EXPECT_EQ(mesh.n_faces(), 2u);
  EXPECT_EQ(mesh.n_vertices(), 4u) << "the unused vertex is dropped";
  EXPECT_FALSE(report.closed);
  EXPECT_EQ(report.numberOfBoundaryEdges, 4u);
  EXPECT_EQ(report.numberOfDroppedDegenerateFaces, 1u);
  EXPECT_EQ(report.numberOfDroppedUnusedVertices, 1u);
  EXPECT_EQ(report.warnings.size(), 3u);
}

TEST(MeshSegMeshIO, UnknownExtensionsAndUnwritableFolders)
{
  ScratchFolder folder("MeshIOExtensions");
  WriteText(folder.File("mesh.xyz"), "1 2 3\n");
  EXPECT_THROW(ReadSurfaceMesh(folder.File("mesh.xyz")), FileError);
  EXPECT_THROW(WriteSurfaceMesh(MakeTestCube(), folder.File("mesh.xyz")), FileError);
  EXPECT_THROW(WriteSurfaceMesh(MakeTestCube(), folder.File("missing/mesh.obj")), FileError);
}
