#pragma once
// Keeping the mesh's resolution where it is deformed (beyond the thesis). A long drag with a small
// kernel stretches the area's triangles: a later drag's area then holds too few vertices, and a
// triangle far longer than the deformation's scale no longer follows it (its chord cuts through
// the surface the continuous deformation makes, which is where a fold-free drag still
// self-intersects). So at the drop the area is refined before it is deformed, as remeshing
// tools keep edge lengths within a band (Botsch and Kobbelt, "A remeshing approach to
// multiresolution modeling", 2004): every edge between area vertices that the deformation would
// stretch beyond 4/3 L is split at its midpoint in the mesh as it was at the press (so the
// surface keeps its shape), the new vertex joins the area (its edge-path distance, normal and
// border taper interpolated from the edge's ends), and the deformation is applied again, for at
// most six rounds. The new vertices then follow the deformation like the old ones. The centre's
// edge is never split.
//
// In:  the mesh as dragged (\pre topology as at the press), the drag's frame, the vector d, L (mm).
// Out: the mesh refined and deformed by d; the frame extended by the new vertices. Old vertices
//      keep their indices; new vertices and faces are appended.

#include "MeshSegDeformation.h"
#include "MeshSegAlgorithmsExport.h"

namespace meshseg {

/// Returns the number of edges split (0: nothing stretched beyond 4/3 L; the mesh is unchanged).
/// Throws std::invalid_argument for L that is not positive and finite.
MESHSEGALGORITHMS_EXPORT int RefineDeformationArea(SurfaceMesh& mesh, DeformationFrame& frame, const Vec3& d,
                                                   double targetLength);

} // namespace meshseg
