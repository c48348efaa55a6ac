#include "MeshSegMeshBuilder.h"

#include "MeshSegErrors.h"

#include <OpenMesh/Core/System/omstream.hh>

#include <cmath>

namespace meshseg {

MeshCheckReport CheckSurfaceMesh(const SurfaceMesh& mesh)
{
  MeshCheckReport report;
  report.numberOfVertices = mesh.n_vertices();
  report.numberOfFaces = mesh.n_faces();
  for (const auto eh : mesh.edges())
    if (mesh.is_boundary(eh))
      ++report.numberOfBoundaryEdges;
  for (const auto vh : mesh.vertices())
    if (!mesh.is_manifold(vh))
      ++report.numberOfNonManifoldVertices;
  bool finite = true;
  for (const auto vh : mesh.vertices())
  {
    const auto& p = mesh.point(vh);
    finite = finite && IsFinite(p);
  }
  for (const auto fh : mesh.faces())
  {
    auto it = mesh.cfv_iter(fh);
    const auto a = mesh.point(*it), b = mesh.point(*++it), c = mesh.point(*++it);
    if (((b - a) % (c - a)).norm() == 0.0)
      ++report.numberOfZeroAreaFaces;
  }
  report.closed = report.numberOfBoundaryEdges == 0 && report.numberOfFaces > 0;
  report.manifold = report.numberOfNonManifoldVertices == 0;
  report.eulerCharacteristic = static_cast<int>(mesh.n_vertices()) - static_cast<int>(mesh.n_edges()) +
    static_cast<int>(mesh.n_faces());
  if (!finite)
    report.warnings.push_back("the mesh has non-finite coordinates");
  if (!report.closed)
    report.warnings.push_back("the mesh is open (" + std::to_string(report.numberOfBoundaryEdges) +
                              " boundary edges)");
  if (!report.manifold)
    report.warnings.push_back(std::to_string(report.numberOfNonManifoldVertices) + " non-manifold vertices");
  if (report.numberOfZeroAreaFaces)
    report.warnings.push_back(std::to_string(report.numberOfZeroAreaFaces) + " triangles of zero area");
  return report;
}

SurfaceMesh BuildSurfaceMesh(const std::vector<std::array<double, 3>>& points,
                             const std::vector<std::array<int64_t, 3>>& triangles, const std::string& origin,
                             MeshCheckReport* reportOut)
{
  for (size_t i = 0; i < points.size(); ++i)
    for (double coordinate : points[i])
      if (!std::isfinite(coordinate))
        throw DataError(origin + ": vertex " + std::to_string(i) + " has a non-finite coordinate");

  std::vector<std::array<int64_t, 3>> kept;
  kept.reserve(triangles.size());
  size_t degenerate = 0;
  for (size_t f = 0; f < triangles.size(); ++f)
  {
    const auto& t = triangles[f];
    for (int64_t index : t)
      if (index < 0 || index >= static_cast<int64_t>(points.size()))
        throw DataError(origin + ": face " + std::to_string(f) + " refers to vertex " + std::to_string(index) +
                        ", but there are " + std::to_string(points.size()) + " vertices");
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
      ++degenerate;
    else
      kept.push_back(t);
  }
  if (kept.empty())
    throw DataError(origin + ": no triangles");

  // Vertices used by no triangle are dropped; the others keep their order.
  std::vector<int64_t> newIndex(points.size(), -1);
  for (const auto& t : kept)
    for (int64_t index : t)
      newIndex[index] = 0;
  SurfaceMesh mesh;
  mesh.reserve(points.size(), 3 * kept.size() / 2, kept.size());
  std::vector<SurfaceMesh::VertexHandle> handles(points.size());
  size_t unused = 0;
  for (size_t i = 0; i < points.size(); ++i)
  {
    if (newIndex[i] < 0)
    {
      ++unused;
      continue;
    }
    handles[i] = mesh.add_vertex(SurfaceMesh::Point(points[i][0], points[i][1], points[i][2]));
  }

  // OpenMesh refuses a triangle that would make an edge non-manifold or flip orientation; it
  // reports that on its error stream, which we silence and turn into our own error.
  const bool errorStreamWasEnabled = omerr().is_enabled();
  omerr().disable();
  size_t refused = 0, firstRefused = 0;
  for (size_t f = 0; f < kept.size(); ++f)
  {
    const auto& t = kept[f];
    if (!mesh.add_face(handles[t[0]], handles[t[1]], handles[t[2]]).is_valid() && refused++ == 0)
      firstRefused = f;
  }
  if (errorStreamWasEnabled)
    omerr().enable();
  if (refused)
    throw DataError(origin + ": the mesh is not manifold: " + std::to_string(refused) +
                    " triangles (the first is face " + std::to_string(firstRefused) +
                    ") share an edge with more than one other triangle or are oriented inconsistently");

  mesh.update_normals();
  MeshCheckReport report = CheckSurfaceMesh(mesh);
  if (!report.manifold)
    throw DataError(origin + ": the mesh is not manifold: " + std::to_string(report.numberOfNonManifoldVertices) +
                    " vertices join surface sheets that share no edge");
  report.numberOfDroppedDegenerateFaces = degenerate;
  report.numberOfDroppedUnusedVertices = unused;
  if (degenerate)
    report.warnings.push_back(std::to_string(degenerate) + " triangles with a repeated vertex were dropped");
  if (unused)
    report.warnings.push_back(std::to_string(unused) + " vertices used by no triangle were dropped");
  if (reportOut)
    *reportOut = report;
  return mesh;
}

} // namespace meshseg
