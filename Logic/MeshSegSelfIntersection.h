#pragma once
// Self-intersections of a triangle mesh, for `meshseg info` and mesh checks.
// In:  a triangle mesh.
// Out: the number of pairs of triangles that share no vertex and intersect (touching counts).
// Pairs that share a vertex or an edge are not tested, so a fold between neighbouring triangles
// is not reported. Candidate pairs come from a uniform grid over the triangles' bounding boxes;
// each candidate is tested exactly (vtkIntersectionPolyDataFilter::TriangleTriangleIntersection).

#include "MeshSegLogicExport.h"
#include "MeshSegSurfaceMesh.h"

#include <cstddef>

namespace meshseg {

MESHSEGLOGIC_EXPORT size_t CountSelfIntersections(const SurfaceMesh& mesh);

} // namespace meshseg
