#pragma once
// Self-intersections of a triangle mesh: for `meshseg info`, `metrics.self_intersections`, the
// mesh checks and the logic's self-intersection guard.
// In:  a triangle mesh, and optionally the faces that changed.
// Out: the number of pairs of triangles that share no vertex and intersect, of the whole mesh or
//      of the pairs with at least one changed face. Intersect means cross or overlap beyond
//      rounding; a pair that only touches within rounding is not counted (see TrianglesIntersect).
// Pairs that share a vertex or an edge are not tested, so a fold between neighbouring triangles
// is not reported. Candidate pairs come from a uniform grid over the bounding box of the changed
// faces, holding them and the faces that reach into that box (so the cost follows the changed
// region, not the mesh): the pairs within each cell with at least one changed face, each tested
// by TrianglesIntersect. A grid entry carries its face's box, corners and first cell, so that a
// cell's pairs are read from one place; a pair is taken only in the cell that holds the lower
// corner of its two boxes' overlap, so it is counted once without marking faces (the
// reference-point rule of spatial hashing). (VTK 9.1's
// vtkIntersectionPolyDataFilter::TriangleTriangleIntersection was used first: it writes past its
// arrays for some degenerate configurations, which corrupted the caller's stack.)

#include "MeshSegAlgorithmsExport.h"
#include "MeshSegSurfaceMesh.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace meshseg {

class MESHSEGALGORITHMS_EXPORT SelfIntersectionFinder
{
public:
  /// Intersecting pairs with at least one face in \p changedFaces, each pair once; stops
  /// counting at \p limit.
  size_t CountChanged(const SurfaceMesh& mesh, const std::vector<int>& changedFaces,
                      size_t limit = std::numeric_limits<size_t>::max());
  /// Intersecting pairs of the whole mesh.
  size_t CountAll(const SurfaceMesh& mesh);
  /// The pairs CountChanged counts, as face indices (smaller first).
  std::vector<std::array<int, 2>> IntersectingPairs(const SurfaceMesh& mesh, const std::vector<int>& changedFaces);

private:
  size_t Find(const SurfaceMesh& mesh, const std::vector<int>& changedFaces, size_t limit,
              std::vector<std::array<int, 2>>* pairs);
  struct CellEntry
  {
    std::array<double, 6> box;
    std::array<int, 3> corners;
    std::array<int, 3> firstCell; ///< the cell of the box's lower corner
    int face;
    bool changed;
  };
  std::vector<std::array<int, 3>> Corners;
  std::vector<std::array<double, 6>> Boxes;
  std::vector<uint32_t> Changed; // stamps per face
  std::vector<uint8_t> Outside;  // per vertex: the sides of the changed region it lies beyond
  uint32_t Stamp = 0;
  std::vector<int> Members, CellStart;
  std::vector<CellEntry> Entries;
  std::vector<uint8_t> Keys; // of one cell's entries
};

MESHSEGALGORITHMS_EXPORT size_t CountSelfIntersections(const SurfaceMesh& mesh);

/// Do triangles t and u intersect? Not coplanar: an edge of one properly crosses the other
/// (signs of tetrahedron volumes clear of zero by a relative 1e-12); coplanar within rounding:
/// they overlap with some area. Touching within rounding is not an intersection.
MESHSEGALGORITHMS_EXPORT bool TrianglesIntersect(const OpenMesh::Vec3d t[3], const OpenMesh::Vec3d u[3]);

/// The faces with at least one corner in \p vertices, each once.
MESHSEGALGORITHMS_EXPORT std::vector<int> FacesAroundVertices(const SurfaceMesh& mesh, const std::vector<int>& vertices);

} // namespace meshseg
