#pragma once
// The 2D cut (sec. 4.6): the outline of the mesh in an image slice, as ordered polylines.
//
// In:  a triangle mesh, a plane {p : n . p = offset} (n a unit vector, usually a volume axis).
// Out: a SliceCut: cut points where the plane crosses mesh edges, each knowing its edge, its
//      predecessor and its successor, grouped into polylines (closed loops for closed meshes,
//      open polylines where the mesh has a border).
//
// Vertices exactly on the plane (the thesis' cases c, d and e) are classified with the side
// n . p >= offset, so every crossing lies on an edge with one end strictly below the plane; the
// crossing of an edge whose upper end lies on the plane is that vertex itself, and the points of
// all edges that meet there are merged into one cut point. So loops never break there and no
// point repeats. A vertex that touches the plane from above (case a) gives no point.
//
// SliceCutter indexes the faces by their extent along n in bins of a fixed width, so that a cut
// looks only at the faces of one bin instead of the whole mesh; moving vertices updates only
// their faces.

#include "MeshSegAlgorithmsExport.h"
#include "MeshSegLocalNormals.h"
#include "MeshSegSurfaceMesh.h"

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

namespace meshseg {

using Vec3 = OpenMesh::Vec3d;

struct CutPoint
{
  Vec3 position;
  int edge = -1;     ///< the mesh edge the point lies on (the first, when several meet at a vertex)
  int vertex = -1;   ///< the mesh vertex when the point is a vertex lying on the plane
  int previous = -1; ///< neighbour along the polyline, -1 at the start of an open polyline
  int next = -1;     ///< neighbour along the polyline, -1 at the end of an open polyline
  int polyline = -1;
};

struct CutPolyline
{
  int first = -1; ///< index of its first point in SliceCut::points
  int size = 0;
  bool closed = false;
};

/// The doubly linked, edge-indexed cut structure of sec. 4.6.
class MESHSEGALGORITHMS_EXPORT SliceCut
{
public:
  std::vector<CutPoint> points;
  std::vector<CutPolyline> polylines;

  /// The cut point on a mesh edge, or -1 when the plane does not cross it.
  int FindByEdge(int edge) const;
  /// The cut point nearest to a position (-1 for an empty cut); its distance in \p distance.
  int FindNearest(const Vec3& position, double* distance = nullptr) const;
  /// Positions of polyline i in order (closed ones do not repeat their first point).
  std::vector<Vec3> PolylinePositions(int polyline) const;

private:
  friend class SliceCutter;
  std::vector<std::pair<int, int>> PointByEdge; // (edge, point), sorted by edge
};

class MESHSEGALGORITHMS_EXPORT SliceCutter
{
public:
  /// \param normal unit normal of the cutting planes; \param binWidth of the face index (mm,
  /// > 0; the slice spacing along the normal is a good choice). Keeps a reference to the mesh.
  SliceCutter(const SurfaceMesh& mesh, const Vec3& normal, double binWidth);

  /// Refer to \p copy instead: a copy of the indexed mesh as it was indexed (the same faces and
  /// positions), which a node makes before changing a mesh it shares; the index stays valid.
  /// Nothing to do when \p copy is the indexed mesh itself.
  void Rebind(const SurfaceMesh& copy);

  /// Re-index every face (after a topology change or when many vertices moved).
  void Rebuild();
  /// Re-index the faces of these vertices after they moved.
  void VerticesMoved(const std::vector<int>& vertices);
  /// The same for the patch's moved vertices (built for them while the topology stayed the same).
  void VerticesMoved(const VertexPatch& patch);

  /// The cut with the plane n . p = offset.
  SliceCut Cut(double offset) const;

  const Vec3& GetNormal() const { return this->Normal; }

private:
  struct Entry
  {
    int face;
    uint32_t stamp;
  };
  /// The bin range of a face with these vertices now; false when it lies outside the indexed range.
  bool FaceBins(const std::array<int, 3>& corners, long long& first, long long& last) const;
  void AddEntries(int face, long long first, long long last);
  long long BinOf(double s) const;

  const SurfaceMesh* Mesh;
  Vec3 Normal;
  double BinWidth;
  double Base = 0.0;                        // offset of bin 0's lower end
  std::vector<std::vector<Entry>> Bins;
  std::vector<uint32_t> FaceStamp;          // an entry is current when its stamp matches
  std::vector<std::array<int, 2>> FaceRange; // the bins a face's current entries are in
  std::vector<size_t> BinStale;             // outdated entries per bin, removed when they dominate
  VertexPatchBuilder PatchBuilder;          // for VerticesMoved(vertices)
  VertexPatch Patch;
  // Scratch for Cut, sized to the mesh: which cut point an edge has, valid when stamped.
  mutable std::vector<uint32_t> EdgeStamp;
  mutable std::vector<int> EdgePoint;
  mutable uint32_t CutStamp = 0;
};

} // namespace meshseg
